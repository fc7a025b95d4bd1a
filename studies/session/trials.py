"""The trials of a session: what :meth:`studies.config.Study.trials` gives the runner, the
simulated participants and the autopilot, in the session's order.

A trial either shows a stimulus and asks the block's question about it
(:class:`StimulusTrial`) or asks one questionnaire item (:class:`ItemTrial`); which it is
is its type, so a reader asks ``isinstance(trial, ItemTrial)`` rather than looking for a
key. Trials are made fresh from the study definition for every session and never written
to a file as such: the session file holds one row per answer
(:mod:`studies.datafiles`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Union

from .items import Item

__all__ = ["ItemTrial", "StimulusTrial", "Trial", "item_trials"]


@dataclass(frozen=True)
class StimulusTrial:
    """One stimulus shown and the block's question asked about it.

    Parameters
    ----------
    trial_index : int
        Its place in the session (0, 1, ...), the key of its answer.
    block : str
        The block's name.
    block_index : int
        The block's place in the study.
    stimulus : studies.config.Stimulus
        The stimulus shown.
    practice : bool
        A practice trial (before the block's own), flagged ``practice`` in the data.
    repeat_of : int or None
        The ``trial_index`` of the timed-out trial this one repeats at the end of its block
        (:func:`studies.session.design.with_repeats`); None for a planned trial.
    """

    trial_index: int
    block: str
    block_index: int
    stimulus: object   # a studies.config.Stimulus (the configuration imports this module, not the reverse)
    practice: bool = False
    repeat_of: int | None = None


@dataclass(frozen=True)
class ItemTrial:
    """One questionnaire item asked (no stimulus of the study's; the item may show its
    own media).

    Parameters
    ----------
    trial_index : int
        Its place in the session (0, 1, ...), the key of its answer.
    block : str
        The questionnaire block's name.
    block_index : int
        The block's place in the study.
    item : studies.session.items.Item
        The item asked.
    """

    trial_index: int
    block: str
    block_index: int
    item: Item
    practice = False   # items are never practice (a class attribute: not a field to set)


Trial = Union[StimulusTrial, ItemTrial]


def item_trials(trials) -> list:
    """The item trials of ``trials``, in their order.

    Parameters
    ----------
    trials : iterable
        A session's trials (:class:`StimulusTrial` and :class:`ItemTrial`).
    """
    return [t for t in trials if isinstance(t, ItemTrial)]
