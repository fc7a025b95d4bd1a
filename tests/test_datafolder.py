"""A data folder read once (issue 21): following ``additivity analyze`` and ``additivity
export`` through the command line on a simulated folder, the tombstones and every session
file are read once; the questionnaire report has the sessions' display timing and is
named by a later withdrawal; the one report driver registers every type's report."""
import collections
import json
import sys
from pathlib import Path

import pytest
import yaml

import motion_core.infrastructure.storage as storage
from analysis.datafolder import DataFolder

from .conftest import ROOT

CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())
SCREEN = {"measured_frame_rate_hz": 59.7, "nominal_frame_rate_hz": 60.0}


@pytest.fixture(scope="module")
def additivity_data(tmp_path_factory):
    """A built additivity study with 4 simulated participants, P004 withdrawn (so the
    tombstones exist) and P001's session given display timing (so the timing reads its
    session file too)."""
    from studies.additivity.build import build_study
    from studies.additivity.config import validate_additivity
    from studies.additivity.simulate import ObserverModel, simulate_sessions
    from studies.cli import main

    from .test_additivity import SMALL

    out = tmp_path_factory.mktemp("datafolder")
    build_study(validate_additivity(SMALL), out / "study", progress=False)
    data = out / "study" / "data"
    simulate_sessions(out / "study" / "study.yaml", 4, data, model=ObserverModel(p_fail_validation=0.0), seed=4)
    assert main(["participant", "withdraw", "P004", "--data", str(data), "--key-file", str(out / "key"),
                 "--yes"]) == 0
    with_timing(data, "P001")
    return data


def with_timing(data: Path, pid: str) -> None:
    """Give ``pid``'s session the display timing a real session records: the screen in its
    header, dropped frames in its rows (every other trial dropped one)."""
    sidecar = next((data / f"sub-{pid}").rglob("*_beh.json"))
    doc = json.loads(sidecar.read_text())
    doc["SessionInfo"]["screen"] = SCREEN
    doc["SessionInfo"]["timing_warnings"] = ["frame rate 59.7 Hz"]
    sidecar.write_text(json.dumps(doc))
    tsv = sidecar.with_suffix(".tsv")
    lines = tsv.read_text().rstrip("\n").split("\n")
    column = lines[0].split("\t").index("dropped_frames")
    rows = [line.split("\t") for line in lines[1:]]
    for k, row in enumerate(rows):
        row[column] = str(k % 2)
    tsv.write_text("\n".join([lines[0]] + ["\t".join(r) for r in rows]) + "\n")


@pytest.fixture
def reads(monkeypatch):
    """Count every read of a file (:func:`motion_core.infrastructure.storage.read_text`,
    wherever it was imported) and every visit of the consent registry's tombstones."""
    import consent.registry as registry

    counts = collections.Counter()
    read_text, read_tombstones = storage.read_text, registry.read_tombstones

    def counted_read(path, *args, **kwargs):
        counts[Path(path).resolve()] += 1
        return read_text(path, *args, **kwargs)

    def counted_tombstones(path):
        counts["tombstones"] += 1
        return read_tombstones(path)

    for module in list(sys.modules.values()):
        if getattr(module, "read_text", None) is read_text:
            monkeypatch.setattr(module, "read_text", counted_read)
    monkeypatch.setattr(registry, "read_tombstones", counted_tombstones)
    return counts


def data_reads(counts, data: Path) -> dict:
    """Reads of the files of ``data``, by path relative to it."""
    root = data.resolve()
    return {str(p.relative_to(root)): n for p, n in counts.items() if isinstance(p, Path) and root in p.parents}


def test_additivity_analyze_reads_the_registry_and_every_session_file_once(additivity_data, cli, reads, tmp_path):
    proc = cli("additivity", "analyze", additivity_data, "-o", tmp_path / "report")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("analysed 3 of 3 participants")
    got = data_reads(reads, additivity_data)
    sessions = [k for k in got if k.endswith("_beh.tsv")]
    sidecars = [k for k in got if k.endswith("_beh.json")]
    assert len(sessions) == 3 and len(sidecars) == 3             # P004's files were deleted by the withdrawal
    assert reads["tombstones"] == 1 and got["withdrawn.tsv"] == 1
    assert got == dict.fromkeys(got, 1), got                     # every file once: sessions, headers, tables
    assert {"participants.tsv", "dataset_description.json"} <= set(got)
    html = (tmp_path / "report" / "report.html").read_text()
    assert "Display timing" in html and "1 session(s)" in html     # P001's timing, from the one read of its file
    assert "4 participant(s) with data" not in html and "1 further withdrew" in html


