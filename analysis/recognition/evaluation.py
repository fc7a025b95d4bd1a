"""Tables of the recognition evaluation (Etemad 2014, 8.6, Table 8.1).

Long-format in, tidy out:

* :func:`predictions_frame` - the records of :func:`motion_core.recognition.evaluate`
  as a DataFrame (one row per test prediction: protocol, problem, classifier,
  parameter, fold, cycle, take, true, predicted, correct);
* :func:`accuracy` - percent correct per protocol, problem, classifier and parameter;
* :func:`table_8_1` - Table 8.1's layout for one protocol: a row per classifier and
  parameter plus a per-classifier "Average" row, a column per theme plus "Average",
  cells "mean ± SD" (SD with ddof = 1, over themes along a row, over parameters down a
  column, over all cells in the corner, as the thesis's averages read);
* :func:`theme_anova` - per classifier family with several parameters, the one-way
  ANOVA of theme (the thesis's F(5, 18) for 6 themes x 4 parameters) and of the
  parameter (its F(3, 20)), with pingouin, checked against SciPy;
* :func:`confusion` - proportions of predicted classes per true class.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.confusion import confusion_table
from motion_core.errors import ParameterError
from motion_core.infrastructure.docs import fill_doc

#: Table 8.1's averages in the thesis (percent, mean ± SD).
THESIS_AVERAGES = {"KNN": (85.8, 10.0), "SVM": (76.1, 14.2), "RBFNN": (93.5, 4.0)}
FAMILIES = ("KNN", "SVM", "RBFNN")


def predictions_frame(records) -> pd.DataFrame:
    """One row per test prediction, with ``correct`` (bool).

    Parameters
    ----------
    records : iterable of dict
        The test predictions of every fold (``protocol``, ``problem``, ``classifier``,
        ``parameter``, ``true``, ``predicted``, ...).

    Raises
    ------
    ParameterError
        If there is none (no fold ran).
    """
    df = pd.DataFrame.from_records(list(records))
    if df.empty:
        raise ParameterError("no predictions to analyse (no folds ran)")
    df["correct"] = df["true"] == df["predicted"]
    return df


@fill_doc
def accuracy(pred: pd.DataFrame) -> pd.DataFrame:
    """protocol, problem, classifier, parameter, accuracy (percent), n (test cycles).

    Parameters
    ----------
    %(pred_recognition)s
    """
    g = pred.groupby(["protocol", "problem", "classifier", "parameter"], sort=False)["correct"]
    return pd.DataFrame({"accuracy": 100 * g.mean(), "n": g.count()}).reset_index()


def _cell(values) -> str:
    values = np.asarray(values, float)
    if len(values) < 2:
        return f"{values.mean():.1f}"
    return f"{values.mean():.1f} ± {values.std(ddof=1):.1f}"


@fill_doc
def table_8_1(acc: pd.DataFrame, protocol: str, themes) -> pd.DataFrame:
    """Table 8.1 for one protocol (binary problems): index (classifier, parameter),
    columns the themes and "Average", string cells.

    Parameters
    ----------
    %(acc_recognition)s
    protocol : str
        The protocol whose table this is (a value of ``acc["protocol"]``).
    %(themes_recognition)s
    """
    d = acc[(acc["protocol"] == protocol) & (acc["problem"].isin(themes))]
    if d.empty:
        raise ParameterError(f"no binary results for protocol {protocol!r}")
    wide = d.pivot_table(index=["classifier", "parameter"], columns="problem", values="accuracy", sort=False)
    wide = wide[list(themes)]
    rows = []
    for family in [f for f in FAMILIES if f in wide.index.get_level_values(0)]:
        block = wide.loc[family]
        for parameter, r in block.iterrows():
            rows.append(((family, parameter), {**{t: f"{r[t]:.1f}" for t in themes}, "Average": _cell(r.values)}))
        if len(block) > 1:
            rows.append(((family, "Average"), {**{t: _cell(block[t]) for t in themes},
                                               "Average": _cell(block.values.ravel())}))
    index = pd.MultiIndex.from_tuples([k for k, _ in rows], names=["classifier", "parameter"])
    return pd.DataFrame([v for _, v in rows], index=index)


@fill_doc
def family_summary(acc: pd.DataFrame, themes) -> pd.DataFrame:
    """Per protocol and classifier family: mean and SD (ddof = 1) of the binary
    accuracies over parameters and themes, beside the thesis's.

    Parameters
    ----------
    %(acc_recognition)s
    %(themes_recognition)s
    """
    d = acc[acc["problem"].isin(themes)]
    out = d.groupby(["protocol", "classifier"], sort=False)["accuracy"].agg(["mean", "std", "count"]).reset_index()
    out["thesis_mean"] = out["classifier"].map(lambda f: THESIS_AVERAGES.get(f, (np.nan, np.nan))[0])
    out["thesis_sd"] = out["classifier"].map(lambda f: THESIS_AVERAGES.get(f, (np.nan, np.nan))[1])
    return out.rename(columns={"std": "sd", "count": "cells"})


@fill_doc
def theme_anova(acc: pd.DataFrame, themes) -> pd.DataFrame:
    """One-way ANOVAs per protocol and family: factor ``theme`` (cells grouped by theme)
    and ``parameter`` (grouped by parameter). Columns: protocol, classifier, factor, F,
    df1, df2, p. F is NaN where every cell is equal (e.g. all 100%%).

    Parameters
    ----------
    %(acc_recognition)s
    %(themes_recognition)s
    """
    import pingouin as pg
    from scipy import stats

    rows = []
    d = acc[acc["problem"].isin(themes)].rename(columns={"problem": "theme"})
    for (protocol, family), g in d.groupby(["protocol", "classifier"], sort=False):
        if g["parameter"].nunique() < 2:
            continue
        for factor in ("theme", "parameter"):
            groups = [x["accuracy"].to_numpy() for _, x in g.groupby(factor, sort=False)]
            df1, df2 = len(groups) - 1, len(g) - len(groups)
            if np.ptp(g["accuracy"]) == 0:
                rows.append({"protocol": protocol, "classifier": family, "factor": factor, "F": np.nan,
                             "df1": df1, "df2": df2, "p": np.nan})
                continue
            table = pg.anova(data=g, dv="accuracy", between=factor, detailed=True)
            F, p = float(table["F"].iloc[0]), float(table["p_unc" if "p_unc" in table else "p-unc"].iloc[0])
            check = stats.f_oneway(*groups)
            if not np.isclose(F, check.statistic, rtol=1e-6, equal_nan=True):
                raise RuntimeError(f"pingouin and SciPy disagree on the {factor} ANOVA of {family}: {F} vs "
                                   f"{check.statistic}")
            rows.append({"protocol": protocol, "classifier": family, "factor": factor, "F": F, "df1": df1,
                         "df2": df2, "p": p})
    return pd.DataFrame(rows, columns=["protocol", "classifier", "factor", "F", "df1", "df2", "p"])


@fill_doc
def confusion(pred: pd.DataFrame, classes=None) -> pd.DataFrame:
    """Proportion of each predicted class per true class (rows sum to 1), with ``n``;
    rows and columns in ``classes`` order when given.

    Parameters
    ----------
    %(pred_recognition)s
    classes : sequence of str, optional
        The order of rows and columns; classes never predicted get zero columns. The
        order of the data by default.
    """
    return confusion_table(pred["true"], pred["predicted"], rows=classes, columns=classes)


@fill_doc
def confusion_long(pred: pd.DataFrame) -> pd.DataFrame:
    """Every confusion matrix as one tidy table: protocol, problem, classifier,
    parameter, true, predicted, count, proportion.

    Parameters
    ----------
    %(pred_recognition)s
    """
    keys = ["protocol", "problem", "classifier", "parameter"]
    counts = pred.groupby(keys + ["true", "predicted"], sort=False).size().rename("count").reset_index()
    counts["proportion"] = counts["count"] / counts.groupby(keys + ["true"])["count"].transform("sum")
    return counts
