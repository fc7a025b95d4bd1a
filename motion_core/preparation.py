"""Preparing clips for study: treadmill walks, frame rates, angles, filtering, trimming.

Etemad (2014, section 5.2.2) removes the global displacement to get an in-place,
treadmill-like walk (after Troje 2002) and drops minor joints; angles are unwrapped
before any averaging, warping or subtraction (a step from 179 to -179 degrees is 2 degrees).
"""
from __future__ import annotations

import numpy as np
from scipy import interpolate, signal

from ._checks import check_int, check_option, check_positive
from .clip import MotionClip
from .errors import ParameterError
from .families import joint_map

_AXES = {"x": 0, "y": 1, "z": 2}


def horizontal_axes(up_axis: str) -> tuple[int, int]:
    """Indices of the two horizontal axes for a clip whose vertical axis is ``up_axis``.

    Parameters
    ----------
    up_axis : {"x", "y", "z"}
        The clip's vertical axis (``y`` for BVH and the walker).

    Returns
    -------
    tuple of int
        The other two axis indices, in increasing order.

    Raises
    ------
    ParameterError
        If ``up_axis`` is not one of the three.

    Examples
    --------
    >>> horizontal_axes("y")
    (0, 2)
    """
    up = _AXES[check_option("up_axis", up_axis, ("x", "y", "z"))]
    return tuple(a for a in range(3) if a != up)


def unwrap_angles(clip: MotionClip) -> MotionClip:
    """Unwrap every rotation channel so that no frame-to-frame step exceeds 180 degrees.

    Parameters
    ----------
    clip : MotionClip
        The clip whose rotation channels (degrees) may jump by 360 degrees between frames.

    Returns
    -------
    MotionClip
        A new clip; position channels are unchanged.

    Examples
    --------
    >>> import numpy as np
    >>> from motion_core.skeleton import Skeleton
    >>> sk = Skeleton(names=("r",), parents=(-1,), offsets=[[0, 0, 0]], channels=(("Yrotation",),))
    >>> unwrap_angles(MotionClip(sk, [[179.0], [-179.0]], fps=30)).values.ravel()
    array([179., 181.])
    """
    values = clip.values.copy()
    rot = clip.skeleton.rotation_mask
    values[:, rot] = np.unwrap(values[:, rot], period=360.0, axis=0)
    return clip.with_values(values)


def translating_joint(clip: MotionClip) -> int:
    """The top-most joint whose position channels move: it carries the global displacement.

    Parameters
    ----------
    clip : MotionClip
        The clip whose skeleton is searched from the root down.

    Returns
    -------
    int
        The first joint, in joint order, with a position channel whose range exceeds
        ``1e-9`` skeleton units.

    Raises
    ------
    ParameterError
        If no position channel moves.
    """
    sk = clip.skeleton
    for j in range(sk.n_joints):
        cols = [c for c in sk.position_columns(j) if c >= 0]
        if cols and np.ptp(clip.values[:, cols], axis=0).max() > 1e-9:
            return j
    raise ParameterError(f"clip {clip.name!r} has no moving position channel: nothing to remove")


