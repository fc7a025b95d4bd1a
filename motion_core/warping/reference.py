"""Choosing one reference for many sequences and aligning them all to it
(Etemad 2014, section 4.4, Eq. 4.9; Skov et al. 2006 for the alternatives)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._checks import check_option
from ..errors import ParameterError
from ._utw import utw
from ._validate import as_frames, as_weights
from .cotw import CoTWResult, cotw

METHODS = ("similarity", "mean", "median", "max", "min")


@dataclass(frozen=True)
class ReferenceChoice:
    """The chosen reference.

    Attributes
    ----------
    method : str
    index : int or None
        The chosen sequence for ``"similarity"``; None for a computed reference.
    reference : ndarray, shape (m, n_dofs)
        The chosen sequence as it was (similarity), or the computed trajectory at the
        common length (mean, median, max, min).
    scores : ndarray, shape (n_sequences,) or None
        The similarity index ``P_r`` of every sequence (similarity only).
    """

    method: str
    index: int | None
    reference: np.ndarray
    scores: np.ndarray | None


def _arrays(sequences):
    from ..clip import MotionClip
    from ..preparation import unwrap_angles

    out = []
    for k, s in enumerate(sequences):
        arr = unwrap_angles(s).values if isinstance(s, MotionClip) else s
        out.append(as_frames(f"sequences[{k}]", arr, min_frames=2)[0])
    if len(out) < 2:
        raise ParameterError(f"need at least two sequences; got {len(out)}")
    n = {a.shape[1] for a in out}
    if len(n) != 1:
        raise ParameterError(f"all sequences must have the same number of DOFs; got {sorted(n)}")
    return out


def similarity_index(sequences, weights=None, *, n_frames: int | None = None) -> np.ndarray:
    """``P_r = sum_i u_i prod_{j != r} |rho(D_ir, D_ij)|`` for every sequence ``r`` (Eq. 4.9),
    on sequences length-matched to ``n_frames`` (default: the median length). DOFs that
    are constant in any sequence are left out.

    Parameters
    ----------
    sequences : sequence of array_like or MotionClip
        Two or more sequences of shape (m_k, n_dofs), each at least two frames; clips are
        unwrapped and their values used.
    weights : array_like, shape (n_dofs,), optional
        DOF weights ``u_i >= 0``; all ones by default.
    n_frames : int, optional
        The common length (UTW), frames.

    Returns
    -------
    ndarray, shape (n_sequences,)

    Raises
    ------
    ParameterError
        If fewer than two sequences are given, they differ in DOFs, or an array or the
        weights are invalid.

    See Also
    --------
    select_reference : Picks the reference by this index.
    align_all : CoTW of a set onto the reference so chosen.

    References
    ----------
    .. [1] Etemad 2014, section 4.4, eq. (4.9) (the similarity index): S. A. Etemad,
       *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """
    arrays = _arrays(sequences)
    u = as_weights(weights, arrays[0].shape[1])
    m = int(n_frames or np.median([a.shape[0] for a in arrays]))
    stack = np.stack([utw(a, m) for a in arrays])          # (n_seq, m, n)
    centred = stack - stack.mean(axis=1, keepdims=True)
    norms = np.sqrt((centred ** 2).sum(axis=1))            # (n_seq, n)
    ok = np.all(norms > 1e-12 * max(1.0, float(norms.max())), axis=0) & (u > 0)
    z = centred[:, :, ok] / norms[:, None, ok]
    corr = np.abs(np.einsum("smi,tmi->ist", z, z))         # (n_ok, n_seq, n_seq)
    n_seq = len(arrays)
    off = ~np.eye(n_seq, dtype=bool)
    prod = np.array([np.prod(corr[:, r, off[r]], axis=1) for r in range(n_seq)])  # (n_seq, n_ok)
    return prod @ u[ok]


def select_reference(sequences, weights=None, method: str = "similarity", *,
                     n_frames: int | None = None) -> ReferenceChoice:
    """Pick or compute a reference for a set of sequences.

    ``"similarity"`` takes the sequence with the largest similarity index (Eq. 4.9), an
    original trajectory, which the thesis prefers; ``"mean"``, ``"median"``, ``"max"`` and
    ``"min"`` compute one frame by frame over the length-matched set (the alternatives
    compared in Fig. 4.13).

    Parameters
    ----------
    sequences : sequence of array_like or MotionClip
        Two or more sequences of shape (m_k, n_dofs); clips are unwrapped first.
    weights : array_like, shape (n_dofs,), optional
        DOF weights of the similarity index (the computed references do not use them).
    method : {"similarity", "mean", "median", "max", "min"}
        similarity: the sequence with the largest similarity index (Eq. 4.9); mean,
        median, max, min: that statistic over the sequences, frame by frame, after
        resampling them to ``n_frames``.
    n_frames : int, optional
        The common length, frames; the median length by default.

    Returns
    -------
    ReferenceChoice

    Raises
    ------
    ParameterError
        If ``method`` is unknown, fewer than two sequences are given, or the sequences or
        weights are invalid.

    See Also
    --------
    similarity_index : Eq. (4.9) for every sequence.
    align_all : CoTW of a set onto the chosen reference.

    References
    ----------
    .. [1] Etemad 2014, section 4.4 (automatic reference selection), eq. (4.9): S. A.
       Etemad, *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    .. [2] T. Skov, F. van den Berg, G. Tomasi, R. Bro, "Automated alignment of
       chromatographic data", *J. Chemometrics* 20 (2006) 484-497.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 50)
    >>> seqs = [np.sin(t), np.sin(t + 0.1), np.sin(t + 0.2)]
    >>> select_reference(seqs).index
    1
    """
    check_option("method", method, METHODS)
    arrays = _arrays(sequences)
    if method == "similarity":
        scores = similarity_index(arrays, weights, n_frames=n_frames)
        r = int(np.argmax(scores))
        return ReferenceChoice(method, r, arrays[r].copy(), scores)
    m = int(n_frames or np.median([a.shape[0] for a in arrays]))
    stack = np.stack([utw(a, m) for a in arrays])
    reducer = {"mean": np.mean, "median": np.median, "max": np.max, "min": np.min}[method]
    return ReferenceChoice(method, None, reducer(stack, axis=0), None)


@dataclass(frozen=True)
class AlignedSet:
    """Sequences warped onto one reference.

    ``warped`` has shape (n_sequences, m, n_dofs); ``results`` holds each sequence's
    :class:`CoTWResult` (the reference's own is the identity).

    Attributes
    ----------
    reference : ReferenceChoice
    warped : ndarray, shape (n_sequences, m, n_dofs)
    results : list of CoTWResult
    """

    reference: ReferenceChoice
    warped: np.ndarray
    results: list

    def mean(self) -> np.ndarray:
        """Frame-by-frame mean of the aligned set (an average walk, Etemad 2014, 5.2.2)."""
        return self.warped.mean(axis=0)


def align_all(sequences, segment_length: int, slack: int, weights=None, *, reference="similarity") -> AlignedSet:
    """Warp every sequence onto one reference with CoTW.

    ``reference`` is a method of :func:`select_reference`, the index of one of the
    sequences, or an array.

    Parameters
    ----------
    sequences : sequence of array_like or MotionClip
        Two or more sequences of shape (m_k, n_dofs); clips are unwrapped first.
    segment_length, slack : int
        CoTW's ``lambda`` and ``delta``, frames (for the reference's length).
    weights : array_like, shape (n_dofs,), optional
        DOF weights for the reference choice and CoTW.
    reference : str, int or array_like
        A method of :func:`select_reference`, an index into ``sequences``, or a
        reference of shape (m, n_dofs).

    Returns
    -------
    AlignedSet

    Raises
    ------
    ParameterError
        If an index is out of range, the sequences or weights are invalid, or the CoTW
        parameters do not fit the reference.

    See Also
    --------
    motion_core.warping.cotw.cotw : Correlation-optimized time warping (CoTW) onto the reference.
    select_reference : The reference choice it makes.

    References
    ----------
    .. [1] Etemad 2014, sections 4.2 and 4.4, eqs. (4.1)-(4.5) and (4.9): S. A. Etemad,
       *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    .. [2] N.-P. V. Nielsen, J. M. Carstensen, J. Smedsgaard, "Aligning of single and
       multiple wavelength chromatographic profiles for chemometric data analysis using
       correlation optimised warping", *J. Chromatogr. A* 805 (1998) 17-35.
    """
    arrays = _arrays(sequences)
    if isinstance(reference, str):
        choice = select_reference(arrays, weights, reference)
    elif isinstance(reference, (int, np.integer)):
        if not 0 <= int(reference) < len(arrays):
            raise ParameterError(f"reference index must be 0 to {len(arrays) - 1}; got {reference}")
        choice = ReferenceChoice("given", int(reference), arrays[int(reference)].copy(), None)
    else:
        choice = ReferenceChoice("given", None, as_frames("reference", reference, min_frames=2)[0], None)
    results: list[CoTWResult] = [cotw(a, choice.reference, segment_length, slack, weights) for a in arrays]
    return AlignedSet(choice, np.stack([r.warped for r in results]), results)
