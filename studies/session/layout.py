"""One layout rule for every session screen: elements stacked from the top, text wrapped
to the window, a footer at the bottom, and nothing overlapping.

A :class:`Page` places PsychoPy elements top to bottom with a gap between them; each
element's measured box (PsychoPy's ``boundingBox``) decides where the next one goes, so
text of any length pushes what follows down instead of running over it. The footer (the
keys to press) is anchored at the bottom margin. :meth:`Page.check` refuses a page whose
elements overlap each other or leave the window; the runner builds every screen type
before the first participant sees one, so a layout that does not fit stops the session
with one line instead of showing a broken screen.

What is slow to make is made once: a text's size is measured once per process (the
layout check only measures, :class:`measuring`); a window's pages share the ``TextStim``
of a text they show alike (:func:`pooled_text`) and its rating screens one ``Slider``,
reset for each; the runner lets them go with the window (:func:`release`).
"""
from __future__ import annotations

import weakref
from dataclasses import dataclass

from motion_core.errors import ParameterError

FONT = "DejaVu Sans"         # Debian's fonts-dejavu-core: one font for every screen
MARGIN = 24                  # pixels from the window's edges
GAP = 14                     # pixels between stacked elements
MAX_TEXT_WIDTH = 1100        # lines longer than this are hard to read


class LayoutError(ParameterError):
    """A screen does not fit the window; the message names the screen and the element."""


@dataclass(frozen=True)
class Box:
    """An element's rectangle in window pixels, origin at the centre, y up."""

    left: float
    bottom: float
    right: float
    top: float

    def overlaps(self, other: "Box") -> bool:
        """Whether this box and ``other`` share any area (touching edges do not).

        Parameters
        ----------
        other : Box
            Another element's box.
        """
        return (self.left < other.right and other.left < self.right
                and self.bottom < other.top and other.bottom < self.top)

    def inside(self, width: float, height: float) -> bool:
        """Whether the box lies within a window of ``width`` x ``height`` pixels centred on
        0 (half a pixel of rounding allowed).

        Parameters
        ----------
        width, height : float
            The window's size in pixels.
        """
        return (self.left >= -width / 2 - 0.5 and self.right <= width / 2 + 0.5
                and self.bottom >= -height / 2 - 0.5 and self.top <= height / 2 + 0.5)


def text_height(window_height: int, scale: float = 1.0) -> int:
    """Letter height in pixels for a window: readable on 800x600, not huge on 1920x1080.

    Parameters
    ----------
    window_height : int
        The window's height in pixels.
    scale : float, default 1.0
        Factor on the height (0.8 for a footer).
    """
    return int(round(max(16, min(30, window_height / 36)) * scale))


# (window size, text and its style) -> (width, height): a text's box depends only on its text,
# style and the window's size, so it is measured once per process (the layout check of every
# session in one process, and the consent pagination, ask the same again)
_SIZES: dict = {}
# window -> {(text, colour, style): TextStim}: texts made once per window and shared by its pages
# (laying out a PsychoPy text takes milliseconds; a session's pages repeat most of theirs); the
# runner empties it when the window closes (:func:`release`)
_POOL: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()
# window -> {slider arguments: Slider}: a session's rating screens share one slider (reset for
# each), making one takes PsychoPy a tenth of a second
_SLIDERS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()
_MEASURING: list = []   # non-empty: pages are made as with measure=True (:func:`measuring`)


def _text_stim(win, text, **style):
    from psychopy import visual

    return visual.TextStim(win, text=text, units="pix", font=FONT, **style)


def _style_key(text, style) -> tuple:
    return (text, *sorted(style.items()))


def _measured_size(win, text, colour="white", **style) -> tuple:
    """The box a text of ``style`` takes on a window of ``win``'s size, measured once per
    process: a PsychoPy text is laid out when it is made (most of a consent form's
    pagination time). The text made to measure it is kept for the window's pages."""
    key = (tuple(int(v) for v in win.size), *_style_key(text, style))
    if key not in _SIZES:
        _SIZES[key] = tuple(float(v) for v in pooled_text(win, text, colour, **style).boundingBox)
    return _SIZES[key]


