"""The questionnaire analysis as one result object, and its report.

For every block with two or more rating items: the mean (± SE) of each item per group
and pooled, the one-way ANOVA over the items in the thesis's layout with the correct
degrees of freedom, and the repeated-measures ANOVA (Etemad 2014, 9.4.1 Fig. 9.2; 9.4.2
Fig. 9.6); where the items carry groups (the paradigm's components), the participants'
component scores and their ANOVAs (Fig. 9.3). Rating blocks whose items show media are
drawn together, one bar group per block (body and face, Fig. 9.6). Choices are counted,
numbers summarised; typed answers are counted, and shown only with ``free_text``.
:func:`analyse_questionnaire` returns a :class:`QuestionnaireAnalysis`;
:func:`write_questionnaire_report` writes its tables, figures and ``report.html``;
:func:`compute_questionnaire` computes it from a :class:`~analysis.datafolder.DataFolder`,
and :func:`analysis.reporting.report_analysis` of it writes its report folder, registered
for a later withdrawal and with the sessions' display timing.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import ClassVar, NamedTuple

import pandas as pd

from motion_core.errors import ParameterError

from analysis.questionnaire import answers as Q
from analysis.questionnaire import figures as F
from analysis.datafolder import DataFolder
from analysis.sample import Sample, simulated_tag
from analysis.results import AnalysisResult
from analysis.report_sections import Section, write_sections
from analysis.tables import Column, Table
from motion_core.infrastructure.docs import fill_doc

DF_NOTE = ("df2 is the within-groups df, N − k for N ratings of k levels; df (total) is N − 1, which Etemad "
           "(2014, 9.4.1) printed as the second df (F(17,197) for 11 raters × 18 elements, whose within-groups df "
           "is 180; F(3,43) for 11 raters × 4 components, within 40). The repeated-measures rows respect that each "
           "rater rated every level.")
ONEWAY_SHOWN = ("group", "F", "df1", "df2", "df_total", "p", "effect_size", "effect_size_measure", "n", "note")
RM_SHOWN = ("group", "F", "df1", "df2", "correction", "epsilon", "p", "p_uncorrected", "effect_size",
            "effect_size_measure", "n_participants", "note")

#: the columns these tables add to :data:`analysis.tables.COLUMNS`
EXTRA = {
    "block": Column("Block", "the questionnaire block", kind="text"),
    "item_id": Column("Item", "the item's id in the study definition", kind="text"),
    "question": Column("Question", "the item's question as shown", kind="text"),
    "item_group": Column("Component", "the item's group (e.g. the paradigm's component)", kind="text"),
    "stimulus_id": Column("Stimulus", "the media file the item showed", kind="text"),
    "group": Column("Participants", "the participants' group (set by a background item), or all", kind="text"),
    "factor": Column("Compared", "what the ANOVA compares: items or components", kind="text"),
    "df_total": Column("df (total)", "N − 1: the total degrees of freedom, as Etemad 2014 (9.4.1) printed the "
                                     "second df", kind="int"),
    "answer": Column("Answer", "the answer given", kind="text"),
    "percent": Column("%", "percent of the group's answers to the item", "%", "percent"),
    "score": Column("Score", "a participant's mean rating of a component's items"),
    "min": Column("Min", "smallest value"),
    "max": Column("Max", "largest value"),
    "text_answer": Column("Typed answer", "the typed text, as given", kind="text"),
}


@fill_doc
def group_sizes(data: Q.QuestionnaireData) -> str:
    """``11 experienced, 11 naive`` (set by a background item), or that there are none.

    Parameters
    ----------
    %(data_questionnaire)s
    """
    groups = data.answers.drop_duplicates("participant_id")["group"].value_counts().sort_index()
    if set(groups.index) == {Q.ALL}:
        return "none set (no background item sets a group)"
    return ", ".join(f"{n} {g}" for g, n in groups.items())


def _table(name, title, data, **kw) -> Table:
    return Table(name, title, data, extra=EXTRA, **kw)


@dataclass(frozen=True)
class QuestionnaireAnalysis(AnalysisResult):
    """Everything the questionnaire analysis found.

    Attributes
    ----------
    sample : Sample
    data : QuestionnaireData
    item_means : DataFrame
        :func:`analysis.questionnaire.answers.item_means` of every rated item.
    anovas : DataFrame
        Item ANOVAs of every rating block, then component ANOVAs
        (:func:`analysis.questionnaire.answers.compare`).
    components : dict
        Block -> :func:`analysis.questionnaire.answers.component_means` (blocks with groups).
    choices, numbers, typed : DataFrame
        :func:`~analysis.questionnaire.answers.choice_counts`, :func:`~analysis.questionnaire.answers.number_summary`,
        :func:`~analysis.questionnaire.answers.typed_answers`.
    free_text : bool
        Typed answers are shown in the report.
    synthetic : bool or str
        :attr:`analysis.sample.Sample.synthetic` (True: all simulated; a text: which are).
    notes : tuple of str
    """

    sample: Sample
    data: Q.QuestionnaireData
    item_means: pd.DataFrame
    anovas: pd.DataFrame
    components: dict
    choices: pd.DataFrame
    numbers: pd.DataFrame
    typed: pd.DataFrame
    free_text: bool = False
    synthetic: bool | str = False
    notes: tuple = field(default=())

    title: ClassVar[str] = "Questionnaire analysis"
    report_name: ClassVar[str] = "questionnaire report"

    def tables(self) -> dict:
        """The tables the report writes as CSV files, by file name (figures are drawn only
        by :meth:`write_report`)."""
        return {t.name: t for t in tables(self)}

    @fill_doc
    def write_report(self, out, *, timing=None) -> Path:
        """The report: :func:`write_questionnaire_report`.

        Parameters
        ----------
        %(out_report)s
        %(timing)s
        """
        return write_questionnaire_report(self, out, timing=timing)

    @property
    def rating_blocks(self) -> list:
        return list(dict.fromkeys(self.anovas["block"])) if not self.anovas.empty else []

    def summary(self) -> str:
        """The main results as text."""
        lines = [f"Questionnaire analysis{simulated_tag(self.synthetic)}: "
                 f"{self.sample.n_included} participants ({group_sizes(self.data)})"]
        for r in self.anovas.itertuples():
            if r.note:
                continue
            df_total = f", total df {int(r.df_total)}" if pd.notna(r.df_total) else ""
            corrected = isinstance(r.correction, str) and r.correction not in ("", "none")
            correction = (f" ({r.correction}, ε = {r.epsilon:.2f}; uncorrected p = {r.p_uncorrected:.3g})"
                          if corrected else "")
            lines.append(f"  {r.block} {r.factor}s, {r.group}, {r.test}: F({r.df1:g}, {r.df2:g}) = {r.F:.2f}, "
                         f"p = {r.p:.3g}{correction}{df_total}")
        return "\n".join(lines + [f"  note: {n}" for n in self.notes])


@fill_doc
def analyse_questionnaire(data: Q.QuestionnaireData, *, demographics: pd.DataFrame | None = None,
                          withdrawn: int = 0, synthetic: bool | set = False, free_text: bool = False) -> QuestionnaireAnalysis:
    """Run every analysis of the questionnaire answers in ``data``.

    Parameters
    ----------
    %(data_questionnaire)s
    %(demographics)s
    %(withdrawn_count)s
    %(synthetic_ids)s
    %(free_text_report)s
    """
    answers = data.answers
    sample = Sample.of(sorted(answers["participant_id"].unique()), withdrawn=withdrawn, demographics=demographics,
                       synthetic=synthetic)
    anovas, components = [], {}
    for block in Q.rating_blocks(data):
        anovas.append(Q.item_anovas(data, block))
        scores = Q.component_scores(data, block)
        if scores["item_group"].nunique() >= 2:
            components[block] = Q.component_means(scores, block)
            anovas.append(Q.component_anovas(scores, block))
    anovas = pd.concat(anovas, ignore_index=True) if anovas else pd.DataFrame(columns=Q.ANOVA_COLUMNS)
    anovas["note"] = anovas["note"].fillna("")
    notes = sample.pilot_notes()
    notes += [f"{r.test}, {r.block} ({r.factor}s, {r.group}): {r.note}." for r in anovas[anovas["note"] != ""]
              .itertuples()]
    return QuestionnaireAnalysis(sample, data, Q.item_means(data), anovas, components, Q.choice_counts(data),
                                 Q.number_summary(data), Q.typed_answers(data), free_text, sample.synthetic,
                                 tuple(notes))


class Loaded(NamedTuple):
    """What :func:`load_answers` read."""

    answers: Q.QuestionnaireData
    demographics: pd.DataFrame
    withdrawn: int
    synthetic: bool | frozenset   # ids of the simulated participants


def load_answers(source) -> Loaded:
    """The questionnaire answers of a data folder (a :class:`~analysis.datafolder.DataFolder`
    or its path; typed text kept as typed).

    Parameters
    ----------
    source : DataFolder or str or Path
        The study's data folder, or its path.
    """
    data = DataFolder.of(source)
    if data.trials.empty:
        raise ParameterError(f"{data}: no session files (sub-*/ses-*/beh/*_beh.tsv)")
    return Loaded(Q.from_sessions(data.trials, data.header_descriptions("items")), data.participants,
                  len(data.withdrawn), data.simulated)


def post_session_answers(source):
    """The questionnaire answers in another study's sessions (e.g. an additivity study's
    post-session block), or None when they hold none; ``source`` is a
    :class:`~analysis.datafolder.DataFolder` or its path.

    Parameters
    ----------
    source : DataFolder or str or Path
        The study's data folder, or its path.
    """
    data = DataFolder.of(source)
    trials = data.trials
    if "item_id" not in trials.columns or trials["item_id"].isna().all():
        return None
    return Q.from_sessions(trials, data.header_descriptions("items"))


@fill_doc
def compute_questionnaire(data: DataFolder, *, free_text: bool = False) -> QuestionnaireAnalysis:
    """The questionnaire analysis (:func:`analyse_questionnaire`) of a data folder's
    sessions (typed answers shown with ``free_text``).

    Parameters
    ----------
    %(data_datafolder)s
    %(free_text_report)s
    """
    loaded = load_answers(data)
    return analyse_questionnaire(loaded.answers, demographics=loaded.demographics, withdrawn=loaded.withdrawn,
                                 synthetic=loaded.synthetic, free_text=free_text)


# -- the report ----------------------------------------------------------------------------------
def _scale(result, block):
    items = [i for i in result.data.items.values() if i.get("block") == block and i.get("scale")]
    return items[0]["scale"] if items else None


def _wide_means(means: pd.DataFrame, title: str, keys=("item_id", "question", "item_group")) -> Table:
    """Means as the report shows them: one row per item (or component), a mean and an
    SE column per group (the CSV keeps one row per item and group)."""
    keys = [k for k in keys if means[k].notna().any()]
    groups = list(dict.fromkeys(means["group"]))
    wide = means.pivot_table(index=keys, columns="group", values=["mean", "se"], sort=False)
    wide = wide.reindex(columns=[(v, g) for g in groups for v in ("mean", "se")])
    wide.columns = [f"{v}_{g}" for v, g in wide.columns]
    extra = {f"{v}_{g}": Column(f"{'Mean' if v == 'mean' else 'SE'} ({g})",
                                f"{'mean' if v == 'mean' else 'standard error of the mean'}, {g} participants")
             for g in groups for v in ("mean", "se")}
    order = means.drop_duplicates(keys[0])[keys[0]].tolist()
    wide = wide.reset_index().set_index(keys[0]).loc[order].reset_index()
    return Table("means", title, wide, extra={**EXTRA, **extra})


def _block_section(result: QuestionnaireAnalysis, block: str) -> Section:
    """The section of one rating block."""
    scale = _scale(result, block)
    means = result.item_means[result.item_means["block"] == block]
    a = result.anovas[result.anovas["block"] == block]
    items, comps = a[a["factor"] == "item"], a[a["factor"] == "component"]
    oneway = items["test"].str.startswith("one-way")
    written = [_table(f"item_means_{block}", f"Mean rating per item and group: {block}", means.drop(columns="sd")),
               _table(f"anova_{block}", f"ANOVAs over the items and components of {block}", a, notes=(DF_NOTE,))]
    shown = [_wide_means(means, f"Mean rating (± SE) per item: {block}"),
             _table("oneway", f"One-way ANOVA over the items of {block}, ratings independent (the thesis's layout)",
                    items[oneway], shown=ONEWAY_SHOWN, notes=(DF_NOTE,)),
             _table("rm", f"Repeated-measures ANOVA over the items of {block}", items[~oneway], shown=RM_SHOWN)]
    figures = [] if block in Q.media_blocks(result.data) else [  # cases: side by side (Fig. 9.6)
        (partial(F.items_figure, name=f"items_{block}", scale=scale,
                 title=f"Mean rating (± SE) of each item of '{block}' by group (cf. Etemad 2014, Fig. 9.2)"),
         means, f"Mean rating (± SE over participants) of each item of {block}, per group.")]
    if block in result.components:
        cm = result.components[block]
        c_one = comps["test"].str.startswith("one-way")
        written.append(_table(f"component_means_{block}", f"Mean component score per group: {block}", cm))
        shown += [_wide_means(cm, f"Mean component score (± SE over participants): {block}", ("item_group",)),
                  _table("c_oneway", f"One-way ANOVA over the components of {block} (the thesis's layout)",
                         comps[c_one], shown=ONEWAY_SHOWN, notes=(DF_NOTE,)),
                  _table("c_rm", f"Repeated-measures ANOVA over the components of {block}", comps[~c_one],
                         shown=RM_SHOWN)]
        figures.append((partial(F.groups_figure, name=f"components_{block}", scale=scale,
                                title=f"Mean component score (± SE) of '{block}' by group (cf. Etemad 2014, "
                                      f"Fig. 9.3)"),
                        cm, "Each participant's mean rating of a component's items, averaged (± SE) per group."))
    return Section(f"Ratings: {block}", written, shown, figures)


def _other_sections(result: QuestionnaireAnalysis) -> list:
    """The sections after the rating blocks'."""
    sections = []
    media = Q.media_blocks(result.data)
    if media:
        cases = result.item_means[result.item_means["block"].isin(media) & (result.item_means["group"] == Q.ALL)]
        draw = partial(F.cases_figure, name="figure_9_6", scale=_scale(result, media[0]),
                       title="Mean validity rating (± SE) of each case (cf. Etemad 2014, Fig. 9.6)")
        sections.append(Section("Case study: the cases side by side", [], [],
                                [(draw, cases, "Mean rating (± SE over participants) of each case, one bar group "
                                               "per block.")]))
    rest = result.item_means[~result.item_means["block"].isin(result.rating_blocks)]
    if not rest.empty:
        t = _table("other_ratings", "Other rated items (single ratings and agreement)", rest.drop(columns="sd"))
        sections.append(Section("Other ratings", [t], [t]))
    for name, title, table in (("choices", "Answers to choice and yes/no items", result.choices),
                               ("numbers", "Typed numbers", result.numbers)):
        if not table.empty:
            t = _table(name, title, table)
            sections.append(Section(title, [t], [t]))
    counts = result.typed.groupby(["block", "item_id"]).size().reset_index(name="n")
    if result.free_text and not result.typed.empty:
        t = _table("typed_answers", "Typed answers (shown because the analysis was asked to)", result.typed)
        sections.append(Section("Typed answers", [t], [t]))
    elif not counts.empty:
        t = _table("typed_counts", "Typed answers given (their text is left out; analyse with --free-text to "
                                   "show it)", counts)
        sections.append(Section("Typed answers", [t], [t]))
    return sections


