"""The perception study of translated walks (Etemad 2014, Table 8.2): built on the SYNTHETIC
walker, answered by simulated observers whose rates the analysis recovers, a real
PsychoPy session of its recognition blocks, and its CLI actions with one bad input each."""
from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import stats

from analysis.recognition.perception import answer_kinds, block_choices, block_confusion, perception_rates
from analysis.recognition.perception_report import compute_translation_perception
from analysis.reporting import report_analysis
from analysis.sessions import load_sessions
from motion_core.errors import ConfigError
from motion_core.recognition import load_model
from studies.building import BuildError
from studies.cli import main
from studies.config import load_study
from studies.recognition.build import build_recognition_study
from studies.recognition.config import RecognitionStudy
from studies.recognition.simulate import TranslationObserver, autopilot_plan, simulate_translation_sessions

from .autopilot_helpers import need_display, run_with_autopilot
from .conftest import ROOT

CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())


def walker(style, actors=2, trials=1):
    return {"walker": {"style": style, "actors": actors, "trials": trials, "cycles": 4, "fps": 30}}


def spec(**changes):
    return {"study": "translated", "seed": 4, "neutral": walker("neutral", trials=2), "cycles_per_class": 6,
            "styles": {"happy": walker("happy"), "sad": walker("sad"), "tired": walker("tired")}, "targets": 1,
            "originals": 1, "display": {"width": 160, "height": 120}, "consent_values": CONSENT, **changes}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    folder = tmp_path_factory.mktemp("table82")
    (folder / "s.yaml").write_text(yaml.safe_dump(spec()))
    study = RecognitionStudy.load(folder / "s.yaml", "recognition study")
    return folder / "built", build_recognition_study(study, folder / "built", progress=False)


@pytest.fixture(scope="module")
def simulated(built, tmp_path_factory):
    """40 simulated participants with known rates (not the defaults, so recovery is not
    a coincidence of defaults)."""
    observer = TranslationObserver(rates={"happy": (0.6, 0.3), "sad": (0.85, 0.05), "tired": (0.5, 0.2)},
                                   p_original=0.95, p_neutral=0.7)
    data = tmp_path_factory.mktemp("sim") / "data"
    simulate_translation_sessions(built[0] / "study.yaml", 40, data, model=observer, seed=3)
    return data, observer


def test_build_is_the_table_8_2_design(built):
    out, report = built
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["synthetic"] is True and all(s["synthetic"] for s in manifest["stimuli"])
    assert report["stimuli"] == len(manifest["stimuli"]) == 1 + 3 * (1 + 1)
    study = load_study(out / "study.yaml")
    blocks = {b.name: b for b in study.blocks}
    # styles grouped with their opposites; tired's opposite (energetic) is a choice, not a style
    assert blocks["happysad"].choices == ["happy", "sad", "neutral"]
    assert blocks["tiredenergetic"].choices == ["tired", "energetic", "neutral"]
    assert {(s.cls, s.condition) for s in blocks["happysad"].stimuli} == {
        ("happy", "translated"), ("happy", "original"), ("sad", "translated"), ("sad", "original"),
        ("neutral", "neutral")}
    # the translated neutral walk was held out: the model never saw its take
    model = load_model(out / "model")
    assert model.facts["counts"]["neutral"]["takes"] == 4 - 1 and "actor2_trial02" in report["targets"][0]
    assert not any("neutral_actor2_trial02" in s for s in model.facts["sources"])
    # the translations move the gait the style's way (sad looks down, takes shorter steps)
    measures = pd.DataFrame(report["measures"]).groupby(["style", "kind"]).mean(numeric_only=True)
    assert measures.loc[("sad", "translated"), "head_pitch_deg"] > measures.loc[("neutral", "neutral"),
                                                                                "head_pitch_deg"] + 5
    assert measures.loc[("sad", "translated"), "stride_pct"] < measures.loc[("neutral", "neutral"), "stride_pct"]
    checks = [c for c in report["checks"] if c["condition"] == "translated"]
    assert all(0 < c["largest_change_deg"] < 90 for c in checks)
    assert sum(c["classified_as"] == c["class"] for c in checks) >= 2
    assert "Machine check" in (out / "build_report.md").read_text()
    with pytest.raises(BuildError, match="already holds a built study"):
        build_recognition_study(RecognitionStudy.load(out.parent / "s.yaml", "x"), out, progress=False)


