"""Counterbalancing across participants: the block order and the stimulus-to-condition
assignment each participant gets, taken from the number in their id (``P001`` is 1).

A study's ``counterbalance`` key::

    counterbalance:
      scheme: williams          # williams | latin | permutation
      blocks: [happy, sad, tired]   # blocks whose order is counterbalanced (at the places they hold)
      lists: [perception]       # blocks whose stimuli are assigned to conditions by list
      rotate: condition         # the stimulus key the lists rotate: condition | class

Block order. The blocks named in ``blocks`` swap among the places they hold in the
study's ``blocks`` (the others, e.g. a first validation block or a closing questionnaire,
stay put). ``latin`` gives n orders (a cyclic Latin square: every block once in every
place), ``williams`` a balanced Latin square (Williams 1949: every block also follows
every other equally often, which balances first-order carry-over; n orders for an even
number of blocks, 2n for an odd one), ``permutation`` every one of the n! orders (at most
6 blocks).

Stimulus-to-condition assignment. In a ``lists`` block, stimuli that show the same
walk (the same actor, recording or neutral target) in different conditions share an
``item``; a participant sees each item in one condition only, the one their list gives,
so no one rates the same walk twice and, over the lists, every item is seen in every
condition. The conditions are the values of ``rotate`` among the block's item stimuli:
``condition`` (e.g. the regions substituted, HT or HTA) or ``class`` (e.g. the style a
neutral target was translated to). Items are dealt in their order into as many groups as
there are conditions (item i into group i mod n); list k gives group g the condition in
row k, place g of the square, so every participant sees every condition equally often:
n lists (the cyclic Latin square's rows, for ``latin`` and ``williams`` alike, since
carry-over is about order) or n! with ``permutation``. Stimuli without an ``item`` (fillers, the neutral walk) are shown to everyone.

A participant's place in the design is ``(number - 1) mod (orders x lists)``: block
orders change fastest, then lists. A study with a multiple of ``orders x lists``
participants (numbers 1 to N, none missing) is balanced; :func:`assign` is what the
runner, the simulated participants and the report all use.
"""
from __future__ import annotations

import itertools
import math
import re
from dataclasses import dataclass, field
from typing import Literal

from motion_core.errors import ParameterError
from motion_core.infrastructure.schema import ConfigModel, Label

__all__ = ["Assignment", "Counterbalance", "assign", "check_counterbalance", "header_entry", "latin_square",
           "list_cell", "participant_number", "permutation_rows", "square", "williams_square"]

MAX_PERMUTED = 6
"""The most blocks or conditions ``permutation`` takes (6! = 720 orders)."""


def latin_square(n: int) -> list[tuple]:
    """The cyclic Latin square of ``n`` symbols: row r is ``r, r+1, ..., r+n-1`` (mod n).

    Parameters
    ----------
    n : int
        How many symbols (blocks or conditions), at least 1.

    >>> latin_square(3)
    [(0, 1, 2), (1, 2, 0), (2, 0, 1)]
    """
    return [tuple((r + c) % n for c in range(n)) for r in range(n)]


