"""Style feature extraction and translation (Etemad 2014, chapter 6).

A stylistic action is its neutral action plus three secondary-feature parts (Eq. 6.6):

* **movement** ``input - approx`` (Eq. 6.25), where ``approx`` is a clamped cubic spline
  through the input at evenly spaced temporal cues whose rate ``omega = f_s r / m``
  (Eq. 6.23) is chosen per DOF to make ``approx`` most like the CoTW-warped neutral
  (Eq. 6.24, per DOF as the thesis does in 6.4.2);
* **posture**: the mean of ``approx - warped neutral`` over each inter-cue segment
  (Eq. 6.27), smoothed by a ``csaps`` smoothing spline with ``p = 0.01`` (Eq. 6.28);
* **time**: ``m_input / m_neutral`` (Eq. 6.29), for clips of the same number of actions.

:func:`select_neutral` picks the neutral clip that maximises Eq. 6.14;
:func:`extract_style` returns a :class:`StyleFeatures` (saved as JSON) and
:func:`translate_style` adds it to another neutral clip (time by UTW).

Choices made here (the thesis does not say): among cue counts whose correlation is within
``tolerance`` of the best, the fewest win, following 6.3.2's "stop increasing omega as
soon as the modelled signal resembles the neutral signal"; a DOF that the neutral hardly
moves (under 1 degree) has no shape for its correlation to follow, so it takes the common
rate that maximises ``G`` over all DOFs, which is Eq. 6.24 as written.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .._checks import check_positive
from ..errors import MotionFormatError, ParameterError
from ..alignment import default_cotw_parameters, heading_or_none, match_turns
from ..heading import face, turn
from ..preparation import unwrap_angles
from .splines import cue_frames, cue_spline, smoothing_spline
from ..infrastructure.storage import replace_file

#: Eq. 6.14's weights by Table 4.2 row: shoulders and thighs twice hands and feet,
#: fingers and toes zero (6.3.1).
EXTRACTION_ROW_WEIGHTS = {"global": 1.0, "hips": 1.0, "thighs": 2.0, "legs": 1.0, "feet": 1.0, "toes": 0.0,
                          "spine": 1.0, "neck": 1.0, "head": 1.0, "shoulders": 2.0, "arms": 2.0, "hands": 1.0,
                          "fingers": 0.0}


def extraction_weights(skeleton, jmap=None) -> np.ndarray:
    """Per-DOF weights ``u`` of Eq. 6.14 (also CoTW's weights, as in 6.3.1). A skeleton
    whose joints no family names (no semantic map) gets equal weights: the thesis's
    weighting needs to know which joint is a shoulder.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton whose DOFs get a weight each, by the joint they belong to.
    jmap : JointMap, optional
        Its semantic joints; detected from the names when omitted.

    Returns
    -------
    ndarray, shape (n_dofs,)
        Every DOF of a joint takes its Table 4.2 row's weight in
        :data:`EXTRACTION_ROW_WEIGHTS`.
    """
    from ..errors import SkeletonError
    from ..warping.weights import joint_rows

    try:
        rows = joint_rows(skeleton, jmap)
    except SkeletonError:
        return np.ones(skeleton.n_dofs)
    out = np.zeros(skeleton.n_dofs)
    for j, row in enumerate(rows):
        out[list(skeleton.joint_columns(j))] = EXTRACTION_ROW_WEIGHTS.get(row, 1.0)
    return out


def _pearson(a, b) -> float:
    a = a - a.mean()
    b = b - b.mean()
    den = np.sqrt((a @ a) * (b @ b))
    return float(a @ b / den) if den > 1e-12 else 0.0


def weighted_similarity(x, y, u) -> float:
    """``sum_i u_i rho(x_i, y_i) / sum_i u_i`` over DOFs that vary in both (Eq. 6.14,
    normalised by the weights so scores of different skeletons compare).

    Parameters
    ----------
    x, y : ndarray, shape (m, n_dofs)
        Two sequences of the same frames.
    u : ndarray, shape (n_dofs,)
        DOF weights; DOFs of weight 0 do not count.

    Returns
    -------
    float
        In ``[-1, 1]``; 0 when no weighted DOF varies in both.

    See Also
    --------
    select_neutral : Picks the neutral clip by this score.

    References
    ----------
    .. [1] Etemad 2014, section 6.3.1, eq. (6.14): S. A. Etemad, *Perceptually guided
       processing of style and affect in human motion for multimedia applications*, PhD
       thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 30)
    >>> x = np.column_stack([np.sin(t), np.cos(t)])
    >>> round(float(weighted_similarity(x, x * [1, -1], np.array([3.0, 1.0]))), 6)
    0.5
    """
    num = den = 0.0
    for i in range(x.shape[1]):
        if u[i] > 0 and np.ptp(x[:, i]) > 1e-9 and np.ptp(y[:, i]) > 1e-9:
            num += u[i] * _pearson(x[:, i], y[:, i])
            den += u[i]
    return num / den if den else 0.0


def _warp_to(neutral, stylistic, u, segment_length, slack):
    """The neutral clip CoTW-warped onto the stylistic one (Eq. 6.14's tilde), as an
    array. Default CoTW parameters: :func:`motion_core.alignment.default_cotw_parameters`
    of the input. DOFs constant in a window are expected here (still fingers, say), so
    CoTW's warning about them is quiet."""
    import warnings

    from ..warping.clips import cotw_clip
    from ..warping.cotw import ZeroVarianceWarning

    lam, delta = default_cotw_parameters(stylistic.n_frames)
    lam = segment_length or lam
    delta = delta if slack is None else slack
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ZeroVarianceWarning)
        warped, _ = cotw_clip(neutral, stylistic, lam, delta, weights=u)
    return warped.values


