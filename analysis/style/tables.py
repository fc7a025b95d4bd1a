"""Analysis of the style studies (Etemad 2014, Tables 6.4-6.5 and 7.5, Figs. 7.12 and 7.14).

Long-format tables in, tidy tables out:

* :func:`confusion` - recognition rates, true class by chosen class (rows sum to 1);
* :func:`synthesis_ratings` - the ratings block with ``k`` and ``w`` parsed;
* :func:`weight_feature_anova` - per theme, the two-way ANOVA weight x number of
  features with interaction, as the thesis ran it (between-subjects cells, Table 7.5:
  statsmodels OLS, partial eta squared), and the repeated-measures version that the
  within-subject design calls for (:func:`analysis.repeated.rm_anova`);
* :func:`inversion_summary` - the -7..+7 inversion ratings per theme with a one-sample
  t-test against 0, its 95% CI and Cohen's d (Fig. 7.14);
* :func:`cell_means` - Fig. 7.12;
* :func:`style_assumption_checks` - normality of residuals and sphericity.
"""
from __future__ import annotations

import re

import numpy as np
import pandas as pd
from scipy import stats

from analysis.confusion import confusion_table
from motion_core.errors import ParameterError

from analysis.repeated import rm_anova
from motion_core.infrastructure.docs import fill_doc

_CONDITION = re.compile(r"^k(\d+)_w(-?[0-9.]+)$")
ANOVA_COLUMNS = ["theme", "design", "effect", "F", "df1", "df2", "p", "p_uncorrected", "correction", "epsilon",
                 "effect_size", "effect_size_measure", "sphericity_W", "sphericity_p", "sphericity", "note"]
EFFECTS = {"C(w)": "weight", "C(k)": "features", "C(w):C(k)": "interaction", "w": "weight", "k": "features",
           "w * k": "interaction"}
MIN_WITHIN = 3  # participants with every cell needed for the repeated-measures ANOVA


@fill_doc
def confusion(df: pd.DataFrame, *, block: str | None = None, condition: str | None = None,
              truth: str = "class", chosen: str = "response") -> pd.DataFrame:
    """Recognition rates: ``class`` (shown), one column per chosen class (proportion of
    the answers; rows sum to 1) and ``n`` (answers).

    Parameters
    ----------
    %(df_sessions)s
    block : str, optional
        Only the answers of this block; all by default.
    condition : str, optional
        Only the answers to this condition (``"translated"``); all by default.
    truth : str, default "class"
        The column of the class shown.
    chosen : str, default "response"
        The column of the class named.

    Raises
    ------
    ParameterError
        If no answer is left.
    """
    d = df if block is None else df[df["block"] == block]
    if condition is not None:
        d = d[d["condition"] == condition]
    if d.empty:
        raise ParameterError(f"no choice trials for block {block!r} and condition {condition!r}")
    table = confusion_table(d[truth], d[chosen])
    table.columns = [str(c) for c in table.columns]
    return table.rename_axis("class").reset_index()


@fill_doc
def synthesis_ratings(df: pd.DataFrame, *, block: str = "ratings") -> pd.DataFrame:
    """``participant_id``, ``theme``, ``k``, ``w``, ``rating`` for the synthesised stimuli.

    Parameters
    ----------
    %(df_sessions)s
    block : str, default "ratings"
        The block of the synthesised stimuli's ratings; its conditions read
        ``k<N>_w<weight>`` (features, weight).

    Raises
    ------
    ParameterError
        Naming a condition not of that form.
    """
    d = df[df["block"] == block].copy()
    parsed = d["condition"].str.extract(_CONDITION)
    if parsed.isna().any().any():
        bad = d.loc[parsed.isna().any(axis=1), "condition"].iloc[0]
        raise ParameterError(f"block {block!r}: condition {bad!r} is not of the form k<N>_w<weight>")
    return pd.DataFrame({"participant_id": d["participant_id"].astype(str), "theme": d["class"],
                         "k": parsed[0].astype(int).to_numpy(), "w": parsed[1].astype(float).to_numpy(),
                         "rating": pd.to_numeric(d["response"]).to_numpy()}).reset_index(drop=True)


