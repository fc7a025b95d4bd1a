"""Simulated participants for the perception study of translated walks (Table 8.2).

Every trial offers a style, its opposite and neutral. The observer answers

* a **translated** walk of theme ``t``: ``t`` with probability ``rates[t][0]``,
  neutral with ``rates[t][1]``, the opposite otherwise;
* a **recorded** walk of a style: the style with ``p_original``, otherwise neutral or
  the opposite with equal probability;
* a **neutral** walk: neutral with ``p_neutral``, otherwise one of the two styles with
  equal probability.

The default ``rates`` are the thesis's Table 8.2 (Etemad 2014, 8.6): happy 0.7 named
happy, 0.2 neutral, 0.1 sad; sad 0.8 / 0.2 / 0.0; young 0.9 / 0.1 / 0.0; old 1.0 / 0.0 /
0.0; energetic 0.7 / 0.2 / 0.1; tired 0.9 / 0.1 / 0.0. Themes not listed get
``default_rate``. The same answers drive the real PsychoPy session through
:func:`autopilot_plan`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from motion_core.errors import ParameterError

from .. import simulation as shared
from ..session.trials import StimulusTrial
from motion_core.infrastructure.docs import fill_doc

#: Etemad 2014, Table 8.2: theme -> (proportion naming the theme, proportion naming neutral)
TABLE_8_2_RATES = {"happy": (0.7, 0.2), "sad": (0.8, 0.2), "young": (0.9, 0.1), "old": (1.0, 0.0),
                   "energetic": (0.7, 0.2), "tired": (0.9, 0.1)}


@dataclass(frozen=True, kw_only=True)
class TranslationObserver:
    """How simulated participants answer (see the module docstring); every
    probability is checked to lie in 0..1 and each theme's two to sum to at most 1."""

    rates: dict = field(default_factory=lambda: dict(TABLE_8_2_RATES))
    default_rate: tuple = (0.8, 0.15)
    p_original: float = 0.9
    p_neutral: float = 0.8

    def __post_init__(self):
        for theme, (named, neutral) in {**self.rates, "(default_rate)": self.default_rate}.items():
            if not (0 <= named <= 1 and 0 <= neutral <= 1 and named + neutral <= 1 + 1e-12):
                raise ParameterError(f"rates[{theme!r}]: the proportions naming the theme and neutral must lie in "
                                     f"0..1 and sum to at most 1; got {named}, {neutral}")
        for name in ("p_original", "p_neutral"):
            if not 0 <= getattr(self, name) <= 1:
                raise ParameterError(f"{name} must lie in 0..1; got {getattr(self, name)}")

    def probabilities(self, shown: str, condition: str, choices) -> dict:
        """Choice -> probability for a walk of class ``shown`` in ``condition``
        (translated, original or neutral) among ``choices`` (a style, its opposite and
        neutral).

        Parameters
        ----------
        shown : str
            The class of the walk shown (a style, or ``"neutral"``).
        condition : str
            ``"translated"``, ``"original"`` or ``"neutral"``.
        choices : sequence of str
            The choices offered.
        """
        others = [c for c in choices if c not in (shown, "neutral")]
        if shown == "neutral":
            miss = (1 - self.p_neutral) / max(len(choices) - 1, 1)
            return {c: self.p_neutral if c == "neutral" else miss for c in choices}
        if condition == "translated":
            named, neutral = self.rates.get(shown, self.default_rate)
        else:
            named = self.p_original
            neutral = (1 - named) / 2 if others else 1 - named
        rest = max(1 - named - neutral, 0.0) / len(others) if others else 0.0
        return {c: named if c == shown else neutral if c == "neutral" else rest for c in choices}


def _translation_observer(model: TranslationObserver, study, pid: str, session: int, rng, trials):
    """One participant's choice in each stimulus trial, drawn from
    :meth:`TranslationObserver.probabilities`."""
    def answer(trial):
        if not isinstance(trial, StimulusTrial):
            return None
        block, stim = study.block(trial.block), trial.stimulus
        p = model.probabilities(stim.cls, stim.condition, block.choices)
        weights = [p[c] for c in block.choices]
        return str(int(rng.choice(len(block.choices), p=[w / sum(weights) for w in weights])) + 1)

    return answer


#: trial index -> the key of the observer's choice, for every stimulus trial of a session
translation_answers = shared.trial_answers(_translation_observer)


@fill_doc
def simulate_translation_sessions(study_path, n_participants: int, data_dir, *,
                                  model: TranslationObserver = TranslationObserver(), seed: int = 0,
                                  progress: bool = False) -> list[str]:
    """Simulated sessions of a built Table 8.2 study, in the runner's file format (SYNTHETIC).

    Parameters
    ----------
    %(study_path_simulate)s
    model : TranslationObserver, default TranslationObserver()
        The simulated observer (Table 8.2's rates by default).
    %(seed_progress_simulate)s
    """
    return shared.simulate_sessions(study_path, n_participants, data_dir, answers=translation_answers, model=model,
                                    seed=seed, progress=progress)


@fill_doc
def autopilot_plan(model: TranslationObserver, study_path, pid: str, session: int = 1, *, seed: int = 0) -> dict:
    """An autopilot plan that answers the real session as the observer would.

    Parameters
    ----------
    model : TranslationObserver
        The simulated observer.
    %(study_path_autopilot)s
    """
    return shared.autopilot_plan(translation_answers, model, study_path, pid, session, seed=seed)
