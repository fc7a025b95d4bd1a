"""Every written media file is checked (issue 20): ffmpeg's exit status and a decode of the
first and last frame before a stimulus counts, on a disk that really fills; a damaged
stimulus in a built study is named in one line by `session run`, `preview` and
`stimuli sheet`, never `OSError: OSError`."""
import json
import os
import shutil
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
import yaml

from motion_core.errors import MediaError
from stimuli.output import sha256, write_gif, write_mp4
from stimuli.video import check_decodes, check_frames, reason
from studies.additivity.build import build_study
from studies.additivity.config import validate_additivity

from .conftest import ROOT, run_cli
from .full_disk import fill, mounted

SMALL = {"study": "add", "seed": 1, "cycles_per_class": 4, "neutral": "neutral",
         "classes": {s: {"walker": {"style": s, "actors": 1, "trials": 2, "cycles": 3}}
                     for s in ("neutral", "happy", "sad")},
         "display": {"width": 160, "height": 120, "dot_radius": 2, "line_width": 1},
         "consent_values": json.loads((ROOT / "tests" / "consent_values.json").read_text())}
NEEDS_ROOT = pytest.mark.skipif(os.geteuid() != 0, reason="mounting a small tmpfs needs root")


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """A real additivity build (31 stimuli at 160x120) and its definition."""
    base = tmp_path_factory.mktemp("media")
    (base / "small.yaml").write_text(yaml.safe_dump(SMALL))
    build_study(validate_additivity(SMALL), base / "build", progress=False)
    return base


def damaged_copy(built, tmp_path, stimulus, damage):
    """A copy of the build whose ``stimuli/<stimulus>.mp4`` is damaged by ``damage(bytes)``."""
    out = tmp_path / "build"
    shutil.copytree(built / "build", out)
    mp4 = out / "stimuli" / f"{stimulus}.mp4"
    mp4.write_bytes(damage(mp4.read_bytes()))
    return out


