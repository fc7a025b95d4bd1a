"""Questionnaires and the perceptual-validity studies (Etemad 2014, chapter 9, appendix B):
item definitions, builds (media copied, the case-study stimuli joined from real walks and
a real punch), simulated respondents, the group split, the ANOVAs against direct SciPy
and statsmodels computations, the report and the command line."""
import json

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import stats

from analysis.questionnaire import answers as Q
from analysis.questionnaire.report import compute_questionnaire, load_answers
from analysis.reporting import report_analysis
from analysis.sessions import load_sessions
from motion_core.errors import ConfigError
from studies.config import load_study, validate_study
from studies.questionnaire.build import build_questionnaire
from studies.questionnaire.config import load_questionnaire, validate_questionnaire
from studies.questionnaire.simulate import RespondentModel, respondent_answers, simulate_sessions

from .conftest import ROOT, SHARED_DATA, requires_bandai

EXAMPLES = ROOT / "studies" / "questionnaire" / "examples"
CONSENT = json.loads((ROOT / "tests" / "consent_values.json").read_text())


def small_spec(**changes):
    """A session study with one item of every type."""
    spec = {"study": "items", "seed": 3, "consent_values": CONSENT, "blocks": [
        {"name": "background", "type": "questionnaire", "items": [
            {"id": "animation", "type": "choice", "question": "Experience in animation?", "choices": ["yes", "no"],
             "sets_group": {"yes": "experienced", "no": "naive"}},
            {"id": "level", "type": "choice", "question": "Level?", "choices": ["professional", "beginner"],
             "ask_if": {"item": "animation", "answer": ["yes"]}},
            {"id": "years", "type": "number", "question": "Years?", "min": 0, "max": 60}]},
        {"name": "opinions", "type": "questionnaire", "order": "shuffle", "items": [
            {"id": "bip", "type": "rating", "question": "Happy or sad?",
             "scale": {"min": 1, "max": 13, "low": "happy", "middle": "neutral", "high": "sad"}},
            {"id": "agree", "type": "agreement", "question": "It matters."},
            {"id": "useful", "type": "yes_no", "question": "Useful?", "follow_up": {"question": "How much?"}},
            {"id": "comments", "type": "free_text", "question": "Comments?", "max_length": 40}]}]}
    spec.update(changes)
    return spec


@pytest.mark.parametrize("change, message", [
    (lambda s: s["blocks"][0]["items"][0].update(sets_group={"maybe": "x"}),
     r"blocks\[0\].items\[0\].sets_group: 'maybe' is not one of the choices \(yes, no\)"),
    (lambda s: s["blocks"][0]["items"][1].update(ask_if={"item": "years", "answer": ["yes"]}),
     r"blocks\[0\].items\[1\].ask_if: names no earlier item: 'years'"),
    (lambda s: s["blocks"][0]["items"][1].update(ask_if={"item": "animation", "answer": ["perhaps"]}),
     r"blocks\[0\].items\[1\].ask_if: animation cannot be answered 'perhaps' \(item animation: answer must "
     r"be one of yes, no"),
    (lambda s: s["blocks"][1]["items"][0].update(scale={"min": 5, "max": 2}), r"scale: min must be below max"),
    (lambda s: s["blocks"][1]["items"][0].update(type="slider"), r"items\[0\].type: must be one of 'choice', "),
    (lambda s: s["blocks"][1]["items"][1].update(id="bip"), r"two items are called 'bip'"),
    (lambda s: s["blocks"][1]["items"][1].update(id="years"), r"item id 'years' is used twice"),
    (lambda s: s["blocks"][1]["items"][0].update(media="missing.mp4"), r"media: no such file"),
    (lambda s: s["blocks"][1]["items"][3].update(max_length=5000), r"max_length: Input should be less than or "
                                                                   r"equal to 2000"),
    (lambda s: s["blocks"][1]["items"][2].update(example={}), r"example: an example needs a text, a media file"),
    (lambda s: s["blocks"].append({"name": "ratings", "type": "rating", "stimuli": [
        {"id": "a", "file": "walk.txt", "class": "x"}]}), r"classes: is required when a block shows stimuli"),
])
def test_bad_items_are_refused_naming_the_key(tmp_path, change, message):
    (tmp_path / "walk.txt").write_text("not a video")
    spec = small_spec()
    change(spec)
    with pytest.raises(ConfigError, match=message):
        validate_study(spec, base=tmp_path)