@pytest.mark.parametrize("change, message", [
    ({"styles": {"proud": walker("happy")}}, "opposites: give the opposite of 'proud'"),
    ({"opposites": {"angry": "calm"}}, "opposites.angry: is not one of the styles"),
    ({"opposites": {"happy": "tired"}}, "'happy' has the opposite 'tired', whose opposite is 'energetic'"),
    ({"opposites": {"happy": "neutral"}}, "must be another theme than 'happy' and 'neutral'"),
    ({"targets": 0}, "targets: Input should be greater than or equal to 1; got 0"),
])
def test_config_errors_name_the_key(change, message):
    with pytest.raises(ConfigError, match=message):
        RecognitionStudy.from_mapping(spec(**change))


def test_holding_out_every_neutral_walk_is_refused(tmp_path):
    study = RecognitionStudy.from_mapping(spec(targets=4))
    with pytest.raises(BuildError, match="neutral: 4 walk.*leaves none to train on"):
        build_recognition_study(study, tmp_path / "b", progress=False)


def test_simulated_rates_are_recovered(simulated):
    data, observer = simulated
    kinds = answer_kinds(load_sessions(data))
    rates = perception_rates(kinds).set_index(["condition", "theme"])
    for theme, (named, neutral) in observer.rates.items():
        row = rates.loc[("translated", theme)]
        n = int(row["n"])
        assert n == 40 and row["opposite"] == {"happy": "sad", "sad": "happy", "tired": "energetic"}[theme]
        # the observer's rate lies well inside the binomial spread of what was recovered
        assert stats.binomtest(round(row["recognised"] * n / 100), n, named).pvalue > 0.001
        assert stats.binomtest(round(row["neutral_named"] * n / 100), n, neutral).pvalue > 0.001
        assert row["recognised"] + row["neutral_named"] + row["opposite_named"] == pytest.approx(100)
    # independent references: the binomial p by hand from the distribution (two-sided:
    # outcomes no more likely than the one seen), pingouin's t-test, Clopper-Pearson from
    # statsmodels
    import pingouin as pg
    from statsmodels.stats.proportion import proportion_confint

    row = rates.loc[("translated", "sad")]
    k, n = round(row["recognised"] * 40 / 100), 40
    pmf = stats.binom.pmf(np.arange(n + 1), n, 1 / 3)
    assert row["p_binomial"] == pytest.approx(pmf[pmf <= pmf[k] * (1 + 1e-7)].sum(), rel=1e-6)
    low, high = proportion_confint(k, n, method="beta")
    assert (row["recognised_ci_low"], row["recognised_ci_high"]) == pytest.approx((100 * low, 100 * high))
    sad = kinds[(kinds["class"] == "sad") & (kinds["condition"] == "translated")]
    per_person = 100 * (sad["answer"] == "theme").groupby(sad["participant_id"]).mean()
    ref = pg.ttest(per_person, 100 / 3)
    assert row["t"] == pytest.approx(float(ref["T"].iloc[0])) and row["p"] == pytest.approx(float(ref["p_val"].iloc[0]))
    # neutral walks: named neutral at the observer's rate; rows of a block's table sum to 1
    table = block_confusion(kinds, "happysad")
    assert list(table.columns) == ["class", "condition", "happy", "sad", "neutral", "n"]
    assert np.allclose(table[["happy", "sad", "neutral"]].sum(axis=1), 1.0)
    neutral = table[table["class"] == "neutral"].iloc[0]
    assert stats.binomtest(round(neutral["neutral"] * neutral["n"]), int(neutral["n"]), 0.7).pvalue > 0.001


