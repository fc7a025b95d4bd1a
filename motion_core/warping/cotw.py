"""Correlation-optimized time warping (CoTW), Etemad (2014), chapter 4.

Public functions tidy and check their input, then call the private kernel
(:mod:`._cotw_kernel`). CoTW adapts correlation optimized warping for chromatograms
(Nielsen, Carstensen & Smedsgaard 1998) to multi-DOF motion: one warp shared by all
DOFs, a weighted correlation objective (Eq. 4.5), and a dynamic programme over segment
boundaries (Table 4.1, whose bounds are corrected here; see docs/errata.md).
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from .._checks import check_int, check_positive
from ..errors import ParameterError
from . import _cotw_kernel as kernel
from ._utw import interp_rows, utw
from ._result import Warp
from ._validate import as_weights, matching_pair


class ZeroVarianceWarning(UserWarning):
    """Some DOFs were constant in some segments and left out of those segments' score."""


@dataclass(frozen=True)
class CoTWResult(Warp):
    """What :func:`cotw` found.

    Attributes
    ----------
    warped : ndarray, shape (m, n_dofs)
        The input warped onto the reference's time axis (``m`` = reference frames).
    boundaries : ndarray of int, shape (c + 1,)
        Output segment boundaries ``Y`` (frames of the reference's axis).
    input_boundaries : ndarray of int, shape (c + 1,)
        The segments' knots ``X`` on the length-matched input.
    eta : ndarray of int, shape (c,)
        Stretch of each segment in frames; sums to zero.
    score : float
        The objective: the sum over segments of the weighted correlations.
    segment_scores : ndarray, shape (c,)
    frame_map : ndarray, shape (m,)
        For each output frame, the input time it shows, in frames of the original input.
    length_matched_map : ndarray, shape (m,)
        The same in frames of the length-matched input (piecewise linear through the
        knots ``(boundaries, input_boundaries)``).
    segment_length, slack : int
    constant_dofs : ndarray of int
        DOFs constant over the whole input or reference; they do not count at all.
    excluded : list of ndarray
        Per segment, the DOFs left out because they were constant in that segment.
    """

    warped: np.ndarray
    boundaries: np.ndarray
    input_boundaries: np.ndarray
    eta: np.ndarray
    score: float
    segment_scores: np.ndarray
    frame_map: np.ndarray
    length_matched_map: np.ndarray
    segment_length: int
    slack: int
    constant_dofs: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    excluded: list = field(default_factory=list)

    method = "CoTW"

    @property
    def n_segments(self) -> int:
        return len(self.eta)


def check_parameters(m: int, segment_length, slack) -> tuple[int, int]:
    """Validate ``(lambda, delta)`` for a reference of ``m`` frames (Etemad 2014, 4.3: ``delta <= lambda - 4``).

    Parameters
    ----------
    m : int
        Frames of the reference.
    segment_length : int
        ``lambda``, ``4 <= lambda <= m // 2``.
    slack : int
        ``delta``, ``0 <= delta <= lambda - 4``.

    Returns
    -------
    segment_length, slack : int

    Raises
    ------
    ParameterError
        If either is not an integer or is out of its range.

    Examples
    --------
    >>> check_parameters(120, 20, 8)
    (20, 8)
    >>> check_parameters(120, 20, 17)
    Traceback (most recent call last):
    ...
    motion_core.errors.ParameterError: slack must be <= segment_length - 4 = 16 (Etemad 2014, 4.3); got 17
    """
    lam = check_int("segment_length", segment_length, minimum=4)
    delta = check_int("slack", slack, minimum=0)
    if lam > m // 2:
        raise ParameterError(f"segment_length must be <= m/2 = {m // 2} for a reference of {m} frames "
                             f"(only then are there two segments to warp); got {lam}")
    if delta > lam - 4:
        raise ParameterError(f"slack must be <= segment_length - 4 = {lam - 4} (Etemad 2014, 4.3); got {delta}")
    return lam, delta


