"""Does the Table 7.5 analysis find what is there, and only that? Simulated studies of the
synthesis design (16 raters, k in {1, 4, 7, 10}, w in {0.4, 0.7, 1.0, 1.3}, one theme):

* additive observers (the thesis's finding): how often weight and features come out
  significant (power) and how often the interaction does (false positives, should be
  near the 5% level);
* observers with a true interaction: how often it is found.

    .venv/bin/python benchmarks/style_recovery.py [--studies 200] [--quick]

Both the between-subjects ANOVA the thesis ran and the repeated-measures one are counted.
``--quick``: 3 studies per model.

JSON line: benchmark, quick, ratio, baseline, studies, additive, interaction_0.5, anova_ms, simulate_ms
(ratio: the median time of one study's ANOVAs over the median time of simulating its ratings).
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np
from _timing import ROOT, add_quick, print_json

sys.path.insert(0, str(ROOT))

from analysis.style.tables import weight_feature_anova  # noqa: E402
from studies.style.simulate import StyleObserver, simulate_style_ratings  # noqa: E402

K, W = (1, 4, 7, 10), (0.4, 0.7, 1.0, 1.3)


def rates(n_studies, interaction, seed, model, seconds, quiet=False):
    """The rate of p < .05 per (design, effect); appends each study's simulation and
    ANOVA seconds to ``seconds``."""
    from tqdm import tqdm

    rng = np.random.default_rng(seed)
    hits = {}
    for _ in tqdm(range(n_studies), desc=f"interaction {interaction:g}", unit="study", disable=quiet):
        t0 = time.perf_counter()
        df = simulate_style_ratings(model, ["happy"], K, W, 16, rng, interaction=interaction)
        t1 = time.perf_counter()
        table = weight_feature_anova(df)
        seconds["simulate"].append(t1 - t0)
        seconds["anova"].append(time.perf_counter() - t1)
        for r in table.itertuples():
            hits.setdefault((r.design, r.effect), []).append(r.p < 0.05)
    return {f"{d} {e}": float(np.mean(v)) for (d, e), v in hits.items()}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--studies", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    add_quick(ap)
    args = ap.parse_args(argv)
    if args.quick:
        args.studies = 3
    model = StyleObserver(slope_w=0.15, slope_k=0.12, noise=0.9)   # weaker effects than the thesis's
    seconds = {"simulate": [], "anova": []}
    t0 = time.perf_counter()
    additive = rates(args.studies, 0.0, args.seed, model, seconds, args.quick)
    interacting = rates(args.studies, 0.5, args.seed + 1, model, seconds, args.quick)
    print(f"{args.studies} simulated studies per model, 16 raters, 4 x 4 cells, alpha 0.05 "
          f"({time.perf_counter() - t0:.1f} s)")
    print("| effect | additive observers: rate p < .05 | observers with an interaction |\n|---|---|---|")
    for key in additive:
        print(f"| {key} | {additive[key]:.3f} | {interacting[key]:.3f} |")
    ms = {key: 1e3 * statistics.median(v) for key, v in seconds.items()}
    print_json(__file__, quick=args.quick, ratio=ms["anova"] / ms["simulate"],
               baseline="simulating the study's ratings",
               studies=args.studies, additive=additive, **{"interaction_0.5": interacting}, anova_ms=ms["anova"],
               simulate_ms=ms["simulate"])


if __name__ == "__main__":
    main()