def remove_global_displacement(clip: MotionClip, *, method: str = "trend", up_axis: str | None = None,
                               joint: int | None = None, trend_hz: float = 0.5) -> MotionClip:
    """Make a walk walk in place, like on a treadmill.

    Parameters
    ----------
    clip : MotionClip
        A walk that travels across the floor.
    method : {"trend", "linear", "all"}
        ``"trend"`` subtracts the progression found by a zero-phase low-pass filter at
        ``trend_hz`` (it follows starts, stops and speed changes and keeps the sway of
        each step, which is at the step rate and above); ``"linear"`` subtracts a
        least-squares line per horizontal axis; ``"all"`` holds the horizontal position
        of the translating joint fixed at its mean.
    up_axis : {"x", "y", "z"}, optional
        Vertical axis; the clip's ``metadata["up_axis"]`` (default "y").
    joint : int, optional
        Joint whose position channels carry the displacement (see
        :func:`translating_joint`).
    trend_hz : float
        Cut-off of the ``"trend"`` filter (4th-order Butterworth), Hz; below the Nyquist
        frequency ``fps / 2``.

    Returns
    -------
    MotionClip
        ``metadata["displacement_removed"]`` names the method used: a clip too short for
        the trend filter's padding gets ``"linear"``.

    Raises
    ------
    ParameterError
        If ``method`` or ``up_axis`` is not allowed, ``trend_hz`` is not positive or not
        below the Nyquist frequency, ``joint`` is out of range, no position channel moves,
        or the joint lacks a position channel the shift needs.

    Notes
    -----
    The vertical axis is left alone (the bounce of the walk stays). When the translating
    joint has a rotated parent (a dummy root above the hips), the displacement is mapped
    into that parent's frame before it is subtracted. Etemad 2014, section 5.2.2.
    """
    check_option("method", method, ("trend", "linear", "all"))
    trend_hz = check_positive("trend_hz", trend_hz)
    up_axis = up_axis or clip.up_axis
    horiz = horizontal_axes(up_axis)
    sk = clip.skeleton
    j = translating_joint(clip) if joint is None else check_int("joint", joint, minimum=0, maximum=sk.n_joints - 1)
    world_r, world_p = clip.global_transforms()
    p = world_p[:, j]
    t = np.arange(clip.n_frames)
    shift = np.zeros_like(p)
    sos = None
    if method == "trend":
        if trend_hz >= clip.fps / 2:
            raise ParameterError(f"trend_hz must be below the Nyquist frequency {clip.fps / 2:g} Hz; got {trend_hz:g}")
        sos = signal.butter(4, trend_hz, btype="low", fs=clip.fps, output="sos")
        if clip.n_frames <= 3 * (2 * len(sos) + 1):
            method = "linear"  # too short for the filter's padding
    for axis in horiz:
        if method == "trend":
            # odd padding over two time constants continues a steady walk without an end
            # transient (the default pad of 3 * order frames is far shorter than a 0.5 Hz
            # filter's response)
            padlen = min(clip.n_frames - 1, int(2 * clip.fps / trend_hz))
            trend = signal.sosfiltfilt(sos, p[:, axis], padtype="odd", padlen=padlen)
            shift[:, axis] = trend - trend[0]
        elif method == "linear" and clip.n_frames > 1:
            slope, intercept = np.polyfit(t, p[:, axis], 1)
            shift[:, axis] = slope * t + intercept - p[0, axis]
        else:
            shift[:, axis] = p[:, axis] - p[:, axis].mean()
    parent = sk.parents[j]
    if parent >= 0:  # express the world-space shift in the parent's frame
        shift = np.einsum("nji,nj->ni", world_r[:, parent], shift)
    values = clip.values.copy()
    cols = sk.position_columns(j)
    for axis in range(3):
        if np.any(np.abs(shift[:, axis]) > 0):
            if cols[axis] < 0:
                raise ParameterError(f"joint {sk.names[j]!r} has no {'XYZ'[axis]}position channel to "
                                     f"remove the displacement from")
            values[:, cols[axis]] -= shift[:, axis]
    meta = dict(clip.metadata, displacement_removed=method)
    return clip.with_values(values, metadata=meta)


