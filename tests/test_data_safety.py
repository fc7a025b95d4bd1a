"""Participants' data against faults and hostile input (issue: nothing lost, mixed up or
leaked): one test per fault of the issue's table, each on the real code path."""
import errno
import json
import os
import subprocess
import sys
import time

import pytest

from consent.forms import load_form
from consent.identity import IdentityStore, IdentityStoreError
from consent.registry import BusyError, StudyRegistry, WithdrawnError
from motion_core.errors import ConfigError, MotionFormatError, ParameterError, StorageError
from motion_core.infrastructure.storage import replace_file

from .conftest import run_cli
from .full_disk import fill, mounted
from .study_fixture import make_study, study_spec

FORM = None


def form():
    global FORM
    FORM = FORM or load_form("example")
    return FORM


def consent(reg, pid, **identity):
    reg.record_consent(pid, form(), experimenter="RA", age=30, gender="female", identity=identity)


# -- identity store: short writes, full disks, concurrent writers, planted symlinks ---------
def test_a_short_write_leaves_every_earlier_identity_readable(tmp_path, monkeypatch):
    store = IdentityStore(tmp_path / "private" / "ids.enc", tmp_path / "key")
    store.add("P001", {"name": "Ada"})
    real_write = os.write

    def short(fd, data):  # the disk takes half of what it is given, then nothing
        return real_write(fd, bytes(data)[: max(1, len(data) // 2)]) if len(data) > 1 else 0

    monkeypatch.setattr(os, "write", short)
    with pytest.raises(StorageError, match=r"short write"):
        store.add("P002", {"name": "Grace"})
    monkeypatch.setattr(os, "write", real_write)
    assert store.load() == {"P001": {"name": "Ada"}}
    assert not [p for p in store.path.parent.iterdir() if p.name.endswith(".tmp")]  # no temporary file left


def test_enospc_is_one_line_and_loses_nothing(tmp_path, monkeypatch):
    store = IdentityStore(tmp_path / "private" / "ids.enc", tmp_path / "key")
    store.add("P001", {"name": "Ada"})

    def full(fd, data):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "write", full)
    with pytest.raises(StorageError, match=r"ids.enc.previous: the disk is full; the previous version is unchanged"):
        store.add("P002", {"name": "Grace"})
    monkeypatch.undo()
    assert store.load() == {"P001": {"name": "Ada"}}


@pytest.mark.skipif(os.geteuid() != 0, reason="mounting a small tmpfs needs root")
def test_a_real_full_disk_keeps_the_store(tmp_path):
    mnt = mounted(tmp_path, "64k")
    try:
        store = IdentityStore(mnt / "ids.enc", tmp_path / "key")
        store.add("P001", {"name": "Ada", "email": "ada@example.org"})
        fill(mnt)
        with pytest.raises(StorageError, match=r"the disk is full"):
            store.add("P002", {"name": "x" * 150, "email": "y" * 150})
        assert store.load() == {"P001": {"name": "Ada", "email": "ada@example.org"}}
    finally:
        subprocess.run(["umount", str(mnt)])


def _add_many(path, key, start, count):
    store = IdentityStore(path, key)
    for k in range(start, start + count):
        store.add(f"P{k:03d}", {"name": f"person {k}"})


def test_concurrent_writers_lose_no_entry(tmp_path):
    from concurrent.futures import ProcessPoolExecutor

    path, key = tmp_path / "private" / "ids.enc", tmp_path / "key"
    IdentityStore(path, key).add("P000", {"name": "first"})   # the key exists before the writers start
    with ProcessPoolExecutor(4) as pool:
        list(pool.map(_add_many, [path] * 4, [key] * 4, [1, 31, 61, 91], [30] * 4))
    assert len(IdentityStore(path, key).load()) == 121


def test_a_planted_symlink_does_not_redirect_the_write(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("do not touch")
    target = tmp_path / "file.txt"
    for name in ("file.txt.tmp", ".file.txt.tmp"):
        (tmp_path / name).symlink_to(victim)
    replace_file(target, "new content")
    assert victim.read_text() == "do not touch" and target.read_text() == "new content"
    assert not target.is_symlink()


def test_a_damaged_store_is_recovered_from_its_previous_generation(tmp_path):
    store = IdentityStore(tmp_path / "private" / "ids.enc", tmp_path / "key")
    store.add("P001", {"name": "Ada"})
    store.add("P002", {"name": "Grace"})
    store.path.write_bytes(store.path.read_bytes()[:40])          # damaged outside affectlab
    with pytest.raises(IdentityStoreError, match=r"previous generation .* 'affectlab participant recover'"):
        store.load()
    assert store.recover() == 1 and store.load() == {"P001": {"name": "Ada"}}


# -- withdrawal --------------------------------------------------------------------------
def _registry(tmp_path, key="key"):
    return StudyRegistry(tmp_path / "data", key_file=tmp_path / key, study="t")


def _with_data(tmp_path, pid="P001"):
    reg = _registry(tmp_path)
    consent(reg, pid, name="Ada Lovelace")
    beh = tmp_path / "data" / f"sub-{pid}" / "ses-1" / "beh"
    beh.mkdir(parents=True)
    (beh / f"sub-{pid}_ses-1_task-t_beh.tsv").write_text("participant_id\tresponse\n" + f"{pid}\t3\n")
    return reg


def _snapshot(tmp_path):
    return {str(p.relative_to(tmp_path)): p.read_bytes() for p in tmp_path.rglob("*")
            if p.is_file() and not p.name.endswith(".lock")}


def test_withdrawal_without_or_with_the_wrong_key_changes_nothing(tmp_path):
    reg = _with_data(tmp_path)
    before = _snapshot(tmp_path)
    (tmp_path / "key").rename(tmp_path / "key.away")
    with pytest.raises(IdentityStoreError, match=r"encrypted with a key that is not at"):
        _registry(tmp_path).withdraw("P001")
    (tmp_path / "wrong").write_bytes(__import__("cryptography.fernet").fernet.Fernet.generate_key())
    with pytest.raises(IdentityStoreError, match=r"cannot be decrypted"):
        _registry(tmp_path, "wrong").withdraw("P001")
    (tmp_path / "key.away").rename(tmp_path / "key")
    (tmp_path / "wrong").unlink()
    assert _snapshot(tmp_path) == before                           # nothing was deleted or written
    removed = reg.withdraw("P001")
    assert removed["files"] == 1 and removed["consent_records"] == 1 and removed["identity"]
    assert "P001" not in reg.identities.load() and not (tmp_path / "data" / "sub-P001").exists()
    assert reg.next_id() == "P002"                                 # a withdrawn id is never handed out again


def test_an_interrupted_withdrawal_is_finished_by_a_retry(tmp_path, monkeypatch):
    reg = _with_data(tmp_path)
    monkeypatch.setattr(reg.identities, "remove", lambda pid: (_ for _ in ()).throw(OSError(errno.EIO, "I/O error")))
    with pytest.raises(OSError):
        reg.withdraw("P001")
    assert reg.withdrawals()["P001"][1] == "pending"              # the id is already taken out
    with pytest.raises(WithdrawnError, match=r"withdrawal is not finished"):
        consent(reg, "P001")
    monkeypatch.undo()
    reg.withdraw("P001")
    assert reg.withdrawals()["P001"][1] == "complete" and reg.identities.load() == {}
    assert [r["participant_id"] for r in reg.status()] == ["P001"]
    with pytest.raises(WithdrawnError, match=r"already withdrawn"):
        reg.withdraw("P001")


# -- identifiers ---------------------------------------------------------------------------
@pytest.mark.parametrize("pid", ["P009\n", "P" * 301, "../x", "sub-..", "P 9", "P9.", "", "Pé"])
def test_bad_ids_are_refused_before_any_file_is_touched(tmp_path, pid):
    reg = _registry(tmp_path)
    with pytest.raises(ParameterError, match=r"participant id must be 1 to 32 letters and digits"):
        consent(reg, pid)
    with pytest.raises(ParameterError, match=r"participant id must be 1 to 32 letters and digits"):
        reg.withdraw(pid)
    assert not (tmp_path / "data").exists() and not (tmp_path / "key").exists()


def test_a_newline_id_on_the_command_line_is_one_line_and_writes_nothing(tmp_path):
    study = make_study(tmp_path / "study")
    proc = run_cli("session", "run", study, "--participant", "P009\n", "--data", tmp_path / "data", "--key-file",
                   tmp_path / "key")
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert "participant id must be 1 to 32 letters and digits" in proc.stderr
    assert not list((tmp_path / "data").glob("sub-*")) and not (tmp_path / "data" / "participants.tsv").exists()


# -- hostile configuration files -----------------------------------------------------------
BOMB = "\n".join(["a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]"] +
                 [f"{c}: &{c} [{', '.join(['*' + p] * 9)}]" for p, c in zip("abcdefgh", "bcdefghi")]) + "\n"


@pytest.mark.parametrize("content, message", [
    (BOMB.encode(), r"expands to more than 200000 values"),
    (("x: " + "[" * 3000 + "]" * 3000 + "\n").encode(), r"nested deeper than 40 levels"),
    (b"study: t\n\x00\x01\x02binary", r"is a binary file"),
    ("study: caf\u00e9\n".encode("latin-1"), r"line 1: study definition is not UTF-8 text"),
])
def test_hostile_yaml_fails_fast_with_one_line(tmp_path, content, message):
    (tmp_path / "study.yaml").write_bytes(content)
    t0 = time.perf_counter()
    proc = run_cli("session", "run", tmp_path / "study.yaml", "--participant", "new", "--data", tmp_path / "data",
                   "--key-file", tmp_path / "key")
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert "ConfigError" in proc.stderr and __import__("re").search(message, proc.stderr), proc.stderr
    assert time.perf_counter() - t0 < 15          # the refusal itself is instant
    assert not (tmp_path / "data").exists()       # refused before consent: nothing recorded


def test_hostile_yaml_is_refused_in_under_a_second(tmp_path):
    from studies.config import load_study

    (tmp_path / "bomb.yaml").write_text(BOMB)
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match="aliases used over and over"):
        load_study(tmp_path / "bomb.yaml")
    assert time.perf_counter() - t0 < 1.0


@pytest.mark.parametrize("edit, message", [
    (lambda s: s["blocks"][0].update(choices=5), r"blocks\[0\].choices: Input should be a valid list; got 5"),
    (lambda s: s["blocks"][1].update(scale=[1, 7]), r"blocks\[1\].scale: Input should be a valid dictionary"),
    (lambda s: s["display"].update(size="abc"), r"display.size: Input should be a valid tuple; got 'abc'"),
    (lambda s: s["blocks"][1]["scale"].update(maximum=7), r"blocks\[1\].scale: unknown key 'maximum'"),
    (lambda s: s["blocks"][1].update(name="validation"), r"blocks\[1\].name: two blocks are named 'validation'"),
])
def test_mistyped_study_files_name_file_line_and_key(tmp_path, edit, message):
    import yaml

    make_study(tmp_path)
    spec = study_spec()
    edit(spec)
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(spec, sort_keys=False))
    proc = run_cli("session", "run", tmp_path / "bad.yaml", "--participant", "new", "--data", tmp_path / "data",
                   "--key-file", tmp_path / "key")
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert __import__("re").search(r"bad.yaml line \d+: " + message, proc.stderr), proc.stderr


def test_a_key_file_inside_the_data_folder_is_refused_before_a_window_opens(tmp_path):
    study = make_study(tmp_path / "study")
    # a real process with no display: a window opened before the check would fail another way
    proc = subprocess.run([sys.executable, "-m", "studies", "session", "run", str(study), "--participant", "new",
                           "--data", str(tmp_path / "data"), "--key-file", str(tmp_path / "data" / "key")],
                          capture_output=True, text=True, timeout=120, env={**os.environ, "DISPLAY": ":nowhere"})
    assert proc.returncode == 2 and "identity key file" in proc.stderr and "is inside" in proc.stderr, proc.stderr


# -- motion files --------------------------------------------------------------------------
def test_ten_thousand_nested_joints_load_or_fail_cleanly():
    from motion_core import parse_bvh

    depth = 10_000
    lines = ["HIERARCHY", "ROOT j0", "{", "OFFSET 0 0 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
    for k in range(1, depth):
        lines += [f"JOINT j{k}", "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
    lines += ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * depth
    lines += ["MOTION", "Frames: 1", "Frame Time: 0.033333", " ".join(["0"] * 3 * depth)]
    try:
        clip = parse_bvh("\n".join(lines))
    except MotionFormatError as exc:
        assert len(str(exc)) < 300
    else:
        assert clip.skeleton.n_joints == depth


def test_quoted_tokens_in_bvh_errors_are_shortened():
    from motion_core import parse_bvh

    with pytest.raises(MotionFormatError) as caught:
        parse_bvh("HIERARCHY\nROOT " + "x" * 5000 + "\n{\nOFFSET a b c\n")
    assert len(str(caught.value)) < 300


# -- participant contact ---------------------------------------------------------------------
def test_contact_prints_the_identity_and_logs_the_access_without_it(tmp_path):
    _with_data(tmp_path)
    proc = run_cli("participant", "contact", "P001", "--data", tmp_path / "data", "--key-file", tmp_path / "key",
                   "--who", "Dr R")
    assert proc.returncode == 0, proc.stderr
    assert "Ada Lovelace" in proc.stdout
    log = (tmp_path / "data.private" / "access_log.jsonl").read_text()
    record = json.loads(log.splitlines()[-1])
    assert record["participant_id"] == "P001" and record["who"] == "Dr R" and "Ada" not in log


# -- BIDS ------------------------------------------------------------------------------------
def test_private_files_are_private_whatever_the_umask(tmp_path):
    old = os.umask(0)
    try:
        reg = _with_data(tmp_path)
    finally:
        os.umask(old)
    assert oct(reg.private_dir.stat().st_mode & 0o777) == "0o700"
    for p in reg.private_dir.rglob("*"):
        if p.is_file():
            assert p.stat().st_mode & 0o077 == 0, p


def test_two_studies_cannot_hold_one_lock_at_once(tmp_path):
    reg = _registry(tmp_path)
    other = _registry(tmp_path)
    with reg.lock():
        with pytest.raises(BusyError, match=r"locked by another session or command"):
            with other.lock(timeout=0.2):
                pass


def test_consent_form_values_are_escaped_in_the_html_form(tmp_path):
    from tests.study_fixture import CONSENT_VALUES

    values = {**CONSENT_VALUES, "researcher_name": "<script>alert('x')</script>", "compensation": "<b>$10</b>"}
    page = load_form("example").fill(**{k: str(v) for k, v in values.items()}).html()
    assert "<script>" not in page and "&lt;script&gt;alert(&#x27;x&#x27;)&lt;/script&gt;" in page
    assert "<b>$10</b>" not in page and "&lt;b&gt;$10&lt;/b&gt;" in page
