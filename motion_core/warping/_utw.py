"""Uniform time warping (Etemad 2014, section 4.2.1) and the row
interpolation every warp in this package shares."""
from __future__ import annotations

import numpy as np
from scipy import interpolate

from .._checks import check_int, check_option
from ._validate import as_frames


def interp_rows(x: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Linear interpolation of the rows of ``x`` (n_frames, n_dofs) at fractional frame
    positions (clipped to the ends): two rows per output frame, as in a UTW matrix.

    Parameters
    ----------
    x : ndarray, shape (n_frames, n_dofs)
        The sequence whose rows (frames) are interpolated.
    positions : array_like, shape (k,)
        Fractional frame indices into ``x``.

    Returns
    -------
    ndarray, shape (k, n_dofs)
        A one-frame ``x`` is repeated.

    Examples
    --------
    >>> import numpy as np
    >>> interp_rows(np.array([[0.0], [10.0]]), [0.25, 5.0])
    array([[ 2.5],
           [10. ]])
    """
    m = x.shape[0]
    if m == 1:
        return np.repeat(x, len(positions), axis=0)
    pos = np.clip(np.asarray(positions, dtype=np.float64), 0.0, m - 1.0)
    i0 = np.minimum(np.floor(pos).astype(np.intp), m - 2)
    alpha = (pos - i0)[:, None]
    return x[i0] * (1.0 - alpha) + x[i0 + 1] * alpha


def utw_matrix(m: int, n_frames: int) -> np.ndarray:
    """The ``m x n_frames`` linear warping matrix ``W`` of Etemad (2014, 4.2.1): column
    ``j`` holds the two interpolation weights of output frame ``j``; ``x.T @ W`` warps.

    Parameters
    ----------
    m : int
        Frames of the input, >= 1.
    n_frames : int
        Frames of the output, >= 1.

    Returns
    -------
    ndarray, shape (m, n_frames)

    Raises
    ------
    ParameterError
        If ``m`` or ``n_frames`` is not an integer >= 1.

    See Also
    --------
    motion_core.warping.utw : Uniform time warping (resampling) of one sequence.
    motion_core.warping.cotw.cotw : Correlation-optimized time warping (CoTW) onto the reference.

    References
    ----------
    .. [1] Etemad 2014, section 4.2.1 (the matrix ``W``; applied per segment in eqs.
       (4.1)-(4.2)): S. A. Etemad, *Perceptually guided processing of style and affect
       in human motion for multimedia applications*, PhD thesis, Carleton University,
       Ottawa, 2014.

    Examples
    --------
    >>> utw_matrix(3, 5).round(2)
    array([[1. , 0.5, 0. , 0. , 0. ],
           [0. , 0.5, 1. , 0.5, 0. ],
           [0. , 0. , 0. , 0.5, 1. ]])
    """
    m = check_int("m", m, minimum=1)
    n_frames = check_int("n_frames", n_frames, minimum=1)
    return interp_rows(np.eye(m), _positions(m, n_frames)).T


def _positions(m: int, n_frames: int) -> np.ndarray:
    if n_frames == 1:
        return np.zeros(1)
    return np.arange(n_frames) * ((m - 1) / (n_frames - 1))


def utw(x, n_frames: int, *, kind: str = "linear") -> np.ndarray:
    """Uniform time warping: resample ``x`` to ``n_frames`` frames, first and last kept.

    Parameters
    ----------
    x : array_like, shape (m, n_dofs) or (m,)
        The sequence to resample; 1-D is one DOF.
    n_frames : int
        Frames of the output (``m'`` in the thesis).
    kind : {"linear", "cubic"}
        Linear interpolation (the thesis's default; never overshoots) or a cubic spline
        (inputs of fewer than 4 frames are interpolated linearly).

    Returns
    -------
    ndarray, shape (n_frames, n_dofs) (or (n_frames,) for 1-D input)

    Raises
    ------
    ParameterError
        If ``x`` is not a finite 1-D or 2-D array, ``n_frames`` is not an integer >= 1, or
        ``kind`` is not allowed.

    See Also
    --------
    motion_core.warping.utw_matrix : The linear warping matrix ``W`` of UTW.
    motion_core.warping.baselines.utw_warp : UTW as a baseline warp, length-matching only.
    motion_core.warping.cotw.cotw : Correlation-optimized time warping (CoTW) (UTW per segment).

    References
    ----------
    .. [1] Etemad 2014, section 4.2.1 (uniform time warping, ``theta_UTW = theta^T W``;
       applied per segment in eq. (4.1)): S. A. Etemad, *Perceptually guided processing
       of style and affect in human motion for multimedia applications*, PhD thesis,
       Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> utw([0.0, 10.0, 20.0], 5)
    array([ 0.,  5., 10., 15., 20.])
    """
    arr, was_1d = as_frames("x", x)
    n_frames = check_int("n_frames", n_frames, minimum=1)
    check_option("kind", kind, ("linear", "cubic"))
    pos = _positions(arr.shape[0], n_frames)
    if kind == "cubic" and arr.shape[0] >= 4:
        out = interpolate.CubicSpline(np.arange(arr.shape[0]), arr, axis=0)(pos)
    else:
        out = interp_rows(arr, pos)
    return out[:, 0] if was_1d else out
