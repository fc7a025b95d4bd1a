"""Simulated participants, the same for every study type: an *answers* function gives each
trial's answer key, and this module turns it into session files in exactly the runner's
format (without a window) or into an autopilot plan that answers the real window.

An answers function is ``answers(model, study, pid, session, rng) -> {trial_index: key}``
(a choice's number key, a rating's value; for a questionnaire item the answer itself: a
choice's label, a rating, a number or text). Each study type defines its observer model
and how one participant answers one trial (:mod:`studies.additivity.simulate`,
:mod:`studies.style.simulate`, :mod:`studies.recognition.simulate`,
:mod:`studies.questionnaire.simulate`); :func:`trial_answers` makes the answers function,
going through the session's trials once, the same for every type. Practice trials are
answered like the others and flagged ``practice`` in the data. Questionnaire items an answers function leaves out
(e.g. a post-session block of an additivity study) get a plausible answer
(:func:`~studies.session.items.typical_answer`); items whose ``ask_if`` is not met
get no row, as in a real session.
"""
from __future__ import annotations

import json
import re
from dataclasses import asdict, dataclass, is_dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path

import numpy as np

import motion_core
from consent.provenance import COMPLETED_KEY, SIMULATED_KEY, mark_completed, refuse_mixing
from consent.registry import StudyRegistry
from motion_core.errors import ParameterError
from motion_core.infrastructure.storage import append_line

from .config import load_study
from .counterbalance import assign, header_entry, list_cell
from .datafiles import SessionWriter, session_paths
from .session.design import header as design_header, with_repeats
from .session.items import ItemState, choice_blocks, item_descriptions, item_row, typical_answer
from .session.trials import ItemTrial

START = datetime(2026, 1, 1, tzinfo=timezone.utc)   # simulated sessions happen at a fixed, made-up time


def participant_rng(seed: int, pid: str):
    """The random stream of one simulated participant (the same in files and autopilot).

    Parameters
    ----------
    seed : int
        The simulation's seed.
    pid : str
        The participant's id; with the seed it picks the stream.
    """
    return np.random.default_rng([seed, int.from_bytes(pid.encode(), "little") % (2 ** 32)])


RT_MEDIAN_S = 2.5
"""A simulated answer's median time without a deadline, s (lognormal, sd 0.4 in log s)."""


def _model_facts(model) -> dict:
    facts = asdict(model) if is_dataclass(model) else dict(getattr(model, "__dict__", {}))
    return json.loads(json.dumps(facts, default=str))


def _row(study, trial, key, pid, t, rng, state, loop_s=None) -> tuple[dict, float]:
    rt = float(rng.lognormal(np.log(RT_MEDIAN_S), 0.4))
    designed = {}
    if isinstance(trial, ItemTrial):   # a questionnaire answer: ``key`` is the answer itself
        fields = item_row(trial, key, state)
        fields["response_key"] = "n/a" if trial.item.typed or trial.item.type == "number" else str(key)
    else:
        block, stim = study.block(trial.block), trial.stimulus
        fields = {"block": block.name, "trial_index": trial.trial_index, "practice": trial.practice,
                  "stimulus_id": stim.id, "class": stim.cls, "condition": stim.condition or "n/a",
                  "regions": stim.regions or "n/a", "question_type": block.type, "response_key": key,
                  "response": block.choices[int(key) - 1] if block.type == "choice" else int(key)}
        designed, rt = _designed(study, trial, pid, rt, loop_s)
    row = {"participant_id": pid, "session": 1, "attempt": 1, **fields, "rt_s": f"{rt:.4f}",
           "first_rt_s": f"{rt * 0.8:.4f}", "changes": 0, "loops_seen": int(rt), "onset_utc": t.isoformat(),
           "confirmed_utc": (t + timedelta(seconds=rt)).isoformat(), "frame_interval_mean_ms": "n/a",
           "frame_interval_sd_ms": "n/a", "dropped_frames": "n/a", "seed": study.seed,
           "software_version": motion_core.__version__, **designed}
    lead = float(designed.get("fixation_s") or 0) + float(designed.get("iti_s") or 0)
    return row, rt + lead


