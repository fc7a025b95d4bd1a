"""The additivity study: definition, build, simulated participants and the analysis,
checked against direct computations."""
import copy
import json

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from analysis.additivity import model as A
from analysis.additivity import stats as S
from analysis.additivity.report import analyze
from analysis.sessions import load_sessions
from motion_core.alignment import match_turns
from studies.additivity.build import build_study, substitute
from studies.building import BuildDisplay
from studies.additivity.config import AdditivityConfigError, load_additivity, table_5_1, validate_additivity
from studies.additivity.simulate import ObserverModel, autopilot_plan, simulate_sessions
from motion_core.errors import DataFileError, ParameterError
from studies.config import load_study

from .autopilot_helpers import need_display, run_with_autopilot
from .conftest import ROOT, bandai_files, requires_bandai, run_cli

SMALL = {"study": "add", "seed": 1, "cycles_per_class": 4, "neutral": "neutral",
         "classes": {"neutral": {"walker": {"style": "neutral", "actors": 1, "trials": 2, "cycles": 3}},
                     "happy": {"walker": {"style": "happy", "actors": 1, "trials": 2, "cycles": 3}},
                     "sad": {"walker": {"style": "sad", "actors": 1, "trials": 2, "cycles": 3}}},
         "display": {"width": 160, "height": 120, "dot_radius": 2, "line_width": 1},
         "consent_values": json.loads((ROOT / "tests" / "consent_values.json").read_text())}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("additivity")
    report = build_study(validate_additivity(SMALL), out, progress=False)
    return out, report


def test_table_5_1_has_4_6_4():
    combos = table_5_1()
    assert [len([c for c in combos if len(c) == k]) for k in (1, 2, 3)] == [4, 6, 4]
    assert combos[:4] == ["H", "T", "A", "L"] and "HTL" in combos


@pytest.mark.parametrize("change, message", [
    (lambda s: s["classes"]["happy"].update(walker={"style": "joyful"}), r"classes.happy.walker.style: must be one of 'neutral', 'happy', .*; got 'joyful'"),
    (lambda s: s["classes"].update(angry={"clips": ["nope.bvh"]}), r"classes.angry.clips\[0\]: no such file"),
    (lambda s: s.update(combinations=["H", "HX"]), r"combinations\[1\]: must be a string of distinct regions from HTAL"),
    (lambda s: s.update(validation_choices=["neutral", "happy"]), r"validation_choices: must include every class; 'sad'"),
    (lambda s: s.update(neutral="calm"), r"neutral: names no class: 'calm'"),
    (lambda s: s.update(scale={"min": 1, "max": 11}), r"scale.max: Input should be less than or equal to 10; got 11"),
])
def test_bad_definitions_name_the_key(change, message):
    spec = copy.deepcopy(SMALL)
    change(spec)
    with pytest.raises(AdditivityConfigError, match=message):
        validate_additivity(spec)


def test_averaging_on_unwrapped_angles_ignores_whole_turns():
    mask = np.array([True, False])
    ref = np.column_stack([np.linspace(170, 190, 10), np.linspace(0, 1, 10)])
    other = ref.copy()
    other[:, 0] -= 360  # the same angles, unwrapped one turn lower
    fixed = [match_turns(a, ref, mask) for a in (ref, other)]
    np.testing.assert_allclose(np.mean(fixed, axis=0), ref)


def test_substitution_takes_exactly_the_regions():
    neutral, affective = np.zeros((5, 4)), np.ones((5, 4))
    masks = {"H": np.array([1, 0, 0, 0], bool), "A": np.array([0, 0, 1, 1], bool)}
    np.testing.assert_array_equal(substitute(neutral, affective, masks, "HA")[0], [1, 0, 1, 1])
    np.testing.assert_array_equal(substitute(neutral, affective, masks, "H")[0], [1, 0, 0, 0])


