"""Trial design: what happens around and within each stimulus trial, from the study YAML.

A study's ``design`` key gives the defaults and a block's own ``design`` key changes them
for that block, key by key (a block's ``fixation: {duration_s: 0.3}`` keeps the study's
look, size and colour)::

    design:                          # study level: every stimulus block
      fixation: {duration_s: 0.5, look: cross, size_px: 24, colour: [255, 255, 255]}
      iti_s: [0.5, 1.0]              # a blank screen before each trial: fixed s, or a range drawn per trial
      min_view_loops: 1              # or min_view_s: 2.0; keys before it are ignored
      deadline_s: 8.0                # no confirmed answer by then: the trial is timed out
      max_presentation_s: 4.0        # the stimulus disappears; answers taken until the deadline
      repeat_timed_out: true         # timed-out trials shown again at the end of their block

Each trial is, in order: the blank inter-trial interval, the fixation, then the stimulus
with the question. The interval starts once the trial is ready (its stimulus loaded, its
screen drawn once unseen), so that it and the fixation last as planned; until then the
previous screen stays, as it did without an interval. The answer line (labels, slider, keys) appears only once answers are
taken; a key pressed before that is ignored and counted (``early_keys``). A trial not
confirmed by its deadline is recorded with ``timed_out`` true and no response; with
``repeat_timed_out`` it is shown once more after the last trial of its block, with a new
``trial_index`` (after every planned trial's) and ``repeat_of`` naming the trial it
repeats. A repeat that times out too is not repeated again, and practice trials are never
repeated. A range of ``iti_s`` is drawn per trial from the study's seed, the participant
and the session (as the trial order is), so a resumed session draws the same intervals.

The defaults (no fixation, no interval, no minimum, no deadline, no maximum) keep a trial
as it was: the stimulus loops until an answer is confirmed.

The session file records per trial the planned durations used (``fixation_s``, ``iti_s``,
``min_view_s``, ``deadline_s``, ``max_presentation_s``) and what the flips show happened
(``fixation_shown_s``, ``iti_shown_s``, ``answers_from_s``, ``stimulus_shown_s``).
:class:`TrialView` is what :func:`studies.session.trial.run_trial` asks during a trial.
"""
from __future__ import annotations

import hashlib
import time
from dataclasses import dataclass
from typing import Annotated, Literal

from pydantic import Field, field_validator

from motion_core.infrastructure.schema import Bool, ConfigModel

__all__ = ["Fixation", "TrialDesign", "TrialPlan", "TrialView", "check_against_videos", "check_design", "header",
           "merged", "plan_trial",
           "planned_columns", "with_repeats"]

Seconds = Annotated[float, Field(strict=True, ge=0, le=600)]
PositiveSeconds = Annotated[float, Field(strict=True, gt=0, le=3600)]
Channel = Annotated[int, Field(strict=True, ge=0, le=255)]


class Fixation(ConfigModel):
    """The fixation mark shown before each trial's stimulus, at the stimulus's centre."""

    duration_s: Seconds = 0.0
    """How long it is shown (0: no fixation)."""
    look: Literal["cross", "dot"] = "cross"
    """A cross (two bars) or a filled dot."""
    size_px: Annotated[int, Field(strict=True, ge=2, le=400)] = 24
    """The cross's width and height, or the dot's diameter, in pixels."""
    colour: tuple[Channel, Channel, Channel] = (255, 255, 255)
    """Its colour, red, green and blue 0-255."""


