"""The demo job: what ``make demo`` runs on the embedded default data.

Today it generates SYNTHETIC walks (every style, several actors and trials), trims the
standing frames, segments gait cycles, writes each cycle as BVH, and summarises cycles
per style in a table and a figure. Later issues add stimuli, a simulated session and the
analysis to the same job.
"""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np


def run_demo(output, *, actors: int = 3, trials: int = 2, cycles: int = 6, progress: bool = True) -> dict:
    """Run the demo into ``output``; return a summary dict (also written as summary.json)."""
    from tqdm import tqdm

    from motion_core import STYLES, generate_walk, segment_cycles, trim_idle, write_walk
    from motion_core._checks import check_int
    from motion_core.cycles import write_cycles

    actors = check_int("actors", actors, minimum=1, maximum=50)
    trials = check_int("trials", trials, minimum=1, maximum=50)
    out = Path(output)
    (out / "walks").mkdir(parents=True, exist_ok=True)
    rows = []
    jobs = [(s, a, t) for s in STYLES for a in range(1, actors + 1) for t in range(1, trials + 1)]
    example = None
    for style, a, t in tqdm(jobs, desc="synthetic walks", unit="walk", disable=not progress):
        walk = generate_walk(style, actor_index=a, trial=t, cycles=cycles)
        write_walk(walk, out / "walks" / f"{walk.name}.bvh")
        walking, (start, stop) = trim_idle(walk, return_range=True)
        found = segment_cycles(walking)
        write_cycles(walking, found, out / "cycles" / walk.name)
        if example is None and style == "neutral":
            example = (walking, found)
        for k, c in enumerate(found):
            rows.append({"walk": walk.name, "style": style, "actor": a, "trial": t, "cycle": k,
                         "start": c.start + start, "stop": c.stop + start, "duration_s": c.duration,
                         "true_period_s": walk.metadata["cycle_period"],
                         "closure_percent_height": 100 * c.closure_relative, "accepted": c.accepted})
    with open(out / "cycles.csv", "w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    per_style = {}
    for style in STYLES:
        acc = [r for r in rows if r["style"] == style and r["accepted"]]
        per_style[style] = {
            "walks": actors * trials, "cycles": sum(r["style"] == style for r in rows), "accepted": len(acc),
            "median_duration_s": float(np.median([r["duration_s"] for r in acc])) if acc else None,
            "median_true_period_s": float(np.median([r["true_period_s"] for r in acc])) if acc else None,
            "median_closure_percent": float(np.median([r["closure_percent_height"] for r in acc])) if acc else None,
        }
    summary = {"output": str(out.resolve()), "synthetic": True, "walks": len(jobs),
               "accepted_cycles": sum(r["accepted"] for r in rows), "per_style": per_style}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    _write_markdown(out / "summary.md", summary)
    _plot(out / "cycles.png", rows, example)
    return summary


def _write_markdown(path, summary):
    lines = ["# affectlab demo: SYNTHETIC walks (procedural walker, not motion capture)", "",
             f"{summary['walks']} walks, {summary['accepted_cycles']} accepted gait cycles.", "",
             "| style | cycles | accepted | median duration (s) | true period (s) | median closure (% height) |",
             "|---|---|---|---|---|---|"]
    for style, s in summary["per_style"].items():
        fmt = (lambda v: "-" if v is None else f"{v:.3f}")
        lines.append(f"| {style} | {s['cycles']} | {s['accepted']} | {fmt(s['median_duration_s'])} | "
                     f"{fmt(s['median_true_period_s'])} | {fmt(s['median_closure_percent'])} |")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def _plot(path, rows, example):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from motion_core.cycles import gait_signal
    from motion_core.walker import STYLES

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), constrained_layout=True)
    if example is not None:
        clip, cycles = example
        sig = gait_signal(clip, "hip")
        t = np.arange(clip.n_frames) / clip.fps
        axes[0].plot(t, sig, color="0.2", lw=1.2)
        for c in cycles:
            colour = "tab:green" if c.accepted else "tab:red"
            axes[0].axvspan(c.start / clip.fps, c.stop / clip.fps, color=colour, alpha=0.12)
            axes[0].axvline(c.start / clip.fps, color=colour, lw=0.8)
        axes[0].set(xlabel="time (s)", ylabel="sin(hip flexion), left",
                    title=f"{clip.name}: cycles (green accepted, red not)")
    data = [[r["duration_s"] for r in rows if r["style"] == s and r["accepted"]] for s in STYLES]
    axes[1].boxplot(data, tick_labels=STYLES)
    axes[1].set(ylabel="cycle duration (s)", title="Accepted cycle durations by style (SYNTHETIC)")
    axes[1].tick_params(axis="x", rotation=30)
    fig.savefig(path, dpi=110)
    plt.close(fig)
