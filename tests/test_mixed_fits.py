"""Mixed models that converge where the data allow (issue 20): a 25-participant ratings
file on which statsmodels' default fit did not converge for either class now gets a fit
from another optimizer or a simpler random-effects structure; the report names the
structure and optimizer used and lists the attempts that did not converge; the fit
agrees with lme4's on the same data; a fit that is not confirmed is never used.

tests/data/additivity_mixed_ratings.csv and the lme4 values beside their R script are
described in tests/reference/additivity_lme4.R."""
from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest

from analysis.additivity import model as A
from analysis.additivity import stats as S
from analysis import mixed

from .conftest import ROOT, run_cli

RATINGS = ROOT / "tests" / "data" / "additivity_mixed_ratings.csv"
LME4_SCRIPT = ROOT / "tests" / "reference" / "additivity_lme4.R"
LME4_VALUES = ROOT / "tests" / "reference" / "additivity_lme4.csv"
UNCORRELATED = "intercept and slope of the number of regions, uncorrelated"
LME4_STRUCTURE = {"intercept and slope of the number of regions, correlated": "correlated",
                  UNCORRELATED: "uncorrelated", "intercept only": "intercept only"}
TOLERANCE = 1e-3   # log-likelihoods and fixed effects, statsmodels against lme4


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    folder = tmp_path_factory.mktemp("mixed")
    ratings = folder / RATINGS.name   # a copy: the report is registered beside the CSV, not in tests/data
    ratings.write_bytes(RATINGS.read_bytes())
    out = folder / "report"
    proc = run_cli("additivity", "analyze", "--csv", ratings, "-o", out)
    assert proc.returncode == 0, proc.stderr
    return out


@pytest.fixture(scope="module")
def fits():
    """The statsmodels fits of each class, as the analysis makes them."""
    limbs = A.limb_conditions(A.normalise(A.from_csv(RATINGS).ratings))
    return {cls: mixed.fit_models(S.MIXED_MODELS, S.complete_cases(d), "participant_id", "n_limbs",
                                  "the number of regions") for cls, d in limbs.groupby("class")}


def lme4_values(path) -> dict:
    table = pd.read_csv(path)
    return {(r["class"], r["structure"], r["model"], r["quantity"]): r["value"] for _, r in table.iterrows()}


def test_the_25_participant_file_gets_converged_mixed_models_named_in_the_report(report):
    rm = pd.read_csv(report / "anova_repeated_measures.csv")
    rows = rm[rm["test"] == S.MIXED_TEST].set_index("class")
    assert list(rows.index) == ["happy", "sad"]
    for cls, row in rows.iterrows():
        assert row["converged"], (cls, row["note"])
        assert row["random_effects"] == UNCORRELATED
        assert row["optimizer"].startswith("condition: ") and "; intercept only: " in row["optimizer"]
        assert row["chi2"] > 0 and 0 <= row["p"] < 1e-10 and 0 < row["effect_size"] < 1
    html = (report / "report.html").read_text(encoding="utf-8")
    assert "did not converge: not used for inference" not in html
    assert UNCORRELATED in html and "Mixed-model fits that did not converge (not used)" in html
    attempts = pd.read_csv(report / "mixed_model_attempts.csv")
    failed = attempts[~attempts["converged"]]
    # the correlated structure was tried first and given up, with a reason for every failed fit
    assert set(failed["structure"]) >= {"intercept and slope of the number of regions, correlated"}
    assert failed["outcome"].str.contains("did not converge|no two optimizers agree").all()
    assert set(attempts["optimizer"]) - {"all"} <= set(mixed.OPTIMIZERS)
    for outcome in failed["outcome"]:
        assert outcome.split(" (")[0] in html or outcome in html


def test_the_fits_used_agree_with_lme4(fits):
    values = lme4_values(LME4_VALUES)
    for cls, fit in fits.items():
        structure = LME4_STRUCTURE[fit.structure.name]
        for model, result in fit.fits.items():
            assert result.llf == pytest.approx(values[cls, structure, model, "logLik"], abs=TOLERANCE), (cls, model)
            for name, value in result.fe_params.items():
                assert value == pytest.approx(values[cls, structure, model, name], abs=TOLERANCE), (cls, model, name)
        # the likelihood-ratio statistic the report gives is lme4's
        chi2 = 2 * (values[cls, structure, "condition", "logLik"] - values[cls, structure, "intercept only", "logLik"])
        assert 2 * (fit.fits["condition"].llf - fit.fits["intercept only"].llf) == pytest.approx(chi2, abs=2 * TOLERANCE)


@pytest.mark.skipif(shutil.which("Rscript") is None or subprocess.run(
    ["Rscript", "-e", "library(lme4)"], capture_output=True).returncode != 0,
    reason="lme4 not installed (scripts/setup.sh installs r-cran-lme4 as root)")
def test_rscript_reproduces_the_stored_lme4_values(tmp_path):
    out = tmp_path / "lme4.csv"
    subprocess.run(["Rscript", str(LME4_SCRIPT), str(RATINGS), str(out)], check=True, capture_output=True, timeout=300)
    fresh, stored = lme4_values(out), lme4_values(LME4_VALUES)
    assert fresh.keys() == stored.keys()
    assert all(fresh[k] == pytest.approx(stored[k], rel=1e-6, abs=1e-9) for k in stored)


def test_a_fit_no_second_optimizer_confirms_is_never_used(monkeypatch):
    """With one optimizer nothing can be confirmed: the row says so and gives no test."""
    monkeypatch.setattr(mixed, "OPTIMIZERS", ("lbfgs",))
    norm = A.normalise(A.from_csv(RATINGS).ratings)
    attempts = []
    row = S.repeated_measures(norm[norm["class"] == "sad"], attempts).iloc[1]
    assert row["test"] == S.MIXED_TEST and not row["converged"]
    assert np.isnan(row["chi2"]) and np.isnan(row["p"]) and np.isnan(row["effect_size"])
    assert row["note"].startswith("did not converge with any optimizer (lbfgs) or random-effects structure")
    assert {a["structure"] for a in attempts} == {s.name for s in mixed.structures("n_limbs", "the number of regions")}


def test_an_infinite_log_likelihood_is_not_a_converged_fit():
    """L-BFGS reports convergence on the happy intercept-only model with a singular
    covariance and an infinite log-likelihood (statsmodels 0.15): that is not a fit."""
    limbs = A.limb_conditions(A.normalise(A.from_csv(RATINGS).ratings))
    d = S.complete_cases(limbs[limbs["class"] == "happy"])
    result, outcome = mixed.fit_one("normalized ~ 1", d, "participant_id", mixed.structures("n_limbs", "x")[2], "lbfgs")
    assert result is None and outcome.startswith("did not converge"), outcome
