"""Gait cycles found in every shared Bandai walk: a table per file and a summary.

    .venv/bin/python benchmarks/segmentation_table.py [--markdown] [--quick]

Columns: frames, cycles found, accepted, median duration (s), median closure error
(cm and % of body height) of the accepted cycles. Needs the shared data
(AFFECTLAB_SHARED_DATA). ``--quick``: the first three files.

JSON line: benchmark, quick, ratio, baseline, files, cycles, accepted, median_duration_s,
median_closure_percent, segment_ms, read_ms (ratio: the median time of segmenting a
file over the median time of reading it).
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np
from _timing import BANDAI as DATA, ROOT, add_quick, needs_bandai, print_json

sys.path.insert(0, str(ROOT))

from motion_core import read_bvh, segment_cycles  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--markdown", action="store_true")
    add_quick(ap)
    args = ap.parse_args()
    needs_bandai(DATA)
    files = sorted(DATA.glob("dataset-*/*.bvh"))[: 3 if args.quick else None]
    rows, read_s, segment_s = [], [], []
    for path in files:
        t0 = time.perf_counter()
        clip = read_bvh(path)
        t1 = time.perf_counter()
        cycles = segment_cycles(clip)
        read_s.append(t1 - t0)
        segment_s.append(time.perf_counter() - t1)
        acc = [c for c in cycles if c.accepted]
        rows.append((path.stem, clip.n_frames, len(cycles), len(acc),
                     np.median([c.duration for c in acc]), np.median([c.closure_error for c in acc]),
                     100 * np.median([c.closure_relative for c in acc])))
    if args.markdown:
        print("| file | frames | cycles | accepted | median duration (s) | median closure (cm) | (% height) |")
        print("|---|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]:.2f} | {r[5]:.2f} | {r[6]:.2f} |")
    else:
        for r in rows:
            print(f"{r[0]:40s} {r[1]:5d} {r[2]:3d} {r[3]:3d} {r[4]:6.2f} s {r[5]:6.2f} cm {r[6]:5.2f} %")
    arr = np.array([r[1:] for r in rows], float)
    print(f"\n{len(rows)} files: {int(arr[:, 1].sum())} cycles, {int(arr[:, 2].sum())} accepted; "
          f"median duration {np.median(arr[:, 3]):.2f} s (range {arr[:, 3].min():.2f}-{arr[:, 3].max():.2f}); "
          f"median closure {np.median(arr[:, 4]):.2f} cm = {np.median(arr[:, 5]):.2f} % of body height "
          f"(worst file {arr[:, 5].max():.2f} %)")
    read_ms, segment_ms = 1e3 * statistics.median(read_s), 1e3 * statistics.median(segment_s)
    print_json(__file__, quick=args.quick, ratio=segment_ms / read_ms, baseline="reading the file",
               files=len(rows), cycles=int(arr[:, 1].sum()), accepted=int(arr[:, 2].sum()),
               median_duration_s=float(np.median(arr[:, 3])), median_closure_percent=float(np.median(arr[:, 5])),
               segment_ms=segment_ms, read_ms=read_ms)


if __name__ == "__main__":
    main()