def test_build_writes_stimuli_manifest_report_and_a_runnable_study(built):
    out, report = built
    assert report["stimuli"] == 1 + 2 * (1 + 14)
    manifest = json.loads((out / "manifest.json").read_text())
    assert {s["condition"] for s in manifest["stimuli"]} == {"neutral", "full", *table_5_1()}
    assert manifest["synthetic"] is True and all(s["synthetic"] is True for s in manifest["stimuli"])
    assert all((out / s["file"]).is_file() for s in manifest["stimuli"])
    for cls in ("neutral", "happy", "sad"):
        assert report["classes"][cls]["cycles"] >= 2 and report["classes"][cls]["reference"]
    assert report["classes"]["sad"]["speed_ratio"] > 1 > report["classes"]["happy"]["speed_ratio"]  # sad is slower
    study = load_study(out / "study.yaml")
    trials = study.trials("P001", 1)
    assert len(trials) == 3 + 2 * 16
    ratings = [t for t in trials if t.block == "ratings"]
    classes = [t.stimulus.cls for t in ratings]
    assert classes == sorted(classes, key=classes.index)  # each class's stimuli come together
    assert (out / "contact_sheet.png").stat().st_size > 10_000 and (out / "build_report.md").exists()


def test_simulated_analysis_matches_a_direct_computation(built, tmp_path):
    out, _ = built
    model = ObserverModel(p_fail_validation=0.0)
    simulate_sessions(out / "study.yaml", 22, tmp_path / "data", model=model, seed=4)
    result = analyze(tmp_path / "data", tmp_path / "report")
    assert result.sample.n_included == 22 and (tmp_path / "report" / "report.html").exists()
    thesis = result.thesis_anova
    one_way = thesis[thesis["test"] == "one-way over limb conditions"]
    assert set(zip(one_way["df1"], one_way["df2"])) == {(13, 294)}  # as in the thesis
    # independent computation from the raw files
    df = load_sessions(tmp_path / "data")
    r = df[df["question_type"] == "rating"].copy()
    r["rating"] = r["response"].astype(float)
    g = r.groupby(["participant_id", "class"])["rating"]
    r["norm"] = (r["rating"] - g.transform("min")) / (g.transform("max") - g.transform("min"))
    happy = r[(r["class"] == "happy") & ~r["condition"].isin(["neutral", "full"])]
    f_direct = stats.f_oneway(*[d["norm"].values for _, d in happy.groupby("condition")])
    row = one_way[one_way["class"] == "happy"].iloc[0]
    assert row["F"] == pytest.approx(f_direct.statistic) and row["p"] == pytest.approx(f_direct.pvalue, abs=1e-12)
    means = happy.groupby("condition")["norm"].mean()
    multi = [c for c in means.index if len(c) > 1]
    C_direct = np.mean([sum(means[ch] for ch in c) - means[c] for c in multi])
    summary = result.additivity_summary
    s = summary[(summary["class"] == "happy") & (~summary["capped"])].iloc[0]
    assert s["C"] == pytest.approx(C_direct)
    pred = [sum(means[ch] for ch in c) for c in multi]
    assert s["rho"] == pytest.approx(stats.pearsonr(pred, [means[c] for c in multi]).statistic)
    assert s["slope"] == pytest.approx(np.polyfit(pred, [means[c] for c in multi], 1)[0])
    # the known offsets are recovered roughly (sad 0.35, happy 0.02)
    sad = summary[(summary["class"] == "sad") & (~summary["capped"])].iloc[0]
    assert 0.2 < sad["C"] < 0.5 and abs(s["C"]) < 0.15
    # simulated data are labelled: report banner, every figure's footer, every table's sidecar
    report = tmp_path / "report"
    assert "SIMULATED DATA" in (report / "report.html").read_text()
    figures = sorted(report.glob("*.svg"))
    assert len(figures) == 6 and all("SIMULATED data" in f.read_text() for f in figures)
    tables = sorted(report.glob("*.csv"))
    assert len(tables) == 9 and all(json.loads(t.with_suffix(".json").read_text())["synthetic"] is True
                                    for t in tables)