def sections(result: QuestionnaireAnalysis) -> list:
    """The report's sections (:class:`analysis.report_sections.Section`): each rating
    block's, then the cases side by side, other ratings, choices, numbers, typed answers.

    Parameters
    ----------
    result : QuestionnaireAnalysis
        The questionnaire analysis (:func:`analyse_questionnaire`).
    """
    return [_block_section(result, b) for b in result.rating_blocks] + _other_sections(result)


def tables(result: QuestionnaireAnalysis) -> list:
    """The tables written as CSV files, in report order.

    Parameters
    ----------
    result : QuestionnaireAnalysis
        The questionnaire analysis (:func:`analyse_questionnaire`).
    """
    return [t for s in sections(result) for t in s.written]


@fill_doc
def write_questionnaire_report(result: QuestionnaireAnalysis, out, *, timing=None) -> Path:
    """Write the tables (CSV + JSON sidecar), figures and ``report.html`` (with the
    sessions' display timing when given); returns the report's path.

    Parameters
    ----------
    result : QuestionnaireAnalysis
        The questionnaire analysis (:func:`analyse_questionnaire`).
    %(out_report)s
    %(timing)s
    """
    return write_sections(result, out, sections(result), methods_paragraph(result),
                          f"Groups: {group_sizes(result.data)}.", timing=timing)


