"""RMSE per DOF of Gaussian-RBF approximations of secondary features, M = 1..8, on the
shared Bandai walks (Etemad 2014, Fig. 7.5 and the RMSE columns of Table 7.1), and the
decomposition time per feature.

    .venv/bin/python benchmarks/rbf_rmse.py

A style's secondary feature is here the first accepted cycle of its take 001 minus the
first cycle of the normal walk, after CoTW alignment (as in 7.3: linear subtraction of a
neutral walk after alignment), on the moving rotation DOFs (degrees).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from motion_core import extract_cycle, read_bvh, remove_global_displacement, segment_cycles  # noqa: E402
from motion_core.style import rmse_curve  # noqa: E402
from motion_core.style.rbf import aligned_difference  # noqa: E402

DATA = ROOT.parent / "shared" / "data" / "bandai" / "dataset-1"
STYLES = {"happy": "happy", "sad": "sad", "energetic": "active", "tired": "tired", "feminine": "feminine",
          "masculine": "masculinity"}


def first_cycle(path):
    clip = remove_global_displacement(read_bvh(path))
    return extract_cycle(clip, segment_cycles(clip, accepted_only=True)[0])


def main():
    if not DATA.is_dir():
        sys.exit(f"no Bandai data at {DATA}")
    neutral = first_cycle(DATA / "dataset-1_walk_normal_001.bvh")
    print(f"{'style':10} " + " ".join(f"M={m:<5}" for m in range(1, 9)) + "  (mean RMSE per DOF, degrees)")
    times, curves = [], {}
    for label, style in STYLES.items():
        sf, _ = aligned_difference(first_cycle(DATA / f"dataset-1_walk_{style}_001.bvh"), neutral)  # DOFs it moves
        t0 = time.perf_counter()
        curve = rmse_curve(sf)
        curves[label] = curve
        times.append((time.perf_counter() - t0) / (8 * sf.shape[1]))
        print(f"{label:10} " + " ".join(f"{curve[k]:7.3f}" for k in range(1, 9)) + f"   ({sf.shape[1]} DOFs)")
    print(f"decomposition: median {1e3 * np.median(times):.1f} ms per feature and M")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = ROOT / "benchmarks" / "output"
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 3.8), constrained_layout=True)
    for label, curve in curves.items():
        ax.plot(list(curve), list(curve.values()), marker="o", ms=3, label=label)
    mean = np.mean([list(c.values()) for c in curves.values()], axis=0)
    ax.plot(range(1, 9), mean, color="black", lw=2, label="average")
    ax.set(xlabel="number of RBFs M", ylabel="RMSE per DOF (degrees)",
           title="RBF approximation of Bandai style features (cf. Etemad 2014, Fig. 7.5)")
    ax.legend(fontsize=7)
    fig.savefig(out / "figure_7_5_rmse.png", dpi=120)
    print("average RMSE per DOF: " + ", ".join(f"M={m} {v:.2f}" for m, v in zip(range(1, 9), mean))
          + f"; figure {out / 'figure_7_5_rmse.png'}")


if __name__ == "__main__":
    main()
