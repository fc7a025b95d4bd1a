"""Recovery of the additivity model from simulated studies: for each class, the share of
studies whose 95% CI of the offset C (over participants' own offsets) covers the true C,
and the recovered slope and rho. Target: coverage 90-98%.

    .venv/bin/python benchmarks/additivity_recovery.py [--studies 200] [--participants 22] [--quick]

The observer is studies.additivity.simulate.ObserverModel (the one the session files
are simulated with), on the 14 combinations of Table 5.1. ``--quick``: 4 studies.

JSON line: benchmark, quick, ratio, baseline, studies, participants, fit_ms, simulate_ms, classes
(ratio: the median time of one study's fit over the median time of simulating its ratings).
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np
from _timing import ROOT, add_quick, print_json

sys.path.insert(0, str(ROOT))

from analysis.additivity import model as A  # noqa: E402
from studies.additivity.config import table_5_1  # noqa: E402
from studies.additivity.simulate import ObserverModel, simulate_ratings  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--studies", type=int, default=200)
    ap.add_argument("--participants", type=int, default=22)
    ap.add_argument("--seed", type=int, default=2026)
    add_quick(ap)
    args = ap.parse_args(argv)
    n_studies = 4 if args.quick else args.studies
    model = ObserverModel(p_fail_validation=0.0)
    classes = list(model.classes)
    combos = table_5_1()
    rng = np.random.default_rng(args.seed)
    results = {c: {"C": [], "covered": [], "slope": [], "rho": [], "ci_width": []} for c in classes}
    fit_s, simulate_s = [], []
    t0 = time.perf_counter()
    from tqdm import tqdm

    for _ in tqdm(range(n_studies), desc="simulated studies", unit="study", disable=args.quick):
        t_sim = time.perf_counter()
        rat = simulate_ratings(model, classes, combos, args.participants, rng)
        t_fit = time.perf_counter()
        fit = A.additivity(A.normalise(rat))
        simulate_s.append(t_fit - t_sim)
        fit_s.append(time.perf_counter() - t_fit)
        for _, s in fit.classes.iterrows():
            true_c = model.class_model(s["class"])[1]
            low, high = s["C_participants_ci_low"], s["C_participants_ci_high"]
            r = results[s["class"]]
            r["C"].append(s["C_participants"])
            r["covered"].append(low <= true_c <= high)
            r["slope"].append(s["slope"])
            r["rho"].append(s["rho"])
            r["ci_width"].append(high - low)
    elapsed = time.perf_counter() - t0
    print(f"{n_studies} simulated studies of {args.participants} participants, {elapsed:.1f} s")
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
    fit_ms, simulate_ms = 1000 * statistics.median(fit_s), 1000 * statistics.median(simulate_s)
    print_json(__file__, quick=args.quick, ratio=fit_ms / simulate_ms, baseline="simulating the study's ratings",
               studies=n_studies, participants=args.participants, fit_ms=fit_ms, simulate_ms=simulate_ms,
               classes=table)


if __name__ == "__main__":
    main()
