"""A posted trial row, checked against the trial the plan gave, and the full row the lab
writes.

The page posts only what the participant did and how the screen timed it
(:class:`PostedRow`: the answer and timing columns, nothing else; unknown keys refused).
Everything else comes from the study, as in a lab session: the block, the stimulus, its
class and condition, the question type and the response's label from
:func:`studies.session.trial.trial_fields`; a questionnaire answer's columns from
:func:`studies.session.items.item_row` (the item's own validation: a choice among its
choices, a rating on its scale, a number within its limits, a text within its length);
the planned design columns from :func:`studies.session.design.planned_columns`; the
session's columns from :func:`studies.session.runner.session_fields`. The answer must be
one the trial allows, every time finite and non-negative, a text within its limit, and a
timed-out trial (only possible with a deadline) has no answer.

Times the page measured are on the page's clock (``performance.now()``, seconds) and
written with the lab's precision; ``confirmed_utc`` is the server's time when the trial
arrived, ``onset_utc`` n/a (the page's wall clock is not trusted).
"""
from __future__ import annotations

import math
from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, StrictBool, StrictFloat, StrictInt, StrictStr, ValidationError

from motion_core.errors import ParameterError

from ..session.design import planned_columns, plan_trial
from ..session.items import ItemState, item_row
from ..session.trials import ItemTrial

MAX_SECONDS = 86400.0
MAX_COUNT = 10 ** 6
MAX_TEXT = 2000
"""The longest text any field takes (a free-text item's ``max_length`` is at most this)."""

Seconds = Annotated[Union[StrictInt, StrictFloat], Field(ge=0, le=MAX_SECONDS, allow_inf_nan=False)]
Count = Annotated[StrictInt, Field(ge=0, le=MAX_COUNT)]


class RowError(ParameterError):
    """A posted row the trial does not allow; the message names the key, what is allowed
    and what was given."""


class PostedRow(BaseModel):
    """What the page posts for one trial (``POST /api/trial``'s ``row``): answer and timing
    columns only, every other column is the server's."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    response: Union[StrictStr, StrictInt, StrictFloat, None] = None   # non-finite numbers refused by the trial
    response_key: Annotated[StrictStr, Field(max_length=16)] | None = None
    response_source: Literal["keyboard", "mouse"] | None = None
    text_answer: Annotated[StrictStr, Field(max_length=MAX_TEXT)] | None = None
    rt_s: Seconds | None = None
    first_rt_s: Seconds | None = None
    changes: Count = 0
    loops_seen: Count | None = None
    onset_s: Seconds | None = None
    frame_interval_mean_ms: Seconds | None = None
    frame_interval_sd_ms: Seconds | None = None
    repeated_frames: Count | None = None
    dropped_frames: Count | None = None
    fixation_shown_s: Seconds | None = None
    iti_shown_s: Seconds | None = None
    answers_from_s: Seconds | None = None
    early_keys: Count | None = None
    stimulus_shown_s: Seconds | None = None
    timed_out: StrictBool = False


def one_line(exc: ValidationError) -> str:
    """A pydantic error as one line: each problem's key, message and (short) input.

    Parameters
    ----------
    exc : pydantic.ValidationError
        The error.
    """
    parts = []
    for e in exc.errors():
        where = ".".join(str(p) for p in e["loc"]) or "body"
        given = repr(e.get("input"))
        parts.append(f"{where}: {e['msg']}" + (f" (got {given[:60]})" if e["type"] != "missing" else ""))
    return "; ".join(parts)


def _fmt(value, digits: int):
    return "n/a" if value is None else f"{float(value):.{digits}f}"


def timing_columns(posted: PostedRow, received_utc: str) -> dict:
    """The answer-timing columns of ``posted`` in the lab's formats
    (:func:`studies.session.trial.answer_timing`).

    Parameters
    ----------
    posted : PostedRow
        The posted row.
    received_utc : str
        When the server received it (``confirmed_utc``; n/a for a timed-out trial).
    """
    def count(v):
        return "n/a" if v is None else v

    return {"response_source": posted.response_source or "n/a", "rt_s": _fmt(posted.rt_s, 4),
            "first_rt_s": _fmt(posted.first_rt_s, 4), "changes": posted.changes, "loops_seen": count(posted.loops_seen),
            "onset_utc": "n/a", "confirmed_utc": "n/a" if posted.timed_out else received_utc,
            "frame_interval_mean_ms": _fmt(posted.frame_interval_mean_ms, 3),
            "frame_interval_sd_ms": _fmt(posted.frame_interval_sd_ms, 3), "onset_s": _fmt(posted.onset_s, 6),
            "repeated_frames": count(posted.repeated_frames), "dropped_frames": count(posted.dropped_frames)}


def _stimulus_key(trial, block, posted: PostedRow) -> str | None:
    """The answer key of a stimulus trial's posted answer, checked against its block."""
    where = f"trial {trial.trial_index}"
    if posted.text_answer is not None:
        raise RowError(f"{where}: text_answer: a stimulus trial takes no typed text; got {posted.text_answer[:40]!r}")
    if posted.timed_out:
        return None
    if block.type == "choice":
        labels = dict(zip(block.keys(), block.choices))
        if not isinstance(posted.response, str) or posted.response not in block.choices:
            raise RowError(f"{where}: response: must be one of {', '.join(block.choices)}; got {posted.response!r}")
        key = block.keys()[block.choices.index(posted.response)]
        if posted.response_key is not None and labels.get(posted.response_key) != posted.response:
            raise RowError(f"{where}: response_key: the key of {posted.response!r} is {key}; got "
                           f"{posted.response_key!r}")
        return key
    value = posted.response
    low, high = block.scale.min, block.scale.max
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise RowError(f"{where}: response: must be a whole number from {low} to {high}; got {value!r}")
    if posted.response_key is not None and posted.response_key != str(value):
        raise RowError(f"{where}: response_key: must be {value} (the rating); got {posted.response_key!r}")
    return str(value)


