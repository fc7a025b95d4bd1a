"""Frames per second for loading a 10,000-frame BVH and for forward kinematics,
affectlab beside bvhio, measured in the same run (medians of repeated runs).

    .venv/bin/python benchmarks/load_fk.py [--frames 10000] [--repeats 5] [--quick]

The clip is a Bandai walk from ../shared/data (AFFECTLAB_SHARED_DATA) tiled to the
length asked (22 joints, 132 channels), or the synthetic walker when the data folder is
absent. ``--quick``: 1,000 frames, 3 repeats, bvhio's FK timed on 30 frames.

JSON line: benchmark, quick, ratio, baseline, source, frames, load_fps, fk_fps, bvhio_load_fps, bvhio_fk_fps
(ratio: affectlab's loading speed over bvhio's).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np
from _timing import BANDAI as SHARED_BANDAI, ROOT, add_quick, median_seconds, print_json

sys.path.insert(0, str(ROOT))

from motion_core import generate_walk, read_bvh, write_bvh  # noqa: E402

BANDAI = SHARED_BANDAI / "dataset-1" / "dataset-1_walk_normal_001.bvh"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=10_000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--bvhio-fk-frames", type=int, default=300,
                    help="bvhio poses one frame at a time in Python; time this many and scale")
    add_quick(ap)
    args = ap.parse_args()
    if args.quick:
        args.frames, args.repeats, args.bvhio_fk_frames = 1000, 3, 30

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
        sys.exit("bvhio not installed: no baseline (pip install bvhio; it is in the test extra)")
    t_load_b = median_seconds(lambda: bvhio.readAsBvh(str(tmp)), max(1, args.repeats // 2 | 1))
    root = bvhio.readAsHierarchy(str(tmp))
    layout = root.layout()
    n = min(args.bvhio_fk_frames, clip.n_frames)

    def bvhio_fk():
        for f in range(n):
            root.loadPose(f)
            [j.PositionWorld for j, _, _ in layout]

    t_fk_b = median_seconds(bvhio_fk, max(1, args.repeats // 2 | 1)) * clip.n_frames / n
    print(f"bvhio      load {clip.n_frames / t_load_b:12,.0f} frames/s   ({t_load_b * 1e3:8.1f} ms)")
    print(f"bvhio      FK   {clip.n_frames / t_fk_b:12,.0f} frames/s   ({t_fk_b * 1e3:8.1f} ms, "
          f"timed on {n} frames)")
    print(f"ratio affectlab / bvhio: load x{t_load_b / t_load:.1f}, FK x{t_fk_b / t_fk:.1f}")
    print_json(__file__, quick=args.quick, ratio=t_load_b / t_load, baseline="bvhio's loading of the same file",
               source=source, frames=clip.n_frames, load_fps=clip.n_frames / t_load, fk_fps=clip.n_frames / t_fk,
               bvhio_load_fps=clip.n_frames / t_load_b, bvhio_fk_fps=clip.n_frames / t_fk_b)


if __name__ == "__main__":
    main()