def _between(theme, d: pd.DataFrame) -> list:
    """The thesis's two-way ANOVA (type II), every rating independent; partial eta squared."""
    import statsmodels.api as sm
    import statsmodels.formula.api as smf

    base = {"theme": theme, "design": "between", "effect_size_measure": "partial eta squared"}
    cells = d.groupby(["w", "k"]).ngroups
    if len(d) <= cells or d["w"].nunique() < 2 or d["k"].nunique() < 2:
        return [{**base, "effect": label, "note": "not estimable: needs two levels of w and of k and more than "
                                                  "one rating per cell"} for label in ("weight", "features", "interaction")]
    table = sm.stats.anova_lm(smf.ols("rating ~ C(w) * C(k)", data=d).fit(), typ=2)
    resid = table.loc["Residual"]
    return [{**base, "effect": EFFECTS[term], "F": table.loc[term, "F"], "df1": int(table.loc[term, "df"]),
             "df2": int(resid["df"]), "p": table.loc[term, "PR(>F)"], "correction": "none", "note": "",
             "effect_size": table.loc[term, "sum_sq"] / (table.loc[term, "sum_sq"] + resid["sum_sq"])}
            for term in ("C(w)", "C(k)", "C(w):C(k)")]


def _within(theme, d: pd.DataFrame) -> list:
    """The repeated-measures ANOVA on each participant's cell means (complete cases)."""
    cells = d.groupby(["participant_id", "w", "k"], as_index=False)["rating"].mean()
    n_cells = cells[["w", "k"]].drop_duplicates().shape[0]
    complete = cells.groupby("participant_id").filter(lambda g: len(g) == n_cells)
    n = complete["participant_id"].nunique()
    if n < MIN_WITHIN or d["w"].nunique() < 2 or d["k"].nunique() < 2:
        return [{"theme": theme, "design": "within", "effect": "all", "effect_size_measure": "partial eta squared",
                 "note": f"not estimable: {n} participant(s) rated every cell (needs {MIN_WITHIN}), or fewer than "
                         f"two levels of w or k"}]
    rows = rm_anova(complete, "rating", ["w", "k"], "participant_id")
    rows["effect"] = rows["effect"].map(EFFECTS)
    return [{"theme": theme, "design": "within", "note": "", **r} for r in rows.to_dict("records")]


@fill_doc
def weight_feature_anova(ratings: pd.DataFrame, *, designs=("between", "within")) -> pd.DataFrame:
    """Per theme the effects of weight, number of features and their interaction.

    ``design="between"`` treats every rating as independent (the thesis's F(3, 240) with
    16 raters and 16 cells); ``design="within"`` is the repeated-measures ANOVA on the
    participants' cell means (sphericity handled by :func:`analysis.repeated.rm_anova`).
    Columns: ``theme``, ``design``, ``effect``, ``F``, ``df1``, ``df2``, ``p``,
    ``p_uncorrected``, ``correction``, ``epsilon``, ``effect_size``,
    ``effect_size_measure``, ``sphericity_W``, ``sphericity_p``, ``sphericity``,
    ``note``.

    Parameters
    ----------
    %(ratings_style)s
    designs : sequence of {"between", "within"}, default both
        The designs computed.
    """
    rows = []
    for theme, d in ratings.groupby("theme", sort=False):
        if "between" in designs:
            rows += _between(theme, d)
        if "within" in designs:
            rows += _within(theme, d)
    return pd.DataFrame(rows, columns=ANOVA_COLUMNS)


