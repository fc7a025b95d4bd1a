"""Gait-cycle segmentation: split a walk into loopable cycles.

A cycle here is one step of each foot (heel strike to the next heel strike of the same
foot), which the thesis calls a "two-step" or "two-stride" cycle (Etemad 2014, 5.2.2;
its chapter 7 features sway once per step). A good cycle starts and ends in nearly the same pose so it loops
seamlessly; its closure error says how nearly.

Automatic segmentation works on positions, so it is the same for every skeleton family:

* ``"hip"``: hip flexion, the forward component of the thigh (hip to knee) relative to the
  body's facing direction; its maxima (leg furthest forward) fall near heel strike.
* ``"foot"``: the height of one ankle; its maxima fall in mid-swing.

The period comes from the signal's autocorrelation, events from ``scipy.signal.find_peaks``;
every cycle starts at the same phase after its event (so cycles of different clips
correspond), and its closing frame is moved by a few frames to where the pose best
matches its start.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal as sps

from ._checks import check_int, check_option, check_positive
from .clip import MotionClip
from .errors import SegmentationError
from .families import JointMap, joint_map
from .preparation import horizontal_axes
from .infrastructure.docs import fill_doc

_AXES = {"x": 0, "y": 1, "z": 2}


@dataclass(frozen=True)
class GaitCycle:
    """One cycle of a walk.

    Attributes
    ----------
    start, stop : int
        First frame and closing frame; ``pose(stop)`` nearly equals ``pose(start)``, so a
        loop plays frames ``start .. stop - 1`` and starts again.
    fps : float
    closure_error : float
        Root-relative RMS distance over joints between the start and closing poses,
        skeleton units.
    closure_relative : float
        ``closure_error`` divided by the body height.
    accepted : bool
        False for cycles whose length is far from the median or that do not close.
    reason : str
        Why a cycle was not accepted ("" when it was).
    """

    start: int
    stop: int
    fps: float
    closure_error: float
    closure_relative: float
    accepted: bool = True
    reason: str = ""

    @property
    def n_frames(self) -> int:
        return self.stop - self.start

    @property
    def duration(self) -> float:
        return self.n_frames / self.fps


def _root_relative(clip: MotionClip, jmap: JointMap) -> np.ndarray:
    """Positions of the pelvis and every joint below it, minus the pelvis's horizontal
    position (joints above the pelvis, such as a static dummy root, are left out)."""
    p = clip.positions()
    horiz = list(horizontal_axes(clip.up_axis))
    body = clip.skeleton.descendants(jmap["pelvis"])
    rel = p[:, body].copy()
    rel[:, :, horiz] -= p[:, jmap["pelvis"], None][:, :, horiz]
    return rel


def body_height(positions: np.ndarray, up_axis: str = "y") -> float:
    """Median over frames of the vertical extent of the joints (skeleton units).

    Parameters
    ----------
    positions : ndarray, shape (n_frames, n_joints, 3)
        Joint positions, skeleton units.
    up_axis : {"x", "y", "z"}
        The vertical axis.

    Returns
    -------
    float
        Skeleton units.
    """
    up = _AXES[up_axis]
    return float(np.median(np.ptp(positions[:, :, up], axis=1)))


@fill_doc
def closure_error(clip: MotionClip, start: int, stop: int, *, jmap: JointMap | None = None,
                  _rel: np.ndarray | None = None) -> tuple[float, float]:
    """Absolute and height-relative closure error between frames ``start`` and ``stop``.

    The error is the RMS over joints of the distance between the two poses, with each
    pose's pelvis moved to the same horizontal place (joints above the pelvis left out).

    Parameters
    ----------
    clip : MotionClip
        The walk the frames belong to.
    start, stop : int
        The two frames compared.
    %(jmap)s

    Returns
    -------
    error : float
        Skeleton units.
    relative : float
        ``error`` divided by the body height (:func:`body_height`).

    Raises
    ------
    SkeletonError
        If the skeleton's family (its pelvis) cannot be found.
    """
    jmap = jmap or joint_map(clip.skeleton, family=clip.metadata.get("family"))
    rel = _root_relative(clip, jmap) if _rel is None else _rel
    err = float(np.sqrt(np.mean(np.sum((rel[stop] - rel[start]) ** 2, axis=1))))
    return err, err / max(body_height(rel, clip.up_axis), 1e-12)


@fill_doc
def gait_signal(clip: MotionClip, method: str = "hip", side: str = "left", *,
                jmap: JointMap | None = None) -> np.ndarray:
    """The 1-D signal segmentation uses, shape (n_frames,).

    ``"hip"``: sine of the hip flexion angle of ``side`` (dimensionless, + = forward);
    ``"foot"``: height of that side's ankle (skeleton units).

    Parameters
    ----------
    clip : MotionClip
        A walk; its skeleton's semantic joints (hip, knee, ankle) give the signal.
    method : {"hip", "foot"}
        What the signal is (above): the hip's flexion, or the ankle's height.
    side : {"left", "right"}
        Whose hip or ankle: the leg whose steps the cycles follow.
    %(jmap)s

    Returns
    -------
    ndarray, shape (n_frames,)

    Raises
    ------
    ParameterError
        If ``method`` or ``side`` is not allowed.
    SkeletonError
        If the map lacks a joint the signal needs.
    """
    check_option("method", method, ("hip", "foot"))
    check_option("side", side, ("left", "right"))
    jmap = jmap or joint_map(clip.skeleton, family=clip.metadata.get("family"))
    p = clip.positions()
    up = np.zeros(3)
    up[_AXES[clip.up_axis]] = 1.0
    if method == "foot":
        return p[:, jmap[f"{side}_ankle"], _AXES[clip.up_axis]].copy()
    hip = p[:, jmap[f"{side}_hip"]]
    knee = p[:, jmap[f"{side}_knee"]]
    across = p[:, jmap["right_hip"]] - p[:, jmap["left_hip"]]
    forward = np.cross(up, across)
    forward /= np.maximum(np.linalg.norm(forward, axis=1, keepdims=True), 1e-12)
    thigh = knee - hip
    thigh /= np.maximum(np.linalg.norm(thigh, axis=1, keepdims=True), 1e-12)
    return np.einsum("ni,ni->n", thigh, forward)


def estimate_period(sig: np.ndarray, fps: float, *, min_period: float = 0.6,
                    max_period: float = 2.0) -> float:
    """Gait-cycle period (seconds) from the autocorrelation of ``sig``.

    The period is the first autocorrelation peak between ``min_period`` and
    ``max_period`` that reaches 80% of the highest one there (multiples of the period
    peak too), refined to a fraction of a frame by a parabola through its neighbours.

    Parameters
    ----------
    sig : array_like, shape (n_frames,)
        A gait signal (:func:`gait_signal`).
    fps : float
        Frame rate of ``sig``, Hz.
    min_period, max_period : float
        The range searched, seconds.

    Returns
    -------
    float
        Seconds.

    Raises
    ------
    SegmentationError
        If the signal is too short for the range or does not vary.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(600) / 120
    >>> round(estimate_period(np.sin(2 * np.pi * t / 1.1), 120), 2)
    1.1
    """
    x = np.asarray(sig, float) - np.mean(sig)
    n = len(x)
    lo, hi = int(np.floor(min_period * fps)), int(np.ceil(max_period * fps))
    hi = min(hi, n - 2)
    if hi <= lo + 1 or np.std(x) < 1e-9 * max(1.0, float(np.abs(sig).max())):
        raise SegmentationError(
            f"clip too short or too still to find a gait period between {min_period:g} and "
            f"{max_period:g} s ({n} frames at {fps:g} fps)")
    ac = sps.correlate(x, x, mode="full")[n - 1:]
    ac /= ac[0]
    lags = np.arange(lo, hi + 1)
    peaks, _ = sps.find_peaks(ac[lo - 1:hi + 2])
    peaks = peaks + lo - 1
    peaks = peaks[(peaks >= lo) & (peaks <= hi)]
    if len(peaks):
        # the first peak nearly as high as the highest: multiples of the period also peak
        strong = peaks[ac[peaks] >= 0.8 * ac[peaks].max()]
        best = int(strong[0])
    else:
        best = int(lags[np.argmax(ac[lags])])
    if 0 < best < n - 1:  # parabolic refinement to sub-frame precision
        a, b, c = ac[best - 1], ac[best], ac[best + 1]
        denom = a - 2 * b + c
        shift = 0.5 * (a - c) / denom if denom != 0 else 0.0
        return (best + float(np.clip(shift, -0.5, 0.5))) / fps
    return best / fps


@fill_doc
def segment_cycles(clip: MotionClip, *, method: str = "auto", side: str = "left",
                   min_period: float = 0.6, max_period: float = 2.0, refine: float = 0.1,
                   duration_tolerance: float = 0.2, closure_tolerance: float = 0.05, phase: float = 0.0,
                   jmap: JointMap | None = None, accepted_only: bool = False) -> list[GaitCycle]:
    """Find gait cycles automatically.

    Parameters
    ----------
    clip : MotionClip
        A walk of at least one full cycle.
    method : {"auto", "hip", "foot"}
        ``"auto"`` uses hip flexion when hips and knees are known, else foot height.
    side : {"left", "right"}
        Which leg's events delimit the cycles.
    min_period, max_period : float
        Plausible gait-cycle durations, seconds.
    refine : float
        Each cycle's closing frame may move by up to this fraction of the period to
        where its pose best matches the start pose.
    duration_tolerance : float
        A cycle whose duration differs from the median by more than this fraction is
        not accepted (the first and last, transitional cycles of a take usually).
    closure_tolerance : float
        A cycle whose ``closure_relative`` exceeds this is not accepted.
    phase : float
        Where cycles start, as a fraction of the period after the event (0 to 1). The
        same for every cycle and clip, so cycles correspond and can be averaged; on the
        Bandai walks every phase closes about equally well (median 1.3-1.7%% of body
        height), and 0 (the hip-flexion peak, near heel strike) is as good as any.
    %(jmap)s
    accepted_only : bool
        Return only accepted cycles.

    Returns
    -------
    list of GaitCycle, in time order.

    Raises
    ------
    ParameterError
        If ``method`` or ``side`` is not allowed, ``min_period`` or ``max_period`` is not
        positive, or ``phase`` is negative.
    SegmentationError
        If ``phase >= 1``, ``max_period <= min_period``, no period can be found, fewer than
        two gait events are found, or no complete cycle fits in the clip.
    SkeletonError
        If the skeleton's family cannot be detected.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> cycles = segment_cycles(generate_walk("neutral", cycles=4, fps=30), accepted_only=True)
    >>> len(cycles) >= 3, all(c.closure_relative < 0.05 for c in cycles)
    (True, True)
    """
    check_option("method", method, ("auto", "hip", "foot"))
    phase = check_positive("phase", phase, allow_zero=True)
    if phase >= 1:
        raise SegmentationError(f"phase is a fraction of the cycle, 0 <= phase < 1; got {phase:g}")
    check_positive("min_period", min_period)
    check_positive("max_period", max_period)
    if max_period <= min_period:
        raise SegmentationError(f"max_period ({max_period:g}) must exceed min_period ({min_period:g})")
    jmap = jmap or joint_map(clip.skeleton, family=clip.metadata.get("family"))
    if method == "auto":
        method = "hip" if all(s in jmap for s in ("left_hip", "right_hip", "left_knee", "right_knee")) else "foot"
    sig = gait_signal(clip, method, side, jmap=jmap)
    period = estimate_period(sig, clip.fps, min_period=min_period, max_period=max_period)
    period_frames = period * clip.fps
    prominence = 0.25 * float(np.ptp(sig))
    events, _ = sps.find_peaks(sig, distance=max(1, int(0.7 * period_frames)), prominence=prominence)
    if len(events) < 2:
        raise SegmentationError(
            f"clip {clip.name!r}: found {len(events)} gait event(s) with method {method!r}; "
            f"a cycle needs two (is it a walk of at least one full cycle?)")
    rel = _root_relative(clip, jmap)
    height = max(body_height(rel, clip.up_axis), 1e-12)
    reach = int(round(refine * period_frames))
    # Every cycle starts at the same gait phase (the event plus `phase` of a period), so
    # cycles of different clips correspond frame by frame and can be averaged; the closing
    # frame alone is refined to where the pose matches the start best.
    raw = _refined_cycles(rel, events + int(round(phase * period_frames)), reach)
    if not raw:
        raise SegmentationError(f"clip {clip.name!r}: no complete cycle fits in {clip.n_frames} frames")
    median = float(np.median([b - s for s, b, _ in raw]))
    cycles = []
    for s, e, err in raw:
        reasons = []
        if abs((e - s) - median) > duration_tolerance * median:
            reasons.append(f"duration {(e - s) / clip.fps:.2f} s vs median {median / clip.fps:.2f} s")
        if err / height > closure_tolerance:
            reasons.append(f"closure error {100 * err / height:.1f}% of body height")
        cycles.append(GaitCycle(s, e, clip.fps, err, err / height, not reasons, "; ".join(reasons)))
    return [c for c in cycles if c.accepted] if accepted_only else cycles


def _refined_cycles(rel, starts, reach):
    """(start, closing frame, closure error) for consecutive starts; the closing frame may
    move by ``reach`` frames to where the pose matches the start best."""
    n = rel.shape[0]
    out = []
    for s, e in zip(starts[:-1], starts[1:]):
        if e >= n:
            break
        lo, hi = max(s + 1, e - reach), min(n - 1, e + reach)
        cands = np.arange(lo, hi + 1)
        errs = np.sqrt(np.mean(np.sum((rel[cands] - rel[s]) ** 2, axis=2), axis=1))
        out.append((int(s), int(cands[np.argmin(errs)]), float(errs.min())))
    return out


@fill_doc
def cycles_from_ranges(clip: MotionClip, ranges, *, jmap: JointMap | None = None) -> list[GaitCycle]:
    """Cycles from manual ``(start, stop)`` frame pairs (``stop`` is the closing frame).

    Parameters
    ----------
    clip : MotionClip
        The walk the frame ranges index into.
    ranges : iterable of (int, int)
        Frame pairs with ``0 <= start < stop <= n_frames - 1``.
    %(jmap)s

    Returns
    -------
    list of GaitCycle
        One per pair, all accepted, with their closure errors.

    Raises
    ------
    SegmentationError
        If an item is not a pair.
    ParameterError
        If a frame is not an integer in range.
    SkeletonError
        If the skeleton's family cannot be detected.
    """
    jmap = jmap or joint_map(clip.skeleton, family=clip.metadata.get("family"))
    rel = _root_relative(clip, jmap)
    height = max(body_height(rel, clip.up_axis), 1e-12)
    out = []
    for k, pair in enumerate(ranges):
        try:
            start, stop = pair
        except (TypeError, ValueError):
            raise SegmentationError(f"range {k}: expected (start, stop), got {pair!r}") from None
        start = check_int(f"range {k} start", start, minimum=0, maximum=clip.n_frames - 2)
        stop = check_int(f"range {k} stop", stop, minimum=start + 1, maximum=clip.n_frames - 1)
        err = float(np.sqrt(np.mean(np.sum((rel[stop] - rel[start]) ** 2, axis=1))))
        out.append(GaitCycle(start, stop, clip.fps, err, err / height))
    return out


def extract_cycle(clip: MotionClip, cycle: GaitCycle, *, include_closing_frame: bool = False) -> MotionClip:
    """The frames of one cycle as a clip (without the closing frame, so it loops).

    Parameters
    ----------
    clip : MotionClip
        The clip the cycle was found in.
    cycle : GaitCycle
        One cycle of ``clip`` (from :func:`segment_cycles` or :func:`cycles_from_ranges`):
        its start and closing frames.
    include_closing_frame : bool
        Keep the closing frame too (``n_frames + 1`` frames).

    Returns
    -------
    MotionClip
        Named ``<clip>_cycle<start>-<stop>``; ``metadata["closure_error"]`` holds the
        cycle's error (skeleton units).
    """
    stop = cycle.stop + 1 if include_closing_frame else cycle.stop
    sub = clip.subclip(cycle.start, stop)
    sub.name = f"{clip.name}_cycle{cycle.start:05d}-{cycle.stop:05d}"
    sub.metadata["closure_error"] = cycle.closure_error
    return sub


def write_cycles(clip: MotionClip, cycles, folder, *, include_rejected: bool = False):
    """Write one BVH per cycle and ``cycles.csv`` (frame ranges, durations, closure errors).

    Returns the path of the CSV. Existing files of the same names are replaced; nothing
    else in the folder is touched.

    Parameters
    ----------
    clip : MotionClip
        The clip the cycles were found in.
    cycles : sequence of GaitCycle
        The cycles of ``clip`` to write, accepted or (with ``include_rejected``) not.
    folder : str or Path
        Created if missing.
    include_rejected : bool
        Also write the BVH files of cycles that were not accepted (the CSV lists every
        cycle either way).

    Returns
    -------
    Path
        ``folder / "cycles.csv"``; its columns are ``clip``, ``cycle``, ``start``,
        ``stop``, ``frames``, ``duration_s``, ``closure_error``, ``closure_percent_height``,
        ``accepted``, ``reason`` and ``file`` (empty for a cycle not written).
    """
    import csv
    from pathlib import Path

    from .bvh import write_bvh

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    table = folder / "cycles.csv"
    with open(table, "w", newline="", encoding="utf-8") as fh:
        out = csv.writer(fh)
        out.writerow(["clip", "cycle", "start", "stop", "frames", "duration_s", "closure_error",
                      "closure_percent_height", "accepted", "reason", "file"])
        for k, c in enumerate(cycles):
            name = ""
            if c.accepted or include_rejected:
                name = f"{clip.name}_cycle{k:02d}.bvh"
                write_bvh(extract_cycle(clip, c), folder / name)
            out.writerow([clip.name, k, c.start, c.stop, c.n_frames, f"{c.duration:.4f}",
                          f"{c.closure_error:.4f}", f"{100 * c.closure_relative:.3f}", int(c.accepted),
                          c.reason, name])
    return table


def walk_cycles(walk: MotionClip, *, order: str = "start") -> list[MotionClip]:
    """The accepted gait cycles of a walk, as clips of its treadmill version (still frames
    at the ends trimmed, global displacement removed).

    ``order="middle"`` lists them from the middle of the take outwards: the first and the
    last cycles of a take are often the start-up and the slowing at the end of the
    walkway, poor stand-ins for steady walking when only a few are used.

    Parameters
    ----------
    walk : MotionClip
        A recorded or synthetic walk, as loaded (still frames and forward travel included).
    order : {"start", "middle"}
        Time order, or from the middle outwards (ties: the earlier first).

    Returns
    -------
    list of MotionClip
        Each cycle without its closing frame, so it loops.

    Raises
    ------
    ParameterError
        If ``order`` is not allowed.
    SegmentationError
        If no cycle can be found.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> cycles = walk_cycles(generate_walk("neutral", cycles=5, fps=30), order="middle")
    >>> len(cycles) >= 3 and cycles[0].n_frames > 10
    True
    """
    from .preparation import remove_global_displacement, trim_idle

    check_option("order", order, ("start", "middle"))
    walking = remove_global_displacement(trim_idle(walk))
    found = [extract_cycle(walking, c) for c in segment_cycles(walking, accepted_only=True)]
    if order == "middle":
        mid = (len(found) - 1) / 2
        found = [found[k] for k in sorted(range(len(found)), key=lambda k: (abs(k - mid), k))]
    return found


def round_robin(per_walk, limit: int | None = None) -> list:
    """``(walk index, item)`` pairs taken in turn from each walk's list (first items of
    every walk, then second items, ...), up to ``limit`` (None: all), so that every
    take contributes before any gives a second.

    Parameters
    ----------
    per_walk : sequence of sequence
        Per walk, its items in order of preference.
    limit : int, optional
        The most pairs returned.

    Returns
    -------
    list of (int, object)

    Examples
    --------
    >>> round_robin([["a1", "a2", "a3"], ["b1"]], 3)
    [(0, 'a1'), (1, 'b1'), (0, 'a2')]
    """
    queues = [list(items) for items in per_walk]
    out = []
    while (limit is None or len(out) < limit) and any(queues):
        for k, items in enumerate(queues):
            if items and (limit is None or len(out) < limit):
                out.append((k, items.pop(0)))
    return out
