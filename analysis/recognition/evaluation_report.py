"""The recognition evaluation's report (Etemad 2014, chapter 8): Table 8.1 per protocol,
the families' averages beside the thesis's, the one-way ANOVAs, multi-class rates and
confusion, Figs. 8.1, 8.2, 8.7 and 8.8, in the shared report layout.

:func:`recognition_report` runs :func:`motion_core.recognition.evaluate` for each
protocol and writes into one new folder: every table as a spreadsheet-safe CSV with a
JSON sidecar (:func:`analysis.tables.write_table`), the figures
(:mod:`analysis.recognition.figures`) and ``report.html`` (:class:`HtmlReport`, with the
SYNTHETIC banner when the walks come from the walker).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import numpy as np
import pandas as pd

from motion_core.errors import ParameterError

from analysis.recognition import evaluation as R
from analysis.recognition import figures as F
from analysis.htmlreport import SYNTHETIC_MOTION_BANNER, HtmlReport, report_folder
from analysis.results import AnalysisResult
from analysis.tables import Column, Table, write_table
from motion_core.infrastructure.docs import fill_doc


@dataclass(frozen=True)
class RecognitionEvaluation(AnalysisResult):
    """What :func:`recognition_report` found: Table 8.1 per protocol, the families'
    averages beside the thesis's, the ANOVAs, multi-class rates and every prediction.

    Its facts are read as a mapping too (``evaluation["summary"]``: the families' averages
    per protocol as records; ``["notes"]``, ``["counts"]``, ``["protocols"]``, ...).

    Attributes
    ----------
    facts : dict
        The facts the report shows (name, counts, protocols, notes, synthetic, summary, ...).
    named : dict
        File name -> :class:`~analysis.tables.Table`, the tables written as CSV files.
    """

    facts: dict
    named: dict = field(default_factory=dict)

    title: ClassVar[str] = "Recognition of walking styles"
    sample: ClassVar[None] = None   # cycles of recordings, not participants

    @property
    def synthetic(self) -> bool:
        """The walks come from the procedural walker (SYNTHETIC motion)."""
        return bool(self.facts.get("synthetic"))

    @property
    def notes(self) -> tuple:
        return tuple(self.facts.get("notes", ()))

    @property
    def simulated_label(self) -> str:
        return "SYNTHETIC motion of the procedural walker, simulated data (no recording)" if self.synthetic else ""

    def __getitem__(self, key):
        return self.facts[key]

    def get(self, key, default=None):
        """A fact of the evaluation, as ``dict.get``.

        Parameters
        ----------
        key : str
            A key of :attr:`facts` (``"name"``, ``"protocols"``, ...).
        default : object, optional
            What is returned when the evaluation has no such fact.
        """
        return self.facts.get(key, default)

    def summary(self) -> str:
        """The families' averages per protocol beside the thesis's, as text."""
        tag = " (SIMULATED data: SYNTHETIC walker motion)" if self.synthetic else ""
        lines = [f"Recognition evaluation{tag}: {self.facts.get('name', '')}, protocols "
                 f"{', '.join(self.facts.get('protocols', []))}"]
        lines += [f"  {r['protocol']:>8} {r['classifier']:<6} {r['mean']:5.1f} ± {r['sd']:4.1f} % "
                  f"(thesis {r['thesis_mean']:.1f} ± {r['thesis_sd']:.1f})" for r in self.facts.get("summary", [])]
        return "\n".join(lines + [f"  note: {n}" for n in self.notes])

    def tables(self) -> dict:
        """The tables written as CSV files, by file name."""
        return dict(self.named)


def _text(header, description):
    return Column(header, description, kind="text")


COLUMNS = {
    "class": _text("Class", "a class of the data set (neutral or a style)"),
    "cycles": Column("Cycles", "gait cycles of the class", kind="int"),
    "takes": Column("Takes", "recordings (files, or walker walks) the cycles come from", kind="int"),
    "source": _text("Source", "a recording the cycles come from"),
    "protocol": _text("Protocol", "thesis: folds of one cycle per class, one reference and PCA for all; grouped: "
                                  "folds of whole takes, reference and PCA from the training takes"),
    "problem": _text("Problem", "a theme (binary: the theme against neutral) or multiclass (every class)"),
    "classifier": _text("Classifier", "KNN (1-NN), SVM or RBFNN (the RBF network ensembles)"),
    "parameter": _text("Parameter", "the KNN distance, the SVM kernel or the RBF function"),
    "fold": Column("Fold", "cross-validation fold, from 0", kind="int"),
    "cycle": Column("Cycle", "index of the cycle in the data set", kind="int"),
    "take": _text("Take", "the recording of the cycle"),
    "true": _text("True class", "the cycle's class"),
    "predicted": _text("Predicted", "the class the classifier chose"),
    "correct": Column("Correct", "the prediction is the true class", kind="bool"),
    "accuracy": Column("Percent correct", "percent of test cycles classified correctly", "%", "percent"),
    "n": Column("Test cycles", "number of test predictions", kind="int"),
    "mean": Column("Mean", "mean percent correct over parameters and themes (binary problems)", "%", "percent"),
    "sd": Column("SD", "its standard deviation (ddof = 1)", "%", "percent"),
    "cells": Column("Cells", "number of classifier x parameter x theme cells averaged", kind="int"),
    "thesis_mean": Column("Thesis mean", "Etemad 2014, 8.6: the family's average", "%", "percent"),
    "thesis_sd": Column("Thesis SD", "Etemad 2014, 8.6: its standard deviation", "%", "percent"),
    "factor": _text("Factor", "theme: cells grouped by theme; parameter: cells grouped by parameter"),
    "count": Column("Count", "number of test cycles", kind="int"),
    "proportion": Column("Proportion", "share of the true class's test cycles"),
    "Average": _text("Average", "mean ± SD (ddof = 1) along the row"),
    "thesis": Column("Thesis protocol", "percent correct, all classes at once", "%", "percent"),
    "grouped": Column("Grouped protocol", "percent correct, all classes at once", "%", "percent"),
}
PROTOCOL_TEXT = ("Thesis protocol: as Etemad (2014) did, one CoTW reference and one PCA for the whole data set and "
                 "folds of one cycle per class, so cycles of one recording are on both sides of a split and the "
                 "test cycles shaped the features. Grouped protocol: folds of whole takes, reference and PCA fitted "
                 "on the training takes only. The grouped rates are the honest estimate for a new recording.")


def _run_protocols(cycle_set, protocols, skip_unavailable, n_pcs, classifier, fitted, progress):
    from motion_core.recognition import evaluate

    records, notes = [], []
    for protocol in protocols:
        try:
            records += evaluate(cycle_set, protocol=protocol, n_pcs=n_pcs, rbf=classifier, features=fitted,
                                progress=progress)
        except ParameterError as exc:
            if not skip_unavailable or "protocol needs" not in str(exc):
                raise
            notes.append(f"The {protocol} protocol could not run: {exc}.")
    return records, notes


@report_folder
@fill_doc
def recognition_report(cycle_set, out, *, protocols=("thesis", "grouped"), skip_unavailable: bool = False,
                       n_pcs: int = 10, classifier: dict | None = None, translator: dict | None = None,
                       figures: dict | None = None, name: str = "recognition",
                       progress: bool = False) -> RecognitionEvaluation:
    """Evaluate ``cycle_set`` under each protocol and write the tables, figures and
    ``report.html`` into ``out`` (new, empty or an earlier report, replaced; any
    folder with ``overwrite``: see :func:`analysis.htmlreport.report_folder`).

    ``skip_unavailable`` leaves out, with a note, a protocol the data cannot support
    (the grouped one needs two takes per class). Returns a :class:`RecognitionEvaluation`,
    its facts as a mapping too (``summary``: the families' averages per protocol, as
    records; ``notes``; ...).

    Parameters
    ----------
    %(cycle_set)s
    %(out_report)s
    protocols : iterable of {"thesis", "grouped"}, default both
        The evaluation protocols run (:data:`PROTOCOL_TEXT`).
    skip_unavailable : bool, default False
        Leave out, with a note, a protocol the data cannot support instead of failing.
    n_pcs : int, default 10
        PCs of the feature space (PC 1 the ensembles' input).
    classifier : dict, optional
        Parameters of :class:`~motion_core.recognition.RBFEnsembleClassifier` (``goal``,
        ``spread``, ``max_neurons``, ``selection``).
    translator : dict, optional
        Parameters of the translator of Fig. 8.8
        (:class:`~motion_core.recognition.RBFTranslator`); goal 0, median spread, 10
        neurons, newrb selection by default.
    figures : dict, optional
        ``subspace`` (the two classes of Fig. 8.2), ``translation_theme`` and
        ``translation_dof`` (Fig. 8.8); the first themes and the most differing DOF by
        default.
    name : str, default "recognition"
        The data set's name, in the report's title.
    progress : bool, default False
        Show a progress bar over the folds.
    """
    from motion_core.recognition import fit_features

    out = Path(out)
    figures = {"subspace": cycle_set.themes[:2], "translation_theme": cycle_set.themes[0], "translation_dof": None,
               **(figures or {})}
    translator = {"goal": 0.0, "spread": "median", "max_neurons": 10, "selection": "newrb", **(translator or {})}
    fitted = fit_features(cycle_set.clips, n_pcs=n_pcs)   # the thesis protocol's, and the figures'
    records, notes = _run_protocols(cycle_set, protocols, skip_unavailable, n_pcs, classifier, fitted, progress)
    pred = R.predictions_frame(records)
    acc = R.accuracy(pred)
    themes = list(cycle_set.themes)
    synthetic = any(bool(c.metadata.get("synthetic")) for c in cycle_set.clips)
    facts = {"name": name, "n_pcs": n_pcs, "counts": cycle_set.counts(), "notes": notes, "synthetic": synthetic,
             "protocols": list(dict.fromkeys(pred["protocol"])), "classifier": classifier or {},
             "variance_captured": float(np.sum(fitted.space.explained_variance_ratio[:n_pcs])),
             "sources": sorted(set(cycle_set.sources))}
    named = tables(pred, acc, themes, facts)
    for table in named.values():
        write_table(table, out, synthetic=synthetic)
    facts["summary"] = named["family_summary"].data.to_dict("records")
    shown = _figures(cycle_set, fitted, pred, acc, themes, figures, translator, out, facts)
    _write_html(out / "report.html", facts, named, shown)
    return RecognitionEvaluation(facts, named)


@fill_doc
def tables(pred, acc, themes, facts) -> dict:
    """The tables written as CSV files, by file name.

    Parameters
    ----------
    %(pred_recognition)s
    %(acc_recognition)s
    %(themes_recognition)s
    facts : dict
        What the report states (``counts``, ``sources``, ``protocols``, ...), as
        :func:`recognition_report` gathers it.
    """
    counts = pd.DataFrame([{"class": c, **n} for c, n in facts["counts"].items()])
    multi = acc[acc["problem"] == "multiclass"].pivot_table(index=["classifier", "parameter"], columns="protocol",
                                                            values="accuracy", sort=False).reset_index()
    multi.columns.name = None
    out = [Table("data_set", "Cycles and takes per class", counts, COLUMNS),
           Table("sources", "Recordings the cycles come from", pd.DataFrame({"source": facts["sources"]}), COLUMNS),
           Table("family_summary", "Averages per classifier family (binary problems), beside the thesis's",
                 R.family_summary(acc, themes), COLUMNS)]
    theme_columns = {t: _text(t, f"percent correct, {t} against neutral (mean ± SD in Average rows)")
                     for t in themes}
    for protocol in facts["protocols"]:
        out.append(Table(f"table_8_1_{protocol}", f"Table 8.1, {protocol} protocol: percent correct, theme "
                                                  f"against neutral", R.table_8_1(acc, protocol, themes).reset_index(),
                         {**COLUMNS, **theme_columns}))
    out += [_anova_table(R.theme_anova(acc, themes)),
            Table("multiclass", "Multi-class recognition (all classes at once): percent correct", multi, COLUMNS),
            Table("accuracy", "Percent correct per protocol, problem, classifier and parameter", acc, COLUMNS),
            Table("confusion", "Every confusion matrix, long", R.confusion_long(pred), COLUMNS),
            Table("predictions", "Every test prediction", pred, COLUMNS)]
    return {t.name: t for t in out}


def _anova_table(anova: pd.DataFrame) -> Table:
    equal = ("F is not estimable where every cell is equal (e.g. all 100%).",) if anova["F"].isna().any() else ()
    return Table("anova", "One-way ANOVA of theme and of parameter per classifier family", anova, COLUMNS,
                 notes=equal)


def _figures(cycle_set, fitted, pred, acc, themes, figures, translator, out, facts) -> list:
    """Write every figure; ``(file name, caption)`` in report order. Adds Fig. 8.8's
    facts to ``facts``."""
    syn = {"synthetic": facts["synthetic"]}
    theme = figures["translation_theme"]
    fig88, facts["fig_8_8"] = F.figure_8_8(cycle_set, theme, translator, figures["translation_dof"], facts["n_pcs"],
                                           out, **syn)
    f88 = facts["fig_8_8"]
    return [(F.table_figure(acc, themes, out, **syn), "Table 8.1 as heat maps: percent correct per classifier, "
                                                      "parameter and theme (against neutral)."),
            (F.confusion_figure(pred, cycle_set.classes, out, **syn),
             "Multi-class confusion of each family's best parameter (rows sum to 1)."),
            (F.figure_8_1(fitted.space.explained_variance_ratio, facts["n_pcs"], out, **syn),
             "Variance of the joint angles captured by the first principal components (cf. Fig. 8.1)."),
            (F.figure_8_2(fitted.pcs, cycle_set.label_array, figures["subspace"], out, **syn),
             "Frames of two classes' cycles in PC subspaces (cf. Fig. 8.2)."),
            (F.figure_8_7(F.learning_curves(fitted, cycle_set, theme, f88["dof"]), out, **syn),
             "Training error against neurons added (cf. Fig. 8.7)."),
            (fig88, f"A neutral cycle translated towards {theme} on {f88['dof']} with contrasting goal, neuron and "
                    f"spread settings (cf. Fig. 8.8); the networks were trained on {f88['pairs']} neutral/stylistic "
                    f"pairs without {f88['held_out']}, whose (first) cycle is the input.")]


def _write_html(path, facts, named, figures) -> None:
    report = HtmlReport(f"{RecognitionEvaluation.title}: {facts['name']}", synthetic=facts["synthetic"],
                        banner=SYNTHETIC_MOTION_BANNER)
    counts = ", ".join(f"{c} {n['cycles']} cycles of {n['takes']} takes" for c, n in facts["counts"].items())
    report.front(facts["notes"], f"Gait cycles per class: {counts}; {len(facts['sources'])} recordings (listed at "
                                 f"the end).", methods_paragraph(facts))
    report.table(named["data_set"])
    report.heading("Protocols")
    report.paragraph(PROTOCOL_TEXT)
    report.heading("Recognition rates")
    report.table(named["family_summary"])
    for protocol in facts["protocols"]:
        report.table(named[f"table_8_1_{protocol}"])
    report.table(named["anova"])
    report.table(named["multiclass"])
    report.heading("Figures")
    for filename, caption in figures:
        report.figure(filename, caption)
    report.heading("Recordings")
    report.table(named["sources"])
    report.software()
    report.write(path)


def methods_paragraph(facts) -> str:
    """The methods in words, with this evaluation's settings, to paste into a paper.

    Parameters
    ----------
    facts : dict
        What the report states, as :func:`recognition_report` gathers it (``synthetic``,
        ``n_pcs``, ``variance_captured``, ``classifier``, ``protocols``).
    """
    clf = {"goal": 0.0, "spread": "median", "max_neurons": 10, **facts["classifier"]}
    protocols = " and ".join(facts["protocols"])
    return (f"{'Synthetic walks of the procedural walker' if facts['synthetic'] else 'Recorded walks'} were cut "
            "into gait cycles, turned to one heading and aligned with correlation-optimised time warping to one "
            "reference chosen by Eq. 4.9 (Etemad 2014); a PCA of the joint angles (root translation left out) kept "
            f"{facts['n_pcs']} components ({100 * facts['variance_captured']:.1f}% of the variance). Per class an "
            "ensemble of Gaussian RBF networks, designed as MATLAB's newrb does (orthogonal least squares; at most "
            f"{clf['max_neurons']} neurons, spread {clf['spread']}, goal {clf['goal']}), mapped PC 1 to each of PCs "
            "2 to "
            f"{facts['n_pcs']}; a cycle went to the class whose ensemble predicted most PCs best, ties broken by the "
            "summed error (Eqs. 8.5-8.6). Baselines on the same features were 1-NN with Euclidean, city-block, "
            "cosine and correlation distances and SVMs with linear, quadratic, cubic and Gaussian kernels "
            f"(scikit-learn). Rates were cross-validated under the {protocols} protocol(s) described below, for "
            "each theme against neutral (Table 8.1) and for all classes at once; one-way ANOVAs tested theme and "
            "parameter within each family (pingouin, checked against SciPy). Analyses used affectlab with "
            "scikit-learn, pingouin and SciPy (versions below).")