def test_media_must_be_a_video_or_an_image(tmp_path):
    (tmp_path / "walk.txt").write_text("x")
    spec = small_spec()
    spec["blocks"][1]["items"][0]["media"] = "walk.txt"
    with pytest.raises(ConfigError, match=r"media: not a media file; use a video \(.mp4, .gif"):
        validate_study(spec, base=tmp_path)


def test_item_media_are_fitted_into_the_stimulus_box_keeping_their_aspect(tmp_path):
    import imageio
    from PIL import Image

    from studies.session.questionnaire import load_media, media_size

    Image.new("RGB", (300, 100), (10, 20, 30)).save(tmp_path / "wide.png")
    frames = [np.full((60, 80, 3), 30 * k, np.uint8) for k in range(4)]
    imageio.mimsave(tmp_path / "anim.gif", frames, duration=0.1)
    assert media_size(tmp_path / "wide.png", (320, 240)) == (320, 107)
    assert media_size(tmp_path / "anim.gif", (320, 240)) == (320, 240)
    still, fps = load_media(tmp_path / "wide.png", (320, 240))
    assert fps == 0 and len(still) == 1 and still[0].size == (320, 107)
    moving, fps = load_media(tmp_path / "anim.gif", (160, 160))
    assert fps > 0 and len(moving) == 4 and moving[0].size == (160, 120)
    assert moving[0].getpixel((5, 5)) != moving[3].getpixel((5, 5))


def test_item_order_is_fixed_per_participant_and_a_follow_up_stays_after_its_question(tmp_path):
    study = validate_study(small_spec(), base=tmp_path)
    orders = set()
    for k in range(1, 30):
        trials = study.trials(f"P{k:03d}", 1)
        assert trials == study.trials(f"P{k:03d}", 1)                   # the same again on resume
        ids = [t.item.id for t in trials]
        assert ids[:3] == ["animation", "level", "years"]               # a fixed block stays as written
        assert ids.index("useful.follow_up") == ids.index("useful") + 1
        assert [t.trial_index for t in trials] == list(range(len(trials)))
        orders.add(tuple(ids))
    assert len(orders) > 1                                              # the shuffled block is shuffled


# -- the relative-significance study (9.4.1) -----------------------------------------------------
@pytest.fixture(scope="module")
def significance(tmp_path_factory):
    """The shipped perceptual-validity study built and answered by 22 simulated respondents."""
    out = tmp_path_factory.mktemp("pv")
    build_questionnaire(load_questionnaire(EXAMPLES / "perceptual_validity.yaml"), out / "study", progress=False)
    simulate_sessions(out / "study" / "study.yaml", 22, out / "data", seed=5)
    return out


def test_the_background_answer_sets_the_group_on_that_row_and_every_later_one(significance):
    trials = load_sessions(significance / "data")
    data = load_answers(significance / "data").answers
    assert data.groups == ["experienced", "naive"]
    for pid, rows in trials.groupby("participant_id"):
        animation = rows[rows["item_id"] == "animation"].iloc[0]
        expected = {"yes": "experienced", "no": "naive"}[animation["response"]]
        later = rows[rows["trial_index"] >= animation["trial_index"]]
        assert set(later["group"]) == {expected}
        assert ("animation_level" in set(rows["item_id"])) == (expected == "experienced")   # ask_if
    sizes = data.answers.drop_duplicates("participant_id")["group"].value_counts()
    assert sizes.to_dict() == {"experienced": 11, "naive": 11}      # balanced, as the thesis recruited
    means = Q.item_means(data)
    yes = set(trials.loc[(trials["item_id"] == "animation") & (trials["response"] == "yes"), "participant_id"])
    direct = trials[(trials["item_id"] == "e10") & trials["participant_id"].isin(yes)]["response"].astype(float)
    row = means[(means["item_id"] == "e10") & (means["group"] == "experienced")].iloc[0]
    assert row["n"] == 11 and row["mean"] == pytest.approx(direct.mean())
    assert row["se"] == pytest.approx(direct.std(ddof=1) / np.sqrt(11))


