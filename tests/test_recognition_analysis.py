"""Table 8.1 and its ANOVAs, checked against the thesis's own numbers."""
import numpy as np
import pandas as pd
import pytest
from scipy import stats

from analysis.recognition.evaluation import (accuracy, confusion, family_summary, predictions_frame, table_8_1,
                                  theme_anova)

THEMES = ["Happy", "Sad", "Young", "Old", "Energetic", "Tired"]
# Etemad 2014, Table 8.1: the cells per classifier and parameter
THESIS_CELLS = {
    "KNN": {"Euclidean": [75.0, 81.2, 86.7, 93.3, 93.3, 93.3], "City block": [68.7, 75.0, 93.3, 86.6, 93.3, 100.0],
            "Cosine": [68.7, 75.0, 86.7, 93.3, 86.7, 93.3], "Correlation": [68.7, 75.0, 86.7, 93.3, 93.3, 100.0]},
    "SVM": {"Linear": [62.5, 62.5, 93.3, 80.0, 86.7, 86.7], "Quadratic": [68.7, 75.0, 86.7, 100.0, 93.3, 86.7],
            "Cubic": [68.7, 68.7, 80.0, 100.0, 80.0, 80.0], "GRBF": [56.2, 50.0, 80.0, 60.0, 60.0, 60.0]},
    "RBFNN": {"Gaussian": [87.5, 93.8, 93.3, 93.3, 100.0, 93.3]},
}


@pytest.fixture(scope="module")
def thesis_accuracy():
    return pd.DataFrame([{"protocol": "thesis", "problem": t, "classifier": f, "parameter": p, "accuracy": a, "n": 30}
                         for f, params in THESIS_CELLS.items() for p, cells in params.items()
                         for t, a in zip(THEMES, cells)])


def test_table_8_1_averages_match_the_thesis(thesis_accuracy):
    table = table_8_1(thesis_accuracy, "thesis", THEMES)
    # the thesis: KNN 85.8 ± 10.0, SVM 76.1 ± 14.2, RBFNN 93.5 ± 4.0 (8.6)
    assert table.loc[("KNN", "Average"), "Average"] == "85.8 ± 10.0"
    assert table.loc[("SVM", "Average"), "Average"] == "76.1 ± 14.2"
    assert table.loc[("RBFNN", "Gaussian"), "Average"] == "93.5 ± 4.0"
    assert table.loc[("KNN", "Euclidean"), "Average"] == "87.1 ± 7.7"
    assert table.loc[("SVM", "Average"), "Old"] == "85.0 ± 19.1"
    summary = family_summary(thesis_accuracy, THEMES).set_index("classifier")
    assert summary.loc["SVM", "mean"] == pytest.approx(76.1, abs=0.05)
    assert summary.loc["SVM", "thesis_sd"] == 14.2


def test_one_way_anovas_match_the_thesis_and_scipy(thesis_accuracy):
    anova = theme_anova(thesis_accuracy, THEMES).set_index(["classifier", "factor"])
    # the thesis: KNN theme F(5,18) = 36.9, objective function F(3,20) = 0.1;
    # SVM theme F(5,18) = 2.44, kernel F(3,20) = 4.83
    assert anova.loc[("KNN", "theme"), ["df1", "df2"]].tolist() == [5, 18]
    assert anova.loc[("KNN", "theme"), "F"] == pytest.approx(36.9, abs=0.05)
    assert anova.loc[("KNN", "parameter"), "F"] == pytest.approx(0.1, abs=0.05)
    assert anova.loc[("SVM", "theme"), "F"] == pytest.approx(2.44, abs=0.005)
    assert anova.loc[("SVM", "parameter"), "F"] == pytest.approx(4.83, abs=0.005)
    svm = THESIS_CELLS["SVM"]
    assert anova.loc[("SVM", "parameter"), "p"] == pytest.approx(stats.f_oneway(*svm.values()).pvalue)
    assert ("RBFNN", "theme") not in anova.index   # one parameter: no ANOVA


def test_accuracy_and_confusion_from_predictions():
    records = [{"protocol": "grouped", "problem": "multiclass", "classifier": "KNN", "parameter": "Cosine",
                "fold": 0, "cycle": k, "take": "t", "true": true, "predicted": pred}
               for k, (true, pred) in enumerate([("neutral", "neutral"), ("neutral", "sad"), ("sad", "sad"),
                                                 ("sad", "sad")])]
    pred = predictions_frame(records)
    assert accuracy(pred)["accuracy"].tolist() == [75.0]
    table = confusion(pred, ["neutral", "sad", "happy"])
    assert table.loc["neutral", ["neutral", "sad", "happy"]].tolist() == [0.5, 0.5, 0.0]
    assert table["n"].tolist() == [2, 2]
    assert np.allclose(table.drop(columns="n").sum(axis=1), 1.0)
