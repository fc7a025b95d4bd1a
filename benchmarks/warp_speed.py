"""Median milliseconds of UTW, DTW (dtw-python), CTW and CoTW (lambda 40, delta 20) on
the six lengths of Etemad (2014) Table 4.3, and the seconds of a full (lambda, delta)
search on a 300-frame pair. The last line printed is one JSON object.

    .venv/bin/python benchmarks/warp_speed.py [--repeats 7] [--quick]

Thesis anchor (MATLAB, Table 4.3): UTW 0.02 s, DTW 0.08 s, CTW 1.25 s, CoTW 10.01 s.
Pairs from the shared data (AFFECTLAB_SHARED_DATA), or the synthetic walker. ``--quick``:
the walker's pairs of the two shortest lengths, one repeat, and the search on a 120-frame
pair over lambda 30 and 40, delta 10 and 20.

JSON line: benchmark, quick, ratio, baseline, source, dofs, median_ms, cotw_over_dtw,
cotw_speedup_vs_thesis, search_frames, search_s, search_grid_pairs, targets (ratio:
cotw_over_dtw, CoTW's median time over DTW's).
"""
from __future__ import annotations

import statistics
import time

import numpy as np
from _timing import print_json, timing_args
from _walk_pairs import length_pairs

from motion_core.warping import choose_parameters, cotw, ctw_warp, dtw_warp, utw
from motion_core.warping.comparison import time_warps

LENGTHS = (310, 166, 155, 328, 228, 102)
THESIS_S = {"utw": 0.02, "dtw": 0.08, "ctw": 1.25, "cotw": 10.01}


def main():
    args = timing_args(repeats=7, description=__doc__.splitlines()[0])
    lengths = sorted(LENGTHS)[:2] if args.quick else LENGTHS
    search_frames, grid = (120, {"segment_lengths": (30, 40), "slacks": (10, 20)}) if args.quick else (300, {})
    pairs, source = length_pairs(lengths, synthetic=args.quick)
    t0 = time.perf_counter()
    cotw(pairs[-1][0], pairs[-1][1], 40, 20)  # compiles the numba kernel (cached on disk)
    warmup = time.perf_counter() - t0
    methods = {
        "utw": lambda x, r: utw(x, r.shape[0]),
        "dtw": lambda x, r: dtw_warp(x, r),
        "ctw": lambda x, r: ctw_warp(x, r),
        "cotw": lambda x, r: cotw(x, r, 40, 20),
    }
    print(f"pairs from {source}: {pairs[0][1].shape[1]} DOFs; first CoTW call {warmup:.2f} s (compile or cache load)")
    per_pair = {name: [1e3 * s for s in secs] for name, secs in time_warps(pairs, methods, args.repeats).items()}
    print(f"{'frames':>7} " + " ".join(f"{n:>9}" for n in methods))
    for k, (_, r) in enumerate(pairs):
        print(f"{r.shape[0]:>7} " + " ".join(f"{per_pair[name][k]:8.2f}ms" for name in methods))
    med = {name: statistics.median(v) for name, v in per_pair.items()}
    [(x3, r3)], _ = length_pairs((search_frames,), seed=1, synthetic=args.quick)
    t0 = time.perf_counter()
    search = choose_parameters(x3, r3, **grid)
    search_s = time.perf_counter() - t0
    n_pairs = int((~np.isnan(search.rho)).sum())
    print("median over pairs: " + ", ".join(f"{k} {v:.2f} ms" for k, v in med.items()))
    print(f"CoTW / DTW (same run): {med['cotw'] / med['dtw']:.2f}; CoTW vs thesis MATLAB: "
          f"{THESIS_S['cotw'] * 1e3 / med['cotw']:.0f}x faster")
    print(f"full (lambda, delta) search on a {search_frames}-frame pair: {search_s:.2f} s over {n_pairs} pairs "
          f"(chose lambda {search.segment_length}, delta {search.slack})")
    print_json(__file__, quick=args.quick, ratio=med["cotw"] / med["dtw"],
               baseline="DTW (dtw-python) on the same pairs",
               source=source, dofs=int(pairs[0][1].shape[1]), median_ms={k: round(v, 3) for k, v in med.items()},
               cotw_over_dtw=round(med["cotw"] / med["dtw"], 3),
               cotw_speedup_vs_thesis=round(THESIS_S["cotw"] * 1e3 / med["cotw"], 1), search_frames=search_frames,
               search_s=round(search_s, 3), search_grid_pairs=n_pairs,
               targets={"cotw_ms": 20, "cotw_over_dtw": 10, "search_s": 10})


if __name__ == "__main__":
    main()
