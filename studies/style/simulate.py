"""Simulated participants for the style studies (tests and planning).

* Choice trials (validation, recognition): the true class with probability
  ``p_correct`` (``p_correct_neutral`` for neutral walks), otherwise a uniformly chosen
  other class.
* Synthesis ratings: the perceived intensity is additive in weight and number of
  features, with no interaction (the thesis's finding, Table 7.5):
  ``base + slope_w * w + slope_k * k / k_max + person + noise``, on 0..1, mapped to the
  scale and rounded; ``themes`` may give a theme its own ``slope_w`` and ``slope_k``.
* Inversion ratings on -7..+7: ``-inversion[theme]`` of the scale's half range plus noise
  (the theme's opposite is seen, more strongly for some themes, Fig. 7.14).

The same answers drive the real PsychoPy session through :func:`autopilot_plan`.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from motion_core.errors import ParameterError

from .. import simulation as shared
from ..session.trials import StimulusTrial
from motion_core.infrastructure.docs import fill_doc

_CONDITION = re.compile(r"^k(\d+)_w(-?[0-9.]+)$")


def parse_condition(condition: str) -> tuple[int, float]:
    """``"k4_w0.7"`` -> (4, 0.7).

    Parameters
    ----------
    condition : str
        A synthesis condition, ``k<N>_w<weight>``.

    Examples
    --------
    >>> parse_condition("k10_w-0.7")
    (10, -0.7)
    """
    m = _CONDITION.match(condition)
    if not m:
        raise ParameterError(f"not a synthesis condition (k<N>_w<weight>): {condition!r}")
    return int(m.group(1)), float(m.group(2))


@dataclass(frozen=True, kw_only=True)
class StyleObserver:
    p_correct: float = 0.8
    p_correct_neutral: float = 0.7
    base: float = 0.1
    slope_w: float = 0.35
    slope_k: float = 0.3
    person_sd: float = 0.05
    noise: float = 0.6                   # rating-scale units
    inversion: dict = field(default_factory=lambda: {"happy": 0.5, "sad": 0.4, "energetic": 0.25,
                                                     "tired": 0.25, "feminine": 0.45, "masculine": 0.55})
    themes: dict = field(default_factory=dict)   # theme -> {"slope_w": ..., "slope_k": ...} overrides

    def level(self, k: int, w: float, k_max: int, person: float = 0.0, theme: str | None = None) -> float:
        """The perceived level of a stimulus with the top ``k`` features at weight ``w``:
        ``base + slope_w * w + slope_k * k / k_max + person`` (slopes per theme where
        :attr:`themes` says), 0..1 before noise.

        Parameters
        ----------
        k : int
            Features used.
        w : float
            Their weight.
        k_max : int
            The largest ``k`` of the study.
        person : float, default 0.0
            The participant's own offset.
        theme : str, optional
            The theme, for its own slopes.
        """
        own = self.themes.get(theme, {})
        return (self.base + own.get("slope_w", self.slope_w) * w + own.get("slope_k", self.slope_k) * k / k_max
                + person)

    @fill_doc
    def inversion_rating(self, theme: str, lo: int, hi: int, rng) -> int:
        """A rating on the bipolar inversion scale (0 neutral): the theme's opposite, seen
        with the strength ``inversion[theme]`` of the half range, plus noise.

        Parameters
        ----------
        theme : str
            The theme inverted (``w < 0``).
        lo, hi : int
            The bipolar scale's ends (e.g. -7 and 7).
        %(rng)s
        """
        value = -self.inversion.get(theme, 0.4) * max(abs(lo), hi) + self.noise * rng.standard_normal()
        return int(np.clip(np.round(value), lo, hi))


def _style_observer(model: StyleObserver, study, pid: str, session: int, rng, trials):
    """One participant's answer to each stimulus trial (see the module docstring)."""
    person = model.person_sd * rng.standard_normal()
    ks = [parse_condition(s.condition)[0] for b in study.blocks for s in b.stimuli if _CONDITION.match(s.condition)]
    k_max = max(ks) if ks else 1

    def answer(trial):
        if not isinstance(trial, StimulusTrial):
            return None
        block, stim = study.block(trial.block), trial.stimulus
        if block.type == "choice":
            p = model.p_correct_neutral if stim.cls == "neutral" else model.p_correct
            choice = stim.cls
            if rng.random() >= p:
                choice = str(rng.choice([c for c in block.choices if c != stim.cls]))
            return shared.choice_key(block, choice)
        lo, hi = block.scale.min, block.scale.max
        k, w = parse_condition(stim.condition)
        if w < 0:   # the bipolar inversion scale: 0 is neutral
            return str(model.inversion_rating(stim.cls, lo, hi, rng))
        level = np.clip(model.level(k, w, k_max, person, stim.cls), 0.0, 1.0)
        return shared.rating_key(block, lo + (hi - lo) * level + model.noise * rng.standard_normal())

    return answer


