"""RMSE per DOF of Gaussian-RBF approximations of secondary features, M = 1..8, on the
shared Bandai walks (Etemad 2014, Fig. 7.5 and the RMSE columns of Table 7.1), and the
decomposition time per feature.

    .venv/bin/python benchmarks/rbf_rmse.py [--out FOLDER] [--quick]

A style's secondary feature is here the first accepted cycle of its take 001 minus the
first cycle of the normal walk, after CoTW alignment (as in 7.3: linear subtraction of a
neutral walk after alignment), on the moving rotation DOFs (degrees). Needs the shared
data (AFFECTLAB_SHARED_DATA). ``--quick``: one style, M = 1..3, at most 100 evaluations per fit.

JSON line: benchmark, quick, ratio, baseline, styles, rmse, ms_per_feature, figure
(ratio: the median over styles of the RMSE with the most RBFs over the RMSE with one).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from _timing import BANDAI, ROOT, add_quick, needs_bandai, print_json

sys.path.insert(0, str(ROOT))

from motion_core import extract_cycle, read_bvh, remove_global_displacement, segment_cycles  # noqa: E402
from motion_core.style import rmse_curve  # noqa: E402
from motion_core.style.rbf import aligned_difference  # noqa: E402

DATA = BANDAI / "dataset-1"
STYLES = {"happy": "happy", "sad": "sad", "energetic": "active", "tired": "tired", "feminine": "feminine",
          "masculine": "masculinity"}


def first_cycle(path):
    clip = remove_global_displacement(read_bvh(path))
    return extract_cycle(clip, segment_cycles(clip, accepted_only=True)[0])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "output"), help="folder of the figure")
    add_quick(ap)
    args = ap.parse_args(argv)
    needs_bandai(DATA)
    styles = dict(list(STYLES.items())[:1]) if args.quick else STYLES
    ms = range(1, 4) if args.quick else range(1, 9)
    neutral = first_cycle(DATA / "dataset-1_walk_normal_001.bvh")
    print(f"{'style':10} " + " ".join(f"M={m:<5}" for m in ms) + "  (mean RMSE per DOF, degrees)")
    times, curves = [], {}
    for label, style in styles.items():
        sf, _ = aligned_difference(first_cycle(DATA / f"dataset-1_walk_{style}_001.bvh"), neutral)  # DOFs it moves
        t0 = time.perf_counter()
        curve = rmse_curve(sf, Ms=ms, max_nfev=100 if args.quick else None)
        curves[label] = curve
        times.append((time.perf_counter() - t0) / (len(ms) * sf.shape[1]))
        print(f"{label:10} " + " ".join(f"{curve[k]:7.3f}" for k in ms) + f"   ({sf.shape[1]} DOFs)")
    print(f"decomposition: median {1e3 * np.median(times):.1f} ms per feature and M")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 3.8), constrained_layout=True)
    for label, curve in curves.items():
        ax.plot(list(curve), list(curve.values()), marker="o", ms=3, label=label)
    mean = np.mean([list(c.values()) for c in curves.values()], axis=0)
    ax.plot(list(ms), mean, color="black", lw=2, label="average")
    ax.set(xlabel="number of RBFs M", ylabel="RMSE per DOF (degrees)",
           title="RBF approximation of Bandai style features (cf. Etemad 2014, Fig. 7.5)")
    ax.legend(fontsize=7)
    fig.savefig(out / "figure_7_5_rmse.png", dpi=120)
    print("average RMSE per DOF: " + ", ".join(f"M={m} {v:.2f}" for m, v in zip(ms, mean))
          + f"; figure {out / 'figure_7_5_rmse.png'}")
    print_json(__file__, quick=args.quick, ratio=float(np.median([c[ms[-1]] / c[ms[0]] for c in curves.values()])),
               baseline=f"one RBF per DOF (M = {ms[0]})", styles=list(styles),
               rmse={label: {str(m): v for m, v in c.items()} for label, c in curves.items()},
               ms_per_feature=1e3 * float(np.median(times)), figure=str(out / "figure_7_5_rmse.png"))


if __name__ == "__main__":
    main()
