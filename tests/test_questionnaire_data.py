"""Questionnaire answers as data: choice labels survive simulate -> analyze -> export as
written (only BIDS's ``n/a`` is missing), SPSS codes follow the study definition, the
export format follows the file's extension, simulate refuses another type's study, and
the console and error texts say what they mean."""
import json

import pandas as pd
import pytest
import yaml

from analysis.questionnaire_report import analyze_questionnaire
from analysis.sessions import load_sessions
from motion_core.errors import ConfigError
from studies.cli import main
from studies.config import validate_study
from studies.questionnaire.simulate import COMMENTS, simulate_sessions

from .conftest import ROOT

CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())
LABELS = ["NA", "None", "01", "1", "true", "-2"]     # pandas would read these as missing, numbers or booleans


def spec(choices=LABELS, ratings=0):
    items = [{"id": "odd", "type": "choice", "question": "Pick one", "choices": list(choices)},
             {"id": "level", "type": "choice", "question": "Level?", "choices": ["professional", "experienced",
                                                                                "working knowledge", "beginner"]},
             {"id": "r", "type": "rating", "question": "Rate", "scale": {"min": 1, "max": 7}},
             {"id": "years", "type": "number", "question": "Years?", "min": 0, "max": 60},
             {"id": "note", "type": "free_text", "question": "Comments?"}]
    items += [{"id": f"e{k}", "type": "rating", "question": f"Element {k}?"} for k in range(ratings)]
    return {"study": "labels", "seed": 3, "consent_values": CONSENT,
            "blocks": [{"name": "background", "type": "questionnaire", "items": items}]}


@pytest.fixture(scope="module")
def answered(tmp_path_factory):
    out = tmp_path_factory.mktemp("labels")
    (out / "study.yaml").write_text(yaml.safe_dump(spec()))
    simulate_sessions(out / "study.yaml", 30, out / "data", seed=1)
    return out


def test_every_choice_label_survives_reading_and_analysis(answered, tmp_path):
    trials = load_sessions(answered / "data")
    odd = trials[trials["item_id"] == "odd"]["response"]
    assert len(odd) == 30 and odd.notna().all() and set(odd) <= set(LABELS)
    assert {"01", "1"} <= set(odd) and {"NA", "None"} <= set(odd)          # neither merged nor missing
    assert pd.api.types.is_numeric_dtype(trials["rt_s"])                   # other columns stay numbers
    result = analyze_questionnaire(answered / "data", tmp_path / "r")
    counts = result.choices[result.choices["item_id"] == "odd"]
    assert counts["n"].sum() == 30 and set(counts["answer"]) <= set(LABELS)
    assert abs(counts["percent"].sum() - 100) < 1e-9
    written = pd.read_csv(tmp_path / "r" / "choices.csv", dtype=str, keep_default_na=False)
    assert set(written[written["item_id"] == "odd"]["answer"]) == set(counts["answer"])   # "-2", not "-2.0"
    numbers = result.data.answers.query("item_id == 'years'")["value"]
    assert numbers.notna().all() and pd.api.types.is_float_dtype(numbers)


@pytest.mark.parametrize("label, message", [
    ("n/a", r"choices\[2\]: 'n/a' cannot be a choice: it is the missing-value marker"),
    ("", r"choices\[2\]: a choice needs a label"),
    ("a\tb", r"choices\[2\]: a choice cannot hold a tab"),
])
def test_a_choice_that_cannot_be_recorded_as_written_is_refused(tmp_path, label, message):
    with pytest.raises(ConfigError, match=message):
        validate_study(spec(["NA", "None", label]), base=tmp_path)
