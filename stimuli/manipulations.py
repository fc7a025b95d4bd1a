"""Manipulations of point-light displays used in biological-motion research.

Each works on screen coordinates ``xy`` (n_frames, n_points, 2) of one figure and
returns new arrays; each is reproducible from its ``rng`` and returns the facts to put
in a manifest. Rotation about the vertical axis is a camera azimuth and lives in
:class:`~stimuli.projection.Camera`.

* inversion (upside down, Sumi 1984; Pavlova & Sokolov 2000) and left-right mirroring;
* spatial scrambling: each dot keeps its own trajectory, its mean position moves to a
  random place within the figure's bounding box (Cutting 1981; Troje & Westhoff 2006);
* phase scrambling: each dot's trajectory is shifted in time by a random part of the
  cycle (the clip must be one cycle);
* limited-lifetime dots on the limbs: dots sit at random places along the stick
  segments and move to a new random place after ``lifetime`` frames (Beintema & Lappe
  2002);
* noise (mask) dots: copies of randomly chosen dots' trajectories placed at random
  positions, i.e. moving like scrambled dots (Cutting, Moore & Morrison 1988);
* speed change and seamless looping of a cycle.
"""
from __future__ import annotations

import numpy as np

from motion_core._checks import check_int, check_positive
from motion_core.errors import ParameterError
from motion_core.infrastructure.docs import fill_doc


def _bbox(xy):
    flat = xy.reshape(-1, 2)
    return flat.min(axis=0), flat.max(axis=0)


def invert(xy: np.ndarray) -> np.ndarray:
    """Upside down about the figure's centre (the centre of its bounding box).

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        Screen coordinates.

    Returns
    -------
    ndarray, shape (n_frames, n_points, 2)

    Examples
    --------
    >>> invert(np.array([[[0.0, 0.0], [0.0, 2.0], [1.0, 1.5]]]))[0].tolist()
    [[0.0, 2.0], [0.0, 0.0], [1.0, 0.5]]
    """
    lo, hi = _bbox(xy)
    out = xy.copy()
    out[..., 1] = (lo[1] + hi[1]) - xy[..., 1]
    return out


def mirror(xy: np.ndarray) -> np.ndarray:
    """Left-right mirror about the figure's centre.

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        Screen coordinates.

    Returns
    -------
    ndarray, shape (n_frames, n_points, 2)
    """
    lo, hi = _bbox(xy)
    out = xy.copy()
    out[..., 0] = (lo[0] + hi[0]) - xy[..., 0]
    return out


@fill_doc
def spatial_scramble(xy: np.ndarray, rng: np.random.Generator, *, area: float = 1.0):
    """Move each dot's mean position to a uniform random place in the bounding box
    (scaled by ``area`` about its centre); each trajectory keeps its shape.

    Returns the new points and the offsets added, shape (n_points, 2).

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        Screen coordinates.
    %(rng)s
    area : float
        Scale (> 0) of the bounding box about its centre.

    Returns
    -------
    points : ndarray, shape (n_frames, n_points, 2)
    offsets : ndarray, shape (n_points, 2)

    Raises
    ------
    ParameterError
        If ``area`` is not > 0.
    """
    check_positive("area", area)
    lo, hi = _bbox(xy)
    centre, half = (lo + hi) / 2, (hi - lo) / 2 * area
    means = xy.mean(axis=0)
    targets = centre + rng.uniform(-1, 1, size=means.shape) * half
    offsets = targets - means
    return xy + offsets[None], offsets


@fill_doc
def phase_scramble(xy: np.ndarray, rng: np.random.Generator):
    """Shift each dot's trajectory cyclically by a random number of frames.

    Returns the new points and the shifts (frames), shape (n_points,).

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        One cycle's screen coordinates.
    %(rng)s

    Returns
    -------
    points : ndarray, shape (n_frames, n_points, 2)
        Dot ``i`` at frame ``f`` is the input's dot ``i`` at frame ``(f + shift_i) mod
        n_frames``.
    shifts : ndarray of int, shape (n_points,)
        Frames, from 0 to ``n_frames - 1``.
    """
    n = xy.shape[0]
    shifts = rng.integers(0, n, size=xy.shape[1])
    out = np.empty_like(xy)
    for i, s in enumerate(shifts):
        out[:, i] = np.roll(xy[:, i], -int(s), axis=0)
    return out, shifts


@fill_doc
def limited_lifetime(xy: np.ndarray, edges, rng: np.random.Generator, *, n_dots: int = 8, lifetime: int = 6):
    """Dots at random places on the stick segments, each living ``lifetime`` frames.

    Ages are staggered so that about ``n_dots / lifetime`` dots are replaced each frame.

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        Screen coordinates of the figure's points.
    edges : array_like of int, shape (n_edges, 2)
        The stick segments, as pairs of point indices.
    %(rng)s
    n_dots : int
        Dots shown, >= 1.
    lifetime : int
        Frames a dot stays on its place, >= 1.

    Returns
    -------
    dots : ndarray, shape (n_frames, n_dots, 2)
    placements : ndarray, shape (n_frames, n_dots, 2)
        The segment index and the position along it (0 to 1) of every dot in every frame.

    Raises
    ------
    ParameterError
        If ``n_dots`` or ``lifetime`` is not an integer >= 1, or there is no segment.
    """
    n_dots = check_int("n_dots", n_dots, minimum=1)
    lifetime = check_int("lifetime", lifetime, minimum=1)
    edges = np.asarray(edges, dtype=int).reshape(-1, 2)
    if len(edges) == 0:
        raise ParameterError("limited lifetime needs the stick segments to place dots on")
    n = xy.shape[0]
    age0 = rng.integers(0, lifetime, size=n_dots)
    seg = np.empty((n, n_dots), dtype=int)
    pos = np.empty((n, n_dots))
    current_seg = rng.integers(0, len(edges), size=n_dots)
    current_pos = rng.uniform(0, 1, size=n_dots)
    for f in range(n):
        renew = ((f + age0) % lifetime == 0) & (f > 0)
        k = int(renew.sum())
        if k:
            current_seg[renew] = rng.integers(0, len(edges), size=k)
            current_pos[renew] = rng.uniform(0, 1, size=k)
        seg[f], pos[f] = current_seg, current_pos
    frames = np.arange(n)[:, None]
    start = xy[frames, edges[seg, 0]]
    end = xy[frames, edges[seg, 1]]
    dots = start + pos[..., None] * (end - start)
    return dots, np.stack([seg, pos], axis=-1)


