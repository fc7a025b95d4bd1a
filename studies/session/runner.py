"""One PsychoPy session, from consent to the end, the same for every study type.

Order: everything that can be checked is checked before a window opens (the study file,
the folders, the key, the screen); the participant's id is claimed under the study lock;
the window opens and every screen type is laid out once (a screen that does not fit
stops here); the frame rate is measured. Then consent (paged; "I agree" on the last page
only), the participant fields, and, under the study lock, the consent record, the
identity and the session file's exclusive creation. Then each block: its instructions,
practice trials, trials with progress and breaks, and at the end the debriefing. Every
confirmed answer is written and fsync'ed before the next trial starts; ``resume``
continues an interrupted session at its next unanswered trial, in the same order.

PsychoPy is imported only inside :func:`run_session`.
"""
from __future__ import annotations

import platform
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from consent.forms import load_form
from consent.identity import IDENTIFYING_FIELDS
from consent.provenance import AUTOPILOT_KEY, COMPLETED_KEY, SIMULATED_KEY, mark_completed, refuse_mixing
from consent.registry import GENDERS, StudyRegistry, check_age, now_iso
from motion_core.errors import ParameterError

from ..config import check_participant_allowed, load_study
from ..counterbalance import assign, header_entry, list_cell
from ..texts import Texts, consent_counts, part_heading, study_title, task_summary
from ..datafiles import SessionWriter, header_torn, read_rows, session_paths, sessions_of
from .items import ItemState, choice_blocks, item_descriptions
from .keys import keyboard_device
from . import design, preflight, screens, timing
from .media import check_videos, decoded_frames, stimulus_label
from .questionnaire import ask_item, item_progress, layout_pages
from .screens import SessionAborted
from .layout import measuring, release
from .trial import TextureCache, run_trial
from .trials import ItemTrial, StimulusTrial, item_trials


@dataclass
class SessionOutcome:
    status: str               # completed | refused | aborted
    participant_id: str | None
    session: int | None
    trials_written: int
    data_file: str | None
    warnings: list = field(default_factory=list)


def pixels_per_degree(display, screen_size) -> float | None:
    """Pixels per degree of visual angle at the screen centre, from the monitor profile
    and ``screen_size``, the whole screen in pixels.

    Parameters
    ----------
    display : studies.config.Display
        The study's display, its ``monitor`` profile (width and distance in cm).
    screen_size : (int, int)
        The whole screen's width and height in pixels.
    """
    monitor = display.monitor
    if not monitor.width_cm or not monitor.distance_cm:
        return None
    px_per_cm = screen_size[0] / float(monitor.width_cm)
    return float(px_per_cm * 2 * float(monitor.distance_cm) * np.tan(np.radians(0.5)))


def stimulus_pixels(display, screen_size) -> tuple:
    """Stimulus size in pixels: ``stimulus_height_deg`` through the monitor profile when
    both are given (keeping the stimulus's aspect), else ``stimulus_size``.

    Parameters
    ----------
    display : studies.config.Display
        The study's display: ``stimulus_size``, ``stimulus_height_deg``, ``monitor``.
    screen_size : (int, int)
        The whole screen's width and height in pixels.
    """
    w, h = display.stimulus_size
    ppd = pixels_per_degree(display, screen_size)
    if display.stimulus_height_deg and ppd:
        height = int(round(float(display.stimulus_height_deg) * ppd))
        return (int(round(height * w / h)), height)
    return (int(w), int(h))


