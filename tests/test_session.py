"""Real PsychoPy sessions under Xvfb, answered by injected key presses: nothing typed
that identifies a participant reaches the data, a killed session loses no confirmed
answer, and resuming finishes it with every trial exactly once."""
import errno
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

import pytest

from consent.identity import IdentityStore
from consent.registry import StudyRegistry
from studies.datafiles import read_rows

from .conftest import run_cli
from .study_fixture import make_study

IDENTITY = {"name": "Ada Lovelace", "email": "ada@example.org", "phone": "5551234", "programme": "Maths",
            "nationality": "British"}
pytestmark = pytest.mark.slow   # real sessions in real time, each some seconds

ANSWERS = {"0": 1, "1": 2, "2": 3, "3": 4, "4": 5, "5": 6}  # by trial index: choices 1-3, ratings


@pytest.fixture
def study(tmp_path_factory):
    """The small study, for each test its own (its videos rendered once per process): the
    tests are real sessions, spread over the workers."""
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy sessions")
    return make_study(tmp_path_factory.mktemp("study"))


def session_cmd(study, data, plan_path, *extra):
    return [sys.executable, "-m", "studies", "session", "run", str(study), "--data", str(data),
            "--autopilot", str(plan_path), "--experimenter", "RA", *map(str, extra)]


def write_plan(tmp_path, name="plan.json", **changes):
    plan = {"consent": "agree", "fields": {"gender": "female", "age": "34", **IDENTITY},
            "responses": ANSWERS, "change_first": True, "delay_s": 0.04, **changes}
    path = tmp_path / name
    path.write_text(json.dumps(plan))
    return path


def env(tmp_path):
    return {**os.environ, "AFFECTLAB_KEY_FILE": str(tmp_path / "identity.key")}


def run(cmd, tmp_path):
    """``cmd`` (``python -m studies ARGS``) called in this process (:func:`run_cli`: no
    interpreter importing PsychoPy for each session); the tests that kill a session, start
    two at once or take the display away keep their real processes."""
    assert cmd[:3] == [sys.executable, "-m", "studies"], cmd
    return run_cli(*cmd[3:], env={"AFFECTLAB_KEY_FILE": tmp_path / "identity.key"})