def test_repeated_measures_agree_with_statsmodels(built, tmp_path):
    from statsmodels.stats.anova import AnovaRM

    out, _ = built
    simulate_sessions(out / "study.yaml", 12, tmp_path / "data", model=ObserverModel(p_fail_validation=0.0), seed=9)
    val, rat = A.from_sessions(load_sessions(tmp_path / "data"))
    norm = A.normalise(rat)
    rm = S.repeated_measures(norm)
    limbs = A.limb_conditions(norm)
    d = limbs[limbs["class"] == "sad"]
    ref = AnovaRM(d, "normalized", "participant_id", within=["condition"]).fit().anova_table
    row = rm[(rm["class"] == "sad") & rm["test"].str.startswith("repeated")].iloc[0]
    assert row["F"] == pytest.approx(ref["F Value"].iloc[0]) and row["df2"] == ref["Den DF"].iloc[0]


def test_tidy_csv_gives_the_same_answer(built, tmp_path):
    out, _ = built
    simulate_sessions(out / "study.yaml", 10, tmp_path / "data", model=ObserverModel(p_fail_validation=0.0), seed=2)
    df = load_sessions(tmp_path / "data")
    rat = df[df["question_type"] == "rating"]
    tidy = pd.DataFrame({"participant_id": rat["participant_id"], "class": rat["class"],
                         "regions": rat["regions"].replace("none", "neutral"), "rating": rat["response"]})
    tidy["regions"] = np.where(rat["condition"].isin(["neutral", "full"]), rat["condition"], tidy["regions"])
    tidy.to_csv(tmp_path / "ratings.csv", index=False)
    a = analyze(tmp_path / "data", tmp_path / "r1").additivity_summary
    b = analyze(tmp_path / "ratings.csv", tmp_path / "r2", csv=True).additivity_summary
    np.testing.assert_allclose(a["C"], b["C"])
    np.testing.assert_allclose(a["rho"], b["rho"])


@pytest.fixture(scope="module")
def real_sessions(tmp_path_factory):
    """Three simulated observers (P001-P003) answering the real PsychoPy session (Xvfb, in
    this process) of the Bandai study built from the shared data, or of the synthetic
    SMALL study where those are absent, and the report on them. Both tests of the real
    window read these sessions: each is 3 x 35 trials, the slowest part of this module."""
    need_display()
    tmp = tmp_path_factory.mktemp("real_sessions")
    out, data = tmp / "study", tmp / "data"
    if bandai_files():
        study = load_additivity(ROOT / "studies" / "additivity" / "examples" / "bandai.yaml")
        study = study.model_copy(update={"display": BuildDisplay(width=160, height=120, dot_radius=2, line_width=1)})
    else:
        study = validate_additivity(SMALL)
    report = build_study(study, out, progress=False)
    plans = {}
    for k in range(1, 4):
        pid = f"P00{k}"
        plans[pid] = autopilot_plan(ObserverModel(p_fail_validation=0.0), out / "study.yaml", pid, seed=k)
        run_with_autopilot("additivity", out, data, plans[pid], pid, tmp)
    result = analyze(data, tmp / "report")
    return {"report": report, "data": data, "plans": plans, "result": result, "out": tmp / "report"}


@pytest.mark.slow
def test_observer_answers_the_real_psychopy_session(real_sessions):
    rows = load_sessions(real_sessions["data"])
    for pid, plan in real_sessions["plans"].items():   # three simulated participants through the real window
        mine = rows[rows["participant_id"] == pid]
        assert len(mine) == 35
        assert all(str(r.response_key) == plan["responses"][str(r.trial_index)] for r in mine.itertuples())
    result, report = real_sessions["result"], real_sessions["out"]
    assert result.sample.n_included == 3 and (report / "fig5_8_regression.png").exists()
    page = (report / "report.html").read_text()
    timing = pd.read_csv(report / "display_timing.csv")
    assert "Display timing" in page and len(timing) == 3 and (timing["trials"] > 0).all()


