"""Seconds to build the additivity study's stimuli from the synthetic walker (31 videos:
neutral plus 2 x (full + 14 combinations), the thesis's 32 with the shared neutral walk
rendered once), and to analyse 25 simulated participants with every figure and the HTML
report. Targets: build < 60 s, analysis < 10 s.

    .venv/bin/python benchmarks/additivity_speed.py [--quick]

``--quick``: neutral and happy only, two combinations (4 videos) at 160x120, 6
participants. The baseline is rendering one walk of the study into an MP4 directly
(point-light frames and the encoder, median of 3; once with ``--quick``), in the same run.

JSON line: benchmark, quick, ratio, baseline, build_s, stimuli, analysis_s, render_s
(ratio: the build's seconds per video over the baseline's seconds).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from _timing import ROOT, add_quick, median_seconds, print_json

sys.path.insert(0, str(ROOT))

from analysis.additivity.report import analyze  # noqa: E402
from motion_core import generate_walk  # noqa: E402
from motion_core.infrastructure.yaml_loading import read_yaml  # noqa: E402
from studies.additivity.config import validate_additivity  # noqa: E402
from studies.additivity.build import build_study  # noqa: E402
from studies.additivity.simulate import simulate_sessions  # noqa: E402

EXAMPLE = ROOT / "studies" / "additivity" / "examples" / "synthetic.yaml"


def study_spec(quick: bool) -> dict:
    """The example study; smaller with ``quick``."""
    spec = read_yaml(EXAMPLE, "additivity study")
    if quick:
        walker = {"walker": {"style": "neutral", "actors": 2, "trials": 1, "cycles": 3}}
        spec["classes"] = {"neutral": walker, "happy": {"walker": {**walker["walker"], "style": "happy"}}}
        spec["combinations"] = ["H", "HT"]
        spec["cycles_per_class"] = 6
        spec["display"] = {**spec["display"], "width": 160, "height": 120}
    return spec


def render_once(study, folder: Path, repeats: int) -> float:
    """Median seconds of rendering one synthetic walk to an MP4 at the study's size."""
    from stimuli.display import DisplayStyle, build_stimulus
    from stimuli.output import write_mp4

    walk = generate_walk("neutral", cycles=3)
    style = DisplayStyle(width=study.display.width, height=study.display.height)

    def render():
        write_mp4(build_stimulus(walk, style=style).frames, folder / "baseline.mp4", walk.fps)

    return median_seconds(render, repeats)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_quick(ap)
    args = ap.parse_args(argv)
    participants = 6 if args.quick else 25
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        study = validate_additivity(study_spec(args.quick), base=EXAMPLE.parent, source=str(EXAMPLE))
        t0 = time.perf_counter()
        report = build_study(study, tmp / "study", progress=False)
        build_s = time.perf_counter() - t0
        simulate_sessions(tmp / "study" / "study.yaml", participants, tmp / "data", seed=1)
        t0 = time.perf_counter()
        analyze(tmp / "data", tmp / "report")
        analysis_s = time.perf_counter() - t0
        render_s = render_once(study, tmp, 1 if args.quick else 3)
    print(f"build: {report['stimuli']} stimuli from the synthetic walker in {build_s:.1f} s (target < 60 s)")
    print(f"analysis with figures and report, {participants} participants: {analysis_s:.1f} s (target < 10 s)")
    print(f"baseline: one walk rendered to MP4 directly in {render_s:.2f} s")
    print_json(__file__, quick=args.quick, ratio=build_s / report["stimuli"] / render_s,
               baseline="rendering one walk to MP4 directly", build_s=round(build_s, 2), stimuli=report["stimuli"],
               analysis_s=round(analysis_s, 2), render_s=round(render_s, 3))


if __name__ == "__main__":
    main()
