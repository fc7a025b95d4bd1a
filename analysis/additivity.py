"""Analysis of the additivity study (Etemad 2014, 5.3; METHODS section 3).

Long-format DataFrames in, tidy DataFrames out. The thesis's tests are kept in the
thesis's layout (ratings treated as independent: one-way ANOVA over the limb conditions,
F(13, 294) with 22 participants), beside the analyses that respect the repeated design:
repeated-measures ANOVA with sphericity correction (pingouin) and a mixed model with a
participant random intercept (statsmodels).

Additivity: a multi-limb stimulus's predicted rating is the sum of its limbs' mean
single-limb ratings, its SE the Pythagorean sum of theirs, optionally capped at 1; the
offset is ``C = mean(predicted - perceived)``; the model is ``min(sum, 1) - C`` (Eq. 5.2;
the thesis prints max, its text means min).
"""
from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
from scipy import stats

SPECIAL = ("neutral", "full")


# -- input ---------------------------------------------------------------------------
def from_sessions(trials: pd.DataFrame):
    """Split session rows into validation answers and ratings (tidy)."""
    val = trials[trials["question_type"] == "choice"][["participant_id", "class", "response"]].rename(
        columns={"class": "sequence", "response": "perceived"})
    rat = trials[trials["question_type"] == "rating"][["participant_id", "class", "condition", "response"]].rename(
        columns={"response": "rating"})
    rat["rating"] = pd.to_numeric(rat["rating"])
    return val.reset_index(drop=True), rat.reset_index(drop=True)


def from_csv(path):
    """Ratings collected elsewhere: one row per rating with ``participant_id``, ``class``,
    ``condition`` (or ``regions`` such as "H+T"; "neutral" and "full" for the anchors) and
    ``rating``; validation answers as rows with ``validation_sequence`` and
    ``validation_perceived`` (other columns empty)."""
    from motion_core.errors import MotionFormatError

    try:
        df = pd.read_csv(path, dtype={"participant_id": str})
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise MotionFormatError(f"cannot read ratings CSV: {exc}", path) from None
    missing = {"participant_id", "class", "rating"} - set(df.columns)
    if missing:
        raise MotionFormatError(f"missing column(s) {', '.join(sorted(missing))}; need participant_id, class, "
                                f"condition (or regions), rating", path)
    if "condition" not in df.columns:
        if "regions" not in df.columns:
            raise MotionFormatError("need a 'condition' or a 'regions' column", path)
        df["condition"] = df["regions"].astype(str).str.replace("+", "", regex=False)
    val = pd.DataFrame(columns=["participant_id", "sequence", "perceived"])
    if {"validation_sequence", "validation_perceived"} <= set(df.columns):
        v = df.dropna(subset=["validation_sequence"])
        val = v[["participant_id", "validation_sequence", "validation_perceived"]].rename(
            columns={"validation_sequence": "sequence", "validation_perceived": "perceived"})
    rat = df.dropna(subset=["rating"])[["participant_id", "class", "condition", "rating"]].copy()
    bad = pd.to_numeric(rat["rating"], errors="coerce").isna()
    if bad.any():
        row = int(rat.index[bad][0]) + 2  # header is line 1
        raise MotionFormatError(f"rating must be a number; got {rat['rating'][bad].iloc[0]!r}", path, row)
    rat["rating"] = pd.to_numeric(rat["rating"])
    return val.reset_index(drop=True), rat.reset_index(drop=True)


# -- validation and normalisation --------------------------------------------------------
def validation_table(val: pd.DataFrame) -> pd.DataFrame:
    """Percent of participants perceiving each sequence as each class (Table 5.2)."""
    if val.empty:
        return pd.DataFrame()
    table = pd.crosstab(val["sequence"], val["perceived"], normalize="index") * 100
    return table.round(1)


def failed_validation(val: pd.DataFrame) -> list[str]:
    """Participants who named any average walk as another class (excluded, as in 5.3)."""
    wrong = val[val["sequence"] != val["perceived"]]
    return sorted(wrong["participant_id"].unique())


def normalise(rat: pd.DataFrame) -> pd.DataFrame:
    """Eq. 5.1 per participant and class: ``(R - R_min) / (R_max - R_min)``; a
    participant who gave one rating to everything in a class gets NaN there."""
    g = rat.groupby(["participant_id", "class"])["rating"]
    lo, hi = g.transform("min"), g.transform("max")
    out = rat.copy()
    out["normalized"] = np.where(hi > lo, (rat["rating"] - lo) / (hi - lo).where(hi > lo, 1), np.nan)
    out["n_limbs"] = out["condition"].map(lambda c: 0 if c == "neutral" else (99 if c == "full" else len(c)))
    return out


def limb_conditions(norm: pd.DataFrame) -> pd.DataFrame:
    return norm[~norm["condition"].isin(SPECIAL)].dropna(subset=["normalized"])