@fill_doc
def inversion_summary(df: pd.DataFrame, *, block: str = "inversion") -> pd.DataFrame:
    """Per theme the participants' mean inversion rating: ``theme``, ``mean``, ``se``,
    ``mean_ci_low``, ``mean_ci_high`` (t, 95%%), ``n``, and the one-sample t-test against 0: ``t``,
    ``df``, ``p``, ``effect_size`` (Cohen's d = mean / SD), ``effect_size_measure``.

    Parameters
    ----------
    %(df_sessions)s
    block : str, default "inversion"
        The block of the inversion ratings (bipolar: + the theme, − its opposite).
    """
    rows = []
    for theme, g in df[df["block"] == block].groupby("class", sort=False):
        per_person = pd.to_numeric(g["response"]).groupby(g["participant_id"]).mean()
        n = len(per_person)
        row = {"theme": theme, "mean": per_person.mean(), "n": n, "effect_size_measure": "Cohen's d"}
        if n > 1 and per_person.std(ddof=1) > 0:
            sd = per_person.std(ddof=1)
            res = stats.ttest_1samp(per_person, 0.0)
            ci = res.confidence_interval()
            row.update(se=sd / np.sqrt(n), mean_ci_low=ci.low, mean_ci_high=ci.high, t=res.statistic, df=n - 1, p=res.pvalue,
                       effect_size=per_person.mean() / sd)
        rows.append(row)
    return pd.DataFrame(rows, columns=["theme", "mean", "se", "mean_ci_low", "mean_ci_high", "n", "t", "df", "p", "effect_size",
                                       "effect_size_measure"])


@fill_doc
def cell_means(ratings: pd.DataFrame) -> pd.DataFrame:
    """Mean and SE (over participants' cell means) per ``theme``, ``k`` and ``w``
    (Fig. 7.12): ``theme``, ``k``, ``w``, ``mean``, ``se``, ``n``.

    Parameters
    ----------
    %(ratings_style)s
    """
    cells = ratings.groupby(["theme", "k", "w", "participant_id"], as_index=False)["rating"].mean()
    g = cells.groupby(["theme", "k", "w"])["rating"]
    return pd.DataFrame({"mean": g.mean(), "se": g.std(ddof=1) / np.sqrt(g.count()), "n": g.count()}).reset_index()


@fill_doc
def style_assumption_checks(ratings: pd.DataFrame | None, anova: pd.DataFrame | None,
                            df: pd.DataFrame, *, block: str = "inversion") -> pd.DataFrame:
    """Shapiro-Wilk on the between-design ANOVA's residuals per theme and on the
    participants' mean inversion ratings; Mauchly's test from the within-design rows of
    ``anova``. Columns as :func:`analysis.additivity.stats.assumption_checks`.

    Parameters
    ----------
    ratings : pandas.DataFrame or None
        The synthesis ratings (:func:`synthesis_ratings`); None when the study has none.
    anova : pandas.DataFrame or None
        The :func:`weight_feature_anova` table (None with ``ratings``).
    %(df_sessions)s
    block : str, default "inversion"
        The block of the inversion ratings.
    """
    from analysis.additivity.stats import CHECK_COLUMNS, shapiro_check

    rows = []
    if ratings is not None:
        for theme, d in ratings.groupby("theme", sort=False):
            resid = d["rating"] - d.groupby(["w", "k"])["rating"].transform("mean")
            rows.append(shapiro_check("two-way ANOVA (between design)", theme, resid))
        within = anova[(anova["design"] == "within") & (anova["note"] == "")]
        for r in within.itertuples():
            rows.append({"analysis": f"repeated-measures ANOVA ({r.effect})", "class": r.theme,
                         "check": "sphericity (Mauchly's W)", "statistic": r.sphericity_W, "p": r.sphericity_p,
                         "conclusion": r.sphericity})
    for theme, g in df[df["block"] == block].groupby("class", sort=False):
        per_person = pd.to_numeric(g["response"]).groupby(g["participant_id"]).mean()
        rows.append(shapiro_check("one-sample t-test of inversion ratings", theme, per_person))
    return pd.DataFrame(rows, columns=CHECK_COLUMNS)