def test_block_choices_come_from_the_answer_keys():
    rows = pd.DataFrame({"class": ["tired", "tired", "neutral"], "response": ["energetic", "neutral", "tired"],
                         "response_key": ["2", "3", "1"]})
    assert block_choices(rows) == ["tired", "energetic", "neutral"]


def test_report_and_export(simulated, tmp_path, capsys):
    data, _ = simulated
    result = report_analysis(data, tmp_path / "report", compute_translation_perception)
    assert result.sample.n_included == 40 and not result.notes
    page = (tmp_path / "report" / "report.html").read_text()
    assert "SIMULATED DATA" in page and "Named the opposite" in page and "Methods (paragraph to paste)" in page
    csv = pd.read_csv(tmp_path / "report" / "table_8_2_rates.csv")
    assert csv.columns[0] == "theme" and len(csv) == 6          # no index column; 3 styles x 2 kinds of walk
    sidecar = json.loads((tmp_path / "report" / "table_8_2_rates.json").read_text())
    assert sidecar["synthetic"] is True and sidecar["columns"]["p_holm"]["header"] == "p (Holm)"
    for name in ("figure_table_8_2.png", "table_8_2_happysad.png", "table_8_2_tiredenergetic.csv"):
        assert (tmp_path / "report" / name).is_file()
    assert main(["recognition", "export", str(data), "-o", str(tmp_path / "x.csv")]) == 0
    long = pd.read_csv(tmp_path / "x.csv")
    assert set(long["answer"]) <= {"theme", "neutral", "opposite", "style"} and len(long) == 40 * 8
    assert "(long: 320 answers of 40 participants)" in capsys.readouterr().out


def _one_line_error(capsys, argv, fragment):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and fragment in err, err


def test_cli_actions_refuse_bad_input(built, simulated, tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(spec(folds=3)))
    _one_line_error(capsys, ["recognition", "build", str(bad), "-o", str(tmp_path / "b")],
                    "(top level): unknown key 'folds'; allowed: classifier")
    (tmp_path / "empty").mkdir()
    _one_line_error(capsys, ["recognition", "run", str(tmp_path / "empty"), "--participant", "P001"], "study.yaml")
    _one_line_error(capsys, ["recognition", "simulate", str(built[0]), "-o", str(tmp_path / "d"), "--participants",
                             "0"], "participants must be")
    _one_line_error(capsys, ["recognition", "analyze", str(tmp_path / "empty"), "-o", str(tmp_path / "r")],
                    "no session files")
    (tmp_path / "taken.csv").write_text("x\n")
    _one_line_error(capsys, ["recognition", "export", str(simulated[0]), "-o", str(tmp_path / "taken.csv")],
                    "exists; choose another file or pass --overwrite")


@pytest.mark.slow
def test_recognition_blocks_in_the_real_psychopy_window(built, tmp_path):
    need_display()
    out, _ = built
    plan = autopilot_plan(TranslationObserver(), out / "study.yaml", "P001", seed=1)
    run_with_autopilot("recognition", out, tmp_path / "data", plan, "P001", tmp_path)
    rows = load_sessions(tmp_path / "data")
    assert len(rows) == 5 + 3 and set(rows["block"]) == {"happysad", "tiredenergetic"}
    study = load_study(out / "study.yaml")
    for r in rows.itertuples():   # every answer is the choice the plan's key names in that block
        key = plan["responses"][str(r.trial_index)]
        assert r.response == study.block(r.block).choices[int(key) - 1]
    kinds = answer_kinds(rows)
    assert set(kinds["opposite"].dropna()) <= {"happy", "sad", "energetic"}
    report_analysis(tmp_path / "data", tmp_path / "report", compute_translation_perception)   # a real session
    page = (tmp_path / "report" / "report.html").read_text()
    assert "Display timing" in page and "SIMULATED DATA" not in page
