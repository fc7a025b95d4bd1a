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
        aov = pg.rm_anova(data=data, dv=dv, within=within, subject=subject, correction=True, effsize="np2",
                          detailed=isinstance(within, str))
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
