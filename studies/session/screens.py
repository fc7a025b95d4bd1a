"""The session's screens other than trials: consent, participant fields, instructions,
breaks, debriefing and the end. Each screen is a :class:`~studies.session.layout.Page`
built by a ``*_page`` function (which the layout tests call at every window size) and
shown by a loop that reads keys until the screen's answer is given.

Keys are read through :class:`Screen`, which also lets the autopilot inject presses and
typed text (tests, planning) along the path real keys take, gives a trial's keys their
device times (:mod:`studies.session.keys`), and paces flips to the display rate when
flips do not wait for the vertical blank (Xvfb).
"""
from __future__ import annotations

import math
import time

from motion_core.errors import AffectlabError, ParameterError

from .layout import Page

MAX_TYPED = 200


class SessionAborted(AffectlabError):
    """The experimenter pressed Escape; the session can be resumed."""


class Screen:
    """The window, key and text input (through the autopilot when there is one) and its
    flip.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    pilot : studies.autopilot.Autopilot or None
        The autopilot that answers, if any.
    refresh_hz : float, default 60.0
        The display's refresh rate.
    pace : bool, default True
        Pace flips to ``refresh_hz`` (:meth:`flip`): for a display whose flips do not wait
        for the vertical blank (``flips_wait_for_refresh`` of
        :func:`studies.session.timing.measure_refresh`).
    device : studies.session.keys.KeyDevice, optional
        Where a trial's keys get their times (:meth:`timed_keys`); the window's own
        event times without one.
    clock : studies.session.timing.SessionClock, optional
        The session clock (onsets are recorded on it); a new one by default.
    """

    def __init__(self, win, pilot, refresh_hz: float = 60.0, *, pace: bool = True, device=None, clock=None):
        from .timing import SessionClock

        self.win, self.pilot, self.refresh_hz = win, pilot, refresh_hz
        self.pace, self.device, self.clock = pace, device, clock or SessionClock()
        self._t0, self.tick = None, 0   # the pacing schedule: flip n at t0 + n / refresh_hz; the last flip's n
        self._stamps = []   # (name, window time) of the keys the last keys() call returned
        self._typed = []   # ("text", characters) and ("key", "return" | "backspace"), in the order typed
        self._carry = False   # typing given back by a text field, for the next text field
        win.winHandle.push_handlers(on_text=self._on_text, on_key_press=self._on_key)

    def _on_text(self, text):
        self._typed.append(("text", text))

    def _on_key(self, symbol, modifiers):
        from pyglet.window import key

        name = {key.RETURN: "return", key.ENTER: "return", key.BACKSPACE: "backspace"}.get(symbol)
        if name:
            self._typed.append(("key", name))
        # not handled here: PsychoPy's own handler sees every key too

    def begin(self, name: str, **info) -> None:
        """A new screen is up: what was typed for the one before is dropped (a Return that
        confirmed it must not land here), unless a text field gave typing back for this
        one; and the autopilot is told (no-op without one).

        Parameters
        ----------
        name : str
            The screen's name (told to the autopilot).
        **info : dict
            What the autopilot is told about the screen (its ``choices``).
        """
        if not (self._carry and name.startswith("field:")):
            self._typed.clear()
        self._carry = False
        if self.pilot:
            self.pilot.begin(name, **info)

    def keys(self):
        """Key presses since the last call, as ``(name, modifiers)``; Escape aborts."""
        from psychopy import event

        if self.pilot:
            self.pilot.tick(self.win)
        stamped = event.getKeys(modifiers=True, timeStamped=True)
        if any(k == "escape" for k, _, _ in stamped):
            raise SessionAborted("session aborted with Escape")
        self._stamps = [(k, t) for k, _, t in stamped]
        return [(k, mods) for k, mods, _ in stamped]

    def timed_keys(self):
        """Key presses since the last call, as ``(name, time)``: the keyboard device's
        time of each (PsychoPy's clock), or the window's when the device has none of it
        (see :mod:`studies.session.keys`); Escape aborts."""
        self.keys()
        if self.device is None:
            return list(self._stamps)
        # the autopilot's keys dispatched to the window never reach the device: no waiting for them
        wait = self.pilot is None or getattr(self.pilot, "xtest", None) is not None
        return [(k, self.device.stamp(k, t, wait=wait)) for k, t in self._stamps]

    def typing(self) -> list:
        """What was typed since the last call, in order: ``("text", characters)`` (any
        language; control characters dropped) and ``("key", "return" | "backspace")``."""
        events = [(k, "".join(c for c in v if c.isprintable()) if k == "text" else v) for k, v in self._typed]
        self._typed.clear()
        return events

    def unread(self, events) -> None:
        """Give typing back: what came after a field's Return belongs to the next field.

        Parameters
        ----------
        events : list of tuple
            Typing events, as :meth:`typing` gives them, put back before any new ones.
        """
        self._typed[:0] = events
        self._carry = True

    def flip(self):
        """Flip the window; returns the flip's time (PsychoPy's clock). Paced, flip n
        waits for ``t0 + n / refresh_hz``: an absolute schedule, so pacing error never
        accumulates; a flip called under half a period late goes at once as flip n
        (nothing to wait for on a display without vertical blank), one called later
        takes the next tick still ahead, as a missed vertical blank does."""
        if self.pace:
            from psychopy import logging

            period, now = 1.0 / self.refresh_hz, logging.defaultClock.getTime()
            if self._t0 is None:
                self._t0, self.tick = now, 0
            else:
                n = self.tick + 1
                if now - (self._t0 + n * period) > 0.5 * period:
                    n = math.ceil((now - self._t0) / period)
                self.tick = n
                wait = self._t0 + n * period - now
                if wait > 0:
                    time.sleep(wait)
        t = self.win.flip()
        if t is None:   # a window with waitBlanking off returns no time
            from psychopy import logging

            t = logging.defaultClock.getTime()
        return t


