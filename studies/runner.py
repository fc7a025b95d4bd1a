"""The PsychoPy session runner: consent, participant fields, instructions, trials.

PsychoPy is imported inside :func:`run_session` only. Every confirmed answer is written
and fsync'ed before the next trial starts (:mod:`studies.datafiles`); ``resume``
continues an interrupted session at its next unanswered trial, in the same order.
"""
from __future__ import annotations

import platform
import statistics
import time
from dataclasses import dataclass

import numpy as np

from consent.forms import load_form
from consent.identity import IDENTIFYING_FIELDS
from consent.registry import GENDERS, StudyRegistry, check_age, check_participant_id, now_iso
from motion_core.errors import AffectlabError, ParameterError

from .config import check_participant_allowed, load_study
from .datafiles import SessionWriter, read_rows, session_paths, sessions_of

REFRESH_HZ = 60.0
_CHAR_KEYS = {"space": " ", "period": ".", "minus": "-", "comma": ",", "apostrophe": "'"}
_SHIFT_CHARS = {"2": "@", "minus": "_"}


@dataclass
class SessionOutcome:
    status: str               # completed | refused | aborted
    participant_id: str | None
    session: int | None
    trials_written: int
    data_file: str | None


class SessionAborted(AffectlabError):
    """The experimenter pressed Escape; the session can be resumed."""


def load_frames(path, size):
    """Decode a stimulus video into PIL images of ``size``."""
    import imageio_ffmpeg
    from PIL import Image

    gen = imageio_ffmpeg.read_frames(str(path))
    meta = next(gen)
    w, h = meta["size"]
    frames = [Image.frombytes("RGB", (w, h), bytes(f)).resize(tuple(size)) for f in gen]
    if not frames:
        raise ParameterError(f"stimulus {path} has no frames")
    return frames, float(meta["fps"])


class _Screen:
    """The window plus key polling (through the autopilot when there is one) and a
    flip throttled to the display rate (Xvfb has no vertical sync)."""

    def __init__(self, win, pilot):
        self.win, self.pilot = win, pilot
        self._last = time.perf_counter()

    def keys(self):
        from psychopy import event

        if self.pilot:
            self.pilot.tick(self.win)
        return event.getKeys(modifiers=True)

    def flip(self):
        period = 1.0 / REFRESH_HZ
        wait = period - (time.perf_counter() - self._last)
        if wait > 0:
            time.sleep(wait)
        self.win.flip()
        self._last = time.perf_counter()


def _text(win, text, *, pos=(0, 0), height=22, wrap=900, bold=False, colour="white", anchor="center"):
    from psychopy import visual

    return visual.TextStim(win, text=text, pos=pos, height=height, wrapWidth=wrap, color=colour, bold=bold,
                           anchorVert=anchor, units="pix")


def _check_escape(keys):
    if any(k == "escape" for k, _ in keys):
        raise SessionAborted("session aborted with Escape")


def consent_screen(screen, form) -> bool:
    """Scrollable consent text with explicit 'I agree' (A) and 'I do not agree' (D)."""
    win = screen.win
    plain = "\n".join(line.lstrip("#").strip() if line.startswith("#") else line
                      for line in form.text().splitlines())
    body = _text(win, plain, pos=(0, 280), height=18, anchor="top")
    hint = _text(win, "Up/Down: scroll     A: I agree     D: I do not agree", pos=(0, -350), height=20,
                 colour="lightgrey")
    offset = 0.0
    if screen.pilot:
        screen.pilot.begin("consent")
    while True:
        for key, mods in screen.keys():
            if key == "down":
                offset += 60
            elif key == "up":
                offset = max(0.0, offset - 60)
            elif key == "a":
                return True
            elif key == "d":
                return False
            elif key == "escape":
                raise SessionAborted("consent aborted with Escape")
        body.pos = (0, 280 + offset)
        body.draw()
        hint.draw()
        screen.flip()


def _read_line(screen, prompt, *, validate=None, info=""):
    """Typed text ended by Return; ``validate`` may raise ParameterError to ask again."""
    value, error = "", ""
    while True:
        for key, mods in screen.keys():
            _check_escape([(key, mods)])
            if key == "return":
                try:
                    return validate(value) if validate else value
                except ParameterError as exc:
                    value, error = "", str(exc)
                    if screen.pilot:
                        screen.pilot.begin(info)
            elif key == "backspace":
                value = value[:-1]
            elif mods.get("shift") and key in _SHIFT_CHARS:
                value += _SHIFT_CHARS[key]
            elif key in _CHAR_KEYS:
                value += _CHAR_KEYS[key]
            elif len(key) == 1 and key.isalnum():
                value += key.upper() if mods.get("shift") else key
        _text(screen.win, prompt, pos=(0, 120)).draw()
        _text(screen.win, value + "_", pos=(0, 20), height=28).draw()
        if error:
            _text(screen.win, error, pos=(0, -80), colour="orange", height=18).draw()
        screen.flip()