def _designed(study, trial, pid, rt, loop_s) -> tuple[dict, float]:
    """A simulated stimulus trial's design columns (:func:`studies.session.design.planned_columns`)
    and its time on screen: an answer no sooner than the minimum viewing time, none after
    the deadline (the trial times out, its answer columns n/a)."""
    from .session.design import plan_trial, planned_columns

    plan = plan_trial(study, trial, pid, 1)
    min_view = float(plan.design.min_view_s or plan.design.min_view_loops * (loop_s or 0.0))
    deadline = plan.design.deadline_s
    if deadline is not None and float(deadline) > min_view:
        # a person with a time limit paces to it: the median answer at 40% of the time
        # allowed after the minimum view, so about 1% come too late (lognormal sd 0.4)
        rt = min_view + rt / RT_MEDIAN_S * 0.4 * (float(deadline) - min_view)
    rt = max(rt, min_view)
    timed_out = deadline is not None and rt > deadline
    return planned_columns(plan, trial.repeat_of, timed_out=timed_out, min_view_s=min_view), \
        (float(deadline) if timed_out else rt)


def _loop_s(study, trial, loops: dict):
    """One loop of a stimulus trial's video, seconds, when its design counts loops (else None)."""
    if isinstance(trial, ItemTrial) or not study.design_of(study.block(trial.block)).min_view_loops:
        return None
    from .session.media import video_facts

    file = str(trial.stimulus.file)
    if file not in loops:
        loops[file] = float(video_facts(file)["duration_s"])
    return loops[file]


def built_type(study_path) -> str | None:
    """The study type whose builder wrote the built ``study.yaml`` (its first line,
    ``# written by 'affectlab TYPE build'``), or None for a study written by hand.

    Parameters
    ----------
    study_path : str or Path
        A ``study.yaml``; an unreadable file gives None.
    """
    try:
        with open(study_path, encoding="utf-8") as fh:
            first = fh.readline()
    except (OSError, UnicodeDecodeError):
        return None
    match = re.match(r"# written by 'affectlab ([a-z]+) build'", first)
    return match.group(1) if match else None


def check_built_type(study_path, kind: str) -> None:
    """Refuse (ParameterError) to simulate ``kind`` participants for a study another
    type's builder wrote, before anything is written.

    Parameters
    ----------
    study_path : str or Path
        The built ``study.yaml``.
    kind : str
        The study type asked to simulate.
    """
    _refuse_other_type(f"{Path(study_path).parent} is a {{built}} study", built_type(study_path), kind, "simulate")


def data_type(data_dir) -> str | None:
    """The study type whose sessions a data folder holds: what its session sidecars record
    (``SessionInfo.study_type``), else the type of the built study it lies in (the default
    ``STUDY/data``), else None (data of a hand-written study, or written before sessions
    recorded it). ``data_dir`` may be an :class:`analysis.datafolder.DataFolder` (its
    headers are then read once, for the analysis too).

    Parameters
    ----------
    data_dir : str or Path or analysis.datafolder.DataFolder
        The data folder.
    """
    from consent.provenance import session_info, sidecars

    if hasattr(data_dir, "recorded_study_type"):   # a DataFolder: the headers it has read
        return data_dir.recorded_study_type or built_type(data_dir.path.parent / "study.yaml")
    data_dir = Path(data_dir)
    for sidecar in sidecars(data_dir):
        info = session_info(sidecar)   # an unreadable sidecar is the analysis's to report, with its name
        if isinstance(info.get("study_type"), str):
            return info["study_type"]
    return built_type(data_dir.parent / "study.yaml")


def check_data_type(data_dir, kind: str, action: str = "analyze") -> None:
    """Refuse (ParameterError) to ``action`` (analyze, export) with ``kind``'s command a
    data folder that holds another study type's sessions, naming the type and the command
    that reads it.

    Parameters
    ----------
    data_dir : str or Path or analysis.datafolder.DataFolder
        The data folder.
    kind : str
        The study type whose command was run.
    action : str, default "analyze"
        The action, for the message (``analyze``, ``export``).
    """
    _refuse_other_type(f"{data_dir} holds {{built}} sessions", data_type(data_dir), kind, action)


