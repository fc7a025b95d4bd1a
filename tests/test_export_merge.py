"""Exports a lab can merge (issue 20): every code comes from what the study defines, never
from who took part, so two exports of one study made from different participants carry
the same value labels; the .sav and the wide CSV hold the validation answers and every
post-session item; a text longer than SPSS holds is split, with a warning line; and every
row, and the file, says whether its participants are simulated. Through the command line,
on a small built additivity study with a post-session block and on a questionnaire."""
import json
import shutil
from pathlib import Path

import pandas as pd
import pyreadstat
import pytest
import yaml

from consent.registry import GENDERS
from studies.cli import main

from .conftest import ROOT, run_cli

CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())
STUDY = {"study": "add", "seed": 1, "cycles_per_class": 4, "neutral": "neutral",
         "classes": {c: {"walker": {"style": c, "actors": 1, "trials": 2, "cycles": 3}}
                     for c in ("neutral", "happy", "sad")},
         "display": {"width": 160, "height": 120, "dot_radius": 2, "line_width": 1}, "consent_values": CONSENT,
         "post_session": [{"name": "debrief", "type": "questionnaire", "items": [
             {"id": "looked_at", "type": "choice", "question": "What did you mostly look at?",
              "choices": ["head", "torso", "arms", "legs", "the whole body"]},
             {"id": "easy", "type": "agreement", "question": "Rating the walks was easy."},
             {"id": "comments", "type": "free_text", "question": "Any comments? (optional)"}]}]}
VALIDATION = ["validation_happy", "validation_neutral", "validation_sad"]
ITEMS = ["looked_at", "easy"]


def affectlab(*args, code=0) -> str:
    """Run the command as a user would (in this process: ``run_cli``); returns its standard output."""
    done = run_cli(*args)
    assert done.returncode == code, done.stderr
    return done.stdout


@pytest.fixture(scope="module")
def groups(tmp_path_factory):
    """One built study and two groups of simulated participants: one (all male) and four
    (female and male), so the genders given differ between the two data folders; each
    exported as .sav and wide CSV."""
    root = tmp_path_factory.mktemp("merge")
    (root / "study.yaml").write_text(yaml.safe_dump(STUDY))
    assert main(["additivity", "build", str(root / "study.yaml"), "-o", str(root / "built"), "--quiet"]) == 0
    for name, n, seed in (("one", 1, 1), ("four", 4, 2)):
        assert main(["additivity", "simulate", str(root / "built"), "--participants", str(n), "--seed", str(seed),
                     "-o", str(root / name)]) == 0
        affectlab("additivity", "export", root / name, "-o", root / f"{name}.sav")
        affectlab("additivity", "export", root / name, "-o", root / f"{name}.csv", "--format", "wide")
    return root


@pytest.fixture(scope="module")
def edited(groups):
    """The four participants' data with typed comments: P002's a formula, P001's longer
    than an SPSS string; and a question longer than an SPSS label; exported with
    ``--free-text`` as .sav (its output kept) and wide CSV."""
    data = groups / "edited"
    shutil.copytree(groups / "four", data)
    for tsv in data.glob("sub-*/ses-*/beh/*_beh.tsv"):
        answer = {"P001": LONG_ANSWER, "P002": FORMULA}.get(tsv.parts[-4][4:], "")
        lines = tsv.read_text(encoding="utf-8").split("\n")
        header = lines[0].split("\t")
        for k, line in enumerate(lines):
            cells = line.split("\t")
            if answer and len(cells) == len(header) and cells[header.index("item_id")] == "comments":
                cells[header.index("text_answer")] = answer
                lines[k] = "\t".join(cells)
        tsv.write_text("\n".join(lines), encoding="utf-8")
        sidecar = tsv.with_suffix(".json")
        doc = json.loads(sidecar.read_text())
        doc["SessionInfo"]["items"]["easy"]["question"] = LONG_QUESTION
        sidecar.write_text(json.dumps(doc))
    out = affectlab("additivity", "export", data, "-o", groups / "edited.sav", "--free-text")
    affectlab("additivity", "export", data, "-o", groups / "edited.csv", "--format", "wide", "--free-text")
    return data, out


