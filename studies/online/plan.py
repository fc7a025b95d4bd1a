"""The session a web page runs: ``affectlab-online-plan/1``, one participant's session as
JSON, made from the same ``study.yaml`` as a lab session and by the same code.

The trials are :meth:`studies.config.Study.trials` (counterbalancing included), each
stimulus trial's design is :func:`studies.session.design.plan_trial` (the same drawn
inter-trial interval as the lab's), each block's instructions and heading are the lab
runner's (:func:`studies.session.runner._instructions`,
:func:`studies.texts.part_heading`), the progress lines and key hints are the lab's, and
each questionnaire item is its pydantic model dumped to JSON. The class and the condition
of a stimulus are not in the plan (the page never needs them; the server adds them to
the row from the study). A trial a timed-out trial's repeat gives
(:func:`studies.session.design.with_repeats`) is listed once the server holds the
timed-out row, with ``repeat_of`` set.

:func:`study_info` is what ``GET /api/study`` answers before consent: the consent form
filled exactly as the lab fills it (:func:`studies.session.runner.consent_text`), one
page per section, as HTML with every character of the form and its values escaped; the
participant fields an online participant gives (gender, age and the optional
non-identifying ones: no name or contact, the platform id is the contact); the browser
rules.
"""
from __future__ import annotations

import functools
import html
import re
from pathlib import Path

from consent.identity import IDENTIFYING_FIELDS
from consent.registry import GENDERS

from ..session import design
from ..session.items import ItemState
from ..session.questionnaire import item_progress
from ..session.trials import ItemTrial, StimulusTrial, item_trials
from ..texts import part_heading, study_title

FORMAT = "affectlab-online-plan/1"
CONTACT_FIELDS = ("name", "phone", "email")
"""Identifying fields an online participant is never asked: the platform id is the contact."""
ONLINE_FIELDS = tuple(f for f in IDENTIFYING_FIELDS if f not in CONTACT_FIELDS)
"""The optional fields asked online (programme, year, nationality), kept in the identity store as in the lab."""
BROWSER_DEFAULTS = {"min_width": 800, "min_height": 600, "min_refresh_hz": 50.0, "max_refresh_hz": 250.0,
                    "allow_touch": False}


def video_durations(study) -> dict:
    """Video file -> ``{"fps", "duration_s"}`` from each file's header (nothing decoded),
    what :func:`studies.session.runner.consent_text` needs to estimate the length. Each
    header is read by its own ffmpeg process (a third of a second each, mostly waiting):
    four at a time, and once per file and version in a process.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    """
    from concurrent.futures import ThreadPoolExecutor

    from ..session.media import stimulus_label

    files = study.video_files()

    def facts(f):
        info = Path(f).stat()
        return dict(_video_facts(str(f), info.st_size, info.st_mtime_ns, stimulus_label(study, f)))

    with ThreadPoolExecutor(4) as pool:
        return dict(zip(files, pool.map(facts, files)))


@functools.lru_cache(maxsize=4096)
def _video_facts(path: str, size: int, mtime_ns: int, label: str) -> tuple:
    from ..session.media import video_facts

    return tuple(video_facts(path, label).items())


def relative_file(study, path) -> str:
    """``path`` (a resolved file of the study) relative to the study's folder, as the site
    serves it; a file outside the folder by its name only (no server path leaves).

    Parameters
    ----------
    study : studies.config.Study
        The study (its ``source``).
    path : str or Path
        A file the study names.
    """
    path, base = Path(path), Path(study.source).resolve().parent
    try:
        return path.resolve().relative_to(base).as_posix()
    except ValueError:
        return path.name


def consent_pages(text: str) -> list:
    """The filled consent form as HTML pages, one per section (a level-2 heading, ``##``;
    the title and the lines before the first section on the first page). Every character of the form is
    escaped before the Markdown is converted: its values and any HTML it holds are text.

    Parameters
    ----------
    text : str
        The filled form's Markdown (:meth:`consent.forms.ConsentForm.text`).
    """
    import markdown

    pieces = [p for p in re.split(r"(?m)^(?=## )", text) if p.strip()]
    if len(pieces) > 1 and all(line.startswith("# ") for line in pieces[0].strip().splitlines()):
        pieces[:2] = [pieces[0] + "\n" + pieces[1]]   # a title alone is no page: it heads the first section
    return [markdown.markdown(html.escape(p, quote=False)) for p in pieces]


