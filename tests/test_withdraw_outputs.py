"""Withdrawal reaches every output that holds the participant (issue 20, first three rows):
reports of every study type (with --free-text and a --csv analysis), typed_answers.csv,
every export format, a report folder with a tab in its name, the old registry, and
symbolic links planted in an output. Through the command line, on simulated sessions."""
import copy
import csv
import json
import subprocess
import sys
from pathlib import Path

import pyreadstat
import pytest
import yaml

from .conftest import ROOT, run_cli

LEGACY_REPORTS = "derivatives/affectlab_reports.tsv"    # the registry earlier versions wrote
CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())
COMMENT = "my left knee hurts since the fall Zq7"      # the withdrawn participant's typed text


@pytest.fixture
def ok(cli):
    def run(*args):
        proc = cli(*args)
        assert proc.returncode == 0, proc.stderr
        return proc
    return run


def type_comment(data: Path, pid: str, text: str = COMMENT) -> None:
    """Put ``text`` as ``pid``'s answer to the free-text items, as a real session writes it
    (simulated respondents leave comments empty or generic)."""
    tsv = next((data / f"sub-{pid}").rglob("*_beh.tsv"))
    lines = tsv.read_text(encoding="utf-8").split("\n")
    header = lines[0].split("\t")
    kind, answer = header.index("question_type"), header.index("text_answer")
    out = [lines[0]]
    for line in lines[1:]:
        cells = line.split("\t")
        if len(cells) > kind and cells[kind] == "item_free_text":
            cells[answer] = text
        out.append("\t".join(cells))
    tsv.write_text("\n".join(out), encoding="utf-8")


def holding(root: Path, *needles: str) -> list[str]:
    """Every file under ``root`` whose name or bytes hold one of ``needles``, except the
    tombstones (``withdrawn.tsv`` keeps the id and time by design)."""
    found = []
    for p in sorted(root.rglob("*")):
        if p.is_dir() or p.name == "withdrawn.tsv":
            continue
        data = p.read_bytes() if p.is_file() else b""
        if any(n in str(p.relative_to(root)) or n.encode() in data for n in needles):
            found.append(str(p.relative_to(root)))
    return found


@pytest.fixture
def withdraw(cli):
    def run(data: Path, key: Path, pid: str, *more, stdin=""):
        return cli("participant", "withdraw", pid, "--data", data, "--key-file", key, *more, stdin=stdin)
    return run


def questionnaire_study(ok, folder: Path, n: int = 4) -> Path:
    """A hand-written questionnaire (choice, ratings, number, free text) answered by ``n``
    simulated respondents through the CLI; returns the data folder."""
    folder.mkdir(parents=True, exist_ok=True)
    items = [{"id": "level", "type": "choice", "question": "Level?", "choices": ["pro", "novice"]},
             {"id": "r1", "type": "rating", "question": "Rate one", "scale": {"min": 1, "max": 7}},
             {"id": "r2", "type": "rating", "question": "Rate two", "scale": {"min": 1, "max": 7}},
             {"id": "years", "type": "number", "question": "Years?", "min": 0, "max": 60},
             {"id": "note", "type": "free_text", "question": "Comments?"}]
    (folder / "study.yaml").write_text(yaml.safe_dump({
        "study": "wq", "seed": 3, "consent_values": CONSENT,
        "blocks": [{"name": "background", "type": "questionnaire", "items": items}]}))
    ok("questionnaire", "simulate", folder, "--participants", n, "-o", folder / "data")
    return folder / "data"