@dataclass(frozen=True)
class NeutralChoice:
    """The neutral clip :func:`select_neutral` chose.

    Attributes
    ----------
    index : int
        Which of the candidates.
    scores : tuple of float
        Eq. 6.14 for every candidate, in their order.
    warped : ndarray, shape (m_input, n_dofs)
        The chosen neutral CoTW-warped onto the input.
    """
    index: int
    scores: tuple            # Eq. 6.14 for every candidate
    warped: np.ndarray       # the chosen neutral warped onto the input, (m_input, n_dofs)


def select_neutral(stylistic, neutrals, *, weights=None, segment_length=None, slack=None) -> NeutralChoice:
    """The neutral clip most like ``stylistic`` after CoTW (Eq. 6.14).

    Parameters
    ----------
    stylistic : MotionClip
        The input.
    neutrals : sequence of MotionClip
        Candidates of the same skeleton (same DOFs in the same order).
    weights : array_like, shape (n_dofs,), optional
        Eq. 6.14's ``u`` and CoTW's weights (default :func:`extraction_weights`).
    segment_length, slack : int, optional
        CoTW's ``lambda`` and ``delta`` in frames (default
        :func:`motion_core.alignment.default_cotw_parameters` of the input).

    Returns
    -------
    NeutralChoice

    Raises
    ------
    ParameterError
        If no neutral is given, a neutral has other DOFs, or the CoTW parameters do not fit
        the input.

    See Also
    --------
    extract_style : Extraction against the neutral chosen here.
    weighted_similarity : The score of eq. (6.14).

    References
    ----------
    .. [1] Etemad 2014, section 6.3.1, eq. (6.14): S. A. Etemad, *Perceptually guided
       processing of style and affect in human motion for multimedia applications*, PhD
       thesis, Carleton University, Ottawa, 2014.
    """
    if not neutrals:
        raise ParameterError("select_neutral needs at least one neutral clip")
    u = extraction_weights(stylistic.skeleton) if weights is None else np.asarray(weights, float)
    target = unwrap_angles(stylistic).values
    scores, warped = [], []
    for k, n in enumerate(neutrals):
        if n.dof_names != stylistic.dof_names:
            raise ParameterError(f"neutral clip {k} ({n.name!r}) has other DOFs than {stylistic.name!r}; "
                                 f"extraction needs one skeleton")
        w = _warp_to(n, stylistic, u, segment_length, slack)
        warped.append(w)
        scores.append(weighted_similarity(target, w, u))
    best = int(np.argmax(scores))
    return NeutralChoice(best, tuple(float(s) for s in scores), warped[best])