class TrialDesign(ConfigModel):
    """What happens around and within a stimulus trial (:mod:`studies.session.design`);
    the study's ``design`` is the default, a block's ``design`` changes it key by key."""

    fixation: Fixation = Fixation()
    """The fixation mark before each stimulus."""
    iti_s: Seconds | tuple[Seconds, Seconds] = 0.0
    """A blank screen before each trial: seconds, or [lo, hi] drawn per trial from the session's seed."""
    min_view_s: Seconds = 0.0
    """Seconds the stimulus is shown before an answer is taken (keys before it are ignored)."""
    min_view_loops: Annotated[int, Field(strict=True, ge=0, le=100)] = 0
    """Or: whole loops of the stimulus shown before an answer is taken."""
    deadline_s: PositiveSeconds | None = None
    """Seconds from the stimulus onset to confirm an answer; then the trial is timed out (null: no deadline)."""
    max_presentation_s: PositiveSeconds | None = None
    """The stimulus disappears after this many seconds; answers are still taken until the deadline."""
    repeat_timed_out: Bool = False
    """Show a timed-out trial once more at the end of its block (``repeat_of`` in the data)."""

    @field_validator("iti_s", mode="before")
    @classmethod
    def _seconds_or_range(cls, value):
        number = (int, float)
        if isinstance(value, bool) or not (isinstance(value, number) or (
                isinstance(value, (list, tuple)) and len(value) == 2
                and all(isinstance(v, number) and not isinstance(v, bool) for v in value))):
            raise ValueError(f"must be seconds (a number) or a range [lo, hi] of seconds; got {value!r}")
        if isinstance(value, (list, tuple)) and value[0] > value[1]:
            raise ValueError(f"a range must be [lo, hi] with lo <= hi; got {list(value)}")
        return value


def check_design(design: TrialDesign) -> TrialDesign:
    """Refuse a design whose keys contradict each other (checked on a block's design once
    the study's defaults are merged in: each may be fine alone).

    Parameters
    ----------
    design : TrialDesign
        A block's whole design.

    Raises
    ------
    ValueError
        Naming the keys, what they allow and what they were.
    """
    if design.min_view_s and design.min_view_loops:
        raise ValueError("min_view_loops: give min_view_s or min_view_loops, not both; got min_view_s "
                         f"{design.min_view_s} and min_view_loops {design.min_view_loops}")
    if design.deadline_s is not None and design.min_view_s >= design.deadline_s:
        raise ValueError(f"deadline_s: must be after min_view_s ({design.min_view_s} s); got {design.deadline_s}")
    if design.repeat_timed_out and design.deadline_s is None:
        raise ValueError("repeat_timed_out: needs a deadline_s (without one no trial times out); got no deadline_s")
    return design


def check_against_videos(study, facts: dict) -> None:
    """Refuse a block whose minimum viewing time in loops reaches its deadline for one of
    its stimuli (no answer could ever be taken), before a window opens.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    facts : dict
        Video file -> its facts (``duration_s``), as
        :func:`studies.session.media.check_videos` gives them.

    Raises
    ------
    ConfigError
        Naming the study file, the block's key, the stimulus and the durations.
    """
    from motion_core.errors import ConfigError

    for k, block in enumerate(study.blocks):
        if block.type == "questionnaire":
            continue
        design = study.design_of(block)
        if not design.min_view_loops or design.deadline_s is None:
            continue
        for stim in block.stimuli:
            seconds = design.min_view_loops * float(facts[str(stim.file)]["duration_s"])
            if seconds >= design.deadline_s:
                # the key where the deadline was given: the block's own design, else the study's
                own = block.design is not None and "deadline_s" in block.design.model_fields_set
                key = f"blocks[{k}].design" if own else "design"
                raise ConfigError(f"{key}.deadline_s: must be after min_view_loops "
                                  f"({design.min_view_loops} loop(s) of {stim.id} last {seconds:.2f} s); got "
                                  f"{design.deadline_s}", study.source)


def header(study) -> dict:
    """Each stimulus block's trial design, by block name, as the session header records it
    (``SessionInfo.design``; the runner's and simulate's alike).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    """
    return {b.name: study.design_of(b).model_dump(mode="json") for b in study.blocks if b.type != "questionnaire"}


def merged(study_design: TrialDesign, block_design: TrialDesign | None) -> TrialDesign:
    """The design of a block: the study's, with the keys the block's ``design`` gives
    replaced (a block's ``fixation`` changes only the fixation keys it gives), checked
    with :func:`check_design`.

    Parameters
    ----------
    study_design : TrialDesign
        The study's ``design``.
    block_design : TrialDesign or None
        The block's ``design``, if it has one.

    Raises
    ------
    ValueError
        If the two together are inconsistent (e.g. the study's ``min_view_s`` after the
        block's ``deadline_s``).
    """
    if block_design is None:
        return check_design(study_design)
    base = study_design.model_dump()
    for key, value in block_design.model_dump(exclude_unset=True).items():
        base[key] = {**base[key], **value} if isinstance(value, dict) else value
    return check_design(TrialDesign.model_validate(base))


