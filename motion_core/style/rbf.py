"""Gaussian-RBF secondary features (Etemad 2014, chapter 7, Eqs. 7.1-7.5).

A feature on one DOF is ``sum_j alpha_j exp(-(t - mu_j)^2 / (2 sigma_j^2))`` (Eqs.
7.1-7.2). Here ``t``, ``mu`` and ``sigma`` are in cycle-relative time (0 at the first
frame, 1 one frame after the last), so a feature set applies to clips of any length;
``alpha`` is in the DOF's units (degrees for rotations). A feature set is the ``n_dofs x
M`` table of Eq. 7.3, stored as data (JSON or YAML) with its DOFs named.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Annotated

import numpy as np
from pydantic import Field
from scipy import optimize

from .._checks import check_int
from ..errors import ParameterError
from ..infrastructure.schema import ConfigModel
from ..infrastructure.storage import replace_file


def gaussian(t, mu: float, sigma2: float) -> np.ndarray:
    """Eq. 7.1 in cycle-relative time.

    Parameters
    ----------
    t : float or array_like
        Cycle-relative time (0 at the first frame, 1 one frame after the last).
    mu : float
        Centre, cycle-relative.
    sigma2 : float
        Variance, in squared cycle fractions.

    Returns
    -------
    ndarray
        ``exp(-(t - mu)^2 / (2 sigma2))``, the shape of ``t``; the peak is 1.

    See Also
    --------
    decompose : Fits a sum of these to a feature.

    References
    ----------
    .. [1] Etemad 2014, section 7.3, eqs. (7.1)-(7.2): S. A. Etemad, *Perceptually
       guided processing of style and affect in human motion for multimedia
       applications*, PhD thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> float(gaussian(0.5, 0.5, 0.01))
    1.0
    """
    return np.exp(-((np.asarray(t, dtype=float) - mu) ** 2) / (2.0 * sigma2))


def cycle_time(n_frames: int) -> np.ndarray:
    """Cycle-relative time of each frame: ``k / n_frames`` for ``k = 0 .. n_frames - 1``.

    Parameters
    ----------
    n_frames : int
        Frames of one cycle, at least 1.

    Returns
    -------
    ndarray, shape (n_frames,)

    Examples
    --------
    >>> cycle_time(4).tolist()
    [0.0, 0.25, 0.5, 0.75]
    """
    return np.arange(n_frames) / n_frames


@dataclass(frozen=True)
class RBF:
    """One Gaussian RBF of a feature (Etemad 2014, Eq. 7.1); calling it at times ``t`` gives
    ``alpha * gaussian(t, mu, sigma2)``.

    Parameters
    ----------
    alpha : float
        Amplitude in the DOF's units (degrees, or skeleton units on position channels).
    mu : float
        Centre, cycle-relative (0 to 1 over the cycle).
    sigma2 : float
        Variance, squared cycle fractions, > 0.

    Raises
    ------
    ParameterError
        If a value is not finite or ``sigma2 <= 0``.
    """
    alpha: float
    mu: float
    sigma2: float

    def __post_init__(self):
        for name in ("alpha", "mu", "sigma2"):
            if not np.isfinite(getattr(self, name)):
                raise ParameterError(f"RBF {name} must be finite; got {getattr(self, name)}")
        if self.sigma2 <= 0:
            raise ParameterError(f"RBF sigma2 must be > 0; got {self.sigma2}")

    def __call__(self, t):
        return self.alpha * gaussian(t, self.mu, self.sigma2)


@dataclass(frozen=True)
class Feature:
    """The RBFs added to one DOF (``"Joint.Channel"``). Features sharing a ``label``
    (a left and a right joint, say) form one entry of the ranking, as in Table 7.4.

    Parameters
    ----------
    dof : str
        ``"Joint.Channel"``.
    rbfs : tuple of RBF
    label : str
        The ranking entry it belongs to; empty for a feature that is its own entry.
    """

    dof: str
    rbfs: tuple
    label: str = ""

    def evaluate(self, n_frames: int) -> np.ndarray:
        """The feature's offset at every frame of a clip of ``n_frames`` frames.

        Parameters
        ----------
        n_frames : int
            Frames of the clip (one cycle), at least 1.

        Returns
        -------
        ndarray, shape (n_frames,)
            The sum of the RBFs at :func:`cycle_time` (DOF units).

        Examples
        --------
        >>> Feature("Head.Xrotation", (RBF(2.0, 0.5, 0.01),)).evaluate(4).round(3).tolist()
        [0.0, 0.088, 2.0, 0.088]
        """
        t = cycle_time(n_frames)
        return sum((r(t) for r in self.rbfs), np.zeros(n_frames))


@dataclass(frozen=True)
class FeatureSet:
    """A theme's features, most important first (the order is the ranking).

    Parameters
    ----------
    theme : str
        The theme's name (``"sad"``).
    features : tuple of Feature
        Most important first.
    metadata : dict
        Free-form facts (who made it, from what).

    Examples
    --------
    >>> fs = FeatureSet("sad", (Feature("Hips.Xrotation", (RBF(2.0, 0.5, 0.01),), "hips"),
    ...                         Feature("Head.Xrotation", (RBF(5.0, 0.5, 0.2),))))
    >>> fs.entries(), fs.top(1).entries()
    (['hips', 'Head.Xrotation'], ['hips'])
    """

    theme: str
    features: tuple
    metadata: dict = field(default_factory=dict)

    def entries(self) -> list[str]:
        """The ranked entries: each label once, in order (an unlabelled feature is its own)."""
        out = []
        for f in self.features:
            key = f.label or f.dof
            if key not in out:
                out.append(key)
        return out

    def top(self, k: int) -> "FeatureSet":
        """The ``k`` most important entries (both sides of a paired entry come together).

        Parameters
        ----------
        k : int
            Entries kept, >= 0 (more than there are keeps all).

        Returns
        -------
        FeatureSet

        Raises
        ------
        ParameterError
            If ``k`` is not an integer >= 0.
        """
        k = check_int("k", k, minimum=0)
        keep = set(self.entries()[:k])
        return FeatureSet(self.theme, tuple(f for f in self.features if (f.label or f.dof) in keep), self.metadata)

    def offsets(self, dof_names, n_frames: int) -> np.ndarray:
        """The features as an (n_frames, n_dofs) array over the given DOFs.

        Parameters
        ----------
        dof_names : sequence of str
            The clip's DOFs, in column order.
        n_frames : int
            Frames of the clip (one cycle), at least 1.

        Returns
        -------
        ndarray, shape (n_frames, n_dofs)
            Zero on DOFs without a feature; several features on one DOF add up.

        Raises
        ------
        ParameterError
            If a feature's DOF is not among ``dof_names``.
        """
        index = {d: i for i, d in enumerate(dof_names)}
        out = np.zeros((n_frames, len(dof_names)))
        for f in self.features:
            if f.dof not in index:
                raise ParameterError(f"feature set {self.theme!r}: DOF {f.dof!r} is not in the clip; "
                                     f"the clip's DOFs start {', '.join(list(dof_names)[:6])}, ...")
            out[:, index[f.dof]] += f.evaluate(n_frames)
        return out

    def to_dict(self) -> dict:
        return {"theme": self.theme, "metadata": self.metadata,
                "features": [{"dof": f.dof, **({"label": f.label} if f.label else {}),
                              "rbfs": [asdict(r) for r in f.rbfs]} for f in self.features]}

    def save(self, path) -> Path:
        """Write the set as JSON, or YAML when the suffix is ``.yaml`` or ``.yml``.

        Parameters
        ----------
        path : str or Path
            The file; an existing one is overwritten.

        Returns
        -------
        Path
        """
        path = Path(path)
        text = json.dumps(self.to_dict(), indent=2) + "\n"
        if path.suffix.lower() in (".yaml", ".yml"):
            import yaml

            text = yaml.safe_dump(self.to_dict(), sort_keys=False)
        replace_file(path, text, mode=0o644)
        return path


class RBFSpec(ConfigModel):
    """One Gaussian RBF of a feature (Etemad 2014, Eq. 7.1) in cycle-relative time: the
    amplitude ``alpha`` (degrees, or skeleton units on position channels), the centre
    ``mu`` (0 to 1 over the cycle) and the variance ``sigma2``."""

    alpha: Annotated[float, Field(strict=True, allow_inf_nan=False)]
    mu: Annotated[float, Field(strict=True, allow_inf_nan=False)]
    sigma2: Annotated[float, Field(strict=True, gt=0, allow_inf_nan=False)]


class FeatureSpec(ConfigModel):
    """The RBFs added to one DOF (``"Joint.Channel"``); features sharing a ``label`` are
    one entry of the ranking."""

    dof: Annotated[str, Field(strict=True, min_length=1, max_length=128)]
    rbfs: Annotated[list[RBFSpec], Field(min_length=1)]
    label: Annotated[str, Field(strict=True, max_length=200)] = ""


class FeatureSetFile(ConfigModel):
    """A feature set file (JSON or YAML): a theme's features, most important first (the
    order is the ranking), and free-form metadata (who made it, from what)."""

    theme: Annotated[str, Field(strict=True, max_length=64)] = ""
    features: list[FeatureSpec]
    metadata: dict = {}

    def feature_set(self) -> FeatureSet:
        return FeatureSet(self.theme, tuple(Feature(f.dof, tuple(RBF(r.alpha, r.mu, r.sigma2) for r in f.rbfs),
                                                    f.label) for f in self.features), dict(self.metadata))


def load_feature_set(path) -> FeatureSet:
    """Read a feature set (JSON or YAML); errors name the file, line and key.

    Parameters
    ----------
    path : str or Path
        A file in the format of :class:`FeatureSetFile`.

    Returns
    -------
    FeatureSet

    Raises
    ------
    ConfigError
        If the file cannot be read or breaks the format (unknown keys, an RBF without a
        positive ``sigma2``, values that are not finite numbers, ...).
    """
    from ..infrastructure.schema import load_config

    return load_config(FeatureSetFile, Path(path), "feature set").feature_set()


def feature_set_from_dict(data, *, source="<feature set>") -> FeatureSet:
    """A feature set from a parsed mapping (the format :meth:`FeatureSet.to_dict` writes).

    Parameters
    ----------
    data : dict
        The parsed JSON or YAML mapping of a feature-set file (``theme`` and its RBFs per
        DOF).
    source : str
        Where the data come from, for messages.

    Returns
    -------
    FeatureSet

    Raises
    ------
    ConfigError
        If ``data`` breaks the format of :class:`FeatureSetFile`.
    """
    from ..infrastructure.schema import validate_config

    return validate_config(FeatureSetFile, data, source=source).feature_set()


# -- decomposition (Table 7.1, Fig. 7.5) --------------------------------------------------
def _model(params, t):
    a, mu, log_s = params[0::3], params[1::3], params[2::3]
    s2 = np.exp(2 * log_s)
    return (a[:, None] * np.exp(-((t[None, :] - mu[:, None]) ** 2) / (2 * s2[:, None]))).sum(axis=0)


def _jacobian(params, t):
    """d model / d (alpha, mu, log sigma) per RBF, shape (n_t, 3M), analytic: the fit then
    needs no finite differences (3M + 1 model evaluations fewer per step)."""
    a, mu, log_s = params[0::3], params[1::3], params[2::3]
    s2 = np.exp(2 * log_s)
    d = t[:, None] - mu[None, :]
    g = np.exp(-(d ** 2) / (2 * s2[None, :]))
    jac = np.empty((t.size, params.size))
    jac[:, 0::3] = g
    jac[:, 1::3] = a * g * d / s2
    jac[:, 2::3] = a * g * d ** 2 / s2
    return jac


def decompose(signal, M: int, *, min_sigma: float = 0.02, max_sigma: float = 0.6, max_nfev: int | None = None):
    """Least-squares fit of ``M`` Gaussian RBFs to one feature trajectory.

    RBFs are placed greedily where the residual is largest, then all ``3M`` parameters
    are refined together (``scipy.optimize.least_squares``, ``sigma`` bounded to
    ``[min_sigma, max_sigma]`` of the cycle).

    Parameters
    ----------
    signal : array_like, shape (n_frames,)
        One DOF's feature over a cycle (DOF units).
    M : int
        Number of RBFs, 1 to 20.
    min_sigma, max_sigma : float
        Bounds of each RBF's standard deviation, cycle fractions; centres are bounded to
        ``[-0.25, 1.25]``.
    max_nfev : int, optional
        Cap on the joint refinement's evaluations (None: SciPy's default). With many
        RBFs on a short cycle the problem is nearly degenerate and the refinement can
        take a thousand steps for a small gain.

    Returns
    -------
    rbfs : list of RBF
        Sorted by ``mu``.
    rmse : float
        Root mean square residual, DOF units.

    Raises
    ------
    ParameterError
        If ``M`` is not an integer from 1 to 20.

    See Also
    --------
    rmse_curve : The fit's error for each number of RBFs.
    gaussian : One RBF (eq. (7.1)).
    synthesise : Adds a feature set's RBFs to a clip.

    References
    ----------
    .. [1] Etemad 2014, section 7.3, eqs. (7.1)-(7.3): S. A. Etemad, *Perceptually
       guided processing of style and affect in human motion for multimedia
       applications*, PhD thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> y = 4 * gaussian(cycle_time(60), 0.3, 0.05 ** 2)
    >>> rbfs, rmse = decompose(y, 1)
    >>> [round(v, 3) for v in (rbfs[0].alpha, rbfs[0].mu, rbfs[0].sigma2 ** 0.5)], rmse < 1e-6
    ([4.0, 0.3, 0.05], True)
    """
    M = check_int("M", M, minimum=1, maximum=20)
    y = np.asarray(signal, dtype=float)
    t = cycle_time(len(y))
    params = []
    resid = y.copy()
    lo_s, hi_s = np.log(min_sigma), np.log(max_sigma)
    for _ in range(M):  # greedy start
        k = int(np.argmax(np.abs(resid)))
        start = np.array([resid[k], t[k], np.log(0.08)])
        fit = optimize.least_squares(lambda p, target=resid: _model(p, t) - target, start,
                                     jac=lambda p: _jacobian(p, t),
                                     bounds=([-np.inf, -0.25, lo_s], [np.inf, 1.25, hi_s]))
        params.extend(fit.x)
        resid = y - _model(np.array(params), t)
    p0 = np.array(params)
    lower = np.tile([-np.inf, -0.25, lo_s], M)
    upper = np.tile([np.inf, 1.25, hi_s], M)
    fit = optimize.least_squares(lambda p: _model(p, t) - y, np.clip(p0, lower + 1e-12, upper - 1e-12),
                                 jac=lambda p: _jacobian(p, t),
                                 bounds=(lower, upper), max_nfev=max_nfev)
    x = fit.x
    rbfs = sorted((RBF(float(x[3 * j]), float(x[3 * j + 1]), float(np.exp(2 * x[3 * j + 2]))) for j in range(M)),
                  key=lambda r: r.mu)
    rmse = float(np.sqrt(np.mean((_model(x, t) - y) ** 2)))
    return rbfs, rmse


def rmse_curve(signals, Ms=range(1, 9), *, max_nfev: int | None = None) -> dict:
    """Mean RMSE per DOF for each ``M`` over a set of feature trajectories (Fig. 7.5).

    ``signals`` is an (n_frames, n_dofs) array; constant DOFs are left out. The curve is
    made non-increasing in M by starting each M from the best of its own fit and M - 1's
    fit plus one RBF, so more RBFs never fit worse.

    Parameters
    ----------
    signals : array_like, shape (n_frames, n_dofs)
        Feature trajectories, DOF units.
    Ms : iterable of int
        The RBF counts, increasing.
    max_nfev : int, optional
        As in :func:`decompose`.

    Returns
    -------
    dict of int to float
        ``M`` -> mean RMSE over the DOFs that move (0 when none does).

    Raises
    ------
    ParameterError
        If an ``M`` is outside 1 to 20.

    See Also
    --------
    decompose : The fit measured.

    References
    ----------
    .. [1] Etemad 2014, section 7.3, Fig. 7.5: S. A. Etemad, *Perceptually guided
       processing of style and affect in human motion for multimedia applications*, PhD
       thesis, Carleton University, Ottawa, 2014.
    """
    y = np.asarray(signals, dtype=float)
    out = {}
    best = {}
    for M in Ms:
        errs = []
        for d in range(y.shape[1]):
            col = y[:, d]
            if np.ptp(col) < 1e-9:
                continue
            _, e = decompose(col, M, max_nfev=max_nfev)
            e = min(e, best.get(d, np.inf))  # M RBFs can always do what M - 1 did (alpha = 0)
            best[d] = e
            errs.append(e)
        out[M] = float(np.mean(errs)) if errs else 0.0
    return out


def aligned_difference(stylistic, neutral, *, min_range: float = 0.5):
    """A style's secondary features as Etemad (2014, 7.3) takes them to test RBFs: the
    stylistic clip CoTW-aligned onto the neutral one (segment a quarter of the neutral,
    slack segment - 4) minus the neutral, on the rotation DOFs that move by more than
    ``min_range`` degrees. Returns ``(features, dof_names)``, features of shape
    (n_frames_neutral, n_kept).

    Parameters
    ----------
    stylistic : MotionClip
        The styled performance.
    neutral : MotionClip
        The neutral performance of the same skeleton; its frames are the features' frames.
    min_range : float, default 0.5
        Degrees: a DOF whose difference moves by no more than this (peak to peak) is
        left out.
    """
    from ..preparation import unwrap_angles
    from ..warping import cotw, utw

    if tuple(stylistic.dof_names) != tuple(neutral.dof_names):
        raise ParameterError(f"clips {stylistic.name!r} and {neutral.name!r} have different skeletons")
    x, n = unwrap_angles(stylistic).values, unwrap_angles(neutral).values
    m = n.shape[0]
    lam = max(5, m // 4)
    sf = (cotw(utw(x, m), n, lam, lam - 4).warped - n)[:, neutral.skeleton.rotation_mask]
    names = [d for d, r in zip(neutral.dof_names, neutral.skeleton.rotation_mask) if r]
    keep = np.ptp(sf, axis=0) > min_range
    return sf[:, keep], [d for d, k in zip(names, keep) if k]


# -- aggregation, ranking and shapes (Eq. 7.5, Fig. 7.9) -----------------------------------
def aggregate(expert_sets, theme: str | None = None) -> FeatureSet:
    """Eq. 7.5: per DOF, sort each expert's RBFs by ``mu``, add them slot by slot and
    divide each slot by the number of experts who used it. Features are ranked by how many
    experts used the DOF (ties: larger mean ``|alpha|`` first).

    Parameters
    ----------
    expert_sets : sequence of FeatureSet
        One set per expert.
    theme : str, optional
        The result's theme; the first set's by default.

    Returns
    -------
    FeatureSet
        Its features carry no labels; ``metadata`` holds ``experts`` (how many sets) and
        ``used_by`` (DOF -> number of experts).

    See Also
    --------
    rank_features : The ranking alone.
    synthesise : Applies the aggregated set.

    References
    ----------
    .. [1] Etemad 2014, section 7.5.2, eqs. (7.4)-(7.5): S. A. Etemad, *Perceptually
       guided processing of style and affect in human motion for multimedia
       applications*, PhD thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> a = FeatureSet("sad", (Feature("Head.Xrotation", (RBF(5.0, 0.5, 0.2),)),
    ...                        Feature("Hips.Xrotation", (RBF(2.0, 0.5, 0.01),))))
    >>> b = FeatureSet("sad", (Feature("Head.Xrotation", (RBF(3.0, 0.4, 0.1),)),))
    >>> mean = aggregate([a, b])
    >>> mean.features[0].rbfs[0].alpha, mean.metadata["used_by"]
    (4.0, {'Head.Xrotation': 2, 'Hips.Xrotation': 1})
    """
    by_dof = {}
    for s in expert_sets:
        for f in s.features:
            by_dof.setdefault(f.dof, []).append(sorted(f.rbfs, key=lambda r: r.mu))
    features = []
    for dof, lists in by_dof.items():
        slots = max(len(x) for x in lists)
        rbfs = []
        for j in range(slots):
            used = [x[j] for x in lists if len(x) > j]
            n = len(used)
            rbfs.append(RBF(sum(r.alpha for r in used) / n, sum(r.mu for r in used) / n,
                            sum(r.sigma2 for r in used) / n))
        features.append((len(lists), float(np.mean([abs(r.alpha) for r in rbfs])), Feature(dof, tuple(rbfs))))
    features.sort(key=lambda x: (-x[0], -x[1]))
    return FeatureSet(theme or (expert_sets[0].theme if expert_sets else ""), tuple(f for *_, f in features),
                      {"experts": len(expert_sets), "used_by": {f.dof: n for n, _, f in features}})


def rank_features(expert_sets) -> list[tuple[str, int]]:
    """DOFs by how many experts used them, most first.

    Parameters
    ----------
    expert_sets : sequence of FeatureSet
        The feature sets of one theme that experts made in the editor, one each.

    Returns
    -------
    list of (str, int)
        ``(dof, experts)``; ties in DOF-name order.

    See Also
    --------
    aggregate : The aggregated set in this order.

    References
    ----------
    .. [1] Etemad 2014, sections 7.5.2 and 7.6.2, Table 7.4: S. A. Etemad, *Perceptually
       guided processing of style and affect in human motion for multimedia
       applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """
    counts = {}
    for s in expert_sets:
        for f in s.features:
            counts[f.dof] = counts.get(f.dof, 0) + 1
    return sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))


def shape_type(rbfs, *, broad: float = 0.2) -> int:
    """Fig. 7.9: 1 a broad single RBF (a posture change, "tilt"), 2 a narrower single RBF
    (a changed swing), 3 two same-sign RBFs (one per step), 4 two opposite-sign RBFs.
    ``broad`` is the sigma (cycle fraction) from which one RBF counts as broad.

    Parameters
    ----------
    rbfs : sequence of RBF
        A feature's RBFs; those with ``alpha = 0`` are ignored, and of more than two the
        two largest ``|alpha|`` decide.
    broad : float
        Cycle fraction.

    Returns
    -------
    int
        1 to 4.

    Raises
    ------
    ParameterError
        If no RBF has a non-zero ``alpha``.

    See Also
    --------
    posture_movement_share : The shares of these types in a set.

    References
    ----------
    .. [1] Etemad 2014, section 7.6.3, Fig. 7.9: S. A. Etemad, *Perceptually guided
       processing of style and affect in human motion for multimedia applications*, PhD
       thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> shape_type([RBF(5, 0.5, 0.3 ** 2)]), shape_type([RBF(2, 0.25, 0.01), RBF(-2, 0.75, 0.01)])
    (1, 4)
    """
    rbfs = [r for r in rbfs if abs(r.alpha) > 0]
    if not rbfs:
        raise ParameterError("a feature without RBFs has no shape")
    if len(rbfs) == 1:
        return 1 if np.sqrt(rbfs[0].sigma2) >= broad else 2
    two = sorted(rbfs, key=lambda r: -abs(r.alpha))[:2]
    return 3 if np.sign(two[0].alpha) == np.sign(two[1].alpha) else 4


def posture_movement_share(feature_set: FeatureSet, **shape_options) -> dict:
    """Table 7.3: percentage of a set's features that are posture (shape type 1) and
    movement (types 2-4).

    Parameters
    ----------
    feature_set : FeatureSet
        The set whose features are counted by shape type.
    **shape_options
        Passed to :func:`shape_type` (``broad``).

    Returns
    -------
    dict
        ``posture_pct``, ``movement_pct`` (percent) and ``features`` (how many features
        with a non-zero RBF were counted).

    Raises
    ------
    ParameterError
        If no feature has a non-zero RBF.

    See Also
    --------
    shape_type : The type of one feature.

    References
    ----------
    .. [1] Etemad 2014, section 7.6.3, Table 7.3: S. A. Etemad, *Perceptually guided
       processing of style and affect in human motion for multimedia applications*, PhD
       thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> fs = FeatureSet("t", (Feature("a", (RBF(5, 0.5, 0.25),)), Feature("b", (RBF(2, 0.3, 0.01),)),
    ...                       Feature("c", (RBF(2, 0.25, 0.01), RBF(-2, 0.75, 0.01)))))
    >>> {k: round(v, 1) for k, v in posture_movement_share(fs).items()}
    {'posture_pct': 33.3, 'movement_pct': 66.7, 'features': 3}
    """
    types = [shape_type(f.rbfs, **shape_options) for f in feature_set.features if any(r.alpha for r in f.rbfs)]
    if not types:
        raise ParameterError(f"feature set {feature_set.theme!r} has no feature with a non-zero RBF")
    posture = 100.0 * sum(t == 1 for t in types) / len(types)
    return {"posture_pct": posture, "movement_pct": 100.0 - posture, "features": len(types)}


# -- synthesis (7.6.4-7.6.5) ---------------------------------------------------------------
def synthesise(clip, feature_set: FeatureSet, *, k: int | None = None, w: float = 1.0):
    """Add the ``k`` most important features, scaled by ``w``, to a clip (a neutral
    cycle); a negative ``w`` inverts the theme (Etemad 2014, 7.6.5).

    Parameters
    ----------
    clip : MotionClip
        A neutral cycle; the features stretch over its frames.
    feature_set : FeatureSet
        The theme's features, ranked (most important first).
    k : int, optional
        Entries used (:meth:`FeatureSet.top`); all by default.
    w : float
        Scale of the offsets.

    Returns
    -------
    MotionClip
        Named ``<clip>_<theme>_k<k>_w<w>``; ``metadata["synthesised"]`` holds the theme,
        the entries used and ``w``.

    Raises
    ------
    ParameterError
        If ``w`` is not finite, ``k`` is negative, or a feature's DOF is not in the clip.

    See Also
    --------
    aggregate : The expert feature set it adds.
    motion_core.style.themes.default_feature_set : A theme's default set.
    motion_core.style.extraction.translate_style : Adds features extracted from a clip instead (chapter 6).

    References
    ----------
    .. [1] Etemad 2014, sections 7.2-7.3, eqs. (7.1)-(7.3); sections 7.6.4-7.6.5 (the
       weight ``w``, inversion): S. A. Etemad, *Perceptually guided processing of style
       and affect in human motion for multimedia applications*, PhD thesis, Carleton
       University, Ottawa, 2014.
    """
    if not np.isfinite(w):
        raise ParameterError(f"w must be finite; got {w}")
    chosen = feature_set if k is None else feature_set.top(k)
    offsets = chosen.offsets(clip.dof_names, clip.n_frames)
    k_used = len(chosen.entries())
    meta = dict(clip.metadata, synthesised={"theme": feature_set.theme, "k": k_used, "w": float(w)})
    return clip.with_values(clip.values + w * offsets, name=f"{clip.name}_{feature_set.theme}_k{k_used}_w{w:g}",
                            metadata=meta)