def _column_pearson(a, b):
    a = a - a.mean(axis=0)
    b = b - b.mean(axis=0)
    den = np.sqrt((a * a).sum(axis=0) * (b * b).sum(axis=0))
    return np.where(den > 1e-12, (a * b).sum(axis=0) / np.where(den > 1e-12, den, 1.0), 0.0)


def _curves(x, y, r_values) -> np.ndarray:
    """Correlation with ``y`` of the cue spline of every column of ``x``, per cue count:
    shape (len(r_values), n_columns). One spline solve per count covers all columns."""
    return np.array([_column_pearson(cue_spline(x, r), y) for r in r_values])


def default_r_values(n_frames: int, fs: float, min_omega: float = 2.0, max_omega: float = 12.0) -> np.ndarray:
    """Cue counts for rates from ``min_omega`` to ``max_omega`` Hz, at least 2 cues apart.

    The thesis finds the optima between about 2 and 8 Hz (Fig. 6.2, 6.4.2); below 2 Hz a
    gait cycle gets two or three cues, and posture (one mean per segment, Eq. 6.27) is
    then too coarse to carry a change of swing.

    Parameters
    ----------
    n_frames : int
        Frames of the input, ``m``.
    fs : float
        Its frame rate, Hz.
    min_omega, max_omega : float
        The range of cue rates ``omega = fs * r / m`` (Eq. 6.23), Hz.

    Returns
    -------
    ndarray of int
        Consecutive cue counts ``r``, from at least 2 to at most ``n_frames - 1``.

    Examples
    --------
    >>> default_r_values(33, 30.0).tolist()   # a 1.1 s cycle: 2.7 .. 12 Hz
    [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
    """
    lo = max(2, int(np.ceil(min_omega * n_frames / fs)))
    top = max(lo, min(n_frames - 1, int(np.floor(max_omega * n_frames / fs))))
    return np.arange(lo, top + 1)


@dataclass(frozen=True)
class StyleFeatures:
    """The secondary features of one stylistic clip.

    Attributes
    ----------
    dof_names : tuple of str
    movement, posture : ndarray, shape (n_frames, n_dofs)
        In the input's time and the DOFs' units (degrees, skeleton units).
    time_ratio : float
        ``m_input / m_neutral`` (Eq. 6.29).
    omega : ndarray, shape (n_dofs,)
        Chosen cue rate per DOF in Hz; NaN where the DOF is constant.
    rho : ndarray, shape (n_dofs,)
        Correlation of the cue spline with the warped neutral at that rate.
    fs : float
        Sampling rate used in Eq. 6.23 (the input's frame rate).
    metadata : dict
        Where the features came from (inputs, the neutral chosen, its scores, settings).
    reference : ndarray, shape (n_frames, n_dofs), optional
        The chosen neutral warped onto the input (translation with ``align="cotw"``).
    curves : dict
        After extraction: name -> (cue rates in Hz, correlations) for Fig. 6.2 (the DOFs
        with their own rate, and ``G``); not saved.
    """

    dof_names: tuple
    movement: np.ndarray
    posture: np.ndarray
    time_ratio: float
    omega: np.ndarray
    rho: np.ndarray
    fs: float
    metadata: dict = field(default_factory=dict)
    reference: np.ndarray | None = None   # the neutral warped onto the input, (n_frames, n_dofs)
    curves: dict = field(default_factory=dict, compare=False)   # Fig. 6.2's curves; not saved

    @property
    def n_frames(self) -> int:
        return self.movement.shape[0]

    def total(self) -> np.ndarray:
        return self.movement + self.posture

    def to_dict(self) -> dict:
        return {"format": "affectlab-style-features", "version": 1, "dof_names": list(self.dof_names),
                "time_ratio": self.time_ratio, "fs": self.fs, "omega_hz": _nan_list(self.omega),
                "rho": _nan_list(self.rho), "movement": np.round(self.movement, 6).tolist(),
                "posture": np.round(self.posture, 6).tolist(), "metadata": self.metadata,
                "reference": None if self.reference is None else np.round(self.reference, 6).tolist()}

    def save(self, path) -> Path:
        """Write the features as JSON (:meth:`to_dict`; the ``curves`` are not saved).

        Parameters
        ----------
        path : str or Path
            The file; an existing file is overwritten.

        Returns
        -------
        Path
        """
        path = Path(path)
        replace_file(path, json.dumps(self.to_dict()) + "\n", mode=0o644)
        return path


