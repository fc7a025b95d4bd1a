"""CoTW on motion clips: angles unwrapped, weights from semantic joints, a clip out."""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..preparation import unwrap_angles


def cotw_clip(clip, reference, segment_length: int | None = None, slack: int | None = None, *,
              weights="full", v: float = 0.0, progress: bool = False):
    """Warp ``clip`` onto ``reference`` (both :class:`~motion_core.clip.MotionClip`).

    Parameters
    ----------
    clip : MotionClip
        The input.
    reference : MotionClip
        The reference, of the same skeleton (same DOF names in the same order).
    segment_length, slack : int, optional
        CoTW's ``lambda`` and ``delta`` in frames; both omitted means search them
        (Eq. 4.8).
    weights : {"full", "legs", "arms"} or array_like
        A Table 4.2 preset or one weight per DOF.
    v : float
        Distortion weight of the parameter search.
    progress : bool
        Show the search's progress bar.

    Returns
    -------
    warped : MotionClip
        The input's skeleton, the reference's frame count and frame rate.
    result : CoTWResult

    Raises
    ------
    ParameterError
        If the skeletons differ, only one of ``segment_length`` and ``slack`` is given, or
        the parameters or weights are invalid (see :func:`~motion_core.warping.cotw`).
    SkeletonError
        If a weight preset needs semantic joints the skeleton's family lacks.

    See Also
    --------
    motion_core.warping.cotw.cotw : Correlation-optimized time warping (CoTW) onto the reference.
    search_clip : The (lambda, delta) search of eq. (4.8) on clips.
    motion_core.warping.baselines.dtw_warp : Dynamic time warping (and derivative DTW) onto the reference.
    motion_core.warping.baselines.ctw_warp : Canonical time warping onto the reference.

    References
    ----------
    .. [1] Etemad 2014, sections 4.2-4.3, eqs. (4.1)-(4.8): S. A. Etemad, *Perceptually
       guided processing of style and affect in human motion for multimedia
       applications*, PhD thesis, Carleton University, Ottawa, 2014.
    .. [2] N.-P. V. Nielsen, J. M. Carstensen, J. Smedsgaard, "Aligning of single and
       multiple wavelength chromatographic profiles for chemometric data analysis using
       correlation optimised warping", *J. Chromatogr. A* 805 (1998) 17-35.
    """
    from .cotw import cotw

    x, r, u = _prepare(clip, reference, weights)
    if (segment_length is None) != (slack is None):
        raise ParameterError("give both segment_length and slack, or neither to search them")
    if segment_length is None:
        result = search_clip(clip, reference, weights=weights, v=v, progress=progress).result
    else:
        result = cotw(x, r, segment_length, slack, u, dof_names=clip.dof_names)
    return warped_clip(clip, reference, result), result


def warped_clip(clip, reference, result):
    """``clip``'s CoTW result as a clip: the input's skeleton, the reference's frame count
    and rate, and the warp's parameters in the metadata.

    Parameters
    ----------
    clip : MotionClip
        The input that was warped.
    reference : MotionClip
        The clip ``clip`` was warped onto; its frame count and rate are the result's.
    result : CoTWResult
        The warp of ``clip``'s values onto ``reference``'s.

    Returns
    -------
    MotionClip
        Named ``<clip>_cotw``; ``metadata["warped_to"]`` names the reference and
        ``metadata["cotw"]`` holds ``segment_length``, ``slack``, ``boundaries`` and
        ``score``.
    """
    meta = dict(clip.metadata, warped_to=reference.name, cotw={
        "segment_length": result.segment_length, "slack": result.slack,
        "boundaries": result.boundaries.tolist(), "score": result.score})
    return clip.with_values(result.warped, fps=reference.fps, name=f"{clip.name}_cotw", metadata=meta)


def search_clip(clip, reference, *, weights="full", v: float = 0.0, progress: bool = False):
    """The (lambda, delta) search of Eq. 4.8 on two clips; see :func:`choose_parameters`.

    Parameters
    ----------
    clip, reference : MotionClip
        Of the same skeleton; angles are unwrapped first.
    weights : {"full", "legs", "arms"} or array_like
        A Table 4.2 preset or one weight per DOF.
    v : float
        Weight of the distortion ``h`` (Eq. 4.7).
    progress : bool
        Show a progress bar.

    Returns
    -------
    ParameterSearch

    Raises
    ------
    ParameterError
        If the skeletons differ or the reference is too short for a search.

    See Also
    --------
    motion_core.warping.clips.cotw_clip : CoTW on motion clips.
    motion_core.warping.search.choose_parameters : The same search on arrays.

    References
    ----------
    .. [1] Etemad 2014, section 4.3, eq. (4.8): S. A. Etemad, *Perceptually guided
       processing of style and affect in human motion for multimedia applications*, PhD
       thesis, Carleton University, Ottawa, 2014.
    """
    from .search import choose_parameters

    x, r, u = _prepare(clip, reference, weights)
    return choose_parameters(x, r, u, v, progress=progress, dof_names=clip.dof_names)


def _prepare(clip, reference, weights):
    """Unwrapped values of both clips and the DOF weights, after checking the skeletons."""
    from .weights import weight_preset

    if list(clip.dof_names) != list(reference.dof_names):
        mine, theirs = clip.dof_names, reference.dof_names
        if len(mine) != len(theirs):
            raise ParameterError(f"clip has {len(mine)} DOFs, reference {len(theirs)}: they need the same skeleton")
        k = next(i for i, (a, b) in enumerate(zip(mine, theirs)) if a != b)
        raise ParameterError(f"clip and reference DOFs differ at column {k}: {mine[k]!r} vs {theirs[k]!r}")
    u = weight_preset(clip.skeleton, weights) if isinstance(weights, str) else np.asarray(weights, float)
    return unwrap_angles(clip).values, unwrap_angles(reference).values, u
