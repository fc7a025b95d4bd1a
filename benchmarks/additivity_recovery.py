"""Recovery of the additivity model from simulated studies: for each class, the share of
studies whose 95% CI of the offset C (over participants' own offsets) covers the true C,
and the recovered slope and rho. Target: coverage 90-98%.

    .venv/bin/python benchmarks/additivity_recovery.py [--studies 200] [--participants 22]

The observer is studies.additivity.simulate.ObserverModel (the one the session files
are simulated with), on the 14 combinations of Table 5.1.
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

from analysis.additivity import model as A  # noqa: E402
from studies.additivity.config import table_5_1  # noqa: E402
from studies.additivity.simulate import ObserverModel, simulate_ratings  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--studies", type=int, default=200)
    ap.add_argument("--participants", type=int, default=22)
    ap.add_argument("--seed", type=int, default=2026)
    args = ap.parse_args()
    model = ObserverModel(p_fail_validation=0.0)
    classes = list(model.classes)
    combos = table_5_1()
    rng = np.random.default_rng(args.seed)
    results = {c: {"C": [], "covered": [], "slope": [], "rho": [], "ci_width": []} for c in classes}
    t0 = time.perf_counter()
    from tqdm import tqdm

    for _ in tqdm(range(args.studies), desc="simulated studies", unit="study"):
        rat = simulate_ratings(model, classes, combos, args.participants, rng)
        _, summary = A.additivity(A.normalise(rat))
        for _, s in summary.iterrows():
            true_c = model.class_model(s["class"])[1]
            r = results[s["class"]]
            r["C"].append(s["C"])
            r["covered"].append(s["C_ci_low"] <= true_c <= s["C_ci_high"])
            r["slope"].append(s["slope"])
            r["rho"].append(s["rho"])
            r["ci_width"].append(s["C_ci_high"] - s["C_ci_low"])
    elapsed = time.perf_counter() - t0
    print(f"{args.studies} simulated studies of {args.participants} participants, {elapsed:.1f} s")
    print(f"{'class':8} {'true C':>7} {'mean C':>8} {'bias':>7} {'95% CI coverage':>16} {'CI width':>9} "
          f"{'slope':>13} {'rho':>13}")
    table = {}
    for cls, r in results.items():
        true_c = model.class_model(cls)[1]
        cov = 100 * np.mean(r["covered"])
        table[cls] = {"true_C": true_c, "mean_C": float(np.mean(r["C"])), "coverage_percent": float(cov),
                      "slope_median": float(np.median(r["slope"])), "rho_median": float(np.median(r["rho"]))}
        print(f"{cls:8} {true_c:7.3f} {np.mean(r['C']):8.4f} {np.mean(r['C']) - true_c:+7.4f} {cov:15.1f}% "
              f"{np.mean(r['ci_width']):9.3f} {np.median(r['slope']):6.3f} ±{np.std(r['slope']):.3f} "
              f"{np.median(r['rho']):6.3f} ±{np.std(r['rho']):.3f}")
    print(json.dumps({"studies": args.studies, "participants": args.participants, "classes": table}))


if __name__ == "__main__":
    main()