def process(*args, timeout=240):
    """``affectlab ARGS`` in its own process: for a build raced by a thread that fills the
    disk, and for a preview, which opens a PsychoPy window."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, "-m", "studies", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, env=env)


def one_line(proc):
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr and "OSError: OSError" not in proc.stderr
    return lines[0]


def frames(n=12, size=(120, 160)):
    out = np.zeros((n, *size, 3), np.uint8)
    for k in range(n):  # a bright square that moves: not a still a decoder could fake
        out[k, 40:60, 10 * k:10 * k + 20] = 255
    return out


# -- the checks themselves -------------------------------------------------------------
def test_a_video_that_does_not_decode_to_what_was_sent_is_refused(tmp_path):
    sent = frames()
    path = write_mp4(sent, tmp_path / "walk.mp4", 30)
    check_frames(path, sent)                                   # what was written decodes
    assert path.stat().st_mode & 0o777 == 0o644 and [p.name for p in tmp_path.iterdir()] == ["walk.mp4"]
    with pytest.raises(MediaError, match=r"walk.mp4: the written video holds more than the 6 frames sent"):
        check_frames(path, sent[:6])
    with pytest.raises(MediaError, match=r"walk.mp4: the written video's last frame \(frame 24\) does not decode"):
        check_frames(path, np.concatenate([sent, sent]))
    with pytest.raises(MediaError, match=r"walk.mp4: the written video's first frame decodes to another picture"):
        check_frames(path, 255 - sent)
    (tmp_path / "cut.mp4").write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    with pytest.raises(MediaError, match=r"cut.mp4: the written video cannot be decoded: moov atom not found"):
        check_frames(tmp_path / "cut.mp4", sent)


def test_ffmpeg_reason_is_one_phrase_without_the_banner():
    text = ("Could not load meta information\n=== stderr ===\nffmpeg version n9 Copyright\n  built with gcc\n"
            "  libavutil      61.  1.102\n[in#0 @ 0x5567ee58e000] moov atom not found\n"
            "Error opening input files: Invalid data found when processing input")
    assert reason(text) == "moov atom not found; Error opening input files: Invalid data found when processing input"
    assert reason(b"") == "no message from ffmpeg"


@NEEDS_ROOT
def test_a_full_then_freed_disk_never_leaves_an_undecodable_video(tmp_path):
    mnt = mounted(tmp_path)
    try:
        filler = fill(mnt)
        for writer, name in ((lambda p: write_mp4(frames(), p, 30), "walk.mp4"),
                             (lambda p: write_gif(frames(), p, 30), "walk.gif")):
            with pytest.raises(MediaError, match=rf"{name}: "):
                writer(mnt / name)
            assert not [p.name for p in mnt.iterdir() if p != filler]  # neither the file nor a temporary one
        filler.unlink()                                                # the disk frees: the next write counts
        check_decodes(write_mp4(frames(), mnt / "walk.mp4", 30), "walk")
        write_gif(frames(), mnt / "walk.gif", 30)
    finally:
        subprocess.run(["umount", str(mnt)])


# -- a build on a disk that fills while it renders ---------------------------------------
def fill_when_a_video_is_written(mnt, since_ns):
    """In the background: once the build writes a new MP4 anywhere on ``mnt`` (temporary
    names included), fill the disk. Returns the thread and an event set when filled."""
    filled, stop = threading.Event(), threading.Event()

    def watch():
        while not stop.is_set():
            for folder, _, names in os.walk(mnt):
                for name in names:
                    path = os.path.join(folder, name)
                    try:
                        new = ".mp4" in name and os.stat(path).st_mtime_ns > since_ns
                    except OSError:
                        new = False  # renamed or removed while we looked
                    if new:
                        fill(mnt)
                        filled.set()
                        return
            time.sleep(0.005)

    thread = threading.Thread(target=watch, daemon=True)
    thread.start()
    return thread, filled, stop


@NEEDS_ROOT
def test_a_rebuild_on_a_disk_that_fills_while_rendering_fails_in_one_line(built, tmp_path):
    mnt = mounted(tmp_path)
    try:
        out = mnt / "build"
        shutil.copytree(built / "build", out)                      # the earlier build, on the small disk
        start = time.time_ns()
        thread, filled, stop = fill_when_a_video_is_written(mnt, start)
        proc = process("additivity", "build", built / "small.yaml", "-o", out, "--overwrite", "--quiet")
        stop.set()
        thread.join()
        assert filled.is_set(), "the build wrote no video before it ended"
        line = one_line(proc)
        assert "MediaError" in line and ".mp4: ffmpeg could not write the video" in line, line
        assert "No space left on device" in line, line
        (mnt / "filler").unlink()                                   # the disk frees again
        # whatever the rebuild left: every video the manifest lists decodes and matches its checksum
        manifest = json.loads((out / "manifest.json").read_text())
        for s in manifest["stimuli"]:
            check_decodes(out / s["file"], s["id"])
            assert sha256(out / s["file"]) == s["sha256"], s["file"]
        assert not [p for p in out.rglob("*.tmp")]
    finally:
        subprocess.run(["umount", str(mnt)])


# -- a damaged stimulus in a built study, found later -----------------------------------
def truncated(data):
    return data[: len(data) // 2]


def garbled(data):
    """The middle third overwritten (the index, at the end, left intact)."""
    n = len(data)
    rng = np.random.default_rng(0)
    return data[: n // 3] + rng.integers(0, 256, n // 3, dtype=np.uint8).tobytes() + data[2 * (n // 3):]


@pytest.fixture
def display():
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy sessions")


def test_a_stimulus_damaged_in_the_middle_is_found_by_a_whole_decode(built, tmp_path):
    out = damaged_copy(built, tmp_path, "happy_H", garbled)
    check_decodes(built / "build" / "stimuli" / "happy_H.mp4", "stimulus happy_H")   # the undamaged one
    with pytest.raises(MediaError, match=r"^stimulus happy_H: cannot be decoded: Invalid NAL unit size"):
        check_decodes(out / "stimuli" / "happy_H.mp4", "stimulus happy_H")


def test_session_run_names_a_damaged_stimulus_before_anyone_takes_part(built, tmp_path, display):
    out = damaged_copy(built, tmp_path, "happy_H", truncated)
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"consent": "agree", "fields": {"gender": "female", "age": "30"}}))
    line = one_line(run_cli("session", "run", out / "study.yaml", "--data", out / "data", "--participant", "new",
                        "--autopilot", plan, "--experimenter", "RA"))
    assert "MediaError: stimulus happy_H (stimuli/happy_H.mp4): cannot be decoded: moov atom not found" in line, line
    assert not [p for p in (out / "data").rglob("*_beh.tsv")]      # no session was started


def test_preview_names_a_damaged_stimulus(built, tmp_path, display):
    out = damaged_copy(built, tmp_path, "sad_full", truncated)
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"delay_s": 0.02}))
    line = one_line(process("preview", out, "--stimulus", "sad_full", "--autopilot", plan))
    assert ("MediaError: stimulus sad_full, validate_sad (stimuli/sad_full.mp4): cannot be decoded: moov atom not "
            "found") in line, line


def test_the_stimulus_sheet_names_a_damaged_stimulus(built, tmp_path):
    out = damaged_copy(built, tmp_path, "neutral", lambda data: b"")
    line = one_line(run_cli("stimuli", "sheet", out, "-o", tmp_path / "sheet.png"))
    assert "MediaError: stimulus neutral (stimuli/neutral.mp4): cannot be decoded: " in line, line
    assert not (tmp_path / "sheet.png").exists()
