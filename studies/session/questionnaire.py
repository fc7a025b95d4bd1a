"""Questionnaire items on screen (items are defined in :mod:`studies.session.items`).

Each item is one :class:`~studies.session.layout.Page`: progress, the item's media (an
image, or a video that loops), the question, then what answers it: the options side by
side (number keys or a click), the scale's labelled points and a slider (number keys,
arrows or the mouse), or a typed field (any letters; Backspace deletes). Return
confirms; until then the answer can change. An item with a description or an example
first gets a screen of its own with them. :func:`ask_item` returns the row the session
file records, or None for an item whose ``ask_if`` is not met (it is not asked).
"""
from __future__ import annotations

import time

from consent.registry import now_iso
from motion_core.errors import ParameterError

from .items import ItemState, item_row
from .trials import ItemTrial
from .layout import Page
from .media import load_media, media_size
from .trial import Answer, answer_timing

CLICK_PAD = 6    # pixels around an option that still count as a click on it


class Media:
    """An item's image or looping video, drawn into its page's ``stimulus`` element."""

    def __init__(self, path, box):
        self.frames, self.fps = load_media(path, box) if path else ([], 0.0)
        self.size = self.frames[0].size if self.frames else None
        self.onset = time.perf_counter()

    def show(self, page: Page) -> None:
        """Put the frame due now (a looping video's, by the time since onset) into
        ``page``'s ``media`` element; nothing without media.

        Parameters
        ----------
        page : Page
            The item's page, with a ``media`` image element.
        """
        if not self.frames:
            return
        k = int((time.perf_counter() - self.onset) * self.fps) % len(self.frames) if self.fps else 0
        if getattr(self, "_shown", None) != (id(page), k):
            page.get("media").image = self.frames[k]
            self._shown = (id(page), k)

    @property
    def n_frames(self) -> int:
        return len(self.frames) if self.fps else 0


# -- pages -----------------------------------------------------------------------------------
def description_page(win, item, example_size) -> Page:
    """The screen before an item with a description or an example.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    item : _Item
        The item: its question, ``description`` and ``example``.
    example_size : (int, int) or None
        The example's image or video size in pixels; None without one.
    """
    page = Page(win, "item description")
    page.footer("keys", "Space: continue to the question")
    page.text("heading", "Before the next question:", scale=0.7, colour="grey")
    page.text("title", item.question, scale=1.1, bold=True)
    if item.description:
        page.text("description", item.description, scale=0.9)
    if item.example and item.example.text:
        page.text("example_text", "Example: " + item.example.text, scale=0.85, colour="lightblue")
    if example_size:
        page.image("media", example_size)
    return page


def _keys_text(item) -> str:
    if item.typed or item.type == "number":
        return "Type your answer     Backspace: delete     Return: confirm"
    if item.type in ("choice", "yes_no"):
        how = f"Keys 1-{len(item.choices)}{' (or Y/N)' if item.type == 'yes_no' else ''} or a click: choose"
    elif item.scale.key_of():
        keys = "1-9 and 0 (= 10)" if item.scale.max == 10 else f"{item.scale.min}-{item.scale.max}"
        how = f"Keys {keys} or the mouse: rate"
    else:
        how = "Left/Right arrows or the mouse: rate"
    return f"{how}     Return: confirm"