def _refuse_other_type(what: str, built: str | None, kind: str, action: str) -> None:
    if built is not None and built != kind:
        raise ParameterError(f"{what.format(built=built)}; use 'affectlab {built} {action}' (not 'affectlab {kind} "
                             f"{action}')")


def simulate_sessions(study_path, n_participants: int, data_dir, *, answers, model, seed: int = 0,
                      progress: bool = False) -> list[str]:
    """Write ``n_participants`` simulated sessions of ``study_path`` into ``data_dir`` in the
    runner's file format; the dataset and every session header say SYNTHETIC. A folder
    that holds a real session is refused before anything is written. Returns the
    participants' ids.

    Parameters
    ----------
    study_path : str or Path
        The built ``study.yaml``.
    n_participants : int
        How many participants to write, at least 1.
    data_dir : str or Path
        The BIDS data folder, created if new; the next free ids are taken.
    answers : callable
        ``answers(model, study, pid, session, rng) -> {trial_index: key}``, the type's
        simulated participant (:func:`trial_answers`).
    model : object
        The observer model ``answers`` reads (a dataclass), recorded in each session header.
    seed : int, default 0
        Seed of the participants' ages, genders and answers: the same seed writes the same
        sessions.
    progress : bool, default False
        Show a progress bar on standard error.
    """
    from tqdm import tqdm

    from motion_core._checks import check_int

    n_participants = check_int("participants", n_participants, minimum=1)
    study = load_study(study_path)
    refuse_mixing(data_dir, simulated=True)
    registry = StudyRegistry(data_dir, study=f"{study.name} (SYNTHETIC simulated participants)")
    registry.ensure_dataset()
    people = np.random.default_rng(seed)
    ids, items, choices = [], item_descriptions(study.blocks), choice_blocks(study.blocks)
    loops = {}   # video file -> one loop's seconds, read once (a design's min_view_loops)
    for _ in tqdm(range(n_participants), desc="simulated participants", unit="participant", disable=not progress):
        pid = registry.next_id()
        person = _participant(study, pid, 1, answers, model, people, loops)
        append_line(Path(data_dir) / "participants.tsv", f"sub-{pid}\t{person.age}\t{person.gender}", mode=0o644)
        balance = assign(study, pid)   # the block order and list study.trials gave, as a session records them
        tsv, sidecar = session_paths(data_dir, pid, 1, study.name)
        writer = SessionWriter.create(tsv, sidecar, {"study": study.name, "study_type": built_type(study_path),
                                                     "participant_id": pid, "session": 1,
                                                     "seed": study.seed, SIMULATED_KEY: True,
                                                     "trials": len(person.trials), COMPLETED_KEY: None,
                                                     "observer_model": _model_facts(model),
                                                     "design": design_header(study),
                                                     **({"items": items} if items else {}),
                                                     **({"choice_blocks": choices} if choices else {}),
                                                     **header_entry(balance)})
        try:
            for row in person.rows:
                writer.write_row({**row, "counterbalance_list": list_cell(balance)})
        finally:
            writer.close()
        mark_completed(sidecar, person.ended.isoformat())
        ids.append(pid)
    return ids


@dataclass
class SimulatedParticipant:
    """One simulated participant's session, as :func:`simulate_sessions` writes it.

    Attributes
    ----------
    pid : str
    age : int
    gender : str
    trials : list
        The session's trials, in order.
    answers : dict
        Trial index -> the answer key (a questionnaire item: the answer itself) of every
        trial and item asked, those the answers function left out given a typical answer.
    rows : list of dict
        The session file's rows.
    ended : datetime
        When the (made-up) session ended.
    """

    pid: str
    age: int
    gender: str
    trials: list
    answers: dict
    rows: list
    ended: datetime