def participant_fields(texts) -> list:
    """The fields an online participant gives: gender (one of the registry's), age (5 to
    120) and the optional non-identifying fields, each under the study's label.

    Parameters
    ----------
    texts : studies.texts.Texts
        The study's texts (``fields``, ``field_hint``).
    """
    labels = texts.fields
    return ([{"name": "gender", "label": labels.gender, "type": "choice", "choices": list(GENDERS), "required": True},
             {"name": "age", "label": labels.age, "type": "number", "min": 5, "max": 120, "required": True}]
            + [{"name": n, "label": getattr(labels, n), "type": "text", "max_length": 200, "required": False}
               for n in ONLINE_FIELDS])


def browser_rules(study) -> dict:
    """The browser check's rules: :data:`BROWSER_DEFAULTS`, the window at least the
    stimulus with room for the question (the study's ``display.stimulus_size``).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    """
    w, h = study.display.stimulus_size
    return {**BROWSER_DEFAULTS, "min_width": max(BROWSER_DEFAULTS["min_width"], int(w) + 40),
            "min_height": max(BROWSER_DEFAULTS["min_height"], int(h) + 200)}


def session_texts(study) -> dict:
    """The screens' texts besides instructions and questions, as the lab shows them.

    Parameters
    ----------
    study : studies.config.Study
        The study (its ``texts`` and debriefing).
    """
    t = study.texts
    return {"title": study_title(study), "break_title": t.break_title, "break_text": t.break_text,
            "practice_end_title": t.practice_end_title, "practice_end_text": t.practice_end_text,
            "debriefing_title": t.debriefing_title, "debriefing_text": study.debriefing_text(),
            "end_title": t.end_title, "end_text": t.end_text, "field_hint": t.field_hint,
            "your_answer": "Your answer: {answer} (Return to confirm)", "choose_first": "Choose an answer first.",
            "space_to_continue": "Space: continue"}


def study_info(study, *, pid: str | None = None, facts: dict | None = None) -> dict:
    """What ``GET /api/study`` answers: title, consent pages, fields, browser rules, texts.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    pid : str, optional
        Whose trials count in the consent form (``n_animations``, the length); the study's
        first allowed id, or ``P001``, by default: the counts are the same for everyone
        unless a study's lists differ in length.
    facts : dict, optional
        :func:`video_durations` (read once by a server); read now when omitted.
    """
    from ..session.runner import consent_text

    pid = pid or (study.participants[0] if study.participants else "P001")
    facts = video_durations(study) if facts is None else facts
    form, text = consent_text(study, study.trials(pid, 1), facts)
    return {"title": study_title(study) or form.title, "consent_form_version": form.version,
            "consent_pages": consent_pages(text), "fields": participant_fields(study.texts),
            "browser_rules": browser_rules(study), "texts": session_texts(study)}


def _question(block, stim) -> dict:
    from ..session.trial import answer_keys, answer_labels

    text = block.question.replace("{class}", stim.cls)
    common = {"type": block.type, "text": text, "labels": answer_labels(block), "keys_hint": answer_keys(block)}
    if block.type == "choice":
        return {**common, "choices": [{"key": k, "label": c} for k, c in zip(block.keys(), block.choices)]}
    s = block.scale
    return {**common, "low": s.min, "high": s.max, "low_label": s.low, "high_label": s.high,
            "number_keys": block.number_keys, "midpoint": block.midpoint}


def trial_design(plan) -> dict:
    """A trial's planned design (:class:`~studies.session.design.TrialPlan`) as the page reads it.

    Parameters
    ----------
    plan : studies.session.design.TrialPlan
        :func:`~studies.session.design.plan_trial`'s plan of the trial.
    """
    d, fix = plan.design, plan.design.fixation
    return {"iti_s": plan.iti_s, "fixation_s": fix.duration_s,
            "fixation": {"shape": fix.look, "size": fix.size_px, "colour": list(fix.colour)},
            "min_view_s": d.min_view_s, "min_view_loops": d.min_view_loops, "deadline_s": d.deadline_s,
            "max_presentation_s": d.max_presentation_s, "repeat_timed_out": d.repeat_timed_out}