def _nan_list(a):
    return [None if not np.isfinite(v) else float(v) for v in a]


def load_style_features(path) -> StyleFeatures:
    """Read a features file written by :meth:`StyleFeatures.save`; errors name the key.

    Parameters
    ----------
    path : str or Path
        A FEATURES.json file (``affectlab style extract -o``).

    Returns
    -------
    StyleFeatures
        Without ``curves``; ``fs`` is 60 if the file does not give it.

    Raises
    ------
    MotionFormatError
        If the file cannot be read, is not JSON, is not a style-features file, lacks a key,
        or its arrays do not fit the DOF names or each other, or ``time_ratio`` is not > 0.
    """
    path = Path(path)
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise MotionFormatError(f"cannot read style features: {exc}", path) from None
    except json.JSONDecodeError as exc:
        raise MotionFormatError(f"not JSON: {exc.msg}", path, exc.lineno) from None
    if not isinstance(data, dict) or data.get("format") != "affectlab-style-features":
        raise MotionFormatError("not an affectlab style-features file (key 'format' must be "
                                "'affectlab-style-features')", path)
    for key in ("dof_names", "time_ratio", "movement", "posture"):
        if key not in data:
            raise MotionFormatError(f"missing key {key!r}", path)
    names = tuple(data["dof_names"])
    try:
        movement = np.asarray(data["movement"], dtype=float)
        posture = np.asarray(data["posture"], dtype=float)
        ratio = float(data["time_ratio"])
    except (TypeError, ValueError) as exc:
        raise MotionFormatError(f"movement, posture and time_ratio must be numbers: {exc}", path) from None
    for key, arr in (("movement", movement), ("posture", posture)):
        if arr.ndim != 2 or arr.shape[1] != len(names):
            raise MotionFormatError(f"{key!r} must be n_frames rows of {len(names)} values (one per DOF); "
                                    f"got shape {arr.shape}", path)
    if movement.shape != posture.shape:
        raise MotionFormatError(f"'movement' {movement.shape} and 'posture' {posture.shape} differ in shape", path)
    if not ratio > 0:
        raise MotionFormatError(f"'time_ratio' must be > 0; got {ratio}", path)
    omega = np.array([np.nan if v is None else v for v in data.get("omega_hz", [None] * len(names))], float)
    rho = np.array([np.nan if v is None else v for v in data.get("rho", [None] * len(names))], float)
    reference = None
    if data.get("reference") is not None:
        reference = np.asarray(data["reference"], dtype=float)
        if reference.shape != movement.shape:
            raise MotionFormatError(f"'reference' must have the shape of 'movement' {movement.shape}; "
                                    f"got {reference.shape}", path)
    return StyleFeatures(names, movement, posture, ratio, omega, rho, float(data.get("fs", 60.0)),
                         dict(data.get("metadata") or {}), reference)


