"""Questionnaire answers as data: choice labels survive simulate -> analyze -> export as
written (only BIDS's ``n/a`` is missing), SPSS codes follow the study definition, the
export format follows the file's extension, simulate refuses another type's study, and
the console and error texts say what they mean."""
import json

import pandas as pd
import pytest
import yaml

from analysis.questionnaire.report import compute_questionnaire
from analysis.reporting import report_analysis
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
    result = report_analysis(answered / "data", tmp_path / "r", compute_questionnaire)
    counts = result.choices[result.choices["item_id"] == "odd"]
    assert counts["n"].sum() == 30 and set(counts["answer"]) <= set(LABELS)
    assert abs(counts["percent"].sum() - 100) < 1e-9
    written = pd.read_csv(tmp_path / "r" / "choices.csv", dtype=str, keep_default_na=False)
    assert set(written[written["item_id"] == "odd"]["answer"]) == set(counts["answer"])   # "-2", not "-2.0"
    numbers = result.data.answers.query("item_id == 'years'")["value"]
    assert numbers.notna().all() and pd.api.types.is_float_dtype(numbers)


def test_labels_round_trip_through_every_export_and_codes_follow_the_definition(answered, tmp_path, capsys):
    import pyreadstat

    data = answered / "data"
    assert main(["questionnaire", "export", str(data), "-o", str(tmp_path / "long.csv")]) == 0
    long = pd.read_csv(tmp_path / "long.csv", dtype=str, keep_default_na=False)
    given = load_sessions(data).query("item_id == 'odd'").set_index("participant_id")["response"]
    assert long.query("item_id == 'odd'").set_index("participant_id")["response"].to_dict() == given.to_dict()

    assert main(["questionnaire", "export", str(data), "-o", str(tmp_path / "wide.csv"), "--format", "wide"]) == 0
    out = capsys.readouterr().out
    assert "codebook" in out and "wide.codebook.csv" in out
    wide = pd.read_csv(tmp_path / "wide.csv", dtype={"participant_id": str}).set_index("participant_id")
    book = pd.read_csv(tmp_path / "wide.codebook.csv", dtype=str, keep_default_na=False)
    odd = book[book["variable"] == "odd"]
    assert odd["label"].tolist() == LABELS and odd["code"].tolist() == ["1", "2", "3", "4", "5", "6"]
    assert set(odd["measure"]) == {"nominal"} and set(odd["question"]) == {"Pick one"}
    decode = dict(zip(odd["code"].astype(float), odd["label"]))
    assert wide["odd"].map(decode).to_dict() == given.to_dict()
    assert book[book["variable"] == "r"]["measure"].tolist() == ["ordinal"]

    assert main(["questionnaire", "export", str(data), "-o", str(tmp_path / "x.sav")]) == 0   # sav by extension
    sav, meta = pyreadstat.read_sav(tmp_path / "x.sav")
    assert meta.variable_value_labels["odd"] == {float(k + 1): label for k, label in enumerate(LABELS)}
    assert sav.set_index("participant_id")["odd"].map(meta.variable_value_labels["odd"]).to_dict() == given.to_dict()
    level = meta.variable_value_labels["level"]
    assert level == {1.0: "professional", 2.0: "experienced", 3.0: "working knowledge", 4.0: "beginner"}
    assert meta.variable_measure["odd"] == "nominal" and meta.variable_measure["level"] == "nominal"
    assert meta.variable_measure["r"] == "ordinal" and meta.variable_measure["years"] == "scale"


def test_codes_do_not_depend_on_which_answers_were_given(tmp_path):
    """Two datasets whose respondents picked different levels code them alike."""
    import pyreadstat

    (tmp_path / "study.yaml").write_text(yaml.safe_dump(spec()))
    maps = []
    for seed in (1, 2):
        simulate_sessions(tmp_path / "study.yaml", 2, tmp_path / f"d{seed}", seed=seed)
        assert main(["questionnaire", "export", str(tmp_path / f"d{seed}"), "-o", str(tmp_path / f"{seed}.sav")]) == 0
        maps.append(pyreadstat.read_sav(tmp_path / f"{seed}.sav")[1].variable_value_labels["level"])
    assert maps[0] == maps[1] and len(maps[0]) == 4


@pytest.mark.parametrize("label, message", [
    ("n/a", r"choices\[2\]: 'n/a' cannot be a choice: it is the missing-value marker"),
    ("", r"choices\[2\]: a choice needs a label"),
    ("a\tb", r"choices\[2\]: a choice cannot hold a tab"),
])
def test_a_choice_that_cannot_be_recorded_as_written_is_refused(tmp_path, label, message):
    with pytest.raises(ConfigError, match=message):
        validate_study(spec(["NA", "None", label]), base=tmp_path)