def williams_square(n: int) -> list[tuple]:
    """A balanced Latin square (Williams 1949): each symbol once per row and equally often
    per column, and each symbol immediately followed by each other one equally often
    (once for even ``n``, whose square has n rows; twice for odd ``n``, where the rows'
    reverses are added, 2n rows).

    Parameters
    ----------
    n : int
        How many symbols (blocks or conditions), at least 1.

    >>> williams_square(4)
    [(0, 1, 3, 2), (1, 2, 0, 3), (2, 3, 1, 0), (3, 0, 2, 1)]
    """
    first = [0]
    for j in range(1, n):   # 0, 1, n-1, 2, n-2, ...
        first.append((j + 1) // 2 if j % 2 else n - j // 2)
    rows = [tuple((s + r) % n for s in first) for r in range(n)]
    return rows + [row[::-1] for row in rows] if n % 2 and n > 1 else rows


def permutation_rows(n: int) -> list[tuple]:
    """Every order of ``n`` symbols, in lexicographic order (n! rows).

    Parameters
    ----------
    n : int
        How many symbols, 1 to :data:`MAX_PERMUTED`.
    """
    return list(itertools.permutations(range(n)))


def square(scheme: str, n: int) -> list[tuple]:
    """The rows of ``scheme``'s design for ``n`` symbols.

    Parameters
    ----------
    scheme : str
        ``"latin"``, ``"williams"`` or ``"permutation"``.
    n : int
        How many symbols.
    """
    return {"latin": latin_square, "williams": williams_square, "permutation": permutation_rows}[scheme](n)


class Counterbalance(ConfigModel):
    """Counterbalancing across participants, from the number that ends the participant's
    id (P001 is 1, P002 is 2, ...). ``blocks``: these blocks swap among the places they
    hold (the others stay), in the orders of the ``scheme``: ``williams`` (a balanced
    Latin square: every block in every place and after every other block equally often,
    n orders for an even number of blocks, 2n for an odd one), ``latin`` (cyclic, n
    orders) or ``permutation`` (all n!, at most 6 blocks). ``lists``: in these stimulus
    blocks the stimuli that show the same walk in different conditions share an ``item``
    (a stimulus key), and each participant sees each item in one condition only, the
    conditions being the values of ``rotate`` (``condition`` or ``class``) among the
    item stimuli; items are dealt into as many groups as there are conditions, and list k
    shows group g in the condition of row k, place g of the Latin square (n lists; all n!
    with ``permutation``), so every participant sees every condition equally often and,
    over the lists, every item in every condition. Every item needs one stimulus per
    condition and the number of items must be a multiple of the conditions; stimuli
    without an item are shown to everyone. Participant N has block order ((N - 1) mod
    orders) + 1 and list ((N - 1) // orders mod lists) + 1: a sample of a multiple of
    orders x lists participants, numbered without gaps, is balanced. Each session header
    records it (SessionInfo.counterbalance: scheme, list, lists, block_order, order,
    orders, the items' conditions) and every row its ``counterbalance_list``; reports
    count the participants per block order and list."""

    scheme: Literal["williams", "latin", "permutation"] = "williams"
    """williams: balanced Latin square (first-order carry-over); latin: cyclic Latin square; permutation:
    every order (at most 6 blocks or conditions)."""
    blocks: list[Label] = []
    """Blocks whose order is counterbalanced; they swap among the places they hold (none: the order as written)."""
    lists: list[Label] = []
    """Stimulus blocks whose items are assigned to conditions by list (each participant sees each item once)."""
    rotate: Literal["condition", "class"] = "condition"
    """The stimulus key whose values are the conditions the lists rotate over the items."""


def participant_number(pid: str) -> int:
    """The number a counterbalanced study takes from a participant id (its last digits:
    ``P001`` is 1, ``lab2P17`` is 17).

    Parameters
    ----------
    pid : str
        The participant id.

    Raises
    ------
    ParameterError
        If the id does not end in a number of at least 1.
    """
    match = re.search(r"(\d+)$", pid)
    if not match or int(match.group(1)) < 1:
        raise ParameterError(f"participant id {pid!r} does not end in a number of at least 1 (P001 is 1): a "
                             f"counterbalanced study takes the block order and list from it")
    return int(match.group(1))


def _value(stimulus, rotate: str) -> str:
    return stimulus.cls if rotate == "class" else stimulus.condition


def _items(block, rotate: str):
    """The block's items and conditions in their order of appearance, and each (item,
    condition)'s stimuli."""
    items, conditions, cells = [], [], {}
    for s in block.stimuli:
        if not s.item:
            continue
        value = _value(s, rotate)
        items += [s.item] if s.item not in items else []
        conditions += [value] if value not in conditions else []
        cells.setdefault((s.item, value), []).append(s)
    return items, conditions, cells


def check_counterbalance(study) -> None:
    """Check a study's ``counterbalance`` key against its blocks and participants (a
    study without one passes).

    Parameters
    ----------
    study : studies.config.Study
        The study, its other keys already valid.

    Raises
    ------
    ValueError
        Naming the key (``counterbalance.lists[0]: ...``), what is allowed and what was
        given; pydantic adds the file and line.
    """
    cb = study.counterbalance
    if cb is None:
        return
    if not cb.blocks and not cb.lists:
        raise ValueError("counterbalance: give blocks (whose order to counterbalance) or lists (blocks whose "
                         "stimuli to assign to conditions), or leave the key out")
    names = [b.name for b in study.blocks]
    for key, values in (("blocks", cb.blocks), ("lists", cb.lists)):
        for k, name in enumerate(values):
            if name not in names:
                raise ValueError(f"counterbalance.{key}[{k}]: no block named {name!r}; blocks are: {', '.join(names)}")
            if name in values[:k]:
                raise ValueError(f"counterbalance.{key}[{k}]: block {name!r} is named twice")
    if len(cb.blocks) == 1:
        raise ValueError(f"counterbalance.blocks: needs at least 2 blocks to order; got only {cb.blocks[0]!r}")
    if cb.scheme == "permutation" and len(cb.blocks) > MAX_PERMUTED:
        raise ValueError(f"counterbalance.blocks: permutation orders at most {MAX_PERMUTED} blocks "
                         f"({math.factorial(len(cb.blocks))} orders for {len(cb.blocks)}); use latin or williams")
    counts = {}
    for k, name in enumerate(cb.lists):
        counts[name] = _check_list_block(study.block(name), cb, f"counterbalance.lists[{k}]")
    if len(set(counts.values())) > 1:
        raise ValueError(f"counterbalance.lists: every list block needs the same number of conditions; got "
                         f"{', '.join(f'{n} in {b}' for b, n in counts.items())}")
    for k, pid in enumerate(study.participants):
        try:
            participant_number(pid)
        except ParameterError:
            raise ValueError(f"participants[{k}]: {pid!r} does not end in a number of at least 1; a counterbalanced "
                             f"study takes the block order and list from it (P001 is 1)") from None


def _check_list_block(block, cb, where: str) -> int:
    """The number of conditions of a ``lists`` block, after checking its items."""
    if block.type == "questionnaire":
        raise ValueError(f"{where}: {block.name!r} is a questionnaire block; lists assign stimuli to conditions")
    items, conditions, cells = _items(block, cb.rotate)
    if not items:
        raise ValueError(f"{where}: no stimulus of block {block.name!r} has an item; give the stimuli that show "
                         f"the same walk in different conditions the same 'item'")
    if len(conditions) < 2:
        raise ValueError(f"{where}: the items of block {block.name!r} have one {cb.rotate} only "
                         f"({conditions[0]!r}); lists rotate two or more")
    if cb.scheme == "permutation" and len(conditions) > MAX_PERMUTED:
        raise ValueError(f"{where}: permutation assigns at most {MAX_PERMUTED} conditions; block {block.name!r} "
                         f"has {len(conditions)}; use latin or williams")
    for item in items:
        for value in conditions:
            got = len(cells.get((item, value), ()))
            if got != 1:
                raise ValueError(f"{where}: item {item!r} of block {block.name!r} has {got} stimuli with "
                                 f"{cb.rotate} {value!r}; every item needs exactly one per {cb.rotate} "
                                 f"({', '.join(conditions)})")
    if len(items) % len(conditions):
        raise ValueError(f"{where}: block {block.name!r} has {len(items)} items, not a multiple of its "
                         f"{len(conditions)} {cb.rotate} values ({', '.join(conditions)}), so a list could not "
                         f"show every {cb.rotate} equally often")
    return len(conditions)


@dataclass(frozen=True)
class Assignment:
    """One participant's place in a counterbalanced study.

    Parameters
    ----------
    scheme : str
        The study's ``counterbalance.scheme``.
    number : int
        The participant's number (P001 is 1).
    order, orders : int
        Their block order (from 1) and how many there are.
    block_order : tuple of str
        Every block's name, in the order this participant has them.
    list, lists : int
        Their list (from 1) and how many there are (1 when no block has lists).
    conditions : dict
        ``{block: {item: condition}}``: the condition of each item of each ``lists`` block.
    rotate : str
        The stimulus key the lists rotate (``condition`` or ``class``).
    """

    scheme: str
    number: int
    order: int
    orders: int
    block_order: tuple
    list: int
    lists: int
    conditions: dict = field(default_factory=dict)
    rotate: str = "condition"

    def blocks(self, study) -> list:
        """The study's blocks in this participant's order.

        Parameters
        ----------
        study : studies.config.Study
            The study assigned.
        """
        return [study.block(name) for name in self.block_order]

    def stimuli(self, block) -> list:
        """The block's stimuli this participant sees, in the study's order: every item in
        its list's condition, and every stimulus without an item.

        Parameters
        ----------
        block : studies.config.ChoiceBlock or studies.config.RatingBlock
            A stimulus block of the study.
        """
        given = self.conditions.get(block.name)
        if given is None:
            return list(block.stimuli)
        return [s for s in block.stimuli if not s.item or given[s.item] == _value(s, self.rotate)]


def assign(study, pid: str) -> Assignment | None:
    """Participant ``pid``'s block order and list in ``study`` (None when it does not
    counterbalance): the same for every session, and for the runner, the simulated
    participants and the autopilot.

    Parameters
    ----------
    study : studies.config.Study
        The study, with its ``counterbalance`` key.
    pid : str
        The participant id; its last digits are the participant's number.

    Raises
    ------
    ParameterError
        If the id does not end in a number.
    """
    cb = study.counterbalance
    if cb is None:
        return None
    number = participant_number(pid)
    orders = square(cb.scheme, len(cb.blocks)) if cb.blocks else [()]
    n_conditions = len(_items(study.block(cb.lists[0]), cb.rotate)[1]) if cb.lists else 0
    # carry-over concerns the order of blocks, not which condition an item is shown in: lists are the
    # cyclic Latin square's n rows under williams too (its 2n rows for an odd n would only repeat them)
    lists = square("latin" if cb.scheme == "williams" else cb.scheme, n_conditions) if cb.lists else [()]
    cell = (number - 1) % (len(orders) * len(lists))
    order, row = cell % len(orders), lists[cell // len(orders)]
    names = [b.name for b in study.blocks]
    slots = [k for k, name in enumerate(names) if name in cb.blocks]
    for slot, pick in zip(slots, orders[order]):
        names[slot] = cb.blocks[pick]
    conditions = {}
    for name in cb.lists:
        items, values, _ = _items(study.block(name), cb.rotate)
        conditions[name] = {item: values[row[i % len(values)]] for i, item in enumerate(items)}
    return Assignment(cb.scheme, number, order + 1, len(orders), tuple(names), cell // len(orders) + 1, len(lists),
                      conditions, cb.rotate)


def header_entry(assignment: Assignment | None) -> dict:
    """The session header's ``{"counterbalance": {...}}`` for ``assignment`` (``{}`` when
    the study does not counterbalance): scheme, list, lists, block_order, and order,
    orders, number, the items' conditions and the participants a balanced study needs a
    multiple of.

    Parameters
    ----------
    assignment : Assignment or None
        What :func:`assign` gave.
    """
    if assignment is None:
        return {}
    a = assignment
    return {"counterbalance": {"scheme": a.scheme, "list": a.list, "lists": a.lists, "block_order": list(a.block_order),
                               "order": a.order, "orders": a.orders, "participant_number": a.number,
                               "balanced_every": a.orders * a.lists, "rotate": a.rotate,
                               "conditions": {b: dict(c) for b, c in a.conditions.items()}}}


def list_cell(assignment: Assignment | None):
    """The ``counterbalance_list`` cell of every row of the session: the list number, or
    ``n/a`` when the study does not counterbalance.

    Parameters
    ----------
    assignment : Assignment or None
        What :func:`assign` gave.
    """
    return "n/a" if assignment is None else assignment.list