def extract_features(stylistic_values, warped_neutral, *, fs: float, m_neutral: int, r_values=None,
                     tolerance: float = 0.002, p: float = 0.01, dof_names=None, weights=None, rotation_mask=None,
                     min_range_deg: float = 1.0) -> StyleFeatures:
    """Eqs. 6.23-6.29 on plain arrays.

    Parameters
    ----------
    stylistic_values, warped_neutral : ndarray, shape (m, n_dofs)
        The input and the neutral already warped onto it (``m >= 8``).
    fs : float
        Frame rate of the input, Hz (Eq. 6.23's ``f_s``).
    m_neutral : int
        Frames of the neutral clip before warping (Eq. 6.29).
    r_values : sequence of int, optional
        Cue counts to try (default :func:`default_r_values`).
    tolerance : float
        Cue counts within this correlation of the best count as equal; the fewest win.
    p : float
        The posture smoothing spline's MATLAB ``csaps`` weight (Eq. 6.28).
    dof_names : sequence of str, optional
        Names of the DOFs (the features' and the curves' keys).
    weights : ndarray, shape (n_dofs,), optional
        Eq. 6.14's ``u``, for the common rate.
    rotation_mask : ndarray of bool, shape (n_dofs,), optional
        Which DOFs are angles (degrees); the others are positions.
    min_range_deg : float
        A rotation DOF whose warped neutral moves less than this (and a position DOF
        moving less than 1% of the largest position range) takes the common rate that
        maximises ``G`` over the other DOFs (Eq. 6.24 as written) instead of its own.

    Returns
    -------
    StyleFeatures
        With ``curves``: per DOF that has its own rate, and for ``G``, the cue rates (Hz)
        and the correlations of Fig. 6.2. A DOF constant in either array has no movement
        part, a constant posture (the mean difference) and NaN ``omega`` and ``rho``.

    Raises
    ------
    ParameterError
        If the arrays differ in shape or have fewer than 8 frames, ``fs`` is not positive,
        ``tolerance`` is negative, a cue count is outside ``1 .. m - 1``, or ``p`` is not in
        ``(0, 1]``.

    See Also
    --------
    extract_style : The same on clips, with the neutral chosen and warped.

    References
    ----------
    .. [1] Etemad 2014, sections 6.3.2-6.3.4, eqs. (6.23)-(6.29): S. A. Etemad,
       *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """
    x, y = _checked_pair(stylistic_values, warped_neutral)
    m, n = x.shape
    fs = check_positive("fs", fs)
    tolerance = check_positive("tolerance", tolerance, allow_zero=True)
    r_values = _checked_r_values(r_values, m, fs)
    u = np.ones(n) if weights is None else np.asarray(weights, dtype=float)
    rotation = np.ones(n, bool) if rotation_mask is None else np.asarray(rotation_mask, bool)
    names = tuple(dof_names or range(n))
    moving, table, g_curve = _rate_curves(x, y, r_values, u, rotation, min_range_deg)
    common = int(np.flatnonzero(g_curve >= g_curve.max() - tolerance)[0])
    movement, posture = np.zeros_like(x), np.zeros_like(x)
    omega, rho = np.full(n, np.nan), np.full(n, np.nan)
    hz = fs * r_values / m
    curves = {"G (common rate)": (hz, g_curve)}
    for d in range(n):
        if not moving[d]:
            posture[:, d] = (x[:, d] - y[:, d]).mean()  # nothing moves: only an offset is left
            continue
        curve = table.get(d)
        best = common if curve is None else int(np.flatnonzero(curve >= curve.max() - tolerance)[0])
        r = int(r_values[best])
        movement[:, d], posture[:, d], approx = _dof_parts(x[:, d], y[:, d], r, p)
        omega[d] = fs * r / m                                  # Eq. 6.23
        rho[d] = curve[best] if curve is not None else _pearson(approx, y[:, d])
        if curve is not None:
            curves[names[d]] = (hz, curve)
    return StyleFeatures(names, movement, posture, float(m / m_neutral), omega, rho, float(fs), curves=curves)


