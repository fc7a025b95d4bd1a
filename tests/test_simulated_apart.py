"""Simulated and real never mix (issue 20): ``simulate`` refuses a folder with a real
session and ``run`` one with simulated sessions, before writing anything; ``participant
list`` says per participant whether the data are simulated or real and which session was
killed part-way; a report on a folder that mixes them (as earlier versions wrote) labels
per participant; a stale claim of another host is listed and released by ``participant
unlock``, which refuses a claim whose session runs on this host."""
import contextlib
import io
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from datetime import datetime, timedelta, timezone

import pytest
import yaml

from consent.provenance import simulated_participants
from consent.registry import STALE_CLAIM_HOURS, StudyRegistry
from studies.additivity.build import build_study
from studies.additivity.config import validate_additivity
from studies.additivity.simulate import ObserverModel, autopilot_plan, simulate_sessions
from studies.datafiles import read_rows

from .conftest import run_cli
from .test_pilot import TINY
from .test_questionnaire import small_spec


def env(tmp):
    return {**os.environ, "AFFECTLAB_KEY_FILE": str(tmp / "identity.key")}


def affectlab(capsys, *args, stdin=None, monkeypatch=None):
    """The command line in this process (no window opens): exit status, stdout, stderr."""
    from studies.cli import main

    capsys.readouterr()
    if stdin is not None:
        monkeypatch.setattr(sys, "stdin", io.StringIO(stdin))
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


def snapshot(folder):
    return {p: p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()} if folder.exists() else {}


