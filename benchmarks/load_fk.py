"""Frames per second for loading a 10,000-frame BVH and for forward kinematics,
affectlab beside bvhio, measured in the same run (medians of repeated runs).

    .venv/bin/python benchmarks/load_fk.py [--frames 10000] [--repeats 5]

The clip is a Bandai walk from ../shared/data tiled to the length asked (22 joints,
132 channels), or the synthetic walker when the data folder is absent.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np
from _timing import median_seconds

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from motion_core import generate_walk, read_bvh, write_bvh  # noqa: E402

BANDAI = ROOT.parent / "shared" / "data" / "bandai" / "dataset-1" / "dataset-1_walk_normal_001.bvh"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=10_000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--bvhio-fk-frames", type=int, default=300,
                    help="bvhio poses one frame at a time in Python; time this many and scale")
    args = ap.parse_args()

    base = read_bvh(BANDAI) if BANDAI.exists() else generate_walk("neutral", cycles=10)
    reps = -(-args.frames // base.n_frames)
    clip = base.with_values(np.tile(base.values, (reps, 1))[: args.frames])
    tmp = Path(tempfile.mkdtemp()) / "bench.bvh"
    write_bvh(clip, tmp)
    source = "Bandai dataset-1 normal walk" if BANDAI.exists() else "synthetic walker"
    print(f"clip: {source} tiled to {clip.n_frames} frames, {clip.skeleton.n_joints} joints, "
          f"{clip.n_dofs} channels ({tmp.stat().st_size / 1e6:.1f} MB)")

    t_load = median_seconds(lambda: read_bvh(tmp), args.repeats)
    t_fk = median_seconds(lambda: clip.positions(), args.repeats)
    print(f"affectlab  load {clip.n_frames / t_load:12,.0f} frames/s   ({t_load * 1e3:8.1f} ms)")
    print(f"affectlab  FK   {clip.n_frames / t_fk:12,.0f} frames/s   ({t_fk * 1e3:8.1f} ms)")
    try:
        import bvhio
    except ImportError:
        print("bvhio not installed: no baseline (pip install bvhio)")
        return
    t_load_b = median_seconds(lambda: bvhio.readAsBvh(str(tmp)), max(1, args.repeats // 2))
    root = bvhio.readAsHierarchy(str(tmp))
    layout = root.layout()
    n = min(args.bvhio_fk_frames, clip.n_frames)

    def bvhio_fk():
        for f in range(n):
            root.loadPose(f)
            [j.PositionWorld for j, _, _ in layout]

    t_fk_b = median_seconds(bvhio_fk, max(1, args.repeats // 2)) * clip.n_frames / n
    print(f"bvhio      load {clip.n_frames / t_load_b:12,.0f} frames/s   ({t_load_b * 1e3:8.1f} ms)")
    print(f"bvhio      FK   {clip.n_frames / t_fk_b:12,.0f} frames/s   ({t_fk_b * 1e3:8.1f} ms, "
          f"timed on {n} frames)")
    print(f"ratio affectlab / bvhio: load x{t_load_b / t_load:.1f}, FK x{t_fk_b / t_fk:.1f}")


if __name__ == "__main__":
    main()