def test_additivity_export_reads_every_session_file_once(additivity_data, cli, reads, tmp_path):
    proc = cli("additivity", "export", additivity_data, "-o", tmp_path / "wide.csv", "--format", "wide")
    assert proc.returncode == 0, proc.stderr
    got = data_reads(reads, additivity_data)
    assert reads["tombstones"] == 1 and got == dict.fromkeys(got, 1), got
    assert len([k for k in got if k.endswith("_beh.tsv")]) == 3


def test_a_data_folder_gives_what_the_readers_give(additivity_data):
    """One object, the same facts as the module-level readers (each of which reads afresh)."""
    from analysis.sessions import load_sessions
    from consent.provenance import session_records, simulated_participants

    data = DataFolder(additivity_data)
    assert data.trials.equals(load_sessions(additivity_data))
    assert data.records == session_records(additivity_data)
    assert data.simulated == simulated_participants(additivity_data) == {"P001", "P002", "P003"}
    assert data.synthetic_participants == dict.fromkeys(sorted(data.simulated), True)
    assert data.withdrawn == {"P004"} and data.is_synthetic
    assert list(data.display_timing["participant_id"]) == ["P001"]
    assert data.header_descriptions("choice_blocks") != {}
    assert data.recorded_study_type == "additivity" and str(data) == str(additivity_data)


def test_a_withdrawn_participants_session_is_refused_as_before(additivity_data, tmp_path):
    import shutil

    from consent.registry import WithdrawnError

    copy = tmp_path / "data"
    shutil.copytree(additivity_data, copy)
    (copy / "withdrawn.tsv").write_text((copy / "withdrawn.tsv").read_text() + "sub-P002\t2026-01-01\tcomplete\n")
    with pytest.raises(WithdrawnError, match="participant P002 has withdrawn"):
        DataFolder(copy).trials


# -- the questionnaire report, through the one driver ------------------------------------
def questionnaire_data(cli, folder: Path, n: int = 3) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    items = [{"id": "r1", "type": "rating", "question": "Rate one", "scale": {"min": 1, "max": 7}},
             {"id": "r2", "type": "rating", "question": "Rate two", "scale": {"min": 1, "max": 7}}]
    (folder / "study.yaml").write_text(yaml.safe_dump({
        "study": "dq", "seed": 3, "consent_values": CONSENT,
        "blocks": [{"name": "background", "type": "questionnaire", "items": items}]}))
    assert cli("questionnaire", "simulate", folder, "--participants", n, "-o", folder / "data").returncode == 0
    return folder / "data"


def test_questionnaire_report_has_display_timing_and_a_withdrawal_names_it(cli, tmp_path):
    data = questionnaire_data(cli, tmp_path / "study")
    with_timing(data, "P002")
    report = tmp_path / "study" / "report"
    proc = cli("questionnaire", "analyze", data, "-o", report)
    assert proc.returncode == 0, proc.stderr
    html = (report / "report.html").read_text()
    assert "Display timing" in html and (report / "display_timing.csv").exists()   # it was never shown before
    registry = [json.loads(line) for line in (data / "derivatives" / "affectlab_outputs.jsonl").read_text()
                .splitlines()]
    assert [(r["what"], r["participants"]) for r in registry] == [("questionnaire report", ["P001", "P002", "P003"])]
    assert str((report / "display_timing.csv").resolve()) in {f["path"] for f in registry[0]["files"]}
    listed = cli("participant", "withdraw", "P002", "--data", data, "--key-file", tmp_path / "key", "--yes")
    assert listed.returncode == 0, listed.stderr
    assert str(report.resolve()) in listed.stdout and "--purge-outputs" in listed.stdout


def test_the_driver_checks_the_report_folder_before_reading(cli, tmp_path, reads):
    """A folder of other things is refused before the data folder is read at all."""
    from analysis.questionnaire.report import compute_questionnaire
    from analysis.reporting import report_analysis
    from motion_core.errors import ParameterError

    questionnaire_data(cli, tmp_path)   # a real data folder, which the refusal must not read
    reads.clear()
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("mine")
    with pytest.raises(ParameterError, match="overwrite"):
        report_analysis(tmp_path / "data", tmp_path / "mine", compute_questionnaire)
    assert not data_reads(reads, tmp_path / "data") and reads["tombstones"] == 0
    assert (tmp_path / "mine" / "notes.txt").read_text() == "mine"
