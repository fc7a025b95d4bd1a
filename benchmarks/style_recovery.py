"""Does the Table 7.5 analysis find what is there, and only that? Simulated studies of the
synthesis design (16 raters, k in {1, 4, 7, 10}, w in {0.4, 0.7, 1.0, 1.3}, one theme):

* additive observers (the thesis's finding): how often weight and features come out
  significant (power) and how often the interaction does (false positives, should be
  near the 5% level);
* observers with a true interaction: how often it is found.

    .venv/bin/python benchmarks/style_recovery.py [--studies 200]

Both the between-subjects ANOVA the thesis ran and the repeated-measures one are counted.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.style.tables import weight_feature_anova  # noqa: E402
from studies.style.simulate import StyleObserver, simulate_style_ratings  # noqa: E402

K, W = (1, 4, 7, 10), (0.4, 0.7, 1.0, 1.3)


def rates(n_studies, interaction, seed, model):
    from tqdm import tqdm

    rng = np.random.default_rng(seed)
    hits = {}
    for _ in tqdm(range(n_studies), desc=f"interaction {interaction:g}", unit="study"):
        df = simulate_style_ratings(model, ["happy"], K, W, 16, rng, interaction=interaction)
        table = weight_feature_anova(df)
        for r in table.itertuples():
            hits.setdefault((r.design, r.effect), []).append(r.p < 0.05)
    return {f"{d} {e}": float(np.mean(v)) for (d, e), v in hits.items()}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--studies", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    model = StyleObserver(slope_w=0.15, slope_k=0.12, noise=0.9)   # weaker effects than the thesis's
    t0 = time.perf_counter()
    additive = rates(args.studies, 0.0, args.seed, model)
    interacting = rates(args.studies, 0.5, args.seed + 1, model)
    print(f"{args.studies} simulated studies per model, 16 raters, 4 x 4 cells, alpha 0.05 "
          f"({time.perf_counter() - t0:.1f} s)")
    print("| effect | additive observers: rate p < .05 | observers with an interaction |\n|---|---|---|")
    for key in additive:
        print(f"| {key} | {additive[key]:.3f} | {interacting[key]:.3f} |")
    print(json.dumps({"studies": args.studies, "additive": additive, "interaction_0.5": interacting}))


if __name__ == "__main__":
    main()