# -- the thesis's tests ------------------------------------------------------------------
def _oneway(df, dv, factor):
    import statsmodels.api as sm
    import statsmodels.formula.api as smf

    table = sm.stats.anova_lm(smf.ols(f"{dv} ~ C({factor})", data=df).fit(), typ=1)
    ss_effect, ss_resid = table["sum_sq"].iloc[0], table["sum_sq"].iloc[1]
    return {"F": table["F"].iloc[0], "df1": int(table["df"].iloc[0]), "df2": int(table["df"].iloc[1]),
            "p": table["PR(>F)"].iloc[0], "eta_squared": ss_effect / (ss_effect + ss_resid)}


def thesis_anovas(norm: pd.DataFrame) -> pd.DataFrame:
    """The thesis's layout: per class one-way ANOVA over the limb conditions and over the
    number of limbs (participant means per number), and the two-way class x condition."""
    import statsmodels.api as sm
    import statsmodels.formula.api as smf

    limbs = limb_conditions(norm)
    rows = []
    for cls, d in limbs.groupby("class"):
        rows.append({"test": "one-way over limb conditions", "class": cls, **_oneway(d, "normalized", "condition")})
        by_n = d.groupby(["participant_id", "n_limbs"], as_index=False)["normalized"].mean()
        rows.append({"test": "one-way over number of limbs", "class": cls, **_oneway(by_n, "normalized", "n_limbs")})
    if limbs["class"].nunique() > 1:
        table = sm.stats.anova_lm(smf.ols("normalized ~ C(Q('class')) * C(condition)", data=limbs).fit(), typ=2)
        resid = table.loc["Residual"]
        for term, label in ((table.index[0], "class"), (table.index[1], "condition"), (table.index[2], "class x condition")):
            r = table.loc[term]
            rows.append({"test": f"two-way: {label}", "class": "all", "F": r["F"], "df1": int(r["df"]),
                         "df2": int(resid["df"]), "p": r["PR(>F)"],
                         "eta_squared": r["sum_sq"] / (r["sum_sq"] + resid["sum_sq"])})
    return pd.DataFrame(rows)


def repeated_measures(norm: pd.DataFrame) -> pd.DataFrame:
    """Repeated-measures ANOVA over conditions per class (Greenhouse-Geisser corrected,
    partial eta squared; pingouin), and a mixed model with a participant random intercept
    per class (statsmodels; likelihood-ratio test of the condition effect)."""
    import pingouin as pg

    limbs = limb_conditions(norm)
    rows = []
    for cls, d in limbs.groupby("class"):
        n_conditions = d["condition"].nunique()
        complete = d.groupby("participant_id").filter(lambda g, n=n_conditions: g["condition"].nunique() == n)
        aov = pg.rm_anova(data=complete, dv="normalized", within="condition", subject="participant_id",
                          correction=True, detailed=True, effsize="np2")
        r = aov.iloc[0]
        rows.append({"test": "repeated-measures ANOVA (condition)", "class": cls, "F": r["F"],
                     "df1": int(r["DF"]), "df2": int(aov.iloc[1]["DF"]), "p": r["p_unc"],
                     "p_gg": r.get("p_GG_corr", np.nan), "epsilon": r.get("eps", np.nan), "effect_size": r["np2"],
                     "effect": "partial eta squared"})
        # normalisation pins each participant's range, so the intercept variance is often
        # near zero (the boundary); convergence is reported rather than warned about
        full, null, converged = _fit_mixed(complete)
        if full is None:
            rows.append({"test": "mixed model, participant intercept (LR test of condition)", "class": cls,
                         "chi2": np.nan, "df1": np.nan, "p": np.nan, "effect_size": np.nan,
                         "effect": "intraclass correlation", "converged": False})
            continue
        lr = 2 * (full.llf - null.llf)
        df = len(full.fe_params) - 1
        rows.append({"test": "mixed model, participant intercept (LR test of condition)", "class": cls,
                     "chi2": lr, "df1": df, "p": stats.chi2.sf(lr, df),
                     "effect_size": float(full.cov_re.iloc[0, 0] / (full.cov_re.iloc[0, 0] + full.scale)),
                     "effect": "intraclass correlation", "converged": converged})
    return pd.DataFrame(rows)


# -- additivity ---------------------------------------------------------------------------
def _fit_mixed(data):
    """Fit the condition and the intercept-only mixed models by maximum likelihood; try
    statsmodels' default optimiser, then L-BFGS. Returns (full, null, converged) or
    (None, None, False) when neither fits (a singular random-effect covariance)."""
    import statsmodels.formula.api as smf

    for method in (None, ["lbfgs"]):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                kw = {} if method is None else {"method": method}
                full = smf.mixedlm("normalized ~ C(condition)", data, groups=data["participant_id"]).fit(reml=False, **kw)
                null = smf.mixedlm("normalized ~ 1", data, groups=data["participant_id"]).fit(reml=False, **kw)
            except (np.linalg.LinAlgError, ValueError):
                continue
        converged = bool(full.converged and null.converged) and not any(
            "failed" in str(w.message).lower() for w in caught)
        return full, null, converged
    return None, None, False


