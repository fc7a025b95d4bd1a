"""Significance tests and assumption checks of the additivity study (Etemad 2014, 5.3).

The thesis's tests are kept in the thesis's layout (ratings treated as independent:
one-way ANOVA over the limb conditions, F(13, 294) with 22 participants), beside the
analyses that respect the repeated design: a repeated-measures ANOVA with Mauchly's test
and the Greenhouse-Geisser correction when sphericity is rejected or cannot be tested
(pingouin), and a mixed model with participant random effects (statsmodels), fitted
with each optimizer in turn and simpler random effects until one converges
(:mod:`analysis.mixed`), used for inference only when it converged. Every test has an
effect size beside it; every row that cannot be estimated from the data says why in
``note``.
"""
from __future__ import annotations


import numpy as np
import pandas as pd
from scipy import stats

from analysis.additivity.model import AdditivityFit, limb_conditions
from analysis.repeated import rm_anova
from motion_core.infrastructure.docs import fill_doc

ANOVA_COLUMNS = ["test", "class", "F", "df1", "df2", "p", "effect_size", "effect_size_measure", "note"]
RM_COLUMNS = ["test", "class", "F", "chi2", "df1", "df2", "p", "p_uncorrected", "correction", "epsilon",
              "effect_size", "effect_size_measure", "icc", "converged", "random_effects", "optimizer", "sphericity_W",
              "sphericity_p", "sphericity", "note"]
ATTEMPT_COLUMNS = ["class", "model", "structure", "optimizer", "converged", "llf", "outcome"]
CHECK_COLUMNS = ["analysis", "class", "check", "statistic", "p", "conclusion"]
ALPHA = 0.05  # for the assumption checks' conclusions


# -- the thesis's layout -------------------------------------------------------------------
def oneway_anova(df: pd.DataFrame, dv: str, factor: str) -> dict:
    """One-way ANOVA (statsmodels OLS, type I) with eta squared; NaN and a note when the
    error term has no degrees of freedom.

    Parameters
    ----------
    df : pandas.DataFrame
        One row per observation.
    dv : str
        The column of the dependent variable.
    factor : str
        The column of the factor (its levels are the groups).

    Returns
    -------
    dict
        ``F``, ``df1``, ``df2``, ``p``, ``effect_size``, ``effect_size_measure``, ``note``.
    """
    import statsmodels.api as sm
    import statsmodels.formula.api as smf

    df1, df2 = df[factor].nunique() - 1, len(df) - df[factor].nunique()
    if df1 < 1 or df2 < 1:
        return {"F": np.nan, "df1": df1, "df2": df2, "p": np.nan, "effect_size": np.nan,
                "effect_size_measure": "eta squared",
                "note": "not estimable: needs two or more levels and more than one rating per level"}
    table = sm.stats.anova_lm(smf.ols(f"{dv} ~ C({factor})", data=df).fit(), typ=1)
    ss_effect, ss_resid = table["sum_sq"].iloc[0], table["sum_sq"].iloc[1]
    return {"F": table["F"].iloc[0], "df1": int(table["df"].iloc[0]), "df2": int(table["df"].iloc[1]),
            "p": table["PR(>F)"].iloc[0], "effect_size": ss_effect / (ss_effect + ss_resid),
            "effect_size_measure": "eta squared", "note": ""}


def _two_way(limbs: pd.DataFrame) -> list:
    """Class x condition ANOVA (type II) with partial eta squared."""
    import statsmodels.api as sm
    import statsmodels.formula.api as smf

    table = sm.stats.anova_lm(smf.ols("normalized ~ C(Q('class')) * C(condition)", data=limbs).fit(), typ=2)
    resid = table.loc["Residual"]
    rows = []
    for term, label in zip(table.index[:3], ("class", "condition", "class x condition")):
        r = table.loc[term]
        rows.append({"test": f"two-way: {label}", "class": "all", "F": r["F"], "df1": int(r["df"]),
                     "df2": int(resid["df"]), "p": r["PR(>F)"], "effect_size": r["sum_sq"] / (r["sum_sq"] + resid["sum_sq"]),
                     "effect_size_measure": "partial eta squared", "note": ""})
    return rows


