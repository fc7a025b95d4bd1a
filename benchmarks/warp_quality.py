"""Alignment quality of UTW, DTW, CTW and CoTW on pairs of real walks, like Etemad
(2014) Fig. 4.14: per method the normalised distance per frame per DOF, the correlation
with the reference and the repeated ("still") output frames, with one-way ANOVAs over
methods (SciPy's f_oneway, checked against a statsmodels OLS ANOVA in the same run).

    .venv/bin/python benchmarks/warp_quality.py [--out benchmarks/output/warp_quality.png]

Pairs: the two takes of each dataset-1 style, and takes 001 and 003 (same walking
direction) of each dataset-2 style. CoTW uses the (lambda, delta) search of Eq. 4.8.
CTW starts from the uniform alignment as published; CTW-d starts from the DTW path.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from _walk_pairs import BANDAI, ROOT

sys.path.insert(0, str(ROOT))

from motion_core import read_bvh  # noqa: E402
from motion_core.warping.comparison import joint_angle_pair, warp_quality  # noqa: E402

METHODS = ("UTW", "DTW", "CTW", "CTW-d", "CoTW")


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
    args = ap.parse_args()
    todo = pairs()
    if not todo:
        sys.exit(f"no Bandai data at {BANDAI}")
    dist = {m: [] for m in METHODS}
    corr = {m: [] for m in METHODS}
    still = {m: [] for m in METHODS}
    from tqdm import tqdm

    for a, b in tqdm(todo, desc="walk pairs", unit="pair"):
        x, ref = joint_angle_pair(read_bvh(a), read_bvh(b))
        quality = warp_quality(x, ref, methods=METHODS)
        top = max(q["distance"] for q in quality.values())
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