# -- consent -----------------------------------------------------------------------------
def consent_pages(win, form_text: str) -> list[str]:
    """The consent form split into pages that each fit the window above its footer; a
    heading always starts a page's block with its text, never ends a page alone. A page
    is its blocks joined by blank lines; a heading block starts with "# ".

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    form_text : str
        The filled consent form's text (Markdown).
    """
    # laying the form out takes hundreds of text layouts (seconds on a loaded machine); the
    # runner asks twice per session (the layout check, then the form) and a pilot's sessions
    # in one process the same form again: the pages depend only on the text and the window
    key = (form_text, tuple(int(v) for v in win.size), win.units)
    if key not in _PAGES:
        _PAGES[key] = _paginate(win, form_text)
    return list(_PAGES[key])


_PAGES: dict = {}


def _paginate(win, form_text: str) -> list[str]:
    pieces = [piece for block in _blocks(form_text) for piece in _fitting(win, block)]
    pages, current = [], []
    for piece in pieces:
        if current and _overflows(win, current + [piece]):
            carry = [current.pop()] if len(current) > 1 and current[-1].startswith("# ") else []
            pages.append(current)
            current = carry + [piece]
        else:
            current.append(piece)
    pages.append(current)
    return ["\n\n".join(p) for p in pages if p]


def _blocks(markdown_text: str) -> list[str]:
    """Paragraphs and headings (``# Title``) of a Markdown text, emphasis removed."""
    out = []
    for para in markdown_text.replace("\r\n", "\n").split("\n\n"):
        lines = [line for line in para.strip().splitlines()]
        while lines and lines[0].startswith("#"):      # a heading directly above its text
            out.append("# " + markdown_as_text(lines.pop(0)).strip())
        if lines:   # Markdown's soft line breaks join into one flowing paragraph
            out.append(" ".join(markdown_as_text("\n".join(lines)).split()))
    return [b for b in out if b.strip("# ")]


def _fitting(win, paragraph: str) -> list[str]:
    """A paragraph, split at line ends (then words) into pieces that each fit a page."""
    if not _overflows(win, [paragraph]):
        return [paragraph]
    parts = paragraph.split("\n") if "\n" in paragraph.strip() else paragraph.split(" ")
    if len(parts) < 2:
        return [paragraph]  # one unbreakable word: the page check will say so
    half = len(parts) // 2
    sep = "\n" if "\n" in paragraph.strip() else " "
    return _fitting(win, sep.join(parts[:half])) + _fitting(win, sep.join(parts[half:]))