def _checked_pair(stylistic_values, warped_neutral):
    x = np.asarray(stylistic_values, dtype=float)
    y = np.asarray(warped_neutral, dtype=float)
    if x.shape != y.shape:
        raise ParameterError(f"stylistic {x.shape} and warped neutral {y.shape} must have the same shape")
    if x.shape[0] < 8:
        raise ParameterError(f"the stylistic clip has {x.shape[0]} frames; extraction needs at least 8 (one "
                             f"action, e.g. a gait cycle)")
    return x, y


def _checked_r_values(r_values, m, fs):
    r_values = default_r_values(m, fs) if r_values is None else np.asarray(list(r_values), dtype=int)
    if r_values.size == 0 or r_values.min() < 1 or r_values.max() > m - 1:
        raise ParameterError(f"r_values must lie in 1..{m - 1} (cue intervals in {m} frames); got {r_values}")
    return r_values


def _rate_curves(x, y, r_values, u, rotation, min_range_deg):
    """Which DOFs move; the correlation curve over cue counts of each DOF with a shape to
    follow; and ``G``, their weighted mean (Eq. 6.24)."""
    moving = (np.ptp(x, axis=0) > 1e-9) & (np.ptp(y, axis=0) > 1e-9)
    # a DOF the neutral hardly moves gives its correlation no shape to follow: it takes the
    # sequence's common rate (Eq. 6.24 as written, maximising G over all DOFs)
    pos_range = np.ptp(y[:, ~rotation], axis=0).max() if (~rotation).any() else 0.0
    threshold = np.where(rotation, min_range_deg, 0.01 * pos_range)
    cols = np.flatnonzero(moving & (np.ptp(y, axis=0) >= threshold))
    table = dict(zip(cols, _curves(x[:, cols], y[:, cols], r_values).T)) if cols.size else {}
    if not table:
        return moving, table, np.ones(len(r_values))
    wts = np.array([u[d] for d in table]) + 1e-12
    return moving, table, np.average(np.array(list(table.values())), axis=0, weights=wts)


def _dof_parts(x, y, r: int, p: float):
    """One DOF's movement (Eq. 6.25) and posture (Eqs. 6.27-6.28) at ``r`` cue intervals,
    and the cue spline."""
    m = len(x)
    approx = cue_spline(x, r)
    diff = approx - y
    cues = cue_frames(m, r)
    seg = np.empty(m)
    for a, b in zip(cues[:-1], cues[1:]):                     # Eq. 6.27, segments [a, b)
        seg[a:b] = diff[a:b].mean()
    seg[cues[-1]:] = seg[cues[-1] - 1]
    return x - approx, smoothing_spline(seg, p), approx      # Eqs. 6.25, 6.28


