"""Simulated respondents to questionnaires, for tests and planning.

A respondent answers a choice item with the model's probabilities for it (e.g. half say
they have animation experience, which sets their group), and rates an item at its mean
(``item_means``; the scale's midpoint when not listed) plus the shift of their group
(``group_shifts``), their own offset (``person_sd``, the same on every item) and noise
(``noise``), rounded and clipped to the scale. Other items get a plausible answer
(:func:`studies.session.items.typical_answer`); free-text comments are left empty
or, with ``p_comment``, a short generic comment that says it is simulated. The
defaults follow the shapes of Etemad (2014), Figs. 9.2 and 9.6 (not their values, which
the thesis does not tabulate).

:func:`simulate_sessions` writes session files in exactly the runner's format without
a window, :func:`autopilot_plan` answers the real PsychoPy session the same way (both
through :mod:`studies.simulation`).
"""
from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import Field

from motion_core.infrastructure.schema import Bool, ConfigModel, Float, Label, Str, load_config

from .. import simulation as shared
from ..session.items import ChoiceItem, FreeTextItem, ItemState, RatingItem, typical_answer
from ..session.trials import ItemTrial
from motion_core.infrastructure.docs import fill_doc

#: mean importance (1-10) of the 18 elements of Table 9.1, e01..e18, and the case ratings
PV_MEANS = {"e01": 6.4, "e02": 7.0, "e03": 7.6, "e04": 8.2, "e05": 7.0, "e06": 6.8, "e07": 7.4, "e08": 7.6,
            "e09": 7.9, "e10": 8.3, "e11": 7.8, "e12": 8.4, "e13": 5.2, "e14": 7.9, "e15": 6.9, "e16": 6.6,
            "e17": 6.3, "e18": 6.4, "usefulness": 8.3,
            "case1": 8.3, "case2": 4.0, "case3": 4.6, "face1": 7.6, "face2": 4.3, "face3": 4.2}
#: naive raters: internal consistency of bodily actions most important, of facial actions less so
PV_SHIFTS = {"naive": {"e09": 0.8, "e10": -1.2, "e04": -0.3, "e13": -0.4}}
#: simulated comments say they are simulated and nothing about any scene (a study's media are unknown here);
#: accented letters keep the typed-text paths honest
COMMENTS = ("(simulated comment)", "(simulated comment: no further remarks)", "(kommentar simuliert: gut)",
            "(commentaire simulé)")


class RespondentModel(ConfigModel):
    """How simulated respondents answer (see the module docstring); a YAML file with
    these keys is read by ``affectlab questionnaire simulate --model``."""

    item_means: dict[Str, Float] = dict(PV_MEANS)
    """Item id -> mean rating in scale units (items not listed: the scale's midpoint)."""
    group_shifts: dict[Label, dict[Str, Float]] = {k: dict(v) for k, v in PV_SHIFTS.items()}
    """Group -> {item id: shift added to the mean for that group's members}."""
    choice_probabilities: dict[Str, dict[Str, Annotated[float, Field(strict=True, ge=0)]]] = {
        "animation": {"yes": 0.5, "no": 0.5}}
    """Choice item id -> {answer: probability} (normalised); other choices are random."""
    balanced: Bool = True
    """The listed choices' answers go round in turn over the participants (P001 the first,
    P002 the second, ...), so the groups they set have equal sizes, as the thesis recruited
    half experienced and half naive raters (9.4); the probabilities are used when false."""
    noise: Annotated[float, Field(strict=True, ge=0, le=20)] = 1.5
    """SD of one rating about the respondent's mean, scale units."""
    person_sd: Annotated[float, Field(strict=True, ge=0, le=20)] = 0.6
    """SD of a respondent's own offset, shared by all their ratings."""
    p_comment: Annotated[float, Field(strict=True, ge=0, le=1)] = 0.3
    """Probability of a free-text comment (else it stays empty)."""

    def mean(self, item, group) -> float:
        """The mean rating of ``item`` for a member of ``group``, in scale units.

        Parameters
        ----------
        item : studies.session.items.RatingItem
            A rating item (its ``id`` and ``scale``); one not in :attr:`item_means` has the
            scale's middle.
        group : str or None
            The respondent's group (set by a background item), shifting the mean by
            :attr:`group_shifts`.
        """
        base = self.item_means.get(item.id, (item.scale.min + item.scale.max) / 2)
        return base + self.group_shifts.get(group or "", {}).get(item.id, 0.0)


def load_respondents(path) -> RespondentModel:
    """Read a respondent model YAML (keys of :class:`RespondentModel`).

    Parameters
    ----------
    path : str or Path
        The respondent model YAML (see ``affectlab schema questionnaire-respondents``).
    """
    return load_config(RespondentModel, path, "respondent model")


def _answer(model: RespondentModel, item, state: ItemState, person: float, rng, turn: int):
    if isinstance(item, RatingItem):
        value = model.mean(item, state.group) + person + model.noise * rng.standard_normal()
        return int(np.clip(np.round(value), item.scale.min, item.scale.max))
    if isinstance(item, ChoiceItem) and item.id in model.choice_probabilities:
        p = {a: w for a, w in model.choice_probabilities[item.id].items() if a in item.choices}
        answers = list(p)
        if p and model.balanced:
            return answers[turn % len(answers)]
        if p and sum(p.values()) > 0:
            return str(answers[rng.choice(len(answers), p=np.array(list(p.values())) / sum(p.values()))])
    if isinstance(item, FreeTextItem):
        return str(rng.choice(COMMENTS))[:item.max_length] if rng.random() < model.p_comment else ""
    return typical_answer(item, rng)


def _respondent(model: RespondentModel, study, pid: str, session: int, rng, trials):
    """One respondent's answer to every questionnaire item they are asked (those whose
    ``ask_if`` their earlier answers meet); stimulus trials are left out."""
    state, person = ItemState(), model.person_sd * rng.standard_normal()
    turn = int("".join(ch for ch in pid if ch.isdigit()) or 1) - 1

    def answer(trial):
        if not isinstance(trial, ItemTrial) or not state.asked(trial.item):
            return None
        value = _answer(model, trial.item, state, person, rng, turn)
        state.record(trial.item, trial.item.response(value))
        return value

    return answer


#: trial index -> answer, for every questionnaire item the respondent is asked
respondent_answers = shared.trial_answers(_respondent)


@fill_doc
def simulate_sessions(study_path, n_participants: int, data_dir, *, model: RespondentModel = RespondentModel(),
                      seed: int = 0, progress: bool = False) -> list[str]:
    """Write ``n_participants`` simulated sessions (the runner's file format) into
    ``data_dir``; returns their ids. The dataset says it is SYNTHETIC.

    Parameters
    ----------
    %(study_path_simulate)s
    model : RespondentModel, default RespondentModel()
        The simulated respondent.
    %(seed_progress_simulate)s
    """
    return shared.simulate_sessions(study_path, n_participants, data_dir, answers=respondent_answers, model=model,
                                    seed=seed, progress=progress)


@fill_doc
def autopilot_plan(model: RespondentModel, study_path, pid: str, session: int = 1, *, seed: int = 0) -> dict:
    """An autopilot plan that answers the real session as the respondent would.

    Parameters
    ----------
    model : RespondentModel
        The simulated respondent.
    %(study_path_autopilot)s
    """
    return shared.autopilot_plan(respondent_answers, model, study_path, pid, session, seed=seed)