def methods_paragraph(result: QuestionnaireAnalysis) -> str:
    """The methods in words, to paste into a paper.

    Parameters
    ----------
    result : QuestionnaireAnalysis
        The questionnaire analysis (:func:`analyse_questionnaire`).
    """
    s = result.sample
    parts = [f"{'Simulated answers' if result.synthetic is True else 'Answers'} of {s.n_included} participants "
             f"({s.age_gender()}) were analysed; a background question set each participant's group where the "
             f"study had one."]
    if result.rating_blocks:
        parts.append("For each block of rating items we report the mean rating and its standard error per item, "
                     "per group and pooled (cf. Etemad 2014, Figs. 9.2 and 9.6). Items were compared by one-way "
                     "ANOVA treating every rating as independent, as the thesis did (eta squared), with the "
                     "within-groups degrees of freedom N − k (the thesis printed the total N − 1 for 9.4.1), and by "
                     "a repeated-measures ANOVA since each participant rated every item (partial eta squared; "
                     "Mauchly's test, with the Greenhouse-Geisser correction where sphericity was rejected or "
                     "could not be tested).")
    if result.components:
        parts.append("Each participant's ratings of a component's elements were averaged into a component score "
                     "(cf. Etemad 2014, Fig. 9.3), and the components compared in the same two ways.")
    parts.append("Choices are given as counts and percentages; typed answers are counted"
                 + (" and listed." if result.free_text else " but not shown."))
    parts.append("Analyses used affectlab with pingouin, statsmodels and SciPy (versions below).")
    return " ".join(parts)
