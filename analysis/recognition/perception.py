"""Analysis of the perception study of translated walks (Etemad 2014, 8.6, Table 8.2).

Each block offers a style, its opposite and neutral. Long session rows in
(:func:`analysis.sessions.load_sessions`, which leaves out practice trials), tidy tables
out:

* :func:`answer_kinds` - each answer as ``theme`` (the style shown), ``neutral`` or
  ``opposite`` (neither), with the opposite's name read from the block;
* :func:`perception_rates` - per style and condition (translated, original), the percent
  of answers naming the style, neutral and the opposite (Table 8.2), the style's rate
  tested against chance (1 in 3) twice: an exact binomial test on the pooled answers,
  as the thesis pooled them, with its Clopper-Pearson 95% CI; and a one-sample t-test of
  the participants' own rates (each participant answers several trials, so the answers
  are not independent; Holm-corrected over styles), with its 95% CI (t, cut to 0-100%)
  and Cohen's d;
* :func:`block_confusion` - per block the proportion of answers naming each choice for
  each class and condition shown (rows sum to 1), the layout of Table 8.2.
"""
from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

from analysis.confusion import confusion_table
from motion_core.errors import ParameterError
from motion_core.infrastructure.docs import fill_doc

CONDITIONS = ("translated", "original")
RATE_COLUMNS = ["theme", "opposite", "condition", "n_participants", "n", "recognised", "recognised_ci_low",
                "recognised_ci_high", "neutral_named", "opposite_named", "chance", "p_binomial", "participants_mean",
                "participants_mean_ci_low", "participants_mean_ci_high", "t", "df", "p", "p_holm", "effect_size",
                "effect_size_measure"]


def block_choices(block_rows: pd.DataFrame) -> list:
    """The choices of one block as far as its answers show them, in key order (an
    answer's ``response_key`` is its choice's number), then any class shown that was
    never named; neutral last.

    Parameters
    ----------
    block_rows : pandas.DataFrame
        The choice trials of one block: ``response``, ``response_key``, ``class``.
    """
    keyed = pd.to_numeric(block_rows["response_key"], errors="coerce")
    position = block_rows.assign(key=keyed).groupby("response")["key"].min().sort_values()
    named = [str(c) for c in position.index]
    labels = named + [c for c in dict.fromkeys(block_rows["class"].astype(str)) if c not in named]
    return [c for c in labels if c != "neutral"] + ["neutral"]


def _block_opposites(block_rows: pd.DataFrame) -> dict:
    """Style -> the other style offered in its block (None when the data never show it)."""
    choices = block_choices(block_rows)
    out = {}
    for theme in (c for c in choices if c in set(block_rows["class"]) and c != "neutral"):
        others = [c for c in choices if c not in (theme, "neutral")]
        out[theme] = " / ".join(others) if others else None
    return out


def answer_kinds(trials: pd.DataFrame) -> pd.DataFrame:
    """The choice trials with ``answer`` (for a style's walk ``theme``, ``neutral`` or
    ``opposite``; for a neutral walk ``neutral`` or ``style``) and ``opposite`` (the
    name of the style's opposite, None where the data do not show it).

    Parameters
    ----------
    trials : pandas.DataFrame
        The session rows (:func:`analysis.sessions.load_sessions`); only the ``choice``
        trials are used.

    Raises
    ------
    ParameterError
        If there are no choice trials.
    """
    d = trials[trials["question_type"] == "choice"].sort_values("trial_index", kind="stable").copy()
    if d.empty:
        raise ParameterError("no choice trials to analyse")
    d["response"] = d["response"].astype(str)
    d["participant_id"] = d["participant_id"].astype(str)
    opposite = {}
    for block, rows in d.groupby("block", sort=False):
        opposite.update({(block, t): o for t, o in _block_opposites(rows).items()})
    d["opposite"] = [opposite.get((b, c)) for b, c in zip(d["block"], d["class"])]
    named_neutral = d["response"] == "neutral"
    d["answer"] = np.where(d["class"] == "neutral", np.where(named_neutral, "neutral", "style"),
                           np.where(d["response"] == d["class"], "theme",
                                    np.where(named_neutral, "neutral", "opposite")))
    return d.reset_index(drop=True)


