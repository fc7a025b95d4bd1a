"""BIDS for every study type's data, simulated or real (issue 20): the official validator
(bids-validator 1.x, installed by scripts/setup.sh) reports no error on a simulated data
folder of each study type (additivity, style, recognition, questionnaire), each built
small from its shipped example on the synthetic walker and answered through the CLI, nor
on a real PsychoPy session whose optional comment was left empty. An empty typed answer
is written as BIDS's n/a, never an empty cell, and read back as empty text, apart from
the n/a of rows that have no typed answer."""
from __future__ import annotations

import json
import shutil
import subprocess

import pytest
import yaml

from analysis.questionnaire.answers import from_sessions, typed_answers
from analysis.sessions import load_sessions
from studies.datafiles import read_rows

from .conftest import ROOT, run_cli
from .test_questionnaire_session import KEYS, _session, folder  # noqa: F401 (fixtures: a real item study)
from .test_session_flow import stimuli  # noqa: F401 (a fixture: the videos, or a skip without a display)

EXAMPLES = ROOT / "studies"
WALKER = {"actors": 1, "trials": 1, "cycles": 4, "fps": 30}
SMALL_DISPLAY = {"width": 160, "height": 120}

pytestmark = pytest.mark.skipif(not shutil.which("bids-validator"),
                                reason="bids-validator (npm, 1.x) not installed: scripts/setup.sh installs it as root")


def example(kind: str, name: str) -> dict:
    return yaml.safe_load((EXAMPLES / kind / "examples" / name).read_text(encoding="utf-8"))


def small_walkers(spec: dict, key: str) -> None:
    for entry in spec[key].values():
        entry["walker"].update(WALKER)


def simulate(kind: str, spec: dict, build, tmp_path_factory, participants: int = 2):
    """Build ``spec`` with ``build(path, out)`` and simulate ``participants`` through the CLI;
    returns the data folder."""
    base = tmp_path_factory.mktemp(kind)
    (base / "spec.yaml").write_text(yaml.safe_dump(spec, allow_unicode=True), encoding="utf-8")
    build(base / "spec.yaml", base / "study")
    proc = run_cli(kind, "simulate", base / "study", "--participants", participants, "-o", base / "data",
                   "--seed", "3")
    assert proc.returncode == 0, proc.stderr
    return base / "data"


def bids_errors(data) -> list:
    proc = subprocess.run(["bids-validator", str(data), "--json", "--ignoreNiftiHeaders"], capture_output=True,
                          text=True, timeout=300)
    report = json.loads(proc.stdout)
    return [(e["key"], e.get("reason"), [f.get("evidence") for f in e.get("files", [])][:2])
            for e in report["issues"]["errors"]]


@pytest.fixture(scope="module")
def additivity_data(tmp_path_factory):
    from studies.additivity.build import build_study
    from studies.additivity.config import load_additivity

    spec = example("additivity", "synthetic.yaml")   # with a post-session free-text comment
    small_walkers(spec, "classes")
    spec.update(cycles_per_class=3, display=SMALL_DISPLAY)
    return simulate("additivity", spec, lambda p, out: build_study(load_additivity(p), out, progress=False),
                    tmp_path_factory)


@pytest.fixture(scope="module")
def style_data(tmp_path_factory):
    from studies.style.build import build_style_study
    from studies.style.config import load_style_study

    spec = example("style", "synthesis.yaml")
    spec["neutral"]["walker"].update(WALKER)
    spec.update(cycles_per_class=4, themes=["happy", "sad"], k=[1, 4], w=[0.7, 1.3], display=SMALL_DISPLAY)
    return simulate("style", spec, lambda p, out: build_style_study(load_style_study(p), out, progress=False),
                    tmp_path_factory)


@pytest.fixture(scope="module")
def recognition_data(tmp_path_factory):
    from studies.recognition.build import build_recognition_study
    from studies.recognition.config import load_recognition_study

    spec = example("recognition", "translation_study.yaml")
    spec["styles"] = {s: spec["styles"][s] for s in ("happy", "sad")}
    spec["neutral"]["walker"].update(WALKER, trials=2)
    for entry in spec["styles"].values():
        entry["walker"].update(WALKER, actors=2)
    spec.update(cycles_per_class=6, targets=1, originals=1, display=SMALL_DISPLAY)
    return simulate("recognition", spec, lambda p, out: build_recognition_study(
        load_recognition_study(p), out, progress=False), tmp_path_factory)


@pytest.fixture(scope="module")
def questionnaire_data(tmp_path_factory):
    from studies.questionnaire.build import build_questionnaire
    from studies.questionnaire.config import load_questionnaire

    spec = example("questionnaire", "perceptual_validity.yaml")   # ends with an optional comment
    return simulate("questionnaire", spec, lambda p, out: build_questionnaire(load_questionnaire(p), out,
                                                                               progress=False), tmp_path_factory, 3)


@pytest.mark.parametrize("data", ["additivity_data", "style_data", "recognition_data", "questionnaire_data"])
def test_the_validator_finds_no_error_in_simulated_data_of_every_study_type(data, request):
    folder = request.getfixturevalue(data)
    assert list(folder.glob("sub-*/ses-*/beh/*_beh.tsv")), "no session was simulated"
    assert bids_errors(folder) == []


@pytest.mark.parametrize("data", ["additivity_data", "questionnaire_data"])
def test_an_empty_comment_is_written_as_n_a_and_read_as_empty_text(data, request):
    folder = request.getfixturevalue(data)
    rows = [r for tsv in sorted(folder.glob("sub-*/ses-*/beh/*_beh.tsv")) for r in read_rows(tsv)]
    assert all(value != "" for r in rows for value in r.values()), "an empty cell"
    comments = [r for r in rows if r["question_type"] == "item_free_text"]
    assert comments and all(r["text_answer"] == "n/a" for r in comments)   # simulated comments are left empty
    trials = load_sessions(folder)
    typed = trials["question_type"].isin(["item_text", "item_free_text"])
    assert (trials.loc[typed & trials["item_id"].eq("comments"), "text_answer"] == "").all()
    assert trials.loc[~typed, "text_answer"].isna().all()   # no typed answer: missing, not empty
    assert typed_answers(from_sessions(trials)).query("item_id == 'comments'").empty


def test_a_real_session_with_an_empty_comment_is_valid_bids(folder, tmp_path, monkeypatch):  # noqa: F811
    rows, _ = _session(folder, tmp_path, monkeypatch, responses={**KEYS, "10": ""})
    assert rows["comments"]["text_answer"] == "n/a" and rows["programme"]["text_answer"] == KEYS["6"]
    assert bids_errors(tmp_path / "data") == []
    trials = load_sessions(tmp_path / "data")
    assert trials.set_index("item_id").loc["comments", "text_answer"] == ""
