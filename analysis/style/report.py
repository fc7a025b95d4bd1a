"""The style studies' analysis as one result object, and its report.

Synthesis data: Table 7.5 (two-way ANOVA per theme), Fig. 7.12 (ratings by weight and
by number of features), Fig. 7.14 (inversion ratings), Table 7.2 (validation of the
neutral walk). Translation data: Tables 6.4-6.5 (recognition of translations), with the
originals' and neutral targets' confusion beside them. Which analyses run follows the
blocks present. :func:`analyse_style` returns a :class:`StyleAnalysis`;
:func:`write_style_report` writes its tables, figures and ``report.html``;
:func:`compute_style` computes it from a :class:`~analysis.datafolder.DataFolder`, and
:func:`analysis.reporting.report_analysis` of it writes its report folder.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import ClassVar

import pandas as pd

from motion_core.errors import ParameterError

from analysis.style import tables as S
from analysis.style import figures as F
from analysis.datafolder import DataFolder
from analysis.sample import Sample, simulated_tag
from analysis.results import AnalysisResult
from analysis.report_sections import Section, write_sections
from analysis.tables import Table, choice_columns
from motion_core.infrastructure.docs import fill_doc

RECOGNITION_CONDITIONS = ("translated", "original", "neutral")
ANOVA_SHOWN = ("theme", "effect", "F", "df1", "df2", "p", "effect_size", "effect_size_measure", "note")
WITHIN_SHOWN = ("theme", "effect", "F", "df1", "df2", "correction", "epsilon", "p", "p_uncorrected", "effect_size",
                "effect_size_measure", "note")


@dataclass(frozen=True)
class StyleAnalysis(AnalysisResult):
    """Everything the style analysis found; a table is None when its block is absent.

    Attributes
    ----------
    sample : Sample
    blocks : tuple of str
        The blocks in the data.
    anova : DataFrame or None
        :func:`analysis.style.tables.weight_feature_anova` (Table 7.5 and the within design).
    cell_means : DataFrame or None
        :func:`analysis.style.tables.cell_means` (Fig. 7.12).
    inversion : DataFrame or None
        :func:`analysis.style.tables.inversion_summary` (Fig. 7.14).
    validation : DataFrame or None
        :func:`analysis.style.tables.confusion` of the validation block (Table 7.2).
    recognition : dict
        Condition (translated, original, neutral) -> confusion table (Tables 6.4-6.5).
    assumptions : DataFrame
        :func:`analysis.style.tables.style_assumption_checks`.
    synthetic : bool or str
        :attr:`analysis.sample.Sample.synthetic` (True: all simulated; a text: which are).
    notes : tuple of str
    """

    sample: Sample
    blocks: tuple
    anova: pd.DataFrame | None
    cell_means: pd.DataFrame | None
    inversion: pd.DataFrame | None
    validation: pd.DataFrame | None
    recognition: dict
    assumptions: pd.DataFrame
    synthetic: bool | str = False
    notes: tuple = field(default=())

    title: ClassVar[str] = "Style study analysis"
    report_name: ClassVar[str] = "style report"

    def tables(self) -> dict:
        """The tables the report writes as CSV files, by file name."""
        checks = [Table("assumption_checks", "Assumption checks", self.assumptions)] if not self.assumptions.empty \
            else []
        return {t.name: t for t in [t for s in sections(self) for t in s.written] + checks}

    @fill_doc
    def write_report(self, out, *, timing=None) -> Path:
        """The report: :func:`write_style_report`.

        Parameters
        ----------
        %(out_report)s
        %(timing)s
        """
        return write_style_report(self, out, timing=timing)

    def summary(self) -> str:
        """The main results as text."""
        lines = [f"Style analysis{simulated_tag(self.synthetic)}: {self.sample.n_included} "
                 f"participants; blocks {', '.join(self.blocks)}"]
        if self.anova is not None:
            for r in self.anova[self.anova["note"] == ""].itertuples():
                lines.append(f"  {r.theme} {r.design} {r.effect}: F({r.df1}, {r.df2}) = {r.F:.2f}, p = {r.p:.3g}, "
                             f"{r.effect_size_measure} {r.effect_size:.3f}")
        if self.inversion is not None:
            for r in self.inversion.itertuples():
                lines.append(f"  inversion {r.theme}: mean {r.mean:.2f} [{r.mean_ci_low:.2f}, {r.mean_ci_high:.2f}], "
                             f"t({r.df}) = {r.t:.2f}, p = {r.p:.3g}, d = {r.effect_size:.2f}")
        for condition, table in self.recognition.items():
            correct = {r["class"]: r.get(r["class"], 0.0) for r in table.to_dict("records")}
            lines.append(f"  recognition of {condition} walks: " + ", ".join(f"{c} {v:.2f}" for c, v in correct.items()))
        return "\n".join(lines + [f"  note: {n}" for n in self.notes])


@fill_doc
def analyse_style(trials: pd.DataFrame, *, demographics: pd.DataFrame | None = None, withdrawn: int = 0,
                  synthetic: bool | set = False) -> StyleAnalysis:
    """Run the analyses of the blocks present in ``trials`` (session rows,
    :func:`analysis.sessions.load_sessions`). Raises :class:`ParameterError` when
    there are no trials.

    Parameters
    ----------
    trials : pandas.DataFrame
        Session rows (:func:`analysis.sessions.load_sessions`), at least one.
    %(demographics)s
    %(withdrawn_count)s
    %(synthetic_ids)s
    """
    if trials.empty:
        raise ParameterError("no trials to analyse")
    blocks = tuple(sorted(set(trials["block"])))
    sample = Sample.of(sorted(trials["participant_id"].astype(str).unique()), withdrawn=withdrawn,
                       demographics=demographics, synthetic=synthetic)
    ratings = S.synthesis_ratings(trials) if "ratings" in blocks else None
    anova = S.weight_feature_anova(ratings) if ratings is not None else None
    inversion = S.inversion_summary(trials) if "inversion" in blocks else None
    recognition = {}
    for condition in RECOGNITION_CONDITIONS if "recognition" in blocks else ():
        d = trials[(trials["block"] == "recognition") & (trials["condition"] == condition)]
        if not d.empty:
            recognition[condition] = S.confusion(d)
    notes = sample.pilot_notes()
    if anova is not None:
        notes += [f"{'repeated-measures' if r.design == 'within' else 'between-subjects'} ANOVA, {r.theme}: {r.note}."
                  for r in anova[anova["note"] != ""].itertuples()]
    if inversion is not None:
        notes += [f"inversion t-test, {r.theme}: not estimable with {r.n} participant(s) or no spread."
                  for r in inversion[inversion["t"].isna()].itertuples()]
    return StyleAnalysis(sample, blocks, anova, S.cell_means(ratings) if ratings is not None else None, inversion,
                         S.confusion(trials, block="validation") if "validation" in blocks else None, recognition,
                         S.style_assumption_checks(ratings, anova, trials), sample.synthetic, tuple(notes))


def load_trials(source) -> pd.DataFrame:
    """The session rows of a style study's data folder (a
    :class:`~analysis.datafolder.DataFolder` or its path); :class:`ParameterError` when it
    has none.

    Parameters
    ----------
    source : DataFolder or str or Path
        The study's data folder, or its path.
    """
    data = DataFolder.of(source)
    if data.trials.empty:
        raise ParameterError(f"{data}: no session files (sub-*/ses-*/beh/*_beh.tsv)")
    return data.trials


@fill_doc
def compute_style(data: DataFolder) -> StyleAnalysis:
    """The style analysis (:func:`analyse_style`) of a data folder's sessions.

    Parameters
    ----------
    %(data_datafolder)s
    """
    return analyse_style(load_trials(data), demographics=data.participants, withdrawn=len(data.withdrawn),
                         synthetic=data.simulated)


def _confusion_table(name: str, title: str, table: pd.DataFrame) -> Table:
    return Table(name, title, table, choice_columns([c for c in table.columns if c not in ("class", "n")],
                                                    "proportion of answers naming"))


def sections(result: StyleAnalysis) -> list:
    """The report's sections for the blocks present.

    Parameters
    ----------
    result : StyleAnalysis
        The style analysis (:func:`analyse_style`).
    """
    out = []
    if result.anova is not None:
        between, within = (result.anova[result.anova["design"] == d] for d in ("between", "within"))
        means = Table("figure_7_12_means", "Mean rating per theme, k and w (Fig. 7.12)", result.cell_means)
        out.append(Section(
            "Synthesis ratings: weight x number of features",
            [Table("table_7_5_anova", "Weight x number of features ANOVA, both designs", result.anova), means],
            [Table("between", "Between-subjects cells, as the thesis (cf. Table 7.5)", between, shown=ANOVA_SHOWN),
             Table("within", "Repeated-measures ANOVA (the within-subject design)", within, shown=WITHIN_SHOWN),
             means],
            [(F.figure_7_12, result.cell_means, "Mean rating (± SE over participants) by weight and by number of "
                                                 "features.")]))
    if result.inversion is not None:
        inv = Table("figure_7_14_inversion", "Inversion ratings: one-sample t-test against 0", result.inversion)
        out.append(Section("Inversion ratings (Fig. 7.14)", [inv], [inv],
                           [(F.figure_7_14, result.inversion, "Mean inversion rating (± SE) per theme.")]))
    if result.validation is not None:
        val = _confusion_table("table_7_2_validation", "Validation: proportion naming each style", result.validation)
        out.append(Section("Validation of the neutral walk (Table 7.2)", [val], [val]))
    for condition, table in result.recognition.items():
        title = f"Recognition of {condition} walks (rows: shown, columns: named; cf. Tables 6.4-6.5)"
        rec = _confusion_table(f"recognition_{condition}", title, table)
        draw = partial(F.confusion_figure, name=rec.name, title=title)
        out.append(Section(f"Recognition: {condition} walks", [rec], [rec], [(draw, table, title)]))
    return out


@fill_doc
def write_style_report(result: StyleAnalysis, out, *, timing=None) -> Path:
    """Write the tables (CSV + JSON sidecar), figures and ``report.html`` (with the
    sessions' display timing when given); returns the report's path.

    Parameters
    ----------
    result : StyleAnalysis
        The style analysis (:func:`analyse_style`).
    %(out_report)s
    %(timing)s
    """
    assumptions = Table("assumption_checks", "Assumption checks", result.assumptions)
    checks = [Section("Assumption checks", [assumptions], [assumptions])] if not result.assumptions.empty else []
    return write_sections(result, out, sections(result) + checks, methods_paragraph(result), timing=timing)


def methods_paragraph(result: StyleAnalysis) -> str:
    """The methods in words, for the blocks present, to paste into a paper.

    Parameters
    ----------
    result : StyleAnalysis
        The style analysis (:func:`analyse_style`).
    """
    s = result.sample
    parts = [f"{'Simulated answers' if result.synthetic is True else 'Answers'} of {s.n_included} participants "
             f"({s.age_gender()}) were analysed."]
    if result.anova is not None:
        parts.append("Ratings of the synthesised walks were analysed per theme with a two-way ANOVA of weight w and "
                     "number of features k with their interaction, treating ratings as independent as the thesis "
                     "did (Etemad 2014, Table 7.5; partial eta squared), and with a repeated-measures ANOVA on each "
                     "participant's cell means (partial eta squared; Mauchly's test of sphericity, with the "
                     "Greenhouse-Geisser correction where sphericity was rejected or could not be tested).")
    if result.inversion is not None:
        parts.append("Ratings of walks with inverted features (-7 the opposite theme, +7 the theme) were averaged "
                     "per participant and tested against 0 with one-sample t-tests (95% CI, Cohen's d).")
    if result.recognition or result.validation is not None:
        parts.append("Recognition is reported as the proportion of answers naming each style for each style "
                     "shown (cf. Etemad 2014, Tables 6.4-6.5).")
    if not result.assumptions.empty:
        parts.append("Normality was checked with Shapiro-Wilk tests.")
    parts.append("Analyses used affectlab with statsmodels, pingouin and SciPy (versions below).")
    return " ".join(parts)