# -- row 1: a questionnaire study, every output --------------------------------------------
def test_withdrawal_lists_and_purges_the_questionnaire_report_typed_answers_and_every_export(tmp_path, ok, withdraw):
    study, key = tmp_path / "study", tmp_path / "key"
    data = questionnaire_study(ok, study)
    type_comment(data, "P001")
    ok("questionnaire", "analyze", data, "-o", study / "report", "--free-text")
    for name, fmt in (("long.csv", "long"), ("wide.csv", "wide"), ("answers.sav", "sav")):
        ok("questionnaire", "export", data, "-o", study / "exports" / name, "--format", fmt, "--free-text")
    outputs = [study / "report", study / "report" / "typed_answers.csv", study / "exports" / "long.csv",
               study / "exports" / "wide.csv", study / "exports" / "wide.codebook.csv",
               study / "exports" / "answers.sav"]
    assert {"report/report.html", "report/typed_answers.csv", "exports/long.csv", "exports/wide.csv",
            "exports/answers.sav"} <= set(holding(study, COMMENT))        # the outputs hold the comment

    listed = run_cli("participant", "withdraw", "P001", "--data", data, "--key-file", key, "--yes")
    assert listed.returncode == 0, listed.stderr
    for path in outputs:                                  # without --purge-outputs: every output named
        assert str(path.resolve()) in listed.stdout, (path, listed.stdout)
    assert "--purge-outputs" in listed.stdout

    answered_no = withdraw(data, key, "P001", "--purge-outputs", stdin="n\n")
    assert answered_no.returncode == 3 and "remove P001 from the 4 output(s)" in answered_no.stdout
    assert COMMENT in (study / "exports" / "long.csv").read_text()        # asked first: nothing changed

    purged = withdraw(data, key, "P001", "--purge-outputs", "--yes")
    assert purged.returncode == 0, purged.stderr
    assert holding(study, "P001", COMMENT) == []
    out = purged.stdout
    assert f"edited {(study / 'report' / 'typed_answers.csv').resolve()}: removed 1 row(s) of P001" in out
    assert f"edited {(study / 'exports' / 'answers.sav').resolve()}: removed 1 row(s) of P001" in out
    assert f"deleted {(study / 'report').resolve()}: " in out
    assert not (study / "report" / "report.html").exists()           # computed from everyone: deleted
    # the others' rows stay, the SPSS file keeps its labels
    df, meta = pyreadstat.read_sav(str(study / "exports" / "answers.sav"))
    assert sorted(df["participant_id"]) == ["P002", "P003", "P004"]
    assert meta.column_names_to_labels["note"] == "Comments?" and meta.variable_value_labels["level"] == {
        1.0: "pro", 2.0: "novice"} and meta.variable_measure["r1"] == "ordinal"
    assert "P002" in (study / "exports" / "long.csv").read_text()
    assert withdraw(data, key, "P001", "--purge-outputs", "--yes").returncode == 2     # nothing left to do


# -- row 2: an additivity study with a post-session free-text item; every report type -------
SMALL = {"study": "add", "seed": 1, "cycles_per_class": 4, "neutral": "neutral",
         "classes": {c: {"walker": {"style": c, "actors": 1, "trials": 2, "cycles": 3}}
                     for c in ("neutral", "happy", "sad")},
         "display": {"width": 160, "height": 120, "dot_radius": 2, "line_width": 1}, "consent_values": CONSENT,
         "post_session": [{"name": "debrief", "type": "questionnaire", "items": [
             {"id": "looked_at", "type": "choice", "question": "What did you look at?", "choices": ["head", "legs"]},
             {"id": "comments", "type": "free_text", "question": "Any comments?"}]}]}


@pytest.fixture(scope="module")
def additivity_build(tmp_path_factory):
    from studies.additivity.build import build_study
    from studies.additivity.config import validate_additivity

    out = tmp_path_factory.mktemp("additivity") / "built"
    build_study(validate_additivity(copy.deepcopy(SMALL)), out, progress=False)
    return out


