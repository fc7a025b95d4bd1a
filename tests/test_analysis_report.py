"""The analysis layer: reference values from R, hostile values escaped, pilots that do not
crash, export to SPSS, and plotting that leaves the caller's matplotlib alone.

Fast cases built from tidy CSVs (no stimulus build); the tests on session folders of a
built study are in test_additivity.py."""
from __future__ import annotations

import csv
import json
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest

from analysis.additivity import model as A
from analysis.additivity import stats as S
from analysis.additivity.report import analyse, analyze
from analysis.escaping import spreadsheet_cell
from analysis.export import additivity_export, style_export, write_export
from motion_core.errors import DataFileError, MotionFormatError, ParameterError
from studies.additivity.config import table_5_1
from studies.additivity.simulate import ObserverModel, simulate_ratings
from studies.cli import main

from .conftest import ROOT

REFERENCE_DATA = ROOT / "tests" / "data" / "additivity_reference_ratings.csv"
R_SCRIPT = ROOT / "tests" / "reference" / "additivity_r.R"
R_VALUES = ROOT / "tests" / "reference" / "additivity_r.csv"
HOSTILE_ID = "<script>alert(1)</script>"
HOSTILE_CLASS = '=HYPERLINK("http://example.invalid","x")'


def ratings_csv(path, n_participants, *, seed=0, rename=None):
    """A tidy ratings CSV of simulated observers (happy and sad, Table 5.1's conditions)."""
    df = simulate_ratings(ObserverModel(), ["happy", "sad"], table_5_1(), n_participants, np.random.default_rng(seed))
    for column, mapping in (rename or {}).items():
        df[column] = df[column].replace(mapping)
    df.to_csv(path, index=False)
    return path


# -- reference values from base R ------------------------------------------------------------
def r_values(path) -> dict:
    table = pd.read_csv(path)
    return {(r["class"], r["quantity"]): r["value"] for _, r in table.iterrows()}


def assert_matches_r(values: dict):
    norm = A.normalise(A.from_csv(REFERENCE_DATA).ratings)
    thesis = S.thesis_anovas(norm).set_index(["test", "class"])
    fit = A.additivity(norm).classes.set_index("class")
    for cls in ("happy", "sad"):
        one_way = thesis.loc[("one-way over limb conditions", cls)]
        # R: summary(aov(normalized ~ factor(condition)))
        assert one_way["F"] == pytest.approx(values[cls, "anova_F"], rel=1e-9)
        assert (one_way["df1"], one_way["df2"]) == (values[cls, "anova_df1"], values[cls, "anova_df2"])
        assert one_way["p"] == pytest.approx(values[cls, "anova_p"], rel=1e-6)
        # R: cor.test (Fisher-z CI), confint(lm(perceived ~ predicted)), t.test of the offsets
        for quantity in ("rho", "rho_ci_low", "rho_ci_high", "rho_p", "slope", "slope_ci_low", "slope_ci_high",
                         "intercept", "intercept_ci_low", "intercept_ci_high", "C", "C_ci_low", "C_ci_high",
                         "C_participants", "C_participants_ci_low", "C_participants_ci_high"):
            assert fit.loc[cls, quantity] == pytest.approx(values[cls, quantity], rel=1e-7, abs=1e-12), quantity


def test_additivity_agrees_with_the_stored_base_r_values():
    assert_matches_r(r_values(R_VALUES))


@pytest.mark.skipif(shutil.which("Rscript") is None, reason="Rscript not installed (scripts/setup.sh installs "
                                                           "r-base-core as root)")
def test_rscript_reproduces_the_stored_reference_values(tmp_path):
    out = tmp_path / "r.csv"
    subprocess.run(["Rscript", str(R_SCRIPT), str(REFERENCE_DATA), str(out)], check=True, capture_output=True,
                   timeout=120)
    fresh, stored = r_values(out), r_values(R_VALUES)
    assert fresh.keys() == stored.keys()
    assert all(fresh[k] == pytest.approx(stored[k], rel=1e-12) for k in stored)
    assert_matches_r(fresh)