def test_complete_session_and_no_identity_in_data(study, tmp_path):
    data = tmp_path / "data"
    proc = run(session_cmd(study, data, write_plan(tmp_path), "--participant", "new"), tmp_path)
    assert proc.returncode == 0, proc.stderr
    tsv = next(data.glob("sub-P001/ses-1/beh/sub-P001_ses-1_task-rating_beh.tsv"))
    rows = read_rows(tsv)
    assert [int(r["trial_index"]) for r in rows] == list(range(6))
    for r in rows:
        expected = ANSWERS[r["trial_index"]]
        assert r["response_key"] == str(expected) and r["changes"] == "1"  # changed once, then confirmed
        # the confirmation comes after the first key; on a loaded machine both keys can be read
        # in the same frame, and times are taken when the frame reads them (to 0.1 ms)
        assert float(r["rt_s"]) >= float(r["first_rt_s"]) > 0
    sidecar = json.loads(tsv.with_suffix(".json").read_text())
    assert sidecar["SessionInfo"]["participant_id"] == "P001" and "rt_s" in sidecar
    for path in data.rglob("*"):  # every data file the session wrote
        if path.is_file():
            text = path.read_text(encoding="utf-8")
            for value in IDENTITY.values():
                assert value not in text, f"{value!r} found in {path}"
    assert "P001\t34\tfemale" in (data / "participants.tsv").read_text()
    # a second session of the same participant gets a new number; nothing is overwritten
    before = tsv.read_bytes()
    proc = run(session_cmd(study, data, write_plan(tmp_path), "--participant", "P001"), tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (data / "sub-P001" / "ses-2" / "beh").is_dir() and tsv.read_bytes() == before


def test_killed_session_loses_nothing_and_resumes(study, tmp_path):
    data = tmp_path / "data"
    kill_after = random.Random().randint(1, 4)
    proc = subprocess.Popen(session_cmd(study, data, write_plan(tmp_path, delay_s=0.08), "--participant", "P007"),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env(tmp_path))
    tsv = data / "sub-P007" / "ses-1" / "beh" / "sub-P007_ses-1_task-rating_beh.tsv"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if tsv.exists() and len(read_rows(tsv)) >= kill_after:
            break
        time.sleep(0.005)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    rows = read_rows(tsv)  # parses
    assert len(rows) >= kill_after
    for r in rows:  # every confirmed answer is on disk, as given
        assert r["response_key"] == str(ANSWERS[r["trial_index"]])
    resumed = run(session_cmd(study, data, write_plan(tmp_path), "--participant", "P007", "--resume"), tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    final = read_rows(tsv)
    assert sorted(int(r["trial_index"]) for r in final) == list(range(6))  # each trial exactly once
    assert {r["attempt"] for r in final[len(rows):]} == {"2"}
    assert all(r["response_key"] == str(ANSWERS[r["trial_index"]]) for r in final)
    # each typed field went into its own field of the identity store
    store = IdentityStore(tmp_path / "data.private" / "identities.enc", tmp_path / "identity.key")
    assert store.load() == {"P007": IDENTITY}


def test_refusal_stores_nothing_but_its_time(study, tmp_path):
    data = tmp_path / "data"
    proc = run(session_cmd(study, data, write_plan(tmp_path, consent="refuse"), "--participant", "new"), tmp_path)
    assert proc.returncode == 3, proc.stderr
    assert not any(p.is_file() for p in data.rglob("*")) if data.exists() else True
    records = (tmp_path / "data.private" / "consent_records.jsonl").read_text().splitlines()
    assert len(records) == 1 and set(json.loads(records[0])) == {"decision", "time"}


def test_withdraw_from_the_command_line(study, tmp_path):
    data = tmp_path / "data"
    assert run(session_cmd(study, data, write_plan(tmp_path), "--participant", "new"), tmp_path).returncode == 0
    base = [sys.executable, "-m", "studies", "participant"]
    listing = run(base + ["list", "--data", str(data)], tmp_path)
    assert "P001\tactive\t1" in listing.stdout and "Ada" not in listing.stdout
    out = run(base + ["withdraw", "P001", "--data", str(data), "--yes"], tmp_path)
    assert out.returncode == 0 and "deleted 2 data files, 1 consent records, identity entry deleted" in out.stdout
    again = run(session_cmd(study, data, write_plan(tmp_path), "--participant", "P001"), tmp_path)
    assert again.returncode == 2 and "participant P001 withdrew on" in again.stderr


def test_ratings_by_clicking_the_slider(study, tmp_path):
    data = tmp_path / "data"
    proc = run(session_cmd(study, data, write_plan(tmp_path, input="mouse", delay_s=0.05), "--participant", "new"),
               tmp_path)
    assert proc.returncode == 0, proc.stderr
    rows = read_rows(next(data.glob("sub-P001/ses-1/beh/*_beh.tsv")))
    ratings = [r for r in rows if r["question_type"] == "rating"]
    assert len(ratings) == 3
    for r in ratings:  # a first click on another tick, then the intended one
        assert r["response_source"] == "mouse" and r["changes"] == "1"
        assert r["response_key"] == str(ANSWERS[r["trial_index"]])
    assert all(r["response_source"] == "keyboard" for r in rows if r["question_type"] == "choice")


def test_no_screen_or_oversized_window_is_refused_before_anything_opens(study, tmp_path):
    import yaml

    data = tmp_path / "data"
    plan = write_plan(tmp_path)
    no_display = {k: v for k, v in env(tmp_path).items() if k != "DISPLAY"}
    proc = subprocess.run(session_cmd(study, data, plan, "--participant", "new"), capture_output=True, text=True,
                          timeout=120, env=no_display)
    assert proc.returncode == 2 and "no screen to open the session window on" in proc.stderr
    spec = yaml.safe_load(study.read_text())
    spec["display"]["size"] = [5000, 4000]
    big = study.parent / "big.yaml"
    big.write_text(yaml.safe_dump(spec))
    proc = run(session_cmd(big, data, plan, "--participant", "new"), tmp_path)
    assert proc.returncode == 2
    assert "big.yaml: display.size 5000x4000 is larger than screen 0 (1920x1200)" in proc.stderr
    assert not list(data.glob("sub-*"))   # nothing recorded


def _wait_rows(tsv, count, proc, timeout=120):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        if tsv.exists() and len(read_rows(tsv)) >= count:
            return
        time.sleep(0.01)
    raise AssertionError(f"{tsv} never reached {count} rows")


def test_two_sessions_started_together_get_different_ids(study, tmp_path):
    data = tmp_path / "data"
    plans = [write_plan(tmp_path, f"plan{k}.json", fields={"gender": "male", "age": str(30 + k), "name": f"N{k}"})
             for k in range(2)]
    procs = [subprocess.Popen(session_cmd(study, data, plan, "--participant", "new"), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, env=env(tmp_path)) for plan in plans]
    outs = [p.communicate(timeout=240) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    ids = sorted(r["participant_id"] for r in StudyRegistry(data, key_file=tmp_path / "identity.key").participants())
    assert ids == ["P001", "P002"]
    store = IdentityStore(tmp_path / "data.private" / "identities.enc", tmp_path / "identity.key").load()
    consents = [json.loads(line) for line in (tmp_path / "data.private" / "consent_records.jsonl").read_text()
                .splitlines()]
    assert sorted(store) == ids == sorted(c["participant_id"] for c in consents)   # one of each per person
    assert {v["name"] for v in store.values()} == {"N0", "N1"}
    assert all(len(read_rows(t)) == 6 for t in data.glob("sub-*/ses-1/beh/*_beh.tsv"))


@pytest.mark.parametrize("fault, reason", [(errno.EROFS, "read-only"), (errno.ENOSPC, "the disk is full")])
def test_a_disk_that_fails_mid_session_keeps_every_answer_and_resumes(study, tmp_path, monkeypatch, capsys, fault,
                                                                       reason):
    """The data folder turns read-only or fills up after the third answer: one line, exit
    2, the confirmed answers on disk, and --resume finishes the session."""
    import studies.datafiles as datafiles
    from studies.cli import main

    monkeypatch.setenv("AFFECTLAB_KEY_FILE", str(tmp_path / "identity.key"))
    real, calls = datafiles.write_all, []

    def failing(fd, data, path):
        calls.append(path)
        if len(calls) > 5:   # the sidecar, the header, three answers; then the disk fails
            raise OSError(fault, os.strerror(fault))
        return real(fd, data, path)

    monkeypatch.setattr(datafiles, "write_all", failing)
    args = ["session", "run", str(study), "--data", str(tmp_path / "data"), "--autopilot",
            str(write_plan(tmp_path, delay_s=0.02)), "--participant", "P003"]
    assert main(args) == 2
    err = [line for line in capsys.readouterr().err.splitlines() if "error" in line]
    assert len(err) == 1 and "StorageError" in err[0] and reason in err[0] and "--resume" in err[0], err
    tsv = tmp_path / "data" / "sub-P003" / "ses-1" / "beh" / "sub-P003_ses-1_task-rating_beh.tsv"
    kept = read_rows(tsv)
    assert len(kept) == 3 and all(r["response_key"] == str(ANSWERS[r["trial_index"]]) for r in kept)
    monkeypatch.setattr(datafiles, "write_all", real)
    assert main(args + ["--resume"]) == 0
    assert sorted(int(r["trial_index"]) for r in read_rows(tsv)) == list(range(6))


@pytest.fixture(scope="module")
def killed_at_header(tmp_path_factory):
    """A real session process of P004 killed once its session file holds the header and no
    answer yet: its study, data folder, consent records and key, for each test to copy."""
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy sessions")
    tmp = tmp_path_factory.mktemp("killed_at_header")
    study, data = make_study(tmp / "study"), tmp / "data"
    # slow answers, so that the kill comes before the session ends; the optional fields are
    # left empty (a few seconds to the header, not twenty of typing at this pace)
    slow = write_plan(tmp, "slow.json", delay_s=0.3, fields={"gender": "female", "age": "34"})
    killed = subprocess.Popen(session_cmd(study, data, slow, "--participant", "P004"),
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env(tmp))
    _wait_rows(data / "sub-P004" / "ses-1" / "beh" / "sub-P004_ses-1_task-rating_beh.tsv", 0, killed)
    killed.kill()
    killed.wait(timeout=30)
    return tmp, study


@pytest.mark.parametrize("damage, repaired", [("", True), ("participant_id\tsess", True), ("P001\t1\t1\n", False)])
def test_a_session_file_with_a_missing_or_torn_header_is_repaired_or_refused(killed_at_header, tmp_path, damage,
                                                                             repaired):
    # the killed session is shared (one process killed, not three); each damage is done to a copy of it
    killed, study = killed_at_header
    for name in ("data", "data.private"):
        shutil.copytree(killed / name, tmp_path / name, symlinks=True)
    shutil.copy2(killed / "identity.key", tmp_path / "identity.key")
    data = tmp_path / "data"
    tsv = data / "sub-P004" / "ses-1" / "beh" / "sub-P004_ses-1_task-rating_beh.tsv"
    tsv.write_text(damage)
    resumed = run(session_cmd(study, data, write_plan(tmp_path), "--participant", "P004", "--resume"), tmp_path)
    if repaired:
        assert resumed.returncode == 0, resumed.stderr
        assert sorted(int(r["trial_index"]) for r in read_rows(tsv)) == list(range(6))
    else:
        assert resumed.returncode == 2 and "does not start with its header" in resumed.stderr, resumed.stderr
        assert len(resumed.stderr.strip().splitlines()) == 1 and tsv.read_text() == damage


@pytest.mark.skipif(not shutil.which("bids-validator"), reason="bids-validator (npm, 1.x) not installed: "
                                                               "scripts/setup.sh installs it as root")
def test_the_data_folder_is_valid_bids_after_sessions_and_a_withdrawal(study, tmp_path):
    data = tmp_path / "data"
    for pid in ("P001", "P002"):
        assert run(session_cmd(study, data, write_plan(tmp_path), "--participant", pid), tmp_path).returncode == 0
    withdrawn = run([sys.executable, "-m", "studies", "participant", "withdraw", "P002", "--data", str(data),
                     "--yes"], tmp_path)
    assert withdrawn.returncode == 0, withdrawn.stderr
    proc = subprocess.run(["bids-validator", str(data), "--json", "--ignoreNiftiHeaders"], capture_output=True,
                          text=True, timeout=300)
    report = json.loads(proc.stdout)
    errors = report["issues"]["errors"]
    assert errors == [], [(e["key"], e.get("reason")) for e in errors]