def test_withdrawal_reaches_the_questionnaire_part_exports_and_a_csv_analysis_of_an_additivity_study(
        additivity_build, tmp_path, ok, withdraw):
    study, key = tmp_path / "study", tmp_path / "key"
    data = study / "data"
    ok("additivity", "simulate", additivity_build, "--participants", 4, "-o", data)
    type_comment(data, "P003")
    ok("additivity", "analyze", data, "-o", study / "additivity_report")
    ok("questionnaire", "analyze", data, "-o", study / "debrief_report", "--free-text")
    ok("questionnaire", "export", data, "-o", study / "debrief.sav", "--free-text")
    for name, fmt in (("ratings.csv", "long"), ("ratings_wide.csv", "wide"), ("ratings.sav", "sav")):
        ok("additivity", "export", data, "-o", study / name, "--format", fmt)
    ok("additivity", "analyze", study / "ratings.csv", "--csv", "--withdrawn-from", data, "-o", study / "csv_report")
    outputs = ["additivity_report", "debrief_report", "debrief_report/typed_answers.csv", "debrief.sav",
               "ratings.csv", "ratings_wide.csv", "ratings_wide.codebook.csv", "ratings.sav", "csv_report"]
    assert {"debrief_report/typed_answers.csv", "debrief.sav"} <= set(holding(study, COMMENT))

    listed = withdraw(data, key, "P003", "--yes")
    assert listed.returncode == 0, listed.stderr
    missing = [o for o in outputs if str((study / o).resolve()) not in listed.stdout]
    assert missing == [], listed.stdout

    purged = withdraw(data, key, "P003", "--purge-outputs", "--yes")
    assert purged.returncode == 0, purged.stderr
    assert holding(study, "P003", COMMENT) == []
    for report in ("additivity_report", "csv_report"):                  # nothing editable: folder deleted
        assert f"deleted {(study / report).resolve()}: the report folder" in purged.stdout
        assert not (study / report).exists()
    df, meta = pyreadstat.read_sav(str(study / "debrief.sav"))
    assert sorted(df["participant_id"]) == ["P001", "P002", "P004"] and meta.column_names_to_labels["comments"]
    assert {line.split(",")[0] for line in (study / "ratings.csv").read_text().splitlines()[1:]} == {
        "P001", "P002", "P004"}                                          # the others' rows stay


@pytest.fixture(scope="module")
def style_and_recognition_builds(tmp_path_factory):
    from studies.recognition.build import build_recognition_study
    from studies.recognition.config import RecognitionStudy
    from studies.style.build import build_style_study
    from studies.style.config import load_style_study

    from .test_recognition_study import spec as recognition_spec
    from .test_style_studies import synthesis_spec

    folder = tmp_path_factory.mktemp("builds")
    (folder / "style.yaml").write_text(yaml.safe_dump(synthesis_spec()))
    build_style_study(load_style_study(folder / "style.yaml"), folder / "style", progress=False)
    (folder / "recognition.yaml").write_text(yaml.safe_dump(recognition_spec()))
    build_recognition_study(RecognitionStudy.load(folder / "recognition.yaml", "recognition study"),
                            folder / "recognition", progress=False)
    return folder


@pytest.mark.parametrize("kind", ["style", "recognition"])
def test_withdrawal_purges_style_and_recognition_reports_and_exports(style_and_recognition_builds, kind, tmp_path,
                                                                     ok, withdraw):
    study, key = tmp_path / "study", tmp_path / "key"
    data = study / "data"
    ok(kind, "simulate", style_and_recognition_builds / kind, "--participants", 3, "-o", data)
    ok(kind, "analyze", data, "-o", study / "report")
    ok(kind, "export", data, "-o", study / "answers.sav")
    ok(kind, "export", data, "-o", study / "answers.csv")
    listed = withdraw(data, key, "P002", "--yes")
    assert listed.returncode == 0, listed.stderr
    for name in ("report", "answers.sav", "answers.csv"):
        assert str((study / name).resolve()) in listed.stdout, listed.stdout
    purged = withdraw(data, key, "P002", "--purge-outputs", "--yes")
    assert purged.returncode == 0, purged.stderr
    assert holding(study, "P002") == [] and not (study / "report").exists()
    assert sorted(pyreadstat.read_sav(str(study / "answers.sav"))[0]["participant_id"]) == ["P001", "P003"]