LONG_ANSWER = "é" * 20000 + "the end"                    # 40007 bytes: over SPSS's 32767
LONG_QUESTION = "How easy was it? " * 20                   # 340 bytes: over a variable label's 256
FORMULA = '=HYPERLINK("http://x","y")'


def genders(data: Path) -> set:
    return set(pd.read_csv(data / "participants.tsv", sep="\t")["gender"])


def session_rows(data: Path, pid: str) -> pd.DataFrame:
    tsv = next((data / f"sub-{pid}").glob("ses-*/beh/*_beh.tsv"))
    return pd.read_csv(tsv, sep="\t", dtype=str, keep_default_na=False)


def test_two_groups_of_one_study_get_the_same_value_labels(groups):
    assert genders(groups / "one") != genders(groups / "four")         # who took part differs
    one, four = (pyreadstat.read_sav(groups / f"{name}.sav", metadataonly=True)[1].variable_value_labels
                 for name in ("one", "four"))
    assert set(one) == set(four) >= {"gender", "included", "simulated", *VALIDATION, "looked_at"}
    for variable in one:
        assert one[variable] == four[variable], variable
    # the codes are the study's: the participant field's allowed genders, the choices as defined
    assert one["gender"] == {float(k + 1): g for k, g in enumerate(GENDERS)}
    assert one["looked_at"] == {1.0: "head", 2.0: "torso", 3.0: "arms", 4.0: "legs", 5.0: "the whole body"}
    assert one["validation_sad"] == {1.0: "happy", 2.0: "neutral", 3.0: "sad"}   # the built block's order
    codebooks = [pd.read_csv(groups / f"{name}.codebook.csv", dtype=str, keep_default_na=False).query("code != ''")
                 [["variable", "code", "label"]].reset_index(drop=True) for name in ("one", "four")]
    pd.testing.assert_frame_equal(*codebooks)


def test_sav_and_wide_csv_hold_the_validation_answers_and_every_post_session_item(groups, edited):
    data, _ = edited
    for name in ("four", "edited"):   # without and with --free-text
        sav, meta = pyreadstat.read_sav(groups / f"{name}.sav")
        wide = pd.read_csv(groups / f"{name}.csv", dtype={"participant_id": str}, keep_default_na=False)
        for table in (sav, wide):
            assert set(VALIDATION + ITEMS + (["comments"] if name == "edited" else [])) <= set(table.columns)
        sav, wide = sav.set_index("participant_id"), wide.set_index("participant_id")
        for pid in sav.index:   # each cell is the participant's answer in the session file
            rows = session_rows(data, pid)
            shown = rows[rows["question_type"] == "choice"]
            for cls, named in zip(shown["class"], shown["response"]):
                for table in (sav, wide):
                    code = float(table.loc[pid, f"validation_{cls}"])
                    assert meta.variable_value_labels[f"validation_{cls}"][code] == named
            chosen = rows.loc[rows["item_id"] == "looked_at", "response"].item()
            assert meta.variable_value_labels["looked_at"][sav.loc[pid, "looked_at"]] == chosen
            assert float(wide.loc[pid, "easy"]) == float(rows.loc[rows["item_id"] == "easy", "response"].item())
    assert meta.column_names_to_labels["looked_at"] == "What did you mostly look at?"
    assert wide.loc["P002", "comments"] == "'" + FORMULA                # escaped in the CSV
    assert sav.loc["P002", "comments"] == FORMULA                       # as typed in the SPSS file


def test_a_text_longer_than_spss_holds_is_split_with_one_warning_line(groups, edited):
    _, out = edited
    warnings = [line for line in out.splitlines() if line.startswith("warning:")]
    assert len(warnings) == 2, out
    assert warnings[0].startswith("warning: comments: an answer of 40007 bytes") and "32767" in warnings[0] \
        and "comments_2" in warnings[0]
    assert warnings[1].startswith("warning: label of easy: 340 bytes") and "(256)" in warnings[1]
    sav, meta = pyreadstat.read_sav(groups / "edited.sav")
    sav = sav.set_index("participant_id")
    assert sav.loc["P001", "comments"] + sav.loc["P001", "comments_2"] == LONG_ANSWER      # nothing cut
    assert all(len(sav.loc["P001", c].encode()) <= 32767 for c in ("comments", "comments_2"))
    assert sav.loc["P003", "comments_2"] == ""
    label = meta.column_names_to_labels["easy"]
    assert len(label.encode()) <= 256 and label.endswith("...") and LONG_QUESTION.startswith(label[:-3])
    assert " ".join(meta.notes).split(":", 1)[1].split() == LONG_QUESTION.split()  # the whole text, in documents
    wide = pd.read_csv(groups / "edited.csv", dtype={"participant_id": str}, keep_default_na=False)
    assert wide.set_index("participant_id").loc["P001", "comments"] == LONG_ANSWER   # a CSV holds it whole