def _check_timing(trial, posted: PostedRow, deadline) -> None:
    where = f"trial {trial.trial_index}"
    if posted.timed_out:
        if deadline is None:
            raise RowError(f"{where}: timed_out: this trial has no deadline, so it cannot time out; got true")
        given = {k: getattr(posted, k) for k in ("response", "response_key", "rt_s", "text_answer")
                 if getattr(posted, k) is not None}
        if given:
            raise RowError(f"{where}: a timed-out trial has no answer; got {', '.join(sorted(given))}")
        return
    if posted.rt_s is None:
        raise RowError(f"{where}: rt_s: an answered trial needs its reaction time in seconds; got none")
    if posted.response_source is None:
        raise RowError(f"{where}: response_source: must be keyboard or mouse; got none")


def item_columns(trial: ItemTrial, posted: PostedRow, state: ItemState) -> dict:
    """A questionnaire answer's columns (:func:`studies.session.items.item_row`), after the
    item's own checks; ``state`` gets the answer (its ``ask_if`` must be met).

    Parameters
    ----------
    trial : ItemTrial
        The item trial.
    posted : PostedRow
        The posted row.
    state : ItemState
        The session's answers so far.
    """
    item, where = trial.item, f"trial {trial.trial_index} (item {trial.item.id})"
    if not state.asked(item):
        raise RowError(f"{where}: is not asked: {item.ask_if.item} was not answered "
                       f"{' or '.join(map(str, item.ask_if.answer))}")
    if posted.timed_out:
        raise RowError(f"{where}: timed_out: a questionnaire item has no deadline; got true")
    typed = item.typed or item.type == "number"
    value = posted.text_answer if item.typed else posted.response
    if item.typed and posted.response is not None:
        raise RowError(f"{where}: response: a typed item's answer is its text_answer; got a response")
    if not item.typed and posted.text_answer is not None:
        raise RowError(f"{where}: text_answer: this item is answered by {item.type}, not typed text")
    if value is None and not (item.typed and not item.required):
        raise RowError(f"{where}: {'text_answer' if item.typed else 'response'}: an answer is needed; got none")
    if isinstance(value, bool) or (isinstance(value, float) and not math.isfinite(value)):
        raise RowError(f"{where}: response: got {value!r}")
    try:
        row = item_row(trial, "" if value is None else value, state)
    except ParameterError as exc:
        raise RowError(f"{where}: {'text_answer' if item.typed else 'response'}: {exc}; got {str(value)[:40]!r}") \
            from None
    if typed:
        key = "n/a"
    elif item.type in ("choice", "yes_no"):
        key = str(item.choices.index(str(row["response"])) + 1)
    else:
        key = str(row["response"])
    if posted.response_key is not None and not typed and posted.response_key != key:
        raise RowError(f"{where}: response_key: the key of {row['response']!r} is {key}; got {posted.response_key!r}")
    if posted.rt_s is None:
        raise RowError(f"{where}: rt_s: an answer needs its time in seconds; got none")
    return {**row, "response_key": key}