def markdown_as_text(markdown_text: str) -> str:
    """Markdown headings and emphasis as plain text (PsychoPy draws plain text).

    Parameters
    ----------
    markdown_text : str
        Markdown.
    """
    lines = []
    for line in markdown_text.splitlines():
        stripped = line.lstrip("#").strip() if line.startswith("#") else line
        lines.append(stripped.replace("**", "").replace("__", ""))
    return "\n".join(lines)


def _overflows(win, blocks: list[str]) -> bool:
    # measured, not made: each piece's text is laid out once per window, not once per page tried
    return consent_page(win, "\n\n".join(blocks), 1, 2, measure=True).room() < 0


def consent_page(win, text: str, number: int, total: int, measure: bool = False) -> Page:
    """One page of the form: headings in bold, paragraphs left-aligned, the keys below.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    text : str
        The page's text (:func:`consent_pages`).
    number, total : int
        The page's number, from 1, and the number of pages; the last one takes 'I agree'.
    measure : bool, default False
        Only measure the page (:class:`~studies.session.layout.Page`): for the pagination.
    """
    last = number == total
    keys = ("A: I agree     D: I do not agree" if last else
            "Space or Right: next page     D: I do not agree")
    back = "     Left: previous page" if number > 1 else ""
    page = Page(win, "consent", measure=measure)
    page.footer("keys", f"Page {number} of {total}.   {keys}{back}")
    for k, block in enumerate(text.split("\n\n")):
        if block.startswith("# "):
            page.text(f"heading {k}", block[2:], scale=0.85, bold=True, align="left")
        else:
            page.text(f"text {k}", block, scale=0.75, align="left")
    return page


def consent_screen(screen: Screen, form_text: str) -> bool:
    """The consent form, page by page; 'I agree' (A) is taken only on the last page, after
    every page has been shown. 'I do not agree' (D) is taken on any page.

    Parameters
    ----------
    screen : Screen
        The session's window, keyboard and autopilot.
    form_text : str
        The filled consent form's text.
    """
    pages = consent_pages(screen.win, form_text)
    last, k, shown, built = len(pages) - 1, 0, set(), {}
    while True:
        if k not in built:
            built[k] = consent_page(screen.win, pages[k], k + 1, len(pages))
        for key, _ in screen.keys():
            if key == "d":
                return False
            if key == "a" and k == last and last in shown:
                return True
            if key in ("space", "right") and k < last:
                k += 1
                break   # show the next page before any further key counts
            if key == "left" and k > 0:
                k -= 1
                break
        if k not in built:
            continue
        built[k].draw()
        screen.flip()
        if k not in shown:
            shown.add(k)
            screen.begin("consent", page=k + 1, pages=len(pages))


# -- participant fields ------------------------------------------------------------------
def choice_field_page(win, prompt: str, options, selected: int | None, error: str = "") -> Page:
    """A participant field's screen of numbered options, the one chosen and an error shown.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    prompt : str
        The question.
    options : sequence of str
        The options, numbered from 1.
    selected : int or None
        Index of the option chosen so far; None before one is.
    error : str, default ""
        Why the last Return was refused.
    """
    page = Page(win, "fields")
    page.footer("keys", "Number key: choose     Return: confirm")
    page.text("prompt", prompt)
    page.text("options", "\n".join(f"{k}: {o}" for k, o in enumerate(options, start=1)), scale=0.9)
    page.text("value", f"Your answer: {options[selected]}" if selected is not None else " ", colour="yellow")
    if error:
        page.text("error", error, scale=0.8, colour="orange")
    return page