def participant_fields(screen) -> dict:
    """Gender and age (mandatory, validated), then the optional fields of Appendix B.1."""
    if screen.pilot:
        screen.pilot.begin("field:gender", choices=list(GENDERS))
    options = "   ".join(f"{k}: {g}" for k, g in enumerate(GENDERS, start=1))
    gender = None
    while gender is None:
        for key, mods in screen.keys():
            _check_escape([(key, mods)])
            if key.isdigit() and 1 <= int(key) <= len(GENDERS):
                gender = GENDERS[int(key) - 1]
        _text(screen.win, "Your gender (press a number):", pos=(0, 80)).draw()
        _text(screen.win, options, pos=(0, 0), height=18).draw()
        screen.flip()
    if screen.pilot:
        screen.pilot.begin("field:age")
    age = _read_line(screen, "Your age in years (required), then Return:", validate=check_age, info="field:age")
    identity = {}
    for name in IDENTIFYING_FIELDS:
        if screen.pilot:
            screen.pilot.begin(f"field:{name}")
        identity[name] = _read_line(screen, f"Your {name} (optional: Return to skip):")
    return {"gender": gender, "age": age, "identity": identity}


def message(screen, text, name):
    if screen.pilot:
        screen.pilot.begin(name)
    while True:
        keys = screen.keys()
        _check_escape(keys)
        if any(k == "space" for k, _ in keys):
            return
        _text(screen.win, text + "\n\nPress Space to continue.").draw()
        screen.flip()


