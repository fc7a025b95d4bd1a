"""Choosing CoTW's segment length and slack (Etemad 2014, Eq. 4.8, Figs. 4.10 and 4.12)."""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from .._checks import check_positive
from ..errors import ParameterError
from ._utw import utw
from ._validate import as_weights, matching_pair
from .cotw import CoTWResult, ZeroVarianceWarning, check_parameters, cotw, distortion, weighted_correlation


@dataclass(frozen=True)
class ParameterSearch:
    """The ``(lambda, delta)`` grid and what each pair gave.

    ``rho``, ``h`` and ``objective`` have shape (len(segment_lengths), len(slacks)); a
    pair with ``delta > lambda - 4`` is NaN. ``objective = rho - v * |h|``.

    Attributes
    ----------
    segment_length, slack : int
        The chosen pair, frames.
    segment_lengths, slacks : ndarray of int
        The grid's axes.
    rho : ndarray
        Weighted correlation (Eq. 4.3) of each pair's output with the reference.
    h : ndarray
        Distortion (Eq. 4.7) of each pair's output.
    objective : ndarray
        ``rho - v * |h|`` (Eq. 4.8).
    v : float
    result : CoTWResult
        CoTW with the chosen pair.
    """

    segment_length: int
    slack: int
    segment_lengths: np.ndarray
    slacks: np.ndarray
    rho: np.ndarray
    h: np.ndarray
    objective: np.ndarray
    v: float
    result: CoTWResult


def default_grid(m: int):
    """About 16 segment lengths from 8 to m/2 and 12 slacks from 0 to the largest allowed.

    Parameters
    ----------
    m : int
        Frames of the reference, >= 16.

    Returns
    -------
    segment_lengths, slacks : ndarray of int
        Sorted, without repeats.

    Raises
    ------
    ParameterError
        If ``m < 16``.

    Examples
    --------
    >>> lambdas, slacks = default_grid(60)
    >>> lambdas.tolist()[:4], int(lambdas[-1]), int(slacks[-1])
    ([8, 9, 11, 12], 30, 26)
    """
    top = m // 2
    if top < 8:
        raise ParameterError(f"the reference has {m} frames; a parameter search needs at least 16")
    lambdas = np.unique(np.linspace(8, top, 16).round().astype(int))
    slacks = np.unique(np.linspace(0, top - 4, 12).round().astype(int))
    return lambdas, slacks


def choose_parameters(x, reference, weights=None, v: float = 0.0, *, segment_lengths=None, slacks=None,
                      progress: bool = False, dof_names=None) -> ParameterSearch:
    """Search ``(lambda, delta)`` for the largest ``rho - v * |h|`` (Eq. 4.8).

    Parameters
    ----------
    x, reference : array_like, shape (m_x, n_dofs) and (m, n_dofs)
        Input and reference trajectories (unwrap angles first).
    weights : array_like, optional
        DOF weights for both ``rho`` and ``h`` (and for CoTW itself).
    v : float
        Weight of the distortion ``h`` (Eq. 4.7); 0 maximises correlation alone.
    segment_lengths, slacks : sequence of int, optional
        The grid; :func:`default_grid` when omitted.
    progress : bool
        Show a progress bar.
    dof_names : list of str, optional
        Names for the :class:`ZeroVarianceWarning` of the chosen pair.

    Returns
    -------
    ParameterSearch

    Raises
    ------
    ParameterError
        If the arrays or weights are invalid, ``v`` is negative, the reference is too
        short for the default grid, a segment length does not fit the reference, a slack
        is negative, or no pair of the grid is allowed.

    See Also
    --------
    motion_core.warping.cotw.cotw : Correlation-optimized time warping (CoTW) onto the reference.
    motion_core.warping.cotw.distortion : The ``h`` of eq. (4.7).
    motion_core.warping.cotw.weighted_correlation : The ``rho`` of eq. (4.8).

    References
    ----------
    .. [1] Etemad 2014, section 4.3, eqs. (4.7)-(4.8), Figs. 4.10 and 4.12: S. A.
       Etemad, *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """
    xa, ref = matching_pair(x, reference)
    u = as_weights(weights, ref.shape[1])
    v = check_positive("v", v, allow_zero=True)
    m = ref.shape[0]
    grid_l, grid_d = default_grid(m)
    lambdas = np.asarray(segment_lengths if segment_lengths is not None else grid_l, dtype=int)
    deltas = np.asarray(slacks if slacks is not None else grid_d, dtype=int)
    for lam in lambdas:
        check_parameters(m, int(lam), 0)
    if np.any(deltas < 0):
        raise ParameterError(f"slacks must be >= 0; got {deltas.min()}")
    x_lm = utw(xa, m)
    rho = np.full((len(lambdas), len(deltas)), np.nan)
    h = np.full_like(rho, np.nan)
    pairs = [(i, j) for i, lam in enumerate(lambdas) for j, d in enumerate(deltas) if d <= lam - 4]
    if not pairs:
        raise ParameterError("no (segment_length, slack) pair in the grid has slack <= segment_length - 4")
    from tqdm import tqdm

    with warnings.catch_warnings():  # one warning, for the chosen pair, not one per pair
        warnings.simplefilter("ignore", ZeroVarianceWarning)
        for i, j in tqdm(pairs, desc="CoTW parameter search", unit="pair", disable=not progress):
            res = cotw(xa, ref, int(lambdas[i]), int(deltas[j]), u)
            rho[i, j] = weighted_correlation(res.warped, ref, u)
            h[i, j] = distortion(res.warped, x_lm, u)
    objective = rho - v * np.abs(h)
    i, j = np.unravel_index(np.nanargmax(objective), objective.shape)
    best = cotw(xa, ref, int(lambdas[i]), int(deltas[j]), u, dof_names=dof_names)
    return ParameterSearch(segment_length=int(lambdas[i]), slack=int(deltas[j]), segment_lengths=lambdas,
                           slacks=deltas, rho=rho, h=h, objective=objective, v=v, result=best)