def choose_field(screen: Screen, name: str, prompt: str, options) -> str:
    """One of ``options`` by its number key, confirmed with Return (so a Return typed
    after the number cannot land on the next screen).

    Parameters
    ----------
    screen : Screen
        The session's window, keyboard and autopilot.
    name : str
        The field's name (the screen is ``field:<name>``).
    prompt : str
        The question.
    options : sequence of str
        The options, chosen by number key 1 to n.
    """
    screen.begin(f"field:{name}", choices=list(options))
    selected, error = None, ""
    page = choice_field_page(screen.win, prompt, options, selected)
    while True:
        for key, _ in screen.keys():
            if key.isdigit() and 1 <= int(key) <= len(options):
                selected, error = int(key) - 1, ""
                page = choice_field_page(screen.win, prompt, options, selected)
            elif key == "return":
                if selected is not None:
                    return options[selected]
                error = "Press the number of your answer first."
                page = choice_field_page(screen.win, prompt, options, selected, error)
        page.draw()
        screen.flip()


def text_field_page(win, prompt: str, value: str, error: str = "", *, hint="Return: confirm") -> Page:
    """A typed participant field's screen: the prompt, what was typed so far and an error.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    prompt : str
        The question.
    value : str
        What was typed so far.
    error : str, default ""
        Why the last answer was refused.
    hint : str, default "Return: confirm"
        The keys' last part in the footer.
    """
    page = Page(win, "fields")
    page.footer("keys", f"Type your answer     Backspace: delete     {hint}")
    page.text("prompt", prompt)
    page.text("value", value + "_", scale=1.2, colour="yellow")
    if error:
        page.text("error", error, scale=0.8, colour="orange")
    return page


def type_field(screen: Screen, name: str, prompt: str, *, validate=None, max_length: int = MAX_TYPED,
               hint: str = "Return: confirm") -> str:
    """Typed text (any letters) ended by Return; ``validate`` may raise ParameterError to
    ask again with its message. Characters and keys are taken in the order they were
    typed, so a fast typist's Return ends the field exactly where it was pressed.

    Parameters
    ----------
    screen : Screen
        The session's window, keyboard and autopilot.
    name : str
        The field's name (the screen is ``field:<name>``).
    prompt : str
        The question.
    validate : callable, optional
        ``validate(text)`` returning the value kept, or raising ParameterError to ask again.
    max_length : int, default MAX_TYPED
        Characters kept at most.
    hint : str, default "Return: confirm"
        The keys' last part in the footer.
    """
    screen.begin(f"field:{name}")
    value, error = "", ""
    page = text_field_page(screen.win, prompt, value, hint=hint)
    while True:
        screen.keys()   # Escape aborts; other keys come through typing()
        events, changed = screen.typing(), False
        for k, (kind, text) in enumerate(events):
            if kind == "text":
                value, changed = (value + text)[:max_length], True
            elif text == "backspace":
                value, changed = value[:-1], True
            else:  # Return
                try:
                    result = validate(value) if validate else value
                except ParameterError as exc:
                    value, error, changed = "", str(exc), True
                    screen.unread(events[k + 1:])
                    screen.begin(f"field:{name}")   # the autopilot types the field again
                    break
                screen.unread(events[k + 1:])
                return result
        if changed:
            page = text_field_page(screen.win, prompt, value, error, hint=hint)
        page.draw()
        screen.flip()


# -- messages ------------------------------------------------------------------------------
def message_page(win, name: str, title: str, text: str, keys: str = "Space: continue") -> Page:
    """A screen of text with a title and the keys to leave it.

    Parameters
    ----------
    win : psychopy.visual.Window
        The session window.
    name : str
        The page's name.
    title : str
        A bold heading; none when empty.
    text : str
        The message.
    keys : str, default "Space: continue"
        The footer.
    """
    page = Page(win, name)
    page.footer("keys", keys)
    if title:
        page.text("title", title, scale=1.2, bold=True)
    page.text("text", text, scale=0.95)
    return page


def message(screen: Screen, name: str, title: str, text: str) -> None:
    """A screen of text (instructions, a break, the debriefing, the end) left with Space.

    Parameters
    ----------
    screen : Screen
        The session's window, keyboard and autopilot.
    name : str
        The screen's name (told to the autopilot).
    title : str
        A bold heading; none when empty.
    text : str
        The message.
    """
    page = message_page(screen.win, name, title, text)
    screen.begin(name)
    while True:
        if any(k == "space" for k, _ in screen.keys()):
            return
        page.draw()
        screen.flip()
