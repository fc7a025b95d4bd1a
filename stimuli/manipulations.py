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


def _bbox(xy):
    flat = xy.reshape(-1, 2)
    return flat.min(axis=0), flat.max(axis=0)


def invert(xy: np.ndarray) -> np.ndarray:
    """Upside down about the figure's centre (the centre of its bounding box)."""
    lo, hi = _bbox(xy)
    out = xy.copy()
    out[..., 1] = (lo[1] + hi[1]) - xy[..., 1]
    return out


def mirror(xy: np.ndarray) -> np.ndarray:
    """Left-right mirror about the figure's centre."""
    lo, hi = _bbox(xy)
    out = xy.copy()
    out[..., 0] = (lo[0] + hi[0]) - xy[..., 0]
    return out


def spatial_scramble(xy: np.ndarray, rng: np.random.Generator, *, area: float = 1.0):
    """Move each dot's mean position to a uniform random place in the bounding box
    (scaled by ``area`` about its centre); each trajectory keeps its shape.

    Returns the new points and the offsets added, shape (n_points, 2).
    """
    check_positive("area", area)
    lo, hi = _bbox(xy)
    centre, half = (lo + hi) / 2, (hi - lo) / 2 * area
    means = xy.mean(axis=0)
    targets = centre + rng.uniform(-1, 1, size=means.shape) * half
    offsets = targets - means
    return xy + offsets[None], offsets


def phase_scramble(xy: np.ndarray, rng: np.random.Generator):
    """Shift each dot's trajectory cyclically by a random number of frames.

    Returns the new points and the shifts (frames), shape (n_points,).
    """
    n = xy.shape[0]
    shifts = rng.integers(0, n, size=xy.shape[1])
    out = np.empty_like(xy)
    for i, s in enumerate(shifts):
        out[:, i] = np.roll(xy[:, i], -int(s), axis=0)
    return out, shifts


def limited_lifetime(xy: np.ndarray, edges, rng: np.random.Generator, *, n_dots: int = 8, lifetime: int = 6):
    """Dots at random places on the stick segments, each living ``lifetime`` frames.

    Ages are staggered so that about ``n_dots / lifetime`` dots are replaced each frame.

    Returns
    -------
    dots : ndarray, shape (n_frames, n_dots, 2)
    placements : ndarray, shape (n_frames, n_dots, 2)
        The segment index and the position along it (0 to 1) of every dot in every frame.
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


def noise_dots(xy: np.ndarray, rng: np.random.Generator, *, n_dots: int = 20, area: float = 1.5):
    """Mask dots: each copies the trajectory of a random figure dot, placed at a random
    position in the figure's bounding box scaled by ``area``.

    Returns the noise dots, shape (n_frames, n_dots, 2), and which dot each copies.
    """
    n_dots = check_int("n_dots", n_dots, minimum=0)
    if n_dots == 0:
        return np.zeros((xy.shape[0], 0, 2)), np.zeros(0, dtype=int)
    source = rng.integers(0, xy.shape[1], size=n_dots)
    copied, _ = spatial_scramble(xy[:, source], rng, area=area)
    return copied, source


def change_speed(xy: np.ndarray, factor: float) -> np.ndarray:
    """Play ``factor`` times faster (fewer frames; > 1) or slower (< 1), by linear
    interpolation in time; the first and last frames stay."""
    factor = check_positive("speed", factor)
    n = xy.shape[0]
    m = max(2, int(round((n - 1) / factor)) + 1)
    t = np.linspace(0, n - 1, m)
    i0 = np.minimum(np.floor(t).astype(int), n - 2)
    a = (t - i0)[:, None, None]
    return xy[i0] * (1 - a) + xy[i0 + 1] * a


def closure_error(xy: np.ndarray) -> float:
    """How far the last frame is from a step before the first, in screen units: the RMS
    over dots of ``|xy[-1] + (xy[-1] - xy[-2]) - xy[0]|`` (0 for a perfect loop)."""
    predicted = 2 * xy[-1] - xy[-2]
    return float(np.sqrt(np.mean(np.sum((predicted - xy[0]) ** 2, axis=-1))))


def loop(xy: np.ndarray, repeats: int, *, blend: int = 0):
    """Repeat a cycle ``repeats`` times; with ``blend`` frames, the last frames of each
    repeat are eased into the start so the seam does not jump.

    Returns the looped points and the closure error before blending.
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