def extract_style(stylistic, neutrals, *, segment_length=None, slack=None, weights=None, r_values=None,
                  tolerance: float = 0.002, p: float = 0.01, fs: float | None = None) -> StyleFeatures:
    """Extract the three feature parts of ``stylistic`` against the best of ``neutrals``.

    Parameters
    ----------
    stylistic : MotionClip
        One action (for walks: the same number of gait cycles as each neutral clip).
    neutrals : list of MotionClip
        Candidate neutral clips of the same skeleton; Eq. 6.14 picks one. A single clip is
        accepted. They are resampled to the input's frame rate and turned to its heading
        first.
    segment_length, slack : int, optional
        CoTW's ``lambda`` and ``delta`` (default: :func:`motion_core.alignment.default_cotw_parameters`).
    weights : ndarray, shape (n_dofs,), optional
        Eq. 6.14's ``u`` (default :func:`extraction_weights`).
    r_values, tolerance, p
        As in :func:`extract_features`.
    fs : float, optional
        Eq. 6.23's sampling rate; default the input's frame rate.

    Returns
    -------
    StyleFeatures
        With the chosen neutral warped onto the input as ``reference``, and Fig. 6.2's
        ``curves``; ``metadata`` names the input and the neutral, the neutrals' scores,
        the frame counts, ``heading_deg`` and whether any input was synthetic.

    Raises
    ------
    ParameterError
        As :func:`select_neutral` and :func:`extract_features`.

    See Also
    --------
    select_neutral : The neutral clip it extracts against.
    translate_style : Adds the extracted features to another neutral clip.
    motion_core.style.rbf.decompose : Gaussian RBFs of a feature (chapter 7).

    References
    ----------
    .. [1] Etemad 2014, chapter 6: section 6.2, eq. (6.6); section 6.3, eqs. (6.14) and
       (6.23)-(6.29): S. A. Etemad, *Perceptually guided processing of style and affect
       in human motion for multimedia applications*, PhD thesis, Carleton University,
       Ottawa, 2014.

    Examples
    --------
    >>> from motion_core import generate_walk
    >>> from motion_core.cycles import walk_cycles
    >>> sad = walk_cycles(generate_walk("sad", cycles=3, fps=30))[0]
    >>> neutral = walk_cycles(generate_walk("neutral", cycles=3, fps=30))[:2]
    >>> features = extract_style(sad, neutral)
    >>> features.movement.shape == (sad.n_frames, sad.n_dofs), features.time_ratio > 1
    (True, True)
    """
    if not isinstance(neutrals, (list, tuple)):
        neutrals = [neutrals]
    neutrals, direction = _comparable_neutrals(stylistic, neutrals)
    u = extraction_weights(stylistic.skeleton) if weights is None else np.asarray(weights, float)
    choice = select_neutral(stylistic, neutrals, weights=u, segment_length=segment_length, slack=slack)
    neutral = neutrals[choice.index]
    x = unwrap_angles(stylistic).values
    # the warped neutral to the input's turn, so an angle unwrapped one turn apart is no offset
    mask = stylistic.skeleton.rotation_mask
    y = match_turns(choice.warped, x, mask)
    features = extract_features(x, y, fs=fs or stylistic.fps, m_neutral=neutral.n_frames, r_values=r_values,
                                tolerance=tolerance, p=p, dof_names=stylistic.dof_names, weights=u,
                                rotation_mask=mask)
    meta = {"stylistic": stylistic.name, "neutral": neutral.name, "neutral_scores": dict(
        zip([n.name for n in neutrals], choice.scores)), "frames": stylistic.n_frames,
        "neutral_frames": neutral.n_frames, "fps": stylistic.fps, "tolerance": tolerance, "p": p,
        "heading_deg": direction,
        "synthetic": bool(stylistic.metadata.get("synthetic") or neutral.metadata.get("synthetic"))}
    return replace(features, metadata=meta, reference=y)


def _comparable_neutrals(stylistic, neutrals):
    """The neutrals at the input's frame rate (so frames and the time ratio of Eq. 6.29
    compare like with like) and heading (a root angle is the same lean only in the same
    direction); and that heading (None for a skeleton without hips)."""
    from ..preparation import resample

    neutrals = [n if abs(n.fps - stylistic.fps) < 1e-6 * stylistic.fps else resample(n, stylistic.fps)
                for n in neutrals]
    direction = heading_or_none(stylistic)
    if direction is not None:
        neutrals = [face(n, direction) for n in neutrals]
    return neutrals, direction


