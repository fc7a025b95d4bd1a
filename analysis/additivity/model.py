"""The additivity study's data and model (Etemad 2014, section 5.3).

Long-format DataFrames in, tidy DataFrames and result objects out:

* :func:`from_sessions`, :func:`from_csv` - validation answers and ratings
  (:class:`AdditivityData`);
* :func:`validation_table`, :func:`validation_failures` - Table 5.2 and who is excluded;
* :func:`normalise` - Eq. 5.1 per participant and class;
* :func:`condition_means` - Fig. 5.5;
* :func:`additivity` - the model (:class:`AdditivityFit`): a multi-limb stimulus's
  calculated rating is the sum of its limbs' mean single-limb ratings, its SE the
  Pythagorean sum of theirs, optionally capped at 1; the offset is
  ``C = mean(calculated - perceived)``; the model is ``min(sum, 1) - C`` (Eq. 5.2; the
  thesis prints max, its text means min).

The significance tests are in :mod:`analysis.additivity.stats`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pandas as pd
from scipy import stats

from analysis.confusion import confusion_table
from analysis.csv_columns import read_csv
from motion_core.errors import DataFileError
from motion_core.infrastructure.docs import fill_doc

SPECIAL = ("neutral", "full")


class AdditivityData(NamedTuple):
    """The study's answers in long format.

    Attributes
    ----------
    validation : DataFrame
        ``participant_id``, ``sequence`` (class of the average walk shown),
        ``perceived`` (class named).
    ratings : DataFrame
        ``participant_id``, ``class``, ``condition`` (regions such as ``HT``, or
        ``neutral``, ``full``), ``rating`` (scale units).
    """

    validation: pd.DataFrame
    ratings: pd.DataFrame


# -- input ---------------------------------------------------------------------------
def from_sessions(trials: pd.DataFrame) -> AdditivityData:
    """Split session rows (:func:`analysis.sessions.load_sessions`) into validation
    answers and ratings.

    Parameters
    ----------
    trials : pandas.DataFrame
        The session rows of an additivity study: rows with ``question_type`` ``"choice"``
        are validation answers, ``"rating"`` the ratings (numbers).
    """
    val = trials[trials["question_type"] == "choice"][["participant_id", "class", "response"]].rename(
        columns={"class": "sequence", "response": "perceived"})
    rat = trials[trials["question_type"] == "rating"][["participant_id", "class", "condition", "response"]].rename(
        columns={"response": "rating"})
    rat["rating"] = pd.to_numeric(rat["rating"])
    return AdditivityData(val.reset_index(drop=True), rat.reset_index(drop=True))


CSV_COLUMNS = ("participant_id", "class", "condition", "regions", "rating", "validation_sequence",
               "validation_perceived")
"""The columns :func:`from_csv` reads (what ``--columns`` may map another tool's onto)."""


def from_csv(path) -> AdditivityData:
    """Ratings collected elsewhere: one row per rating with ``participant_id``, ``class``,
    ``condition`` (or ``regions`` such as "H+T"; "neutral" and "full" for the anchors) and
    ``rating``; validation answers as rows with ``validation_sequence`` and
    ``validation_perceived`` (other columns empty). Rows without a rating (another tool's
    instruction screens, say) are skipped. Raises :class:`DataFileError` naming the file
    and line.

    Parameters
    ----------
    path : str, Path or analysis.csv_columns.MappedCSV
        The ratings CSV; a :class:`~analysis.csv_columns.MappedCSV` names which of its
        columns are the ones above (a PsychoPy or jsPsych export as it is).

    See Also
    --------
    analysis.csv_columns.parse_columns : the mapping as ``--columns`` gives it.
    """
    df = read_csv(path, dtype={"participant_id": str})
    missing = {"participant_id", "class", "rating"} - set(df.columns)
    if missing:
        raise DataFileError(f"missing column(s) {', '.join(sorted(missing))}; need participant_id, class, "
                            f"condition (or regions), rating (another tool's names: --columns SOURCE=TARGET,...)",
                            path)
    if "condition" not in df.columns:
        if "regions" not in df.columns:
            raise DataFileError("need a 'condition' or a 'regions' column", path)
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
        raise DataFileError(f"rating must be a number; got {rat['rating'][bad].iloc[0]!r}", path, row)
    rat["rating"] = pd.to_numeric(rat["rating"])
    return AdditivityData(val.reset_index(drop=True), rat.reset_index(drop=True))


# -- validation and normalisation --------------------------------------------------------
@fill_doc
def validation_table(val: pd.DataFrame) -> pd.DataFrame:
    """Table 5.2: ``sequence`` and, per class named, the percent of the answers to that
    sequence that named it (rows sum to 100).

    Parameters
    ----------
    %(val_additivity)s
    """
    if val.empty:
        return pd.DataFrame(columns=["sequence"])
    table = confusion_table(val["sequence"], val["perceived"]).drop(columns="n") * 100
    table.columns = [str(c) for c in table.columns]
    return table.round(1).reset_index()


@fill_doc
def validation_failures(val: pd.DataFrame) -> dict:
    """Participants who named any average walk as another class (excluded, as in
    Etemad 2014, 5.3): id -> the reason in words.

    Parameters
    ----------
    %(val_additivity)s
    """
    wrong = val[val["sequence"] != val["perceived"]]
    return {pid: "failed validation: " + ", ".join(f"named the {r.sequence} walk {r.perceived}"
                                                   for r in g.itertuples())
            for pid, g in wrong.groupby("participant_id")}


def n_limbs(condition: str) -> int:
    """Regions in a condition: 0 for neutral, 99 for full (sorts last), else its letters.

    Parameters
    ----------
    condition : str
        A condition: region letters (``"HT"``), ``"neutral"`` or ``"full"``.
    """
    return 0 if condition == "neutral" else (99 if condition == "full" else len(condition))


def condition_order(conditions) -> list:
    """Neutral, then by number of regions, each group in Table 5.1's H, T, A, L order.

    Parameters
    ----------
    conditions : iterable of str
        Conditions (region letters, ``"neutral"``, ``"full"``).

    Examples
    --------
    >>> condition_order(["HT", "full", "A", "H", "neutral"])
    ['neutral', 'H', 'A', 'HT', 'full']
    """
    def key(c):
        if c in SPECIAL:
            return (0 if c == "neutral" else 99, ())
        return (len(c), tuple("HTAL".find(ch) for ch in c))
    return sorted(conditions, key=key)


def normalise(rat: pd.DataFrame) -> pd.DataFrame:
    """Eq. 5.1 per participant and class: ``(R - R_min) / (R_max - R_min)``.

    Returns the ratings with ``normalized`` (NaN for a participant who gave one rating
    to everything in a class) and ``n_limbs``.

    Parameters
    ----------
    rat : pandas.DataFrame
        The ratings (:attr:`AdditivityData.ratings`): ``participant_id``, ``class``,
        ``condition``, ``rating``.
    """
    g = rat.groupby(["participant_id", "class"])["rating"]
    lo, hi = g.transform("min"), g.transform("max")
    out = rat.copy()
    out["normalized"] = np.where(hi > lo, (rat["rating"] - lo) / (hi - lo).where(hi > lo, 1), np.nan)
    out["n_limbs"] = out["condition"].map(n_limbs)
    return out


@fill_doc
def limb_conditions(norm: pd.DataFrame) -> pd.DataFrame:
    """The normalized ratings of the region conditions (not neutral, not full).

    Parameters
    ----------
    %(norm_additivity)s
    """
    return norm[~norm["condition"].isin(SPECIAL)].dropna(subset=["normalized"])


@fill_doc
def condition_means(norm: pd.DataFrame) -> pd.DataFrame:
    """Fig. 5.5: ``class``, ``condition``, ``mean``, ``sd``, ``n``, ``se`` (SD / sqrt(n))
    and ``n_limbs`` of the normalized ratings.

    Parameters
    ----------
    %(norm_additivity)s
    """
    g = norm.dropna(subset=["normalized"]).groupby(["class", "condition"])["normalized"]
    out = g.agg(mean="mean", sd="std", n="count").reset_index()
    out["se"] = out["sd"] / np.sqrt(out["n"])
    out["n_limbs"] = out["condition"].map(n_limbs)
    return _in_condition_order(out)


def _in_condition_order(df: pd.DataFrame) -> pd.DataFrame:
    """Rows by class, then conditions in :func:`condition_order`."""
    rank = {c: k for k, c in enumerate(condition_order(df["condition"].unique()))}
    return df.sort_values(["class", "condition"], key=lambda s: s.map(rank) if s.name == "condition" else s,
                          kind="stable").reset_index(drop=True)


# -- the additivity model ------------------------------------------------------------------
@dataclass(frozen=True)
class AdditivityFit:
    """Calculated against perceived multi-limb ratings (Etemad 2014, Figs. 5.7-5.9).

    Attributes
    ----------
    capped : bool
        Calculated ratings capped at 1.
    conditions : DataFrame
        One row per class and multi-limb condition: ``class``, ``condition``,
        ``n_limbs``, ``perceived``, ``perceived_se``, ``predicted`` (calculated),
        ``predicted_se``, ``difference`` (calculated - perceived), ``capped``.
    classes : DataFrame
        One row per class: ``class``, ``capped``, ``n_conditions``; ``rho`` with its
        Fisher-z 95% CI ``rho_ci_low``/``rho_ci_high`` and ``rho_p``; the regression of
        perceived on calculated: ``r_squared``, ``slope``, ``intercept`` each with a t
        95% CI (``*_ci_low``, ``*_ci_high``); the offset ``C`` with ``C_se`` and its t
        CI over conditions (the thesis's); ``C_participants`` (mean of each
        participant's own offset, the inference that respects the repeated design)
        with ``C_participants_se``, its CI and ``d_z``; ``n_participants``.
        Values that cannot be estimated (too few conditions or participants) are NaN.
    """

    capped: bool
    conditions: pd.DataFrame
    classes: pd.DataFrame

    def summary(self) -> str:
        """The per-class results as text, one line per class."""
        from analysis.tables import format_value as f

        lines = [f"Additivity ({'capped at 1' if self.capped else 'uncapped'}):"]
        for r in self.classes.itertuples():
            lines.append(f"  {r[1]}: rho {f(r.rho, 'number')} [{f(r.rho_ci_low, 'number')}, "
                         f"{f(r.rho_ci_high, 'number')}], perceived = {f(r.slope, 'number')} x calculated "
                         f"{'+' if not r.intercept < 0 else '-'} {f(abs(r.intercept), 'number')}, "
                         f"C {f(r.C, 'number')} [{f(r.C_ci_low, 'number')}, {f(r.C_ci_high, 'number')}] "
                         f"({r.n_conditions} conditions, {r.n_participants} participants)")
        return "\n".join(lines)


def additivity(norm: pd.DataFrame, *, cap: bool = False) -> AdditivityFit:
    """Fit the additivity model to normalized ratings (:func:`normalise`).

    Parameters
    ----------
    norm : DataFrame
        ``participant_id``, ``class``, ``condition``, ``normalized``.
    cap : bool
        Cap calculated ratings at 1 (the thesis does for sad).

    Returns
    -------
    AdditivityFit
    """
    table = _calculated_vs_perceived(condition_means(norm), cap)
    offsets = _participant_offsets(norm, cap)
    rows = [_class_row(cls, t, offsets[offsets["class"] == cls]["offset"].dropna(), cap)
            for cls, t in table.groupby("class")] if not table.empty else []
    return AdditivityFit(cap, table, pd.DataFrame(rows, columns=_CLASS_COLUMNS))


_CONDITION_COLUMNS = ["class", "condition", "n_limbs", "perceived", "perceived_se", "predicted", "predicted_se",
                      "difference", "capped"]
_CLASS_COLUMNS = ["class", "capped", "n_conditions", "rho", "rho_ci_low", "rho_ci_high", "rho_p", "r_squared",
                  "slope", "slope_ci_low", "slope_ci_high", "intercept", "intercept_ci_low", "intercept_ci_high",
                  "C", "C_se", "C_ci_low", "C_ci_high", "C_participants", "C_participants_se",
                  "C_participants_ci_low", "C_participants_ci_high", "d_z", "n_participants"]


def _calculated_vs_perceived(means: pd.DataFrame, cap: bool) -> pd.DataFrame:
    rows = []
    for cls, m in means.groupby("class"):
        single = m[m["n_limbs"] == 1].set_index("condition")
        for r in m[(m["n_limbs"] >= 2) & (m["n_limbs"] < 99)].itertuples():
            if not all(ch in single.index for ch in r.condition):
                continue
            parts = single.loc[list(r.condition)]
            total = float(parts["mean"].sum())
            rows.append({"class": cls, "condition": r.condition, "n_limbs": r.n_limbs, "perceived": r.mean,
                         "perceived_se": r.se, "predicted": min(total, 1.0) if cap else total,
                         "predicted_se": float(np.sqrt((parts["se"] ** 2).sum(min_count=1))),
                         "difference": np.nan, "capped": cap})
    table = pd.DataFrame(rows, columns=_CONDITION_COLUMNS)
    table["difference"] = table["predicted"] - table["perceived"]
    return _in_condition_order(table)


def _class_row(cls, t: pd.DataFrame, participant_offsets: pd.Series, cap: bool) -> dict:
    row = {"class": cls, "capped": cap, "n_conditions": len(t)}
    row.update(_correlation(t["predicted"].to_numpy(), t["perceived"].to_numpy()))
    row.update(_regression(t["predicted"].to_numpy(), t["perceived"].to_numpy()))
    row.update(_mean_ci("C", t["difference"]))
    row.update(_mean_ci("C_participants", participant_offsets))
    sd = participant_offsets.std(ddof=1) if len(participant_offsets) > 1 else np.nan
    row["d_z"] = participant_offsets.mean() / sd if sd > 0 else np.nan
    row["n_participants"] = int(len(participant_offsets))
    return row


def _correlation(x, y) -> dict:
    """Pearson's rho, its p and the Fisher-z 95% CI (as R's cor.test)."""
    out = {"rho": np.nan, "rho_ci_low": np.nan, "rho_ci_high": np.nan, "rho_p": np.nan}
    if len(x) < 3 or np.ptp(x) == 0 or np.ptp(y) == 0:
        return out
    res = stats.pearsonr(x, y)
    out.update(rho=float(res.statistic), rho_p=float(res.pvalue))
    if len(x) > 3:
        z, half = np.arctanh(np.clip(res.statistic, -1 + 1e-15, 1 - 1e-15)), stats.norm.ppf(0.975) / np.sqrt(len(x) - 3)
        out.update(rho_ci_low=float(np.tanh(z - half)), rho_ci_high=float(np.tanh(z + half)))
    return out


def _regression(x, y) -> dict:
    """Ordinary least squares of y on x: R², slope and intercept with t 95% CIs."""
    keys = ("r_squared", "slope", "slope_ci_low", "slope_ci_high", "intercept", "intercept_ci_low",
            "intercept_ci_high")
    if len(x) < 2 or np.ptp(x) == 0:
        return dict.fromkeys(keys, np.nan)
    res = stats.linregress(x, y)
    out = dict.fromkeys(keys, np.nan)
    out.update(slope=float(res.slope), intercept=float(res.intercept))
    if len(x) > 2:
        tcrit = stats.t.ppf(0.975, len(x) - 2)
        out.update(r_squared=float(res.rvalue ** 2),
                   slope_ci_low=res.slope - tcrit * res.stderr, slope_ci_high=res.slope + tcrit * res.stderr,
                   intercept_ci_low=res.intercept - tcrit * res.intercept_stderr,
                   intercept_ci_high=res.intercept + tcrit * res.intercept_stderr)
    return out


def _mean_ci(name: str, values: pd.Series) -> dict:
    """``name`` (mean), ``name_se`` and the t 95% CI ``name_ci_low``/``name_ci_high``."""
    values = pd.Series(values, dtype=float).dropna()
    mean = values.mean() if len(values) else np.nan
    se = values.std(ddof=1) / np.sqrt(len(values)) if len(values) > 1 else np.nan
    half = stats.t.ppf(0.975, len(values) - 1) * se if len(values) > 1 else np.nan
    return {name: mean, f"{name}_se": se, f"{name}_ci_low": mean - half, f"{name}_ci_high": mean + half}


def _participant_offsets(norm: pd.DataFrame, cap: bool) -> pd.DataFrame:
    """Each participant's own offset per class: the mean over multi-limb conditions of
    (sum of their single-limb ratings, capped if ``cap``) - their rating."""
    out = []
    for (pid, cls), g in norm.dropna(subset=["normalized"]).groupby(["participant_id", "class"]):
        r = dict(zip(g["condition"], g["normalized"]))
        diffs = []
        for cond, value in r.items():
            if cond in SPECIAL or len(cond) < 2 or not all(ch in r for ch in cond):
                continue
            total = sum(r[ch] for ch in cond)
            diffs.append((min(total, 1.0) if cap else total) - value)
        out.append({"participant_id": pid, "class": cls, "offset": np.mean(diffs) if diffs else np.nan})
    return pd.DataFrame(out, columns=["participant_id", "class", "offset"])


def model_prediction(single_means: dict, combination: str, C: float) -> float:
    """Eq. 5.2 (with min): ``min(sum of single-limb ratings, 1) - C``.

    Parameters
    ----------
    single_means : dict of str to float
        Region letter -> its mean normalised single-region rating.
    combination : str
        The regions of the condition (``"HA"``).
    C : float
        The offset (mean of calculated minus perceived).

    Examples
    --------
    >>> model_prediction({"H": 0.3, "A": 0.5}, "HA", 0.1)
    0.7
    """
    return round(min(sum(single_means[r] for r in combination), 1.0) - C, 12)
