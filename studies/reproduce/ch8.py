"""Chapter 8: a unified system for recognition and translation (Etemad 2014).

* ``recognition`` - Table 8.1 and Figs. 8.1, 8.2, 8.7, 8.8 by the recognition
  evaluation (:func:`analysis.recognition.evaluation_report.recognition_report`, thesis protocol:
  one reference and PCA for all cycles, one cycle per class per fold). The thesis's
  young, old, energetic and tired walks (its own recordings) are Bandai dataset-2's
  youthful, elderly, active and exhausted walks; its HDM05 happy and sad walks are
  dataset-1's. The walker has happy, sad, energetic and tired (no young or old).
* ``perception`` - Table 8.2 by the perception study of translated walks
  (:mod:`studies.recognition`): the study is built on the run's motion (translation
  ensembles trained, held-out neutral walks translated towards each style and rendered),
  answered by simulated raters (:class:`studies.recognition.simulate.TranslationObserver`
  with the rates of translated walks set from Table 8.2) in the session file format, and
  analysed by :mod:`analysis.recognition.perception_report`; every number is the median (and
  central 95%) over the simulated studies (:mod:`.ch8_perception`).
"""
from __future__ import annotations

import shutil

import numpy as np
import pandas as pd

from .ch8_perception import perception_files, run_perception
from .registry import Chapter, Part
from .results import FigureOut, PartResult, Reproduced
from motion_core.infrastructure.docs import fill_doc

FAMILIES = {"KNN": ("Euclidean", "City block", "Cosine", "Correlation"), "SVM": ("Linear", "Quadratic", "Cubic", "GRBF"),
            "RBFNN": ("Gaussian",)}
THEMES = ("happy", "sad", "young", "old", "energetic", "tired")
#: the thesis's classes per cycle set: (dataset, themes, cycles per class: 15 for its own walks, 16 for HDM05)
SETS = {"carleton": ("dataset-2", ("young", "old", "energetic", "tired"), 15),
        "hdm05": ("dataset-1", ("happy", "sad"), 16)}
NETWORK = {"goal": 0.0, "spread": "median", "max_neurons": 10, "selection": "newrb"}



@fill_doc
def cycle_sets(ctx) -> dict:
    """Name -> (CycleSet, dataset label) of the data the recognition runs on.

    Parameters
    ----------
    %(ctx_reproduce)s
    """
    from motion_core.recognition import cycle_set_from_walks

    src = ctx.source
    if not src.real:
        themes = ("happy", "sad", "energetic", "tired")
        walks = {c: src.walks(c) for c in ("neutral", *themes)}
        return {"walker": (cycle_set_from_walks(walks, cycles_per_class=ctx.pick(6, 12)), src.label())}
    out = {}
    for name, (dataset, themes, n) in SETS.items():
        walks = {c: src.walks(c, dataset) for c in ("neutral", *themes)}
        out[name] = (cycle_set_from_walks(walks, cycles_per_class=ctx.pick(6, n)), src.label(dataset))
    return out


@fill_doc
def run_recognition(ctx, folder) -> PartResult:
    """Table 8.1 and Figs. 8.1, 8.2, 8.7, 8.8: the recognition evaluation (:func:`analysis.recognition.evaluation_report.recognition_report`) of each data set of :func:`cycle_sets`.

    Parameters
    ----------
    %(ctx_folder_part)s
    """
    from analysis.recognition.evaluation import theme_anova
    from analysis.recognition.evaluation_report import recognition_report
    from motion_core.recognition import fit_features

    result, accuracies = PartResult(), []
    for name, (cycles, label) in cycle_sets(ctx).items():
        out = folder / name
        shutil.rmtree(out, ignore_errors=True)        # a recomputed part writes a fresh report
        pair = ["energetic", "tired"] if "energetic" in cycles.themes else list(cycles.themes[:2])
        facts = recognition_report(cycles, out, protocols=("thesis",), n_pcs=10, classifier=NETWORK, translator=NETWORK,
                                   figures={"subspace": pair, "translation_theme": cycles.themes[0]},
                                   name=f"reproduce{name}", progress=False)
        acc = pd.read_csv(out / "accuracy.csv")
        acc["data"] = f"{label}, {sum(n['cycles'] for n in facts['counts'].values())} cycles"
        accuracies.append(acc)
        ratio = fit_features(cycles.clips, n_pcs=10).space.explained_variance_ratio
        _variance(name, ratio, label, result)
        _figures(ctx, out, name, label, result)
    acc = pd.concat(accuracies, ignore_index=True)
    acc = acc[(acc["protocol"] == "thesis") & acc["problem"].isin(THEMES)]
    _table_8_1(acc, result)
    themes = [t for t in THEMES if t in set(acc["problem"])]
    anova = theme_anova(acc.drop(columns="data"), themes)
    for fam, factor, key in (("KNN", "parameter", "knn_objective"), ("SVM", "parameter", "svm_kernel"),
                             ("KNN", "theme", "knn_theme"), ("SVM", "theme", "svm_theme")):
        row = anova[(anova["classifier"] == fam) & (anova["factor"] == factor)].iloc[0]
        result.values[f"t8_1_anova_{key}"] = Reproduced(float(row["F"]), data=_data(acc, themes),
                                                       df=(int(row["df1"]), int(row["df2"])), p=float(row["p"]))
    from .published import load_published

    absent = [t for t in THEMES if t not in themes]
    for v in load_published().chapter(8).values:
        if v.id.startswith("t8_1_") and any(v.id.endswith(f"_{t}") for t in absent):
            result.missing[v.id] = f"{ctx.source.label()} has no {v.id.rsplit('_', 1)[1]} walks"
    return result


