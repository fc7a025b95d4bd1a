"""Simulated experts for the feature editor (Etemad 2014, 7.5), for tests, planning and
the reproduction of Table 7.4, Table 7.3 and Fig. 7.8.

An expert converts the neutral walk into each theme with that theme's default features
(:func:`motion_core.style.themes.default_feature_set`, Table 7.4's entries in the order
the thesis ranks them): entry ``r`` of ``n`` is used with a probability falling linearly
from ``p_first`` to ``p_last``, both sides of a paired joint together (the thesis's
animators treated them symmetrically); each RBF's amplitude, centre and width vary from
expert to expert. An expert also edits a few other DOFs (Poisson with mean
``extra_features``), each a broad tilt with probability ``extra_posture[theme]`` or else
a changed swing, so the share of posture features can follow Table 7.3.

:func:`simulate_expert_sessions` runs the experts through the editor's own session store
(:class:`~studies.editor.sessions.SessionStore`: practice, then the six themes in each
expert's random order, every set saved as finished), so
:func:`~studies.editor.aggregate.aggregate_sessions` reads them as it reads real ones.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from motion_core.style.rbf import RBF, Feature, FeatureSet
from motion_core.style.themes import THEMES, default_feature_set

from .schemas import FeatureSetModel
from motion_core.infrastructure.docs import fill_doc


@dataclass(frozen=True, kw_only=True)
class ExpertModel:
    """How simulated experts edit (see the module docstring)."""

    p_first: float = 0.97
    p_last: float = 0.5
    amplitude_sd: float = 0.25      # relative spread of an RBF's amplitude
    mu_sd: float = 0.03             # spread of its centre (cycle fraction)
    sigma_sd: float = 0.15          # relative spread of its width
    extra_features: float = 1.5     # mean number of DOFs edited beyond the theme's entries
    extra_posture: dict = field(default_factory=lambda: {t: 0.3 for t in THEMES})

    def use_probability(self, rank: int, n: int) -> float:
        """Probability that an expert uses the theme's entry of ``rank`` (0 first).

        Parameters
        ----------
        rank : int
            The entry's rank in the theme's default set, 0 first.
        n : int
            Entries in the set; the probability falls linearly from :attr:`p_first` to
            :attr:`p_last`.
        """
        return self.p_first + (self.p_last - self.p_first) * rank / max(n - 1, 1)


def _jitter(rbfs, model: ExpertModel, rng) -> tuple:
    out = []
    for r in rbfs:
        alpha = float(np.clip(r.alpha * (1 + model.amplitude_sd * rng.standard_normal()), -180, 180))
        mu = float(np.clip(r.mu + model.mu_sd * rng.standard_normal(), -0.25, 1.25))
        sigma2 = float(np.clip(r.sigma2 * (1 + model.sigma_sd * rng.standard_normal()) ** 2, 1e-4, 1.0))
        out.append(RBF(alpha, mu, sigma2))
    return tuple(out)


def _extra(dof: str, theme: str, model: ExpertModel, rng) -> Feature:
    if rng.random() < model.extra_posture.get(theme, 0.3):
        return Feature(dof, (RBF(float(rng.choice([-1, 1]) * rng.uniform(3, 8)), 0.5, 0.25),))
    a = float(rng.choice([-1, 1]) * rng.uniform(2, 6))
    start = float(rng.uniform(0.1, 0.4))
    return Feature(dof, tuple(sorted((RBF(a, start, 0.01), RBF(-a, start + 0.5, 0.01)), key=lambda r: r.mu)))


def _one_per_dof(features) -> tuple:
    """Features on the same DOF joined into one (the editor keeps one per DOF, up to
    :data:`~studies.editor.schemas.MAX_RBFS` RBFs: the largest are kept)."""
    from .schemas import MAX_RBFS

    by_dof = {}
    for f in features:
        by_dof.setdefault(f.dof, []).extend(f.rbfs)
    return tuple(Feature(dof, tuple(sorted(sorted(rbfs, key=lambda r: -abs(r.alpha))[:MAX_RBFS], key=lambda r: r.mu)))
                 for dof, rbfs in by_dof.items())


@fill_doc
def expert_set(theme: str, neutral, model: ExpertModel, rng, *, default: FeatureSet | None = None) -> FeatureSet:
    """One simulated expert's set for ``theme`` on ``neutral``.

    Parameters
    ----------
    theme : str
        The theme edited.
    neutral : MotionClip
        The neutral clip the features are added to.
    model : ExpertModel
        The simulated expert.
    %(rng)s
    default : FeatureSet, optional
        The set the expert starts from; the theme's default set on ``neutral`` when omitted.
    """
    default = default or default_feature_set(theme, neutral)
    entries = default.entries()
    used = {e for k, e in enumerate(entries) if rng.random() < model.use_probability(k, len(entries))}
    features = [Feature(f.dof, _jitter(f.rbfs, model, rng)) for f in default.features if (f.label or f.dof) in used]
    taken = {f.dof for f in default.features}
    free = [d for d, rot in zip(neutral.dof_names, neutral.skeleton.rotation_mask) if rot and d not in taken]
    for dof in rng.choice(free, size=min(len(free), int(rng.poisson(model.extra_features))), replace=False):
        features.append(_extra(str(dof), theme, model, rng))
    return FeatureSet(theme, _one_per_dof(features), {"simulated_expert": True})


def simulate_expert_sessions(neutral_file, sessions_dir, n_experts: int, *, model: ExpertModel = ExpertModel(),
                             seed: int = 0) -> list[str]:
    """``n_experts`` simulated experts, each finishing the practice and every theme in the
    editor's session store at ``sessions_dir`` (editing the neutral BVH ``neutral_file``);
    returns their ids.

    Parameters
    ----------
    neutral_file : str or Path
        The neutral BVH the experts edit.
    sessions_dir : str or Path
        The editor's sessions folder.
    n_experts : int
        How many experts, 1 to 500.
    model : ExpertModel, default ExpertModel()
        The simulated expert.
    seed : int, default 0
        Seed of every random choice: the same seed writes the same sessions.
    """
    from motion_core import read_bvh
    from motion_core._checks import check_int

    from .sessions import SessionStore

    n_experts = check_int("experts", n_experts, minimum=1, maximum=500)
    neutral = read_bvh(neutral_file)
    dofs = [d for d, rot in zip(neutral.dof_names, neutral.skeleton.rotation_mask) if rot]
    store = SessionStore(sessions_dir, neutral_file, dofs)
    defaults = {t: default_feature_set(t, neutral) for t in THEMES}
    ids = []
    for k in range(n_experts):
        expert = f"SIM{k + 1:03d}"
        session = store.open(expert)
        store.save(expert, "practice", FeatureSetModel(), finish=True)
        for theme in session.order:   # each expert's own random order; the edits do not depend on it
            rng = np.random.default_rng([seed, k, THEMES.index(theme)])
            fset = expert_set(theme, neutral, model, rng, default=defaults[theme])
            store.save(expert, theme, FeatureSetModel.model_validate(fset.to_dict()), finish=True)
        ids.append(expert)
    return ids