def translate_style(features: StyleFeatures, neutral, *, time: bool = True, movement: bool = True,
                    posture: bool = True, align: str = "utw", skate_cleanup: bool = False):
    """Add extracted features to another neutral clip (style translation, 6.4.2).

    ``align="utw"`` (the thesis): the neutral clip is stretched by the time ratio with
    UTW, and both feature parts are resampled (UTW) to the result's length; they are
    defined over the action, not over frames. ``align="cotw"``: the neutral clip is first
    CoTW-warped onto the features' reference (the extraction's neutral, warped onto the
    stylistic input), so each feature meets the phase of the step it was taken from;
    the result then has the input's timing (the time part comes with it). Needs features
    that carry their reference. ``skate_cleanup`` pins the stance foot afterwards
    (:func:`~motion_core.style.footskate.pin_stance_foot`).

    Parameters
    ----------
    features : StyleFeatures
        The features extracted from a stylistic clip and its neutral
        (:func:`extract_style`).
    neutral : MotionClip
        A neutral clip of the features' skeleton (same DOF names in the same order).
    time, movement, posture : bool
        Which parts to add.
    align : {"utw", "cotw"}
        utw: stretch the neutral clip by the features' time ratio (the thesis); cotw: warp
        it onto the features' reference by CoTW.
    skate_cleanup : bool
        Pin the stance foot afterwards.

    Returns
    -------
    MotionClip
        Named ``<neutral>_as_<stylistic>``, at the neutral's frame rate; it is turned to
        the features' heading for the addition and back afterwards;
        ``metadata["translated"]`` records the parts, the time ratio and ``align``.

    Raises
    ------
    ParameterError
        If ``align`` is not allowed, the DOFs differ, or ``align="cotw"`` is asked of
        features without a reference.

    See Also
    --------
    extract_style : Extracts the features it adds.
    motion_core.style.rbf.synthesise : Adds expert RBF features instead (chapter 7).
    motion_core.recognition.ensembles.RBFTranslator : Translation by RBF networks (chapter 8).

    References
    ----------
    .. [1] Etemad 2014, section 6.4.2 (style translation), eq. (6.6): S. A. Etemad,
       *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """
    from .._checks import check_option

    check_option("align", align, ("utw", "cotw"))
    from ..warping import utw

    if tuple(neutral.dof_names) != tuple(features.dof_names):
        missing = sorted(set(features.dof_names) - set(neutral.dof_names))[:5]
        raise ParameterError(f"neutral clip {neutral.name!r} has other DOFs than the features "
                             f"({features.metadata.get('stylistic', '?')}); e.g. missing: {', '.join(missing)}")
    # the features were taken in the input's heading: apply them there, then turn back
    own = heading_or_none(neutral)
    direction = features.metadata.get("heading_deg")
    delta = 0.0 if own is None or direction is None else (direction - own + 180.0) % 360.0 - 180.0
    turned = abs(delta) >= 1.0
    if turned:
        neutral = turn(neutral, delta)
    base = unwrap_angles(neutral).values
    m_out = max(2, int(round(neutral.n_frames * (features.time_ratio if time else 1.0))))
    if align == "cotw":
        if features.reference is None:
            raise ParameterError("align='cotw' needs features with a 'reference' (extracted by this version)")
        ref = neutral.with_values(features.reference, name="reference")
        warped = _warp_to(neutral, ref, extraction_weights(neutral.skeleton), None, None)
        warped = match_turns(warped, features.reference, neutral.skeleton.rotation_mask)
        m_out = features.n_frames if time else neutral.n_frames
        values = utw(warped, m_out)
    else:
        values = utw(base, m_out)
    if movement:
        values = values + utw(features.movement, m_out)
    if posture:
        values = values + utw(features.posture, m_out)
    parts = [p for p, on in (("time", time), ("movement", movement), ("posture", posture)) if on]
    meta = dict(neutral.metadata, translated={"features_from": features.metadata.get("stylistic"),
                                              "parts": parts, "time_ratio": features.time_ratio,
                                              "align": align})
    style = features.metadata.get("stylistic", "style")
    out = neutral.with_values(values, name=f"{neutral.name}_as_{style}", metadata=meta)
    if turned:
        out = turn(out, -delta)
    if skate_cleanup:
        from .footskate import pin_stance_foot

        out = pin_stance_foot(out)
    return out
