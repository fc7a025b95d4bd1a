"""The affectlab command: the installed console script as a real subprocess once, the
subcommands in this process (``studies.cli.main``, the ``cli`` fixture of conftest)."""
import csv
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from motion_core import read_bvh

from .conftest import TEST_DATA, requires_bandai, BANDAI
from .test_asf_amc import make_amc

BIN = Path(sys.executable).parent / "affectlab"


def console(*args):
    """The installed ``affectlab`` script in its own process."""
    cmd = [str(BIN)] if BIN.exists() else [sys.executable, "-m", "studies"]
    return subprocess.run(cmd + [str(a) for a in args], capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONWARNINGS": "ignore"})


@pytest.fixture
def run(cli):
    def call(*args, ok=True):
        proc = cli(*args)
        if ok:
            assert proc.returncode == 0, proc.stderr
        return proc
    return call


def test_console_script_is_installed(tmp_path):
    assert BIN.exists() or shutil.which("affectlab"), "the affectlab console script is not installed"
    out = tmp_path / "w.bvh"
    proc = console("walker", "--cycles", "2", "-o", out)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(console("info", out, "--json").stdout)["frames"] == read_bvh(out).n_frames


def test_walker_then_info_json(tmp_path, run):
    out = tmp_path / "w.bvh"
    run("walker", "--style", "sad", "--actor", "2", "--cycles", "3", "-o", out)
    facts = json.loads(run("info", out, "--json").stdout)
    clip = read_bvh(out)
    assert facts["frames"] == clip.n_frames and facts["fps"] == pytest.approx(60.0)
    assert facts["n_joints"] == 21 and facts["n_dofs"] == clip.n_dofs
    assert facts["family"] == "common_bvh" and set(facts["regions"]) == {"H", "T", "A", "L"}
    text = run("info", out).stdout
    assert "common_bvh" in text and "region L" in text


@requires_bandai
def test_info_on_bandai(run):
    facts = json.loads(run("info", BANDAI / "dataset-1" / "dataset-1_walk_sad_001.bvh", "--json").stdout)
    assert facts["family"] == "bandai" and facts["n_dofs"] == 132 and facts["fps"] == pytest.approx(30.0, rel=1e-4)


def test_cycles_writes_loopable_bvh_and_a_table(tmp_path, run):
    walk = tmp_path / "walk.bvh"
    run("walker", "--cycles", "4", "-o", walk)
    run("cycles", walk, "-o", tmp_path / "cycles")
    rows = list(csv.DictReader(open(tmp_path / "cycles" / "cycles.csv")))
    accepted = [r for r in rows if r["accepted"] == "1"]
    assert len(accepted) >= 3  # 4 full cycles; the ramping first and last are not whole
    for r in accepted:
        clip = read_bvh(tmp_path / "cycles" / r["file"])
        assert clip.n_frames == int(r["stop"]) - int(r["start"])
        assert float(r["closure_percent_height"]) < 2.0


def test_cycles_manual_ranges_and_bad_ranges(tmp_path, run):
    walk = tmp_path / "walk.bvh"
    run("walker", "--cycles", "2", "-o", walk)
    run("cycles", walk, "-o", tmp_path / "c", "--ranges", "10:70,70:130")
    assert len(list((tmp_path / "c").glob("*.bvh"))) == 2
    proc = run("cycles", walk, "-o", tmp_path / "c", "--ranges", "10-70", ok=False)
    assert proc.returncode == 2
    assert "--ranges: expected START:STOP pairs separated by commas; got '10-70'" in proc.stderr


def test_convert_amc_to_bvh(tmp_path, run):
    amc, _ = make_amc(tmp_path)
    shutil.copy(TEST_DATA / "tiny_cmu.asf", tmp_path / "07.asf")  # found by the CMU subject prefix
    out = tmp_path / "out.bvh"
    run("convert", amc, out)
    assert read_bvh(out).n_frames == 4


def test_errors_are_one_line_with_exit_status_2(tmp_path, run):
    bad = tmp_path / "walk.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n")
    proc = run("info", bad, ok=False)
    assert proc.returncode == 2
    assert proc.stderr.strip() == ("affectlab info: error: MotionFormatError: walk.bvh line 10: "
                                   "expected 1 channel values, got 2")
    proc = run("info", tmp_path / "walk.xyz", ok=False)
    assert "unknown file type '.xyz'; allowed: .bvh (BVH), .amc (AMC (with its ASF)), .c3d (C3D)" in proc.stderr


@pytest.mark.slow
def test_demo_runs_and_says_where_its_output_went(tmp_path, run):
    out = tmp_path / "demo"
    proc = run("demo", "-o", out, "--actors", "1", "--trials", "1", "--quiet")
    assert str(out.resolve()) in proc.stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["synthetic"] is True and summary["walks"] == 7
    for style, s in summary["per_style"].items():
        assert s["accepted"] >= 4, style
        assert s["median_duration_s"] == pytest.approx(s["median_true_period_s"], rel=0.05)
    assert (out / "cycles.png").stat().st_size > 10_000
    assert "SYNTHETIC" in (out / "summary.md").read_text()
    averages = json.loads((out / "stimuli" / "manifest.json").read_text())["stimuli"]
    assert averages and all(s["synthetic"] is True for s in averages)     # the walker's averages are labelled
    additivity = json.loads((out / "additivity" / "manifest.json").read_text())
    assert additivity["synthetic"] is True and all(s["synthetic"] is True for s in additivity["stimuli"])
    assert "SIMULATED DATA" in (out / "additivity" / "report" / "report.html").read_text()
    # the short recognition run: Table 8.1 of both protocols on the walker, labelled as such
    assert "recognition/report.html" in proc.stdout and "recognition (Table 8.1, grouped protocol)" in proc.stdout
    assert "SYNTHETIC MOTION" in (out / "recognition" / "report.html").read_text()
    rates = summary["recognition"]["percent_correct"]
    assert set(rates) == {f"{p} {f}" for p in ("thesis", "grouped") for f in ("KNN", "SVM", "RBFNN")}
    assert all(50 < v <= 100 for v in rates.values())
    assert json.loads((out / "recognition" / "table_8_1_grouped.json").read_text())["synthetic"] is True