def listing(capsys, data) -> list:
    code, out, _ = affectlab(capsys, "participant", "list", "--data", data)
    assert code == 0 and out.splitlines()[0] == "participant_id\tstatus\tsessions\tdata\tnote"
    return [line.split("\t") for line in out.splitlines()[1:]]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """A built additivity study whose ``data`` folder holds one real session (P001, a
    real PsychoPy window answered by the autopilot), killed with SIGKILL after its first
    rows and listed, then resumed to its end. The study is test_pilot's smallest (7
    trials): what is checked here needs a real session stopped part-way, not its length."""
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy sessions")
    from studies.cli import main

    tmp = tmp_path_factory.mktemp("lab")
    study, data = tmp / "study", tmp / "study" / "data"
    build_study(validate_additivity(TINY), study, progress=False)
    plan = autopilot_plan(ObserverModel(p_fail_validation=0.0), study / "study.yaml", "P001", seed=1)
    (tmp / "plan.json").write_text(json.dumps({**plan, "delay_s": 0.05}))
    cmd = [sys.executable, "-m", "studies", "additivity", "run", str(study), "--autopilot", str(tmp / "plan.json"),
           "--participant"]
    proc = subprocess.Popen(cmd + ["new"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env(tmp))
    tsv = data / "sub-P001" / "ses-1" / "beh" / "sub-P001_ses-1_task-pilot_beh.tsv"
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and proc.poll() is None and not (tsv.exists() and len(read_rows(tsv)) >= 2):
        time.sleep(0.01)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    facts = {"killed": proc.pid, "answered": len(read_rows(tsv)), "planned": len(plan["responses"])}
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        assert main(["participant", "list", "--data", str(data)]) == 0
    facts["killed_listing"] = [line.split("\t") for line in buffer.getvalue().splitlines()[1:]]
    (tmp / "plan.json").write_text(json.dumps({**plan, "delay_s": 0.0}))
    # resumed in this process (run_cli): the kill needed a real one, the resume does not
    resumed = run_cli(*cmd[3:], "P001", "--resume", env={"AFFECTLAB_KEY_FILE": tmp / "identity.key"})
    assert resumed.returncode == 0, resumed.stderr
    return tmp, study, facts


@pytest.mark.slow
def test_a_killed_session_is_listed_as_incomplete(lab, capsys):
    tmp, study, facts = lab
    assert 2 <= facts["answered"] < facts["planned"]
    [row] = facts["killed_listing"]
    assert row[:4] == ["P001", "incomplete", "1", "real"]
    assert f"session 1 stopped after {facts['answered']} of {facts['planned']} answers; resume it with --resume" \
        in row[4]
    assert f"claim of a stopped session (host {socket.gethostname()}, process {facts['killed']}" in row[4]
    assert listing(capsys, study / "data") == [["P001", "active", "1", "real", ""]]     # resumed to its end


@pytest.mark.slow
def test_simulate_refuses_a_folder_with_a_real_session(lab, tmp_path, capsys):
    tmp, study, _ = lab
    data = study / "data"
    before = snapshot(data)
    code, _, err = affectlab(capsys, "additivity", "simulate", study, "--participants", "3", "-o", data)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert f"{data} holds real sessions (1 participant: P001)" in err
    # questionnaire simulate likewise, into the same folder
    spec = tmp_path / "items.yaml"
    spec.write_text(yaml.safe_dump(small_spec()))
    assert affectlab(capsys, "questionnaire", "build", spec, "-o", tmp_path / "q", "--quiet")[0] == 0
    code, _, err = affectlab(capsys, "questionnaire", "simulate", tmp_path / "q", "--participants", "2", "-o", data)
    assert code == 2 and len(err.strip().splitlines()) == 1 and "holds real sessions" in err
    assert snapshot(data) == before                      # nothing written
    assert [r[:4] for r in listing(capsys, data)] == [["P001", "active", "1", "real"]]
    sidecar = next(data.glob("sub-P001/ses-1/beh/*_beh.json"))
    info = json.loads(sidecar.read_text())["SessionInfo"]
    assert info["synthetic"] is False and info["completed_utc"]


@pytest.mark.slow
def test_run_refuses_a_folder_with_simulated_sessions(lab, tmp_path, capsys):
    tmp, study, _ = lab
    data = tmp_path / "sim"
    assert affectlab(capsys, "additivity", "simulate", study, "--participants", "2", "-o", data)[0] == 0
    before = snapshot(tmp_path)
    for run in (["additivity", "run", study, "--data", data, "--participant", "new"],
                ["session", "run", study / "study.yaml", "--data", data, "--participant", "P009"]):
        code, _, err = affectlab(capsys, *run, "--autopilot", tmp / "plan.json")
        assert code == 2 and len(err.strip().splitlines()) == 1
        assert f"{data} holds simulated sessions (2 participants: P001, P002)" in err
    assert snapshot(tmp_path) == before and not (tmp_path / "sim.private").exists()
    assert [r[:4] for r in listing(capsys, data)] == [["P001", "active", "1", "simulated"],
                                                       ["P002", "active", "1", "simulated"]]


@pytest.mark.slow
def test_a_report_on_mixed_data_never_calls_a_real_participant_simulated(lab, tmp_path, capsys, monkeypatch):
    import studies.simulation

    tmp, study, _ = lab
    data = tmp_path / "mixed"
    shutil.copytree(study / "data", data)
    # what earlier versions wrote: simulated participants appended beside the real P001
    monkeypatch.setattr(studies.simulation, "refuse_mixing", lambda *a, **k: None, raising=False)
    assert simulate_sessions(study / "study.yaml", 3, data, seed=2) == ["P002", "P003", "P004"]
    assert simulated_participants(data) == {"P002", "P003", "P004"}
    assert affectlab(capsys, "additivity", "analyze", data, "-o", tmp_path / "report")[0] == 0
    page = (tmp_path / "report" / "report.html").read_text()
    label = "3 of 4 participants SIMULATED (P002, P003, P004), 1 real (P001)"
    assert "SIMULATED AND REAL DATA. " + label in page
    assert "The participants of this report are simulated" not in page and "all 4 simulated" not in page
    assert "Simulated ratings of" not in page                              # the methods paragraph
    assert all(label in svg.read_text() for svg in (tmp_path / "report").glob("*.svg"))
    table = json.loads(next((tmp_path / "report").glob("*.json")).read_text())
    assert table["synthetic"] is True and table["simulated_participants"] == label


def _claim(private, pid, host, hours_ago, process=4242):
    since = (datetime.now(timezone.utc) - timedelta(hours=hours_ago)).isoformat(timespec="milliseconds")
    (private / "active").mkdir(parents=True, exist_ok=True)
    (private / "active" / f"{pid}.json").write_text(json.dumps({"process": process, "host": host, "since": since}))


def test_a_stale_claim_of_another_host_is_listed_and_unlocked_when_asked(tmp_path, capsys, monkeypatch):
    data, private = tmp_path / "data", tmp_path / "data.private"
    registry = StudyRegistry(data)
    assert registry.claim("new") == "P001"                       # a claim says where and when
    assert set(json.loads((private / "active" / "P001.json").read_text())) == {"process", "host", "since"}
    registry.release("P001")
    _claim(private, "P004", "lab-pc-2", STALE_CLAIM_HOURS + 1)
    _claim(private, "P005", "lab-pc-2", 1)
    _claim(private, "P006", socket.gethostname(), 0, process=os.getpid())   # alive on this host
    rows = {r[0]: r for r in listing(capsys, data)}
    assert rows["P004"][1] == "claimed" and "stale claim (host lab-pc-2, process 4242" in rows["P004"][4]
    assert rows["P005"][1] == "in session" and "on another machine" in rows["P005"][4]
    assert rows["P006"][1] == "in session"
    code, out, _ = affectlab(capsys, "participant", "unlock", "P004", "--data", data, stdin="n\n",
                             monkeypatch=monkeypatch)
    assert code == 3 and "Release P004's stale claim" in out and (private / "active" / "P004.json").exists()
    code, out, _ = affectlab(capsys, "participant", "unlock", "P004", "--data", data, stdin="y\n",
                             monkeypatch=monkeypatch)
    assert code == 0 and "unlocked P004" in out and not (private / "active" / "P004.json").exists()
    for pid, says in (("P005", "may still run"), ("P006", "running on this host")):
        code, _, err = affectlab(capsys, "participant", "unlock", pid, "--data", data, "--yes")
        assert code == 2 and says in err and len(err.strip().splitlines()) == 1
        assert (private / "active" / f"{pid}.json").exists()
    assert affectlab(capsys, "participant", "unlock", "P004", "--data", data, "--yes")[0] == 2   # none left


def folder_named(tmp_path, name: str):
    """A data folder as ``simulate`` of an older affectlab left it: the dataset named
    ``name``, one completed session whose sidecar says ``"synthetic": false``."""
    data = tmp_path / "data"
    beh = data / "sub-P001" / "ses-1" / "beh"
    beh.mkdir(parents=True)
    (data / "dataset_description.json").write_text(json.dumps({"Name": name, "BIDSVersion": "1.9.0"}))
    (data / "participants.tsv").write_text("participant_id\tage\tgender\nsub-P001\t30\tfemale\n")
    (beh / "sub-P001_ses-1_task-add_beh.json").write_text(json.dumps(
        {"SessionInfo": {"synthetic": False, "completed_utc": "2026-01-01T00:00:00+00:00", "trials": 1}}))
    (beh / "sub-P001_ses-1_task-pilot_beh.tsv").write_text("participant_id\tsession\nP001\t1\n")
    return data


@pytest.mark.parametrize("name, simulated", [("add (SYNTHETIC simulated participants)", True),
                                             ("Synthetic motion perception", False)])
def test_every_reader_of_the_simulated_flag_applies_one_rule_about_the_dataset_name(tmp_path, capsys, name,
                                                                                     simulated):
    """Three readers of the flag disagreed: only ``is_synthetic`` looked at the SYNTHETIC
    dataset name, so a folder was simulated to it and real to the reports
    (``simulated_participants``), the exports (``synthetic_participants``) and
    ``participant list``. Now a dataset named SYNTHETIC (the word in capitals, as
    ``simulate`` writes it) makes every participant simulated, for all of them; a real
    study merely called "Synthetic ..." is real for all of them."""
    from analysis.datafolder import DataFolder

    data = folder_named(tmp_path, name)
    assert simulated_participants(data) == ({"P001"} if simulated else set())
    assert DataFolder(data).synthetic_participants == {"P001": simulated}
    assert DataFolder(data).is_synthetic is simulated
    assert listing(capsys, data)[0][3] == ("simulated" if simulated else "real")