def _participant(study, pid: str, session: int, answers, model, people, loops=None) -> SimulatedParticipant:
    """One participant drawn from ``people``, the simulation's one stream, in the order
    :func:`simulate_sessions` always drew it: age, gender, answers, then each row.
    Timed-out trials are repeated at the end of their block as in a real session, with
    the same answer; ``loops`` caches one loop's seconds per video file."""
    age, gender = int(people.integers(18, 60)), str(people.choice(["female", "male"]))
    keys, trials = answers(model, study, pid, session, people), study.trials(pid, session)
    t, state, given, rows, loops = START, ItemState(), {}, [], {} if loops is None else loops
    for trial in with_repeats(trials, study, lambda: rows):
        if isinstance(trial, ItemTrial) and not state.asked(trial.item):
            continue   # its ask_if is not met: not asked, no row
        source = trial.trial_index if getattr(trial, "repeat_of", None) is None else trial.repeat_of
        key = keys[source] if source in keys else typical_answer(trial.item, people)
        row, rt = _row(study, trial, key, pid, t, people, state, _loop_s(study, trial, loops))
        given[trial.trial_index] = key
        rows.append(row)
        t += timedelta(seconds=rt + 1)
    return SimulatedParticipant(pid, age, gender, trials, given, rows, t)


def simulated_participant(study_path, pid: str, *, answers, model, seed: int = 0,
                          session: int = 1) -> SimulatedParticipant:
    """Participant ``pid`` (``P###``) as ``simulate_sessions(study_path, n, NEW_FOLDER,
    seed=seed)`` writes them: :func:`simulate_sessions` draws every participant from one
    stream, in id order (``P001``, ``P002``, ... in a new folder), so participant ``P00k``
    is found by drawing the ``k - 1`` before it again (nothing is written). The observer
    autopilot answers a real session with it (:class:`studies.autopilot.Autopilot`).

    Parameters
    ----------
    study_path : str or Path
        The built ``study.yaml``.
    pid : str
        The participant's id, ``P`` and a number (the ids ``simulate`` gives).
    answers : callable
        The type's answers function (:func:`trial_answers`).
    model : object
        The observer model ``answers`` reads.
    seed : int, default 0
        The simulation's seed (``simulate --seed``).
    session : int, default 1
        The session whose trials ``pid`` answers (``simulate`` writes session 1; the
        participants before ``pid`` are drawn with session 1, as it draws them).

    Raises
    ------
    ParameterError
        ``pid`` is not an id ``simulate`` gives.
    """
    match = re.fullmatch(r"P(\d+)", pid)
    if not match or int(match.group(1)) < 1 or pid != f"P{int(match.group(1)):03d}":
        raise ParameterError(f"the observer answers as 'simulate' would for one of its participants (P001, P002, "
                             f"...); got participant {pid!r}")
    study, people = load_study(study_path), np.random.default_rng(seed)
    for k in range(1, int(match.group(1))):
        _participant(study, f"P{k:03d}", 1, answers, model, people)
    return _participant(study, pid, session, answers, model, people)


def trial_answers(participant):
    """The answers function of a study type that says how one participant answers one trial.

    Parameters
    ----------
    participant : callable
        ``participant(model, study, pid, session, rng, trials)``, called once per
        participant (it draws what the participant shares over trials: their own offset,
        whether they fail a validation trial, ...), returns that participant's
        ``answer(trial)``: the trial's key, or None for a trial it leaves out (the
        questionnaire items of a stimulus study, which get a typical answer; an item
        whose ``ask_if`` is not met).

    Returns
    -------
    callable
        ``answers(model, study, pid, session, rng) -> {trial_index: key}``, the trials
        answered in the session's order (so the random stream is drawn in that order).
    """
    def answers(model, study, pid: str, session: int, rng) -> dict:
        trials = study.trials(pid, session)
        answer, keys = participant(model, study, pid, session, rng, trials), {}
        for trial in trials:
            key = answer(trial)
            if key is not None:
                keys[trial.trial_index] = key
        return keys

    return answers


