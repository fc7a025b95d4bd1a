"""Foot-skate clean-up after style translation (Etemad 2014, 6.4.2).

The thesis maps the output's joint angles to Cartesian positions, finds the skate of the
stance foot over each stance and subtracts it from the motion. Here the stance foot in a
frame is the lower ankle (with a little hysteresis so the stance does not flicker at
double support); its horizontal motion from frame to frame is subtracted, cumulatively,
from the root's horizontal position channels, so the stance foot stays planted and the
figure travels by its steps.
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..families import joint_map
from ..preparation import horizontal_axes


def stance_foot(heights: np.ndarray, *, hysteresis: float = 0.0) -> np.ndarray:
    """0 (left) or 1 (right) per frame: the lower foot, switching only when the other is
    lower by more than ``hysteresis``.

    Parameters
    ----------
    heights : array_like, shape (n_frames, 2)
        Heights of the left and the right foot, skeleton units.
    hysteresis : float
        How much lower the other foot must be to take over, skeleton units.

    Returns
    -------
    ndarray of int, shape (n_frames,)

    Examples
    --------
    >>> stance_foot(np.array([[0, 1], [0.5, 0.45], [0.6, 0.0], [0.0, 0.01]]), hysteresis=0.1).tolist()
    [0, 0, 1, 1]
    """
    h = np.asarray(heights, dtype=float)
    out = np.empty(len(h), dtype=int)
    cur = int(np.argmin(h[0]))
    for t in range(len(h)):
        other = 1 - cur
        if h[t, other] < h[t, cur] - hysteresis:
            cur = other
        out[t] = cur
    return out


def _stance_motion(clip):
    """Stance foot per frame and its horizontal step from the previous frame, ``(n - 1, 2)``."""
    pos = clip.positions()
    jmap = joint_map(clip.skeleton, family=clip.metadata.get("family"))
    feet = np.asarray([jmap["left_ankle"], jmap["right_ankle"]])
    up = "xyz".index(clip.up_axis)
    horiz = list(horizontal_axes(clip.up_axis))
    stance = stance_foot(pos[:, feet, up], hysteresis=0.01 * (np.ptp(pos[:, :, up]) or 1.0))
    idx = np.arange(len(pos) - 1)
    f = feet[stance[1:]]                        # the foot standing now, in both frames
    delta = pos[1:][idx, f][:, horiz] - pos[:-1][idx, f][:, horiz]
    return stance, delta


def skate(clip) -> np.ndarray:
    """Horizontal speed of the stance foot per frame step (skeleton units per frame),
    shape ``(n_frames - 1,)``; a planted foot gives 0.

    Parameters
    ----------
    clip : MotionClip
        A walk of a skeleton whose family is known (the ankles are the feet).

    Returns
    -------
    ndarray, shape (n_frames - 1,)

    Raises
    ------
    SkeletonError
        If the family cannot be detected or lacks the ankles.
    """
    return np.linalg.norm(_stance_motion(clip)[1], axis=1)


def pin_stance_foot(clip):
    """The clip with its stance-foot skate removed through the root's horizontal
    position channels. Needs a root joint (no parent) with position channels.

    Parameters
    ----------
    clip : MotionClip
        A walk of a skeleton whose family is known.

    Returns
    -------
    MotionClip
        ``metadata["skate_cleanup"]`` says it was cleaned.

    Raises
    ------
    ParameterError
        If no root joint has position channels or the first such root lacks a horizontal
        one.
    SkeletonError
        If the family cannot be detected or lacks the ankles.
    """
    sk = clip.skeleton
    roots = [j for j in range(sk.n_joints) if sk.parents[j] < 0 and any(c >= 0 for c in sk.position_columns(j))]
    if not roots:
        raise ParameterError(f"clip {clip.name!r}: skate clean-up needs a root joint with position channels")
    cols = sk.position_columns(roots[0])
    horiz = horizontal_axes(clip.up_axis)
    if any(cols[a] < 0 for a in horiz):
        raise ParameterError(f"clip {clip.name!r}: the root {sk.names[roots[0]]!r} lacks a horizontal position "
                             f"channel; skate clean-up moves the root horizontally")
    _, delta = _stance_motion(clip)
    correction = np.zeros((clip.n_frames, len(horiz)))
    correction[1:] = -np.cumsum(delta, axis=0)
    values = clip.values.copy()
    for k, a in enumerate(horiz):
        values[:, cols[a]] += correction[:, k]
    return clip.with_values(values, metadata=dict(clip.metadata, skate_cleanup="stance foot pinned"))