def test_element_and_component_anovas_equal_scipy_and_statsmodels(significance):
    from statsmodels.stats.anova import AnovaRM

    data = load_answers(significance / "data").answers
    a = Q.item_anovas(data, "significance")
    ratings = data.answers[data.answers["block"] == "significance"]
    for group, n_raters in (("experienced", 11), ("naive", 11), ("all", 22)):
        d = ratings if group == "all" else ratings[ratings["group"] == group]
        direct = stats.f_oneway(*[g["value"].to_numpy() for _, g in d.groupby("item_id")])
        row = a[(a["group"] == group) & a["test"].str.startswith("one-way")].iloc[0]
        n = 18 * n_raters
        assert (row["df1"], row["df2"], row["df_total"]) == (17, n - 18, n - 1)    # 180 with 11 raters, not 197
        assert row["F"] == pytest.approx(direct.statistic, rel=1e-10) and row["p"] == pytest.approx(direct.pvalue)
        rm = AnovaRM(d, "value", "participant_id", within=["item_id"]).fit().anova_table.iloc[0]
        row = a[(a["group"] == group) & a["test"].str.startswith("repeated")].iloc[0]
        assert (row["df1"], row["df2"]) == (17, 17 * (n_raters - 1))
        assert row["F"] == pytest.approx(rm["F Value"], rel=1e-8) and row["p_uncorrected"] == pytest.approx(rm["Pr > F"])
    scores = Q.component_scores(data, "significance")
    by_hand = ratings.groupby(["participant_id", "item_group"])["value"].mean()
    assert scores.set_index(["participant_id", "item_group"])["score"].sort_index().to_numpy() == pytest.approx(
        by_hand.sort_index().to_numpy())
    c = Q.component_anovas(scores, "significance")
    for group, n in (("experienced", 44), ("naive", 44), ("all", 88)):
        d = scores if group == "all" else scores[scores["group"] == group]
        direct = stats.f_oneway(*[g["score"].to_numpy() for _, g in d.groupby("item_group")])
        row = c[(c["group"] == group) & c["test"].str.startswith("one-way")].iloc[0]
        assert (row["df1"], row["df2"], row["df_total"]) == (3, n - 4, n - 1)     # F(3, 40); the thesis printed 43
        assert row["F"] == pytest.approx(direct.statistic, rel=1e-10)


def _expected_rating(mu, sd, lo, hi):
    """E[clip(round(mu + N(0, sd)), lo, hi)] by summing over the scale's points."""
    edges = np.arange(lo, hi + 1) + 0.5
    cdf = stats.norm.cdf(edges, mu, sd)
    p = np.diff(np.concatenate([[0.0], cdf[:-1], [1.0]]))
    return float(np.sum(np.arange(lo, hi + 1) * p))


def test_simulated_respondents_recover_their_means_and_group_shifts(significance):
    study = load_study(significance / "study" / "study.yaml")
    model = RespondentModel(noise=1.5, person_sd=0.6)
    rng = np.random.default_rng(11)
    rows = []
    for k in range(1, 1201):
        pid = f"P{k:04d}"
        for t, value in respondent_answers(model, study, pid, 1, rng).items():
            rows.append({"pid": pid, "item": study.trials(pid, 1)[t].item.id, "value": value})
    answers = pd.DataFrame(rows)
    groups = answers[answers["item"] == "animation"].set_index("pid")["value"].map({"yes": "experienced",
                                                                                    "no": "naive"})
    answers["group"] = answers["pid"].map(groups)
    assert groups.value_counts().to_dict() == {"experienced": 600, "naive": 600}
    sd = np.hypot(model.noise, model.person_sd)
    for (item, group), d in answers[answers["item"].str.fullmatch(r"e\d\d")].groupby(["item", "group"]):
        mu = model.item_means[item] + model.group_shifts.get(group, {}).get(item, 0.0)
        expected = _expected_rating(mu, sd, 1, 10)
        se = d["value"].astype(float).std() / np.sqrt(len(d))
        assert abs(d["value"].astype(float).mean() - expected) < 4 * se, (item, group)
    e10 = answers[answers["item"] == "e10"].groupby("group")["value"].mean()
    assert e10["naive"] - e10["experienced"] == pytest.approx(
        _expected_rating(8.3 - 1.2, sd, 1, 10) - _expected_rating(8.3, sd, 1, 10), abs=0.25)