def resample(clip: MotionClip, fps: float, *, kind: str = "linear") -> MotionClip:
    """Resample to another frame rate over the same time span.

    Rotation channels are unwrapped first, so interpolation never crosses the +-180
    seam the long way round. ``kind`` is ``"linear"`` (no overshoot) or ``"cubic"``.
    The first frame stays at time 0; the new clip has
    ``round((n_frames - 1) / clip.fps * fps) + 1`` frames (at least one), and times past the
    last old frame are held at it.

    Parameters
    ----------
    clip : MotionClip
        The clip to resample; rotations are interpolated after unwrapping.
    fps : float
        The new frame rate, Hz.
    kind : {"linear", "cubic"}
        Interpolation; ``"cubic"`` (a cubic spline) needs at least 4 frames and falls back
        to linear on shorter clips.

    Returns
    -------
    MotionClip
        Rotation channels come back unwrapped.

    Raises
    ------
    ParameterError
        If ``fps`` is not a finite number > 0 or ``kind`` is not allowed.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> walk = generate_walk("neutral", cycles=1)
    >>> half = resample(walk, walk.fps / 2)
    >>> half.n_frames == round((walk.n_frames - 1) / 2) + 1
    True
    """
    fps = check_positive("fps", fps)
    check_option("kind", kind, ("linear", "cubic"))
    src = unwrap_angles(clip).values
    t_old = np.arange(clip.n_frames) / clip.fps
    n_new = max(1, int(round((clip.n_frames - 1) / clip.fps * fps)) + 1)
    t_new = np.arange(n_new) / fps
    t_new = np.clip(t_new, 0.0, t_old[-1])
    if clip.n_frames == 1:
        values = np.repeat(src, n_new, axis=0)
    elif kind == "linear" or clip.n_frames < 4:
        values = interpolate.interp1d(t_old, src, axis=0, kind="linear")(t_new)
    else:
        values = interpolate.CubicSpline(t_old, src, axis=0)(t_new)
    return clip.with_values(values, fps=fps)


def lowpass(clip: MotionClip, cutoff_hz: float, *, order: int = 4, channels: str = "all") -> MotionClip:
    """Zero-phase Butterworth low-pass filter (``scipy.signal.butter`` + ``sosfiltfilt``).

    Parameters
    ----------
    clip : MotionClip
        The clip to filter, at its own frame rate.
    cutoff_hz : float
        -3 dB frequency of each pass; must be below the Nyquist frequency ``fps / 2``.
    order : int
        Filter order, 1 to 10 (the forward-backward pass doubles the effective order).
    channels : {"all", "rotations", "positions"}
        The channels filtered; the others keep their values.

    Returns
    -------
    MotionClip
        Rotation channels come back unwrapped (filtered or not); a one-frame clip is
        returned as a copy.

    Raises
    ------
    ParameterError
        If ``cutoff_hz`` is not positive or not below the Nyquist frequency, ``order`` is
        out of range, or ``channels`` is not allowed.
    """
    cutoff_hz = check_positive("cutoff_hz", cutoff_hz)
    order = check_int("order", order, minimum=1, maximum=10)
    check_option("channels", channels, ("all", "rotations", "positions"))
    nyquist = clip.fps / 2
    if cutoff_hz >= nyquist:
        raise ParameterError(f"cutoff_hz must be below the Nyquist frequency {nyquist:g} Hz "
                             f"(fps {clip.fps:g}); got {cutoff_hz:g}")
    sos = signal.butter(order, cutoff_hz, btype="low", fs=clip.fps, output="sos")
    padlen = min(clip.n_frames - 1, 3 * (2 * len(sos) + 1))
    if clip.n_frames < 2:
        return clip.copy()
    mask = {"all": np.ones(clip.n_dofs, bool), "rotations": clip.skeleton.rotation_mask,
            "positions": clip.skeleton.position_mask}[channels]
    values = unwrap_angles(clip).values
    values[:, mask] = signal.sosfiltfilt(sos, values[:, mask], axis=0, padlen=padlen)
    return clip.with_values(values)


def joint_speed(clip: MotionClip) -> np.ndarray:
    """Mean speed of all joints per frame, shape (n_frames,), skeleton units per second.

    Parameters
    ----------
    clip : MotionClip
        The clip whose joint positions (forward kinematics) give the speed.

    Returns
    -------
    ndarray, shape (n_frames,)
        Mean over joints of the frame-to-frame displacement times ``fps``; the first
        frame repeats the second's value (zeros for a one-frame clip).
    """
    p = clip.positions()
    if clip.n_frames < 2:
        return np.zeros(clip.n_frames)
    v = np.linalg.norm(np.diff(p, axis=0), axis=2).mean(axis=1) * clip.fps
    return np.concatenate([v[:1], v])


