"""The perception study of translated walks (Etemad 2014, 8.6, Table 8.2): the analysis
as one result object, and its report.

:func:`analyse_translation_perception` returns a :class:`TranslationPerceptionAnalysis`
(Table 8.2 as a tidy table of rates with tests against chance, one confusion table per
block); :func:`write_translation_perception_report` writes its CSV tables (JSON
sidecars), figures and ``report.html`` in the shared layout;
:func:`compute_translation_perception` computes it from a
:class:`~analysis.datafolder.DataFolder`, and :func:`analysis.reporting.report_analysis`
of it writes its report folder.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import pandas as pd

from analysis.recognition import perception as R
from analysis.datafolder import DataFolder
from analysis.htmlreport import HtmlReport
from analysis.plotting import report_style, save_figure
from analysis.sample import Sample, simulated_tag
from analysis.results import AnalysisResult
from analysis.style.figures import confusion_figure
from analysis.style.report import load_trials
from analysis.tables import Column, Table, choice_columns, write_table
from motion_core.infrastructure.docs import fill_doc

COLUMNS = {
    "theme": Column("Style", "the style the walk was translated towards (or recorded in)", kind="text"),
    "opposite": Column("Opposite", "the opposite style offered as the third choice", kind="text"),
    "condition": Column("Walk", "translated: a held-out neutral walk translated by the RBF ensembles; original: "
                                "a recorded walk of the style; neutral: the held-out neutral walk", kind="text"),
    "n_participants": Column("Participants", "number of participants who answered", kind="int"),
    "n": Column("Answers", "number of answers", kind="int"),
    "recognised": Column("Named the style", "percent of answers naming the style", "%", "percent"),
    "recognised_ci_low": Column("Named the style 95% CI low", "Clopper-Pearson 95% CI, lower bound", "%", "percent"),
    "recognised_ci_high": Column("Named the style 95% CI high", "Clopper-Pearson 95% CI, upper bound", "%",
                                 "percent"),
    "neutral_named": Column("Named neutral", "percent of answers naming neutral", "%", "percent"),
    "opposite_named": Column("Named the opposite", "percent of answers naming the opposite style", "%", "percent"),
    "chance": Column("Chance", "percent expected by guessing (one in the number of choices)", "%", "percent"),
    "p_binomial": Column("p (binomial)", "exact two-sided binomial test of the pooled answers against chance",
                         kind="p"),
    "participants_mean": Column("Participants' mean", "mean over participants of the percent naming the style",
                                "%", "percent"),
    "participants_mean_ci_low": Column("Participants' mean 95% CI low",
                                       "95% CI of that mean (t, cut at 0), lower bound", "%", "percent"),
    "participants_mean_ci_high": Column("Participants' mean 95% CI high",
                                        "95% CI of that mean (t, cut at 100), upper bound", "%", "percent"),
    "t": Column("t", "one-sample t-test of the participants' percentages against chance"),
    "df": Column("df", "degrees of freedom of the t-test", kind="int"),
    "p": Column("p (t-test)", "p-value of the t-test", kind="p"),
    "p_holm": Column("p (Holm)", "the t-test's p-value, Holm-corrected over the styles of one kind of walk",
                     kind="p"),
    "effect_size": Column("d", "Cohen's d: (participants' mean − chance) / SD"),
    "effect_size_measure": Column("Measure", "which effect size", kind="text"),
    "class": Column("Walk shown", "the class and kind of walk shown", kind="text"),
}
RATES_SHOWN = ("theme", "condition", "opposite", "n", "recognised", "recognised_ci_low", "recognised_ci_high",
               "neutral_named", "opposite_named", "chance", "p_binomial")
TESTS_SHOWN = ("theme", "condition", "n_participants", "participants_mean", "participants_mean_ci_low",
               "participants_mean_ci_high", "t", "df", "p", "p_holm", "effect_size")


@dataclass(frozen=True)
class TranslationPerceptionAnalysis(AnalysisResult):
    """Everything the Table 8.2 analysis found.

    Attributes
    ----------
    sample : Sample
    rates : DataFrame
        :func:`analysis.recognition.perception.perception_rates` (Table 8.2 and the tests).
    confusions : dict
        Block -> :func:`analysis.recognition.perception.block_confusion`.
    synthetic : bool or str
        :attr:`analysis.sample.Sample.synthetic` (True: all simulated; a text: which are).
    notes : tuple of str
    """

    sample: Sample
    rates: pd.DataFrame
    confusions: dict
    synthetic: bool | str = False
    notes: tuple = field(default=())

    title: ClassVar[str] = "Recognition of translated walking styles (Table 8.2)"
    report_name: ClassVar[str] = "translation perception report"

    def tables(self) -> dict:
        """The tables the report writes as CSV files, by file name (:func:`tables`)."""
        return {t.name: t for t in tables(self)}

    @fill_doc
    def write_report(self, out, *, timing=None) -> Path:
        """The report: :func:`write_translation_perception_report`.

        Parameters
        ----------
        %(out_report)s
        %(timing)s
        """
        return write_translation_perception_report(self, out, timing=timing)

    def summary(self) -> str:
        """The main results as text."""
        lines = [f"Table 8.2{simulated_tag(self.synthetic)}: {self.sample.n_included} participants"]
        for r in self.rates.itertuples():
            lines.append(f"  {r.condition} {r.theme}: {r.recognised:.1f}% named it, {r.neutral_named:.1f}% neutral, "
                         f"{r.opposite_named:.1f}% {r.opposite or 'the opposite'} (binomial p = {r.p_binomial:.3g})")
        return "\n".join(lines + [f"  note: {n}" for n in self.notes])


@fill_doc
def analyse_translation_perception(trials: pd.DataFrame, *, demographics: pd.DataFrame | None = None,
                                   withdrawn: int = 0, synthetic: bool | set = False) -> TranslationPerceptionAnalysis:
    """Table 8.2 from session rows (:func:`analysis.sessions.load_sessions`, without
    practice trials). Raises :class:`ParameterError` when there is no choice trial.

    Parameters
    ----------
    trials : pandas.DataFrame
        The session rows, without practice trials.
    %(demographics)s
    withdrawn : int, default 0
        How many participants withdrew (said in the sample's description).
    %(synthetic_ids)s
    """
    kinds = R.answer_kinds(trials)
    sample = Sample.of(sorted(kinds["participant_id"].unique()), withdrawn=withdrawn, demographics=demographics,
                       synthetic=synthetic)
    rates = R.perception_rates(kinds)
    confusions = {block: R.block_confusion(kinds, block) for block in dict.fromkeys(kinds["block"])}
    notes = sample.pilot_notes()
    notes += [f"t-test of {r.condition} {r.theme}: not estimable ({r.n_participants} participant(s) or no spread "
              f"between them)." for r in rates[rates["t"].isna()].itertuples()]
    notes += [f"{r.theme}: no answer named a third choice, so the opposite's name is not in the data."
              for r in rates[rates["opposite"].isna()].drop_duplicates("theme").itertuples()]
    return TranslationPerceptionAnalysis(sample, rates, confusions, sample.synthetic, tuple(notes))


@fill_doc
def compute_translation_perception(data: DataFolder) -> TranslationPerceptionAnalysis:
    """Table 8.2 (:func:`analyse_translation_perception`) of a data folder's sessions.

    Parameters
    ----------
    data : DataFolder
        The study's data folder (:class:`~analysis.datafolder.DataFolder`), read once.
    """
    return analyse_translation_perception(load_trials(data), demographics=data.participants,
                                          withdrawn=len(data.withdrawn), synthetic=data.simulated)


@fill_doc
def translation_perception_export(trials, *, demographics=None, simulated=None):
    """The answers for export (:func:`analysis.export.style_export` of the analysed
    choice trials): the long table gains ``answer`` (theme, neutral or opposite; for a
    neutral walk neutral or style) and ``opposite``; the wide table holds per block,
    class and condition the proportion of answers naming the walk's class.

    Parameters
    ----------
    trials : pandas.DataFrame or DataFolder
        The session rows, without practice trials; or a
        :class:`~analysis.datafolder.DataFolder`, whose rows, demographics and simulated
        flags are taken.
    %(demographics)s
    %(simulated_map)s
    """
    from analysis.export import style_export

    if isinstance(trials, DataFolder):
        trials, demographics, simulated = load_trials(trials), trials.participants, trials.synthetic_participants
    kinds = R.answer_kinds(trials)
    export = style_export(kinds, demographics=demographics, simulated=simulated)
    export.long["answer"] = kinds["answer"].to_numpy()
    export.long["opposite"] = kinds["opposite"].to_numpy()
    return export


def _confusion_table(block: str, table: pd.DataFrame) -> Table:
    choices = [c for c in table.columns if c not in ("class", "condition", "n")]
    shown = table.assign(**{"class": [c if k == "neutral" else f"{c} ({k})"
                                      for c, k in zip(table["class"], table["condition"])]})
    return Table(f"table_8_2_{block}", f"Block {block}: proportion of answers naming each choice (rows: the walk "
                                       f"shown; cf. Table 8.2)", shown.drop(columns="condition"),
                 {**COLUMNS, **choice_columns(choices, "proportion of answers naming")})


def tables(result: TranslationPerceptionAnalysis) -> list:
    """The tables written as CSV files.

    Parameters
    ----------
    result : TranslationPerceptionAnalysis
        The analysis.
    """
    rates = Table("table_8_2_rates", "Percent of answers naming the style, neutral and the opposite (Table 8.2), "
                                     "with tests against chance", result.rates, COLUMNS)
    return [rates] + [_confusion_table(b, t) for b, t in result.confusions.items()]


@fill_doc
def table_8_2_figure(rates: pd.DataFrame, folder, *, synthetic: bool) -> str:
    """Per style, stacked bars of the answers to its translated and recorded walks.

    Parameters
    ----------
    rates : pandas.DataFrame
        Table 8.2 (:func:`~analysis.recognition.perception.perception_rates`).
    %(folder_figure)s
    %(synthetic)s
    """
    rows = [(f"{r.theme} ({r.condition})", r) for r in rates.itertuples()]
    parts = (("recognised", "named the style", "tab:green"), ("neutral_named", "named neutral", "0.7"),
             ("opposite_named", "named the opposite", "tab:red"))
    with report_style() as plt:
        fig, ax = plt.subplots(figsize=(7.5, 0.45 * len(rows) + 1.6), constrained_layout=True)
        labels = [label for label, _ in rows][::-1]
        left = [0.0] * len(rows)
        for key, text, colour in parts:
            values = [getattr(r, key) for _, r in rows][::-1]
            ax.barh(labels, values, left=left, color=colour, label=text)
            left = [a + b for a, b in zip(left, values)]
        ax.axvline(rates["chance"].iloc[0], color="black", ls="--", lw=1, label="chance (1 in 3)")
        ax.set(xlim=(0, 100), xlabel="percent of answers", ylabel="walk shown")
        ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4, fontsize=8, frameon=False)
        fig.suptitle("What participants named translated and original walks (cf. Etemad 2014, Table 8.2)")
        return save_figure(fig, folder, "figure_table_8_2", synthetic=synthetic)


@fill_doc
def write_translation_perception_report(result: TranslationPerceptionAnalysis, out, *, timing=None) -> Path:
    """Write the tables (CSV + JSON sidecar), figures and ``report.html`` (with the
    sessions' display timing when given); returns the report's path.

    Parameters
    ----------
    result : TranslationPerceptionAnalysis
        The analysis.
    out : str or Path
        The report folder (created if missing).
    %(timing)s
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = tables(result)
    for table in written:
        write_table(table, out, synthetic=result.synthetic)
    report = HtmlReport(result.title, synthetic=result.synthetic)
    report.front(result.notes, result.sample.describe(), methods_paragraph(result))
    report.heading("Table 8.2: what the walks were named")
    report.table(Table("rates", written[0].title, result.rates, COLUMNS, shown=RATES_SHOWN))
    report.table(Table("tests", "Participants' own rates against chance (the test that respects repeated answers)",
                       result.rates, COLUMNS, shown=TESTS_SHOWN))
    report.figure(table_8_2_figure(result.rates, out, synthetic=result.synthetic),
                  "Percent of answers naming the style, neutral and the opposite; dashed: chance.")
    report.heading("Answers per block")
    for table in written[1:]:
        report.table(table)
        title = f"Block {table.name.removeprefix('table_8_2_')}: proportion naming each choice"
        report.figure(confusion_figure(table.data, out, table.name, title, synthetic=result.synthetic),
                      "The same proportions as a heat map: rows the walk shown, columns the choice named.")
    return report.finish(out, timing)


def methods_paragraph(result: TranslationPerceptionAnalysis) -> str:
    """The methods in words, to paste into a paper.

    Parameters
    ----------
    result : TranslationPerceptionAnalysis
        The analysis.
    """
    s = result.sample
    return (f"{'Simulated answers' if result.synthetic is True else 'Answers'} of {s.n_included} participants "
            f"({s.age_gender()}) were analysed; practice trials were left out. Neutral walks held out of training "
            "were translated towards each style by ensembles of Gaussian RBF networks, one per joint angle "
            "(Etemad 2014, Eqs. 8.9-8.10), and shown with the neutral walks and recorded walks of each style; "
            "participants chose among the style, its opposite and neutral (Etemad 2014, Table 8.2). For each "
            "style and kind of walk we report the percent of answers naming the style, neutral and the opposite; "
            "the rate of naming the style was tested against chance (one in three) with an exact two-sided "
            "binomial test of the pooled answers (Clopper-Pearson 95% CI), as the thesis pooled them, and, "
            "because each participant gave several answers, with a one-sample t-test of the participants' own "
            "percentages (95% CI, Cohen's d; Holm-corrected over styles). Analyses used affectlab with SciPy and "
            "statsmodels (versions below).")
