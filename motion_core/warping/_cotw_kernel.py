"""The dynamic programme of correlation-optimized time warping (private kernel).

Formulation (Etemad 2014, 4.2-4.3, with the bounds of Table 4.1 corrected, docs/errata.md):
the length-matched input of ``m`` frames has knots ``X_0 = 0, X_k = k*lam, X_c = m - 1``
(the remainder joins the last segment). Output knots ``Y_k = X_k + sum(eta[:k])`` with
``|eta_k| <= delta`` and ``Y_c = m - 1``; hence ``|Y_k - X_k| <= min(k, c - k) * delta``.
Output frames ``Y_k .. Y_{k+1}`` take the input's ``X_k .. X_{k+1}`` linearly (a
continuous piecewise-linear time map), and segment ``k`` scores
``sum_i u_i * rho_i(warped input, reference)`` over those frames.

Speed: for one segment and one stretch ``eta`` the warped input segment does not depend
on where it is placed, so the numerators of all placements ``a`` come from one batched
matrix product (DOFs x placements x stretches), and the reference's window variances from
cumulative sums. The DP over boundaries then costs a few vector operations per stretch.
"""
from __future__ import annotations

import numpy as np
from numba import njit
from numpy.lib.stride_tricks import sliding_window_view

from ._utw import interp_rows


def layout(m: int, lam: int):
    """Input knots ``X`` (c + 1,) and segment lengths ``L`` (c,) in frame intervals.

    Parameters
    ----------
    m : int
        Frames of the length-matched input (and of the reference).
    lam : int
        Segment length ``lambda``, frames; ``c = m // lam`` segments, the remainder joining
        the last.

    Returns
    -------
    X : ndarray of int64, shape (c + 1,)
        ``0, lam, 2 lam, ..., m - 1``.
    L : ndarray of int64, shape (c,)
        ``diff(X)``.

    Examples
    --------
    >>> X, L = layout(23, 5)
    >>> X.tolist(), L.tolist()
    ([0, 5, 10, 15, 22], [5, 5, 5, 7])
    """
    c = m // lam
    X = np.arange(c + 1, dtype=np.int64) * lam
    X[-1] = m - 1
    return X, np.diff(X)


def reachable(X: np.ndarray, delta: int):
    """Lowest and highest output position of every knot.

    Parameters
    ----------
    X : ndarray of int, shape (c + 1,)
        Input knots (:func:`layout`).
    delta : int
        Slack, frames.

    Returns
    -------
    lo, hi : ndarray of int, shape (c + 1,)
        ``X -/+ min(k, c - k) * delta``: the ends cannot move.
    """
    c = len(X) - 1
    k = np.arange(c + 1)
    spread = np.minimum(k, c - k) * delta
    return X - spread, X + spread


def prefix_sums(ref, p_max):
    """Reference padded with ``p_max`` zero rows, and the transposed cumulative sums of it
    and of its square (DOF-major, so window sums are contiguous slices).

    Parameters
    ----------
    ref : ndarray, shape (m, n_dofs)
        The reference sequence, float64.
    p_max : int
        The longest window, frames.

    Returns
    -------
    pad : ndarray, shape (m + p_max, n_dofs)
    cs1, cs2 : ndarray, shape (n_dofs, m + p_max + 1)
        Cumulative sums of ``pad`` and ``pad ** 2`` along time, with a leading zero.
    """
    n = ref.shape[1]
    pad = np.vstack([ref, np.zeros((p_max, n))])
    cs1 = np.hstack([np.zeros((n, 1)), np.cumsum(pad, axis=0).T])
    cs2 = np.hstack([np.zeros((n, 1)), np.cumsum(pad * pad, axis=0).T])
    return pad, cs1, cs2