@dataclass(frozen=True)
class TrialPlan:
    """The planned durations of one trial: its block's design with the ITI drawn."""

    design: TrialDesign
    iti_s: float

    @property
    def fixation(self) -> Fixation:
        return self.design.fixation


def _session_key(participant: str, session: int) -> int:
    # the same key as the trial order's (studies.config.Study.trials), taken independently
    return int.from_bytes(hashlib.sha256(f"{participant}/{session}".encode()).digest()[:8], "little")


def plan_trial(study, trial, participant: str, session: int) -> TrialPlan:
    """The planned durations of ``trial``: its block's design (:meth:`studies.config.Study.design_of`)
    with a range of ``iti_s`` drawn from the study's seed, the participant, the session
    and the trial's index (the same draw every time: a resumed session, the simulation).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    trial : studies.session.trials.StimulusTrial
        The trial.
    participant : str
        The participant id.
    session : int
        The session number.
    """
    import numpy as np

    design = study.design_of(study.block(trial.block))
    iti = design.iti_s
    if isinstance(iti, tuple):
        rng = np.random.default_rng([study.seed, _session_key(participant, session), 22, trial.trial_index])
        iti = round(float(rng.uniform(iti[0], iti[1])), 4)
    return TrialPlan(design, float(iti))


def _is_true(value) -> bool:
    return str(value).lower() == "true"


def with_repeats(trials, study, rows_of):
    """The session's trials in order, each block's repeats after its last trial: the
    timed-out trials of a block whose design says ``repeat_timed_out`` (not practice, not
    repeats), as :class:`~studies.session.trials.StimulusTrial` with ``repeat_of`` set and
    the next free ``trial_index``. A generator: the timed-out trials are read from
    ``rows_of()`` when the block's last trial is done, so a resumed session finds those
    its first run recorded and repeats them with the same indices.

    Parameters
    ----------
    trials : list
        The session's planned trials (:meth:`studies.config.Study.trials`).
    study : studies.config.Study
        The study (each block's design).
    rows_of : callable
        ``rows_of()`` gives the session's rows written so far (dicts with ``block``,
        ``trial_index``, ``timed_out``, ``repeat_of``).
    """
    from dataclasses import replace

    from .trials import StimulusTrial

    next_index = len(trials)
    for k, trial in enumerate(trials):
        yield trial
        last_of_block = k + 1 == len(trials) or trials[k + 1].block != trial.block
        if not last_of_block or not isinstance(trial, StimulusTrial):
            continue
        block = study.block(trial.block)
        if not study.design_of(block).repeat_timed_out:
            continue
        by_index = {t.trial_index: t for t in trials if t.block == trial.block and isinstance(t, StimulusTrial)}
        timed_out = sorted(int(r["trial_index"]) for r in rows_of()
                           if r.get("block") == block.name and _is_true(r.get("timed_out"))
                           and str(r.get("repeat_of", "n/a")) in ("n/a", "None", "")
                           and int(r["trial_index"]) in by_index and not by_index[int(r["trial_index"])].practice)
        for original in timed_out:
            yield replace(by_index[original], trial_index=next_index, repeat_of=original)
            next_index += 1