def estimated_minutes(study, trials, facts: dict) -> int:
    """A session's length for the consent form: each trial about three loops of its
    stimulus (at least 4 s) plus 3 s to answer and its fixation and interval, half a minute per block's instructions,
    three minutes for consent and fields, a minute per break; rounded up to 5 minutes.

    Parameters
    ----------
    study : studies.config.Study
        The study: its blocks and ``break_every``.
    trials : list
        The session's trials.
    facts : dict
        Video file -> its facts (``duration_s``), as
        :func:`studies.session.media.check_videos` gives them.
    """
    seconds = 180 + 30 * len(study.blocks)
    for t in trials:
        if isinstance(t, ItemTrial):
            seconds += 60.0 if t.item.type == "free_text" else 10.0
            continue
        plan = study.design_of(study.block(t.block))
        iti = plan.iti_s if not isinstance(plan.iti_s, tuple) else sum(plan.iti_s) / 2
        seconds += max(4.0, 3 * facts[str(t.stimulus.file)]["duration_s"]) + 3.0 + plan.fixation.duration_s + iti
    if study.break_every:
        seconds += 60 * (len(trials) // study.break_every)
    return int(5 * np.ceil(seconds / 300))


def consent_text(study, trials, facts: dict) -> tuple:
    """The consent form filled with the study's values and with what the session itself
    gives: the counts by kind (``n_animations``, ``n_questions``, ``n_typed``;
    ``n_stimuli``, every trial, for earlier forms), ``duration_minutes``, the
    ``task_summary`` sentence that names them (:func:`studies.texts.task_summary`) and,
    when ``consent_values`` has no ``study``, the study's title.

    Parameters
    ----------
    study : studies.config.Study
        The study: its ``consent_form`` and ``consent_values``.
    trials : list
        The session's trials.
    facts : dict
        Video file -> its facts, as for :func:`estimated_minutes`.

    Returns
    -------
    (ConsentForm, str)
        The filled form and its text.
    """
    title = {"study": study_title(study)} if study_title(study) else {}   # consent_values' own study first
    form = load_form(study.consent_form).fill(**{**title, **{k: str(v) for k, v in study.consent_values.items()}})
    counts, minutes = consent_counts(trials), estimated_minutes(study, trials, facts)
    form = form.fill(**{k: str(v) for k, v in counts.items() if k != "conditional"}, duration_minutes=str(minutes),
                     task_summary=task_summary(study.texts, counts, minutes))
    return form, form.text()


@dataclass
class _Plan:
    """What this session will do, settled before the window opens."""

    pid: str
    session: int
    tsv: Path
    sidecar: Path
    trials: list
    done: set
    attempt: int


def _plan(study, registry, pid: str, resume: bool) -> _Plan:
    if resume:
        done_sessions = sessions_of(registry.data_dir, pid)
        if not done_sessions:
            raise ParameterError(f"participant {pid} has no session to resume in {registry.data_dir}")
        if not registry.has_consented(pid):
            raise ParameterError(f"participant {pid} has no consent record: cannot resume")
        session = done_sessions[-1]
    else:
        session = (sessions_of(registry.data_dir, pid) or [0])[-1] + 1
    tsv, sidecar = session_paths(registry.data_dir, pid, session, study.name)
    done, attempt = set(), 1
    if resume:
        if not tsv.exists():
            raise ParameterError(f"no session file to resume at {tsv}")
        rows = [] if header_torn(tsv) else read_rows(tsv)
        done = {int(r["trial_index"]) for r in rows}
        attempt = 1 + max([int(r["attempt"]) for r in rows] or [0])
    return _Plan(pid, session, tsv, sidecar, study.trials(pid, session), done, attempt)


def run_session(study_path, *, participant: str, data_dir, private_dir=None, key_file=None,
                experimenter: str = "", fullscreen: bool = False, screen: int | None = None, resume: bool = False,
                autopilot=None) -> SessionOutcome:
    """Run one session (see the module docstring); returns how it ended. ``autopilot`` is
    a plan (file or mapping) or an :class:`~studies.autopilot.Autopilot` that answers.
    A data folder that holds simulated sessions is refused before anything is written.

    Parameters
    ----------
    study_path : str or Path
        The study YAML (a built folder's ``study.yaml``).
    participant : str
        A participant id, or ``"new"`` for the next free one.
    data_dir : str or Path
        The study's BIDS data folder.
    private_dir : str or Path, optional
        Consent records and the identity store; ``DATA.private`` by default.
    key_file : str or Path, optional
        The identity store's key (kept outside both folders);
        ``~/.config/affectlab/identity.key``
        by default.
    experimenter : str, default ""
        Who runs the session, kept in the consent record.
    fullscreen : bool, default False
        Open the window full screen.
    screen : int, optional
        Which screen, 0 first; the study's by default.
    resume : bool, default False
        Continue the participant's last session.
    autopilot : dict or str or Path or Autopilot, optional
        A plan (file or mapping) or an :class:`~studies.autopilot.Autopilot` that answers.
    """
    from ..autopilot import Autopilot

    study = load_study(study_path)
    refuse_mixing(data_dir, simulated=False)
    registry = StudyRegistry(data_dir, private_dir, key_file, study=study.name)
    preflight.check_storage(registry)
    where = _Where(study.display.screen if screen is None else screen, fullscreen or study.display.fullscreen)
    where.screen_px = preflight.check_screen(where.index, None if where.fullscreen else study.display.size,
                                             study.source)
    facts = check_videos(study)  # a damaged stimulus stops here, before anyone is claimed
    design.check_against_videos(study, facts)
    pilot = autopilot if isinstance(autopilot, Autopilot) or autopilot is None else Autopilot(autopilot)
    if participant != "new":
        check_participant_allowed(study, participant)
    pid = registry.claim(participant)
    try:
        check_participant_allowed(study, pid)
        plan = _plan(study, registry, pid, resume)
        if pilot is not None:   # an observer plan answers as this participant (its id is known now)
            pilot.start(study.source, pid, plan.session)
        return _Session(study, registry, plan, facts, where, pilot, experimenter).run()
    finally:
        registry.release(pid)


@dataclass
class _Where:
    """Which screen, whether full screen, and that screen's size in pixels."""

    index: int
    fullscreen: bool
    screen_px: tuple = (0, 0)


class _Session:
    """One session's window and what happens in it, in order."""

    def __init__(self, study, registry, plan, facts, where, pilot, experimenter):
        self.study, self.registry, self.plan, self.facts = study, registry, plan, facts
        self.where, self.pilot, self.experimenter = where, pilot, experimenter
        self.form, self.consent = consent_text(study, plan.trials, facts)
        self.stimulus_size = stimulus_pixels(study.display, where.screen_px)
        self.writer, self.warnings, self.items, self.clock = None, [], None, {}
        self.balance = assign(study, plan.pid)   # the block order and list Study.trials used
        self.textures = TextureCache(decoded_frames)   # a stimulus shown again keeps its frames' textures

    def run(self) -> SessionOutcome:
        from psychopy import logging, visual

        logging.console.setLevel(logging.ERROR)
        display = self.study.display
        # checkTiming off: the window would measure its frame rate as it opens, and the session
        # measures it again just after (measure_refresh): the one measurement is given to the window
        win = visual.Window(tuple(display.size), fullscr=self.where.fullscreen, screen=self.where.index, units="pix",
                            color=[c / 127.5 - 1 for c in display.background], allowGUI=False, winType="pyglet",
                            checkTiming=False)
        try:
            clock = timing.SessionClock()
            check_layouts(win, self.study, self.stimulus_size, self.consent)
            measured = timing.measure_refresh(win, display.monitor.refresh_hz)
            timing.adopt_frame_rate(win, measured["measured_frame_rate_hz"])
            self.warnings = measured["warnings"] + timing.whole_frame_warnings(
                [f["fps"] for f in self.facts.values()], display.monitor.refresh_hz)
            for w in self.warnings:
                print(f"affectlab session: warning: {w}", file=sys.stderr)
            device = keyboard_device()
            pace = not measured["flips_wait_for_refresh"]
            screen = screens.Screen(win, self.pilot, display.monitor.refresh_hz, pace=pace, device=device, clock=clock)
            self.clock = {**clock.describe(), **device.describe(),
                          **({"autopilot_keys": "dispatched to the window (the keyboard device does not see "
                                                "them): timed when dispatched"} if self.pilot else {}),
                          "flips": ("paced to t0 + n / refresh_hz (they do not wait for the refresh)" if pace
                                    else "wait for the display's vertical blank")}
            if self.plan.tsv.exists():
                self.writer = SessionWriter.reopen(self.plan.tsv)
            elif not self._consent_and_create(screen, self._header(win, measured)):
                return SessionOutcome("refused", None, None, 0, None, self.warnings)
            self._blocks(screen)
            mark_completed(self.plan.sidecar, now_iso())   # a session without it was stopped part-way
            return self._outcome("completed")
        except SessionAborted:
            return self._outcome("aborted")
        finally:
            if self.writer:
                self.writer.close()
            release(win)   # the texts and sliders its screens shared
            win.close()

    def _outcome(self, status: str) -> SessionOutcome:
        tsv = self.plan.tsv
        return SessionOutcome(status, self.plan.pid, self.plan.session, self.writer.rows if self.writer else 0,
                              str(tsv) if tsv.exists() else None, self.warnings)

    def _consent_and_create(self, screen, header) -> bool:
        """Consent and fields; then, under the study lock, the consent record, identity and
        the session file (created exclusively). False when the participant does not agree."""
        if not screens.consent_screen(screen, self.consent):
            self.registry.record_refusal()
            return False
        fields = participant_fields(screen, self.study.texts)
        with self.registry.lock():
            self.registry.record_consent(self.plan.pid, self.form, experimenter=self.experimenter,
                                         age=fields["age"], gender=fields["gender"], identity=fields["identity"])
            self.writer = SessionWriter.create(self.plan.tsv, self.plan.sidecar, header)
        return True

    def _header(self, win, measured) -> dict:
        import motion_core

        from ..simulation import built_type

        study, plan, display = self.study, self.plan, self.study.display
        return {"study": study.name, "study_type": built_type(study.source), "study_version": study.version,
                "study_file": study.source.name,
                "seed": study.seed, "participant_id": plan.pid, "session": plan.session, SIMULATED_KEY: False,
                # a pilot's session is real (windows, timing) but no person answered it: said so
                AUTOPILOT_KEY: self.pilot.provenance() if self.pilot is not None else None,
                "started_utc": now_iso(), COMPLETED_KEY: None,
                "consent_form_version": self.form.version, "trials": len(plan.trials),
                "practice_trials": sum(t.practice for t in plan.trials),
                "software": {"affectlab": motion_core.__version__, "python": platform.python_version(),
                             "psychopy": __import__("psychopy").__version__, "numpy": np.__version__},
                "screen": {"index": self.where.index, "size": list(display.size), "fullscreen": bool(win._isFullScr),
                           "monitor": display.monitor.model_dump(), "screen_px": list(self.where.screen_px),
                           "pixels_per_degree": pixels_per_degree(display, self.where.screen_px),
                           "stimulus_size_px": list(self.stimulus_size), **measured},
                "clock": self.clock, "timing_warnings": list(self.warnings), "design": design_header(study),
                **_items_header(study), **header_entry(self.balance)}

    def _write(self, row: dict) -> None:
        """Append one answer with the session's fields; durable before it returns."""
        self.writer.write_row({**row, **session_fields(self.study, self.plan.pid, self.plan.session,
                                                       self.plan.attempt, self.balance)})

    def _item(self, screen, trial) -> None:
        """One questionnaire item (skipped, with no row, when its ``ask_if`` is not met)."""
        if self.items is None:   # what a resumed session had answered decides its ask_if and group
            self.items = ItemState.from_rows(read_rows(self.plan.tsv))
        row = ask_item(screen, trial, self.items, stimulus_size=self.stimulus_size,
                       progress=item_progress(trial, item_trials(self.plan.trials))
                       if self.study.progress else "")
        if row is not None:
            self._write(row)

    def _blocks(self, screen) -> None:
        """Instructions, practice, trials (with progress and breaks), questionnaire items
        and the debriefing."""
        study, plan = self.study, self.plan
        main = [t for t in plan.trials if isinstance(t, StimulusTrial) and not t.practice]
        current, since_break = None, 0
        # each block's timed-out trials are repeated after its last (when its design says so), read
        # from the session file: a resumed session repeats what its first run recorded
        for trial in design.with_repeats(plan.trials, study, lambda: read_rows(plan.tsv)):
            if trial.trial_index in plan.done:
                continue
            block = study.block(trial.block)
            if block.name != current:
                screens.message(screen, "instructions", part_heading(study, trial.block_index, first=current is None),
                                _instructions(study, block))
                current = block.name
            if isinstance(trial, ItemTrial):
                self._item(screen, trial)
                continue
            if study.break_every and since_break and since_break % study.break_every == 0 and not trial.practice:
                screens.message(screen, "break", study.texts.break_title, study.texts.break_text)
            view = design.TrialView(design.plan_trial(study, trial, plan.pid, plan.session), trial.repeat_of)
            frames, fps = self.textures.get(trial.stimulus.file, self.stimulus_size,
                                            stimulus_label(study, trial.stimulus.file))
            row = run_trial(screen, trial, block, frames, fps, stimulus_size=self.stimulus_size,
                            progress=_progress(study, trial, plan.trials, main), view=view)
            self._write(row)
            since_break += 0 if trial.practice else 1
            if trial.practice and _last_practice(trial, plan.trials):
                screens.message(screen, "practice_end", study.texts.practice_end_title, study.texts.practice_end_text)
        drops = timing.dropped_frames_summary(read_rows(plan.tsv))
        if drops["dropped_total"]:
            print(f"affectlab session: {drops['dropped_total']} dropped frames in {drops['trials_with_drops']} of "
                  f"{drops['trials']} trials (at most {drops['dropped_max']} in one)", file=sys.stderr)
        screens.message(screen, "debriefing", study.texts.debriefing_title, study.debriefing_text())
        screens.message(screen, "end", study.texts.end_title, study.texts.end_text)


def session_fields(study, pid: str, session: int, attempt: int, balance) -> dict:
    """The columns every row of a session carries: participant, session, attempt, the
    study's seed, the counterbalancing list and the software version (the lab's rows and
    the online server's, :mod:`studies.online.rows`).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    pid : str
        The participant id.
    session : int
        The session number.
    attempt : int
        The run of the session (1, then 2 after a resume, ...).
    balance : studies.counterbalance.Assignment or None
        :func:`studies.counterbalance.assign` of the participant.
    """
    import motion_core

    return {"participant_id": pid, "session": session, "attempt": attempt, "seed": study.seed,
            "counterbalance_list": list_cell(balance), "software_version": motion_core.__version__}


def design_header(study) -> dict:
    """Each stimulus block's trial design by block name, as the session header records it
    (:func:`studies.session.design.header`).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    """
    return design.header(study)


def _instructions(study, block) -> str:
    """A block's instructions; a stimulus block's default ones say what its trial design
    changes for the participant (:func:`studies.config.default_instructions`)."""
    return block.instruction_text() if block.type == "questionnaire" else block.instruction_text(study.design_of(block))


def _items_header(study) -> dict:
    """``{"items": {...}, "choice_blocks": {...}}`` describing the questionnaire items and
    the choice blocks' choices (none: left out)."""
    items, choices = item_descriptions(study.blocks), choice_blocks(study.blocks)
    return {**({"items": items} if items else {}), **({"choice_blocks": choices} if choices else {})}


def participant_fields(screen, texts: Texts | None = None) -> dict:
    """Gender and age (mandatory, validated), then the optional fields of Appendix B.1,
    each typed into its own screen and confirmed with Return, each under its label.

    Parameters
    ----------
    screen : studies.session.screens.Screen
        The session's window, keyboard and autopilot.
    texts : studies.texts.Texts, optional
        The study's texts: ``fields`` (a label per field) and ``field_hint``; the defaults
        when omitted.
    """
    texts = texts or Texts()
    labels = texts.fields
    gender = screens.choose_field(screen, "gender", labels.gender, GENDERS)
    age = screens.type_field(screen, "age", labels.age, validate=check_age, max_length=3)
    identity = {name: screens.type_field(screen, name, getattr(labels, name), hint=texts.field_hint)
                for name in IDENTIFYING_FIELDS}
    return {"gender": gender, "age": age, "identity": identity}


def _progress(study, trial, trials, main) -> str:
    if not study.progress:
        return ""
    if trial.practice:
        block_practice = [t for t in trials if t.practice and t.block == trial.block]
        return f"Practice trial {block_practice.index(trial) + 1} of {len(block_practice)}"
    if getattr(trial, "repeat_of", None) is not None:   # a timed-out trial shown again
        return f"Trial {main.index(trials[trial.repeat_of]) + 1} of {len(main)}, again"
    return f"Trial {main.index(trial) + 1} of {len(main)}"


def _last_practice(trial, trials) -> bool:
    following = trials[trial.trial_index + 1:]
    return not following or not following[0].practice


def check_layouts(win, study, stimulus_size, consent) -> list:
    """Lay out every screen type of this study once, with the study's texts, before a
    participant sees any; raises :class:`~studies.session.layout.LayoutError` for one that
    does not fit. The pages are measured, not made (:class:`~studies.session.layout.measuring`):
    the same boxes, from text sizes measured once per process.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    study : studies.config.Study
        The study.
    stimulus_size : (int, int)
        The stimulus's width and height in pixels (media are fitted into it).
    consent : str
        The filled consent form's text.

    Returns
    -------
    list of studies.session.layout.Page
        The pages laid out (each checked).
    """
    with measuring():
        return [page.check() for page in _layout_pages(win, study, stimulus_size, consent)]


def _layout_pages(win, study, stimulus_size, consent) -> list:
    from .trial import trial_page

    texts, labels = study.texts, study.texts.fields
    pages = [screens.consent_page(win, p, k + 1, 2) for k, p in enumerate(screens.consent_pages(win, consent))]
    pages += [screens.choice_field_page(win, labels.gender, GENDERS, 0, "Press the number of your answer first."),
              screens.text_field_page(win, labels.age, "34", "age must be a whole number")]
    pages += [screens.text_field_page(win, getattr(labels, name), "x" * 40, hint=texts.field_hint)
              for name in IDENTIFYING_FIELDS]
    pages += [screens.message_page(win, "instructions", part_heading(study, k, first=k == 0),
                                  _instructions(study, b))
              for k, b in enumerate(study.blocks)]
    pages += [screens.message_page(win, "break", texts.break_title, texts.break_text),
              screens.message_page(win, "practice_end", texts.practice_end_title, texts.practice_end_text),
              screens.message_page(win, "debriefing", texts.debriefing_title, study.debriefing_text()),
              screens.message_page(win, "end", texts.end_title, texts.end_text)]
    pages += [trial_page(win, b, b.question.replace("{class}", b.stimuli[0].cls), stimulus_size, "Trial 20 of 52")
              for b in study.blocks if b.type != "questionnaire"]
    return pages + layout_pages(win, study, stimulus_size)