@njit(cache=True)
def _warped_segments(x, x0, seg_len, delta, zero_tol):
    """Centred, unit-norm warped input segments for every stretch, zero-padded.

    Returns ``W`` (n_dofs, p_max, n_eta) and ``w_ok`` (n_dofs, n_eta), False where the
    warped segment of that DOF is constant.
    """
    m, n = x.shape
    n_eta = 2 * delta + 1
    p_max = seg_len + delta + 1
    W = np.zeros((n, p_max, n_eta))
    w_ok = np.zeros((n, n_eta), dtype=np.bool_)
    for e in range(n_eta):
        p = seg_len - delta + e + 1
        step = seg_len / (p - 1)
        for i in range(n):
            total = 0.0
            for t in range(p):
                pos = min(max(x0 + t * step, 0.0), m - 1.0)
                i0 = min(int(pos), m - 2)
                al = pos - i0
                v = x[i0, i] * (1.0 - al) + x[i0 + 1, i] * al
                W[i, t, e] = v
                total += v
            mean = total / p
            ss = 0.0
            for t in range(p):
                W[i, t, e] -= mean
                ss += W[i, t, e] * W[i, t, e]
            norm = np.sqrt(ss)
            if norm > zero_tol[i] * np.sqrt(p):
                w_ok[i, e] = True
                for t in range(p):
                    W[i, t, e] /= norm
            else:
                for t in range(p):
                    W[i, t, e] = 0.0
    return W, w_ok


@njit(cache=True)
def _combine(num, cs1, cs2, lo, p0, u, zero_tol, w_ok):
    """Weighted correlation score per (start, stretch) from the numerators ``num``
    (n_dofs, n_a, n_eta) and the reference's cumulative sums; DOFs constant in a window
    leave it and the remaining weights are rescaled to the same total (docs/methods/ch4_cotw.md)."""
    n, n_a, n_eta = num.shape
    J = np.zeros((n_a, n_eta))
    u_total = u.sum()
    for a in range(n_a):
        start = lo + a
        for e in range(n_eta):
            p = p0 + e
            stop = start + p
            acc = 0.0
            weight = 0.0
            for i in range(n):
                if not w_ok[i, e]:
                    continue
                s1 = cs1[i, stop] - cs1[i, start]
                ss = cs2[i, stop] - cs2[i, start] - s1 * s1 / p
                if ss > zero_tol[i] * zero_tol[i] * p:
                    acc += u[i] * num[i, a, e] / np.sqrt(ss)
                    weight += u[i]
            if weight > 0.0:
                J[a, e] = acc * (u_total / weight)
    return J


def segment_scores(x, sums, X, L, k, lo, hi, delta, u, zero_tol):
    """Score of segment ``k`` for every start ``a`` in ``[lo, hi]`` and stretch ``eta``,
    shape (hi - lo + 1, 2 * delta + 1).

    Parameters
    ----------
    x : ndarray, shape (m, n_dofs)
        Length-matched input.
    sums : tuple
        :func:`prefix_sums` of the reference.
    X, L : ndarray of int
        Input knots and segment lengths (:func:`layout`).
    k : int
        The segment.
    lo, hi : int
        Lowest and highest output start of the segment.
    delta : int
        Slack, frames.
    u : ndarray, shape (n_dofs,)
        DOF weights.
    zero_tol : ndarray, shape (n_dofs,)
        Per DOF, the standard deviation below which a window counts as constant.

    Returns
    -------
    ndarray, shape (hi - lo + 1, 2 * delta + 1)
        Column ``e`` is stretch ``eta = e - delta``; the weighted sum of per-DOF
        correlations, constant DOFs left out and the other weights rescaled.
    """
    pad, cs1, cs2 = sums
    W, w_ok = _warped_segments(x, float(X[k]), int(L[k]), int(delta), zero_tol)
    p_max = W.shape[1]
    # reference windows starting at every a; rows past the end are zero padding that no
    # valid (a, eta) pair reaches, since a valid window ends at or before frame m - 1
    windows = sliding_window_view(pad[lo:hi + p_max], p_max, axis=0)  # (n_a, n, p_max) view
    num = np.matmul(windows.transpose(1, 0, 2), W)                   # (n, n_a, n_eta), BLAS
    return _combine(num, cs1, cs2, int(lo), int(L[k] - delta + 1), u, zero_tol, w_ok)


