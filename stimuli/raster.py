"""A fast antialiased 2-D rasteriser for point-light and stick-figure frames.

Our own, in numba, because the display libraries either draw without antialiasing
(Pillow's ImageDraw lines) or are two orders of magnitude slower per frame (matplotlib;
see ``benchmarks/render_speed.py``), and bulk stimulus sets need hundreds of frames per
second. Shapes are drawn by coverage from signed distance: a disc's pixel coverage is
``clip(r + 0.5 - d, 0, 1)``, a line is a capsule of half its width around its segment.
Everything is deterministic arithmetic, so the same input gives byte-identical frames.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange


@njit(cache=True)
def _blend(img, y, x, colour, alpha):
    for c in range(3):
        img[y, x, c] = np.uint8(min(255.0, img[y, x, c] * (1.0 - alpha) + colour[c] * alpha + 0.5))


@njit(cache=True)
def _draw_line(img, x0, y0, x1, y1, half_width, colour):
    h, w = img.shape[0], img.shape[1]
    pad = half_width + 1.0
    xmin, xmax = max(0, int(np.floor(min(x0, x1) - pad))), min(w - 1, int(np.ceil(max(x0, x1) + pad)))
    ymin, ymax = max(0, int(np.floor(min(y0, y1) - pad))), min(h - 1, int(np.ceil(max(y0, y1) + pad)))
    dx, dy = x1 - x0, y1 - y0
    length2 = dx * dx + dy * dy
    reach = pad * np.sqrt(length2) / abs(dy) if abs(dy) > 1e-9 else 0.0
    for y in range(ymin, ymax + 1):
        py = y + 0.5
        lo, hi = xmin, xmax
        if abs(dy) > 1e-9 and reach < (xmax - xmin):
            # only the pixels of this row within reach of the line can be covered
            xc = x0 + (py - y0) * dx / dy
            lo = max(xmin, int(np.floor(xc - reach)))
            hi = min(xmax, int(np.ceil(xc + reach)))
        for x in range(lo, hi + 1):
            px = x + 0.5
            t = 0.0
            if length2 > 0.0:
                t = ((px - x0) * dx + (py - y0) * dy) / length2
                t = min(1.0, max(0.0, t))
            ex, ey = px - (x0 + t * dx), py - (y0 + t * dy)
            cover = half_width + 0.5 - np.sqrt(ex * ex + ey * ey)
            if cover > 0.0:
                _blend(img, y, x, colour, min(1.0, cover))


@njit(cache=True)
def _draw_disc(img, cx, cy, radius, colour):
    h, w = img.shape[0], img.shape[1]
    xmin, xmax = max(0, int(np.floor(cx - radius - 1))), min(w - 1, int(np.ceil(cx + radius + 1)))
    ymin, ymax = max(0, int(np.floor(cy - radius - 1))), min(h - 1, int(np.ceil(cy + radius + 1)))
    for y in range(ymin, ymax + 1):
        for x in range(xmin, xmax + 1):
            ex, ey = x + 0.5 - cx, y + 0.5 - cy
            cover = radius + 0.5 - np.sqrt(ex * ex + ey * ey)
            if cover > 0.0:
                _blend(img, y, x, colour, min(1.0, cover))


@njit(cache=True)
def _draw_frame(img, pts, visible, edges, dot_radius, half_width, background, dot_colour, line_colour,
                highlight, highlight_colour, highlight_radius):
    for y in range(img.shape[0]):
        for x in range(img.shape[1]):
            for c in range(3):
                img[y, x, c] = background[c]
    for e in range(edges.shape[0]):
        a, b = edges[e, 0], edges[e, 1]
        if visible[a] and visible[b]:
            _draw_line(img, pts[a, 0], pts[a, 1], pts[b, 0], pts[b, 1], half_width, line_colour)
    if dot_radius > 0.0:
        for i in range(pts.shape[0]):
            if visible[i] and i != highlight:
                _draw_disc(img, pts[i, 0], pts[i, 1], dot_radius, dot_colour)
    if highlight >= 0 and visible[highlight]:
        _draw_disc(img, pts[highlight, 0], pts[highlight, 1], highlight_radius, highlight_colour)


@njit(cache=True, parallel=True)
def _draw_frames(out, pts, visible, edges, dot_radius, half_width, background, dot_colour, line_colour,
                 highlight, highlight_colour, highlight_radius):
    for f in prange(out.shape[0]):
        _draw_frame(out[f], pts[f], visible[f], edges, dot_radius, half_width, background, dot_colour,
                    line_colour, highlight, highlight_colour, highlight_radius)


def rasterise(points, visible, edges, style, *, dots: bool = True, highlight: int = -1,
              highlight_radius: float | None = None) -> np.ndarray:
    """Draw frames.

    Parameters
    ----------
    points : ndarray, shape (n_frames, n_points, 2)
        Pixel coordinates (x right, y down; pixel centres at +0.5).
    visible : ndarray of bool, shape (n_frames, n_points)
    edges : ndarray of int, shape (n_edges, 2)
        Lines between points (drawn under the dots); empty for dots only.
    style : DisplayStyle
        Canvas ``width`` and ``height``, ``dot_radius`` and ``line_width`` (pixels; 0
        leaves them out) and the colours (``background``, ``dot_colour``,
        ``line_colour``, ``highlight_colour``: 3 ints, 0-255).
    dots : bool
        Draw the dots (False: lines only).
    highlight : int
        Index of a point drawn larger in ``style.highlight_colour`` (-1: none).
    highlight_radius : float, optional
        Its radius in pixels (default 1.6 dot radii).

    Returns
    -------
    ndarray of uint8, shape (n_frames, height, width, 3)
    """
    pts = np.ascontiguousarray(points, dtype=np.float64)
    vis = np.ascontiguousarray(visible, dtype=np.bool_)
    e = np.ascontiguousarray(np.asarray(edges, dtype=np.int64).reshape(-1, 2))
    out = np.empty((pts.shape[0], int(style.height), int(style.width), 3), dtype=np.uint8)
    col = lambda c: np.asarray(c, dtype=np.float64).reshape(3)
    dot_radius = float(style.dot_radius) if dots else 0.0
    line_width = float(style.line_width) if len(e) else 0.0
    hr = float(dot_radius * 1.6 if highlight_radius is None else highlight_radius)
    _draw_frames(out, pts, vis, e, dot_radius, line_width / 2.0 if line_width > 0 else -1.0,
                 col(style.background), col(style.dot_colour), col(style.line_colour), int(highlight),
                 col(style.highlight_colour), hr)
    return out