def cotw(x, reference, segment_length: int, slack: int, weights=None, *, zero_tol: float = 1e-6,
         dof_names=None) -> CoTWResult:
    """Warp ``x`` onto ``reference`` by correlation-optimized time warping.

    Parameters
    ----------
    x : array_like, shape (m_x, n_dofs)
        Input trajectories (unwrap angles first).
    reference : array_like, shape (m, n_dofs)
        Reference trajectories; never modified.
    segment_length : int
        ``lambda``: frames per segment of the length-matched input, ``4 <= lambda <= m/2``.
    slack : int
        ``delta``: how far each segment may stretch or shrink, ``0 <= delta <= lambda - 4``.
    weights : array_like, shape (n_dofs,), optional
        DOF weights ``u_i >= 0`` (Eq. 4.5); all ones by default.
    zero_tol : float
        A DOF whose standard deviation is below ``zero_tol`` times its largest absolute
        value is constant. Constant over the whole input or reference, it is dropped
        (``constant_dofs``); constant within a segment's window, it is left out of that
        segment's sum and the other weights are rescaled to the same total
        (docs/methods/ch4_cotw.md), and a :class:`ZeroVarianceWarning` names it.
    dof_names : list of str, optional
        Names for the warning.

    Returns
    -------
    CoTWResult

    See Also
    --------
    motion_core.warping.clips.cotw_clip : CoTW on motion clips.
    motion_core.warping.baselines.utw_warp : UTW as a baseline warp, length-matching only.
    motion_core.warping.baselines.dtw_warp : Dynamic time warping (and derivative DTW) onto the reference.
    motion_core.warping.baselines.ctw_warp : Canonical time warping onto the reference.
    motion_core.warping.search.choose_parameters : Segment length and slack by eq. (4.8).
    distortion : The distortion ``h`` of eq. (4.7).

    References
    ----------
    .. [1] Etemad 2014, section 4.2, eqs. (4.1)-(4.5), and the optimisation of section
       4.2.3: S. A. Etemad, *Perceptually guided processing of style and affect in human
       motion for multimedia applications*, PhD thesis, Carleton University, Ottawa,
       2014.
    .. [2] N.-P. V. Nielsen, J. M. Carstensen, J. Smedsgaard, "Aligning of single and
       multiple wavelength chromatographic profiles for chemometric data analysis using
       correlation optimised warping", *J. Chromatogr. A* 805 (1998) 17-35.

    Examples
    --------
    Identical input and reference give the identity warp:

    >>> import numpy as np
    >>> t = np.linspace(0, 4 * np.pi, 120)
    >>> x = np.column_stack([np.sin(t), np.cos(2 * t)])
    >>> res = cotw(x, x, segment_length=20, slack=8)
    >>> bool(np.allclose(res.frame_map, np.arange(120))), res.boundaries.tolist()
    (True, [0, 20, 40, 60, 80, 100, 119])
    """
    xa, ref = matching_pair(x, reference)
    m, n = ref.shape
    lam, delta = check_parameters(m, segment_length, slack)
    u = as_weights(weights, n)
    x_lm = utw(xa, m)
    zero_tol = check_positive("zero_tol", zero_tol)
    # a DOF is constant where its standard deviation is below zero_tol times its magnitude
    # (exported files carry rounding noise of about 1e-6 relative on constant channels)
    magnitude = np.maximum(np.abs(ref).max(axis=0), np.abs(x_lm).max(axis=0))
    tol_all = zero_tol * np.maximum(magnitude, 1e-300)
    constant = np.flatnonzero((ref.std(axis=0) <= tol_all) | (x_lm.std(axis=0) <= tol_all))
    # DOFs that never move carry no timing; they leave the objective altogether
    u_eff = u.copy()
    u_eff[constant] = 0.0
    if not np.any(u_eff > 0):
        raise ParameterError("every DOF with a non-zero weight is constant in x or the reference: "
                             "there is nothing to align")
    keep = np.flatnonzero(u_eff > 0)
    tol = tol_all[keep]
    Y, score, seg_scores, excluded = kernel.solve(x_lm[:, keep], ref[:, keep], lam, delta, u_eff[keep], tol)
    excluded = [keep[e] for e in excluded]
    _warn_excluded(excluded, dof_names)
    X, _ = kernel.layout(m, lam)
    lm_map = np.interp(np.arange(m), Y, X)
    warped = interp_rows(x_lm, lm_map)
    frame_map = lm_map * ((xa.shape[0] - 1) / (m - 1))
    return CoTWResult(warped=warped, boundaries=Y, input_boundaries=X, eta=np.diff(Y) - np.diff(X),
                      score=score, segment_scores=seg_scores, frame_map=frame_map,
                      length_matched_map=lm_map, segment_length=lam,
                      slack=delta, constant_dofs=constant, excluded=excluded)


def _warn_excluded(excluded, dof_names):
    hit = {}
    for k, dofs in enumerate(excluded):
        for d in dofs:
            hit.setdefault(int(d), []).append(k)
    if not hit:
        return
    label = (lambda d: dof_names[d]) if dof_names is not None else (lambda d: f"DOF {d}")
    parts = [f"{label(d)} (segments {', '.join(map(str, segs))})" for d, segs in sorted(hit.items())]
    warnings.warn("CoTW: constant within a segment, left out of that segment's correlation with the "
                  "other weights rescaled: " + "; ".join(parts), ZeroVarianceWarning, stacklevel=3)