def idle_range(clip: MotionClip, *, threshold: float = 0.2, min_idle: float = 0.25) -> tuple[int, int]:
    """The frames ``(start, stop)`` between the still frames at the start and the end of a
    clip (the whole clip when nothing is still).

    A frame is idle when the mean joint speed, smoothed over 0.2 s, is below
    ``threshold`` times the clip's median moving speed (the median over frames faster
    than a tenth of the maximum). Only idle runs of at least ``min_idle`` seconds that
    touch the start or the end count; the middle is never touched.

    Parameters
    ----------
    clip : MotionClip
        A recording that may start and end with the actor standing still.
    threshold : float
        Fraction (> 0) of the median moving speed below which a frame is still.
    min_idle : float
        Shortest still run, seconds (>= 0), that is cut.

    Returns
    -------
    start, stop : int
        Frames ``start`` to ``stop - 1`` are kept; ``(0, n_frames)`` when nothing is cut
        or fewer than two frames would be left.

    Raises
    ------
    ParameterError
        If ``threshold`` is not > 0 or ``min_idle`` is negative.
    """
    threshold = check_positive("threshold", threshold)
    min_idle = check_positive("min_idle", min_idle, allow_zero=True)
    speed = joint_speed(clip)
    width = max(1, int(round(0.2 * clip.fps)))
    smooth = np.convolve(speed, np.ones(width) / width, mode="same")
    if smooth.max() <= 0:
        return 0, clip.n_frames
    idle = smooth < threshold * np.median(smooth[smooth > 0.1 * smooth.max()])
    start = 0
    while start < clip.n_frames and idle[start]:
        start += 1
    stop = clip.n_frames
    while stop > start and idle[stop - 1]:
        stop -= 1
    min_frames = int(round(min_idle * clip.fps))
    start = 0 if start < min_frames else start
    stop = clip.n_frames if clip.n_frames - stop < min_frames else stop
    return (0, clip.n_frames) if stop - start < 2 else (start, stop)


def trim_idle(clip: MotionClip, *, threshold: float = 0.2, min_idle: float = 0.25) -> MotionClip:
    """The clip without the still frames at its start and end (:func:`idle_range`).

    Parameters
    ----------
    clip : MotionClip
        A recording that may start and end with the actor standing still.
    threshold : float
        Fraction of the median moving speed below which a frame is still.
    min_idle : float
        Shortest still run, seconds, that is cut.

    Returns
    -------
    MotionClip
        A subclip (``metadata["frame_range"]`` says which frames), or a copy when nothing
        is cut.

    Raises
    ------
    ParameterError
        As :func:`idle_range`.
    """
    start, stop = idle_range(clip, threshold=threshold, min_idle=min_idle)
    return clip.subclip(start, stop) if (start, stop) != (0, clip.n_frames) else clip.copy()


def drop_joints(clip: MotionClip, semantic=("left_fingers", "right_fingers", "left_toe", "right_toe")) -> MotionClip:
    """Zero the rotations of minor joints (fingers and toes by default) and all below them.

    Etemad (2014, 5.2.2) removes fingers and toes before building point-light stimuli;
    zeroing keeps the skeleton (and files) compatible while the joints stop moving.

    Parameters
    ----------
    clip : MotionClip
        The clip whose minor joints are zeroed; its skeleton's semantic joints say which are
        minor.
    semantic : sequence of str
        Semantic joints (see :data:`motion_core.families.SEMANTIC_JOINTS`) whose rotation
        channels, and those of every joint below them, are set to 0 degrees; joints the
        skeleton's map lacks are skipped.

    Returns
    -------
    MotionClip

    Raises
    ------
    SkeletonError
        If the skeleton's family cannot be detected.
    """
    jmap = joint_map(clip.skeleton, family=clip.metadata.get("family"))
    values = clip.values.copy()
    rot = clip.skeleton.rotation_mask
    for s in semantic:
        if s in jmap:
            for j in clip.skeleton.descendants(jmap[s]):
                cols = [c for c in clip.skeleton.joint_columns(j) if rot[c]]
                values[:, cols] = 0.0
    return clip.with_values(values)