def test_report_tables_figures_and_typed_answers_only_when_asked(significance, tmp_path):
    data_dir = significance / "data"
    plain = report_analysis(data_dir, tmp_path / "plain", compute_questionnaire)
    html = (tmp_path / "plain" / "report.html").read_text()
    assert "SIMULATED DATA" in html and "F(17,197)" in html and "Fig. 9.3" in html
    comments = plain.typed["text_answer"].tolist()
    assert comments and not any(c in html for c in comments)              # never shown unless asked
    for name in ("items_significance", "components_significance"):
        assert (tmp_path / "plain" / f"{name}.png").stat().st_size > 10_000
        assert "SIMULATED data" in (tmp_path / "plain" / f"{name}.svg").read_text()
    sidecar = json.loads((tmp_path / "plain" / "anova_significance.json").read_text())
    assert sidecar["synthetic"] is True and "df_total" in sidecar["columns"]
    table = pd.read_csv(tmp_path / "plain" / "anova_significance.csv")
    assert set(table.loc[table["test"].str.startswith("one-way") & (table["factor"] == "item"), "df2"]) == {180, 378}
    shown = report_analysis(data_dir, tmp_path / "shown", compute_questionnaire, free_text=True)
    html = (tmp_path / "shown" / "report.html").read_text()
    assert all(c.replace("'", "&#x27;") in html or c in html for c in shown.typed["text_answer"])


# -- the contextual-dependency case study (9.4.2) ---------------------------------------------------
@requires_bandai
def test_case_2_has_the_walks_legs_and_the_punchs_arms_joint_by_joint(tmp_path):
    from motion_core import joint_map, load_motion

    report = build_questionnaire(load_questionnaire(EXAMPLES / "case_study.yaml"), tmp_path / "case",
                                 progress=False)
    cases = {s["id"]: s for s in report["stimuli"]}
    walk = load_motion(SHARED_DATA / "bandai" / "dataset-2" / "dataset-2_walk_feminine_001.bvh")
    punch = load_motion(SHARED_DATA / "bandai" / "actions" / "dataset-1_punch_normal_001.bvh")
    case2 = load_motion(tmp_path / "case" / cases["case2"]["motion"])
    case1 = load_motion(tmp_path / "case" / cases["case1"]["motion"])
    assert cases["case2"]["time_alignment"] == "UTW" and cases["case1"]["walk_frames"] == cases["case2"]["walk_frames"]
    start, stop = cases["case2"]["walk_frames"]
    a0, a1 = cases["case2"]["action_frames"]
    n = case2.n_frames
    assert n == stop - start and n == case1.n_frames
    jmap = joint_map(walk.skeleton)
    regions = jmap.joint_regions()
    # the punch's angles unwrapped and stretched to n frames, computed here without the library's UTW
    source = np.degrees(np.unwrap(np.radians(punch.values[a0:a1]), axis=0))
    t = np.linspace(0, a1 - a0 - 1, n)
    stretched = np.column_stack([np.interp(t, np.arange(a1 - a0), source[:, c]) for c in range(source.shape[1])])

    def same_angle(a, b):
        return np.abs((a - b + 180.0) % 360.0 - 180.0).max()

    checked = {"A": 0, "L": 0}
    for j, region in regions.items():
        cols = list(walk.skeleton.joint_columns(j))
        if region in ("L", "H") or (region == "T" and walk.skeleton.names[j] != "Hips"):
            assert same_angle(case2.values[:, cols], walk.values[start:stop, cols]) < 1e-3, walk.skeleton.names[j]
            assert same_angle(case2.values[:, cols], case1.values[:, cols]) < 1e-3
            checked["L"] += region == "L"
        elif region == "A":
            assert same_angle(case2.values[:, cols], stretched[:, cols]) < 1e-3, walk.skeleton.names[j]
            assert same_angle(case2.values[:, cols], case1.values[:, cols]) > 5.0     # not the walk's arms
            checked["A"] += 1
    assert checked == {"A": 8, "L": 8}
    study = load_study(tmp_path / "case" / "study.yaml")
    items = study.blocks[0].items
    assert [i.id for i in items] == ["case1", "case2", "case3"] and all(i.scale.max == 10 for i in items)
    assert all((tmp_path / "case" / i.media).is_file() for i in items)