def _slider_labels(scale) -> list:
    """Tick labels: every value on short scales, about ten evenly spaced on long ones."""
    values = scale.values()
    step = max(1, -(-len(values) // 11))
    return [str(v) if (v - scale.min) % step == 0 or v == scale.max else "" for v in values]


def item_page(win, item, *, media_size=None, progress: str = "", value: str = "", error: str = "") -> Page:
    """An item's screen (see the module docstring); ``value`` is the typed text so far.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    item : _Item
        The item shown.
    media_size : (int, int), optional
        The item's image or video size in pixels; no media element when omitted.
    progress : str, default ""
        The progress line (:func:`item_progress`).
    value : str, default ""
        The text typed so far (typed items).
    error : str, default ""
        Why the last answer was refused, shown in red.
    """
    page = Page(win, f"{item.type} item")
    page.footer("keys", _keys_text(item))
    page.text("progress", progress or " ", scale=0.7, colour="grey")
    if media_size:
        page.image("media", media_size)
    page.text("question", item.question)
    if item.type in ("choice", "yes_no"):
        page.row([f"option{k}" for k in range(len(item.choices))],
                 [f"{k}: {c}" for k, c in enumerate(item.choices, start=1)], scale=0.95)
    elif item.type in ("rating", "agreement"):
        page.text("labels", item.scale.anchors(), scale=0.8)
        page.slider("slider", item.scale.values(), labels=_slider_labels(item.scale))
    else:
        limit = f" ({len(value)} of {item.max_length} characters)" if item.typed else ""
        page.text("value", value + "_", scale=1.0 if item.typed else 1.2, colour="yellow")
        page.text("count", limit or " ", scale=0.7, colour="grey")
    if not (item.typed or item.type == "number"):
        page.text("answer", "Your answer: 10 (Return to confirm)", scale=0.8, colour="yellow")
    page.text("error", error or " ", scale=0.8, colour="orange")
    return page


def _options(page, item) -> dict:
    """Option label -> its box on the page (what a click selects)."""
    boxes = page.boxes()
    return {c: boxes[f"option{k}"] for k, c in enumerate(item.choices)}


# -- asking ------------------------------------------------------------------------------------
class _Choosing:
    """Keys, clicks and the slider of a choice or rating item, into an :class:`Answer`
    whose ``key`` is the answer's value as text (a choice's number)."""

    def __init__(self, screen, page, item, answer: Answer):
        from psychopy import event

        self.item, self.answer, self.page = item, answer, page
        self.mouse = event.Mouse(win=screen.win)
        self.was_pressed = True     # a button still held from the previous screen is no click
        self.slider = page.get("slider") if item.type in ("rating", "agreement") else None
        if self.slider is None:
            self.keys = {str(k): str(k) for k in range(1, len(item.choices) + 1)}
            if item.type == "yes_no":
                self.keys.update(y="1", n="2")
        else:
            self.keys = {key: str(v) for v, key in item.scale.key_of().items()}

    def value(self):
        if self.answer.key is None:
            return None
        return self.item.choices[int(self.answer.key) - 1] if self.slider is None else int(self.answer.key)

    def handle(self, key) -> None:
        if key in self.keys:
            self._set(self.keys[key], "keyboard")
        elif self.slider is not None and key in ("left", "right") and not self.keys:
            scale = self.item.scale
            now = scale.midpoint if self.answer.key is None else int(self.answer.key) + (1 if key == "right" else -1)
            self._set(str(min(max(now, scale.min), scale.max)), "keyboard")

    def poll(self) -> None:
        if self.slider is not None:
            rated = self.slider.getRating()
            if rated is not None and str(int(rated)) != self.answer.key:
                self.answer.set(str(int(rated)), "mouse")
            return
        pressed = bool(self.mouse.getPressed()[0])
        if pressed and not self.was_pressed:
            x, y = (float(v) for v in self.mouse.getPos())
            for k, b in enumerate(_options(self.page, self.item).values()):
                if b.left - CLICK_PAD <= x <= b.right + CLICK_PAD and b.bottom - CLICK_PAD <= y <= b.top + CLICK_PAD:
                    self._set(str(k + 1), "mouse")
        self.was_pressed = pressed

    def _set(self, key, source) -> None:
        self.answer.set(key, source)
        if self.slider is not None:
            self.slider.rating = int(key)   # the marker follows the keys
        else:
            for k in range(len(self.item.choices)):
                self.page.get(f"option{k}").color = "yellow" if str(k + 1) == key else "white"


def _autopilot_info(item, page, trial) -> dict:
    info = {"trial_index": trial.trial_index, "item_type": item.type}
    if item.type in ("choice", "yes_no"):
        info["choices"] = list(item.choices)
        info["keys"] = [str(k) for k in range(1, len(item.choices) + 1)]
        info["targets"] = {c: ((b.left + b.right) / 2, (b.bottom + b.top) / 2) for c, b in _options(page, item).items()}
    elif item.type in ("rating", "agreement"):
        info.update(values=[str(v) for v in item.scale.values()],
                    key_of={str(v): k for v, k in item.scale.key_of().items()}, slider=page.get("slider"),
                    arrows=not item.scale.key_of(), midpoint=item.scale.midpoint)
    return info


def ask_item(screen, trial: ItemTrial, state: ItemState, *, stimulus_size, progress: str = "") -> dict | None:
    """Show the trial's item until its answer is confirmed; returns the session file's row
    (without the participant and session fields), or None when ``ask_if`` skips it.

    Parameters
    ----------
    screen : studies.session.screens.Screen
        The session's window, keyboard and autopilot.
    trial : ItemTrial
        The item trial.
    state : ItemState
        The session's answers so far (``ask_if``, groups); the answer is recorded in it.
    stimulus_size : (int, int)
        The stimulus's width and height in pixels (media are fitted into it).
    progress : str, default ""
        The progress line (:func:`item_progress`).
    """
    item = trial.item
    if not state.asked(item):
        return None
    if item.description or item.example:
        _describe(screen, item, stimulus_size)
    media = Media(item.media, stimulus_size)
    win = screen.win
    win.frameIntervals, win.recordFrameIntervals = [], True
    onset_utc, answer = now_iso(), Answer(time.perf_counter())
    if item.typed or item.type == "number":
        value = _typed(screen, trial, item, media, progress, answer)
    else:
        value = _chosen(screen, trial, item, media, progress, answer)
    win.recordFrameIntervals = False
    row = item_row(trial, value, state)
    timing = answer_timing(answer, onset_utc, media.fps, media.n_frames, screen.refresh_hz,
                           [1000 * i for i in win.frameIntervals])
    if item.typed or item.type == "number":
        timing["response_key"] = "n/a"
    return {**row, **timing}


def _describe(screen, item, stimulus_size) -> None:
    example = Media(item.example.media if item.example else None, stimulus_size)
    page = description_page(screen.win, item, example.size)
    screen.begin("item_description", item_id=item.id)
    while not any(k == "space" for k, _ in screen.keys()):
        example.show(page)
        page.draw()
        screen.flip()


def _chosen(screen, trial, item, media, progress, answer):
    page = item_page(screen.win, item, media_size=media.size, progress=progress)
    choosing = _Choosing(screen, page, item, answer)
    screen.begin("item", **_autopilot_info(item, page, trial))
    text, error = page.get("answer"), page.get("error")
    while True:
        choosing.poll()   # the mouse first: a click the last frame drew is in before a Return
        for key, _ in screen.keys():
            if key == "return" and answer.key is not None:
                return choosing.value()
            if key == "return":
                error.text = "Choose an answer first."
            choosing.handle(key)
        shown = choosing.value()
        text.text = f"Your answer: {shown} (Return to confirm)" if shown is not None else " "
        media.show(page)
        page.draw()
        screen.flip()


def _typed(screen, trial, item, media, progress, answer):
    """A typed answer; characters and keys are taken in the order typed (as
    :func:`studies.session.screens.type_field` does), so a Return ends the answer exactly
    where it was pressed."""
    value, error = "", ""
    page = item_page(screen.win, item, media_size=media.size, progress=progress)
    screen.begin("item", **_autopilot_info(item, page, trial))
    limit = item.max_length if item.typed else 32
    answer.source = "keyboard"
    while True:
        screen.keys()   # Escape aborts; the rest comes through typing()
        changed = False
        for kind, text in screen.typing():
            if kind == "text":
                value, changed = (value + text)[:limit], True
                answer.first_rt = answer.first_rt or time.perf_counter() - answer.onset
            elif text == "backspace" and value:
                value, changed = value[:-1], True
                answer.changes += 1          # a correction
            elif text == "return":
                try:
                    item.response(value)
                    return value
                except ParameterError as exc:
                    error, changed = str(exc), True
        if changed:
            page = item_page(screen.win, item, media_size=media.size, progress=progress, value=value, error=error)
        media.show(page)
        page.draw()
        screen.flip()


def item_progress(trial: ItemTrial, trials: list) -> str:
    """``Question 3 of 18`` within the trial's block among the item ``trials`` (a
    follow-up shares its item's number).

    Parameters
    ----------
    trial : ItemTrial
        The trial shown.
    trials : list of ItemTrial
        The session's item trials.
    """
    block = [t for t in trials if t.block == trial.block and not t.item.id.endswith(".follow_up")]
    position = sum(1 for t in block if t.trial_index <= trial.trial_index)
    return f"Question {position} of {len(block)}"


def layout_pages(win, study, stimulus_size) -> list:
    """Every item screen of ``study`` at its fullest (the longest typed text, an answer
    and an error shown), and every description screen, for the layout check.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    study : studies.config.Study
        The study.
    stimulus_size : (int, int)
        The stimulus's width and height in pixels (media are fitted into it).
    """
    pages = []
    for block in study.blocks:
        if block.type != "questionnaire":
            continue
        for item in block.expanded():
            size = media_size(item.media, stimulus_size) if item.media else None
            value = ("wwww " * 400)[:item.max_length] if item.typed else "12345" if item.type == "number" else ""
            pages.append(item_page(win, item, media_size=size, progress="Question 20 of 52", value=value,
                                   error="please type a number from 0 to 1000"))
            if item.description or item.example:
                example = item.example.media if item.example else None
                pages.append(description_page(win, item, media_size(example, stimulus_size) if example else None))
    return pages