def condition_means(norm: pd.DataFrame) -> pd.DataFrame:
    """Mean normalized rating and SE (SD / sqrt(n)) per class and condition (Fig. 5.5)."""
    g = norm.dropna(subset=["normalized"]).groupby(["class", "condition"])["normalized"]
    out = g.agg(mean="mean", sd="std", n="count").reset_index()
    out["se"] = out["sd"] / np.sqrt(out["n"])
    out["n_limbs"] = out["condition"].map(lambda c: 0 if c == "neutral" else (99 if c == "full" else len(c)))
    return out


def additivity(norm: pd.DataFrame, *, cap: bool = False) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Predicted vs perceived multi-limb ratings, and per class rho, regression, offset C.

    Returns (per-condition table, per-class summary). The summary's ``C_se`` is the SE over
    conditions (the thesis's); ``C_ci_low``/``C_ci_high`` come from the participants'
    own offsets (each participant's predicted minus perceived, averaged over multi-limb
    conditions), the inference that respects the repeated design.
    """
    import statsmodels.formula.api as smf

    means = condition_means(norm)
    rows, summary = [], []
    for cls, m in means.groupby("class"):
        single = m[m["n_limbs"] == 1].set_index("condition")
        multi = m[(m["n_limbs"] >= 2) & (m["n_limbs"] < 99)]
        for _, r in multi.iterrows():
            parts = [single.loc[ch] for ch in r["condition"] if ch in single.index]
            if len(parts) != len(r["condition"]):
                continue
            pred = sum(p["mean"] for p in parts)
            rows.append({"class": cls, "condition": r["condition"], "n_limbs": r["n_limbs"], "perceived": r["mean"],
                         "perceived_se": r["se"], "predicted": min(pred, 1.0) if cap else pred,
                         "predicted_se": float(np.sqrt(sum(p["se"] ** 2 for p in parts)))})
    table = pd.DataFrame(rows)
    if table.empty:
        return table, pd.DataFrame()
    table["difference"] = table["predicted"] - table["perceived"]
    per_p = _participant_offsets(norm, cap)
    for cls, t in table.groupby("class"):
        rho, p_rho = stats.pearsonr(t["predicted"], t["perceived"])
        fit = smf.ols("perceived ~ predicted", data=t).fit()
        ci = fit.conf_int()
        k = len(t)
        po = per_p[per_p["class"] == cls]["offset"].dropna()
        se_p = po.std(ddof=1) / np.sqrt(len(po))
        tcrit = stats.t.ppf(0.975, len(po) - 1)
        summary.append({"class": cls, "capped": cap, "rho": rho, "rho_p": p_rho,
                        "slope": fit.params["predicted"], "slope_ci_low": ci.loc["predicted", 0],
                        "slope_ci_high": ci.loc["predicted", 1], "intercept": fit.params["Intercept"],
                        "intercept_ci_low": ci.loc["Intercept", 0], "intercept_ci_high": ci.loc["Intercept", 1],
                        "C": t["difference"].mean(), "C_se": t["difference"].std(ddof=1) / np.sqrt(k),
                        "C_participants": po.mean(), "C_participants_se": se_p,
                        "C_ci_low": po.mean() - tcrit * se_p, "C_ci_high": po.mean() + tcrit * se_p,
                        "n_conditions": k, "n_participants": int(len(po))})
    return table, pd.DataFrame(summary)


def _participant_offsets(norm, cap):
    out = []
    d = norm.dropna(subset=["normalized"])
    for (pid, cls), g in d.groupby(["participant_id", "class"]):
        r = dict(zip(g["condition"], g["normalized"]))
        diffs = []
        for cond, value in r.items():
            if cond in SPECIAL or len(cond) < 2 or not all(ch in r for ch in cond):
                continue
            pred = sum(r[ch] for ch in cond)
            diffs.append((min(pred, 1.0) if cap else pred) - value)
        out.append({"participant_id": pid, "class": cls, "offset": np.mean(diffs) if diffs else np.nan})
    return pd.DataFrame(out)


def model_prediction(single_means: dict, combination: str, C: float) -> float:
    """Eq. 5.2 (with min): ``min(sum of single-limb ratings, 1) - C``.

    >>> model_prediction({"H": 0.3, "A": 0.5}, "HA", 0.1)
    0.7
    """
    return round(min(sum(single_means[r] for r in combination), 1.0) - C, 12)
