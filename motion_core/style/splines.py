"""The two splines of style extraction (Etemad 2014, 6.3.2-6.3.3).

* :func:`cue_spline`: a cubic spline through a trajectory's values at ``r + 1`` evenly
  spaced temporal cues, with clamped end slopes (Eqs. 6.15-6.22). SciPy's
  :class:`~scipy.interpolate.CubicSpline` solves exactly those ``4r`` conditions when
  given ``bc_type=((1, f'(t_0)), (1, f'(t_r)))``.
* :func:`smoothing_spline`: the cubic smoothing spline of Eq. 6.28 in MATLAB ``csaps``'s
  parametrisation. ``csaps(x, y, p)`` minimises ``p Σ (y - f)^2 + (1 - p) ∫ f''^2``;
  SciPy's :func:`~scipy.interpolate.make_smoothing_spline` minimises ``Σ (y - f)^2 + lam
  ∫ f''^2``, the same problem divided by ``p``, so ``lam = (1 - p) / p``. The tests check
  this against the ``csaps`` package (a port of MATLAB's algorithm).
"""
from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline, make_smoothing_spline

from .._checks import check_int, check_positive
from ..errors import ParameterError


def cue_frames(n_frames: int, r: int) -> np.ndarray:
    """The ``r + 1`` evenly spaced cue frames over ``0 .. n_frames - 1`` (first and last
    included), rounded to whole frames.

    Parameters
    ----------
    n_frames : int
        Frames of the trajectory, >= 2.
    r : int
        Intervals between cues, ``1 <= r <= n_frames - 1``.

    Returns
    -------
    ndarray of int, shape (r + 1,)

    Raises
    ------
    ParameterError
        If ``n_frames`` or ``r`` is not an integer in its range.

    Examples
    --------
    >>> cue_frames(11, 5).tolist()
    [0, 2, 4, 6, 8, 10]
    """
    n_frames = check_int("n_frames", n_frames, minimum=2)
    r = check_int("r", r, minimum=1, maximum=n_frames - 1)
    return np.round(np.linspace(0, n_frames - 1, r + 1)).astype(int)


def cue_spline(signal, r: int) -> np.ndarray:
    """The clamped cubic spline through ``signal`` at ``r + 1`` evenly spaced cues,
    evaluated at every frame (Eqs. 6.15-6.22).

    Parameters
    ----------
    signal : ndarray, shape (n_frames,) or (n_frames, n_dofs)
        One or more DOF curves over a cycle; the cues are sampled from them.
    r : int
        Number of intervals between cues (``r + 1`` cues).

    Returns
    -------
    ndarray, same shape as ``signal``
        It equals ``signal`` at the cues; its end slopes are the signal's (one-sided
        finite differences).

    Raises
    ------
    ParameterError
        If ``signal`` has fewer than two frames or ``r`` is out of range
        (:func:`cue_frames`).

    Examples
    --------
    >>> y = np.sin(np.linspace(0, 2 * np.pi, 40))
    >>> bool(np.allclose(cue_spline(y, 39), y))
    True
    """
    y = np.asarray(signal, dtype=float)
    t = cue_frames(y.shape[0], r)
    d0 = y[1] - y[0]
    d1 = y[-1] - y[-2]
    spline = CubicSpline(t, y[t], bc_type=((1, d0), (1, d1)), axis=0)
    return spline(np.arange(y.shape[0]))


def smoothing_spline(y, p: float = 0.01, x=None) -> np.ndarray:
    """MATLAB ``csaps(x, y, p)`` evaluated at ``x`` (default: frame indices 0, 1, ...).

    Parameters
    ----------
    y : array_like, shape (n,) or (n, n_dofs)
        Values; each column is smoothed on its own.
    p : float
        Smoothing parameter in ``(0, 1]``: 1 interpolates (a natural cubic spline), values
        towards 0 approach the least-squares line. Fewer than 5 points always give that
        line.
    x : array_like, shape (n,), optional
        Sites of ``y``, increasing.

    Returns
    -------
    ndarray, same shape as ``y``

    Raises
    ------
    ParameterError
        If ``p`` is not in ``(0, 1]``.

    Examples
    --------
    >>> y = np.r_[np.zeros(10), np.ones(10)]
    >>> s = smoothing_spline(y, 0.01)
    >>> bool(0.0 < s[9] < s[10] < 1.0)     # the step is smoothed, not kept
    True
    >>> bool(np.allclose(smoothing_spline(y, 1.0), y))   # p = 1 interpolates
    True
    """
    y = np.asarray(y, dtype=float)
    p = check_positive("p", p)
    if p > 1:
        raise ParameterError(f"smoothing parameter p must be in (0, 1] (MATLAB csaps); got {p}")
    x = np.arange(y.shape[0], dtype=float) if x is None else np.asarray(x, dtype=float)
    if y.shape[0] < 5:  # make_smoothing_spline needs 5 points; a line is then the csaps limit anyway
        coef = np.polyfit(x, y, 1)
        return np.polyval(coef, x)
    if p == 1.0:
        return CubicSpline(x, y, bc_type="natural")(x)
    lam = (1.0 - p) / p
    if y.ndim == 1:
        return make_smoothing_spline(x, y, lam=lam)(x)
    return np.column_stack([make_smoothing_spline(x, y[:, d], lam=lam)(x) for d in range(y.shape[1])])