@fill_doc
def noise_dots(xy: np.ndarray, rng: np.random.Generator, *, n_dots: int = 20, area: float = 1.5):
    """Mask dots: each copies the trajectory of a random figure dot, placed at a random
    position in the figure's bounding box scaled by ``area``.

    Returns the noise dots, shape (n_frames, n_dots, 2), and which dot each copies.

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        Screen coordinates of the figure.
    %(rng)s
    n_dots : int
        Mask dots, >= 0.
    area : float
        Scale (> 0) of the placement box; the box is the bounding box of the copied
        trajectories (:func:`spatial_scramble` on them).

    Returns
    -------
    dots : ndarray, shape (n_frames, n_dots, 2)
    source : ndarray of int, shape (n_dots,)
        The figure dot each copies.

    Raises
    ------
    ParameterError
        If ``n_dots`` is negative or ``area`` is not > 0.
    """
    n_dots = check_int("n_dots", n_dots, minimum=0)
    if n_dots == 0:
        return np.zeros((xy.shape[0], 0, 2)), np.zeros(0, dtype=int)
    source = rng.integers(0, xy.shape[1], size=n_dots)
    copied, _ = spatial_scramble(xy[:, source], rng, area=area)
    return copied, source


def change_speed(xy: np.ndarray, factor: float) -> np.ndarray:
    """Play ``factor`` times faster (fewer frames; > 1) or slower (< 1), by linear
    interpolation in time; the first and last frames stay.

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        The dots' screen positions per frame.
    factor : float
        Speed factor, > 0.

    Returns
    -------
    ndarray, shape (m, n_points, 2)
        ``m = max(2, round((n_frames - 1) / factor) + 1)`` frames.

    Raises
    ------
    ParameterError
        If ``factor`` is not a finite number > 0.

    Examples
    --------
    >>> xy = np.arange(5.0).reshape(5, 1, 1) * [1.0, 0.0]
    >>> change_speed(xy, 2.0)[:, 0, 0].tolist()
    [0.0, 2.0, 4.0]
    """
    factor = check_positive("speed", factor)
    n = xy.shape[0]
    m = max(2, int(round((n - 1) / factor)) + 1)
    t = np.linspace(0, n - 1, m)
    i0 = np.minimum(np.floor(t).astype(int), n - 2)
    a = (t - i0)[:, None, None]
    return xy[i0] * (1 - a) + xy[i0 + 1] * a


def closure_error(xy: np.ndarray) -> float:
    """How far the last frame is from a step before the first, in screen units: the RMS
    over dots of ``|xy[-1] + (xy[-1] - xy[-2]) - xy[0]|`` (0 for a perfect loop).

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        At least two frames.

    Returns
    -------
    float
        In the units of ``xy``.
    """
    predicted = 2 * xy[-1] - xy[-2]
    return float(np.sqrt(np.mean(np.sum((predicted - xy[0]) ** 2, axis=-1))))


def loop(xy: np.ndarray, repeats: int, *, blend: int = 0):
    """Repeat a cycle ``repeats`` times; with ``blend`` frames, the last frames of each
    repeat are eased into the start so the seam does not jump.

    Returns the looped points and the closure error before blending.

    Parameters
    ----------
    xy : ndarray, shape (n_frames, n_points, 2)
        One cycle, without its closing frame.
    repeats : int
        >= 1.
    blend : int
        Frames eased, 0 to ``n_frames // 2``; the seam's mismatch is spread over them
        with a raised-cosine weight.

    Returns
    -------
    points : ndarray, shape (repeats * n_frames, n_points, 2)
    closure_error : float
        :func:`closure_error` of the input, in the units of ``xy``.

    Raises
    ------
    ParameterError
        If ``repeats`` or ``blend`` is not an integer in range.
    """
    repeats = check_int("repeats", repeats, minimum=1)
    blend = check_int("blend", blend, minimum=0, maximum=xy.shape[0] // 2)
    err = closure_error(xy)
    cycle = xy.copy()
    if blend:
        # the mismatch at the seam, spread smoothly over the last `blend` frames
        gap = (2 * xy[-1] - xy[-2]) - xy[0]
        w = (0.5 - 0.5 * np.cos(np.pi * np.arange(1, blend + 1) / blend))[:, None, None]
        cycle[-blend:] = xy[-blend:] - w * gap[None]
    return np.concatenate([cycle] * repeats, axis=0), err