@requires_bandai
def test_bandai_study_builds():
    study = load_additivity(ROOT / "studies" / "additivity" / "examples" / "bandai.yaml")
    assert [c.name for c in study.sources] == ["neutral", "happy", "sad"]
    assert len(study.sources[1].files) == 2


def direct_check(data_dir, result):
    """The report's one-way F and offset C against a computation straight from the files."""
    df = load_sessions(data_dir)
    r = df[df["question_type"] == "rating"].copy()
    r["rating"] = r["response"].astype(float)
    g = r.groupby(["participant_id", "class"])["rating"]
    r["norm"] = (r["rating"] - g.transform("min")) / (g.transform("max") - g.transform("min"))
    thesis, summary = result.thesis_anova, result.additivity_summary
    for cls in r["class"].unique():
        limbs = r[(r["class"] == cls) & ~r["condition"].isin(["neutral", "full"])].dropna(subset=["norm"])
        f = stats.f_oneway(*[d["norm"].values for _, d in limbs.groupby("condition")]).statistic
        row = thesis[(thesis["test"] == "one-way over limb conditions") & (thesis["class"] == cls)].iloc[0]
        assert row["F"] == pytest.approx(f)
        means = limbs.groupby("condition")["norm"].mean()
        multi = [c for c in means.index if len(c) > 1]
        c_direct = np.mean([sum(means[ch] for ch in c) - means[c] for c in multi])
        assert summary[(summary["class"] == cls) & (~summary["capped"])].iloc[0]["C"] == pytest.approx(c_direct)


@pytest.mark.slow
@requires_bandai
def test_bandai_end_to_end_through_the_real_window(real_sessions):
    report, result = real_sessions["report"], real_sessions["result"]
    assert report["stimuli"] == 31 and all(c["cycles"] >= 2 for c in report["classes"].values())
    assert result.sample.n_included == 3 and (real_sessions["out"] / "report.html").stat().st_size > 5000
    direct_check(real_sessions["data"], result)


@requires_bandai
def test_adding_a_class_is_one_entry(tmp_path):
    import yaml

    path = ROOT / "studies" / "additivity" / "examples" / "bandai.yaml"
    spec = yaml.safe_load(path.read_text())
    spec["classes"]["angry"] = {"folder": "../../../../shared/data/bandai/dataset-1",
                                "pattern": "dataset-1_walk_angry_*.bvh"}
    study = validate_additivity(spec, base=path.parent)
    assert study.affective == ["happy", "sad", "angry"] and len(study.sources[-1].files) == 2
    more = load_additivity(ROOT / "studies" / "additivity" / "examples" / "bandai_more.yaml")
    assert more.affective == ["tired", "energetic"] and all(len(c.files) == 4 for c in more.sources)


def test_analysis_input_errors_are_one_line(tmp_path):
    (tmp_path / "empty").mkdir()
    proc = run_cli("additivity", "analyze", tmp_path / "empty", "-o", tmp_path / "r")
    assert proc.returncode == 2 and "no session files (sub-*/ses-*/beh/*_beh.tsv) in" in proc.stderr
    (tmp_path / "r.csv").write_text("participant_id,class,condition,rating\nP1,happy,H,3\nP1,happy,T,lots\n")
    proc = run_cli("additivity", "analyze", tmp_path / "r.csv", "--csv", "-o", tmp_path / "r")
    assert proc.returncode == 2 and "r.csv line 3: rating must be a number; got 'lots'" in proc.stderr
    (tmp_path / "c.csv").write_text("participant_id,rating\nP1,3\n")
    with pytest.raises(DataFileError, match=r"c.csv: missing column\(s\) class"):
        A.from_csv(tmp_path / "c.csv")