def test_the_format_follows_the_extension_and_a_conflict_is_refused(answered, tmp_path, capsys):
    import pyreadstat

    data = str(answered / "data")
    assert main(["questionnaire", "export", data, "-o", str(tmp_path / "a.csv"), "--format", "sav"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--format sav writes an SPSS file" in err and "a.csv" in err
    assert main(["questionnaire", "export", data, "-o", str(tmp_path / "b.sav"), "--format", "wide"]) == 2
    assert "name a .csv file" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())                                    # nothing written
    assert main(["questionnaire", "export", data, "-o", str(tmp_path / "c.sav")]) == 0
    pyreadstat.read_sav(tmp_path / "c.sav")                               # a real SPSS file
    assert main(["questionnaire", "export", data, "-o", str(tmp_path / "d.csv")]) == 0
    assert "item_id" in (tmp_path / "d.csv").read_text().splitlines()[0]  # the long table


def test_a_failed_sav_write_is_one_storage_error(answered, tmp_path, capsys, monkeypatch):
    import pyreadstat

    def fail(*args, **kwargs):
        raise pyreadstat.PyreadstatError("File cannot be written: Read-only file system")

    monkeypatch.setattr(pyreadstat, "write_sav", fail)
    assert main(["questionnaire", "export", str(answered / "data"), "-o", str(tmp_path / "x.sav")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "StorageError" in err and "x.sav" in err and "Read-only" in err
    assert not list(tmp_path.iterdir())                                    # no temporary file left


def test_simulate_refuses_a_study_of_another_type_before_writing(tmp_path, capsys):
    study = tmp_path / "q.yaml"
    study.write_text(yaml.safe_dump(spec()))
    assert main(["questionnaire", "build", str(study), "-o", str(tmp_path / "built"), "--quiet"]) == 0
    assert main(["recognition", "simulate", str(tmp_path / "built"), "-o", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "is a questionnaire study; use 'affectlab questionnaire simulate'" in err
    assert not (tmp_path / "x").exists()
    text = (tmp_path / "built" / "study.yaml").read_text()
    (tmp_path / "built" / "study.yaml").write_text(text.replace("'affectlab questionnaire build'",
                                                                "'affectlab recognition build' (Table 8.2)", 1))
    assert main(["questionnaire", "simulate", str(tmp_path / "built"), "-o", str(tmp_path / "y")]) == 2
    assert "is a recognition study; use 'affectlab recognition simulate'" in capsys.readouterr().err
    assert not (tmp_path / "y").exists()


def test_the_console_says_when_p_is_greenhouse_geisser_corrected_and_counts_read_as_words(tmp_path, capsys):
    study = tmp_path / "q.yaml"
    study.write_text(yaml.safe_dump(spec(ratings=5)))
    assert main(["questionnaire", "build", str(study), "-o", str(tmp_path / "built")]) == 0
    assert "built 1 block, 0 rendered cases and 0 media files" in capsys.readouterr().out
    assert main(["questionnaire", "simulate", str(tmp_path / "built"), "--participants", "1", "-o",
                 str(tmp_path / "one")]) == 0
    assert "simulated 1 respondent into" in capsys.readouterr().out
    assert main(["questionnaire", "simulate", str(tmp_path / "built"), "--participants", "3", "-o",
                 str(tmp_path / "d")]) == 0
    assert main(["questionnaire", "analyze", str(tmp_path / "d"), "-o", str(tmp_path / "r")]) == 0
    out = capsys.readouterr().out
    line = next(x for x in out.splitlines() if "repeated-measures" in x and ", all," in x)
    assert "(Greenhouse-Geisser, ε = " in line and "; uncorrected p = " in line


def test_simulated_comments_are_generic():
    assert all(c.startswith("(") and "simul" in c for c in COMMENTS)


def test_schema_errors_say_in_words_what_is_allowed_and_list_every_problem(tmp_path):
    s = spec()
    s["blocks"][0]["items"][2]["group"] = "bad/group!"
    s["blocks"][0]["items"][0]["choices"][0] = 5
    s["blocks"][0]["items"][4]["max_length"] = -1
    with pytest.raises(ConfigError) as info:
        validate_study(s, base=tmp_path)
    text = str(info.value)
    assert "choices[0]" in text and "(and 2 more problems: " in text
    assert "items[2].group: must be 1 to 64 letters, digits, spaces" in text and "pattern" not in text
    assert "items[4].max_length" in text