def test_the_face_domain_runs_on_the_labs_own_videos_and_a_post_session_block(tmp_path):
    from stimuli.output import sha256, write_mp4

    (tmp_path / "face").mkdir()
    for k in (1, 2, 3):
        frames = np.full((6, 48, 64, 3), 40 * k, np.uint8)
        write_mp4(frames, tmp_path / "face" / f"case{k}.mp4", 30)
    spec = yaml.safe_load((EXAMPLES / "case_study.yaml").read_text())
    spec["blocks"] = [{"name": "face", "type": "questionnaire", "order": "shuffle", "instructions": "A travel agent.",
                       "items": [{"id": f"face{k}", "type": "rating", "question": "How valid?",
                                  "media": f"face/case{k}.mp4", "scale": {"min": 1, "max": 10}} for k in (1, 2, 3)]}]
    spec["post_session"] = [{"name": "about", "type": "questionnaire", "items": [
        {"id": "comments", "type": "free_text", "question": "Why?"}]}]
    report = build_questionnaire(validate_questionnaire(spec, base=tmp_path), tmp_path / "build", progress=False)
    assert [m["sha256"] for m in report["media"]] == [sha256(tmp_path / "face" / f"case{k}.mp4") for k in (1, 2, 3)]
    study = load_study(tmp_path / "build" / "study.yaml")
    assert [b.name for b in study.blocks] == ["face", "about"]
    assert {i.media for i in study.blocks[0].items} == {str(tmp_path / "build" / "media" / f"case{k}.mp4")
                                                         for k in (1, 2, 3)}
    simulate_sessions(tmp_path / "build" / "study.yaml", 12, tmp_path / "data")
    result = report_analysis(tmp_path / "data", tmp_path / "report", compute_questionnaire)
    one_way = result.anovas[result.anovas["test"].str.startswith("one-way")].iloc[0]
    assert (one_way["df1"], one_way["df2"]) == (2, 33)                    # 12 raters x 3 cases: F(2, 33)
    assert (tmp_path / "report" / "figure_9_6.png").is_file()


def test_the_additivity_example_ends_with_a_post_session_questionnaire():
    from studies.additivity.config import load_additivity

    study = load_additivity(ROOT / "studies" / "additivity" / "examples" / "synthetic.yaml")
    assert [b.name for b in study.post_session] == ["debrief"]
    assert {i.type for i in study.post_session[0].items} == {"choice", "agreement", "free_text"}


def test_answers_such_as_none_stay_text(tmp_path):
    from studies.simulation import simulate_sessions as shared

    spec = {"study": "nonestudy", "consent_values": CONSENT, "blocks": [{"name": "q", "type": "questionnaire", "items": [
        {"id": "pick", "type": "choice", "question": "Which?", "choices": ["None", "NA", "some"]},
        {"id": "note", "type": "free_text", "question": "Note?"}]}]}
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(spec))
    answers = lambda model, study, pid, session, rng: {0: "None", 1: "NA <b>&"}   # noqa: E731
    shared(path, 1, tmp_path / "data", answers=answers, model=RespondentModel())
    data = load_answers(tmp_path / "data").answers.answers
    assert data["response"].tolist()[0] == "None" and data["text_answer"].tolist()[1] == "NA <b>&"


def test_command_line_build_simulate_analyze_export_and_one_line_errors(tmp_path, capsys):
    from studies.cli import main

    assert main(["questionnaire", "build", str(EXAMPLES / "perceptual_validity.yaml"), "-o", str(tmp_path / "s"),
                 "--quiet"]) == 0
    model = tmp_path / "model.yaml"
    model.write_text(yaml.safe_dump({"item_means": {"e01": 9.0}, "noise": 0.1, "person_sd": 0.0}))
    assert main(["questionnaire", "simulate", str(tmp_path / "s"), "--participants", "4", "-o",
                 str(tmp_path / "d"), "--model", str(model)]) == 0
    assert set(load_sessions(tmp_path / "d").query("item_id == 'e01'")["response"].astype(int)) == {9}
    assert main(["questionnaire", "analyze", str(tmp_path / "d"), "-o", str(tmp_path / "r")]) == 0
    assert "F(17, 18)" in capsys.readouterr().out                       # 2 raters per group x 18 elements
    for fmt in ("long", "wide", "sav"):
        assert main(["questionnaire", "export", str(tmp_path / "d"), "-o", str(tmp_path / f"x.{fmt}"),
                     "--format", fmt]) == 0
    wide = pd.read_csv(tmp_path / "x.wide")
    assert len(wide) == 4 and "comments" not in wide.columns and set(wide["e01"]) == {9.0}
    model.write_text(yaml.safe_dump({"noise": -1}))
    assert main(["questionnaire", "simulate", str(tmp_path / "s"), "-o", str(tmp_path / "d2"),
                 "--model", str(model)]) == 2
    err = capsys.readouterr().err
    assert "model.yaml" in err and "noise" in err and len(err.strip().splitlines()) == 1