def _data(acc, themes) -> str:
    sets = "; ".join(dict.fromkeys(acc["data"]))
    return f"{sets} ({len(themes)} of 6 themes)" if len(themes) < len(THEMES) else sets


def _table_8_1(acc, result) -> None:
    """Every cell of Table 8.1, each row's mean ± SD over themes and each family's mean ±
    SD over parameters (per theme and over all cells)."""
    themes = [t for t in THEMES if t in set(acc["problem"])]
    cell = acc.set_index(["classifier", "parameter", "problem"])["accuracy"]
    data = {t: acc[acc["problem"] == t]["data"].iloc[0] for t in themes}
    for fam, params in FAMILIES.items():
        for par in params:
            key = f"t8_1_{fam.lower()}_{par.lower().replace(' ', '')}"
            row = [cell[(fam, par, t)] for t in themes]
            for t, v in zip(themes, row):
                result.values[f"{key}_{t}"] = Reproduced(float(v), data=data[t])
            result.values[f"{key}_avg"] = Reproduced(float(np.mean(row)), sd=float(np.std(row, ddof=1)),
                                                     data=_data(acc, themes))
        if len(params) > 1:
            for t in themes:
                col = [cell[(fam, p, t)] for p in params]
                result.values[f"t8_1_{fam.lower()}_family_{t}"] = Reproduced(float(np.mean(col)), data=data[t],
                                                                             sd=float(np.std(col, ddof=1)))
            everything = [cell[(fam, p, t)] for p in params for t in themes]
            result.values[f"t8_1_{fam.lower()}_family_all"] = Reproduced(
                float(np.mean(everything)), sd=float(np.std(everything, ddof=1)), data=_data(acc, themes))


def _variance(name, ratio, label, result) -> None:
    cum = 100 * np.cumsum(ratio)
    if name in ("carleton", "walker"):
        result.values["f8_1_ours_6"] = Reproduced(float(cum[5]), data=label)
        result.values["f8_1_15"] = Reproduced(float(cum[14]), data=label)
    if name in ("hdm05", "walker"):
        result.values["f8_1_hdm05_3"] = Reproduced(float(cum[2]), data=label)


def _figures(ctx, out, name, label, result) -> None:
    syn = not ctx.source.real
    report = f"{name}/report.html"
    shown = {"fig_8_1": ("fig_8_1*.png", "Cumulative variance captured against the number of PCs"),
             "fig_8_2": ("fig_8_2*.png", "Frames of two styles' cycles in the PC 1-PC 2 and PC 1-PC 8 planes"),
             "fig_8_7": ("fig_8_7*.png", "Learning curves of one ensemble's network and one translator"),
             "fig_8_8": ("fig_8_8*.png", "A held-out neutral cycle translated under contrasting goal, neuron and "
                                         "spread settings"),
             "table_8_1": ("table_8_1*.png", "Table 8.1's cells as heat maps")}
    if name == "hdm05":      # the figures come from the main set; happy/sad add Table 8.1's columns
        shown = {"table_8_1": shown["table_8_1"]}
    for item, (pattern, caption) in shown.items():
        files = sorted(out.glob(pattern))
        if files:
            result.figures.append(FigureOut(item, ctx.rel(files[0]), f"{caption}, {label} (full recognition "
                                            f"report: ch8/recognition/{report}).", synthetic_motion=syn))


CHAPTER = Chapter(8, (
    Part("recognition", run_recognition,
         lambda ctx: ctx.source.data_files(("neutral", "young", "old", "energetic", "tired", "happy", "sad")),
         "Table 8.1, Figs. 8.1, 8.2, 8.7, 8.8"),
    Part("perception", run_perception, perception_files, "Table 8.2 (simulated raters)"),
))