def _participant_test(per_person: pd.Series, chance: float) -> dict:
    """One-sample t-test of participants' rates (percent) against chance."""
    n = len(per_person)
    row = {"participants_mean": per_person.mean(), "effect_size_measure": "Cohen's d"}
    if n > 1 and per_person.std(ddof=1) > 0:
        res = stats.ttest_1samp(per_person, chance)
        ci = res.confidence_interval()
        row.update(participants_mean_ci_low=max(ci.low, 0.0), participants_mean_ci_high=min(ci.high, 100.0),
                   t=res.statistic, df=n - 1,
                   p=res.pvalue, effect_size=(per_person.mean() - chance) / per_person.std(ddof=1))
    return row


@fill_doc
def perception_rates(kinds: pd.DataFrame, *, n_choices: int = 3) -> pd.DataFrame:
    """Table 8.2 as a tidy table, one row per style and condition (see the module
    docstring). ``kinds`` is :func:`answer_kinds`. Percentages; ``chance`` is
    ``100 / n_choices``. Columns: :data:`RATE_COLUMNS`.

    Parameters
    ----------
    %(kinds_perception)s
    n_choices : int, default 3
        Answers offered per trial (style, neutral, opposite): chance is one of them.
    """
    chance = 100.0 / n_choices
    rows = []
    styled = kinds[(kinds["class"] != "neutral") & kinds["condition"].isin(CONDITIONS)]
    order = [(b, c) for b, rows in kinds.groupby("block", sort=False) for c in block_choices(rows)]
    groups = styled.groupby(["condition", "block", "class"], sort=False)
    keys = sorted(groups.groups, key=lambda k: (CONDITIONS.index(k[0]), order.index(k[1:])))
    for condition, _, theme in keys:
        g = groups.get_group((condition, _, theme))
        k, n = int((g["answer"] == "theme").sum()), len(g)
        test = stats.binomtest(k, n, chance / 100)
        ci = test.proportion_ci(method="exact")
        per_person = 100 * (g["answer"] == "theme").groupby(g["participant_id"]).mean()
        rows.append({"theme": theme, "opposite": g["opposite"].iloc[0], "condition": condition,
                     "n_participants": g["participant_id"].nunique(), "n": n, "recognised": 100 * k / n,
                     "recognised_ci_low": 100 * ci.low, "recognised_ci_high": 100 * ci.high,
                     "neutral_named": 100 * (g["answer"] == "neutral").mean(),
                     "opposite_named": 100 * (g["answer"] == "opposite").mean(), "chance": chance,
                     "p_binomial": test.pvalue, **_participant_test(per_person, chance)})
    table = pd.DataFrame(rows, columns=RATE_COLUMNS)
    for condition, idx in table.groupby("condition").groups.items():
        table.loc[idx, "p_holm"] = _holm(table.loc[idx, "p"])
    return table


def _holm(p: pd.Series) -> np.ndarray:
    """Holm-adjusted p-values; NaN stays NaN (not counted among the tests)."""
    from statsmodels.stats.multitest import multipletests

    out = np.full(len(p), np.nan)
    ok = p.notna().to_numpy()
    if ok.any():
        out[ok] = multipletests(p[ok].to_numpy(float), method="holm")[1]
    return out


@fill_doc
def block_confusion(kinds: pd.DataFrame, block: str, choices=None) -> pd.DataFrame:
    """Per class and condition shown in ``block``, the proportion of answers naming each
    choice (rows sum to 1) and ``n``; columns ``class``, ``condition``, the choices (in
    ``choices`` order, default :func:`block_choices`), ``n``.

    Parameters
    ----------
    %(kinds_perception)s
    block : str
        The block (its name in the ``block`` column).
    choices : sequence of str, optional
        The choices' order; :func:`block_choices` by default.

    Raises
    ------
    ParameterError
        If the block has no choice trials.
    """
    d = kinds[kinds["block"] == block]
    if d.empty:
        raise ParameterError(f"no choice trials in block {block!r}")
    choices = list(choices or block_choices(d))
    shown = [c for c in choices if c in set(d["class"])]
    table = confusion_table([d["class"], d["condition"]], d["response"], columns=choices).reset_index()
    conditions = [*CONDITIONS, "neutral"]
    key = [(shown.index(c), conditions.index(k) if k in conditions else 9) for c, k in
           zip(table["class"], table["condition"])]
    return table.iloc[sorted(range(len(table)), key=key.__getitem__)].reset_index(drop=True)
