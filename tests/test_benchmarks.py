"""Every benchmark still runs: each script in benchmarks/ with ``--quick`` (its smallest
size), in its own process as a developer runs it, prints as its last line one JSON object
with every key its docstring names after ``JSON line:``, and a ratio to a baseline
measured in the same run that is a positive, finite number."""
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.browser_helpers import CHROMIUM
from tests.conftest import SHARED_DATA, bandai_files

ROOT = Path(__file__).resolve().parents[1]
BENCHMARKS = sorted(p for p in (ROOT / "benchmarks").glob("*.py") if not p.name.startswith("_"))
NEEDS_BANDAI = {"rbf_rmse", "segmentation_table", "style_bandai", "warp_quality"}
NEEDS_CHROMIUM = {"editor_speed", "online_frames"}
FIGURE_ARGUMENTS = {"rbf_rmse": lambda tmp: ["--out", str(tmp)],          # figures into tmp, not the checkout
                    "warp_quality": lambda tmp: ["--out", str(tmp / "warp_quality.png")]}
QUICK_SECONDS = 240          # a --quick run is seconds; this only stops a hung one


def documented_keys(path: Path) -> list:
    """The keys the script's docstring names after ``JSON line:`` (up to ``(ratio``)."""
    found = re.search(r"JSON line:(.*?)\(ratio", path.read_text(encoding="utf-8"), re.S)
    assert found, f"{path.name}: its docstring names no 'JSON line:' keys"
    return [k for k in re.split(r"[,\s]+", found.group(1)) if k]


def test_the_benchmarks_are_found_and_document_their_json():
    names = {p.stem for p in BENCHMARKS}
    assert {"additivity_recovery", "warp_speed", "editor_speed"} <= names
    assert NEEDS_BANDAI | NEEDS_CHROMIUM <= names
    for path in BENCHMARKS:
        assert {"benchmark", "quick", "ratio", "baseline"} <= set(documented_keys(path)), path.name


@pytest.mark.slow
@pytest.mark.parametrize("script", BENCHMARKS, ids=lambda p: p.stem)
def test_a_quick_run_prints_its_json_line(script, tmp_path):
    if script.stem in NEEDS_BANDAI and not bandai_files():
        pytest.skip(f"{script.name} needs the shared Bandai data ({SHARED_DATA}; set AFFECTLAB_SHARED_DATA)")
    if script.stem in NEEDS_CHROMIUM and not CHROMIUM.exists():
        pytest.skip(f"{script.name} needs Debian's chromium at {CHROMIUM} (scripts/setup.sh installs it)")
    env = {**os.environ, "AFFECTLAB_SHARED_DATA": str(SHARED_DATA), "PYTHONPATH": str(ROOT),
           "MPLBACKEND": "Agg"}
    extra = FIGURE_ARGUMENTS.get(script.stem, lambda tmp: [])(tmp_path)
    proc = subprocess.run([sys.executable, str(script), "--quick", *extra], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=QUICK_SECONDS)
    assert proc.returncode == 0, f"{script.name} --quick exited {proc.returncode}:\n{proc.stderr[-3000:]}"
    lines = proc.stdout.strip().splitlines()
    assert lines, f"{script.name} printed nothing"
    facts = json.loads(lines[-1])
    missing = [k for k in documented_keys(script) if k not in facts]
    assert not missing, f"{script.name}: the JSON line lacks {missing}"
    assert facts["benchmark"] == script.stem and facts["quick"] is True
    ratio = facts["ratio"]
    assert isinstance(ratio, (int, float)) and math.isfinite(ratio) and ratio > 0, (script.name, ratio)
    assert isinstance(facts["baseline"], str) and facts["baseline"], script.name


def test_the_display_check_writes_only_into_its_own_folder(tmp_path):
    """A folder of other things is refused in one line, exit 2, before a window opens, and
    left as it was (the output rule of motion_core.infrastructure.outputs)."""
    foreign = tmp_path / "study_data"
    foreign.mkdir()
    (foreign / "display_timing.png").write_text("a participant's file")
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "display_timing.py"), "--quick", "--out",
                           str(foreign)], env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True,
                          text=True, timeout=QUICK_SECONDS)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "holds no earlier display timing check" in proc.stderr
    assert [p.name for p in foreign.iterdir()] == ["display_timing.png"]
    assert (foreign / "display_timing.png").read_text() == "a participant's file"
