"""The style studies: build from YAML, simulated participants, analysis that recovers the
known effects, and a real PsychoPy session with the bipolar -7..+7 scale."""
from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import stats

from analysis.sessions import load_sessions
from analysis.style.tables import confusion, inversion_summary, synthesis_ratings, weight_feature_anova
from analysis.reporting import report_analysis
from analysis.style.report import compute_style
from motion_core.errors import ParameterError
from motion_core.style import RBF, Feature, FeatureSet, load_feature_set
from studies.building import BuildError
from studies.config import load_study
from studies.style.build import build_style_study
from studies.style.config import StyleConfigError, load_style_study, validate_style_study
from studies.style.simulate import StyleObserver, autopilot_plan, parse_condition, simulate_style_sessions

from .autopilot_helpers import need_display, run_with_autopilot
from .conftest import ROOT, requires_bandai

CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())
WALKER = {"walker": {"style": "neutral", "actors": 2, "trials": 1, "cycles": 4}}


def synthesis_spec(**changes):
    return {"study": "stylesynth", "design": "synthesis", "seed": 2, "cycles_per_class": 4, "neutral": WALKER,
            "themes": ["happy", "sad"], "k": [1, 4], "w": [0.7, 1.3], "inversion_w": -0.7,
            "display": {"width": 160, "height": 120}, "consent_values": CONSENT, **changes}


@pytest.fixture(scope="module")
def synthesis(tmp_path_factory):
    folder = tmp_path_factory.mktemp("synth")
    (folder / "s.yaml").write_text(yaml.safe_dump(synthesis_spec()))
    report = build_style_study(load_style_study(folder / "s.yaml"), folder / "built", progress=False)
    return folder / "built", report


@pytest.fixture(scope="module")
def translation(tmp_path_factory):
    folder = tmp_path_factory.mktemp("trans")
    spec = {"study": "styletrans", "design": "translation", "seed": 1, "neutral": WALKER,
            "styles": {"sad": {"walker": {"style": "sad", "actors": 1, "trials": 1, "cycles": 4}},
                       "happy": {"walker": {"style": "happy", "actors": 1, "trials": 1, "cycles": 4}}},
            "per_style": 1, "targets": 1, "neutral_pool": 2, "display": {"width": 160, "height": 120},
            "consent_values": CONSENT}
    (folder / "t.yaml").write_text(yaml.safe_dump(spec))
    report = build_style_study(load_style_study(folder / "t.yaml"), folder / "built", progress=False)
    return folder / "built", report


def test_synthesis_build_is_the_k_by_w_design(synthesis):
    out, report = synthesis
    labelled = json.loads((out / "manifest.json").read_text())
    manifest = labelled["stimuli"]
    assert labelled["synthetic"] is True and all(s["synthetic"] is True for s in manifest)   # walker source
    assert report["stimuli"] == len(manifest) == 1 + 2 * (2 * 2 + 1)
    conds = {(s["class"], s["condition"]) for s in manifest}
    assert ("happy", "k4_w1.3") in conds and ("sad", "k4_w-0.7") in conds
    for s in manifest:
        assert (out / s["file"]).stat().st_size > 0 and len(s["sha256"]) == 64
    study = load_study(out / "study.yaml")
    blocks = {b.name: b for b in study.blocks}
    assert (blocks["inversion"].scale.min, blocks["inversion"].scale.max) == (-7, 7)
    assert not blocks["inversion"].number_keys
    assert len(blocks["ratings"].stimuli) == 8
    fset = load_feature_set(out / "features" / "sad.json")
    assert fset.metadata["starting_point"] is True and fset.entries()[1] == "Head: tilted along -Y"
    with pytest.raises(BuildError, match="already holds a built study"):
        build_style_study(load_style_study(out.parent / "s.yaml"), out, progress=False)


def test_synthesis_report_says_how_visible_each_stimulus_is(synthesis, translation):
    from studies.editor.sessions import EditorError
    from studies.editor.source import load_source

    out, report = synthesis
    rows = {r["stim_id"]: r for r in report["visibility"]}
    assert len(rows) == report["stimuli"] - 1          # every stimulus but the neutral
    for theme in ("happy", "sad"):                     # a larger weight moves the markers further
        assert rows[f"{theme}_k4_w0.7"]["mean_px"] < rows[f"{theme}_k4_w1.3"]["mean_px"]
        assert rows[f"{theme}_k1_w0.7"]["max_cm"] <= rows[f"{theme}_k4_w0.7"]["max_cm"] + 1e-9
    text = (out / "build_report.md").read_text()
    assert "How visible each stimulus is" in text and "pilot the weakest stimuli" in text
    # the editor judges edits at the study's display: same scale, same numbers
    source = load_source(out)
    assert source.display == report["display"] and source.study == "stylesynth"
    top = load_feature_set(out / "features" / "sad.json").top(4)
    scaled = FeatureSet("sad", tuple(Feature(f.dof, tuple(RBF(1.3 * r.alpha, r.mu, r.sigma2) for r in f.rbfs), f.label)
                                     for f in top.features))
    seen = source.visibility(scaled)
    assert seen["mean_px"] == pytest.approx(rows["sad_k4_w1.3"]["mean_px"], rel=1e-9)
    assert seen["max_cm"] == pytest.approx(rows["sad_k4_w1.3"]["max_cm"], rel=1e-9)
    with pytest.raises(EditorError, match="not a built synthesis study"):
        load_source(translation[0])