def pooled_text(win, text: str, colour="white", **style):
    """The window's ``TextStim`` of ``text`` in ``colour`` and ``style`` (PsychoPy's
    ``TextStim`` arguments), made on first use and shared by every page of the window that
    shows the same text the same way; a page sets its place before drawing it
    (:meth:`Page.draw`) and :meth:`Page.get` takes it out of the pool for a caller that
    changes it.

    Parameters
    ----------
    win : psychopy.visual.Window
        The window.
    text : str
        The text.
    colour : str or tuple, default "white"
        A PsychoPy colour name or ``rgb`` triple (:func:`text_colour`).
    **style
        ``height``, ``wrapWidth``, ``bold``, ``alignText``, ``anchorHoriz``, ``pos``...
    """
    pool = _POOL.setdefault(win, {})
    key = (colour, *_style_key(text, style))
    if key not in pool:
        pool[key] = _text_stim(win, text, color=colour, **style)
    return pool[key]


def text_colour(stim) -> tuple:
    """A text's colour as PsychoPy's ``rgb`` triple (-1 to 1), to make the same colour again
    (:func:`pooled_text` takes it as well as a name).

    Parameters
    ----------
    stim : psychopy.visual.TextStim
        The text.
    """
    return tuple(round(float(v), 6) for v in list(stim.color)[:3])


def release(win) -> None:
    """Forget the texts and sliders kept for ``win`` (before it closes: PsychoPy keeps
    every window it opened, and what is kept here would keep theirs).

    Parameters
    ----------
    win : psychopy.visual.Window
        The window.
    """
    _POOL.pop(win, None)
    _SLIDERS.pop(win, None)


class measuring:
    """Within ``with measuring():`` every :class:`Page` is made as with ``measure=True``:
    its texts, images and sliders are placed from their measured sizes and not made (the
    layout check of every screen type before a session)."""

    def __enter__(self):
        _MEASURING.append(True)
        return self

    def __exit__(self, *exc):
        _MEASURING.pop()
        return False


