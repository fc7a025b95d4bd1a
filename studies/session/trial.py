"""One trial: the stimulus loops until an answer is confirmed with Return.

The answer can be set and changed with number keys, the arrow keys (wide scales: the
first press sets the midpoint) or the mouse slider; :class:`Answer` keeps what was chosen,
how and when, and :func:`run_trial` returns the row the session file records.

Timing is flip-locked: the onset is the time of the first flip that shows the stimulus;
each flip shows the stimulus frame planned for the refresh it is due on
(:func:`studies.session.timing.planned_frame`), and a late flip's repeated and skipped
frames are counted; reaction times are the keyboard device's time of the key (or the
mouse's press) minus the onset flip's.
"""
from __future__ import annotations

import statistics
import time

from consent.registry import now_iso

from .keys import last_click_time
from .layout import Page
from .timing import FrameLog, planned_frame
from .trials import StimulusTrial

DROPPED_FRAME = 1.5   # an interval over 1.5 frame periods counts as a dropped frame


class Answer:
    """The participant's current answer in one trial.

    Parameters
    ----------
    onset : float
        The screen's onset, on ``clock``.
    clock : callable, default time.perf_counter
        The clock answers are timed on when no time is given.
    """

    def __init__(self, onset: float, clock=time.perf_counter):
        self.onset, self.clock = onset, clock
        self.key: str | None = None
        self.source = ""
        self.first_rt: float | None = None
        self.changes = 0
        self.confirmed: float | None = None   # when it was confirmed, on the same clock
        self.given = onset   # when the current answer was given

    def set(self, key: str, source: str, t: float | None = None) -> None:
        """Take ``key`` as the current answer, counting a change of an earlier one and the
        time to the first.

        Parameters
        ----------
        key : str
            The answer's key (a choice's number, a rating).
        source : str
            How it was given: ``"keyboard"`` or ``"mouse"``.
        t : float, optional
            When it was given (the key's or the click's own time); now by default.
        """
        if self.key is not None and key != self.key:
            self.changes += 1
        self.key, self.source = key, source
        self.given = self.clock() if t is None else t
        if self.first_rt is None:
            self.first_rt = self.given - self.onset

    def confirm(self, t: float | None = None) -> None:
        """The answer is confirmed at ``t`` (the Return key's time); now by default.

        Parameters
        ----------
        t : float, optional
            When it was confirmed.
        """
        self.confirmed = self.clock() if t is None else t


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
    """Show one trial until its answer is confirmed (or its deadline passes); returns the
    session file's row.

    Parameters
    ----------
    screen : studies.session.screens.Screen
        The session's window, keyboard and autopilot.
    trial : StimulusTrial
        The trial.
    block : studies.config.ChoiceBlock or studies.config.RatingBlock
        Its block.
    frames : list of PIL.Image.Image or FrameTextures
        The stimulus's decoded frames, looped; or their textures, made once per session
        (:class:`FrameTextures`).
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
    image, answer_text = page.get("stimulus"), page.get("answer", change=False)
    slider = page.get("slider") if block.type == "rating" else None
    allowed = block.keys()
    win = screen.win
    # every frame's texture made before the screen begins (the autopilot times its keys from then)
    shown = frames.stims(win, image) if isinstance(frames, FrameTextures) else frame_stims(win, image, frames)
    page.put("stimulus", shown[0])   # the page's own draws (the lead-in's unseen one) show the first frame
    texts = AnswerTexts(win, answer_text, [f"Your answer: {_value(block, k)} (Return to confirm)"
                                           for k in (block.values() or allowed)])
    view.lead_in(screen, len(frames) / fps, page.draw, image.pos)   # design: the blank interval, the fixation
    screen.begin("trial", trial_index=trial.trial_index, keys=allowed, slider=slider, values=block.values(),
                 arrows=not block.number_keys, midpoint=getattr(block, "midpoint", 0), **view.screen_info())
    win.frameIntervals = []
    win.recordFrameIntervals = True
    if screen.device is not None:
        screen.device.clear()   # keys of earlier screens
        screen.device.reset_on_flip(win)   # PsychoPy's own key rt counts from the onset flip
    log, answer, onset_utc, onset_pc = FrameLog(fps, screen.refresh_hz), None, None, None
    while True:
        # the design's times count from the onset flip (0 until it)
        elapsed = 0.0 if onset_pc is None else time.perf_counter() - onset_pc
        if view.timed_out(elapsed):   # design: no confirmed answer by the deadline
            win.recordFrameIntervals = False
            return {**_row(trial, block, answer, onset_utc, fps, len(frames), screen.refresh_hz,
                           [1000 * i for i in win.frameIntervals], log, screen.clock.of(answer.onset)),
                    **view.columns(timed_out=True)}
        taking = view.answers_taken(elapsed)   # design: minimum viewing time
        hidden = view.hidden(elapsed)          # design: answer line before, stimulus after its maximum
        frame = planned_frame(log.next_refresh(), fps, screen.refresh_hz)   # the frame due on the next refresh
        page.draw("stimulus", "answer", *hidden)
        if "stimulus" not in hidden:
            shown[frame % len(frames)].draw()
        texts.draw(f"Your answer: {_value(block, answer.key)} (Return to confirm)"
                   if answer is not None and answer.key is not None else " ")
        flipped = screen.flip()
        view.flipped()
        log.flipped(flipped, frame)
        if answer is None:   # the onset flip: the first that shows the stimulus
            onset_utc, answer = now_iso(), Answer(flipped, screen.clock.psychopy_now)
            onset_pc = time.perf_counter()
        if slider is not None and taking:
            rated = slider.getRating()
            if rated is not None and str(int(rated)) != answer.key:
                click = last_click_time()   # the press that set it, if it came after the last answer
                answer.set(str(int(rated)), "mouse", click if click > answer.given else flipped)
        for key, t in screen.timed_keys():
            if t < answer.onset:
                continue   # pressed before the stimulus was on the screen: not an answer to it
            if view.min_view_s > 0 and t - answer.onset < view.min_view_s:
                view.ignored(key)   # design: before the minimum viewing time, by the key's own time
                continue
            if key in allowed:
                answer.set(_step(block, answer, key) if not block.number_keys else key, "keyboard", t)
                if slider is not None:
                    slider.rating = int(answer.key)  # the marker follows the keys
            elif key == "return" and answer.key is not None:
                answer.confirm(t)
                win.recordFrameIntervals = False
                return {**_row(trial, block, answer, onset_utc, fps, len(frames), screen.refresh_hz,
                               [1000 * i for i in win.frameIntervals], log, screen.clock.of(answer.onset)),
                        **view.columns()}


class FrameTextures:
    """A stimulus's frames as ``ImageStim`` textures (:func:`frame_stims`), made once and
    shown by every trial of the session that shows the stimulus at that size: making them
    again (PsychoPy converts and uploads each picture) costs every trial milliseconds a
    frame. :class:`TextureCache` keeps them.

    Parameters
    ----------
    frames : list of PIL.Image.Image
        The decoded frames.
    """

    def __init__(self, frames):
        self.frames, self._stims = list(frames), None

    def __len__(self) -> int:
        return len(self.frames)

    def stims(self, win, image) -> list:
        """The frames' stimuli where ``image`` is (its size and position), made on first use.

        Parameters
        ----------
        win : psychopy.visual.Window
            The session window.
        image : psychopy.visual.ImageStim
            The page's stimulus element.
        """
        if self._stims is None:
            self._stims = frame_stims(win, image, self.frames)
        for stim in self._stims:
            if tuple(stim.pos) != tuple(image.pos):   # another page's layout: moved, the texture kept
                stim.pos = image.pos
        return self._stims

    @property
    def texels(self) -> int:
        """Pixels held, over every frame."""
        return sum(f.size[0] * f.size[1] for f in self.frames)


class TextureCache:
    """A session's :class:`FrameTextures` by video and size, the most recently shown kept
    up to :attr:`BUDGET` pixels in all (videos of hundreds of frames would otherwise fill
    the graphics memory over a long session).

    Parameters
    ----------
    load : callable
        ``load(path, size, label)`` returning ``(frames, fps)``
        (:func:`studies.session.media.decoded_frames`).
    """

    BUDGET = 16_000_000   # pixels: some 250 frames of 320x200; 64 MB as PsychoPy's 8-bit RGBA textures

    def __init__(self, load):
        self.load, self.kept = load, {}

    def get(self, path, size, label) -> tuple:
        """``(FrameTextures, fps)`` of the video ``path`` at ``size``; decoded on first use
        (``label`` names it in an error) or when it was let go.

        Parameters
        ----------
        path : str or Path
            The video.
        size : (int, int)
            Width and height, pixels.
        label : str
            How an error names the video.
        """
        key = (str(path), tuple(size))
        if key in self.kept:
            self.kept[key] = self.kept.pop(key)   # most recent last
            return self.kept[key]
        frames, fps = self.load(path, size, label)
        self.kept[key] = (FrameTextures(frames), fps)
        while sum(t.texels for t, _ in self.kept.values()) > self.BUDGET and len(self.kept) > 1:
            del self.kept[next(iter(self.kept))]   # the least recently shown
        return self.kept[key]


def frame_stims(win, image, frames) -> list:
    """One ``ImageStim`` per stimulus frame, where the page's ``image`` is: each frame's
    texture is made before the onset, because making one (PsychoPy converts and uploads
    the picture) takes milliseconds, too long to do between two refreshes.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    image : psychopy.visual.ImageStim
        The page's stimulus element (its size and position are used).
    frames : list of PIL.Image.Image
        The frames.
    """
    from psychopy import visual

    return [visual.ImageStim(win, image=f, size=image.size, units="pix", pos=image.pos) for f in frames]


class AnswerTexts:
    """The answer line's texts, laid out before the onset (laying out a new text takes
    PsychoPy milliseconds, too long between two refreshes); a wide scale's are laid out
    when first shown.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    like : psychopy.visual.TextStim
        The page's answer line (its place, size, colour and font are used).
    texts : list of str
        The texts laid out now (at most :attr:`AHEAD`).
    """

    AHEAD = 12

    def __init__(self, win, like, texts):
        from .layout import text_colour

        self.win, self.like, self.stims = win, like, {}
        # the line's style: its texts are the window's shared ones (the next trial of the block
        # shows the same), each at the line's place
        self.style = dict(height=like.height, wrapWidth=like.wrapWidth, bold=like.bold, alignText=like.alignText,
                          anchorHoriz=like.anchorHoriz, pos=tuple(float(v) for v in like.pos))
        self.colour = text_colour(like)
        for text in [" "] + list(texts)[:self.AHEAD]:
            self._stim(text)

    def _stim(self, text):
        from .layout import pooled_text

        if text not in self.stims:
            self.stims[text] = pooled_text(self.win, text, self.colour, **self.style)
        return self.stims[text]

    def draw(self, text: str) -> None:
        """Draw ``text`` where the answer line is.

        Parameters
        ----------
        text : str
            One of the texts (another is laid out now).
        """
        self._stim(text).draw()


def trial_fields(trial: StimulusTrial, block, key: str | None) -> dict:
    """A stimulus trial's columns besides its timing and design: the block, the trial, the
    stimulus (id, class, condition, regions), the question type and the response of the
    answer ``key`` (a choice's number key, a rating's value; None: no answer, n/a). The
    lab's row and an online row (:mod:`studies.online.rows`) are made by it.

    Parameters
    ----------
    trial : StimulusTrial
        The trial.
    block : studies.config.ChoiceBlock or studies.config.RatingBlock
        Its block.
    key : str or None
        The confirmed answer's key.
    """
    stim = trial.stimulus
    return {"block": block.name, "trial_index": trial.trial_index, "practice": trial.practice,
            "stimulus_id": stim.id, "class": stim.cls, "condition": stim.condition or "n/a",
            "regions": stim.regions or "n/a", "question_type": block.type,
            "response": _value(block, key) if key is not None else "n/a"}


def _row(trial, block, answer: Answer, onset_utc, fps, n_frames, refresh_hz, intervals, log, onset_s) -> dict:
    return {**trial_fields(trial, block, answer.key),
            **answer_timing(answer, onset_utc, fps, n_frames, refresh_hz, intervals, frames=log.counts(),
                            onset_s=onset_s)}


def answer_timing(answer: Answer, onset_utc, fps, n_frames, refresh_hz, intervals, *, frames=None,
                  onset_s=None) -> dict:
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
    frames : (int, int), optional
        Stimulus frames repeated and dropped (:meth:`~studies.session.timing.FrameLog.counts`);
        without them, dropped frames are the intervals over 1.5 refreshes, repeated n/a.
    onset_s : float, optional
        The onset flip's time on the session clock; n/a without it.
    """
    rt = (answer.clock() if answer.confirmed is None else answer.confirmed) - answer.onset
    intervals = intervals or [0.0]
    late = sum(i > DROPPED_FRAME * 1000 / refresh_hz for i in intervals)
    return {"response_source": answer.source, "response_key": answer.key, "rt_s": f"{rt:.4f}",
            "first_rt_s": f"{answer.first_rt:.4f}" if answer.first_rt is not None else "n/a",
            "changes": answer.changes, "loops_seen": int(rt * fps // n_frames) if n_frames else "n/a",
            "onset_utc": onset_utc, "confirmed_utc": now_iso(),
            "frame_interval_mean_ms": f"{statistics.fmean(intervals):.3f}",
            "frame_interval_sd_ms": f"{statistics.pstdev(intervals):.3f}",
            "onset_s": "n/a" if onset_s is None else f"{onset_s:.6f}",
            "repeated_frames": "n/a" if frames is None else frames[0],
            "dropped_frames": late if frames is None else frames[1]}