def test_translation_build_and_measures(translation):
    out, report = translation
    kinds = {(m["style"], m["kind"]) for m in report["measures"]}
    assert ("sad", "translated") in kinds and ("neutral", "neutral") in kinds
    df = pd.DataFrame(report["measures"])
    mean = df.groupby(["style", "kind"])["head_pitch_deg"].mean()
    assert mean["sad", "translated"] > mean["neutral", "neutral"] + 3          # sad looks down
    assert report["styles"]["sad"][0]["time_ratio"] > 1.1                      # and walks slower
    study = load_study(out / "study.yaml")
    assert study.blocks[0].type == "choice" and set(study.blocks[0].choices) == {"sad", "happy", "neutral"}
    assert (out / "features" / "sad_0.json").exists() and "Gait measures" in (out / "build_report.md").read_text()


def test_config_errors_name_the_key(tmp_path):
    with pytest.raises(StyleConfigError, match="design: must be 'synthesis' or 'translation'; got 'both'"):
        validate_style_study(synthesis_spec(design="both"))
    with pytest.raises(StyleConfigError, match=r"w\[1\]: Input should be greater than 0; got -1"):
        validate_style_study(synthesis_spec(w=[0.4, -1]))
    with pytest.raises(StyleConfigError, match=r"themes\[1\]: 'proud' has no default set"):
        validate_style_study(synthesis_spec(themes=["happy", "proud"]))
    with pytest.raises(StyleConfigError, match=r"\(top level\): unknown key 'styles'; allowed: consent_form"):
        validate_style_study(synthesis_spec(styles={}))
    with pytest.raises(StyleConfigError, match="inversion_w: Input should be less than 0; got 0.7"):
        validate_style_study(synthesis_spec(inversion_w=0.7))


def test_simulated_effects_are_recovered(synthesis, tmp_path):
    out, _ = synthesis
    simulate_style_sessions(out / "study.yaml", 16, tmp_path / "data", seed=4)
    df = load_sessions(tmp_path / "data")
    ratings = synthesis_ratings(df)
    assert len(ratings) == 16 * 8
    anova = weight_feature_anova(ratings)
    between = anova[anova["design"] == "between"].set_index(["theme", "effect"])
    for theme in ("happy", "sad"):
        assert between.loc[(theme, "weight"), "p"] < 1e-3 and between.loc[(theme, "features"), "p"] < 1e-3
        assert between.loc[(theme, "interaction"), "p"] > 0.01
        # error df as in the thesis (F(3, 240) there): ratings minus cells, 16 x 4 - 4
        assert between.loc[(theme, "weight"), "df2"] == 16 * 4 - 4
    # independent check of one F: the weight main effect in a balanced design by hand
    d = ratings[ratings["theme"] == "happy"]
    grand = d["rating"].mean()
    ss_w = sum(len(g) * (g["rating"].mean() - grand) ** 2 for _, g in d.groupby("w"))
    cell = d.groupby(["w", "k"])["rating"].transform("mean")
    ss_e = ((d["rating"] - cell) ** 2).sum()
    f_hand = (ss_w / 1) / (ss_e / (len(d) - 4))
    assert between.loc[("happy", "weight"), "F"] == pytest.approx(f_hand)
    inv = inversion_summary(df).set_index("theme")
    assert (inv["mean"] < 0).all() and (inv["p"] < 1e-3).all()
    result = report_analysis(tmp_path / "data", tmp_path / "report", compute_style)
    assert (tmp_path / "report" / "figure_7_12.png").exists() and (tmp_path / "report" / "figure_7_14.png").exists()
    assert "SIMULATED DATA" in (tmp_path / "report" / "report.html").read_text()
    assert result.sample.n_included == 16


