"""Analysis of the style studies (Etemad 2014, Tables 6.4-6.5 and 7.5, Figs. 7.12 and 7.14).

Long-format tables in, tidy tables out:

* :func:`confusion` - recognition rates, true class by chosen class (rows sum to 1);
* :func:`synthesis_ratings` - the ratings block with ``k`` and ``w`` parsed;
* :func:`weight_feature_anova` - per theme, the two-way ANOVA weight x number of
  features with interaction, as the thesis ran it (between-subjects cells, Table 7.5:
  statsmodels OLS, checked against pingouin), and the repeated-measures version that the
  within-subject design calls for (pingouin ``rm_anova``);
* :func:`inversion_summary` - the -7..+7 inversion ratings per theme with a one-sample
  t-test against 0 (Fig. 7.14).
"""
from __future__ import annotations

import re

import numpy as np
import pandas as pd

from motion_core.errors import ParameterError

_CONDITION = re.compile(r"^k(\d+)_w(-?[0-9.]+)$")


def confusion(df: pd.DataFrame, *, block: str | None = None, condition: str | None = None,
              truth: str = "class", chosen: str = "response") -> pd.DataFrame:
    """Proportion of each chosen class per true class (rows sum to 1), with ``n``."""
    d = df if block is None else df[df["block"] == block]
    if condition is not None:
        d = d[d["condition"] == condition]
    if d.empty:
        raise ParameterError(f"no choice trials for block {block!r} and condition {condition!r}")
    counts = pd.crosstab(d[truth], d[chosen])
    table = counts.div(counts.sum(axis=1), axis=0)
    table["n"] = counts.sum(axis=1)
    return table


def synthesis_ratings(df: pd.DataFrame, *, block: str = "ratings") -> pd.DataFrame:
    """participant_id, theme, k, w, rating for the synthesised stimuli."""
    d = df[df["block"] == block].copy()
    parsed = d["condition"].str.extract(_CONDITION)
    if parsed.isna().any().any():
        bad = d.loc[parsed.isna().any(axis=1), "condition"].iloc[0]
        raise ParameterError(f"block {block!r}: condition {bad!r} is not of the form k<N>_w<weight>")
    return pd.DataFrame({"participant_id": d["participant_id"].astype(str), "theme": d["class"],
                         "k": parsed[0].astype(int).to_numpy(), "w": parsed[1].astype(float).to_numpy(),
                         "rating": pd.to_numeric(d["response"]).to_numpy()}).reset_index(drop=True)


def weight_feature_anova(ratings: pd.DataFrame) -> pd.DataFrame:
    """Per theme: F, df and p of weight, number of features and their interaction.

    ``design="between"`` treats every rating as independent (the thesis's F(3, 240) with 16
    raters and 16 cells); ``design="within"`` is the repeated-measures ANOVA with
    Greenhouse-Geisser-free p (pingouin; sphericity corrections are in its table)."""
    import pingouin as pg
    import statsmodels.api as sm
    import statsmodels.formula.api as smf

    rows = []
    for theme, d in ratings.groupby("theme", sort=False):
        fit = smf.ols("rating ~ C(w) * C(k)", data=d).fit()
        table = sm.stats.anova_lm(fit, typ=2)
        check = pg.anova(data=d, dv="rating", between=["w", "k"], ss_type=2)
        names = {"C(w)": "weight", "C(k)": "features", "C(w):C(k)": "interaction"}
        for term, label in names.items():
            row = table.loc[term]
            pg_row = check[check["Source"] == {"weight": "w", "features": "k", "interaction": "w * k"}[label]].iloc[0]
            if not np.isclose(row["F"], pg_row["F"], rtol=1e-6):
                raise RuntimeError(f"statsmodels and pingouin disagree on {theme} {label}: "
                                   f"{row['F']} vs {pg_row['F']}")
            rows.append({"theme": theme, "design": "between", "effect": label, "F": row["F"],
                         "df1": int(row["df"]), "df2": int(table.loc["Residual", "df"]), "p": row["PR(>F)"]})
        cells = d.groupby(["participant_id", "w", "k"], as_index=False)["rating"].mean()
        complete = cells.groupby("participant_id")["rating"].count() == cells[["w", "k"]].drop_duplicates().shape[0]
        cells = cells[cells["participant_id"].isin(complete[complete].index)]
        if cells["participant_id"].nunique() >= 3:
            rm = pg.rm_anova(data=cells, dv="rating", within=["w", "k"], subject="participant_id")
            for source, label in (("w", "weight"), ("k", "features"), ("w * k", "interaction")):
                r = rm[rm["Source"] == source].iloc[0]
                rows.append({"theme": theme, "design": "within", "effect": label, "F": r["F"],
                             "df1": int(r["ddof1"]), "df2": int(r["ddof2"]), "p": r["p_unc"]
                             if "p_unc" in r else r["p-unc"]})
    return pd.DataFrame(rows)


def inversion_summary(df: pd.DataFrame, *, block: str = "inversion") -> pd.DataFrame:
    """Mean, SE and a one-sample t-test against 0 of the inversion ratings per theme."""
    from scipy import stats

    d = df[df["block"] == block]
    rows = []
    for theme, g in d.groupby("class", sort=False):
        per_person = pd.to_numeric(g["response"]).groupby(g["participant_id"]).mean()
        t = stats.ttest_1samp(per_person, 0.0)
        rows.append({"theme": theme, "mean": per_person.mean(), "se": per_person.std(ddof=1) / np.sqrt(len(per_person)),
                     "n": len(per_person), "t": t.statistic, "p": t.pvalue})
    return pd.DataFrame(rows)


def cell_means(ratings: pd.DataFrame) -> pd.DataFrame:
    """Mean and SE (over participants' cell means) per theme, k and w (Fig. 7.12)."""
    cells = ratings.groupby(["theme", "k", "w", "participant_id"], as_index=False)["rating"].mean()
    g = cells.groupby(["theme", "k", "w"])["rating"]
    return pd.DataFrame({"mean": g.mean(), "se": g.std(ddof=1) / np.sqrt(g.count()), "n": g.count()}).reset_index()