@fill_doc
def thesis_anovas(norm: pd.DataFrame) -> pd.DataFrame:
    """The thesis's layout: per class a one-way ANOVA over the limb conditions and over
    the number of limbs (participant means per number), and the two-way class x
    condition ANOVA. Columns: ``test``, ``class``, ``F``, ``df1``, ``df2``, ``p``,
    ``effect_size``, ``effect_size_measure``, ``note``.

    Parameters
    ----------
    %(norm_additivity)s
    """
    limbs = limb_conditions(norm)
    rows = []
    for cls, d in limbs.groupby("class"):
        rows.append({"test": "one-way over limb conditions", "class": cls,
                     **oneway_anova(d, "normalized", "condition")})
        by_n = d.groupby(["participant_id", "n_limbs"], as_index=False)["normalized"].mean()
        rows.append({"test": "one-way over number of limbs", "class": cls,
                     **oneway_anova(by_n, "normalized", "n_limbs")})
    if limbs["class"].nunique() > 1 and len(limbs) > limbs.groupby(["class", "condition"]).ngroups:
        if limbs["condition"].nunique() > 1:
            rows += _two_way(limbs)
        else:   # one limb condition: the model has no condition term to test
            rows += [{"test": f"two-way: {label}", "class": "all", "F": np.nan, "df1": np.nan, "df2": np.nan,
                      "p": np.nan, "effect_size": np.nan, "effect_size_measure": "partial eta squared",
                      "note": "not estimable: needs two or more limb conditions"}
                     for label in ("class", "condition", "class x condition")]
    return pd.DataFrame(rows, columns=ANOVA_COLUMNS)


# -- the repeated design -------------------------------------------------------------------
def complete_cases(d: pd.DataFrame) -> pd.DataFrame:
    """The rows of participants who have a normalized rating in every condition of ``d``.

    Parameters
    ----------
    d : pandas.DataFrame
        Normalised ratings with ``participant_id`` and ``condition``.
    """
    n = d["condition"].nunique()
    return d.groupby("participant_id").filter(lambda g: g["condition"].nunique() == n)


@fill_doc
def repeated_measures(norm: pd.DataFrame, attempts: list | None = None) -> pd.DataFrame:
    """Per class: the repeated-measures ANOVA over the limb conditions
    (:func:`analysis.repeated.rm_anova`: partial eta squared, Mauchly's test, the
    Greenhouse-Geisser-corrected p where sphericity is rejected or cannot be tested) and
    the mixed model with participant random effects (statsmodels, fitted as
    :func:`analysis.mixed.fit_models` says: each optimizer in turn, then simpler random
    effects; likelihood-ratio test of condition; marginal R² as effect size; ICC for a
    random intercept alone). Columns: ``test``, ``class``, ``F``, ``chi2``, ``df1``,
    ``df2``, ``p``, ``p_uncorrected``, ``correction``, ``epsilon``, ``effect_size``,
    ``effect_size_measure``, ``icc``, ``converged``, ``random_effects``, ``optimizer``,
    ``sphericity_W``, ``sphericity_p``, ``sphericity``, ``note``. Every mixed-model fit
    tried is appended to ``attempts`` (dicts with :data:`ATTEMPT_COLUMNS`) when given.

    Parameters
    ----------
    %(norm_additivity)s
    attempts : list, optional
        Collects every mixed-model fit tried; not kept when omitted.
    """
    rows = []
    for cls, d in limb_conditions(norm).groupby("class"):
        complete = complete_cases(d)
        rows.append({"class": cls, **_rm_row(complete)})
        mixed, tried = _mixed_row(complete)
        rows.append({"class": cls, **mixed})
        if attempts is not None:
            attempts += [{"class": cls, **a} for a in tried]
    return pd.DataFrame(rows, columns=RM_COLUMNS)


def _rm_row(complete: pd.DataFrame) -> dict:
    row = {"test": "repeated-measures ANOVA (condition)", "effect_size_measure": "partial eta squared", "note": ""}
    n = complete["participant_id"].nunique()
    if n < 2:
        return {**row, "note": f"not estimable: {n} participant(s) rated every condition (needs 2 or more)"}
    r = rm_anova(complete, "normalized", "condition", "participant_id").iloc[0].to_dict()
    return {**row, **{k: v for k, v in r.items() if k != "effect"}}


MIXED_TEST = "mixed model, participant random effects (LR test of condition)"
#: the models of the likelihood-ratio test: both need the same random effects
MIXED_MODELS = {"condition": "normalized ~ C(condition)", "intercept only": "normalized ~ 1"}


