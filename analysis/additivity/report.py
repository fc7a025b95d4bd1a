"""The additivity study's analysis as one result object, and its report.

:func:`analyse` runs every analysis on :class:`~analysis.additivity.model.AdditivityData` and
returns an :class:`AdditivityAnalysis` (tables as tidy DataFrames, ``summary()``);
:func:`write_report` writes its CSV tables (with JSON sidecars), Figs. 5.5-5.9, Table
5.2 and ``report.html``; :func:`compute_additivity` computes it from a
:class:`~analysis.datafolder.DataFolder` (its sessions or a tidy CSV) and
:func:`analysis.reporting.report_analysis` writes the report folder of that
(:func:`analyze` does both).
A pilot with few participants gives a report that says what cannot be estimated; with
no participant left there is nothing to analyse and :class:`ParameterError` says why.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar, NamedTuple

import pandas as pd

from consent.outputs import home_of
from consent.registry import WithdrawnError
from motion_core.errors import ParameterError

from analysis.additivity import model as A
from analysis.additivity import figures as F
from analysis.additivity import stats as S
from analysis.datafolder import DataFolder
from analysis.htmlreport import HtmlReport
from analysis.mixed import LLF_TOLERANCE, OPTIMIZERS
from analysis.sample import MIN_PARTICIPANTS, Sample, simulated_tag
from analysis.results import AnalysisResult
from analysis.tables import Table, choice_columns, write_table
from motion_core.infrastructure.docs import fill_doc


@dataclass(frozen=True)
class AdditivityAnalysis(AnalysisResult):
    """Everything the additivity analysis found.

    Attributes
    ----------
    sample : Sample
        Participants with data, excluded (and why), withdrawn, age and gender.
    validation : DataFrame
        Table 5.2 (:func:`analysis.additivity.model.validation_table`).
    condition_means : DataFrame
        Fig. 5.5 (:func:`analysis.additivity.model.condition_means`).
    thesis_anova : DataFrame
        :func:`analysis.additivity.stats.thesis_anovas`.
    repeated_measures : DataFrame
        :func:`analysis.additivity.stats.repeated_measures`.
    assumptions : DataFrame
        :func:`analysis.additivity.stats.assumption_checks`.
    mixed_attempts : DataFrame
        Every mixed-model fit tried (:data:`analysis.additivity.stats.ATTEMPT_COLUMNS`):
        each optimizer and random-effects structure until one converged.
    fit, fit_capped : AdditivityFit
        The additivity model without and with the cap at 1.
    normalized : DataFrame
        The included participants' ratings with ``normalized`` (Eq. 5.1).
    synthetic : bool or str
        :attr:`analysis.sample.Sample.synthetic`: True when every participant is simulated, a text naming
        the simulated ones of a mixed sample.
    notes : tuple of str
        Warnings for the reader: a small sample, what cannot be estimated, models that
        did not converge.
    """

    sample: Sample
    validation: pd.DataFrame
    condition_means: pd.DataFrame
    thesis_anova: pd.DataFrame
    repeated_measures: pd.DataFrame
    assumptions: pd.DataFrame
    fit: A.AdditivityFit
    fit_capped: A.AdditivityFit
    normalized: pd.DataFrame
    synthetic: bool | str = False
    notes: tuple = field(default=())
    mixed_attempts: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=S.ATTEMPT_COLUMNS))

    title: ClassVar[str] = "Additivity of perceived affect from limb motion"
    report_name: ClassVar[str] = "additivity report"

    def tables(self) -> dict:
        """The tables the report writes as CSV files, by file name (:func:`tables`)."""
        return tables(self)

    @fill_doc
    def write_report(self, out, *, timing=None) -> Path:
        """The report: :func:`write_report`.

        Parameters
        ----------
        %(out_report)s
        %(timing)s
        """
        return write_report(self, out, timing=timing)

    @property
    def additivity_summary(self) -> pd.DataFrame:
        """The per-class rows of both fits (``capped`` False, then True)."""
        return pd.concat([self.fit.classes, self.fit_capped.classes], ignore_index=True)

    def summary(self) -> str:
        """The main results as text."""
        lines = [f"Additivity analysis{simulated_tag(self.synthetic)}: "
                 f"{self.sample.n_included} of {len(self.sample.participants)} participants included"]
        for r in self.thesis_anova.itertuples():
            lines.append(f"  {r.test}, {r[2]}: F({r.df1}, {r.df2}) = {r.F:.2f}, p = {r.p:.3g}, "
                         f"{r.effect_size_measure} {r.effect_size:.3f}")
        lines += [self.fit.summary(), self.fit_capped.summary()]
        lines += [f"  note: {n}" for n in self.notes]
        return "\n".join(lines)


def analyse(data: A.AdditivityData, *, demographics: pd.DataFrame | None = None, withdrawn: int = 0,
            synthetic: bool | set = False) -> AdditivityAnalysis:
    """Run every analysis of the additivity study.

    Parameters
    ----------
    data : AdditivityData
        Validation answers and ratings (:func:`analysis.additivity.model.from_sessions`).
    demographics : DataFrame, optional
        ``participant_id``, ``age``, ``gender`` (:func:`analysis.sessions.read_participants`).
    withdrawn : int
        Participants who withdrew (for the sample's description).
    synthetic : bool or set
        Every participant is simulated (True), none (False), or the ids of the simulated ones;
        labels every table, figure and the report.

    Returns
    -------
    AdditivityAnalysis

    Raises
    ------
    ParameterError
        When no participant is left to analyse, or no included participant's ratings
        vary within a class (Eq. 5.1 is then undefined).
    """
    sample = Sample.of(sorted(data.ratings["participant_id"].astype(str).unique()),
                       A.validation_failures(data.validation), withdrawn=withdrawn, demographics=demographics,
                       synthetic=synthetic)
    if sample.n_included == 0:
        raise ParameterError(f"no participant left to analyse: {len(sample.participants)} with ratings, "
                             f"{len(sample.excluded)} excluded by validation; nothing can be estimated")
    norm = A.normalise(data.ratings[data.ratings["participant_id"].isin(sample.included)])
    if norm["normalized"].notna().sum() == 0:
        raise ParameterError("no included participant's ratings vary within a class: the normalization "
                             "(Etemad 2014, Eq. 5.1) is undefined, nothing can be estimated")
    fit, capped = A.additivity(norm), A.additivity(norm, cap=True)
    attempts = []
    thesis, rm = S.thesis_anovas(norm), S.repeated_measures(norm, attempts)
    return AdditivityAnalysis(sample, A.validation_table(data.validation), A.condition_means(norm), thesis, rm,
                              S.assumption_checks(norm, [fit, capped], rm), fit, capped, norm, sample.synthetic,
                              _notes(sample, norm, thesis, rm, fit),
                              pd.DataFrame(attempts, columns=S.ATTEMPT_COLUMNS))


def _notes(sample: Sample, norm, thesis, rm, fit) -> tuple:
    notes = []
    if sample.is_pilot:
        notes.append(f"Only {sample.n_included} participant(s) included (fewer than {MIN_PARTICIPANTS}): a pilot. "
                     f"Estimates are imprecise and the tests have little power; do not report them as findings.")
    flat = norm[norm["normalized"].isna()][["participant_id", "class"]].drop_duplicates()
    for r in flat.itertuples():
        notes.append(f"{r.participant_id} gave one rating to every {r[2]} stimulus: normalization undefined, "
                     f"left out for {r[2]}.")
    for table in (thesis, rm):
        # a note on a fit that is used (on the boundary) is in its row, not a warning
        used = table["converged"].eq(True) if "converged" in table else pd.Series(False, index=table.index)
        for r in table[(table["note"].fillna("") != "") & ~used].itertuples():
            notes.append(f"{r.test}, {r[2]}: {r.note}.")
    if fit.classes.empty:
        notes.append("No multi-region condition has all its single regions rated: the additivity model cannot "
                     "be estimated.")
    return tuple(notes)


class Loaded(NamedTuple):
    """What :func:`read_additivity` read: the answers, ``participants.tsv`` (None for a
    CSV), the number withdrawn and whether the dataset says it is simulated."""

    data: A.AdditivityData
    demographics: pd.DataFrame | None
    withdrawn: int
    synthetic: bool | frozenset   # ids of the simulated participants (False: not known to be simulated, as a CSV)


@fill_doc
def read_additivity(data: DataFolder, *, ratings_csv=None) -> Loaded:
    """The additivity answers of a data folder's sessions, or of a tidy ratings CSV
    (``ratings_csv``; no demographics; not known to be simulated) checked against the
    tombstones of ``data``: ratings of a withdrawn participant are refused, as in a data
    folder.

    Parameters
    ----------
    %(data_datafolder)s
    ratings_csv : str or Path, optional
        A tidy ratings CSV (:func:`analysis.additivity.model.from_csv`) to read instead of
        the folder's sessions; its participants are checked against the folder's tombstones.
    """
    if ratings_csv is not None:
        ratings = A.from_csv(ratings_csv)
        gone = data.withdrawn & set(ratings.ratings["participant_id"].astype(str))
        if gone:
            raise WithdrawnError(f"{Path(ratings_csv).name}: participant(s) {', '.join(sorted(gone))} withdrew "
                                 f"(tombstones in {data.path / 'withdrawn.tsv'}); their ratings must not be analysed")
        return Loaded(ratings, None, len(data.withdrawn), False)
    trials = data.trials  # refuses withdrawn participants' data
    if trials.empty:
        raise ParameterError(f"no session files (sub-*/ses-*/beh/*_beh.tsv) in {data.path}")
    return Loaded(A.from_sessions(trials), data.participants, len(data.withdrawn), data.simulated)


def load(source, *, csv: bool = False, withdrawn_from=None) -> Loaded:
    """:func:`read_additivity` of a BIDS data folder, or of a tidy ratings CSV with
    ``csv=True`` checked against the tombstones of ``withdrawn_from`` (a study's data
    folder; default: the CSV's own folder).

    Parameters
    ----------
    source : str or Path
        A BIDS data folder, or a tidy ratings CSV with ``csv=True``.
    csv : bool, default False
        ``source`` is a tidy ratings CSV.
    withdrawn_from : str or Path, optional
        The study's data folder whose ``withdrawn.tsv`` a CSV is checked against; default
        the CSV's own folder.
    """
    if csv:
        return read_additivity(DataFolder(home_of(source, csv=True, withdrawn_from=withdrawn_from)), ratings_csv=source)
    return read_additivity(DataFolder.of(source))


@fill_doc
def compute_additivity(data: DataFolder, *, ratings_csv=None) -> AdditivityAnalysis:
    """The additivity analysis (:func:`analyse`) of a data folder's sessions, or of a tidy
    ratings CSV checked against its tombstones (:func:`read_additivity`).

    Parameters
    ----------
    %(data_datafolder)s
    ratings_csv : str or Path, optional
        A tidy ratings CSV to analyse instead of the folder's sessions.
    """
    loaded = read_additivity(data, ratings_csv=ratings_csv)
    return analyse(loaded.data, demographics=loaded.demographics, withdrawn=loaded.withdrawn,
                   synthetic=loaded.synthetic)


@fill_doc
def analyze(source, out, *, csv: bool = False, withdrawn_from=None, overwrite: bool = False) -> AdditivityAnalysis:
    """Analyse a BIDS data folder (or a tidy CSV with ``csv=True``, checked against the
    tombstones of ``withdrawn_from``) and write figures, CSV tables and ``report.html``
    into ``out``, registered for a later withdrawal in the data folder (for a CSV, the
    folder it is checked against: :func:`consent.outputs.home_of`):
    :func:`analysis.reporting.report_analysis` of :func:`compute_additivity`.

    Parameters
    ----------
    source : str or Path
        A BIDS data folder, or a tidy ratings CSV with ``csv=True``.
    %(out_report)s
    csv : bool, default False
        ``source`` is a tidy ratings CSV.
    withdrawn_from : str or Path, optional
        The study's data folder whose ``withdrawn.tsv`` a CSV is checked against (and whose
        registry lists the report); default the CSV's own folder.
    %(overwrite_report)s
    """
    from analysis.reporting import report_analysis

    if csv:
        home = DataFolder(home_of(source, csv=True, withdrawn_from=withdrawn_from))
        return report_analysis(home, out, compute_additivity, made_from=source, ratings_csv=source,
                               overwrite=overwrite)
    return report_analysis(source, out, compute_additivity, overwrite=overwrite)


# -- the report ----------------------------------------------------------------------------
RM_SHOWN = ("class", "F", "df1", "df2", "correction", "epsilon", "p", "p_uncorrected", "effect_size",
            "effect_size_measure", "note")
MIXED_SHOWN = ("class", "random_effects", "optimizer", "chi2", "df1", "p", "effect_size", "effect_size_measure", "icc",
               "converged", "note")
FIT_SHOWN = ("class", "capped", "n_conditions", "rho", "rho_ci_low", "rho_ci_high", "rho_p", "r_squared", "slope",
             "slope_ci_low", "slope_ci_high", "intercept", "intercept_ci_low", "intercept_ci_high")
OFFSET_SHOWN = ("class", "capped", "C", "C_ci_low", "C_ci_high", "C_se", "C_participants", "C_participants_ci_low",
                "C_participants_ci_high", "C_participants_se", "d_z", "n_participants")


def tables(result: AdditivityAnalysis) -> dict:
    """The tables written as CSV files, by file name.

    Parameters
    ----------
    result : AdditivityAnalysis
        The additivity analysis (:func:`analyse`).
    """
    val = result.validation
    return {t.name: t for t in (
        Table("validation_table", "Validation (cf. Table 5.2): percent of answers naming each class", val,
              choice_columns([c for c in val.columns if c != "sequence"], "percent of answers naming the walk",
                             percent=True)),
        Table("condition_means", "Normalized ratings per class and condition (Fig. 5.5)", result.condition_means),
        Table("anova_thesis_layout", "ANOVA in the thesis's layout (ratings treated as independent)",
              result.thesis_anova),
        Table("anova_repeated_measures", "Analyses that respect the repeated design", result.repeated_measures),
        Table("additivity_summary", "Additivity: correlation, regression and offset C per class",
              result.additivity_summary),
        Table("additivity_conditions", "Calculated and perceived ratings per condition (uncapped)",
              result.fit.conditions),
        Table("additivity_conditions_capped", "Calculated (capped at 1) and perceived ratings per condition",
              result.fit_capped.conditions),
        Table("assumption_checks", "Assumption checks", result.assumptions),
        Table("mixed_model_attempts", "Every mixed-model fit tried: each optimizer and random-effects structure "
                                      "in turn", result.mixed_attempts))}


def report_tables(result: AdditivityAnalysis, named: dict) -> list:
    """``(section heading, tables)`` as the report shows them: the wide tables split
    into readable parts.

    Parameters
    ----------
    result : AdditivityAnalysis
        The additivity analysis (:func:`analyse`).
    named : dict
        The result's tables by file name (:func:`tables`).
    """
    rm = result.repeated_measures
    is_rm = rm["test"].str.startswith("repeated")
    summary = named["additivity_summary"]
    return [
        ("Validation", [named["validation_table"]]),
        ("Significance tests", [
            named["anova_thesis_layout"],
            Table("rm", "Repeated-measures ANOVA over the limb conditions", rm[is_rm], shown=RM_SHOWN),
            Table("mixed", "Mixed model with participant random effects (likelihood-ratio test of condition)",
                  rm[~is_rm], shown=MIXED_SHOWN, notes=(MIXED_NOTE,)),
            Table("mixed_failed", "Mixed-model fits that did not converge (not used)",
                  _failed_attempts(result.mixed_attempts))]),
        ("Additivity", [
            Table("fit", "Calculated against perceived ratings: correlation and regression", summary.data,
                  shown=FIT_SHOWN),
            Table("offset", "The additivity offset C (calculated − perceived)", summary.data, shown=OFFSET_SHOWN,
                  notes=("C over conditions is the thesis's estimate; C (participants) averages each "
                         "participant's own offset, the inference that respects the repeated design.",)),
            Table("conditions", "Calculated and perceived ratings per multi-region condition",
                  _conditions_side_by_side(result))]),
        ("Assumption checks", [named["assumption_checks"]]),
    ]


MIXED_NOTE = ("Each class's models were fitted by maximum likelihood with the optimizers "
              f"{', '.join(OPTIMIZERS)} in turn, first with a random intercept and a random slope of the number of "
              "regions per participant (correlated), then with the two uncorrelated, then with the intercept alone; "
              "a fit counts when it converged and a second optimizer reached the same log-likelihood (within "
              f"{LLF_TOLERANCE}). The row names the structure and optimizers used; a model that did not converge "
              "is marked and its test is not reported.")


def _failed_attempts(attempts: pd.DataFrame) -> pd.DataFrame:
    return attempts[~attempts["converged"].astype(bool)].drop(columns=["converged", "llf"]).reset_index(drop=True)


def _conditions_side_by_side(result: AdditivityAnalysis) -> pd.DataFrame:
    capped = result.fit_capped.conditions[["class", "condition", "predicted", "difference"]].rename(
        columns={"predicted": "predicted_capped", "difference": "difference_capped"})
    return result.fit.conditions.drop(columns="capped").merge(capped, on=["class", "condition"], how="left")


@fill_doc
def figures(result: AdditivityAnalysis, folder) -> list:
    """Write every figure; ``(file name, caption)`` in report order.

    Parameters
    ----------
    result : AdditivityAnalysis
        The additivity analysis (:func:`analyse`).
    %(folder_figure)s
    """
    syn = {"synthetic": result.synthetic}
    out = [(F.figure_5_5(result.condition_means, folder, **syn),
            "Mean normalized rating (± SE) for each combination of regions with affective motion."),
           (F.figure_5_6(result.normalized, folder, **syn),
            "Mean normalized rating (± SE over participants) by number of affective regions.")]
    if not result.fit.conditions.empty:
        out += [(F.figure_5_7(result.fit, result.fit_capped, folder, **syn),
                 "Perceived and calculated (sum of single-region means) ratings of the multi-region stimuli."),
                (F.figure_5_8(result.fit, result.fit_capped, folder, **syn),
                 "Perceived against calculated ratings with least-squares lines; hollow markers and dashed "
                 "lines: calculated ratings capped at 1."),
                (F.figure_5_9(result.fit, result.fit_capped, folder, **syn),
                 "Calculated minus perceived rating per condition; dashed lines: the average offset C.")]
    if not result.validation.empty:
        out.append((F.validation_figure(result.validation, folder, **syn),
                    "Validation answers: percent naming each class for each average walk shown."))
    return out


@fill_doc
def write_report(result: AdditivityAnalysis, out, *, timing=None) -> Path:
    """Write the tables (CSV + JSON sidecar), figures and ``report.html`` into ``out``
    (with the sessions' display timing when given); returns the report's path.

    Parameters
    ----------
    result : AdditivityAnalysis
        The additivity analysis (:func:`analyse`).
    %(out_report)s
    %(timing)s
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    named = tables(result)
    for table in named.values():
        write_table(table, out, synthetic=result.synthetic)
    report = HtmlReport(result.title, synthetic=result.synthetic)
    for note in result.notes:
        report.warning(note)
    report.heading("Sample")
    report.paragraph(result.sample.describe())
    report.paragraph("Participants analysed: " + ", ".join(result.sample.included) + ".")
    report.methods(methods_paragraph(result))
    for heading, shown in report_tables(result, named):
        report.section(heading, shown)
    report.section("Figures", figures=figures(result, out))
    return report.finish(out, timing)


def methods_paragraph(result: AdditivityAnalysis) -> str:
    """The methods in words, with this analysis's numbers, to paste into a paper.

    Parameters
    ----------
    result : AdditivityAnalysis
        The additivity analysis (:func:`analyse`).
    """
    s = result.sample
    return (
        f"{'Simulated ratings' if result.synthetic is True else 'Ratings'} of {len(s.participants)} participants were "
        f"analysed; {len(s.excluded)} participant(s) who named an average walk as another class in the validation block were "
        f"excluded (Etemad 2014, section 5.3), leaving {s.n_included} ({s.age_gender()}). Each participant's "
        "ratings were normalized within each class to (R − R_min)/(R_max − R_min) (Etemad 2014, Eq. 5.1). "
        "As in the thesis, one-way ANOVAs over the limb conditions and over the number of affective regions, "
        "and a two-way class × condition ANOVA, treated ratings as independent (eta squared and partial eta "
        "squared as effect sizes). Because every participant rated every condition, we also report a "
        "repeated-measures ANOVA (partial eta squared; Mauchly's test of sphericity, with the "
        "Greenhouse-Geisser correction where sphericity was rejected or could not be tested) and a linear mixed "
        f"model with participant random effects (likelihood-ratio test of condition, marginal R²), fitted by "
        f"maximum likelihood with statsmodels' optimizers in turn ({', '.join(OPTIMIZERS)}) and simpler "
        f"random-effects structures in turn (intercept and slope of the number of regions, correlated; "
        f"uncorrelated; intercept only) until a fit converged and a second optimizer confirmed it{_mixed_used(result)}; "
        f"models that did not converge were not used. The calculated rating of a multi-region stimulus was the sum of "
        "its regions' mean single-region ratings (SE: Pythagorean sum), also capped at 1. We report Pearson's "
        "correlation of calculated and perceived ratings (95% CI by Fisher's z), the least-squares regression "
        "of perceived on calculated ratings (slope and intercept with t-based 95% CIs), and the offset C, the "
        "mean of calculated − perceived over conditions (t-based 95% CI), with the mean of each participant's "
        "own offset as the estimate that respects the repeated design (95% CI, Cohen's d_z); the model is "
        "R = min(Σ R(region), 1) − C (Etemad 2014, Eq. 5.2). Residual normality was checked with "
        "Shapiro-Wilk tests. Analyses used affectlab with statsmodels, pingouin and SciPy (versions below).")


def _mixed_used(result: AdditivityAnalysis) -> str:
    """`` (happy: STRUCTURE, optimizers ...)`` for the methods paragraph."""
    rm = result.repeated_measures
    used = rm[rm["test"].eq(S.MIXED_TEST) & rm["converged"].astype(bool)]
    return " (" + "; ".join(f"{r[2]}: {r.random_effects}, {r.optimizer}" for r in used.itertuples()) + ")" \
        if len(used) else ""