def excluded_dofs(x, ref, X, L, k, a, eta, zero_tol):
    """DOFs constant in the chosen window of segment ``k`` (input or reference).

    Parameters
    ----------
    x, ref : ndarray, shape (m, n_dofs)
        Length-matched input and reference.
    X, L : ndarray of int
        Input knots and segment lengths.
    k : int
        The segment.
    a : int
        Its output start.
    eta : int
        Its stretch, frames.
    zero_tol : ndarray, shape (n_dofs,)
        Per DOF, the standard deviation below which a window counts as constant.

    Returns
    -------
    ndarray of int
        DOF indices.
    """
    p = L[k] + eta + 1
    pos = X[k] + np.arange(p) * (L[k] / (p - 1))
    w = interp_rows(x, pos)
    r = ref[a:a + p]
    small = zero_tol * np.sqrt(p)
    w_c = np.sqrt(((w - w.mean(axis=0)) ** 2).sum(axis=0))
    r_c = np.sqrt(((r - r.mean(axis=0)) ** 2).sum(axis=0))
    return np.flatnonzero((w_c <= small) | (r_c <= small))


def solve(x, ref, lam, delta, u, zero_tol):
    """Best knots by forward dynamic programming.

    Returns ``(Y, score, segment_scores, excluded)`` with ``excluded`` a list, per
    segment, of the DOF indices left out in the chosen window.

    Parameters
    ----------
    x : ndarray, shape (m, n_dofs)
        Length-matched input (same frames as ``ref``).
    ref : ndarray, shape (m, n_dofs)
        The reference sequence, float64.
    lam, delta : int
        Segment length and slack, frames (checked by the caller).
    u : ndarray, shape (n_dofs,)
        DOF weights, > 0 for the DOFs passed.
    zero_tol : ndarray, shape (n_dofs,)
        Per DOF, the standard deviation below which a window counts as constant.

    Returns
    -------
    Y : ndarray of int64, shape (c + 1,)
        Output knots, ``Y[0] = 0``, ``Y[c] = m - 1``.
    score : float
        The summed segment scores.
    segment_scores : ndarray, shape (c,)
    excluded : list of ndarray of int
        Per segment, the DOFs left out in the chosen window.

    Notes
    -----
    Ties between stretches go to the smaller ``|eta|``.
    """
    m = ref.shape[0]
    X, L = layout(m, lam)
    c = len(L)
    lo, hi = reachable(X, delta)
    etas = np.arange(-delta, delta + 1)
    order = np.argsort(np.abs(etas), kind="stable")  # ties go to the smaller stretch
    sums = prefix_sums(ref, int(L.max()) + delta + 1)
    best = np.zeros(1)
    back, scores = [], []
    for k in range(c):
        J = segment_scores(x, sums, X, L, k, lo[k], hi[k], delta, u, zero_tol)
        cand = best[:, None] + J
        size = hi[k + 1] - lo[k + 1] + 1
        nxt = np.full(size, -np.inf)
        choice = np.zeros(size, dtype=np.int64)
        a = np.arange(lo[k], hi[k] + 1)
        for e in order:
            b = a + L[k] + etas[e] - lo[k + 1]
            ok = (b >= 0) & (b < size) & np.isfinite(best)
            if not ok.any():
                continue
            bi, val = b[ok], cand[ok, e]
            better = val > nxt[bi] + 1e-12
            nxt[bi[better]] = val[better]
            choice[bi[better]] = etas[e]
        back.append(choice)
        scores.append(J)
        best = nxt
    Y = np.empty(c + 1, dtype=np.int64)
    Y[c] = m - 1
    seg_scores, excluded = np.empty(c), []
    for k in range(c - 1, -1, -1):
        eta = back[k][Y[k + 1] - lo[k + 1]]
        Y[k] = Y[k + 1] - L[k] - eta
        ai, ei = Y[k] - lo[k], eta + delta
        seg_scores[k] = scores[k][ai, ei]
        excluded.append(excluded_dofs(x, ref, X, L, k, Y[k], eta, zero_tol))
    excluded.reverse()
    return Y, float(best[0]), seg_scores, excluded
