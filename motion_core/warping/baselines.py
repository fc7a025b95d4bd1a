"""Baselines for comparison with CoTW (Etemad 2014, 4.5): UTW, DTW, derivative DTW and
canonical time warping, all returning the input on the reference's time axis.

DTW comes from dtw-python (its C dynamic programme); the warp of the input onto the
reference's frames from the path is ours. CTW (Zhou & De la Torre 2009, "Canonical time
warping for alignment of human behavior", NIPS) is our own: tslearn's ``ctw`` returns
after its first DTW and so is plain DTW (tslearn issue #728).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import linalg

from .._checks import check_int, check_positive
from ._utw import interp_rows, utw
from ._result import Warp
from ._validate import as_weights, matching_pair


@dataclass(frozen=True)
class WarpResult(Warp):
    """``warped`` (m, n_dofs) on the reference's axis, ``frame_map`` (m,) output frame ->
    input frame, the alignment ``path`` (pairs of input and reference frames) if any.

    Attributes
    ----------
    method : str
        ``"UTW"``, ``"DTW"``, ``"DDTW"`` or ``"CTW"``.
    warped : ndarray, shape (m, n_dofs)
        The input on the reference's time axis (``m`` = reference frames).
    frame_map : ndarray, shape (m,)
        For each output frame, the (fractional) input frame it shows.
    path : ndarray of int, shape (n_steps, 2), optional
        The alignment path as (input frame, reference frame) pairs; None for UTW.
    info : dict
        Method-specific facts (DTW: ``distance``; CTW: see :func:`ctw_warp`).
    """

    method: str
    warped: np.ndarray
    frame_map: np.ndarray
    path: np.ndarray | None = None
    info: dict = field(default_factory=dict)


def utw_warp(x, reference) -> WarpResult:
    """UTW as a baseline: length-match only.

    Parameters
    ----------
    x : array_like, shape (m_x, n_dofs) or (m_x,)
        Input trajectories, at least two frames.
    reference : array_like, shape (m, n_dofs) or (m,)
        Reference trajectories; only their frame count is used.

    Returns
    -------
    WarpResult

    Raises
    ------
    ParameterError
        If the arrays are not finite, have fewer than two frames or different DOFs.

    See Also
    --------
    motion_core.warping.utw : Uniform time warping (resampling) of one sequence.
    motion_core.warping.baselines.dtw_warp : Dynamic time warping (and derivative DTW) onto the reference.
    motion_core.warping.baselines.ctw_warp : Canonical time warping onto the reference.
    motion_core.warping.cotw.cotw : Correlation-optimized time warping (CoTW) onto the reference.

    References
    ----------
    .. [1] Etemad 2014, sections 4.2.1 (UTW) and 4.5.1 (the baselines compared): S. A.
       Etemad, *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """
    xa, ref = matching_pair(x, reference)
    m = ref.shape[0]
    fmap = np.arange(m) * ((xa.shape[0] - 1) / (m - 1))
    return WarpResult("UTW", utw(xa, m), fmap)


def _path_to_map(ix, iy, m):
    """For each reference frame, the mean input frame the path matches to it."""
    sums = np.bincount(iy, weights=ix, minlength=m)
    counts = np.bincount(iy, minlength=m)
    return sums / np.maximum(counts, 1)


def _derivative(q):
    """Keogh & Pazzani (2001) derivative estimate, rows are frames."""
    d = np.empty_like(q)
    d[1:-1] = ((q[1:-1] - q[:-2]) + (q[2:] - q[:-2]) / 2) / 2
    d[0], d[-1] = d[1], d[-2]
    return d


def _dtw_path(a, b, step_pattern="symmetric2"):
    from dtw import dtw  # dtw-python

    al = dtw(a, b, dist_method="euclidean", step_pattern=step_pattern, keep_internals=False)
    return np.asarray(al.index1), np.asarray(al.index2), float(al.distance)


def dtw_warp(x, reference, weights=None, *, derivative: bool = False, step_pattern: str = "symmetric2") -> WarpResult:
    """Dynamic time warping (derivative DTW with ``derivative=True``), Euclidean local
    distance over DOFs scaled by ``sqrt(weights)``; each reference frame shows the mean of
    the input frames the path matches to it, so several may show the same one.

    Parameters
    ----------
    x : array_like, shape (m_x, n_dofs)
        Input trajectories.
    reference : array_like, shape (m, n_dofs)
        The sequence ``x`` is aligned to; the output has its frame count.
    weights : array_like, shape (n_dofs,), optional
        DOF weights ``>= 0``; all ones by default.
    derivative : bool
        Align the Keogh & Pazzani (2001) derivative estimates instead of the values
        (DDTW); the warped output is still of the values.
    step_pattern : str
        A dtw-python step pattern name.

    Returns
    -------
    WarpResult
        ``info["distance"]`` is dtw-python's alignment distance.

    Raises
    ------
    ParameterError
        If the arrays or weights are invalid (see :func:`~motion_core.warping.cotw`).

    See Also
    --------
    motion_core.warping.baselines.utw_warp : UTW as a baseline warp, length-matching only.
    motion_core.warping.baselines.ctw_warp : Canonical time warping onto the reference.
    motion_core.warping.cotw.cotw : Correlation-optimized time warping (CoTW) onto the reference.

    References
    ----------
    .. [1] H. Sakoe, S. Chiba, "Dynamic programming algorithm optimization for spoken
       word recognition", *IEEE Trans. Acoust., Speech, Signal Process.* 26 (1978)
       43-49.
    .. [2] E. J. Keogh, M. J. Pazzani, "Derivative dynamic time warping", *Proc. SIAM
       Int. Conf. on Data Mining* (2001) 1-11.
    .. [3] Etemad 2014, sections 2.3.1 and 4.1 (DTW), 4.5.1 (comparison with CoTW): S.
       A. Etemad, *Perceptually guided processing of style and affect in human motion
       for multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """
    xa, ref = matching_pair(x, reference)
    u = np.sqrt(as_weights(weights, ref.shape[1]))
    a, b = xa * u, ref * u
    if derivative:
        a, b = _derivative(a), _derivative(b)
    ix, iy, dist = _dtw_path(a, b, step_pattern)
    fmap = _path_to_map(ix, iy, ref.shape[0])
    return WarpResult("DDTW" if derivative else "DTW", interp_rows(xa, fmap), fmap,
                      np.column_stack([ix, iy]), {"distance": dist})


def _inv_sqrt(c):
    w, v = linalg.eigh(c)
    return (v / np.sqrt(np.maximum(w, 1e-12))) @ v.T


def _pca(a, energy, max_dims):
    """Principal components of ``a`` (centred) holding ``energy`` of its variance."""
    a = a - a.mean(axis=0)
    _, S, Vt = linalg.svd(a, full_matrices=False)
    share = np.cumsum(S ** 2) / max((S ** 2).sum(), 1e-300)
    k = min(int(np.searchsorted(share, energy) + 1), max_dims, len(S))
    return a @ Vt[:k].T


def _ctw_run(X, Y, ix, iy, n_components, energy, max_iter, tol, regularization):
    """Alternate CCA and DTW from the alignment (ix, iy); return the path, the relative
    misfit of the last alignment (0 = the canonical projections coincide) and a log."""
    history, prev_path, b = [], None, 0
    for iteration in range(1, max_iter + 1):
        kx, ky, U, S, Vt = _cca(X[ix], Y[iy], regularization)
        if n_components is None:
            energy_share = np.cumsum(S ** 2) / max((S ** 2).sum(), 1e-300)
            b = int(np.searchsorted(energy_share, energy) + 1)
        else:
            b = n_components
        b = min(b, len(S))
        # each canonical dimension counts by its canonical correlation: after whitening,
        # a dimension the current alignment cannot match (low correlation) would weigh as
        # much as a matched one and pull DTW away from a good start
        px, py = (X @ (kx @ U[:, :b])) * S[:b], (Y @ (ky @ Vt.T[:, :b])) * S[:b]
        ix, iy, _ = _dtw_path(px, py)
        history.append(float(np.sum((px[ix] - py[iy]) ** 2) / len(ix) / max((S[:b] ** 2).sum(), 1e-300)))
        path = (ix.tobytes(), iy.tobytes())
        if path == prev_path or (len(history) > 1 and abs(history[-2] - history[-1]) <= tol * max(history[-2], 1e-300)):
            break
        prev_path = path
    return ix, iy, history[-1], {"iterations": iteration, "history": history, "components": b}


def _cca(Xa, Ya, regularization):
    """Whitening maps and the SVD of the whitened cross-covariance of aligned samples."""
    cxx, cyy = Xa.T @ Xa / len(Xa), Ya.T @ Ya / len(Ya)
    cxx += regularization * np.trace(cxx) / len(cxx) * np.eye(len(cxx))
    cyy += regularization * np.trace(cyy) / len(cyy) * np.eye(len(cyy))
    kx, ky = _inv_sqrt(cxx), _inv_sqrt(cyy)
    U, S, Vt = linalg.svd(kx @ (Xa.T @ Ya / len(Xa)) @ ky, full_matrices=False)
    return kx, ky, U, S, Vt


def _canonical_fit(X, Y, ix, iy, regularization):
    """Sum of the canonical correlations of the sequences aligned by (ix, iy)."""
    return float(_cca(X[ix] - X[ix].mean(axis=0), Y[iy] - Y[iy].mean(axis=0), regularization)[3].sum())


def ctw_warp(x, reference, weights=None, *, n_components: int | None = None, energy: float = 0.99,
             pca_energy: float = 0.95, max_pca: int = 12, init: str = "uniform", max_iter: int = 30,
             tol: float = 1e-6, regularization: float = 1e-3) -> WarpResult:
    """Canonical time warping: alternate canonical correlation analysis (a linear map of
    each sequence to a shared space) and DTW in that space until the alignment stops
    changing (Zhou & De la Torre 2009).

    As in the paper, each sequence is first reduced by PCA (``pca_energy`` of its
    variance, at most ``max_pca`` dimensions), since CCA on tens of DOFs and a few hundred
    frames overfits. It starts, as published, from the uniform alignment; CTW has local
    optima, and on walks with different numbers of steps a start from the DTW path
    (``init="dtw"``) does better (``benchmarks/warp_quality.py`` shows both). ``"both"``
    runs the two and keeps the larger sum of canonical correlations (CTW's objective).
    One choice is ours: canonical dimensions are scaled by their canonical correlations
    before DTW (see the comment in the loop).

    Parameters
    ----------
    x : array_like, shape (m_x, n_dofs)
        Input trajectories.
    reference : array_like, shape (m, n_dofs)
        The sequence ``x`` is aligned to; the output has its frame count.
    weights : array_like, shape (n_dofs,), optional
        DOF weights ``>= 0``, applied as ``sqrt(weights)`` before everything else;
        constant DOFs are dropped.
    n_components : int, optional
        Canonical dimensions kept; by default enough to hold ``energy`` of the squared
        canonical correlations.
    energy : float
        Share of the squared canonical correlations kept when ``n_components`` is
        omitted.
    pca_energy : float
        Share of each sequence's variance its PCA keeps.
    max_pca : int
        Most PCA dimensions per sequence.
    init : {"both", "uniform", "dtw"}
        The first alignment: uniform (a straight path, as published), dtw (the DTW path of
        the standardised sequences), or both, keeping the run with the larger sum of
        canonical correlations.
    max_iter, tol : int, float
        Stop after ``max_iter`` rounds or when the objective changes by less than ``tol``
        (relative) or the path repeats.
    regularization : float
        Ridge added to the covariances, relative to their trace.

    Returns
    -------
    WarpResult
        ``info`` holds ``init``, ``iterations``, the objective ``history``,
        ``components`` and ``canonical_fit`` (the sum of canonical correlations of the
        result).

    Raises
    ------
    ParameterError
        If the arrays or weights are invalid, ``max_iter`` or ``n_components`` is not an
        integer >= 1, ``tol`` is not positive, or ``init`` is not allowed.

    See Also
    --------
    motion_core.warping.baselines.utw_warp : UTW as a baseline warp, length-matching only.
    motion_core.warping.baselines.dtw_warp : Dynamic time warping (and derivative DTW) onto the reference.
    motion_core.warping.cotw.cotw : Correlation-optimized time warping (CoTW) onto the reference.

    References
    ----------
    .. [1] F. Zhou, F. De la Torre, "Canonical time warping for alignment of human
       behavior", *Advances in Neural Information Processing Systems* 22 (NIPS 2009),
       2286-2294.
    .. [2] Etemad 2014, sections 4.1 (CTW) and 4.5.1 (comparison with CoTW): S. A.
       Etemad, *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """
    from .._checks import check_option

    xa, ref = matching_pair(x, reference)
    max_iter = check_int("max_iter", max_iter, minimum=1)
    check_positive("tol", tol)
    check_option("init", init, ("both", "uniform", "dtw"))
    if n_components is not None:
        n_components = check_int("n_components", n_components, minimum=1)
    u = np.sqrt(as_weights(weights, ref.shape[1]))
    X, Y = xa * u, ref * u
    raw_x, raw_y = X, Y
    X, Y = X[:, X.std(axis=0) > 1e-12], Y[:, Y.std(axis=0) > 1e-12]
    X, Y = _pca(X, pca_energy, max_pca), _pca(Y, pca_energy, max_pca)
    starts = []
    if init in ("both", "uniform"):
        length = max(len(X), len(Y))
        starts.append(("uniform", np.round(np.linspace(0, len(X) - 1, length)).astype(int),
                       np.round(np.linspace(0, len(Y) - 1, length)).astype(int)))
    if init in ("both", "dtw"):
        scale = np.maximum(raw_y.std(axis=0), 1e-12)  # the DTW start runs on the shared DOFs
        ix0, iy0, _ = _dtw_path((raw_x - raw_x.mean(axis=0)) / scale, (raw_y - raw_y.mean(axis=0)) / scale)
        starts.append(("dtw", ix0, iy0))
    best = None
    for name, ix0, iy0 in starts:
        ix, iy, misfit, info = _ctw_run(X, Y, ix0, iy0, n_components, energy, max_iter, tol, regularization)
        fit = _canonical_fit(X, Y, ix, iy, regularization)  # CTW's objective, same for every run
        if best is None or fit > best[2]:
            best = (ix, iy, fit, dict(info, init=name, canonical_fit=fit))
    ix, iy, _, info = best
    fmap = _path_to_map(ix, iy, ref.shape[0])
    return WarpResult("CTW", interp_rows(xa, fmap), fmap, np.column_stack([ix, iy]), info)