class TrialView:
    """One trial's design while it runs: the blank interval and the fixation before it,
    and what :func:`~studies.session.trial.run_trial` asks each frame (may answers be
    taken, is the stimulus shown, has the deadline passed), with the flip times that
    give the measured durations.

    Parameters
    ----------
    plan : TrialPlan or None
        The trial's planned durations; None: none of them (a trial as it always was).
    repeat_of : int, optional
        The trial index this trial repeats.
    """

    def __init__(self, plan: TrialPlan | None = None, repeat_of: int | None = None):
        self.plan = plan or TrialPlan(TrialDesign(), 0.0)
        self.repeat_of = repeat_of
        self.min_view_s = float(self.plan.design.min_view_s)
        self.iti_start = self.fixation_start = self.onset_flip = self.hidden_flip = None
        self.answers_from = None
        self.early_keys = 0
        self._showing = True
        self._refresh_hz = 60.0

    # -- before the stimulus -------------------------------------------------------------
    def lead_in(self, screen, loop_s: float, prepare=None, at=(0, 0)) -> None:
        """The blank interval, then the fixation; returns when the stimulus is due on the
        next flip. Keys pressed meanwhile are dropped (Escape still aborts).

        Parameters
        ----------
        screen : studies.session.screens.Screen
            The session's window, keyboard and autopilot.
        loop_s : float
            One loop of the stimulus, seconds (a ``min_view_loops`` becomes seconds).
        prepare : callable, optional
            Draws the trial screen once into the back buffer, cleared unseen: the first draw
            of its texts and image is slow (their textures are made), and would otherwise
            lengthen the fixation (or delay the onset) by a few hundred milliseconds.
        at : (float, float), default (0, 0)
            Where the fixation is centred, window pixels from the centre: the stimulus's
            centre, where the eyes are to be when it appears.
        """
        if self.plan.design.min_view_loops:
            self.min_view_s = self.plan.design.min_view_loops * float(loop_s)
        self._refresh_hz = screen.refresh_hz
        period = 1.0 / screen.refresh_hz
        fixation = self.plan.fixation
        mark = _fixation_mark(screen.win, fixation, at) if fixation.duration_s > 0 else None
        if prepare is not None and (mark is not None or self.plan.iti_s > 0):
            prepare()
            for stim in mark or ():
                stim.draw()
            screen.win.clearBuffer()
        if self.plan.iti_s > 0:   # the window is cleared to the background on every flip
            while True:
                screen.keys()
                screen.flip()
                now = time.perf_counter()
                if self.iti_start is None:
                    self.iti_start = now
                if now + period - self.iti_start >= self.plan.iti_s - period / 2:
                    break
        if mark is None:
            return
        while True:   # the last fixation flip is the one before the stimulus's, due at start + duration
            for stim in mark:
                stim.draw()
            screen.keys()
            screen.flip()
            now = time.perf_counter()
            if self.fixation_start is None:
                self.fixation_start = now
            if now + period - self.fixation_start >= fixation.duration_s - period / 2:
                return

    # -- during the stimulus ---------------------------------------------------------------
    # ``elapsed`` is the caller's time since the onset flip, when the stimulus appeared
    # (:func:`~studies.session.trial.run_trial` takes the onset on the flip); 0 before it
    def _on_screen(self, elapsed: float) -> float:
        return 0.0 if self.onset_flip is None else elapsed

    def answers_taken(self, elapsed: float) -> bool:
        """True once an answer may be given: the stimulus shown for the minimum viewing
        time (``min_view_s``, or ``min_view_loops`` loops in seconds).

        Parameters
        ----------
        elapsed : float
            Seconds since the stimulus onset.
        """
        shown = self._on_screen(elapsed)
        taken = self.min_view_s <= 0 or (self.onset_flip is not None and shown >= self.min_view_s)
        if taken and self.answers_from is None:
            self.answers_from = shown
        return taken

    def timed_out(self, elapsed: float) -> bool:
        """True once the deadline has passed with no confirmed answer.

        Parameters
        ----------
        elapsed : float
            Seconds since the stimulus onset.
        """
        deadline = self.plan.design.deadline_s
        return deadline is not None and self.onset_flip is not None and self._on_screen(elapsed) >= deadline

    def stimulus_visible(self, elapsed: float) -> bool:
        """False once the maximum presentation has passed (the next flip shows no stimulus).

        Parameters
        ----------
        elapsed : float
            Seconds since the stimulus onset.
        """
        limit = self.plan.design.max_presentation_s
        period = 1.0 / self._refresh_hz
        # drawn now, shown at the next flip, about a refresh on
        return limit is None or self._on_screen(elapsed) + period < limit - period / 2

    def hidden(self, elapsed: float) -> tuple:
        """The trial page's elements not drawn on this frame: the stimulus after its
        maximum presentation; the answer labels, slider and keys until answers are taken.

        Parameters
        ----------
        elapsed : float
            Seconds since the stimulus onset.
        """
        self._showing = self.stimulus_visible(elapsed)
        out = () if self._showing else ("stimulus",)
        return out if self.answers_taken(elapsed) else out + ("labels", "slider", "keys")

    def ignored(self, key: str) -> None:
        """Count a key pressed before answers are taken (it is not an answer).

        Parameters
        ----------
        key : str
            The key's name.
        """
        self.early_keys += 1

    def flipped(self) -> None:
        """Note a flip of the trial screen (its time gives the measured durations)."""
        now = time.perf_counter()
        if self.onset_flip is None:
            self.onset_flip = now
        if not self._showing and self.hidden_flip is None:
            self.hidden_flip = now

    def screen_info(self) -> dict:
        """What the autopilot is told of the trial: when answers are taken, the deadline and
        the trial a repeat repeats (an observer answers it as that trial)."""
        return {"answers_from_s": self.min_view_s, "deadline_s": self.plan.design.deadline_s,
                "repeat_of": self.repeat_of}

    # -- what the session file records -----------------------------------------------------
    def columns(self, *, timed_out: bool = False) -> dict:
        """The session file's design columns for this trial; a timed-out trial's answer
        columns are n/a (a key chosen but not confirmed is no answer).

        Parameters
        ----------
        timed_out : bool, default False
            The deadline passed with no confirmed answer.
        """
        design, end = self.plan.design, time.perf_counter()
        onset = self.onset_flip

        def span(start, stop):
            return f"{stop - start:.4f}" if start is not None and stop is not None else "n/a"

        out = {"fixation_s": design.fixation.duration_s, "iti_s": self.plan.iti_s,
               "min_view_s": f"{self.min_view_s:.4f}", "deadline_s": design.deadline_s,
               "max_presentation_s": design.max_presentation_s,
               "fixation_shown_s": span(self.fixation_start, onset),
               "iti_shown_s": span(self.iti_start, self.fixation_start or onset),
               "answers_from_s": f"{self.answers_from:.4f}" if self.answers_from is not None else "n/a",
               "stimulus_shown_s": span(onset, self.hidden_flip or end), "early_keys": self.early_keys,
               "timed_out": timed_out, "repeat_of": self.repeat_of}
        if timed_out:   # nothing was confirmed (a first key pressed, if any, keeps its first_rt_s)
            out.update(response="n/a", response_key="n/a", response_source="n/a", rt_s="n/a", confirmed_utc="n/a")
        return out


