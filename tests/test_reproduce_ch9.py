"""affectlab reproduce, chapter 9: the perceptual-validity questionnaire and the case study
are built, answered by simulated respondents and analysed; every published value of the
chapter gets a verdict, the figures say SIMULATED, reruns reuse the parts, and the
reported F is the one the saved session files give."""
from __future__ import annotations

import json
import re

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from studies.cli import main
from studies.reproduce.published import load_published
from studies.reproduce.results import PartResult, Reproduced, compare

from .conftest import BANDAI, requires_bandai


def _run(out, *extra):
    return main(["reproduce", "-o", str(out), "--quick", "--chapter", "9", "--quiet", *extra])


@pytest.fixture(scope="module")
def walker_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce_ch9")
    assert _run(out) == 0
    return out


def _sessions(folder) -> pd.DataFrame:
    """Every row of the session files under ``folder``, read directly (not by the analysis)."""
    files = sorted(folder.glob("sub-*/ses-*/beh/*_beh.tsv"))
    assert files
    return pd.concat([pd.read_csv(f, sep="\t", dtype=str) for f in files], ignore_index=True)


def test_every_chapter_9_value_has_a_verdict_and_the_figures_say_simulated(walker_run):
    table = pd.read_csv(walker_run / "comparison.csv")
    ch9 = table[table["chapter"] == 9].set_index("id")
    ids = {v.id for v in load_published().chapter(9).values}
    assert set(ch9.index) == ids
    assert set(ch9["status"]) <= {"agrees", "differs", "cannot"}
    for key in ("f9_2_anova_experienced", "f9_2_anova_naive", "f9_2_anova_all", "f9_3_anova_experienced",
                "f9_3_anova_naive", "f9_3_anova_all", "ch9_approval", "ch9_raters", "ch9_case_raters"):
        assert ch9.loc[key, "status"] in ("agrees", "differs"), key
    assert ch9.loc["ch9_raters", "reproduced_value"] == 22 and ch9.loc["ch9_case_raters", "reproduced_value"] == 23
    # the walker has no punch: the body's three cases cannot be compared; the face never can
    for key in ("f9_6_anova_body", "f9_6_body_case3_rise"):
        assert ch9.loc[key, "status"] == "cannot" and "punch" in ch9.loc[key, "reason"]
    assert ch9.loc["f9_6_anova_face", "status"] == "cannot" and "iFACE" in ch9.loc["f9_6_anova_face", "reason"]
    # the thesis's total df is read as its erratum, not as another design
    assert "F(17, 180)" in ch9.loc["f9_2_anova_naive", "reproduced"]
    assert "erratum ch9_total_df" in ch9.loc["f9_2_anova_naive", "reason"]

    page = (walker_run / "index.html").read_text()
    for part, item in (("significance", "fig_9_2"), ("significance", "fig_9_3"), ("case_study", "fig_9_6")):
        file = f"ch9/{part}/{item}.png"
        assert (walker_run / file).is_file()
        figure = re.search(rf"<img src='{re.escape(file)}'.*?</div></div>", page, re.DOTALL)
        assert figure and "SIMULATED participants" in figure.group(0), item
    assert "SYNTHETIC walker" in re.search(r"<img src='ch9/case_study/fig_9_6.png'.*?</div></div>", page,
                                           re.DOTALL).group(0)


def test_the_reported_f_is_the_median_over_the_saved_session_files(walker_run):
    result = PartResult.from_dict(json.loads((walker_run / "ch9" / "significance" / "result.json").read_text()))
    studies = sorted((walker_run / "ch9" / "significance" / "sessions").glob("study-*"))
    assert len(studies) == 8
    naive, components = [], []
    for folder in studies:
        rows = _sessions(folder)
        rated = rows[(rows["block"] == "significance") & (rows["question_type"] == "item_rating")].copy()
        rated["value"] = rated["response"].astype(float)
        d = rated[rated["group"] == "naive"]
        assert d["participant_id"].nunique() == 11
        naive.append(stats.f_oneway(*[g["value"] for _, g in d.groupby("item_id")]).statistic)
        scores = rated[rated["group"] == "experienced"].groupby(["participant_id", "item_group"])["value"].mean()
        components.append(stats.f_oneway(*[g for _, g in scores.groupby(level="item_group")]).statistic)
    per_study = pd.read_csv(walker_run / "ch9" / "significance" / "studies_anovas.csv")
    oneway = per_study[per_study["test"].str.startswith("one-way") & (per_study["group"] == "naive")
                       & (per_study["factor"] == "item")]
    assert oneway["F"].to_numpy() == pytest.approx(naive, rel=1e-9)
    got = result.values["f9_2_anova_naive"]
    assert got.value == pytest.approx(np.median(naive), rel=1e-9)
    assert got.df == (17, 180) and got.printed_df == (17, 197)
    assert got.low == pytest.approx(np.percentile(naive, 2.5)) and got.simulated
    assert result.values["f9_3_anova_experienced"].value == pytest.approx(np.median(components), rel=1e-9)
    assert result.values["f9_3_anova_experienced"].df == (3, 40)


def test_a_rerun_reuses_both_parts(walker_run, capsys):
    manifest = json.loads((walker_run / "manifest.json").read_text())
    assert {"ch9.significance", "ch9.case_study"} <= set(manifest["parts"])
    capsys.readouterr()
    assert _run(walker_run) == 0
    assert "2 parts: 0 computed, 2 reused in" in capsys.readouterr().out
    summary = json.loads((walker_run / "summary.json").read_text())
    assert {p["name"]: p["status"] for p in summary["parts"]} == {"ch9.significance": "reused",
                                                                   "ch9.case_study": "reused"}
    assert json.loads((walker_run / "manifest.json").read_text())["parts"] == manifest["parts"]