#: trial index -> answer key, for every stimulus trial of a session
style_answers = shared.trial_answers(_style_observer)


@fill_doc
def simulate_style_sessions(study_path, n_participants: int, data_dir, *, model: StyleObserver = StyleObserver(),
                            seed: int = 0, progress: bool = False) -> list[str]:
    """Simulated sessions of a built style study, in the runner's file format (SYNTHETIC).

    Parameters
    ----------
    %(study_path_simulate)s
    model : StyleObserver, default StyleObserver()
        The simulated observer.
    %(seed_progress_simulate)s
    """
    return shared.simulate_sessions(study_path, n_participants, data_dir, answers=style_answers, model=model,
                                    seed=seed, progress=progress)


@fill_doc
def autopilot_plan(model: StyleObserver, study_path, pid: str, session: int = 1, *, seed: int = 0) -> dict:
    """An autopilot plan that answers the real session as the observer would.

    Parameters
    ----------
    model : StyleObserver
        The simulated observer.
    %(study_path_autopilot)s
    """
    return shared.autopilot_plan(style_answers, model, study_path, pid, session, seed=seed)


@fill_doc
def simulate_style_ratings(model: StyleObserver, themes, ks, ws, n_participants: int, rng, *, scale=(1, 7),
                           interaction: float = 0.0):
    """The same observer straight to a tidy ratings table (``participant_id, theme, k, w,
    rating``, as :func:`analysis.style.tables.synthesis_ratings` returns), one rating per cell.
    ``interaction`` adds ``interaction * (w - mean w) * (k - mean k) / k_max`` to the level,
    to check that the ANOVA finds an interaction when there is one.

    Parameters
    ----------
    model : StyleObserver
        The simulated observer.
    themes : sequence of str
        The themes.
    ks : sequence of int
        The numbers of features.
    ws : sequence of float
        The weights.
    n_participants : int
        How many participants (ids ``S000``, ...).
    %(rng)s
    scale : (int, int), default (1, 7)
        The rating scale's lowest and highest values.
    interaction : float, default 0.0
        Strength of a w x k interaction added to the level.
    """
    import pandas as pd

    lo, hi = scale
    k_max, w_bar, k_bar = max(ks), float(np.mean(ws)), float(np.mean(ks))
    rows = []
    for p in range(n_participants):
        person = model.person_sd * rng.standard_normal()
        for theme in themes:
            for k in ks:
                for w in ws:
                    level = (model.level(k, w, k_max, person, theme)
                             + interaction * (w - w_bar) * (k - k_bar) / k_max)
                    value = lo + (hi - lo) * np.clip(level, 0, 1) + model.noise * rng.standard_normal()
                    rows.append({"participant_id": f"S{p:03d}", "theme": theme, "k": k, "w": w,
                                 "rating": int(np.clip(np.round(value), lo, hi))})
    return pd.DataFrame(rows)


@fill_doc
def simulate_inversion_ratings(model: StyleObserver, themes, n_participants: int, rng, *, scale=(-7, 7)):
    """Inversion ratings (Etemad 2014, 7.6.5) straight to a table in the session format
    the analysis reads: ``participant_id, block ("inversion"), class, response``, one
    rating per participant and theme.

    Parameters
    ----------
    model : StyleObserver
        The simulated observer.
    themes : sequence of str
        The themes inverted.
    n_participants : int
        How many participants (ids ``S000``, ...).
    %(rng)s
    scale : (int, int), default (-7, 7)
        The bipolar scale's ends.
    """
    import pandas as pd

    lo, hi = scale
    return pd.DataFrame([{"participant_id": f"S{p:03d}", "block": "inversion", "class": theme,
                          "response": model.inversion_rating(theme, lo, hi, rng)}
                         for p in range(n_participants) for theme in themes])