def choice_key(block, choice: str) -> str:
    """The number key of ``choice`` in a choice ``block`` (1 for its first choice).

    Parameters
    ----------
    block : studies.config.ChoiceBlock
        A choice block (its ``choices``).
    choice : str
        One of its choices.
    """
    return str(block.choices.index(choice) + 1)


def rating_key(block, value: float) -> str:
    """The key of the rating nearest ``value`` on a rating ``block``'s scale (rounded,
    clipped to the scale).

    Parameters
    ----------
    block : studies.config.RatingBlock
        A rating block (its ``scale``).
    value : float
        The rating wanted, in scale units.
    """
    return str(int(np.clip(np.round(value), block.scale.min, block.scale.max)))


def autopilot_plan(answers, model, study_path, pid: str, session: int = 1, *, seed: int = 0, age: int = 30,
                   gender: str = "female") -> dict:
    """An autopilot plan that answers the real session as ``answers`` would.

    Parameters
    ----------
    answers : callable
        ``answers(model, study, pid, session, rng) -> {trial_index: key}``, the type's
        simulated participant (:func:`trial_answers`).
    model : object
        The observer model ``answers`` reads (a dataclass), recorded in each session header.
    study_path : str or Path
        The study YAML the session runs.
    pid : str
        The participant's id.
    session : int, default 1
        The session number.
    seed : int, default 0
        With ``pid``, the participant's random stream (:func:`participant_rng`).
    age : int, default 30
        Years, typed into the participant fields.
    gender : str, default "female"
        Chosen in the participant fields.
    """
    study = load_study(study_path)
    keys = answers(model, study, pid, session, participant_rng(seed, pid))
    return {"consent": "agree", "fields": {"gender": gender, "age": str(age)},
            "responses": {str(k): v for k, v in keys.items()}, "delay_s": 0.02}


def confusion_choices(confusion: dict, n_participants: int, rng, *, exact: bool = True) -> list[dict]:
    """Forced-choice answers of simulated raters whose answers follow a confusion table.

    Parameters
    ----------
    confusion : dict
        Shown class -> {named class: share of raters naming it} (each row sums to 1),
        e.g. a published validation table.
    n_participants : int
        How many raters.
    rng : numpy.random.Generator
        The source of every draw (and of which raters get the minority answers).
    exact : bool, default True
        Each share becomes ``round(share * n)`` raters (largest remainders keep the row's
        total at ``n``), so a table of a study with ``n`` raters comes back exactly; the
        minority answers go to different raters where they can (as a few raters who each
        missed one item). Otherwise every rater draws each answer from the row.

    Returns
    -------
    list of dict
        Per rater, shown class -> named class.

    >>> rng = np.random.default_rng(0)
    >>> out = confusion_choices({"happy": {"happy": 0.96, "neutral": 0.04}, "sad": {"sad": 1.0}}, 25, rng)
    >>> sum(a["happy"] == "neutral" for a in out), all(a["sad"] == "sad" for a in out)
    (1, True)
    """
    from motion_core._checks import check_int

    n = check_int("participants", n_participants, minimum=1)
    answers = [{} for _ in range(n)]
    missed = np.zeros(n)
    for shown, row in confusion.items():
        names, shares = list(row), np.asarray(list(row.values()), float)
        if np.any(shares < 0) or not np.isclose(shares.sum(), 1.0, atol=1e-6):
            raise ParameterError(f"confusion[{shown!r}]: shares must be >= 0 and sum to 1; got {row}")
        if not exact:
            for a in answers:
                a[shown] = names[int(rng.choice(len(names), p=shares / shares.sum()))]
            continue
        counts = np.floor(shares * n).astype(int)
        for k in np.argsort(-(shares * n - counts), kind="stable")[: n - counts.sum()]:
            counts[k] += 1
        main = int(np.argmax(counts))
        minority = [names[k] for k in range(len(names)) if k != main for _ in range(counts[k])]
        order = sorted(range(n), key=lambda i: (missed[i], rng.random()))   # raters with fewest misses first
        for i in range(n):
            answers[i][shown] = names[main]
        for i, name in zip(order, minority):
            answers[i][shown] = name
            missed[i] += 1
    return answers
