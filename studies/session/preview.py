"""Preview a study's stimuli in the session window, recording nothing: a lab checks what
participants will see (size, speed, looping) before any session. No consent, no data
folder, no identity store are touched.
"""
from __future__ import annotations

import time

from motion_core.errors import ParameterError

from ..config import load_study
from . import preflight, screens
from .layout import Page, release
from .media import load_frames, stimulus_label
from .runner import stimulus_pixels


def preview_page(win, stimulus, number: int, total: int, size) -> Page:
    """The preview screen of one stimulus: its number, id, class and condition, the video's
    place and a note that nothing is recorded.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    stimulus : studies.config.Stimulus
        The stimulus previewed.
    number, total : int
        Its place among the stimuli previewed, from 1, and how many there are.
    size : (int, int)
        The stimulus's width and height, pixels.
    """
    page = Page(win, "preview")
    page.footer("keys", "Right or Space: next     Left: previous     Escape: stop")
    page.text("title", f"Preview {number} of {total}: {stimulus.id} (class {stimulus.cls}"
                       + (f", condition {stimulus.condition}" if stimulus.condition else "") + ")", scale=0.8)
    page.image("stimulus", size)
    page.text("note", "Nothing is recorded.", scale=0.7, colour="grey")
    return page


def preview(study_path, *, stimulus: str | None = None, screen: int | None = None, fullscreen: bool = False,
            autopilot=None, seconds: float | None = None) -> list[str]:
    """Play the study's stimuli (or the one with id ``stimulus``) one after another;
    returns the ids shown. ``seconds`` moves on by itself after that long (for tests).

    Parameters
    ----------
    study_path : str or Path
        A built study folder's ``study.yaml`` or a study YAML.
    stimulus : str, optional
        Only the stimulus with this id.
    screen : int, optional
        Which screen, 0 first; the study's by default.
    fullscreen : bool, default False
        Open the window full screen.
    autopilot : dict or str or Path, optional
        An autopilot plan (a JSON file or a mapping, :func:`studies.autopilot.load_plan`)
        that presses the keys (for tests).
    seconds : float, optional
        Move on by itself after this long per stimulus (for tests).
    """
    from psychopy import logging, visual

    from ..autopilot import Autopilot

    study = load_study(study_path)
    stimuli = list({(s.id, str(s.file)): s for b in study.blocks for s in b.stimuli}.values())
    if stimulus is not None:
        stimuli = [s for s in stimuli if s.id == stimulus]
        if not stimuli:
            ids = sorted({s.id for b in study.blocks for s in b.stimuli})
            raise ParameterError(f"--stimulus: no stimulus {stimulus!r} in {study.source.name}; ids: "
                                 f"{', '.join(ids[:20])}{' ...' if len(ids) > 20 else ''}")
    index = study.display.screen if screen is None else screen
    full = fullscreen or study.display.fullscreen
    screen_px = preflight.check_screen(index, None if full else study.display.size, study.source)
    size = stimulus_pixels(study.display, screen_px)
    logging.console.setLevel(logging.ERROR)
    win = visual.Window(tuple(study.display.size), fullscr=full, screen=index, units="pix", allowGUI=False,
                        color=[c / 127.5 - 1 for c in study.display.background], winType="pyglet")
    shown = []
    try:
        scr = screens.Screen(win, Autopilot(autopilot) if autopilot is not None else None,
                             study.display.monitor.refresh_hz)
        k = 0
        while 0 <= k < len(stimuli):
            shown.append(stimuli[k].id)
            k += _show(scr, stimuli[k], k + 1, len(stimuli), size, seconds, stimulus_label(study, stimuli[k].file))
    except screens.SessionAborted:
        pass
    finally:
        release(win)   # the texts its screens shared
        win.close()
    return shown


def _show(scr, stimulus, number, total, size, seconds, label) -> int:
    """Loop one stimulus until Right/Space (+1) or Left (-1); ``label`` names it in an error."""
    frames, fps = load_frames(stimulus.file, size, label)
    page = preview_page(scr.win, stimulus, number, total, size).check()
    image = page.get("stimulus")
    scr.begin("preview", stimulus=stimulus.id)
    onset = time.perf_counter()
    while True:
        elapsed = time.perf_counter() - onset
        if seconds is not None and elapsed > seconds:
            return 1
        for key, _ in scr.keys():
            if key in ("right", "space"):
                return 1
            if key == "left":
                return -1 if number > 1 else 0
        image.image = frames[int(elapsed * fps) % len(frames)]
        page.draw()
        scr.flip()