# -- hostile values ------------------------------------------------------------------------
def test_values_from_data_are_escaped_in_html_and_defused_in_csv(tmp_path):
    path = ratings_csv(tmp_path / "r.csv", 4, rename={"participant_id": {"S0000": HOSTILE_ID},
                                                       "class": {"happy": HOSTILE_CLASS}})
    analyze(path, tmp_path / "report", csv=True)
    html = (tmp_path / "report" / "report.html").read_text(encoding="utf-8")
    assert HOSTILE_ID not in html and "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert HOSTILE_CLASS not in html and "=HYPERLINK(&quot;http://example.invalid&quot;,&quot;x&quot;)" in html
    assert "SIMULATED DATA" not in html              # a CSV is not known to be simulated
    cells = []
    for table in (tmp_path / "report").glob("*.csv"):
        with open(table, newline="", encoding="utf-8") as fh:
            cells += [c for row in csv.reader(fh) for c in row]
    assert "'" + HOSTILE_CLASS in cells and not any(c.startswith("=") for c in cells)
    summary = pd.read_csv(tmp_path / "report" / "additivity_summary.csv")
    assert summary["intercept"].dtype == float and (summary["intercept"] < 0).any()   # -0.3 stays a number


def test_spreadsheet_cells_are_prefixed_only_when_text():
    assert [spreadsheet_cell(v) for v in ("+1+2", "@SUM(A1)", "\tx", "\rx", "-2+3")] == [
        "'+1+2", "'@SUM(A1)", "'\tx", "'\rx", "'-2+3"]
    assert [spreadsheet_cell(v) for v in (-0.5, "-0.5", "happy", 3)] == [-0.5, "-0.5", "happy", 3]


def test_a_ratings_csv_error_is_a_data_file_error_not_a_motion_format_error(tmp_path):
    (tmp_path / "r.csv").write_text("participant_id,class,condition,rating\nP1,happy,H,lots\n")
    with pytest.raises(DataFileError, match="r.csv line 2: rating must be a number; got 'lots'") as info:
        A.from_csv(tmp_path / "r.csv")
    assert isinstance(info.value, ValueError) and not isinstance(info.value, MotionFormatError)


# -- pilots --------------------------------------------------------------------------------
def test_one_included_participant_gives_a_report_that_says_what_cannot_be_estimated(tmp_path):
    path = ratings_csv(tmp_path / "r.csv", 1)
    result = analyze(path, tmp_path / "report", csv=True)
    html = (tmp_path / "report" / "report.html").read_text(encoding="utf-8")
    assert "Only 1 participant(s) included (fewer than 10): a pilot." in html
    rm = result.repeated_measures.set_index(["test", "class"])
    assert rm.loc[("repeated-measures ANOVA (condition)", "sad"), "note"].startswith("not estimable: 1 participant")
    thesis = result.thesis_anova.set_index(["test", "class"])
    assert np.isnan(thesis.loc[("one-way over number of limbs", "happy"), "F"])
    assert "not estimable" in thesis.loc[("one-way over number of limbs", "happy"), "note"]
    assert np.isnan(result.fit.classes.set_index("class").loc["sad", "C_participants_ci_low"])


def test_no_participant_left_is_one_parameter_error():
    validation = pd.DataFrame({"participant_id": ["P1"], "sequence": ["sad"], "perceived": ["happy"]})
    ratings = pd.DataFrame({"participant_id": ["P1", "P1"], "class": ["sad", "sad"], "condition": ["H", "T"],
                            "rating": [1, 5]})
    with pytest.raises(ParameterError, match=r"no participant left to analyse: 1 with ratings, 1 excluded"):
        analyse(A.AdditivityData(validation, ratings))


# -- export --------------------------------------------------------------------------------
def test_sav_export_reads_back_equal_to_the_long_table_pivoted(tmp_path):
    import pyreadstat

    path = ratings_csv(tmp_path / "r.csv", 3)
    for fmt, name in (("long", "long.csv"), ("wide", "wide.csv"), ("sav", "data.sav")):
        assert main(["additivity", "export", str(path), "--csv", "-o", str(tmp_path / name), "--format", fmt]) == 0
    long = pd.read_csv(tmp_path / "long.csv", dtype={"participant_id": str})
    expected = long.pivot_table(index="participant_id", columns=["class", "condition"], values="normalized")
    sav, meta = pyreadstat.read_sav(tmp_path / "data.sav")
    sav = sav.set_index("participant_id")
    for (cls, cond), column in expected.items():
        np.testing.assert_allclose(sav[f"{cls}_{cond}"].to_numpy(), column.to_numpy(), err_msg=f"{cls} {cond}")
    assert meta.column_names_to_labels["sad_HT"] == "sad, HT: normalized rating (Etemad 2014, Eq. 5.1)"
    assert meta.variable_value_labels["included"] == {1.0: "included", 0.0: "excluded (failed validation)"}
    wide = pd.read_csv(tmp_path / "wide.csv").set_index("participant_id")
    np.testing.assert_allclose(wide[sav.columns].to_numpy(dtype=float), sav.to_numpy(dtype=float))
    assert main(["additivity", "export", str(path), "--csv", "-o", str(tmp_path / "data.sav"), "--format",
                 "sav"]) == 2                                                  # nothing is overwritten


def test_style_export_wide_is_the_mean_per_cell(tmp_path):
    import pyreadstat

    rows = [{"participant_id": p, "block": "ratings", "question_type": "rating", "stimulus_id": f"s{k}",
             "class": "sad", "condition": "k4_w0.7", "response": str(r)}
            for p, answers in (("P001", (3, 5)), ("P002", (6, 6))) for k, r in enumerate(answers)]
    rows += [{"participant_id": p, "block": "recognition", "question_type": "choice", "stimulus_id": "t1",
              "class": "sad", "condition": "translated", "response": answer}
             for p, answer in (("P001", "sad"), ("P002", "happy"))]
    export = style_export(pd.DataFrame(rows))
    write_export(export, tmp_path / "s.sav", "sav")
    sav, meta = pyreadstat.read_sav(tmp_path / "s.sav")
    assert sav["ratings_sad_k4_w0_7"].tolist() == [4.0, 6.0]                   # hand: mean of 3 and 5
    assert sav["recognition_sad_translated"].tolist() == [1.0, 0.0]           # proportion correct
    assert meta.column_names_to_labels["recognition_sad_translated"] == (
        "recognition, sad, translated: proportion correct")


def test_export_checks_its_format(tmp_path):
    data = A.from_csv(ratings_csv(tmp_path / "r.csv", 1))
    with pytest.raises(ParameterError, match="format must be one of 'long', 'wide', 'sav'; got 'xlsx'"):
        write_export(additivity_export(data, excluded={}), tmp_path / "x", "xlsx")


# -- plotting ------------------------------------------------------------------------------
def test_report_figures_leave_the_callers_backend_and_rcparams_alone(tmp_path):
    import matplotlib

    from analysis.plotting import report_style, save_figure

    before, grid = matplotlib.get_backend(), matplotlib.rcParams["axes.grid"]
    matplotlib.use("svg")
    try:
        with report_style() as plt:
            assert matplotlib.get_backend() == "agg"
            fig, ax = plt.subplots()
            name = save_figure(fig, tmp_path, "f", synthetic=True)
        assert matplotlib.get_backend() == "svg" and matplotlib.rcParams["axes.grid"] == grid
    finally:
        matplotlib.use(before)
    assert name == "f.png" and "SIMULATED data" in (tmp_path / "f.svg").read_text()


def test_sidecars_document_every_column(tmp_path):
    analyze(ratings_csv(tmp_path / "r.csv", 3), tmp_path / "report", csv=True)
    for table in (tmp_path / "report").glob("*.csv"):
        sidecar = json.loads(table.with_suffix(".json").read_text())
        header = pd.read_csv(table, nrows=0).columns
        assert sidecar["synthetic"] is False and list(sidecar["columns"]) == list(header), table.name
        assert all(c["description"] for c in sidecar["columns"].values())
