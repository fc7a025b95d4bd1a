"""Simulated participants for tests and planning.

An observer perceives a stimulus's affect as ``min(sum of its regions' weights, ceiling)
- C`` for multi-region stimuli (the thesis's model, Eq. 5.2, with a known offset C), 0 for
the neutral walk and 1 for the full one; the rating is that intensity on the scale plus
Gaussian noise, rounded and clipped. With probability ``p_fail_validation`` the observer
names a wrong class in one validation trial (and so is excluded by the analysis).

:func:`simulate_sessions` writes session files in exactly the runner's format without a
window; :func:`autopilot_plan` turns the same observer into key presses for the real
PsychoPy session.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from datetime import datetime, timedelta, timezone
from pathlib import Path

import numpy as np

import motion_core
from consent.registry import StudyRegistry
from motion_core.storage import append_line
from studies.config import load_study
from studies.datafiles import SessionWriter, session_paths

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

    def class_model(self, cls: str):
        spec = self.classes.get(cls, {"weights": {r: 0.3 for r in "HTAL"}, "offset": 0.1})
        return spec["weights"], float(spec["offset"])

    def intensity(self, cls: str, condition: str, weights=None) -> float:
        w, offset = self.class_model(cls)
        w = weights or w
        if condition == "neutral":
            return 0.0
        if condition == "full":
            return 1.0
        total = min(sum(w[r] for r in condition), self.ceiling)
        return total - (offset if len(condition) > 1 else 0.0)


def _participant_weights(model, classes, rng):
    return {c: {r: max(0.0, v + model.participant_sd * rng.standard_normal())
                for r, v in model.class_model(c)[0].items()} for c in classes}


def observer_answers(model: ObserverModel, study, pid: str, session: int, rng) -> dict:
    """Trial index -> answer key, for every trial of the session."""
    weights = _participant_weights(model, study.classes, rng)
    fail = rng.random() < model.p_fail_validation
    answers, failed = {}, False
    for trial in study.trials(pid, session):
        block = next(b for b in study.blocks if b.name == trial["block"])
        stim = trial["stimulus"]
        if block.type == "choice":
            truth = choice = stim.cls
            if fail and not failed:
                choice = next(c for c in block.choices if c != truth)
                failed = True
            answers[trial["trial_index"]] = str(block.choices.index(choice) + 1)
        else:
            lo, hi = block.scale.min, block.scale.max
            level = model.intensity(stim.cls, stim.condition, weights[stim.cls])
            rating = int(np.clip(np.round(lo + (hi - lo) * level + model.noise * rng.standard_normal()), lo, hi))
            answers[trial["trial_index"]] = str(rating)
    return answers


def autopilot_plan(model: ObserverModel, study_path, pid: str, session: int = 1, *, seed: int = 0,
                   age: int = 30, gender: str = "female") -> dict:
    """An autopilot plan that answers the real session as the observer would."""
    study = load_study(study_path)
    rng = np.random.default_rng([seed, int.from_bytes(pid.encode(), "little") % (2 ** 32)])
    answers = observer_answers(model, study, pid, session, rng)
    return {"consent": "agree", "fields": {"gender": gender, "age": str(age)},
            "responses": {str(k): v for k, v in answers.items()}, "delay_s": 0.02}


def simulate_sessions(study_path, n_participants: int, data_dir, *, model=ObserverModel(),
                      seed: int = 0, progress: bool = False, answers=None) -> list[str]:
    """Write ``n_participants`` simulated sessions (files in the runner's format) to
    ``data_dir``; returns their ids. The dataset says it is SYNTHETIC.

    ``answers(model, study, pid, session, rng)`` gives each trial's answer key; the default
    is this module's additivity observer (:func:`observer_answers`)."""
    answers_of = answers or observer_answers
    from tqdm import tqdm

    from motion_core._checks import check_int

    n_participants = check_int("participants", n_participants, minimum=1)
    study = load_study(study_path)
    registry = StudyRegistry(data_dir, study=f"{study.name} (SYNTHETIC simulated participants)")
    registry.ensure_dataset()
    rng = np.random.default_rng(seed)
    ids = []
    start = datetime(2026, 1, 1, tzinfo=timezone.utc)
    for _ in tqdm(range(n_participants), desc="simulated participants", unit="participant", disable=not progress):
        pid = registry.next_id()
        append_line(Path(data_dir) / "participants.tsv",
                    f"{pid}\t{int(rng.integers(18, 60))}\t{rng.choice(['female', 'male'])}")
        answers = answers_of(model, study, pid, 1, rng)
        tsv, sidecar = session_paths(data_dir, pid, 1, study.name)
        writer = SessionWriter.create(tsv, sidecar, {"study": study.name, "participant_id": pid, "session": 1,
                                                     "seed": study.seed, "synthetic": True,
                                                     "observer_model": json.loads(json.dumps(model.__dict__))})
        t = start
        for trial in study.trials(pid, 1):
            block = next(b for b in study.blocks if b.name == trial["block"])
            stim, key = trial["stimulus"], answers[trial["trial_index"]]
            rt = float(rng.lognormal(np.log(2.5), 0.4))
            response = block.choices[int(key) - 1] if block.type == "choice" else int(key)
            writer.write_row({"participant_id": pid, "session": 1, "attempt": 1, "block": block.name,
                              "trial_index": trial["trial_index"], "stimulus_id": stim.id, "class": stim.cls,
                              "condition": stim.condition or "n/a", "regions": stim.regions or "n/a",
                              "question_type": block.type, "response": response, "response_key": key,
                              "rt_s": f"{rt:.4f}", "first_rt_s": f"{rt * 0.8:.4f}", "changes": 0,
                              "loops_seen": int(rt), "onset_utc": t.isoformat(),
                              "confirmed_utc": (t + timedelta(seconds=rt)).isoformat(),
                              "frame_interval_mean_ms": "n/a", "frame_interval_sd_ms": "n/a", "dropped_frames": "n/a",
                              "seed": study.seed, "software_version": motion_core.__version__})
            t += timedelta(seconds=rt + 1)
        writer.close()
        ids.append(pid)
    return ids


def simulate_ratings(model: ObserverModel, classes, combinations, n_participants: int, rng, *,
                     scale=(1, 7)):
    """The same observer, straight to a tidy ratings table (no files): one row per
    participant, class and condition (neutral, full and every combination), as
    :func:`analysis.additivity.from_sessions` returns. For fast planning and recovery
    studies."""
    import pandas as pd

    lo, hi = scale
    rows = []
    for k in range(n_participants):
        pid = f"S{k:04d}"
        weights = _participant_weights(model, classes, rng)
        for cls in classes:
            for cond in ("neutral", "full", *combinations):
                level = model.intensity(cls, cond, weights[cls])
                rating = int(np.clip(np.round(lo + (hi - lo) * level + model.noise * rng.standard_normal()), lo, hi))
                rows.append({"participant_id": pid, "class": cls, "condition": cond, "rating": rating})
    return pd.DataFrame(rows)