def item_json(study, item) -> dict:
    """An item's model as JSON, its media files relative to the study folder.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    item : studies.session.items.Item
        The item.
    """
    from ..session.questionnaire import _keys_text

    out = item.model_dump(mode="json")
    if out.get("media"):
        out["media"] = relative_file(study, item.media)
    if out.get("example") and out["example"].get("media"):
        out["example"]["media"] = relative_file(study, item.example.media)
    out["question_type"], out["typed"], out["keys_hint"] = item.question_type, item.typed, _keys_text(item)
    return out


def planned_trials(study, pid: str, session: int, rows=()) -> list:
    """The session's trials in order, with each block's repeats of the timed-out trials
    ``rows`` record (:func:`studies.session.design.with_repeats`).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    pid : str
        The participant id.
    session : int
        The session number.
    rows : list of dict, default ()
        The session file's rows so far.
    """
    rows = list(rows)
    return list(design.with_repeats(study.trials(pid, session), study, lambda: rows))


def trial_entry(study, trial, trials, pid: str, session: int) -> dict:
    """One trial of the plan (see :data:`FORMAT`'s layout in the module docstring).

    Parameters
    ----------
    study : studies.config.Study
        The study.
    trial : StimulusTrial or ItemTrial
        The trial.
    trials : list
        The session's planned trials (for the progress lines).
    pid : str
        The participant id.
    session : int
        The session number.
    """
    from ..session.runner import _progress

    base = {"trial_index": trial.trial_index, "block": trial.block, "block_index": trial.block_index,
            "practice": bool(trial.practice)}
    if isinstance(trial, ItemTrial):
        progress = item_progress(trial, item_trials(trials)) if study.progress else ""
        return {**base, "kind": "item", "repeat_of": None, "progress": progress, "item": item_json(study, trial.item)}
    block, stim = study.block(trial.block), trial.stimulus
    main = [t for t in trials if isinstance(t, StimulusTrial) and not t.practice]
    video = relative_file(study, stim.file)
    return {**base, "kind": "stimulus", "repeat_of": trial.repeat_of,
            "progress": _progress(study, trial, trials, main),
            "stimulus": {"id": stim.id, "video": video, "points": str(Path(video).with_suffix("")) + ".points.json"},
            "question": _question(block, stim), "design": trial_design(design.plan_trial(study, trial, pid, session))}


def blocks(study, trials) -> list:
    """The blocks in the participant's order (counterbalanced), each with its heading and
    instructions as the lab shows them.

    Parameters
    ----------
    study : studies.config.Study
        The study.
    trials : list
        The session's trials (their blocks' order is the participant's).
    """
    from ..session.runner import _instructions

    order = []
    for t in trials:
        if t.block not in [b[0] for b in order]:
            order.append((t.block, t.block_index))
    out = []
    for k, (name, index) in enumerate(order):
        block = study.block(name)
        out.append({"name": name, "index": index, "type": block.type,
                    "heading": part_heading(study, index, first=k == 0), "instructions": _instructions(study, block)})
    return out


def session_plan(study, pid: str, session: int, attempt: int, confirmed, rows=()) -> dict:
    """The ``affectlab-online-plan/1`` of one participant's session.

    Parameters
    ----------
    study : studies.config.Study
        The study (its ``study.yaml``).
    pid : str
        The participant id.
    session : int
        The session number.
    attempt : int
        1 for the first run, 2 after the first resume, ...
    confirmed : iterable of int
        The trial indices the server already holds.
    rows : list of dict, default ()
        The session file's rows so far: a timed-out trial's repeat is planned from them,
        and an item whose ``ask_if`` they do not meet is marked ``skipped``.
    """
    rows = list(rows)
    planned = study.trials(pid, session)
    trials = planned_trials(study, pid, session, rows)
    state = ItemState.from_rows(rows)
    entries = []
    for trial in trials:
        entry = trial_entry(study, trial, planned, pid, session)
        if isinstance(trial, ItemTrial) and trial.item.ask_if:
            entry["item"]["ask_if_met"] = state.asked(trial.item) if trial.item.ask_if.item in state.answers else None
        entries.append(entry)
    return {"format": FORMAT, "study": {"name": study.name, "title": study_title(study), "version": study.version},
            "participant_id": pid, "session": int(session), "attempt": int(attempt), "texts": session_texts(study),
            "break_every": study.break_every or None, "progress": bool(study.progress),
            "blocks": blocks(study, planned), "trials": entries, "confirmed": sorted(int(k) for k in confirmed)}