def _fixation_mark(win, fixation: Fixation, at) -> list:
    """The fixation's PsychoPy stimuli, centred at ``at``: two bars, or a filled circle."""
    from psychopy import visual

    colour, pos = [c / 127.5 - 1 for c in fixation.colour], tuple(float(v) for v in at)
    size = fixation.size_px
    if fixation.look == "dot":
        return [visual.Circle(win, radius=size / 2, edges=48, units="pix", pos=pos, fillColor=colour,
                              lineColor=colour)]
    bar = max(2, round(size / 8))
    return [visual.Rect(win, width=size, height=bar, units="pix", pos=pos, fillColor=colour, lineColor=colour),
            visual.Rect(win, width=bar, height=size, units="pix", pos=pos, fillColor=colour, lineColor=colour)]


def planned_columns(plan: TrialPlan, repeat_of: int | None = None, *, timed_out: bool = False,
                    min_view_s: float | None = None) -> dict:
    """The design columns of a trial no window showed (a simulated session): the planned
    durations, the measured ones n/a.

    Parameters
    ----------
    plan : TrialPlan
        The trial's planned durations.
    repeat_of : int, optional
        The trial index it repeats.
    timed_out : bool, default False
        Whether it timed out.
    min_view_s : float, optional
        The minimum viewing time in seconds (``min_view_loops`` times the loop); the
        design's ``min_view_s`` by default.
    """
    view = TrialView(plan, repeat_of)
    if min_view_s is not None:
        view.min_view_s = min_view_s
    out = view.columns(timed_out=timed_out)
    for key in ("fixation_shown_s", "iti_shown_s", "answers_from_s", "stimulus_shown_s", "early_keys"):
        out[key] = "n/a"
    if timed_out:   # a simulated participant who times out pressed no key at all
        out.update(first_rt_s="n/a", changes=0)
    return out
