"""affectlab reproduce: the page promises every figure and number of the published-values
file, labels simulated figures, escapes what comes from data, reuses finished parts;
the comparison rules; the simulated raters and experts it relies on."""
from __future__ import annotations

import html
import json
import re
from pathlib import Path

import numpy as np
import pytest

from motion_core.errors import ConfigError
from studies.cli import main
from studies.reproduce.published import Published, load_published
from studies.reproduce.results import Reproduced, compare

HOSTILE = "<script>alert('x')</script>"


@pytest.fixture
def hostile_walker(monkeypatch):
    """The walker's walks named with markup, so their names reach the page as data."""
    import motion_core

    from studies.reproduce import data

    original = motion_core.generate_walk

    def generate(style="neutral", **kw):
        walk = original(style, **kw)
        return walk.with_values(walk.values, name=HOSTILE + walk.name)

    data._cached_walks.cache_clear()
    monkeypatch.setattr(motion_core, "generate_walk", generate)
    yield
    data._cached_walks.cache_clear()


def test_quick_chapter_5_lists_every_promise_labels_and_escapes(tmp_path, hostile_walker, capsys):
    out = tmp_path / "repro"
    assert main(["reproduce", "--quick", "--chapter", "5", "-o", str(out), "--quiet"]) == 0
    page = (out / "index.html").read_text(encoding="utf-8")
    chapter = load_published().chapter(5)
    # every figure and table of the chapter is on the page: drawn, or listed with the reason
    for item in chapter.items:
        assert html.escape(item.label) in page, item.id
        if not item.reproduced:
            assert html.escape(item.reason, quote=True) in page, item.id
    drawn = re.findall(r"<div class='fig'><div><img src='([^']+)' alt='([^']+)'>", page)
    labels = {alt for _, alt in drawn}
    assert {i.label for i in chapter.items if i.reproduced} <= labels
    for src, _ in drawn:
        assert (out / src).is_file(), src
    # every number: one row each, none left unreproduced
    rows = {r["id"]: r for r in _csv_rows(out / "comparison.csv")}
    assert set(rows) == {v.id for v in chapter.values}
    assert all(r["status"] in ("agrees", "differs") for r in rows.values()), rows
    assert all(r["reason"] for r in rows.values())
    for v in chapter.values:
        assert html.escape(v.quantity, quote=True) in page
    # simulated figures say so, in the page and in the saved result
    result = json.loads((out / "ch5" / "perception" / "result.json").read_text())
    assert {f["item"] for f in result["figures"] if f["simulated"]} >= {"fig_5_5", "fig_5_6", "fig_5_7", "fig_5_8",
                                                                         "fig_5_9", "table_5_2"}
    for block in re.findall(r"<div class='fig'>.*?</div></div>", page):
        if any(f"Fig. 5.{k}" in block for k in (5, 6, 7, 8, 9)):
            assert "SIMULATED participants" in block
    # names from the data are escaped, never markup
    assert HOSTILE not in page
    assert html.escape(HOSTILE, quote=True) in page
    # a rerun with the same inputs reuses both parts
    assert main(["reproduce", "--quick", "--chapter", "5", "-o", str(out), "--quiet"]) == 0
    assert "2 parts: 0 computed, 2 reused in" in capsys.readouterr().out
    parts = json.loads((out / "summary.json").read_text())["parts"]
    assert [p["status"] for p in parts] == ["reused", "reused"]


def _csv_rows(path):
    import csv

    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def test_comparison_rules():
    p = load_published()
    anova = p.value("f5_5_anova_happy")                       # F(13, 294) = 20.07, within 30%
    assert compare(anova, Reproduced(22.0, df=(13, 294), data="d")).status == "agrees"
    far = compare(anova, Reproduced(40.0, df=(13, 294), data="Bandai"))
    assert far.status == "differs" and "simulated participants: Bandai" in far.reason
    assert far.difference == pytest.approx((40.0 - 20.07) / (0.3 * 20.07))
    wrong_df = compare(anova, Reproduced(20.07, df=(13, 300), data="d"))
    assert wrong_df.status == "differs" and wrong_df.reason.startswith("degrees of freedom differ")
    assert compare(p.value("t6_3_4"), Reproduced(1.6)).status == "cannot"         # no drunk walks
    assert compare(anova, Reproduced(float("nan"))).reason == "not reproduced in this run"