class Page:
    """Elements of one screen, stacked from the top; see the module docstring. A page made
    with ``measure=True`` places its texts without making them, for :meth:`room` and
    :meth:`check` (it is never drawn: its elements hold only their places)."""

    def __init__(self, win, name: str, measure: bool = False):
        self.win, self.name, self.measure = win, name, measure or bool(_MEASURING)
        self.width, self.height = (int(v) for v in win.size)
        self.cursor = self.height / 2 - MARGIN          # the top of the next element
        self.items: list[tuple[str, object, Box]] = []
        self._at: dict = {}   # item index -> where a shared text is drawn on this page
        self.footer_top = -self.height / 2 + MARGIN     # the top of the footer, once there is one

    @property
    def text_width(self) -> int:
        return int(min(self.width - 2 * MARGIN, MAX_TEXT_WIDTH))

    def _place(self, name, stim, width, height, centre_x=None):
        cx = stim.pos[0] if centre_x is None else centre_x
        box = Box(cx - width / 2, stim.pos[1] - height / 2, cx + width / 2, stim.pos[1] + height / 2)
        self.items.append((name, stim, box))
        return stim

    def text(self, name: str, text: str, *, scale: float = 1.0, colour="white", bold=False, align="center"):
        """A wrapped text block below the previous element.

        Parameters
        ----------
        name : str
            The element's name on the page (for :meth:`get`, and in a layout error).
        text : str
            The text, wrapped at the page's text width.
        scale : float, default 1.0
            Factor on the letter height (:func:`text_height`).
        colour : str, default "white"
            A PsychoPy colour name.
        bold : bool, default False
            Bold letters.
        align : {"center", "left"}, default "center"
            ``left``: on the text column's left edge.
        """
        left = align == "left"   # left-aligned blocks share one left edge: the text column's
        style = dict(height=text_height(self.height, scale), wrapWidth=self.text_width, bold=bold, alignText=align,
                     anchorHoriz="left" if left else "center")
        x = -self.text_width / 2 if left else 0
        w, h = _measured_size(self.win, text, colour, **style)
        pos = (x, self.cursor - h / 2)
        self.cursor -= h + (GAP / 2 if left else GAP)
        return self._shared(name, text, colour, style, pos, w, h, x + w / 2 if left else 0)

    def _shared(self, name, text, colour, style, pos, w, h, centre_x=None):
        """Place a text: measured only (a placeholder), or the window's shared TextStim."""
        if self.measure:
            return self._place(name, _PlacedText(pos, text), w, h, centre_x)
        stim = pooled_text(self.win, text, colour, **style)
        self._at[len(self.items)] = pos
        stim.pos = pos
        return self._place(name, stim, w, h, centre_x)

    def image(self, name: str, size, image=None):
        """An image (a stimulus frame) of ``size`` pixels below the previous element.

        Parameters
        ----------
        name : str
            The element's name on the page (for :meth:`get`, and in a layout error).
        size : (float, float)
            Width and height in pixels.
        image : str or Path or array, optional
            What PsychoPy's ``ImageStim`` shows; set later when omitted (a video's frames).
        """
        from psychopy import visual

        w, h = size
        pos = (0, self.cursor - h / 2)
        stim = _Placed(pos) if self.measure else visual.ImageStim(self.win, image=image, size=(w, h), units="pix",
                                                                  pos=pos)
        self.cursor -= h + GAP
        return self._place(name, stim, w, h)

    def slider(self, name: str, ticks, *, width=None, labels=None):
        """A rating slider (mouse or keys) with its tick labels below the previous element
        (``labels``: one per tick, blank ones left out; default: every tick's value).

        Parameters
        ----------
        name : str
            The element's name on the page (for :meth:`get`, and in a layout error).
        ticks : sequence of int
            The scale's values.
        width : float, optional
            Pixels; the text width, at most 640, by default.
        labels : sequence of str, optional
            One label per tick, blank ones left out; every tick's value by default.
        """
        width = width or min(self.text_width, 640)
        label_h = text_height(self.height, 0.7)
        line_h = max(14, label_h)
        # the marker reaches above the line and the labels hang below it
        total = line_h + 2.4 * label_h
        y = self.cursor - 0.6 * label_h - line_h / 2
        args = dict(ticks=list(ticks), labels=list(labels or [str(k) for k in ticks]), granularity=1, style="rating",
                    size=(width, line_h), pos=(0, y), units="pix", labelHeight=label_h, font=FONT)
        stim = _Placed((0, y)) if self.measure else _slider(self.win, args)
        self.cursor -= total + GAP
        box = Box(-width / 2 - label_h, y - line_h / 2 - 1.8 * label_h, width / 2 + label_h, y + line_h / 2 + 0.6 * label_h)
        self.items.append((name, stim, box))
        return stim

    def row(self, names, texts, *, scale: float = 1.0, colour="white", gap: int = 3 * GAP) -> list:
        """Texts side by side (e.g. the options of a choice, each its own box so a click
        can be told apart), in as many centred rows as the text width needs; returns the
        text stimuli in order.

        Parameters
        ----------
        names : sequence of str
            One element name per text.
        texts : sequence of str
            The texts.
        scale : float, default 1.0
            Factor on the letter height.
        colour : str, default "white"
            A PsychoPy colour name.
        gap : int, default 3 * GAP
            Pixels between neighbouring texts.
        """
        from psychopy import visual

        style = dict(height=text_height(self.height, scale), wrapWidth=self.text_width)
        if self.measure:
            stims = [_PlacedText((0, 0), t) for t in texts]
            sizes = [_measured_size(self.win, t, colour, **style) for t in texts]
        else:   # a row's texts are its own (a chosen option changes colour), never the window's shared ones
            stims = [visual.TextStim(self.win, text=t, color=colour, units="pix", font=FONT, **style) for t in texts]
            sizes = [tuple(float(v) for v in s.boundingBox) for s in stims]
        lines, current = [], []
        for k, (w, _) in enumerate(sizes):
            if current and sum(sizes[j][0] + gap for j in current) + w > self.text_width:
                lines.append(current)
                current = []
            current.append(k)
        lines.append(current)
        for line in lines:
            height = max(sizes[k][1] for k in line)
            x = -(sum(sizes[k][0] for k in line) + gap * (len(line) - 1)) / 2
            for k in line:
                w, h = sizes[k]
                stims[k].pos = (x + w / 2, self.cursor - height / 2)
                self._place(names[k], stims[k], w, h)
                x += w + gap
            self.cursor -= height + GAP
        return stims

    def footer(self, name: str, text: str, *, colour="lightgrey"):
        """The keys to press, anchored at the bottom of the window.

        Parameters
        ----------
        name : str
            The element's name on the page (for :meth:`get`, and in a layout error).
        text : str
            The keys to press, in words.
        colour : str, default "lightgrey"
            A PsychoPy colour name.
        """
        style = dict(height=text_height(self.height, 0.8), wrapWidth=self.text_width)
        w, h = _measured_size(self.win, text, colour, **style)
        self.footer_top = -self.height / 2 + MARGIN + h
        return self._shared(name, text, colour, style, (0, -self.height / 2 + MARGIN + h / 2), w, h)

    def room(self) -> float:
        """Pixels left between the last element and the footer."""
        return self.cursor - self.footer_top

    def boxes(self) -> dict:
        return {name: box for name, _, box in self.items}

    def check(self) -> "Page":
        """Raise :class:`LayoutError` if two elements overlap or one leaves the window."""
        for k, (name, _, box) in enumerate(self.items):
            if not box.inside(self.width, self.height):
                raise LayoutError(f"the {self.name} screen does not fit a {self.width}x{self.height} window: "
                                  f"'{name}' reaches outside it; use a larger window or a smaller stimulus_size")
            for other, _, obox in self.items[k + 1:]:
                if box.overlaps(obox):
                    raise LayoutError(f"the {self.name} screen does not fit a {self.width}x{self.height} window: "
                                      f"'{name}' overlaps '{other}'; use a larger window, a smaller stimulus_size "
                                      f"or shorter text")
        return self

    def draw(self, *skip) -> None:
        """Draw every element but those named in ``skip``.

        Parameters
        ----------
        *skip : str
            Names of elements not drawn (one drawn on its own, such as a video).
        """
        for k, (name, stim, _) in enumerate(self.items):
            if name not in skip:
                at = self._at.get(k)
                if at is not None and tuple(stim.pos) != at:   # a text shared with another page
                    stim.pos = at
                stim.draw()

    def get(self, name: str, change: bool = True):
        """The stimulus of the element ``name``.

        Parameters
        ----------
        name : str
            An element's name.
        change : bool, default True
            The caller may change it (its text, colour): a text shared with the window's
            other pages (:func:`pooled_text`) becomes this page's own. False: only read.
        """
        k, stim = next((k, stim) for k, (n, stim, _) in enumerate(self.items) if n == name)
        if change and k in self._at:   # this page's own from now on
            pool = _POOL.get(self.win, {})
            for key in [key for key, s in pool.items() if s is stim]:
                del pool[key]
            del self._at[k]
        return stim

    def put(self, name: str, stim) -> None:
        """Draw ``stim`` as the element ``name`` (its place and box stay): a stimulus's
        first frame, whose texture is made already.

        Parameters
        ----------
        name : str
            An element's name.
        stim : object
            What is drawn in its place (a PsychoPy stimulus).
        """
        k = next(k for k, (n, _, _) in enumerate(self.items) if n == name)
        self.items[k] = (name, stim, self.items[k][2])


def _slider(win, args: dict):
    """The window's slider made with ``args``, reset to no rating: one per window and
    arguments, shared by its rating screens (one at a time)."""
    from psychopy import visual

    sliders = _SLIDERS.setdefault(win, {})
    key = repr(sorted(args.items()))
    if key not in sliders:
        sliders[key] = visual.Slider(win, **args)
        return sliders[key]
    slider = sliders[key]
    slider.reset()   # no rating, the marker hidden, no history
    slider._dragging, slider._mouseStateClick, slider._mouseStateXY = False, None, None   # as a new one's
    return slider


@dataclass
class _Placed:
    """Where a measured page's image or slider would be (it is not made: nothing to draw)."""

    pos: tuple


@dataclass
class _PlacedText:
    """Where a measured page's text would be, and the text (it is not made)."""

    pos: tuple
    text: str
