"""Comparing warping methods as Etemad (2014, 4.5) does: run time (Table 4.3) and
alignment quality (Fig. 4.14) of UTW, DTW, CTW and CoTW on pairs of sequences.

* :func:`moving_joint_angles` - a clip's joint-angle trajectories (unwrapped rotation
  channels that move), the thesis's trajectories for warping;
* :func:`cut_pairs` - pairs of an input of about ``stretch * L`` frames and a reference of
  ``L`` frames, cut from two different sequences, for given lengths ``L``;
* :func:`time_warps` - median seconds of each method on each pair;
* :func:`warp_quality` - per method the distance per frame per DOF to the reference, the
  correlation with it and the repeated ("still") output frames, CoTW with its
  parameters searched (Eq. 4.8).
"""
from __future__ import annotations

import time

import numpy as np

from .._checks import check_int
from ..errors import ParameterError

METHODS = ("UTW", "DTW", "CTW", "CoTW")


def moving_joint_angles(clip) -> np.ndarray:
    """Unwrapped rotation channels that move, shape (n_frames, n_moving): the thesis's
    joint-angle trajectories (about 60 DOFs for Bandai).

    Parameters
    ----------
    clip : MotionClip
        The clip; a channel moves when its standard deviation is above 1e-6 of its
        largest absolute value.
    """
    from ..preparation import unwrap_angles

    values = unwrap_angles(clip).values[:, clip.skeleton.rotation_mask]
    moving = values.std(axis=0) > 1e-6 * np.maximum(np.abs(values).max(axis=0), 1e-300)
    return values[:, moving]


def cut_pairs(arrays, lengths, rng, *, stretch: float = 1.1) -> list:
    """For each length ``L``: ``(input, reference)``, the first ``round(stretch * L)``
    frames of one array and the first ``L`` of another, both long enough, on the DOFs all
    arrays share (the first ``n`` columns, ``n`` the smallest width).

    Parameters
    ----------
    arrays : sequence of array_like, each shape (n_frames, n_dofs)
        At least two sequences to cut from.
    lengths : iterable of int
        The reference lengths ``L`` in frames, each at least 2; one pair per length.
    rng : numpy.random.Generator
        Picks the two sequences of each pair, among those long enough.
    stretch : float, default 1.1
        The input's length as a multiple of the reference's.
    """
    arrays = [np.asarray(a, float) for a in arrays]
    if len(arrays) < 2:
        raise ParameterError(f"need at least two sequences to cut pairs from; got {len(arrays)}")
    n = min(a.shape[1] for a in arrays)
    pairs = []
    for L in lengths:
        L = check_int("length", L, minimum=2)
        L_in = int(round(stretch * L))
        ok = [k for k, a in enumerate(arrays) if a.shape[0] >= max(L_in, L)]
        if len(ok) < 2:
            raise ParameterError(f"fewer than two sequences have {L_in} frames for a pair of length {L}")
        i, j = rng.choice(ok, 2, replace=False)
        pairs.append((arrays[i][:L_in, :n], arrays[j][:L, :n]))
    return pairs


def time_warps(pairs, methods: dict, repeats: int = 3) -> dict:
    """Median wall-clock seconds of each method on each pair: ``{name: [seconds per
    pair]}``. ``methods`` maps a name to ``fn(x, reference)``; every method runs on a pair
    before the next pair, so all see the same machine load.

    Parameters
    ----------
    pairs : sequence of (ndarray, ndarray)
        ``(input, reference)`` pairs, as :func:`cut_pairs` gives.
    methods : dict
        Method name -> ``fn(x, reference)``, the warp to time.
    repeats : int, default 3
        Runs of each method on each pair; the median is kept (at least 1).
    """
    repeats = check_int("repeats", repeats, minimum=1)
    out = {name: [] for name in methods}
    for x, ref in pairs:
        for name, fn in methods.items():
            times = []
            for _ in range(repeats):
                t0 = time.perf_counter()
                fn(x, ref)
                times.append(time.perf_counter() - t0)
            out[name].append(float(np.median(times)))
    return out


def warp_quality(x, reference, *, segment_lengths=None, slacks=None, methods=METHODS, v: float = 0.0) -> dict:
    """Alignment of ``x`` onto ``reference`` by each method (Etemad 2014, Fig. 4.14).

    Returns ``{method: {"distance": mean |warped - reference| per frame per DOF,
    "correlation": weighted_correlation(warped, reference), "still_frames": repeated
    output frames}}``; CoTW's ``(lambda, delta)`` is searched over the given grid
    (:func:`choose_parameters`) and reported as ``"segment_length"``, ``"slack"``.
    ``"CTW-d"`` (CTW started from the DTW path) may be asked for too.

    Parameters
    ----------
    x : ndarray, shape (n_frames_x, n_dofs)
        The sequence to align.
    reference : ndarray, shape (n_frames, n_dofs)
        The sequence to align onto.
    segment_lengths, slacks : sequence of int, optional
        CoTW's grid of ``lambda`` and ``delta`` in frames;
        :func:`motion_core.warping.search.default_grid` when omitted.
    methods : sequence of str, default ("UTW", "DTW", "CTW", "CoTW")
        The methods to run, each one of those or ``"CTW-d"``.
    v : float, default 0.0
        Weight of the distortion in CoTW's parameter search (Eq. 4.8); 0 chooses by
        correlation alone.
    """
    from .baselines import ctw_warp, dtw_warp, utw_warp
    from .cotw import weighted_correlation
    from .search import choose_parameters

    runs = {"UTW": lambda: utw_warp(x, reference), "DTW": lambda: dtw_warp(x, reference),
            "CTW": lambda: ctw_warp(x, reference), "CTW-d": lambda: ctw_warp(x, reference, init="dtw")}
    out = {}
    for method in methods:
        if method == "CoTW":
            search = choose_parameters(x, reference, v=v, segment_lengths=segment_lengths, slacks=slacks)
            res, extra = search.result, {"segment_length": search.segment_length, "slack": search.slack}
        elif method in runs:
            res, extra = runs[method](), {}
        else:
            raise ParameterError(f"method must be one of {', '.join((*runs, 'CoTW'))}; got {method!r}")
        out[method] = {"distance": float(np.mean(np.abs(res.warped - reference))),
                       "correlation": weighted_correlation(res.warped, reference),
                       "still_frames": int(res.repeated_frames), **extra}
    return out


def joint_angle_pair(a, b) -> tuple[np.ndarray, np.ndarray]:
    """The unwrapped rotation channels of two clips of one skeleton, on the DOFs that move
    in either (so column ``k`` is the same DOF in both): ``(values_a, values_b)``.

    Parameters
    ----------
    a, b : MotionClip
        Two clips of the same skeleton (same DOF names).
    """
    from ..preparation import unwrap_angles

    if tuple(a.dof_names) != tuple(b.dof_names):
        raise ParameterError(f"clips {a.name!r} and {b.name!r} have different skeletons; a pair needs one")
    mask = a.skeleton.rotation_mask
    va, vb = unwrap_angles(a).values[:, mask], unwrap_angles(b).values[:, mask]

    def moving(v):
        return v.std(axis=0) > 1e-6 * np.maximum(np.abs(v).max(axis=0), 1e-300)

    keep = moving(va) | moving(vb)
    return va[:, keep], vb[:, keep]
