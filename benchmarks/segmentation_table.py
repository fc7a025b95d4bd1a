"""Gait cycles found in every shared Bandai walk: a table per file and a summary.

    .venv/bin/python benchmarks/segmentation_table.py [--markdown]

Columns: frames, cycles found, accepted, median duration (s), median closure error
(cm and % of body height) of the accepted cycles.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from motion_core import read_bvh, segment_cycles  # noqa: E402

DATA = ROOT.parent / "shared" / "data" / "bandai"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    files = sorted(DATA.glob("dataset-*/*.bvh"))
    if not files:
        sys.exit(f"no Bandai data at {DATA}")
    rows = []
    for path in files:
        clip = read_bvh(path)
        cycles = segment_cycles(clip)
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


if __name__ == "__main__":
    main()
