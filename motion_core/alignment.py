"""Putting several clips of one action side by side: one heading, one turn of every angle,
one time axis (CoTW to a reference chosen by Eq. 4.9), and their average.

Every study builder, the style extraction and the recognition data set go through this
module, so the rules below hold everywhere:

* **Heading.** Takes that walk back and forth are turned to one heading first
  (:func:`motion_core.heading.face`): a root angle means the same lean only in the same
  direction.
* **Turns.** Angles are unwrapped, then each clip's rotation DOFs are moved by whole
  turns (360 degrees) to the turn of the reference (:func:`match_turns`), so a clip
  unwrapped one turn higher is no offset and cannot spoil a mean.
* **CoTW defaults** (:func:`default_cotw_parameters`): a segment of a quarter of the
  reference (about one segment per half step of a gait cycle, Etemad 2014, 4.3) and a
  slack of half a segment, never more than the bound ``delta <= lambda - 4`` (4.3).
  Callers that know better (a searched pair, Eq. 4.8) pass their own.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import ParameterError, SkeletonError

__all__ = ["AlignedCycles", "align_cycles", "align_onto", "average_cycles", "default_cotw_parameters", "heading_or_none",
           "match_turns"]


def default_cotw_parameters(n_frames: int) -> tuple[int, int]:
    """CoTW's segment length ``lambda`` and slack ``delta`` for sequences of ``n_frames``.

    ``lambda = max(5, n_frames // 4)``, ``delta = min(lambda - 4, lambda // 2)``.

    Parameters
    ----------
    n_frames : int
        Frames of the reference, >= 2.

    Returns
    -------
    segment_length, slack : int
        Frames.

    Raises
    ------
    ParameterError
        If ``n_frames`` is not a whole number >= 2.

    Examples
    --------
    >>> default_cotw_parameters(40)
    (10, 5)
    >>> default_cotw_parameters(12)
    (5, 1)
    """
    if isinstance(n_frames, bool) or not isinstance(n_frames, (int, np.integer)) or n_frames < 2:
        raise ParameterError(f"n_frames must be a whole number >= 2; got {n_frames!r}")
    lam = max(5, int(n_frames) // 4)
    return lam, max(0, min(lam - 4, lam // 2))


def match_turns(values: np.ndarray, reference: np.ndarray, rotation_mask) -> np.ndarray:
    """``values`` with each rotation DOF moved by whole turns so that its mean is the one
    nearest the reference's.

    Parameters
    ----------
    values, reference : ndarray, shape (n_frames, n_dofs) and (n_frames_ref, n_dofs)
        Unwrapped angles in degrees (frame counts may differ).
    rotation_mask : ndarray of bool, shape (n_dofs,)
        True for the DOFs that are angles; the others are returned unchanged.

    Returns
    -------
    ndarray, shape (n_frames, n_dofs)
        A copy of ``values``.

    Examples
    --------
    >>> import numpy as np
    >>> match_turns(np.array([[361.0, 5.0]]), np.array([[0.0, 5.0]]), np.array([True, False]))
    array([[1., 5.]])
    """
    out = np.array(values, dtype=float, copy=True)
    mask = np.asarray(rotation_mask, bool)
    turns = np.round((reference[:, mask].mean(axis=0) - out[:, mask].mean(axis=0)) / 360.0)
    out[:, mask] += 360.0 * turns
    return out


def heading_or_none(clip):
    """The clip's heading in degrees (:func:`motion_core.heading.heading`), or None for a
    skeleton without hips to tell it by (such clips are compared as they are).

    Parameters
    ----------
    clip : MotionClip
        The clip whose walking direction is wanted; its skeleton names the hips through a
        joint family, if any.

    Returns
    -------
    float or None
        Degrees.
    """
    from .heading import heading

    try:
        return heading(clip)
    except (SkeletonError, ParameterError):
        return None


@dataclass(frozen=True)
class AlignedCycles:
    """Clips turned to one heading, unwrapped, at one turn and CoTW-aligned to a reference.

    Attributes
    ----------
    clips : tuple of MotionClip
        The inputs turned to ``heading_deg`` (before warping).
    reference_index : int
        Which clip the others were warped onto (Eq. 4.9 unless given).
    aligned : AlignedSet
        The warped arrays, each ``(n_frames_ref, n_dofs)``, degrees and skeleton units.
    heading_deg : float or None
    segment_length, slack : int
        The CoTW parameters used.
    """

    clips: tuple
    reference_index: int
    aligned: object
    heading_deg: float | None
    segment_length: int
    slack: int

    @property
    def reference(self):
        """The reference clip (turned to the common heading)."""
        return self.clips[self.reference_index]

    @property
    def arrays(self) -> list:
        """The aligned arrays, one ``(n_frames_ref, n_dofs)`` per input clip."""
        return list(self.aligned.warped)

    def mean(self) -> np.ndarray:
        """The frame-by-frame mean of the aligned arrays, ``(n_frames_ref, n_dofs)``."""
        return self.aligned.mean()

    def average(self, name: str = "average"):
        """The mean as a clip on the reference's skeleton, frame count and rate; its
        metadata says how many clips it averages and which was the reference.

        Parameters
        ----------
        name : str
            The new clip's name.

        Returns
        -------
        MotionClip
            ``metadata`` is the reference's plus ``averaged_cycles`` (the number of clips) and
            ``reference`` (the reference clip's name).
        """
        ref = self.reference
        return ref.with_values(self.mean(), name=name, metadata={
            **ref.metadata, "averaged_cycles": len(self.clips), "reference": ref.name})


def _check_same_skeleton(clips) -> None:
    if len(clips) < 1:
        raise ParameterError("need at least one clip to align")
    for c in clips[1:]:
        if tuple(c.dof_names) != tuple(clips[0].dof_names):
            raise ParameterError(f"clip {c.name!r} has another skeleton than {clips[0].name!r}; "
                                 f"aligning needs one skeleton")


def _turned_arrays(clips, weights, heading_deg):
    """The clips turned to ``heading_deg`` (None: left as they are), their unwrapped
    arrays and the per-DOF weights."""
    from .heading import face
    from .preparation import unwrap_angles
    from .warping import weight_preset

    sk = clips[0].skeleton
    u = weight_preset(sk, weights) if isinstance(weights, str) else np.asarray(weights, float)
    if heading_deg is not None:
        clips = [face(c, heading_deg) for c in clips]
    return clips, [unwrap_angles(c).values for c in clips], u


def _warp_onto(arrays, reference, rotation_mask, u, segment_length, slack, index):
    """Whole turns matched to ``reference``, then CoTW onto it: ``(aligned, lam, delta)``."""
    from .warping import AlignedSet, ReferenceChoice, align_all, cotw

    # the reference's own turn for everyone, before warping: a mean of angles a turn apart means nothing
    arrays = [match_turns(a, reference, rotation_mask) for a in arrays]
    lam, delta = default_cotw_parameters(reference.shape[0])
    lam = segment_length or lam
    delta = delta if slack is None else slack
    if index is not None:
        return align_all(arrays, lam, delta, u, reference=index), lam, delta
    results = [cotw(a, reference, lam, delta, u) for a in arrays]   # one clip is enough onto a given reference
    choice = ReferenceChoice("given", None, reference, None)
    return AlignedSet(choice, np.stack([r.warped for r in results]), results), lam, delta


def align_cycles(clips, *, weights="full", reference="similarity", segment_length: int | None = None,
                 slack: int | None = None, heading_deg: float | None = None) -> AlignedCycles:
    """Turn ``clips`` to one heading and CoTW-align them to one reference.

    Parameters
    ----------
    clips : sequence of MotionClip
        Clips of one action (e.g. gait cycles), one skeleton.
    weights : {"full", "legs", "arms"} or array_like
        Table 4.2 preset or one weight per DOF, for Eq. 4.9 and CoTW.
    reference : {"similarity", "mean", "median", "max", "min"} or int
        How the reference is chosen (Eq. 4.9 by default; see
        :func:`motion_core.warping.select_reference`) or its index.
    segment_length, slack : int, optional
        CoTW parameters in frames; default :func:`default_cotw_parameters` of the
        reference.
    heading_deg : float, optional
        The heading to turn to, degrees; default that of the first clip (clips whose
        heading cannot be told are not turned).

    Returns
    -------
    AlignedCycles

    Raises
    ------
    ParameterError
        If there is no clip, the clips' skeletons differ, ``reference`` is an index out of
        range or an unknown method, or the CoTW parameters do not fit the reference (see
        :func:`motion_core.warping.cotw`).
    """
    from .warping import select_reference

    clips = list(clips)
    _check_same_skeleton(clips)
    target = heading_or_none(clips[0]) if heading_deg is None else float(heading_deg)
    clips, arrays, u = _turned_arrays(clips, weights, target)
    if isinstance(reference, (int, np.integer)) and not isinstance(reference, bool):
        if not 0 <= reference < len(clips):
            raise ParameterError(f"reference must be an index from 0 to {len(clips) - 1}; got {reference}")
        index = int(reference)
    else:
        index = select_reference(arrays, u, method=reference).index
    aligned, lam, delta = _warp_onto(arrays, arrays[index], clips[0].skeleton.rotation_mask, u, segment_length,
                                     slack, index)
    return AlignedCycles(tuple(clips), index, aligned, target, lam, delta)


def align_onto(clips, reference, *, weights="full", segment_length: int | None = None, slack: int | None = None,
               heading_deg: float | None = None):
    """CoTW-align ``clips`` onto a reference found before (say by :func:`align_cycles`
    on training data), after the same heading turn and whole-turn matching.

    Parameters
    ----------
    clips : sequence of MotionClip
        One skeleton, the reference's.
    reference : ndarray, shape (n_frames_ref, n_dofs)
        The reference's unwrapped values, turned to ``heading_deg``
        (``AlignedCycles.reference.values`` after unwrapping).
    weights, segment_length, slack
        As for :func:`align_cycles`; pass the values used there.
    heading_deg : float or None
        The reference's heading (``AlignedCycles.heading_deg``); None leaves the clips'
        headings as they are.

    Returns
    -------
    AlignedSet
        ``warped`` of shape (n_clips, n_frames_ref, n_dofs); ``results[k].frame_map``
        says which time of clip ``k`` each reference frame shows.

    Raises
    ------
    ParameterError
        If there is no clip, the skeletons differ, ``reference`` has another shape, or the
        CoTW parameters do not fit it.
    """
    clips = list(clips)
    _check_same_skeleton(clips)
    reference = np.asarray(reference, float)
    if reference.ndim != 2 or reference.shape[1] != clips[0].n_dofs:
        raise ParameterError(f"reference must have shape (n_frames, {clips[0].n_dofs}); got {reference.shape}")
    clips, arrays, u = _turned_arrays(clips, weights, heading_deg)
    return _warp_onto(arrays, reference, clips[0].skeleton.rotation_mask, u, segment_length, slack, None)[0]


def average_cycles(clips, *, name: str = "average", **options):
    """The CoTW-aligned average of ``clips`` (at least two): ``align_cycles(clips,
    **options).average(name)``.

    Parameters
    ----------
    clips : sequence of MotionClip
        Two or more clips of one skeleton (gait cycles, say).
    name : str
        The average's name.
    **options
        Passed to :func:`align_cycles` (``weights``, ``reference``, ``segment_length``,
        ``slack``, ``heading_deg``).

    Returns
    -------
    MotionClip
        See :meth:`AlignedCycles.average`.

    Raises
    ------
    ParameterError
        If fewer than two clips are given, or as :func:`align_cycles`.

    Examples
    --------
    >>> from motion_core import extract_cycle, generate_walk, segment_cycles
    >>> walk = generate_walk("neutral", cycles=4, fps=30)
    >>> cycles = [extract_cycle(walk, c) for c in segment_cycles(walk, accepted_only=True)]
    >>> average_cycles(cycles).metadata["averaged_cycles"] == len(cycles)
    True
    """
    if len(clips) < 2:
        raise ParameterError(f"need at least two cycles to average; got {len(clips)}")
    return align_cycles(clips, **options).average(name)
