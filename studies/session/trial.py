"""One trial: the stimulus loops until an answer is confirmed with Return.

The answer can be set and changed with number keys, the arrow keys (wide scales: the
first press sets the midpoint) or the mouse slider; :class:`Answer` keeps what was chosen,
how and when, and :func:`run_trial` returns the row the session file records.
"""
from __future__ import annotations

import statistics
import time

from consent.registry import now_iso

from .layout import Page
from .trials import StimulusTrial

DROPPED_FRAME = 1.5   # an interval over 1.5 frame periods counts as a dropped frame


class Answer:
    """The participant's current answer in one trial."""

    def __init__(self, onset: float):
        self.onset = onset
        self.key: str | None = None
        self.source = ""
        self.first_rt: float | None = None
        self.changes = 0

    def set(self, key: str, source: str) -> None:
        """Take ``key`` as the current answer, counting a change of an earlier one and the
        time to the first.

        Parameters
        ----------
        key : str
            The answer's key (a choice's number, a rating).
        source : str
            How it was given: ``"keyboard"`` or ``"mouse"``.
        """
        if self.key is not None and key != self.key:
            self.changes += 1
        self.key, self.source = key, source
        if self.first_rt is None:
            self.first_rt = time.perf_counter() - self.onset


def answer_labels(block) -> str:
    """The answer line under the question: a choice block's numbered choices, or a rating
    block's scale ends.

    Parameters
    ----------
    block : studies.config.ChoiceBlock or studies.config.RatingBlock
        The trial's block.
    """
    if block.type == "choice":
        return "     ".join(f"{k}: {c}" for k, c in zip(block.keys(), block.choices))
    return f"{block.scale.min} = {block.scale.low}   ...   {block.scale.max} = {block.scale.high}"


def answer_keys(block) -> str:
    """The footer: which keys choose or rate and confirm.

    Parameters
    ----------
    block : studies.config.ChoiceBlock or studies.config.RatingBlock
        The trial's block.
    """
    if block.type == "choice":
        how = f"Keys 1-{len(block.choices)}: choose"
    elif block.number_keys:
        how = f"Keys {block.scale.min}-{block.scale.max} or the mouse: rate"
    else:
        how = "Left/Right arrows or the mouse: rate"
    return f"{how}     Return: confirm (you can change your answer first)"


def trial_page(win, block, question: str, stimulus_size, progress: str) -> Page:
    """The trial screen: progress, stimulus, question, answer labels, slider (ratings),
    the current answer and the keys.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    block : studies.config.ChoiceBlock or studies.config.RatingBlock
        The trial's block.
    question : str
        The question, ``{class}`` filled in.
    stimulus_size : (int, int)
        The stimulus's width and height in pixels.
    progress : str
        The progress line.
    """
    page = Page(win, f"{block.type} trial")
    page.footer("keys", answer_keys(block))
    page.text("progress", progress or " ", scale=0.7, colour="grey")
    page.image("stimulus", stimulus_size)
    page.text("question", question)
    page.text("labels", answer_labels(block), scale=0.8)
    if block.type == "rating":
        page.slider("slider", range(block.scale.min, block.scale.max + 1))
    page.text("answer", "Your answer: 10 (not yet confirmed)", scale=0.8, colour="yellow")
    return page


def _value(block, key: str):
    return block.choices[int(key) - 1] if block.type == "choice" else int(key)


def _step(block, answer: Answer, key: str) -> str:
    """The answer after an arrow key on a wide scale: the first press sets the midpoint."""
    if answer.key is None:
        return str(block.midpoint)
    value = int(answer.key) + (1 if key == "right" else -1)
    return str(min(max(value, block.scale.min), block.scale.max))


