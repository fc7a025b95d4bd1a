"""Extraction time per clip and synthesis time per stimulus (Etemad 2014, chapters 6-7).

    .venv/bin/python benchmarks/style_speed.py [--repeats 5] [--quick]

* extraction: one Bandai gait cycle against a pool of three neutral cycles (Eq. 6.14
  choice + per-DOF omega search + posture smoothing), beside its baseline in the same
  run: the CoTW alignments alone with a plain subtraction (the linear feature of 7.3);
* synthesis: the k = 10 default happy set applied to the neutral average (features
  only), and the whole stimulus (features + point-light render + MP4), beside the
  baseline of rendering the neutral walk itself.

Prints medians and the ratios, then one JSON line. Without the shared data the walker's
cycles stand in (said in the output). ``--quick``: the walker's cycles, one repeat,
stimuli at 160x120.

JSON line: benchmark, quick, ratio, baseline, source, median_ms, extract_over_baseline,
stimulus_over_neutral, repeats (ratio: extract_over_baseline, the extraction's time over
its CoTW-and-subtraction baseline).
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

from _timing import BANDAI, ROOT, median_seconds, print_json, timing_args

sys.path.insert(0, str(ROOT))

from motion_core import (extract_cycle, generate_walk, read_bvh, remove_global_displacement,  # noqa: E402
                         segment_cycles, trim_idle)
from motion_core.style import default_feature_set, extract_style, synthesise  # noqa: E402
from motion_core.style.extraction import _warp_to, extraction_weights, weighted_similarity  # noqa: E402

DATA = BANDAI / "dataset-1"


def cycles(clip):
    walk = remove_global_displacement(trim_idle(clip))
    return [extract_cycle(walk, c) for c in segment_cycles(walk, accepted_only=True)]


def main(argv=None):
    args = timing_args(argv, repeats=5)
    if not args.quick and (DATA / "dataset-1_walk_sad_001.bvh").exists():
        source = "Bandai dataset-1 (sad vs normal)"
        neutral = cycles(read_bvh(DATA / "dataset-1_walk_normal_001.bvh"))
        styled = cycles(read_bvh(DATA / "dataset-1_walk_sad_001.bvh"))[1]
    else:
        source = "SYNTHETIC walker (--quick)" if args.quick else "SYNTHETIC walker (shared data not found)"
        neutral = cycles(generate_walk("neutral", cycles=5))
        styled = cycles(generate_walk("sad", cycles=4))[1]
    pool = neutral[:3]
    u = extraction_weights(styled.skeleton)

    def baseline():
        best = max((_warp_to(n, styled, u, None, None) for n in pool),
                   key=lambda w: weighted_similarity(styled.values, w, u))
        return styled.values - best

    extract_s = median_seconds(lambda: extract_style(styled, pool), args.repeats)
    base_s = median_seconds(baseline, args.repeats)

    from stimuli.display import DisplayStyle, Manipulations, build_stimulus
    from stimuli.output import write_mp4

    target = neutral[3]
    fset = default_feature_set("happy", target)
    style = DisplayStyle(width=160, height=120) if args.quick else DisplayStyle(width=640, height=480)
    tmp = Path(tempfile.mkdtemp())

    def render(clip, name):
        stim = build_stimulus(clip, style=style, manipulations=Manipulations(), treadmill=False)
        write_mp4(stim.frames, tmp / f"{name}.mp4", clip.fps)

    synth_s = median_seconds(lambda: synthesise(target, fset, k=10, w=1.0), args.repeats)
    stim_s = median_seconds(lambda: render(synthesise(target, fset, k=10, w=1.0), "s"), args.repeats)
    neutral_s = median_seconds(lambda: render(target, "n"), args.repeats)
    print(f"source: {source}; input {styled.n_frames} frames x {styled.n_dofs} DOFs, pool of {len(pool)}")
    print(f"extraction per clip:      {1000 * extract_s:8.1f} ms  (baseline CoTW + subtraction "
          f"{1000 * base_s:.1f} ms; ratio {extract_s / base_s:.2f})")
    print(f"synthesis (features only): {1000 * synth_s:8.2f} ms per stimulus")
    print(f"synthesised stimulus (features + render + MP4): {1000 * stim_s:.1f} ms  (baseline neutral "
          f"render {1000 * neutral_s:.1f} ms; ratio {stim_s / neutral_s:.2f})")
    print_json(__file__, quick=args.quick, ratio=extract_s / base_s, baseline="CoTW alignments and a plain subtraction",
               source=source, median_ms={"extract": 1000 * extract_s, "extract_baseline": 1000 * base_s,
                                         "synthesise": 1000 * synth_s, "stimulus": 1000 * stim_s,
                                         "neutral_stimulus": 1000 * neutral_s},
               extract_over_baseline=extract_s / base_s, stimulus_over_neutral=stim_s / neutral_s,
               repeats=args.repeats)
    return 0


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