def weighted_correlation(a, b, weights=None, *, zero_tol: float = 1e-6) -> float:
    """Weighted mean over DOFs of Pearson's correlation of whole trajectories (Eq. 4.3),
    constant DOFs left out: the ``rho`` of Eq. 4.8.

    Parameters
    ----------
    a, b : array_like, shape (m, n_dofs)
        Two sequences of the same frames and DOFs (1-D: one DOF).
    weights : array_like, shape (n_dofs,), optional
        DOF weights ``>= 0``; all ones by default.
    zero_tol : float
        A DOF whose centred norm is below ``zero_tol`` times its largest absolute value
        (times ``sqrt(m)``) in either sequence is constant.

    Returns
    -------
    float
        NaN when every weighted DOF is constant.

    Raises
    ------
    ParameterError
        If the arrays or weights are invalid or the frame counts differ.

    See Also
    --------
    motion_core.warping.cotw.cotw : The warp that maximises it segment by segment (eq. (4.5)).
    distortion : The distortion ``h`` of eq. (4.7).

    References
    ----------
    .. [1] Etemad 2014, section 4.2.2, eqs. (4.3) and (4.5); section 4.3, eq. (4.8): S.
       A. Etemad, *Perceptually guided processing of style and affect in human motion
       for multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 40)
    >>> round(weighted_correlation(np.sin(t), -np.sin(t)), 6)
    -1.0
    """
    a, b = matching_pair(a, b)
    if a.shape[0] != b.shape[0]:
        raise ParameterError(f"a and b must have the same number of frames; got {a.shape[0]} and {b.shape[0]}")
    u = as_weights(weights, a.shape[1])
    ac, bc = a - a.mean(axis=0), b - b.mean(axis=0)
    na, nb = np.sqrt((ac ** 2).sum(axis=0)), np.sqrt((bc ** 2).sum(axis=0))
    small = zero_tol * np.maximum(np.abs(a).max(axis=0), np.abs(b).max(axis=0)) * np.sqrt(a.shape[0])
    ok = (na > small) & (nb > small) & (u > 0)
    if not ok.any():
        return float("nan")
    rho = (ac[:, ok] * bc[:, ok]).sum(axis=0) / (na[ok] * nb[ok])
    return float((u[ok] * rho).sum() / u[ok].sum())


def distortion(warped, x_length_matched, weights=None) -> float:
    """Distortion ``h`` of Etemad (2014, Eq. 4.7).

    ``h_i = (||diff(warped_i)|| - ||diff(x_i)||) / ||diff(x_i)||`` for each DOF, both on
    the length-matched input (so the uniform part of the warp does not count), combined
    as a weighted mean. DOFs that do not move are left out.

    Parameters
    ----------
    warped : array_like, shape (m, n_dofs)
        The warp's output.
    x_length_matched : array_like, shape (m, n_dofs)
        The input after UTW to ``m`` frames.
    weights : array_like, shape (n_dofs,), optional
        DOF weights ``>= 0``; all ones by default.

    Returns
    -------
    float
        0 for no distortion (or when no weighted DOF moves).

    Raises
    ------
    ParameterError
        If the arrays or weights are invalid or the frame counts differ.

    See Also
    --------
    motion_core.warping.cotw.cotw : The warp it measures.
    motion_core.warping.search.choose_parameters : Trades it against correlation (eq. (4.8)).

    References
    ----------
    .. [1] Etemad 2014, section 4.3, eqs. (4.6)-(4.7): S. A. Etemad, *Perceptually
       guided processing of style and affect in human motion for multimedia
       applications*, PhD thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.linspace(0, 1, 11)[:, None]
    >>> float(distortion(x, x))
    0.0
    """
    w, x = matching_pair(warped, x_length_matched)
    if w.shape[0] != x.shape[0]:
        raise ParameterError("warped and x_length_matched must have the same number of frames; "
                             f"got {w.shape[0]} and {x.shape[0]}")
    u = as_weights(weights, x.shape[1])
    nw = np.linalg.norm(np.diff(w, axis=0), axis=0)
    nx = np.linalg.norm(np.diff(x, axis=0), axis=0)
    ok = nx > 1e-12 * max(1.0, float(nx.max()))
    h = np.where(ok, (nw - nx) / np.where(ok, nx, 1.0), 0.0)
    uo = u * ok
    return float((uo * h).sum() / uo.sum()) if uo.sum() > 0 else 0.0