def _mixed_row(complete: pd.DataFrame) -> tuple[dict, list]:
    """The mixed model's row and its attempts (:func:`analysis.mixed.fit_models`: the
    optimizers in turn, then simpler random effects). Only a confirmed fit gives a test."""
    from analysis.mixed import fit_models, random_variance

    row = {"test": MIXED_TEST, "effect_size_measure": "marginal R²", "converged": False, "random_effects": "",
           "optimizer": ""}
    n = complete["participant_id"].nunique()
    if n < 3:
        return {**row, "note": f"not estimable: {n} participant(s) (needs 3 or more)"}, []
    fit = fit_models(MIXED_MODELS, complete, "participant_id", "n_limbs", "the number of regions")
    attempts = [a.__dict__ for a in fit.attempts]
    if fit.structure is None:
        return {**row, "note": f"{fit.describe()}: not used for inference"}, attempts
    full, null = fit.fits["condition"], fit.fits["intercept only"]
    lr = 2 * (full.llf - null.llf)
    df = len(full.fe_params) - 1
    var_fixed = float(np.var(full.model.exog @ full.fe_params.to_numpy()))
    var_person, var_resid = random_variance(full, complete, "n_limbs"), float(full.scale)
    intercept_only = fit.structure.re_formula == "1" and not fit.structure.vc_formula
    return {**row, "chi2": lr, "df1": df, "p": stats.chi2.sf(lr, df), "converged": True,
            "random_effects": fit.structure.name, "optimizer": "; ".join(f"{m}: {o}" for m, o in fit.optimizers.items()),
            "note": "on the boundary: a random-effect variance is 0" if fit.boundary else "",
            "effect_size": var_fixed / (var_fixed + var_person + var_resid),
            "icc": var_person / (var_person + var_resid) if intercept_only else np.nan}, attempts


# -- assumption checks ---------------------------------------------------------------------
def shapiro_check(analysis: str, cls, residuals) -> dict:
    """One row of an assumption-check table: Shapiro-Wilk on ``residuals``.

    Parameters
    ----------
    analysis : str
        The analysis whose residuals are tested, in words (the row's ``analysis``).
    cls : str
        The class rated (the row's ``class``).
    residuals : array_like
        The residuals; fewer than 3, or all equal, are not testable.
    """
    residuals = np.asarray(residuals, float)
    row = {"analysis": analysis, "class": cls, "check": "normality of residuals (Shapiro-Wilk W)",
           "statistic": np.nan, "p": np.nan}
    if len(residuals) < 3 or np.ptp(residuals) == 0:
        return {**row, "conclusion": "not testable (fewer than 3 residuals, or all equal)"}
    res = stats.shapiro(residuals)
    verdict = ("rejected at .05: interpret p-values with care (the F test is robust with equal group sizes)"
               if res.pvalue < ALPHA else "not rejected")
    return {**row, "statistic": float(res.statistic), "p": float(res.pvalue), "conclusion": verdict}


@fill_doc
def assumption_checks(norm: pd.DataFrame, fits: list[AdditivityFit], repeated: pd.DataFrame) -> pd.DataFrame:
    """Normality of the one-way ANOVAs' and the additivity regressions' residuals
    (Shapiro-Wilk) and sphericity of the repeated-measures ANOVA (Mauchly, from the
    :func:`repeated_measures` table ``repeated``). Columns: ``analysis``, ``class``,
    ``check``, ``statistic``, ``p``, ``conclusion``.

    Parameters
    ----------
    %(norm_additivity)s
    fits : list of AdditivityFit
        The additivity models (sums and capped) whose regressions' residuals are tested.
    repeated : pandas.DataFrame
        The :func:`repeated_measures` table, whose Mauchly tests are reported.
    """
    rows = []
    for cls, d in limb_conditions(norm).groupby("class"):
        resid = d["normalized"] - d.groupby("condition")["normalized"].transform("mean")
        rows.append(shapiro_check("one-way ANOVA over limb conditions", cls, resid))
    for fit in fits:
        for cls, t in fit.conditions.groupby("class"):
            x, y = t["predicted"].to_numpy(), t["perceived"].to_numpy()
            resid = y - np.polyval(np.polyfit(x, y, 1), x) if len(x) > 2 and np.ptp(x) > 0 else []
            rows.append(shapiro_check(f"regression of perceived on calculated{', capped' if fit.capped else ''}",
                                 cls, resid))
    for r in repeated[repeated["test"].str.startswith("repeated") & (repeated["note"] == "")].itertuples():
        rows.append({"analysis": "repeated-measures ANOVA", "class": r[2], "check": "sphericity (Mauchly's W)",
                     "statistic": r.sphericity_W, "p": r.sphericity_p, "conclusion": r.sphericity})
    return pd.DataFrame(rows, columns=CHECK_COLUMNS)