# -- row 3: a report folder whose name holds a tab; the old registry -------------------------
def test_a_report_folder_with_a_tab_in_its_name_and_an_old_registry_entry_are_listed_and_purged(
        additivity_build, tmp_path, ok, withdraw):
    study, key = tmp_path / "study", tmp_path / "key"
    data = study / "data"
    ok("additivity", "simulate", additivity_build, "--participants", 4, "-o", data)
    tabbed = study / "report\tone"
    ok("additivity", "analyze", data, "-o", tabbed)
    old = study / "old_report"                     # a report of an earlier version, in its TSV registry
    ok("additivity", "analyze", data, "-o", old)
    registry = data / "derivatives" / "affectlab_outputs.jsonl"
    if registry.exists():
        registry.write_text("".join(line + "\n" for line in registry.read_text().splitlines()
                                    if "old_report" not in line))
    legacy = data / LEGACY_REPORTS
    legacy.parent.mkdir(exist_ok=True)
    legacy.write_text((legacy.read_text() if legacy.exists() else "report\ttime\tparticipants\n")
                      + f"{old.resolve()}\t2026-01-01T00:00:00.000+00:00\tP001,P002,P003,P004\n")
    listed = withdraw(data, key, "P001", "--yes")
    assert listed.returncode == 0, listed.stderr
    assert json.dumps(str(tabbed.resolve())) in listed.stdout          # quoted, the tab as \t, on one line
    assert str(old.resolve()) in listed.stdout
    purged = withdraw(data, key, "P001", "--purge-outputs", "--yes")
    assert purged.returncode == 0, purged.stderr
    assert not tabbed.exists() and not old.exists() and holding(study, "P001") == []
    assert not (data / LEGACY_REPORTS).exists()                         # its rows moved into the JSON registry
    records = [json.loads(line) for line in (data / "derivatives" / "affectlab_outputs.jsonl").read_text().splitlines()]
    assert all("P001" not in r["participants"] for r in records)


# -- what the purge never touches -----------------------------------------------------------
def test_the_purge_follows_no_symlink_and_touches_no_file_the_registry_does_not_name(tmp_path, ok, withdraw):
    study, key, outside = tmp_path / "study", tmp_path / "key", tmp_path / "outside"
    data = questionnaire_study(ok, study)
    type_comment(data, "P001")
    report = study / "report"
    report.mkdir()
    (report / "notes.txt").write_text("the user's own notes on P001\n")            # not the report's
    ok("questionnaire", "analyze", data, "-o", report, "--free-text", "--overwrite")
    outside.mkdir()
    (outside / "theirs.csv").write_text("participant_id,text\nP001,outside the study\n")
    (outside / "figure.png").write_text("P001 outside\n")
    (report / "typed_answers.csv").unlink()
    (report / "typed_answers.csv").symlink_to(outside / "theirs.csv")           # planted after the analysis
    figure = next(report.glob("*.png"))
    figure.unlink()
    figure.symlink_to(outside / "figure.png")
    before = {p.name: p.read_text() for p in outside.iterdir()}
    purged = withdraw(data, key, "P001", "--purge-outputs", "--yes")
    assert purged.returncode == 1, purged.stderr                       # data withdrawn, two files left
    assert "is now a symbolic link (not followed)" in purged.stdout and "still hold P001" in purged.stderr
    assert {p.name: p.read_text() for p in outside.iterdir()} == before            # nothing outside changed
    assert (report / "notes.txt").read_text() == "the user's own notes on P001\n"   # not named: kept
    assert (report / "typed_answers.csv").is_symlink() and figure.is_symlink()
    assert not (report / "report.html").exists() and not (data / "sub-P001").exists()
    again = withdraw(data, key, "P001", "--yes")                       # still listed: they were not cleaned
    assert again.returncode == 2 and "1 output(s) still include them" in again.stderr