def run_trial(screen, trial: StimulusTrial, block, frames, fps: float, *, stimulus_size, progress: str = "",
              view=None) -> dict:
    """Show one trial until its answer is confirmed; returns the session file's row.

    Parameters
    ----------
    screen : studies.session.screens.Screen
        The session's window, keyboard and autopilot.
    trial : StimulusTrial
        The trial.
    block : studies.config.ChoiceBlock or studies.config.RatingBlock
        Its block.
    frames : list of PIL.Image.Image
        The stimulus's decoded frames, looped.
    fps : float
        Their frame rate.
    stimulus_size : (int, int)
        The stimulus's width and height in pixels.
    progress : str, default ""
        The progress line.
    view : studies.session.design.TrialView, optional
        The trial's design (fixation, minimum viewing time, deadline, maximum
        presentation); none by default: the stimulus loops until an answer is confirmed.
    """
    from .design import TrialView

    view = view or TrialView(repeat_of=getattr(trial, "repeat_of", None))
    stim = trial.stimulus
    page = trial_page(screen.win, block, block.question.replace("{class}", stim.cls), stimulus_size, progress)
    image, answer_text = page.get("stimulus"), page.get("answer")
    slider = page.get("slider") if block.type == "rating" else None
    allowed = block.keys()
    image.image = frames[0]
    view.lead_in(screen, len(frames) / fps, page.draw, image.pos)   # design: the blank interval, the fixation
    screen.begin("trial", trial_index=trial.trial_index, keys=allowed, slider=slider, values=block.values(),
                 arrows=not block.number_keys, midpoint=getattr(block, "midpoint", 0), **view.screen_info())
    win = screen.win
    win.frameIntervals = []
    win.recordFrameIntervals = True
    onset, onset_utc = time.perf_counter(), now_iso()
    answer = Answer(onset)
    while True:
        elapsed = time.perf_counter() - onset
        frame = int(elapsed * fps)
        if view.timed_out(elapsed):   # design: no confirmed answer by the deadline
            win.recordFrameIntervals = False
            return {**_row(trial, block, answer, onset_utc, fps, len(frames), screen.refresh_hz,
                           [1000 * i for i in win.frameIntervals]), **view.columns(timed_out=True)}
        taking = view.answers_taken(elapsed)   # design: minimum viewing time
        image.image = frames[frame % len(frames)]
        if slider is not None and taking:
            rated = slider.getRating()
            if rated is not None and str(int(rated)) != answer.key:
                answer.set(str(int(rated)), "mouse")
        for key, _ in screen.keys():
            if not taking:
                view.ignored(key)
            elif key in allowed:
                answer.set(_step(block, answer, key) if not block.number_keys else key, "keyboard")
                if slider is not None:
                    slider.rating = int(answer.key)  # the marker follows the keys
            elif key == "return" and answer.key is not None:
                win.recordFrameIntervals = False
                return {**_row(trial, block, answer, onset_utc, fps, len(frames), screen.refresh_hz,
                               [1000 * i for i in win.frameIntervals]), **view.columns()}
        answer_text.text = (f"Your answer: {_value(block, answer.key)} (Return to confirm)"
                            if answer.key is not None else " ")
        page.draw(*view.hidden(elapsed))   # design: answer line, stimulus shown or not
        screen.flip()
        view.flipped()


def _row(trial, block, answer: Answer, onset_utc, fps, n_frames, refresh_hz, intervals) -> dict:
    stim = trial.stimulus
    return {"block": block.name, "trial_index": trial.trial_index, "practice": trial.practice,
            "stimulus_id": stim.id, "class": stim.cls, "condition": stim.condition or "n/a",
            "regions": stim.regions or "n/a", "question_type": block.type,
            "response": _value(block, answer.key) if answer.key is not None else "n/a",
            **answer_timing(answer, onset_utc, fps, n_frames, refresh_hz, intervals)}


def answer_timing(answer: Answer, onset_utc, fps, n_frames, refresh_hz, intervals) -> dict:
    """How an answer was given and the timing of its screen, as the session file records
    them (``n_frames`` 0: nothing looped, ``loops_seen`` is n/a).

    Parameters
    ----------
    answer : Answer
        The confirmed answer.
    onset_utc : str
        When the screen came up (ISO 8601, UTC).
    fps : float
        The stimulus's frame rate.
    n_frames : int
        Frames of the loop; 0 when nothing looped.
    refresh_hz : float
        The screen's refresh rate; an interval over 1.5 refreshes counts as a dropped frame.
    intervals : list of float
        The screen's frame intervals, ms.
    """
    rt = time.perf_counter() - answer.onset
    intervals = intervals or [0.0]
    return {"response_source": answer.source, "response_key": answer.key, "rt_s": f"{rt:.4f}",
            "first_rt_s": f"{answer.first_rt:.4f}" if answer.first_rt is not None else "n/a",
            "changes": answer.changes, "loops_seen": int(rt * fps // n_frames) if n_frames else "n/a",
            "onset_utc": onset_utc, "confirmed_utc": now_iso(),
            "frame_interval_mean_ms": f"{statistics.fmean(intervals):.3f}",
            "frame_interval_sd_ms": f"{statistics.pstdev(intervals):.3f}",
            "dropped_frames": sum(i > DROPPED_FRAME * 1000 / refresh_hz for i in intervals)}