def lab_row(study, trial, posted: PostedRow, *, pid: str, session: int, attempt: int, balance, state: ItemState,
            received_utc: str, loop_s: float | None = None) -> dict:
    """The whole session-file row of ``posted`` for ``trial``, as the lab writes it; a
    :class:`RowError` for an answer or time the trial does not allow.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    trial : StimulusTrial or ItemTrial
        The planned trial the row answers (a repeat with its ``repeat_of``).
    posted : PostedRow
        What the page posted.
    pid : str
        The participant id.
    session : int
        The session number.
    attempt : int
        The run of the session the row was confirmed in.
    balance : studies.counterbalance.Assignment or None
        The participant's counterbalancing.
    state : ItemState
        The session's questionnaire answers so far (an item's answer is recorded in it).
    received_utc : str
        The server's time of receipt (``confirmed_utc``).
    loop_s : float, optional
        One loop of the trial's video, seconds (a design's ``min_view_loops``).
    """
    from ..session.runner import session_fields
    from ..session.trial import trial_fields

    timing = timing_columns(posted, received_utc)
    if isinstance(trial, ItemTrial):
        fields = item_columns(trial, posted, state)
        if trial.item.typed or trial.item.type == "number":
            fields["response_key"] = "n/a"
    else:
        block = study.block(trial.block)
        plan = plan_trial(study, trial, pid, session)
        _check_timing(trial, posted, plan.design.deadline_s)
        key = _stimulus_key(trial, block, posted)
        loops = plan.design.min_view_loops
        designed = planned_columns(plan, trial.repeat_of, timed_out=posted.timed_out,
                                   min_view_s=loops * float(loop_s or 0.0) if loops else None)
        for name in ("fixation_shown_s", "iti_shown_s", "answers_from_s", "stimulus_shown_s"):
            designed[name] = _fmt(getattr(posted, name), 4)
        designed["early_keys"] = "n/a" if posted.early_keys is None else posted.early_keys
        if posted.timed_out:   # a key chosen but not confirmed keeps its first_rt_s and changes, as in the lab
            designed.pop("first_rt_s", None)
            designed.pop("changes", None)
        fields = {**trial_fields(trial, block, key), "response_key": key or "n/a", **designed}
        if posted.timed_out:
            timing.update(response_source="n/a", rt_s="n/a", confirmed_utc="n/a")
    return {**fields, **timing, **session_fields(study, pid, session, attempt, balance)}


ANSWER_COLUMNS = ("response", "response_key", "text_answer", "timed_out")
"""What makes two posts of one trial the same answer (a retry) or different ones (409)."""


def same_answer(stored: dict, row: dict) -> bool:
    """Whether ``row`` (a new post's row) gives the answer ``stored`` (the session file's
    row, text as read back) holds.

    Parameters
    ----------
    stored : dict
        The stored row (:func:`studies.datafiles.read_rows`).
    row : dict
        The row the new post makes (:func:`lab_row`).
    """
    from ..datafiles import _cell

    return all(_cell(row.get(c, "n/a")) == stored.get(c, "n/a") for c in ANSWER_COLUMNS)