# -- the registry against re-runs, reused folders and old entries; the purge's edits --------
def test_the_withdraw_cli_asks_and_lists_the_reports_to_make_again(tmp_path):
    from consent.outputs import register_output

    from .test_data_safety import _with_data

    _with_data(tmp_path)
    report = tmp_path / "report"
    report.mkdir()
    (report / "report.html").write_text("<p>P001</p>\n")
    register_output(tmp_path / "data", report, kind="report", what="report", participants=["P001"],
                    files=[report / "report.html"])
    cmd = [sys.executable, "-m", "studies", "participant", "withdraw", "P001", "--data", str(tmp_path / "data"),
           "--key-file", str(tmp_path / "key")]
    proc = subprocess.run(cmd, input="n\n", capture_output=True, text=True, timeout=60)
    assert proc.returncode == 3 and (tmp_path / "data" / "sub-P001").exists()     # answered no: nothing done
    proc = subprocess.run(cmd + ["--yes"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert str(report.resolve()) in proc.stdout and "regenerate" in proc.stdout


def test_a_failed_rerun_leaves_the_earlier_report_registered_with_its_own_participants(tmp_path, ok, withdraw,
                                                                                        monkeypatch):
    from analysis.questionnaire import report as questionnaire_report
    from analysis.reporting import report_analysis
    from consent.outputs import outputs_including, read_outputs

    study = tmp_path / "study"
    data = questionnaire_study(ok, study, n=2)
    type_comment(data, "P001", "P001's own comment")       # the re-run writes typed_answers.csv too
    type_comment(data, "P002")
    report = study / "report"
    ok("questionnaire", "analyze", data, "-o", report, "--free-text")
    assert withdraw(data, tmp_path / "key", "P002", "--yes").returncode == 0      # outputs not purged
    written = questionnaire_report.write_questionnaire_report

    def fails_when_written(result, out, **kwargs):
        written(result, out, **kwargs)
        raise OSError("the disk is full")
    monkeypatch.setattr(questionnaire_report, "write_questionnaire_report", fails_when_written)
    with pytest.raises(OSError):
        report_analysis(data, report, questionnaire_report.compute_questionnaire, free_text=True)   # P001, fails
    assert COMMENT in (report / "typed_answers.csv").read_text()                   # the earlier report is back
    held = outputs_including(data, "P002")
    assert [o.path for o in held] == [report.resolve()]
    assert {(report / name).resolve() for name in ("typed_answers.csv", "report.html")} <= set(
        held[0].files_of("P002"))
    # a failed run into a new folder leaves nothing, so registers nothing
    with pytest.raises(OSError):
        report_analysis(data, study / "new_report", questionnaire_report.compute_questionnaire, free_text=True)
    assert not (study / "new_report").exists()
    assert [o.path for o in read_outputs(data)] == [report.resolve()]


def test_a_report_folder_made_again_from_another_data_folder_is_not_touched_by_the_first_ones_purge(tmp_path, ok):
    from analysis.questionnaire.report import compute_questionnaire
    from analysis.reporting import report_analysis
    from consent.outputs import outputs_including
    from consent.purge import purge_outputs

    first, second = questionnaire_study(ok, tmp_path / "a", n=4), questionnaire_study(ok, tmp_path / "b", n=3)
    report = tmp_path / "report"
    report_analysis(first, report, compute_questionnaire, free_text=True)
    ok("questionnaire", "export", first, "-o", tmp_path / "a.csv", "--format", "long")
    report_analysis(second, report, compute_questionnaire, free_text=True)        # the earlier report replaced
    theirs = {p.name: p.read_bytes() for p in report.iterdir()}
    outcomes = purge_outputs(first, "P001", outputs_including(first, "P001"))
    assert {p.name: p.read_bytes() for p in report.iterdir()} == theirs          # the second's report intact
    left = [o for o in outcomes if o.action == "left"]
    assert left and all("changed since it was registered" in o.detail for o in left)
    assert [o.action for o in outcomes if o.path.name == "a.csv"] == ["edited"]
    # the purge's own edit is recorded: the next withdrawal still finds the file as registered
    again = purge_outputs(first, "P002", outputs_including(first, "P002"))
    assert [o.action for o in again if o.path.name == "a.csv"] == ["edited"]
    assert "P002" not in (tmp_path / "a.csv").read_text() and "P003" in (tmp_path / "a.csv").read_text()


def test_an_old_registry_entry_deletes_only_the_reports_own_files(tmp_path):
    from analysis.htmlreport import mark_report_folder
    from consent.outputs import outputs_including
    from consent.purge import purge_outputs

    data, folder = tmp_path / "data", tmp_path / "mine"
    mark_report_folder(folder)                         # main's `analyze -o mine --overwrite` left report.json
    ours = ["report.html", "means.csv", "means.json", "figure.png", "figure.svg"]
    theirs = ["thesis.docx", "settings.json", "notes.txt", "raw/ratings.csv"]
    for name in ours + theirs:
        (folder / name).parent.mkdir(exist_ok=True)
        (folder / name).write_text(f"{name} P001\n")
    (folder / "linked.csv").symlink_to(folder / "notes.txt")                # not a regular file: stays
    (data / "derivatives").mkdir(parents=True)
    (data / LEGACY_REPORTS).write_text(f"report\ttime\tparticipants\n{folder.resolve()}\t2026-01-01\tP001,P002\n")
    outcomes = purge_outputs(data, "P001", outputs_including(data, "P001"))
    assert sorted(str(p.relative_to(folder)) for p in folder.rglob("*")) == sorted(
        theirs + ["raw", "linked.csv"])
    assert [(o.path, o.action) for o in outcomes] == [(folder.resolve(), "deleted")]
    assert "6 file(s) of the report" in outcomes[0].detail and "the folder stays" in outcomes[0].detail
    assert "thesis.docx" in outcomes[0].detail


def test_the_purge_relabels_the_exports_of_the_participants_left(tmp_path, ok):
    from consent.outputs import outputs_including
    from consent.purge import purge_outputs

    study = tmp_path / "study"
    data = questionnaire_study(ok, study, n=4)
    ok("questionnaire", "export", data, "-o", study / "wide.csv", "--format", "wide")
    ok("questionnaire", "export", data, "-o", study / "answers.sav")
    codebook = study / "wide.codebook.csv"
    assert "SYNTHETIC: simulated data (4 participants, all simulated)" in codebook.read_text()
    outcomes = purge_outputs(data, "P001", outputs_including(data, "P001"))
    label = "SYNTHETIC: simulated data (3 participants, all simulated)"
    assert pyreadstat.read_sav(str(study / "answers.sav"), metadataonly=True)[1].file_label == label
    assert next(csv.DictReader(codebook.open()))["question"] == label
    assert ("edited", f"its file label (first row) now reads: {label}") in [
        (o.action, o.detail) for o in outcomes if o.path == codebook.resolve()]
    again = purge_outputs(data, "P002", outputs_including(data, "P002"))     # the rewritten codebook as registered
    assert not [o for o in again if o.action == "left"]
    assert "(2 participants, all simulated)" in codebook.read_text()


def test_tsv_tables_are_edited_a_sav_that_is_no_file_is_left_and_deleted_names_are_escaped(tmp_path):
    import pandas as pd

    from analysis.htmlreport import mark_report_folder
    from consent.outputs import outputs_including, register_output
    from consent.purge import purge_outputs

    data, sav, tsv, report = tmp_path / "data", tmp_path / "a.sav", tmp_path / "a.tsv", tmp_path / "report"
    data.mkdir()
    pyreadstat.write_sav(pd.DataFrame({"participant_id": ["P001", "P002"], "x": [1.0, 2.0]}), str(sav))
    tsv.write_text("participant_id\tanswer, with a comma\nP001\tyes, P001\nP002\tno\n")
    mark_report_folder(report)
    (report / "fig\tone.png").write_text("P001\n")
    (report / "notes.txt").write_text("the user's\n")                    # the folder stays, the figure named
    for path, kind, files in ((sav, "export", [sav]), (tsv, "export", [tsv]), (report, "report",
                                                                               [report / "fig\tone.png"])):
        register_output(data, path, kind=kind, what=kind, participants=["P001", "P002"], files=files)
    sav.unlink()
    sav.mkdir()                                                            # no longer a plain file
    outcomes = {o.path.name: o for o in purge_outputs(data, "P001", outputs_including(data, "P001"))}
    assert (outcomes["a.sav"].action, outcomes["a.sav"].detail) == ("left", "no longer a regular file")
    assert outcomes["a.tsv"].action == "edited" and tsv.read_text() == "participant_id\tanswer, with a comma\nP002\tno\n"
    assert '"fig\\tone.png"' in outcomes["report"].detail and "\t" not in outcomes["report"].detail
