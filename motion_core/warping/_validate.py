"""Input checks shared by the warping functions; messages name the parameter."""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError


def as_frames(name: str, x, *, min_frames: int = 1):
    """``x`` as a float64 (n_frames, n_dofs) array; 1-D input is one DOF.

    Returns the array and whether the input was 1-D.

    Parameters
    ----------
    name : str
        The parameter's name, for messages.
    x : array_like, shape (n_frames, n_dofs) or (n_frames,)
        A sequence a caller gave; it must be finite and real.
    min_frames : int
        Fewest frames accepted.

    Returns
    -------
    arr : ndarray, shape (n_frames, n_dofs)
    was_1d : bool

    Raises
    ------
    ParameterError
        If ``x`` is not numeric, not 1-D or 2-D, has too few frames, no DOF, or a value
        that is not finite (the message gives its frame and DOF).
    """
    try:
        arr = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a numeric array; got {type(x).__name__}") from None
    was_1d = arr.ndim == 1
    if was_1d:
        arr = arr[:, None]
    if arr.ndim != 2:
        raise ParameterError(f"{name} must have shape (n_frames, n_dofs); got shape {arr.shape}")
    if arr.shape[0] < min_frames:
        raise ParameterError(f"{name} needs at least {min_frames} frames; got {arr.shape[0]}")
    if arr.shape[1] == 0:
        raise ParameterError(f"{name} has no DOFs (shape {arr.shape})")
    bad = ~np.isfinite(arr)
    if bad.any():
        frame, dof = np.argwhere(bad)[0]
        raise ParameterError(f"{name} must be finite; found {arr[frame, dof]} at frame {frame}, DOF {dof}")
    return arr, was_1d


def as_weights(weights, n_dofs: int) -> np.ndarray:
    """DOF weights ``u`` (Etemad 2014, Eq. 4.5): length n_dofs, >= 0, not all zero.

    Parameters
    ----------
    weights : array_like or None
        One weight per DOF; None gives all ones.
    n_dofs : int
        How many DOFs the sequences have; ``weights`` must have that length.

    Returns
    -------
    ndarray, shape (n_dofs,)

    Raises
    ------
    ParameterError
        If the weights are not finite numbers, one per DOF, all >= 0 and not all zero.
    """
    if weights is None:
        return np.ones(n_dofs)
    try:
        u = np.asarray(weights, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise ParameterError("weights must be numbers, one per DOF") from None
    if u.shape[0] != n_dofs:
        raise ParameterError(f"weights must have one value per DOF ({n_dofs}); got {u.shape[0]}")
    if not np.all(np.isfinite(u)):
        raise ParameterError("weights must be finite")
    if np.any(u < 0):
        k = int(np.argmax(u < 0))
        raise ParameterError(f"weights must be >= 0; weight {k} is {u[k]:g}")
    if not np.any(u > 0):
        raise ParameterError("weights are all zero: at least one DOF must count")
    return u


def matching_pair(x, reference):
    """Check an input and a reference that must have the same DOFs.

    Parameters
    ----------
    x, reference : array_like, shape (m_x, n_dofs) and (m, n_dofs)
        1-D input is one DOF; each needs at least two frames.

    Returns
    -------
    x, reference : ndarray, shape (m_x, n_dofs) and (m, n_dofs)
        Float64 copies.

    Raises
    ------
    ParameterError
        As :func:`as_frames`, or if the two have different numbers of DOFs.
    """
    xa, _ = as_frames("x", x, min_frames=2)
    ra, _ = as_frames("reference", reference, min_frames=2)
    if xa.shape[1] != ra.shape[1]:
        raise ParameterError(f"x and reference must have the same number of DOFs; got {xa.shape[1]} "
                             f"and {ra.shape[1]}")
    return xa, ra
