"""Alignment quality of UTW, DTW, CTW and CoTW on pairs of real walks, like Etemad
(2014) Fig. 4.14: per method the normalised distance per frame per DOF, the correlation
with the reference and the repeated ("still") output frames, with one-way ANOVAs over
methods (SciPy's f_oneway, checked against a statsmodels OLS ANOVA in the same run).

    .venv/bin/python benchmarks/warp_quality.py [--out benchmarks/output/warp_quality.png] [--quick]

Pairs: the two takes of each dataset-1 style, and takes 001 and 003 (same walking
direction) of each dataset-2 style. CoTW uses the (lambda, delta) search of Eq. 4.8.
CTW starts from the uniform alignment as published; CTW-d starts from the DTW path.
Needs the shared data (AFFECTLAB_SHARED_DATA). ``--quick``: the first two pairs, their
first 120 frames, CoTW searched over lambda 30 and 40, delta 10 and 20.

JSON line: benchmark, quick, ratio, baseline, pairs, distance, correlation, still_frames, figure
(ratio: the median over pairs of CoTW's distance per frame per DOF over UTW's).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from _timing import add_quick, needs_bandai, print_json
from _walk_pairs import BANDAI, ROOT

sys.path.insert(0, str(ROOT))

from motion_core import read_bvh  # noqa: E402
from motion_core.warping.comparison import joint_angle_pair, warp_quality  # noqa: E402

METHODS = ("UTW", "DTW", "CTW", "CTW-d", "CoTW")
QUICK_FRAMES, QUICK_GRID = 120, {"segment_lengths": (30, 40), "slacks": (10, 20)}


def pairs():
    out = []
    for first in sorted(BANDAI.glob("dataset-1/*_001.bvh")):
        second = first.with_name(first.name.replace("_001", "_002"))
        if second.exists():
            out.append((first, second))
    for first in sorted(BANDAI.glob("dataset-2/*_001.bvh")):
        third = first.with_name(first.name.replace("_001", "_003"))
        if third.exists():
            out.append((first, third))
    return out


def anova(table, methods):
    """One-way ANOVA over methods, by SciPy and by statsmodels; they must agree."""
    import pandas as pd
    import statsmodels.api as sm
    import statsmodels.formula.api as smf
    from scipy import stats

    groups = [table[m] for m in methods]
    f, p = stats.f_oneway(*groups)
    long = pd.DataFrame({"value": np.concatenate(groups), "method": np.repeat(methods, [len(g) for g in groups])})
    fit = sm.stats.anova_lm(smf.ols("value ~ C(method)", data=long).fit(), typ=1)
    f2, p2 = fit["F"].iloc[0], fit["PR(>F)"].iloc[0]
    assert abs(f - f2) < 1e-8 * max(1, f), (f, f2)
    df1, df2 = len(methods) - 1, len(long) - len(methods)
    return f"F({df1},{df2}) = {f:.2f}, p = {p:.2g} (statsmodels: F = {f2:.2f}, p = {p2:.2g})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "output" / "warp_quality.png"))
    add_quick(ap)
    args = ap.parse_args()
    needs_bandai(BANDAI)
    todo = pairs()[: 2 if args.quick else None]
    dist = {m: [] for m in METHODS}
    cotw_over_utw = []
    corr = {m: [] for m in METHODS}
    still = {m: [] for m in METHODS}
    from tqdm import tqdm

    for a, b in tqdm(todo, desc="walk pairs", unit="pair", disable=args.quick):
        x, ref = joint_angle_pair(read_bvh(a), read_bvh(b))
        if args.quick:
            x, ref = x[:QUICK_FRAMES], ref[:QUICK_FRAMES]
        quality = warp_quality(x, ref, methods=METHODS, **(QUICK_GRID if args.quick else {}))
        top = max(q["distance"] for q in quality.values())
        cotw_over_utw.append(quality["CoTW"]["distance"] / quality["UTW"]["distance"])
        for m in METHODS:
            dist[m].append(quality[m]["distance"] / top)
            corr[m].append(quality[m]["correlation"])
            still[m].append(quality[m]["still_frames"])
    print(f"{len(todo)} pairs of Bandai walks")
    print(f"{'method':6} {'norm. distance':>16} {'correlation':>14} {'still frames':>13}")
    for m in METHODS:
        print(f"{m:6} {np.mean(dist[m]):8.3f} ± {np.std(dist[m], ddof=1) / np.sqrt(len(todo)):.3f}"
              f" {np.mean(corr[m]):7.3f} ± {np.std(corr[m], ddof=1) / np.sqrt(len(todo)):.3f}"
              f" {np.mean(still[m]):10.1f}")
    print("distance, all methods:   " + anova(dist, METHODS))
    print("distance, without UTW:   " + anova(dist, METHODS[1:]))
    print("distance, DTW/CTW/CoTW:  " + anova(dist, ("DTW", "CTW", "CoTW")))
    print("correlation, all:        " + anova(corr, METHODS))
    print("correlation, without UTW:" + anova(corr, METHODS[1:]))
    print("correlation, DTW/CTW/CoTW:" + anova(corr, ("DTW", "CTW", "CoTW")))
    _figure(args.out, dist, corr, len(todo))
    print(f"figure: {args.out}")
    print_json(__file__, quick=args.quick, ratio=float(np.median(cotw_over_utw)), baseline="UTW's distance",
               pairs=len(todo), distance={m: float(np.mean(v)) for m, v in dist.items()},
               correlation={m: float(np.mean(v)) for m, v in corr.items()},
               still_frames={m: float(np.mean(v)) for m, v in still.items()}, figure=str(args.out))


def _figure(path, dist, corr, n):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
    for ax, data, label in ((axes[0], dist, "normalised distance per frame per DOF"), (axes[1], corr, "correlation")):
        means = [np.mean(data[m]) for m in METHODS]
        ses = [np.std(data[m], ddof=1) / np.sqrt(n) for m in METHODS]
        ax.bar(METHODS, means, yerr=ses, capsize=4, color=["0.7", "tab:blue", "tab:orange", "tab:olive", "tab:red"])
        ax.set_ylabel(label)
    axes[0].set_title(f"{n} pairs of Bandai walks (mean ± SE)", fontsize=9)
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
