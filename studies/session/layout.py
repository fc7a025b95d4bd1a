"""One layout rule for every session screen: elements stacked from the top, text wrapped
to the window, a footer at the bottom, and nothing overlapping.

A :class:`Page` places PsychoPy elements top to bottom with a gap between them; each
element's measured box (PsychoPy's ``boundingBox``) decides where the next one goes, so
text of any length pushes what follows down instead of running over it. The footer (the
keys to press) is anchored at the bottom margin. :meth:`Page.check` refuses a page whose
elements overlap each other or leave the window; the runner builds every screen type
before the first participant sees one, so a layout that does not fit stops the session
with one line instead of showing a broken screen.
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


# window -> {text and its style: (width, height)}: the sizes pages only measured reuse
_MEASURED: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _text_stim(win, text, **style):
    from psychopy import visual

    return visual.TextStim(win, text=text, units="pix", font=FONT, **style)


def _measured_size(win, text, **style) -> tuple:
    """The box a text of ``style`` takes on ``win``, measured once per window: a PsychoPy
    text is laid out when it is made (most of a consent form's pagination time)."""
    sizes = _MEASURED.setdefault(win, {})
    key = (text, *sorted(style.items()))
    if key not in sizes:
        sizes[key] = tuple(float(v) for v in _text_stim(win, text, **style).boundingBox)
    return sizes[key]


class Page:
    """Elements of one screen, stacked from the top; see the module docstring. A page made
    with ``measure=True`` places its texts without making them, for :meth:`room` and
    :meth:`check` (it is never drawn: its elements hold only their places)."""

    def __init__(self, win, name: str, measure: bool = False):
        self.win, self.name, self.measure = win, name, measure
        self.width, self.height = (int(v) for v in win.size)
        self.cursor = self.height / 2 - MARGIN          # the top of the next element
        self.items: list[tuple[str, object, Box]] = []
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
        if self.measure:
            w, h = _measured_size(self.win, text, **style)
            stim = _Placed((x, self.cursor - h / 2))
        else:
            stim = _text_stim(self.win, text, color=colour, **style)
            w, h = (float(v) for v in stim.boundingBox)
            stim.pos = (x, self.cursor - h / 2)
        self.cursor -= h + (GAP / 2 if left else GAP)
        return self._place(name, stim, w, h, x + w / 2 if left else 0)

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
        stim = visual.ImageStim(self.win, image=image, size=(w, h), units="pix", pos=(0, self.cursor - h / 2))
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
        from psychopy import visual

        width = width or min(self.text_width, 640)
        label_h = text_height(self.height, 0.7)
        line_h = max(14, label_h)
        # the marker reaches above the line and the labels hang below it
        total = line_h + 2.4 * label_h
        y = self.cursor - 0.6 * label_h - line_h / 2
        stim = visual.Slider(self.win, ticks=list(ticks), labels=labels or [str(k) for k in ticks], granularity=1,
                             style="rating", size=(width, line_h), pos=(0, y), units="pix", labelHeight=label_h,
                             font=FONT)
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

        stims = [visual.TextStim(self.win, text=t, height=text_height(self.height, scale), color=colour,
                                 units="pix", font=FONT, wrapWidth=self.text_width) for t in texts]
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
        if self.measure:
            w, h = _measured_size(self.win, text, **style)
            stim = _Placed((0, -self.height / 2 + MARGIN + h / 2))
        else:
            stim = _text_stim(self.win, text, color=colour, **style)
            w, h = (float(v) for v in stim.boundingBox)
            stim.pos = (0, -self.height / 2 + MARGIN + h / 2)
        self.footer_top = -self.height / 2 + MARGIN + h
        return self._place(name, stim, w, h)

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
        for name, stim, _ in self.items:
            if name not in skip:
                stim.draw()

    def get(self, name: str):
        """The stimulus of the element ``name``.

        Parameters
        ----------
        name : str
            An element's name.
        """
        return next(stim for n, stim, _ in self.items if n == name)


@dataclass
class _Placed:
    """Where a measured page's text would be (it is not made: nothing to draw)."""

    pos: tuple