def test_recognition_confusion_recovers_the_observer(translation, tmp_path):
    out, _ = translation
    simulate_style_sessions(out / "study.yaml", 40, tmp_path / "data", model=StyleObserver(p_correct=0.8), seed=2)
    df = load_sessions(tmp_path / "data")
    table = confusion(df, block="recognition", condition="translated").set_index("class")
    assert set(table.index) == {"happy", "sad"}
    assert np.allclose(table.drop(columns=["n"]).sum(axis=1), 1.0)
    for cls in table.index:   # 80% correct, binomial spread with n = 40
        assert stats.binomtest(int(round(table.loc[cls, cls] * 40)), 40, 0.8).pvalue > 0.001
    result = report_analysis(tmp_path / "data", tmp_path / "report", compute_style)
    assert "translated" in result.recognition and (tmp_path / "report" / "recognition_translated.png").exists()


def test_parse_condition_rejects_other_text():
    with pytest.raises(ParameterError, match="k<N>_w<weight>"):
        parse_condition("neutral")


@pytest.mark.slow
def test_bipolar_scale_in_the_real_psychopy_window(synthesis, tmp_path):
    """Keys for the 1..7 block, Left/Right arrows for -7..+7; then the mouse slider."""
    need_display()
    out, _ = synthesis
    data = tmp_path / "data"
    for k, mode in ((1, "keys"), (2, "mouse")):
        plan = autopilot_plan(StyleObserver(), out / "study.yaml", f"P00{k}", seed=k)
        plan["input"] = mode
        run_with_autopilot("style", out, data, plan, f"P00{k}", tmp_path)
        rows = load_sessions(data)
        mine = rows[rows["participant_id"] == f"P00{k}"]
        assert len(mine) == 1 + 8 + 2
        inversion = mine[mine["block"] == "inversion"]
        assert all(int(r.response) == int(plan["responses"][str(r.trial_index)]) for r in inversion.itertuples())
        assert (pd.to_numeric(inversion["response"]) < 0).any()


@requires_bandai
def test_bandai_examples(tmp_path):
    from motion_core.infrastructure.yaml_loading import read_yaml

    examples = ROOT / "studies" / "style" / "examples"
    synth = load_style_study(examples / "bandai_synthesis.yaml")
    assert len(synth.neutral_source.files) == 6 and synth.k == [1, 4, 7, 10]
    spec = read_yaml(examples / "bandai_translation.yaml", "style study")
    spec["styles"] = {k: spec["styles"][k] for k in ("elderly", "feminine")}
    spec.update(per_style=1, targets=1, choices=None)
    study = validate_style_study(spec, base=examples)
    report = build_style_study(study, tmp_path / "built", progress=False)
    assert report["stimuli"] == 1 + 2 * 2
    for facts in report["styles"].values():
        assert 0.7 < facts[0]["time_ratio"] < 1.5 and 2.0 <= facts[0]["omega_mean_hz"] <= 8.0
    assert len(load_study(tmp_path / "built" / "study.yaml").blocks[0].stimuli) == 5


def test_analyze_an_empty_folder_is_a_clear_error(tmp_path):
    from studies.cli import main

    (tmp_path / "empty").mkdir()
    assert main(["style", "analyze", str(tmp_path / "empty"), "-o", str(tmp_path / "r")]) == 2
    with pytest.raises(ParameterError, match="empty: no session files"):
        report_analysis(tmp_path / "empty", tmp_path / "r", compute_style)


def test_between_anova_agrees_with_pingouin():
    """statsmodels (what the analysis uses) against pingouin: F and partial eta squared
    of the thesis's two-way ANOVA (this check was an analysis-time RuntimeError before)."""
    import pingouin as pg

    from studies.style.simulate import simulate_style_ratings

    ratings = simulate_style_ratings(StyleObserver(), ["happy", "sad"], (1, 4, 7), (0.4, 1.0), 6,
                                     np.random.default_rng(3), interaction=0.5)
    anova = weight_feature_anova(ratings)
    between = anova[anova["design"] == "between"].set_index(["theme", "effect"])
    for theme, d in ratings.groupby("theme"):
        ref = pg.anova(data=d, dv="rating", between=["w", "k"], ss_type=2, effsize="np2").set_index("Source")
        for source, effect in (("w", "weight"), ("k", "features"), ("w * k", "interaction")):
            assert between.loc[(theme, effect), "F"] == pytest.approx(ref.loc[source, "F"], rel=1e-9)
            assert between.loc[(theme, effect), "effect_size"] == pytest.approx(ref.loc[source, "np2"], rel=1e-9)
    within = anova[anova["design"] == "within"].set_index(["theme", "effect"])
    assert within.loc[("sad", "features"), "df1"] == 2 and within.loc[("sad", "weight"), "correction"] == "none"
