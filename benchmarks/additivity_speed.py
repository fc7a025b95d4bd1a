"""Seconds to build the additivity study's stimuli from the synthetic walker (31 videos:
neutral plus 2 x (full + 14 combinations), the thesis's 32 with the shared neutral walk
rendered once), and to analyse 25 simulated participants with every figure and the HTML
report. Targets: build < 60 s, analysis < 10 s.

    .venv/bin/python benchmarks/additivity_speed.py
"""
from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.additivity.report import analyze  # noqa: E402
from studies.additivity.build import build_study  # noqa: E402
from studies.additivity.config import load_additivity  # noqa: E402
from studies.additivity.simulate import simulate_sessions  # noqa: E402


def main():
    tmp = Path(tempfile.mkdtemp())
    study = load_additivity(ROOT / "studies" / "additivity" / "examples" / "synthetic.yaml")
    t0 = time.perf_counter()
    report = build_study(study, tmp / "study", progress=False)
    build_s = time.perf_counter() - t0
    simulate_sessions(tmp / "study" / "study.yaml", 25, tmp / "data", seed=1)
    t0 = time.perf_counter()
    analyze(tmp / "data", tmp / "report")
    analysis_s = time.perf_counter() - t0
    print(f"build: {report['stimuli']} stimuli from the synthetic walker in {build_s:.1f} s (target < 60 s)")
    print(f"analysis with figures and report, 25 participants: {analysis_s:.1f} s (target < 10 s)")
    print(json.dumps({"build_s": round(build_s, 2), "stimuli": report["stimuli"], "analysis_s": round(analysis_s, 2)}))


if __name__ == "__main__":
    main()
