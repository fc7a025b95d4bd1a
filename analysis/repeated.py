"""Repeated-measures ANOVA with Mauchly's test and the correction it calls for.

Shared by the additivity and the style analyses. pingouin computes the ANOVA, partial
eta squared, Mauchly's W and the Greenhouse-Geisser epsilon; the rule that decides the
p-value used is this module's: the Greenhouse-Geisser-corrected p wherever Mauchly's
test rejects sphericity at .05 or cannot be computed (too few participants for the
number of levels), the uncorrected p where it does not reject, and no correction for
effects with two levels (sphericity then holds by construction).
"""
from __future__ import annotations

import warnings

import numpy as np
import pandas as pd

ALPHA = 0.05
COLUMNS = ["effect", "F", "df1", "df2", "p", "p_uncorrected", "correction", "epsilon", "effect_size",
           "effect_size_measure", "sphericity_W", "sphericity_p", "sphericity"]


def rm_anova(data: pd.DataFrame, dv: str, within, subject: str) -> pd.DataFrame:
    """One row per effect of a one- or two-way within-subject ANOVA.

    Parameters
    ----------
    data : DataFrame
        Long format, one value of ``dv`` per subject and cell (complete cases only).
    dv, subject : str
        Column names.
    within : str or list of str
        The within-subject factor(s).

    Returns
    -------
    DataFrame
        ``effect`` (pingouin's source name), ``F``, ``df1``, ``df2``, ``p`` (the one
        to use), ``p_uncorrected``, ``correction`` (Greenhouse-Geisser or none),
        ``epsilon``, ``effect_size`` (partial eta squared), ``effect_size_measure``,
        ``sphericity_W``, ``sphericity_p`` (Mauchly) and ``sphericity`` (the conclusion
        in words).
    """
    import pingouin as pg

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        try:
            aov = pg.rm_anova(data=data, dv=dv, within=within, subject=subject, correction=True, effsize="np2",
                              detailed=isinstance(within, str))
        except ZeroDivisionError:   # Mauchly's test of residuals that do not vary (pingouin divides by 0)
            aov = None
        if aov is None or _no_residual(aov):
            return _not_estimable(data, within, subject)
    aov = aov[aov["Source"] != "Error"]
    n = data[subject].nunique()
    rows = []
    for r in aov.to_dict("records"):
        df1 = int(r.get("DF", r.get("ddof1")))
        df2 = int(r["ddof2"]) if "ddof2" in r else int((n - 1) * df1)
        w, p_spher = float(r.get("W_spher", np.nan)), float(r.get("p_spher", np.nan))
        rows.append({"effect": r["Source"], "F": r["F"], "df1": df1, "df2": df2, "p_uncorrected": r["p_unc"],
                     "epsilon": float(r.get("eps", 1.0)), "effect_size": r["np2"],
                     "effect_size_measure": "partial eta squared", "sphericity_W": w, "sphericity_p": p_spher,
                     **_correction(df1, n, w, p_spher, r)})
    return pd.DataFrame(rows, columns=COLUMNS)


NO_RESIDUAL = ("not estimable: the values do not vary beyond the condition and participant means (no residual "
               "variance, e.g. participants who all gave the same answers)")


def _no_residual(aov: pd.DataFrame) -> bool:
    """Whether a one-way table's error sum of squares is nil next to the effect's (then F is
    infinite or a rounding error's; pingouin's two-way table has no sums of squares)."""
    if "SS" not in aov or not (aov["Source"] == "Error").any():
        return False
    error, total = float(aov.loc[aov["Source"] == "Error", "SS"].sum()), float(aov["SS"].sum())
    return error <= 1e-12 * max(total, 1e-300)


def _not_estimable(data: pd.DataFrame, within, subject: str) -> pd.DataFrame:
    """The effects' rows (named as pingouin names them) with their degrees of freedom but
    no test (:data:`NO_RESIDUAL`); computed here, as pingouin fails on such data."""
    factors = [within] if isinstance(within, str) else list(within)
    levels = {f: data[f].nunique() - 1 for f in factors}
    effects = [(f, levels[f]) for f in factors]
    if len(factors) == 2:
        effects.append((" * ".join(factors), levels[factors[0]] * levels[factors[1]]))
    n = data[subject].nunique()
    rows = [{"effect": name, "F": np.nan, "df1": df1, "df2": (n - 1) * df1, "p": np.nan, "p_uncorrected": np.nan,
             "correction": "none", "epsilon": np.nan, "effect_size": np.nan,
             "effect_size_measure": "partial eta squared", "sphericity_W": np.nan, "sphericity_p": np.nan,
             "sphericity": NO_RESIDUAL} for name, df1 in effects]
    return pd.DataFrame(rows, columns=COLUMNS)


def _correction(df1: int, n: int, w: float, p_spher: float, r: dict) -> dict:
    gg = {"correction": "Greenhouse-Geisser", "p": float(r.get("p_GG_corr", r["p_unc"]))}
    if df1 == 1:
        return {"correction": "none", "p": r["p_unc"], "sphericity": "two levels: sphericity holds, no correction"}
    if n - 1 < df1 or not np.isfinite(w) or not np.isfinite(p_spher):
        return {**gg, "sphericity": f"Mauchly's test not computable with {n} participants for {df1 + 1} levels: "
                                   f"Greenhouse-Geisser correction applied"}
    if p_spher < ALPHA:
        return {**gg, "sphericity": "rejected: Greenhouse-Geisser correction applied"}
    return {"correction": "none", "p": r["p_unc"], "sphericity": "not rejected: uncorrected p used"}
