"""Recognition speed (Etemad 2014, chapter 8) on the shared Bandai dataset-2.

    .venv/bin/python benchmarks/recognition_speed.py [--repeats 3] [--quick]

* Table 8.1: all nine classifiers on the six binary problems (theme against neutral),
  under the thesis's folds and under folds grouped by take (target: <= 60 s each on two
  cores), with its rates;
* prediction per gait cycle with a trained multi-class model: CoTW onto the reference,
  PCA and every ensemble's vote (target: <= 50 ms), and the same per cycle for a whole
  file (reading, segmenting, scoring every cycle);
* training: the RBF ensembles of one binary problem beside scikit-learn's 1-NN and SVM
  fits on the same features, in the same run.

Prints medians and ratios, then one JSON line. Without the shared data the SYNTHETIC
walker's configuration stands in (said in the output). ``--quick``: the small SYNTHETIC
set (studies/recognition/examples/synthetic_small.yaml), the thesis's protocol only, one
repeat.

JSON line: benchmark, quick, ratio, baseline, source, repeats, load_s, table_8_1, predict_ms_per_cycle,
file_ms_per_cycle, fit_ms, rbf_over_knn_fit, rbf_over_svm_linear_fit (ratio: the RBF
ensembles' fit over scikit-learn's 1-NN fit on the same features).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from _timing import BANDAI as SHARED_BANDAI, ROOT, median_seconds, print_json, timing_args

sys.path.insert(0, str(ROOT))

from motion_core.recognition import (RBFEnsembleClassifier, evaluate, fit_features, make_baseline,  # noqa: E402
                                     train_model)
from motion_core.recognition.baselines import flat_features  # noqa: E402
from studies.recognition import load_cycle_set  # noqa: E402
from studies.recognition.config import load_recognition_config  # noqa: E402

EXAMPLES = ROOT / "studies" / "recognition" / "examples"
BANDAI = SHARED_BANDAI / "dataset-2"


def table_8_1(cycles, protocol, repeats, classifier):
    """Median seconds of the binary evaluation and its per-family mean accuracy."""
    out = {}

    def run():
        out["records"] = evaluate(cycles, protocol=protocol, problems=("binary",), rbf=classifier)

    seconds = median_seconds(run, repeats)
    rates = {}
    for r in out["records"]:
        rates.setdefault(r["classifier"], []).append(r["true"] == r["predicted"])
    return seconds, {family: 100 * float(np.mean(v)) for family, v in rates.items()}


def prediction(model, cycles, path, repeats):
    """Median ms per cycle: scoring one cycle, and a whole file per cycle."""
    from motion_core import load_motion

    one = [median_seconds(lambda c=c: model.score_cycles([c]), repeats) for c in cycles[:20]]
    n_cycles = len(model.recognise(load_motion(path)).cycles)
    whole = median_seconds(lambda: model.recognise(load_motion(path)), repeats)
    return 1000 * float(np.median(one)), 1000 * whole / n_cycles, n_cycles


def training(cycles, theme, repeats, classifier):
    """Median ms of fitting one binary problem's RBF ensembles and each baseline."""
    rows = cycles.indices([cycles.neutral, theme])
    pcs = fit_features([cycles.clips[i] for i in rows]).pcs
    y = cycles.label_array[rows]
    times = {"RBFNN": median_seconds(lambda: RBFEnsembleClassifier(**classifier).fit(pcs, y), repeats)}
    for key in (("KNN", "Euclidean"), ("SVM", "Linear"), ("SVM", "GRBF")):
        times[" ".join(key)] = median_seconds(lambda k=key: make_baseline(*k).fit(flat_features(pcs), y), repeats)
    return {k: 1000 * v for k, v in times.items()}, len(rows)


def main(argv=None):
    args = timing_args(argv, repeats=3)
    real = BANDAI.is_dir() and not args.quick
    example = "bandai.yaml" if real else "synthetic_small.yaml" if args.quick else "synthetic.yaml"
    config = load_recognition_config(EXAMPLES / example)
    source = ("Bandai dataset-2" if real else "SYNTHETIC walker, small set (--quick)" if args.quick
              else "SYNTHETIC walker (shared data not found)")
    t0 = time.perf_counter()
    cycles = load_cycle_set(config)
    load_s = time.perf_counter() - t0
    print(f"source: {source}; {len(cycles.clips)} cycles of {len(cycles.classes)} classes, loaded and segmented "
          f"in {load_s:.1f} s")
    facts = {"source": source, "repeats": args.repeats, "load_s": load_s, "table_8_1": {}}
    for protocol in ("thesis",) if args.quick else ("thesis", "grouped"):
        seconds, rates = table_8_1(cycles, protocol, args.repeats, config.network("classifier"))
        facts["table_8_1"][protocol] = {"seconds": seconds, "accuracy": rates}
        shown = ", ".join(f"{k} {v:.1f}%" for k, v in rates.items())
        print(f"Table 8.1, {protocol:7} protocol: {seconds:6.1f} s (target <= 60 s); {shown}")
    model = train_model(cycles, n_pcs=config.n_pcs, classifier=config.network("classifier"),
                        translator=config.network("translator"))
    test = next(iter(config.style_sources[0].files), None) if real else None
    path = test or _walker_file()
    per_cycle, per_file_cycle, n = prediction(model, list(cycles.clips), path, args.repeats)
    print(f"prediction: {per_cycle:.1f} ms per cycle (target <= 50 ms); a whole file {per_file_cycle:.1f} ms per "
          f"cycle ({n} cycles: read, segment, score)")
    fits, n_train = training(cycles, cycles.themes[0], args.repeats, config.network("classifier"))
    base = fits["KNN Euclidean"]
    print(f"training one binary problem ({n_train} cycles): " +
          ", ".join(f"{k} {v:.2f} ms (x{v / base:.1f} of 1-NN)" for k, v in fits.items()))
    facts.update({"predict_ms_per_cycle": per_cycle, "file_ms_per_cycle": per_file_cycle, "fit_ms": fits,
                  "rbf_over_knn_fit": fits["RBFNN"] / base, "rbf_over_svm_linear_fit": fits["RBFNN"] / fits["SVM Linear"]})
    print_json(__file__, quick=args.quick, ratio=facts["rbf_over_knn_fit"],
               baseline="scikit-learn's 1-NN fit on the same features", **facts)
    return 0


def _walker_file():
    import tempfile

    from motion_core import generate_walk, write_walk

    path = Path(tempfile.mkdtemp()) / "happy.bvh"
    write_walk(generate_walk("happy", actor_index=4, cycles=5, fps=30), path)
    return path


if __name__ == "__main__":
    main()