def test_the_respondents_keep_the_texts_shapes_and_the_published_f():
    from studies.questionnaire.config import load_questionnaire
    from studies.reproduce.ch9 import PV_EXAMPLE, components, respondents
    from studies.reproduce.ch9_model import expected_f, rating_moments

    pub = load_published()
    model = respondents(pub)
    comps = components(load_questionnaire(PV_EXAMPLE))
    elements = [i for ids in comps.values() for i in ids]
    means = {"experienced": pd.Series({i: model.item_means[i] for i in elements})}
    means["naive"] = means["experienced"] + pd.Series(model.group_shifts["naive"])
    assert means["experienced"].idxmax() == "e10" and means["naive"].idxmax() == "e09"       # 9.4.1
    assert means["experienced"].idxmin() == means["naive"].idxmin() == "e13"
    by_component = means["experienced"].groupby({i: c for c, ids in comps.items() for i in ids}).mean()
    assert by_component.idxmax() == "internal consistency" and by_component.idxmin() == "external consistency"
    sd = np.hypot(model.noise, model.person_sd)
    levels = [[elements.index(i) for i in ids] for ids in comps.values()]
    for group, m in means.items():
        mu = m[elements].to_numpy()
        assert expected_f(mu, [[k] for k in range(18)], 11, model.noise, model.person_sd) == pytest.approx(
            pub.value(f"f9_2_anova_{group}").value, rel=1e-3)
        assert expected_f(mu, levels, 11, model.noise, model.person_sd) == pytest.approx(
            pub.value(f"f9_3_anova_{group}").value, rel=1e-3)
    case = {c: rating_moments(model.item_means[c], sd)[0][0] for c in ("case1", "case2", "case3")}
    assert case["case1"] > case["case3"] > case["case2"]
    assert 100 * (case["case3"] / case["case2"] - 1) == pytest.approx(16.0, abs=0.1)


def test_a_df_the_thesis_printed_by_its_erratum_is_not_a_different_design():
    v = load_published().value("f9_2_anova_experienced")          # F(17, 197) = 2.42, total df as printed
    ok = compare(v, Reproduced(2.5, df=(17, 180), printed_df=(17, 197), data="d"))
    assert ok.status == "agrees" and "thesis printed (17, 197) (erratum ch9_total_df)" in ok.reason
    assert compare(v, Reproduced(2.5, df=(17, 180), data="d")).reason.startswith("degrees of freedom differ")
    assert compare(v, Reproduced(2.5, df=(17, 180), printed_df=(17, 190), data="d")).status == "differs"
    far = compare(v, Reproduced(9.0, df=(17, 180), printed_df=(17, 197), data="d"))
    assert far.status == "differs" and far.reason.endswith("(erratum ch9_total_df)")
    back = PartResult.from_dict(json.loads(json.dumps(PartResult({"x": ok.reproduced}).to_dict())))
    assert back.values["x"] == ok.reproduced


@requires_bandai
def test_on_bandai_case_2_joins_the_punch_and_the_body_f_matches_the_sessions(tmp_path):
    from studies.reproduce.ch9 import run_case_study
    from studies.reproduce.registry import RunContext

    if not (BANDAI / "actions" / "dataset-1_punch_normal_001.bvh").is_file():
        pytest.skip(f"no punching clip in {BANDAI / 'actions'}")
    ctx = RunContext(tmp_path, quick=True, data=BANDAI, progress=False)
    result = run_case_study(ctx, tmp_path / "case")
    build = json.loads((tmp_path / "case" / "study" / "build_report.json").read_text())
    case2 = next(s for s in build["stimuli"] if s["id"] == "case2")
    assert case2["action"] == "dataset-1_punch_normal_001" and case2["regions"] == "A"
    assert set(result.missing) == {"f9_6_anova_face"}
    body = result.values["f9_6_anova_body"]
    assert body.df == (2, 66) and body.printed_df is None
    fs = []
    for folder in sorted((tmp_path / "case" / "sessions").glob("study-*")):
        rows = _sessions(folder)
        rated = rows[(rows["block"] == "body") & (rows["question_type"] == "item_rating")]
        fs.append(stats.f_oneway(*[g["response"].astype(float) for _, g in rated.groupby("item_id")]).statistic)
    assert body.value == pytest.approx(np.median(fs), rel=1e-9)
    assert compare(load_published().value("f9_6_anova_body"), body).status in ("agrees", "differs")


def test_partial_bandai_data_leaves_the_case_study_out_with_a_reason(tmp_path):
    """A data folder with only an empty dataset-2: no data set has feminine and tired
    walks, so the case study has no body cases and says why, and the run ends."""
    (tmp_path / "bandai" / "dataset-2").mkdir(parents=True)
    out = tmp_path / "out"
    assert _run(out, "--data", str(tmp_path / "bandai"), "--part", "case_study") == 0
    summary = json.loads((out / "summary.json").read_text())
    assert {p["name"]: p["status"] for p in summary["parts"]}["ch9.case_study"] == "computed"
    rows = pd.read_csv(out / "comparison.csv").set_index("id")
    for key in ("f9_6_anova_body", "f9_6_body_case3_rise", "ch9_case_raters"):
        assert rows.loc[key, "status"] == "cannot" and "feminine and tired" in rows.loc[key, "reason"], key
