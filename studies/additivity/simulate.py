"""Simulated participants for tests and planning.

An observer perceives a stimulus's affect as ``min(sum of its regions' weights, ceiling)
- C`` for multi-region stimuli (the thesis's model, Eq. 5.2, with a known offset C), 0 for
the neutral walk and 1 for the full one; the rating is that intensity on the scale plus
Gaussian noise, rounded and clipped. With ``combination_sd`` each multi-region stimulus
also departs from the model by an amount drawn once per study and shared by all its
participants (some combinations add up to more than others, as the spread of the
thesis's differences in Fig. 5.9 shows). With probability ``p_fail_validation`` the observer
names a wrong class in one validation trial (and so is excluded by the analysis).

:func:`simulate_sessions` writes session files in exactly the runner's format without a
window; :func:`autopilot_plan` turns the same observer into key presses for the real
PsychoPy session (both through :mod:`studies.simulation`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import simulation as shared
from ..session.trials import StimulusTrial
from motion_core.infrastructure.docs import fill_doc

DEFAULT_CLASSES = {
    "happy": {"weights": {"H": 0.10, "T": 0.20, "A": 0.40, "L": 0.35}, "offset": 0.02},
    "sad": {"weights": {"H": 0.40, "T": 0.35, "A": 0.25, "L": 0.30}, "offset": 0.35},
}


@dataclass(frozen=True, kw_only=True)
class ObserverModel:
    """How simulated participants answer; ``classes`` maps a class to its region
    ``weights`` and additivity ``offset`` (classes not listed get equal weights, C = 0.1)."""

    classes: dict = field(default_factory=lambda: dict(DEFAULT_CLASSES))
    ceiling: float = 1.0
    noise: float = 0.5                  # rating-scale units
    p_fail_validation: float = 0.05
    participant_sd: float = 0.03        # person-to-person spread of the weights
    combination_sd: float = 0.0         # spread of the combinations' departures from the model (per study)

    def class_model(self, cls: str):
        """``(weights, offset)`` of class ``cls``: region letter -> weight, and the offset a
        multi-region combination falls below the sum.

        Parameters
        ----------
        cls : str
            The class (an affect, e.g. ``"happy"``); a class the model does not list gets
            weights 0.3 and offset 0.1.
        """
        spec = self.classes.get(cls, {"weights": {r: 0.3 for r in "HTAL"}, "offset": 0.1})
        return spec["weights"], float(spec["offset"])

    def intensity(self, cls: str, condition: str, weights=None, departures=None) -> float:
        """The perceived intensity, 0 (neutral) to 1 (full), of class ``cls`` shown with the
        regions of ``condition`` substituted: the regions' weights summed, capped at
        :attr:`ceiling`, less the offset for a combination.

        Parameters
        ----------
        cls : str
            The class (an affect, e.g. ``"happy"``); a class the model does not list gets
            weights 0.3 and offset 0.1.
        condition : str
            ``"neutral"``, ``"full"`` or region letters (``"AL"``).
        weights : dict, optional
            One participant's weights (region letter -> weight) instead of the class's.
        departures : dict, optional
            ``(class, combination) -> departure`` of one study (:meth:`departures`), added to a
            combination's intensity.
        """
        w, offset = self.class_model(cls)
        w = weights or w
        if condition == "neutral":
            return 0.0
        if condition == "full":
            return 1.0
        total = min(sum(w[r] for r in condition), self.ceiling)
        if len(condition) < 2:
            return total
        return total - offset + (departures or {}).get((cls, condition), 0.0)

    @fill_doc
    def departures(self, classes, combinations, rng) -> dict:
        """One study's departures of each multi-region combination from the model:
        ``(class, combination) -> N(0, combination_sd)`` (empty when the SD is 0).

        Parameters
        ----------
        classes : iterable of str
            The study's classes.
        combinations : iterable of str
            Its region combinations; only multi-region ones depart.
        %(rng)s
        """
        if self.combination_sd <= 0:
            return {}
        return {(c, k): float(self.combination_sd * rng.standard_normal())
                for c in classes for k in combinations if len(k) > 1}


def _participant_weights(model, classes, rng):
    return {c: {r: max(0.0, v + model.participant_sd * rng.standard_normal())
                for r, v in model.class_model(c)[0].items()} for c in classes}


def _observer(model: ObserverModel, study, pid: str, session: int, rng, trials):
    """One participant's answer to each stimulus trial (the combinations' departures come
    from the study's seed, so every participant shares them); questionnaire items (a
    post-session block) are left to :mod:`studies.simulation`."""
    weights = _participant_weights(model, study.classes, rng)
    conditions = sorted({t.stimulus.condition for t in trials if isinstance(t, StimulusTrial) and t.stimulus.condition})
    departures = model.departures(study.classes, conditions, np.random.default_rng([study.seed, 55]))
    fail = rng.random() < model.p_fail_validation
    failed = False

    def answer(trial):
        nonlocal failed
        if not isinstance(trial, StimulusTrial):
            return None
        block, stim = study.block(trial.block), trial.stimulus
        if block.type == "choice":
            choice = stim.cls
            if fail and not failed:
                choice, failed = next(c for c in block.choices if c != stim.cls), True
            return shared.choice_key(block, choice)
        lo, hi = block.scale.min, block.scale.max
        level = model.intensity(stim.cls, stim.condition, weights[stim.cls], departures)
        return shared.rating_key(block, lo + (hi - lo) * level + model.noise * rng.standard_normal())

    return answer


#: trial index -> answer key, for every stimulus trial of a session
observer_answers = shared.trial_answers(_observer)


@fill_doc
def autopilot_plan(model: ObserverModel, study_path, pid: str, session: int = 1, *, seed: int = 0,
                   age: int = 30, gender: str = "female") -> dict:
    """An autopilot plan that answers the real session as the observer would.

    Parameters
    ----------
    model : ObserverModel
        The simulated observer.
    %(study_path_autopilot)s
    age : int, default 30
        Years, typed into the participant fields.
    gender : str, default "female"
        Chosen in the participant fields.
    """
    return shared.autopilot_plan(observer_answers, model, study_path, pid, session, seed=seed, age=age,
                                 gender=gender)


@fill_doc
def simulate_sessions(study_path, n_participants: int, data_dir, *, model=ObserverModel(), seed: int = 0,
                      progress: bool = False) -> list[str]:
    """Write ``n_participants`` simulated sessions (files in the runner's format) to
    ``data_dir``; returns their ids. The dataset says it is SYNTHETIC.

    Parameters
    ----------
    %(study_path_simulate)s
    model : ObserverModel, default ObserverModel()
        The simulated observer.
    %(seed_progress_simulate)s
    """
    return shared.simulate_sessions(study_path, n_participants, data_dir, answers=observer_answers, model=model,
                                    seed=seed, progress=progress)


@fill_doc
def simulate_ratings(model: ObserverModel, classes, combinations, n_participants: int, rng, *,
                     scale=(1, 7)):
    """The same observer, straight to a tidy ratings table (no files): one row per
    participant, class and condition (neutral, full and every combination), as
    :func:`analysis.additivity.model.from_sessions` returns. For fast planning and recovery
    studies.

    Parameters
    ----------
    model : ObserverModel
        The simulated observer.
    classes : sequence of str
        The classes rated.
    combinations : sequence of str
        The region combinations (besides neutral and full).
    n_participants : int
        How many participants (ids ``S0000``, ``S0001``, ...).
    %(rng)s
    scale : (int, int), default (1, 7)
        The rating scale's lowest and highest values.
    """
    import pandas as pd

    lo, hi = scale
    rows = []
    departures = model.departures(classes, combinations, rng)
    for k in range(n_participants):
        pid = f"S{k:04d}"
        weights = _participant_weights(model, classes, rng)
        for cls in classes:
            for cond in ("neutral", "full", *combinations):
                level = model.intensity(cls, cond, weights[cls], departures)
                rating = int(np.clip(np.round(lo + (hi - lo) * level + model.noise * rng.standard_normal()), lo, hi))
                rows.append({"participant_id": pid, "class": cls, "condition": cond, "rating": rating})
    return pd.DataFrame(rows)
