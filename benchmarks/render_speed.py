"""Frames per second at 800x600 for the 2-D renderer (point-light plus stick figure),
for pyrender's 3-D stick figure, and for a plain matplotlib Agg renderer of the same
frames, measured in the same run (medians of repeated runs), with the ratios.

    .venv/bin/python benchmarks/render_speed.py [--frames 300] [--repeats 5] [--quick]

Target: 2-D >= 500 frames/s on this machine. pyrender runs in a subprocess because it
needs PYOPENGL_PLATFORM=egl set before OpenGL is imported. ``--quick``: 30 frames, 3
repeats (matplotlib on 4 frames, pyrender on 3 frames once).

JSON line: benchmark, quick, ratio, baseline, raster_fps, matplotlib_fps, pyrender_fps, target_raster_fps
(ratio: the 2-D renderer's frames per second over matplotlib's; pyrender_fps is null
where pyrender cannot run, with the reason printed).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

import numpy as np
from _timing import ROOT, add_quick, median_seconds, print_json

sys.path.insert(0, str(ROOT))

from motion_core import generate_walk  # noqa: E402
from stimuli.display import EDGE_INDEX, DisplayStyle, build_stimulus  # noqa: E402
from stimuli.raster import rasterise  # noqa: E402

W, H = 800, 600
PYRENDER = """
import json, sys, time
import numpy as np
from motion_core import generate_walk, joint_map, marker_positions, remove_global_displacement
from stimuli.render3d import StickFigureRenderer
n, repeats = int(sys.argv[1]), int(sys.argv[2])
walk = remove_global_displacement(generate_walk(cycles=8, fps=60))
m = marker_positions(walk.positions(), joint_map(walk.skeleton))[:n]
r = StickFigureRenderer(800, 600)
r.render_clip(m[:2])
times = []
for _ in range(repeats):
    t = time.perf_counter(); r.render_clip(m); times.append(time.perf_counter() - t)
print(json.dumps({"fps": n / sorted(times)[len(times) // 2]}))
"""


def matplotlib_frames(points, style):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    fig = plt.figure(figsize=(W / 100, H / 100), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(0, W)
    ax.set_ylim(H, 0)
    ax.axis("off")
    fig.set_facecolor("black")
    lines = LineCollection([], colors=[np.array(style.line_colour) / 255], linewidths=style.line_width * 0.75)
    ax.add_collection(lines)
    dots = ax.scatter([], [], s=(2 * style.dot_radius * 0.75) ** 2, c=[np.array(style.dot_colour) / 255])
    out = []
    for p in points:
        lines.set_segments(p[EDGE_INDEX])
        dots.set_offsets(p)
        fig.canvas.draw()
        out.append(np.asarray(fig.canvas.buffer_rgba())[..., :3].copy())
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=5)
    add_quick(ap)
    args = ap.parse_args()
    if args.quick:
        args.frames, args.repeats = 30, 3
    few = 4 if args.quick else 60            # frames of matplotlib
    few_3d, repeats_3d = (3, 1) if args.quick else (60, 3)
    walk = generate_walk(cycles=8, fps=60)
    style = DisplayStyle(width=W, height=H)
    stim = build_stimulus(walk, style=style, render=False)
    pts = np.tile(stim.points, (-(-args.frames // len(stim.points)), 1, 1))[: args.frames]
    vis = np.ones(pts.shape[:2], bool)
    draw = lambda: rasterise(pts, vis, EDGE_INDEX, style)
    draw()  # compile (or load the numba cache)
    fps_2d = args.frames / median_seconds(draw, args.repeats)
    n_mpl = min(few, args.frames)
    fps_mpl = n_mpl / median_seconds(lambda: matplotlib_frames(pts[:n_mpl], style), max(1, args.repeats // 2))
    env = {**os.environ, "PYOPENGL_PLATFORM": "egl", "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, "-c", PYRENDER, str(min(few_3d, args.frames)), str(repeats_3d)],
                          capture_output=True, text=True, env=env, timeout=600)
    fps_3d = json.loads(proc.stdout.strip().splitlines()[-1])["fps"] if proc.returncode == 0 else None
    print(f"2-D raster (numba)  {fps_2d:9.0f} frames/s   point-light + stick figure, {W}x{H}")
    print(f"matplotlib Agg      {fps_mpl:9.1f} frames/s   same frames")
    if fps_3d is None:
        print(f"pyrender            unavailable: {proc.stderr.strip().splitlines()[-1] if proc.stderr else '?'}")
    else:
        print(f"pyrender (EGL)      {fps_3d:9.1f} frames/s   lit spheres and cylinders")
    print(f"ratio 2-D / matplotlib: x{fps_2d / fps_mpl:.0f}" +
          (f"; 2-D / pyrender: x{fps_2d / fps_3d:.0f}" if fps_3d else ""))
    print_json(__file__, quick=args.quick, ratio=fps_2d / fps_mpl, baseline="matplotlib's Agg drawing the same frames",
               raster_fps=round(fps_2d, 1), matplotlib_fps=round(fps_mpl, 1),
               pyrender_fps=None if fps_3d is None else round(fps_3d, 1), target_raster_fps=500)


if __name__ == "__main__":
    main()