def test_a_built_folder_is_not_rebuilt_by_accident(built):
    from studies.building import BuildError

    out, _ = built
    with pytest.raises(BuildError, match=r"already holds a built study \(manifest.json\).*--overwrite"):
        build_study(validate_additivity(SMALL), out, progress=False)
    with pytest.raises(ParameterError, match=r"participants must be >= 1; got 0"):
        simulate_sessions(out / "study.yaml", 0, out / "nodata")


@requires_bandai
def test_average_of_takes_walking_opposite_ways_stays_upright(load_bandai):
    """dataset-2 walks back and forth (headings about 0 and 180 degrees): the cycles are
    turned to one heading before their angles are averaged."""
    from motion_core import extract_cycle, joint_map, remove_global_displacement, segment_cycles
    from motion_core.heading import heading
    from motion_core.alignment import average_cycles

    from .conftest import BANDAI

    cycles = []
    for take in ("001", "002"):
        walk = remove_global_displacement(load_bandai(BANDAI / "dataset-2" / f"dataset-2_walk_normal_{take}.bvh"))
        cycles += [extract_cycle(walk, c) for c in segment_cycles(walk, accepted_only=True)[:3]]
    assert abs(abs(heading(cycles[0]) - heading(cycles[-1])) - 180) < 20      # they do face opposite ways
    avg = average_cycles(cycles)
    jm = joint_map(avg.skeleton)
    pos = avg.positions()
    up = pos[:, jm["head"], 1] - pos[:, jm["pelvis"], 1]
    assert up.min() > 30                                  # the head stays well above the pelvis (cm)
    assert pos[:, [jm["left_ankle"], jm["right_ankle"]], 1].max() < 40


def test_pilot_where_everyone_failed_validation_is_one_line(built, tmp_path, capsys):
    from studies.cli import main

    out, _ = built
    simulate_sessions(out / "study.yaml", 3, tmp_path / "data", model=ObserverModel(p_fail_validation=1.0), seed=1)
    assert main(["additivity", "analyze", str(tmp_path / "data"), "-o", str(tmp_path / "report")]) == 2
    err = capsys.readouterr().err.strip()
    assert err == ("affectlab additivity: error: ParameterError: no participant left to analyse: 3 with ratings, "
                   "3 excluded by validation; nothing can be estimated")


def test_pilot_with_two_participants_says_what_cannot_be_estimated(built, tmp_path):
    out, _ = built
    simulate_sessions(out / "study.yaml", 2, tmp_path / "data", model=ObserverModel(p_fail_validation=0.0), seed=3)
    result = analyze(tmp_path / "data", tmp_path / "report")
    html = (tmp_path / "report" / "report.html").read_text()
    assert "Only 2 participant(s) included (fewer than 10): a pilot." in html
    assert "not estimable: 2 participant(s) (needs 3 or more)" in html        # the mixed model
    rm = result.repeated_measures.set_index(["test", "class"]).loc[("repeated-measures ANOVA (condition)", "happy")]
    assert rm["correction"] == "Greenhouse-Geisser" and rm["sphericity"].startswith(
        "Mauchly's test not computable with 2 participants for 14 levels")
    assert rm["p"] > rm["p_uncorrected"]


def test_one_limb_condition_leaves_the_two_way_anova_not_estimable():
    """Two classes with one multi-region condition (a pilot of neutral, full and AL): the
    class x condition ANOVA has no condition term; it is said, not a patsy traceback."""
    rows = [{"participant_id": f"P{p}", "class": cls, "condition": cond, "rating": r}
            for p in (1, 2) for cls in ("happy", "sad")
            for cond, r in (("neutral", 1), ("full", 7), ("AL", 3 + p))]
    norm = A.normalise(pd.DataFrame(rows))
    table = S.thesis_anovas(norm)
    two_way = table[table["test"].str.startswith("two-way")]
    assert len(two_way) == 3 and two_way["F"].isna().all()
    assert set(two_way["note"]) == {"not estimable: needs two or more limb conditions"}