def test_every_row_and_the_file_say_the_participants_are_simulated(groups, tmp_path):
    affectlab("additivity", "export", groups / "four", "-o", tmp_path / "l.csv")
    sav, meta = pyreadstat.read_sav(groups / "four.sav")
    assert sav["simulated"].tolist() == [1.0] * 4 and meta.variable_value_labels["simulated"][1.0].startswith(
        "simulated")
    assert meta.file_label.startswith("SYNTHETIC")
    assert pd.read_csv(groups / "four.csv")["simulated"].tolist() == [1] * 4
    assert set(pd.read_csv(tmp_path / "l.csv")["simulated"]) == {1}                # every rating row
    codebook = pd.read_csv(groups / "four.codebook.csv", dtype=str, keep_default_na=False)
    assert codebook.loc[0, "variable"] == "(file)" and codebook.loc[0, "question"].startswith("SYNTHETIC")
    # a folder where one session does not say it is simulated: per participant, not per folder
    data = tmp_path / "mixed"
    shutil.copytree(groups / "four", data)
    sidecar = next(data.glob("sub-P003/ses-*/beh/*_beh.json"))
    doc = json.loads(sidecar.read_text())
    del doc["SessionInfo"]["synthetic"]
    sidecar.write_text(json.dumps(doc))
    # in a dataset named SYNTHETIC every participant is simulated (the one rule of consent.provenance)
    affectlab("additivity", "export", data, "-o", tmp_path / "n.sav")
    assert pyreadstat.read_sav(tmp_path / "n.sav")[0]["simulated"].tolist() == [1.0] * 4
    described = data / "dataset_description.json"
    described.write_text(json.dumps({**json.loads(described.read_text()), "Name": "add"}))
    affectlab("additivity", "export", data, "-o", tmp_path / "m.sav")
    sav, meta = pyreadstat.read_sav(tmp_path / "m.sav")
    assert dict(zip(sav["participant_id"], sav["simulated"])) == {"P001": 1, "P002": 1, "P003": 0, "P004": 1}
    assert meta.file_label.startswith("MIXED: 3 of 4")


def test_questionnaire_groups_and_simulated_are_coded_by_the_study(tmp_path):
    items = [{"id": "animation", "type": "choice", "question": "Experience in animation?", "choices": ["yes", "no"],
              "sets_group": {"yes": "experienced", "no": "naive"}},
             {"id": "r", "type": "rating", "question": "Rate", "scale": {"min": 1, "max": 7}}]
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(
        {"study": "groups", "seed": 3, "consent_values": CONSENT,
         "blocks": [{"name": "background", "type": "questionnaire", "items": items}]}, sort_keys=False))
    maps = []
    for n, seed in ((1, 1), (6, 2)):
        assert main(["questionnaire", "simulate", str(tmp_path), "--participants", str(n), "--seed", str(seed),
                     "-o", str(tmp_path / f"d{n}")]) == 0
        affectlab("questionnaire", "export", tmp_path / f"d{n}", "-o", tmp_path / f"{n}.sav")
        sav, meta = pyreadstat.read_sav(tmp_path / f"{n}.sav")
        assert set(sav["simulated"]) == {1.0} and meta.file_label.startswith("SYNTHETIC")
        maps.append((meta.variable_value_labels, set(sav["group"].map(meta.variable_value_labels["group"]))))
    (one, one_groups), (six, six_groups) = maps
    assert one_groups != six_groups                                  # who took part differs
    assert one == six and one["group"] == {1.0: "experienced", 2.0: "naive", 3.0: "all"}