def run_trial(screen, trial, block, frames, fps, study):
    """Loop the stimulus until an answer is confirmed with Return; answers may change."""
    from psychopy import visual

    win = screen.win
    image = visual.ImageStim(win, image=frames[0], units="pix", pos=(0, 60))
    stim = trial["stimulus"]
    question = block.question.replace("{class}", stim.cls)
    keys_allowed = block.keys()
    if block.type == "choice":
        labels = "   ".join(f"{k}: {c}" for k, c in zip(keys_allowed, block.choices))
    else:
        labels = f"{block.scale[0]} = {block.scale[2]}  ...  {block.scale[1]} = {block.scale[3]}"
        if not block.number_keys:
            labels += "   (mouse, or Left/Right arrows)"
    q_stim, l_stim = _text(win, question, pos=(0, -240)), _text(win, labels, pos=(0, -280), height=18)
    slider = None
    if block.type == "rating":  # a mouse slider beside the number keys; either sets the answer
        slider = visual.Slider(win, ticks=list(range(block.scale[0], block.scale[1] + 1)),
                               labels=[str(k) for k in range(block.scale[0], block.scale[1] + 1)], granularity=1,
                               style="rating", size=(420, 22), pos=(0, -330), units="pix", labelHeight=14)
    if screen.pilot:
        screen.pilot.begin("trial", trial_index=trial["trial_index"], keys=keys_allowed, slider=slider,
                           values=block.values(), arrows=not block.number_keys, midpoint=block.midpoint)
    win.frameIntervals = []
    win.recordFrameIntervals = True
    onset, onset_utc = time.perf_counter(), now_iso()
    chosen, first_rt, changes, source = None, None, 0, ""

    def choose(key, how):
        nonlocal chosen, first_rt, changes, source
        if chosen is not None and key != chosen:
            changes += 1
        chosen, source = key, how
        first_rt = first_rt if first_rt is not None else time.perf_counter() - onset

    while True:
        elapsed = time.perf_counter() - onset
        image.image = frames[int(elapsed * fps) % len(frames)]
        if slider is not None:
            rated = slider.getRating()
            if rated is not None and str(int(rated)) != chosen:
                choose(str(int(rated)), "mouse")
        for key, mods in screen.keys():
            _check_escape([(key, mods)])
            if key in keys_allowed and not block.number_keys:
                # arrows: the first press sets the scale's midpoint, later ones step by one
                value = block.midpoint if chosen is None else int(chosen) + (1 if key == "right" else -1)
                value = min(max(value, block.scale[0]), block.scale[1])
                choose(str(value), "keyboard")
                slider.rating = value
            elif key in keys_allowed:
                choose(key, "keyboard")
                if slider is not None:
                    slider.rating = int(key)  # the marker follows the keys
            elif key == "return" and chosen is not None:
                rt = time.perf_counter() - onset
                win.recordFrameIntervals = False
                intervals = [1000 * i for i in win.frameIntervals] or [0.0]
                response = block.choices[int(chosen) - 1] if block.type == "choice" else int(chosen)
                return {"block": block.name, "trial_index": trial["trial_index"], "stimulus_id": stim.id,
                        "class": stim.cls, "condition": stim.condition or "n/a", "regions": stim.regions or "n/a",
                        "question_type": block.type, "response_source": source,
                        "response": response, "response_key": chosen, "rt_s": f"{rt:.4f}",
                        "first_rt_s": f"{first_rt:.4f}", "changes": changes,
                        "loops_seen": int(rt * fps // len(frames)), "onset_utc": onset_utc,
                        "confirmed_utc": now_iso(),
                        "frame_interval_mean_ms": f"{statistics.fmean(intervals):.3f}",
                        "frame_interval_sd_ms": f"{statistics.pstdev(intervals):.3f}",
                        "dropped_frames": sum(i > 1500 / REFRESH_HZ for i in intervals)}
        image.draw()
        q_stim.draw()
        l_stim.draw()
        if slider is not None:
            slider.draw()
        if chosen is not None:
            _text(win, f"your answer: {chosen}   (Return to confirm)", pos=(0, -320), height=18,
                  colour="yellow").draw()
        screen.flip()


def check_window_fits(size, source) -> None:
    """Refuse to start without a screen, or with a window (``size``, or None for full
    screen) larger than the screen, before PsychoPy opens anything: a cut-off stimulus is
    no stimulus. (Under Xvfb, give the server 24-bit colour: pyglet waits forever for a
    window to map on a 16-bit screen, which pytest-xvfb's default is.)"""
    try:  # pyglet 1.5 (PsychoPy's pin) keeps displays in pyglet.canvas, 2.x in pyglet.display
        from pyglet.canvas import get_display
    except ImportError:  # pragma: no cover - pyglet 2
        from pyglet.display import get_display
    try:
        from pyglet.canvas.xlib import NoSuchDisplayException
    except ImportError:  # not an X11 system: nothing of this kind to catch
        NoSuchDisplayException = ()
    try:
        screen = get_display().get_default_screen()
    except NoSuchDisplayException as exc:
        raise ParameterError(f"no screen to open the session window on ({exc}); set DISPLAY, or run "
                             f"under Xvfb") from None
    if size is not None and (size[0] > screen.width or size[1] > screen.height):
        raise ParameterError(f"{getattr(source, 'name', source)}: display.size {size[0]}x{size[1]} is larger than "
                             f"the screen ({screen.width}x{screen.height}); give a smaller size or "
                             f"display.fullscreen: true")


def pixels_per_degree(display: dict, screen_size) -> float | None:
    """Pixels per degree of visual angle at the screen centre, from the monitor profile
    (``monitor: {width_cm, distance_cm}``) and ``screen_size``, the whole screen in pixels."""
    monitor = display.get("monitor") or {}
    if not monitor.get("width_cm") or not monitor.get("distance_cm"):
        return None
    px_per_cm = screen_size[0] / float(monitor["width_cm"])
    return float(px_per_cm * 2 * float(monitor["distance_cm"]) * np.tan(np.radians(0.5)))


def stimulus_pixels(display: dict, screen_size) -> tuple:
    """Stimulus size in pixels: ``stimulus_height_deg`` through the monitor profile when
    both are given (keeping the stimulus's aspect), else ``stimulus_size``."""
    w, h = display.get("stimulus_size", (640, 480))
    deg = display.get("stimulus_height_deg")
    ppd = pixels_per_degree(display, screen_size)
    if deg and ppd:
        height = int(round(float(deg) * ppd))
        return (int(round(height * w / h)), height)
    return (int(w), int(h))


def run_session(study_path, *, participant: str, data_dir, private_dir=None, key_file=None,
                experimenter: str = "", fullscreen: bool = False, resume: bool = False,
                autopilot=None) -> SessionOutcome:
    """Run one session. Everything is checked before the window opens."""
    import motion_core

    from .autopilot import Autopilot

    study = load_study(study_path)
    form = load_form(study.consent_form).fill(**study.consent_values)
    form.text()  # every placeholder filled, or an error now
    registry = StudyRegistry(data_dir, private_dir, key_file, study=study.name)
    pid = registry.next_id() if participant == "new" else check_participant_id(participant)
    registry.check_active(pid)
    check_participant_allowed(study, pid)
    if resume:
        done_sessions = sessions_of(data_dir, pid)
        if not done_sessions:
            raise ParameterError(f"participant {pid} has no session to resume in {data_dir}")
        session = done_sessions[-1]
        if not registry.has_consented(pid):
            raise ParameterError(f"participant {pid} has no consent record: cannot resume")
    else:
        session = (sessions_of(data_dir, pid) or [0])[-1] + 1
    tsv, sidecar = session_paths(data_dir, pid, session, study.name)
    if resume and not tsv.exists():
        raise ParameterError(f"no session file to resume at {tsv}")
    trials = study.trials(pid, session)
    blocks = {b.name: b for b in study.blocks}
    pilot = Autopilot(autopilot) if autopilot is not None else None

    size = tuple(study.display.get("size", (1024, 768)))
    fullscr = fullscreen or bool(study.display.get("fullscreen", False))
    check_window_fits(None if fullscr else size, study.source)   # before PsychoPy opens anything
    from psychopy import logging, visual

    logging.console.setLevel(logging.ERROR)
    win = visual.Window(size, fullscr=fullscr, units="pix",
                        color=[c / 127.5 - 1 for c in study.display.get("background", (0, 0, 0))],
                        allowGUI=False, winType="pyglet")
    screen = _Screen(win, pilot)
    # the monitor profile's width is the whole screen's, whatever the window's size
    pyglet_screen = getattr(win.winHandle, "screen", None)
    screen_px = (pyglet_screen.width, pyglet_screen.height) if pyglet_screen else tuple(win.size)
    writer, written = None, 0
    try:
        if not resume:
            if not consent_screen(screen, form):
                registry.record_refusal()
                return SessionOutcome("refused", None, None, 0, None)
            fields = participant_fields(screen)
            registry.record_consent(pid, form, experimenter=experimenter, age=fields["age"],
                                    gender=fields["gender"], identity=fields["identity"])
            header = {"study": study.name, "study_version": study.version, "study_file": study.source.name,
                      "seed": study.seed, "participant_id": pid, "session": session, "started_utc": now_iso(),
                      "consent_form_version": form.version,
                      "software": {"affectlab": motion_core.__version__, "python": platform.python_version(),
                                   "psychopy": __import__("psychopy").__version__, "numpy": np.__version__},
                      "screen": {"size": list(size), "fullscreen": bool(win._isFullScr),
                                 "monitor": study.display.get("monitor", {}),
                                 "screen_px": list(screen_px),
                                 "pixels_per_degree": pixels_per_degree(study.display, screen_px),
                                 "stimulus_size_px": list(stimulus_pixels(study.display, screen_px)),
                                 "measured_frame_rate": win.getActualFrameRate(nMaxFrames=30) or None,
                                 "nominal_frame_rate": REFRESH_HZ}}
            writer = SessionWriter.create(tsv, sidecar, header)
            done, attempt = set(), 1
        else:
            rows = read_rows(tsv)
            done = {int(r["trial_index"]) for r in rows}
            attempt = 1 + max([int(r["attempt"]) for r in rows] or [0])
            writer = SessionWriter.reopen(tsv)
        current_block = None
        stim_size = stimulus_pixels(study.display, screen_px)
        for trial in trials:
            if trial["trial_index"] in done:
                continue
            block = blocks[trial["block"]]
            if block.name != current_block:
                message(screen, block.instructions or block.question.replace("{class}", "..."), "instructions")
                current_block = block.name
            frames, fps = load_frames(trial["stimulus"].file, stim_size)
            row = run_trial(screen, trial, block, frames, fps, study)
            writer.write_row({**row, "participant_id": pid, "session": session, "attempt": attempt,
                              "seed": study.seed, "software_version": motion_core.__version__})
            written += 1
        message(screen, "Thank you: the session is complete.", "end")
        return SessionOutcome("completed", pid, session, written, str(tsv))
    except SessionAborted:
        return SessionOutcome("aborted", pid, session, written, str(tsv) if tsv.exists() else None)
    finally:
        if writer:
            writer.close()
        win.close()
