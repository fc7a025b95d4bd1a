"""Questionnaire answers: tidy tables, summaries by item, group and component, and the
ANOVAs of the perceptual-validity studies (Etemad 2014, 9.4).

Rows of the session files with an ``item_id`` are questionnaire answers
(:mod:`studies.session.items`). A participant's group is the one a background
item set (the ``group`` column); with no group set, everyone is in ``all``. Every
summary is given per group and pooled (``all``).

The thesis's one-way ANOVAs treat every rating as independent (elements F(17, ·) in
9.4.1; cases F(2, 66) in 9.4.2). Their second degrees of freedom are the within-groups
df, N − k for N ratings of k items; the thesis prints the *total* df, N − 1, for the
relative-significance study (F(17,197) for 11 raters × 18 elements, whose within-groups
df is 198 − 18 = 180; F(3,43) for 11 raters × 4 components, within 40). Here ``df2`` is
N − k and ``df_total`` (N − 1) is given beside it for comparison with the thesis. As
raters are repeated over items, a repeated-measures ANOVA (Greenhouse-Geisser corrected
where sphericity is rejected or untestable, :mod:`analysis.repeated`) is given beside
each one-way ANOVA.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from motion_core.errors import ParameterError

from analysis.additivity.stats import oneway_anova
from analysis.repeated import rm_anova
from motion_core.infrastructure.docs import fill_doc

ALL = "all"
RATED = ("item_rating", "item_agreement")
TYPED = ("item_text", "item_free_text")
ANOVA_COLUMNS = ["test", "block", "group", "factor", "F", "df1", "df2", "df_total", "p", "p_uncorrected",
                 "correction", "epsilon", "effect_size", "effect_size_measure", "n_participants", "n", "note"]


@dataclass(frozen=True)
class QuestionnaireData:
    """Questionnaire answers, one row per answer.

    Attributes
    ----------
    answers : DataFrame
        ``participant_id``, ``group`` (the participant's, or ``all``), ``block``,
        ``item_id``, ``item_group``, ``question_type``, ``stimulus_id``, ``response``,
        ``value`` (the number of a rating or number item, else NaN), ``text_answer``.
    items : dict
        Item id -> its description from the session header (``question``, ``type``,
        ``block``, ``group``, ``scale``); empty when the files have none.
    """

    answers: pd.DataFrame
    items: dict

    def question(self, item_id: str) -> str:
        """The item's question as the session header describes it (its id when not described).

        Parameters
        ----------
        item_id : str
            The item's id.
        """
        return str(self.items.get(item_id, {}).get("question", item_id))

    def order(self, item_id: str) -> int:
        """The item's place in the study definition (items without a description last).

        Parameters
        ----------
        item_id : str
            The item's id.
        """
        return list(self.items).index(item_id) if item_id in self.items else len(self.items)

    def order_of_blocks(self, block: str) -> int:
        """The block's place: in the study definition, else first seen in the answers.

        Parameters
        ----------
        block : str
            A block named in the items' descriptions or the answers.
        """
        blocks = list(dict.fromkeys([i.get("block") for i in self.items.values()] + list(self.answers["block"])))
        return blocks.index(block)

    @property
    def groups(self) -> list:
        """The participants' groups (``all`` alone when no background item set one)."""
        return sorted(set(self.answers["group"]) - {ALL}) or [ALL]


def from_sessions(trials: pd.DataFrame, items: dict | None = None) -> QuestionnaireData:
    """The questionnaire answers among session rows (:func:`analysis.sessions.load_sessions`).

    Parameters
    ----------
    trials : pandas.DataFrame
        The session rows of a data folder (every trial); the rows with an ``item_id`` that
        are not practice are the answers. Rows of stimulus trials are left out.
    items : dict, optional
        Item id -> its description (the sessions' ``SessionInfo.items``,
        :meth:`analysis.datafolder.DataFolder.header_descriptions`); none by default,
        then questions are shown by their ids.
    """
    if "item_id" not in trials.columns:
        raise ParameterError("the session files hold no questionnaire answers (no item_id column)")
    rows = trials[trials["item_id"].notna() & ~trials["practice"].astype(str).str.lower().eq("true")].copy()
    if rows.empty:
        raise ParameterError("the session files hold no questionnaire answers")
    rows["participant_id"] = rows["participant_id"].astype(str)
    set_groups = rows.dropna(subset=["group"]).groupby("participant_id")["group"].last()
    rows["group"] = [set_groups.get(pid, ALL) for pid in rows["participant_id"]]
    rows["value"] = np.where(rows["question_type"].isin(RATED + ("item_number",)),
                             pd.to_numeric(rows["response"], errors="coerce"), np.nan)
    for column in ("item_group", "stimulus_id", "text_answer"):
        rows[column] = rows[column] if column in rows else np.nan
    cols = ["participant_id", "group", "block", "item_id", "item_group", "question_type", "stimulus_id", "response",
            "value", "text_answer"]
    return QuestionnaireData(rows[cols].reset_index(drop=True), dict(items or {}))


# -- summaries -------------------------------------------------------------------------------
def _with_pooled(df: pd.DataFrame) -> pd.DataFrame:
    """``df`` and, when there are named groups, its rows again as group ``all``."""
    if set(df["group"]) == {ALL}:
        return df
    return pd.concat([df, df.assign(group=ALL)], ignore_index=True)


def _describe(df: pd.DataFrame, keys: list, value: str) -> pd.DataFrame:
    """n, mean, sd and se of ``value`` per ``keys``, in the order the keys first appear."""
    out = df.groupby(keys, sort=False)[value].agg(n="count", mean="mean", sd="std").reset_index()
    out["se"] = out["sd"] / np.sqrt(out["n"])
    return out


@fill_doc
def item_means(data: QuestionnaireData, blocks=None) -> pd.DataFrame:
    """Mean rating (± SE) of every rating and agreement item per group and pooled
    (Etemad 2014, Figs. 9.2 and 9.6). Columns ``block``, ``item_id``, ``question``,
    ``item_group``, ``stimulus_id``, ``group``, ``n``, ``mean``, ``sd``, ``se``.

    Parameters
    ----------
    %(data_questionnaire)s
    blocks : iterable of str, optional
        Only the items of these blocks; every block by default.
    """
    rated = data.answers[data.answers["question_type"].isin(RATED)]
    if blocks is not None:
        rated = rated[rated["block"].isin(blocks)]
    out = _describe(_with_pooled(rated).astype({"item_group": object, "stimulus_id": object}).fillna(
        {"item_group": "", "stimulus_id": ""}),
                    ["block", "item_id", "item_group", "stimulus_id", "group"], "value")
    out = _in_order(data, out)
    out.insert(2, "question", out["item_id"].map(data.question))
    return out.replace({"item_group": {"": np.nan}, "stimulus_id": {"": np.nan, "n/a": np.nan}})


@fill_doc
def component_scores(data: QuestionnaireData, block: str) -> pd.DataFrame:
    """Each participant's mean rating of the items of each ``item_group`` in ``block``
    (the thesis averaged the elements of each component, 9.4.1): ``participant_id``,
    ``group``, ``item_group``, ``score``.

    Parameters
    ----------
    %(data_questionnaire)s
    %(block_questionnaire)s
    """
    d = data.answers[(data.answers["block"] == block) & data.answers["question_type"].isin(RATED)]
    d = d.dropna(subset=["item_group"])
    return d.groupby(["participant_id", "group", "item_group"], sort=False, as_index=False)["value"].mean().rename(
        columns={"value": "score"})


@fill_doc
def component_means(scores: pd.DataFrame, block: str) -> pd.DataFrame:
    """Mean component score (± SE over participants) per group and pooled (Fig. 9.3).

    Parameters
    ----------
    %(scores_component)s
    %(block_questionnaire)s
        Written into the table's ``block`` column.
    """
    out = _describe(_with_pooled(scores), ["item_group", "group"], "score")
    out.insert(0, "block", block)
    return out


@fill_doc
def rating_blocks(data: QuestionnaireData) -> list:
    """Blocks with two or more rating items: their items are compared by ANOVA.

    Parameters
    ----------
    %(data_questionnaire)s
    """
    rated = data.answers[data.answers["question_type"] == "item_rating"]
    counts = rated.groupby("block", sort=False)["item_id"].nunique()
    return [b for b, n in counts.items() if n >= 2]


@fill_doc
def media_blocks(data: QuestionnaireData) -> list:
    """Rating blocks whose items show media: case studies (Fig. 9.6).

    Parameters
    ----------
    %(data_questionnaire)s
    """
    rated = data.answers[data.answers["question_type"] == "item_rating"]
    shown = rated[rated["stimulus_id"].notna() & (rated["stimulus_id"] != "n/a")]
    return [b for b in rating_blocks(data) if b in set(shown["block"])]


# -- tests -----------------------------------------------------------------------------------------
def compare(df: pd.DataFrame, factor: str, value: str, *, block: str, label: str) -> pd.DataFrame:
    """The one-way ANOVA over ``factor`` with ratings treated as independent (the thesis's
    layout; ``df2`` = N − k, ``df_total`` = N − 1 as the thesis printed it) and the
    repeated-measures ANOVA (raters repeated over the levels), per group and pooled.

    Parameters
    ----------
    df : pandas.DataFrame
        One row per rating: ``participant_id``, ``group``, the ``factor`` column and the
        ``value`` column.
    factor : str
        The column whose levels are compared (``"item_id"`` or ``"item_group"``).
    value : str
        The column of the ratings (``"value"`` or ``"score"``).
    block : str
        The block's name, for the table's ``block`` column.
    label : str
        The factor in words, for the ``factor`` column (``"item"``, ``"component"``).
    """
    rows = []
    for group, d in _with_pooled(df).groupby("group", sort=False):
        base = {"block": block, "group": group, "factor": label, "n": int(d[value].notna().sum())}
        one = oneway_anova(d.dropna(subset=[value]), value, factor)
        rows.append({"test": "one-way ANOVA, ratings independent (the thesis's layout)", **base, **one,
                     "df_total": base["n"] - 1, "n_participants": d["participant_id"].nunique()})
        rows.append({"test": "repeated-measures ANOVA (raters repeated)", **base, **_repeated(d, factor, value)})
    return pd.DataFrame(rows, columns=ANOVA_COLUMNS)


def _repeated(d: pd.DataFrame, factor: str, value: str) -> dict:
    levels = d[factor].nunique()
    complete = d.dropna(subset=[value]).groupby("participant_id").filter(lambda g: g[factor].nunique() == levels)
    n = complete["participant_id"].nunique()
    row = {"n_participants": n, "effect_size_measure": "partial eta squared", "note": ""}
    if n < 2 or levels < 2:
        return {**row, "note": f"not estimable: {n} participant(s) rated all {levels} levels (needs 2 or more)"}
    cells = complete.groupby(["participant_id", factor], as_index=False)[value].mean()
    r = rm_anova(cells, value, factor, "participant_id").iloc[0].to_dict()
    return {**row, **{k: v for k, v in r.items() if k in ANOVA_COLUMNS}}


@fill_doc
def item_anovas(data: QuestionnaireData, block: str) -> pd.DataFrame:
    """ANOVAs over the rating items of ``block`` (elements, 9.4.1; cases, 9.4.2).

    Parameters
    ----------
    %(data_questionnaire)s
    %(block_questionnaire)s
    """
    d = data.answers[(data.answers["block"] == block) & (data.answers["question_type"] == "item_rating")]
    return compare(d, "item_id", "value", block=block, label="item")


@fill_doc
def component_anovas(scores: pd.DataFrame, block: str) -> pd.DataFrame:
    """ANOVAs over the components (item groups) of ``block`` on the participants'
    component scores (9.4.1, Fig. 9.3).

    Parameters
    ----------
    %(scores_component)s
    %(block_questionnaire)s
    """
    return compare(scores, "item_group", "score", block=block, label="component")


# -- other answers ------------------------------------------------------------------------------
@fill_doc
def choice_counts(data: QuestionnaireData) -> pd.DataFrame:
    """How often each answer of each choice and yes/no item was given, per group and
    pooled: ``block``, ``item_id``, ``question``, ``group``, ``answer``, ``n``, ``percent``.

    Parameters
    ----------
    %(data_questionnaire)s
    """
    d = data.answers[data.answers["question_type"].isin(("item_choice", "item_yes_no"))]
    if d.empty:
        return pd.DataFrame(columns=["block", "item_id", "question", "group", "answer", "n", "percent"])
    out = _with_pooled(d).groupby(["block", "item_id", "group", "response"], sort=False).size().reset_index(name="n")
    out["percent"] = 100 * out["n"] / out.groupby(["item_id", "group"])["n"].transform("sum")
    out.insert(2, "question", out["item_id"].map(data.question))
    return _in_order(data, out).rename(columns={"response": "answer"})


def _in_order(data: QuestionnaireData, table: pd.DataFrame) -> pd.DataFrame:
    """Rows by block and item as defined, each item's groups together (``all`` last)."""
    keys = (table["group"].eq(ALL), table["item_id"].map(data.order), table["block"].map(data.order_of_blocks))
    return table.iloc[np.lexsort(keys)].reset_index(drop=True)


@fill_doc
def number_summary(data: QuestionnaireData) -> pd.DataFrame:
    """Typed numbers per item and group: ``n``, ``mean``, ``sd``, ``se``, ``min``, ``max``.

    Parameters
    ----------
    %(data_questionnaire)s
    """
    d = data.answers[data.answers["question_type"] == "item_number"]
    if d.empty:
        return pd.DataFrame(columns=["block", "item_id", "question", "group", "n", "mean", "sd", "se", "min", "max"])
    out = _describe(_with_pooled(d), ["block", "item_id", "group"], "value")
    spread = _with_pooled(d).groupby(["block", "item_id", "group"], sort=False)["value"].agg(["min", "max"])
    out = _in_order(data, out.merge(spread.reset_index(), on=["block", "item_id", "group"]))
    out.insert(2, "question", out["item_id"].map(data.question))
    return out


@fill_doc
def typed_answers(data: QuestionnaireData) -> pd.DataFrame:
    """Every non-empty typed answer (text and free-text items): ``block``, ``item_id``,
    ``participant_id``, ``group``, ``text_answer``. Reports show it only when asked.

    Parameters
    ----------
    %(data_questionnaire)s
    """
    d = data.answers[data.answers["question_type"].isin(TYPED)]
    d = d[d["text_answer"].notna() & (d["text_answer"].astype(str).str.strip() != "")]
    return d[["block", "item_id", "participant_id", "group", "text_answer"]].reset_index(drop=True)