def test_values_of_parts_not_run_are_not_run_not_cannot(tmp_path, monkeypatch, capsys):
    """--part runs one part; the values the other would give are "not run", and the parts
    are counted as they went (the tour's "2 parts (0 reused)" for one run, one skipped)."""
    from studies.reproduce import registry
    from studies.reproduce.results import PartResult

    fake = registry.Chapter(4, (registry.Part("first", run=lambda ctx, folder: PartResult()),
                                registry.Part("second", run=lambda ctx, folder: PartResult())))
    monkeypatch.setattr(registry, "chapter", lambda n: fake)
    assert main(["reproduce", "-o", str(tmp_path / "r"), "--chapter", "4", "--part", "first", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "2 parts: 1 computed, 0 reused, 1 not run in" in out
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    values = load_published().chapter(4).values
    assert summary["part_counts"] == {"computed": 1, "reused": 0, "skipped": 1, "failed": 0}
    assert summary["counts"]["notrun"] == sum(v.cannot is None for v in values) > 0
    assert summary["counts"]["cannot"] == sum(v.cannot is not None for v in values)
    assert f"{summary['counts']['notrun']} not run (their parts were not run)" in out
    rows = [r for r in _csv_rows(tmp_path / "r" / "comparison.csv") if r["status"] == "notrun"]
    assert rows and all("ch4.second" in r["reason"] for r in rows)
    page = (tmp_path / "r" / "index.html").read_text(encoding="utf-8")
    assert "<th>not run</th>" in page and "1 computed, 0 reused, 1 not run" in page


def test_published_values_refuse_a_value_without_tolerance_or_reason():
    from motion_core.infrastructure.schema import validate_config

    value = {"id": "x1", "quantity": "q", "kind": "F", "value": 1.0, "df": [1, 2],
             "where": {"section": "4.5", "page": 86, "item": "text"}}
    data = {"thesis": "t", "errata": [], "chapters": [{"number": 4, "title": "t", "items": [], "values": [value]}]}
    with pytest.raises(ConfigError, match="needs a 'tolerance'"):
        validate_config(Published, data)
    value["tolerance"] = {"rel": 0.1}
    value["erratum"] = "nosuch"
    with pytest.raises(ConfigError, match="unknown erratum 'nosuch'"):
        validate_config(Published, data)


def test_confusion_choices_reproduce_table_5_2_with_three_different_raters():
    from studies.simulation import confusion_choices

    table = {"happy": {"happy": 0.96, "neutral": 0.04, "sad": 0.0}, "neutral": {"happy": 0.0, "neutral": 0.92, "sad": 0.08},
             "sad": {"happy": 0.0, "neutral": 0.0, "sad": 1.0}}
    answers = confusion_choices(table, 25, np.random.default_rng(3))
    wrong = [i for i, a in enumerate(answers) if any(a[s] != s for s in a)]
    assert len(wrong) == 3                                    # 1 + 2 misses on three different raters
    assert sum(a["neutral"] == "sad" for a in answers) == 2


def test_bad_data_folder_is_one_line(tmp_path, capsys):
    assert main(["reproduce", "-o", str(tmp_path / "o"), "--data", str(tmp_path), "--chapter", "5"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "holds neither dataset-1 nor dataset-2" in err[0]


def test_simulated_experts_go_through_the_editor_store_and_eq_7_5(tmp_path):
    from motion_core import generate_walk, write_bvh
    from motion_core.cycles import walk_cycles
    from studies.editor.aggregate import aggregate_sessions
    from studies.editor.simulate import ExpertModel, simulate_expert_sessions

    neutral = walk_cycles(generate_walk("neutral", cycles=3, fps=30))[0]
    write_bvh(neutral, tmp_path / "neutral.bvh")
    model = ExpertModel(p_first=1.0, p_last=1.0, extra_features=0.0)   # every expert uses every entry
    ids = simulate_expert_sessions(tmp_path / "neutral.bvh", tmp_path / "sessions", 3, model=model, seed=1)
    agg = aggregate_sessions(tmp_path / "sessions", tmp_path / "agg")
    assert ids == ["SIM001", "SIM002", "SIM003"] and agg.experts["sad"] == ids
    sad = agg.table[agg.table["theme"] == "sad"]
    assert (sad["experts"] == 3).all()                          # each entry by all three
    assert {"shoulders", "head", "neck", "wrists", "elbows"} <= set(sad["body_part"])   # Table 7.4's sad parts


def test_style_observer_themes_take_their_own_slopes():
    from studies.style.simulate import StyleObserver

    model = StyleObserver(base=0.1, slope_w=0.3, themes={"sad": {"slope_w": 0.6}})
    assert model.level(4, 1.0, 10, theme="sad") == pytest.approx(0.1 + 0.6 + 0.3 * 0.4)
    assert model.level(4, 1.0, 10, theme="happy") == pytest.approx(0.1 + 0.3 + 0.3 * 0.4)


def test_part_warnings_keep_ours_and_leave_out_third_party_deprecations(tmp_path):
    """The chapter 9 page listed "48 x Pandas4Warning: The inplace keyword in
    DataFrame.dropna is deprecated" (pandas, about a call inside pingouin)."""
    import warnings

    import pandas as pd

    from studies.reproduce import registry
    from studies.reproduce.results import PartResult

    def run(ctx, folder):
        pd.DataFrame({"a": [1.0, None]}).dropna(inplace=True)       # pandas may warn here (filename: this test)
        exec(compile("import warnings\nwarnings.warn('old keyword', DeprecationWarning)\n"
                     "warnings.warn('will change', FutureWarning)\n", "/site-packages/pingouin/x.py", "exec"))
        warnings.warn("CoTW: constant within a segment", UserWarning)
        exec(compile("import warnings\nwarnings.warn('fit did not converge', RuntimeWarning)\n",
                     "/site-packages/statsmodels/y.py", "exec"))
        exec(compile("import warnings\nwarnings.warn('our own deprecation', DeprecationWarning)\n",
                     str(registry.package_folder("studies") / "reproduce" / "z.py"), "exec"))
        return PartResult()

    ctx = registry.RunContext(tmp_path, quick=True, progress=False)
    _, note = registry._run_collecting_warnings(registry.Part("p", run=run), ctx, tmp_path)
    assert "UserWarning: CoTW" in note and "RuntimeWarning: fit did not converge" in note
    assert "DeprecationWarning: our own deprecation" in note
    assert "old keyword" not in note and "will change" not in note


def test_every_parts_inputs_can_be_named_on_partial_data(tmp_path):
    """Every part's ``inputs`` on a data folder with only an empty dataset-2 lists files
    (maybe none) rather than failing: the manifest's hash comes before the part runs."""
    from studies.reproduce.registry import CHAPTER_MODULES, RunContext, chapter

    (tmp_path / "dataset-2").mkdir()
    ctx = RunContext(tmp_path / "out", quick=True, data=tmp_path, progress=False)
    for n in CHAPTER_MODULES:
        for part in chapter(n).parts:
            assert all(Path(p).is_file() for p in part.inputs(ctx)), part.name


def test_a_part_whose_inputs_fail_is_one_failed_part_not_a_traceback(tmp_path, monkeypatch, capsys):
    from studies.reproduce import registry
    from studies.reproduce.results import PartResult

    def broken(ctx):
        return [][0]

    fake = registry.Chapter(4, (registry.Part("broken", run=lambda ctx, folder: PartResult(), inputs=broken),
                                registry.Part("fine", run=lambda ctx, folder: PartResult())))
    monkeypatch.setattr(registry, "chapter", lambda n: fake)
    assert main(["reproduce", "-o", str(tmp_path / "r"), "--chapter", "4", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "parts that could not run: ch4.broken" in out
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["part_counts"] == {"computed": 1, "reused": 0, "skipped": 0, "failed": 1}
    failed = next(p for p in summary["parts"] if p["name"] == "ch4.broken")
    assert failed["error"].startswith("IndexError: list index out of range (at test_reproduce.py:")


def test_a_failed_or_skipped_part_marks_only_its_own_values(tmp_path, monkeypatch, capsys):
    """Values are tied to the part that gives them (its last saved result): of a chosen
    part that failed, "part ch4.first failed: <why>"; of a skipped one, "not run"; the
    values of a part that ran are compared as usual."""
    from motion_core.errors import ParameterError
    from studies.reproduce import registry
    from studies.reproduce.results import PartResult

    free = [v.id for v in load_published().chapter(4).values if v.cannot is None]
    a, b = free[:2]
    broken = {"first": False}

    def first(ctx, folder):
        if broken["first"]:
            raise ParameterError("no walks here")
        return PartResult(values={a: Reproduced(1.0)})

    fake = registry.Chapter(4, (registry.Part("first", run=first),
                                registry.Part("second", run=lambda ctx, folder: PartResult(values={b: Reproduced(2.0)}))))
    monkeypatch.setattr(registry, "chapter", lambda n: fake)
    out = tmp_path / "r"
    assert main(["reproduce", "-o", str(out), "--chapter", "4", "--quiet"]) == 0
    manifest = json.loads((out / "manifest.json").read_text())
    manifest["parts"]["ch4.second"]["hash"] = "stale"        # second has no current saved result
    (out / "manifest.json").write_text(json.dumps(manifest))
    broken["first"] = True
    assert main(["reproduce", "-o", str(out), "--chapter", "4", "--quiet", "--part", "first", "--force"]) == 0
    rows = {r["id"]: r for r in _csv_rows(out / "comparison.csv")}
    assert rows[a]["status"] == "cannot" and rows[a]["reason"] == "part ch4.first failed: ParameterError: no walks here", rows[a]
    assert rows[b]["status"] == "notrun" and "ch4.second" in rows[b]["reason"], rows[b]
    assert all(rows[i]["reason"] == "not reproduced in this run" for i in free[2:])

    fresh = tmp_path / "fresh"          # without --part and no saved result: the failure is the reason
    assert main(["reproduce", "-o", str(fresh), "--chapter", "4", "--quiet"]) == 0
    rows = {r["id"]: r for r in _csv_rows(fresh / "comparison.csv")}
    assert rows[b]["status"] != "cannot"
    assert all(rows[i]["reason"] == "part ch4.first failed: ParameterError: no walks here" for i in [a, *free[2:]])
    assert "0 not run" in capsys.readouterr().out


def test_a_library_upgrade_recomputes_a_part(tmp_path, monkeypatch, capsys):
    from studies.reproduce import registry
    from studies.reproduce.results import PartResult

    fake = registry.Chapter(4, (registry.Part("only", run=lambda ctx, folder: PartResult()),))
    monkeypatch.setattr(registry, "chapter", lambda n: fake)
    args = ["reproduce", "-o", str(tmp_path / "r"), "--chapter", "4", "--quiet"]
    assert main(args) == 0 and main(args) == 0
    assert "1 part: 0 computed, 1 reused" in capsys.readouterr().out
    versions = registry.library_versions()
    assert {"numpy", "scipy", "pandas", "statsmodels", "pingouin", "scikit-learn", "matplotlib",
            "seaborn"} <= set(versions)
    monkeypatch.setattr(registry, "library_versions", lambda: {**versions, "numpy": "0.0.1"})
    assert main(args) == 0
    assert "1 part: 1 computed, 0 reused" in capsys.readouterr().out


def test_session_files_past_the_kept_studies_are_pruned(tmp_path):
    from studies.reproduce.registry import KEEP_SESSIONS, prune_sessions

    for k in (1, KEEP_SESSIONS, KEEP_SESSIONS + 1):
        (tmp_path / f"study_{k:03d}" / "sub-P001").mkdir(parents=True)
        prune_sessions(tmp_path / f"study_{k:03d}", k)
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"study_{1:03d}", f"study_{KEEP_SESSIONS:03d}"]
