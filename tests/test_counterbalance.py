"""Counterbalancing across participants (studies.counterbalance): the squares, the
config's errors, 24 participants balanced through the runner's own planning and
simulate's files, and through 24 real autopilot sessions recording their order and list,
and the reports' counts."""
import copy
import json
import math
from collections import Counter

import pytest

from studies.config import StudyConfigError, load_study, validate_study
from studies.counterbalance import (assign, latin_square, participant_number, permutation_rows, square,
                                    williams_square)

from .study_fixture import make_study, study_spec

CONDITIONS = (("HT", "happy"), ("full", "sad"))   # condition -> the video showing it


def balanced_spec(**counterbalance):
    """The fixture's study, cut to one validation stimulus and two walks each rated in two
    conditions, counterbalanced (block order and lists by default)."""
    spec = copy.deepcopy(study_spec())
    spec["blocks"][0]["stimuli"] = spec["blocks"][0]["stimuli"][:1]
    spec["blocks"][1]["stimuli"] = [{"id": f"{w}_{c}", "file": f"stim/{f}.mp4", "class": f, "condition": c,
                                     "item": w} for w in ("walk1", "walk2") for c, f in CONDITIONS]
    spec["counterbalance"] = counterbalance or {"blocks": ["validation", "ratings"], "lists": ["ratings"]}
    return spec


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    folder = tmp_path_factory.mktemp("balanced")
    make_study(folder)
    return folder


@pytest.mark.parametrize("n", range(1, 8))
def test_latin_and_williams_squares_hold_each_symbol_once_per_row_and_equally_often_per_column(n):
    for rows in (latin_square(n), williams_square(n)):
        assert all(sorted(row) == list(range(n)) for row in rows)
        for c in range(n):
            column = Counter(row[c] for row in rows)
            assert sorted(column) == list(range(n)) and len(set(column.values())) == 1
    assert len(latin_square(n)) == n
    assert len(williams_square(n)) == (2 * n if n % 2 and n > 1 else n)


@pytest.mark.parametrize("n", range(2, 8))
def test_williams_square_balances_first_order_carry_over(n):
    """Every block is immediately followed by every other one equally often (once for
    even n, twice for odd n); the cyclic Latin square does not do that from 3 on."""
    def follows(rows):
        return Counter((row[i], row[i + 1]) for row in rows for i in range(n - 1))

    pairs = follows(williams_square(n))
    assert len(pairs) == n * (n - 1) and set(pairs.values()) == {1 if n % 2 == 0 else 2}
    if n >= 3:
        assert len(follows(latin_square(n))) < n * (n - 1)


@pytest.mark.parametrize("n", range(1, 7))
def test_permutation_gives_every_order_once(n):
    rows = permutation_rows(n)
    assert len(rows) == len(set(rows)) == math.factorial(n) and all(sorted(r) == list(range(n)) for r in rows)
    assert square("permutation", n) == rows


def test_participant_numbers():
    assert [participant_number(p) for p in ("P001", "P024", "lab2P17", "7")] == [1, 24, 17, 7]
    for bad in ("ADA", "P000", "P1x"):
        with pytest.raises(Exception, match="does not end in a number of at least 1"):
            participant_number(bad)


def test_permutation_orders_three_blocks_six_ways(base):
    spec = balanced_spec(scheme="permutation", blocks=["validation", "ratings", "more"])
    spec["blocks"].append({**copy.deepcopy(spec["blocks"][0]), "name": "more"})
    study = validate_study(spec, base=base)
    orders = [assign(study, f"P{k:03d}").block_order for k in range(1, 13)]
    assert len(set(orders[:6])) == 6 and orders[6:] == orders[:6]
    assert {a.lists for a in (assign(study, "P001"),)} == {1}


@pytest.mark.parametrize("scheme, lists", [("williams", 3), ("latin", 3), ("permutation", 6)])
def test_lists_of_three_conditions_rotate_over_the_items(base, scheme, lists):
    """Three conditions over six items: n lists (the Latin square's rows also under
    williams, whose carry-over is about order) or n!; each participant sees every
    condition twice, and over the lists every item is seen in every condition equally often."""
    spec = balanced_spec(scheme=scheme, lists=["ratings"])
    spec["blocks"][1]["stimuli"] = [{"id": f"w{w}_{c}", "file": f"stim/{c}.mp4", "class": c, "condition": c,
                                     "item": f"w{w}"} for w in range(6) for c in ("neutral", "happy", "sad")]
    study = validate_study(spec, base=base)
    plans = [assign(study, f"P{k:03d}") for k in range(1, lists + 1)]
    assert {(a.orders, a.lists) for a in plans} == {(1, lists)} and len({a.list for a in plans}) == lists
    cells = Counter()
    for a in plans:
        shown = _items_conditions(study, f"P{a.number:03d}")
        assert len(shown) == 6 and set(Counter(shown.values()).values()) == {2}
        cells.update(shown.items())
    assert len(cells) == 18 and set(cells.values()) == {lists // 3}


def test_lists_can_rotate_classes_and_show_untagged_stimuli_to_everyone(base):
    """A neutral target translated towards two styles (the recognition study's design):
    each participant sees each target in one style, and the neutral walk always."""
    spec = balanced_spec(lists=["ratings"], rotate="class")
    spec["blocks"][1]["stimuli"] = [{"id": f"{c}_on{j}", "file": f"stim/{c}.mp4", "class": c,
                                     "condition": "translated", "item": f"target{j}"}
                                    for j in range(2) for c in ("happy", "sad")]
    spec["blocks"][1]["stimuli"].append({"id": "neutral_0", "file": "stim/neutral.mp4", "class": "neutral"})
    study = validate_study(spec, base=base)
    for pid in ("P001", "P002"):
        shown = [t.stimulus for t in study.trials(pid, 1) if t.block == "ratings"]
        assert sorted(s.cls for s in shown) == ["happy", "neutral", "sad"]
        assert {s.item: s.cls for s in shown if s.item} == assign(study, pid).conditions["ratings"]
    assert assign(study, "P001").conditions != assign(study, "P002").conditions


def test_blocks_outside_the_counterbalanced_ones_keep_their_place(base):
    spec = balanced_spec(scheme="latin", blocks=["ratings", "more"])
    spec["blocks"].append({**copy.deepcopy(spec["blocks"][0]), "name": "more"})
    study = validate_study(spec, base=base)
    orders = {assign(study, f"P{k:03d}").block_order for k in range(1, 5)}
    assert orders == {("validation", "ratings", "more"), ("validation", "more", "ratings")}
    trials = study.trials("P002", 1)
    assert [t.block for t in trials] == ["validation", "more", "ratings", "ratings", "ratings", "ratings"]
    assert [t.block_index for t in trials] == [0, 1, 2, 2, 2, 2]   # the part numbers shown follow the order


def test_a_study_without_counterbalance_is_planned_as_before(base):
    spec = balanced_spec()
    del spec["counterbalance"]
    study = validate_study(spec, base=base)
    assert assign(study, "P001") is None and assign(study, "ADA") is None
    assert len(study.trials("P001", 1)) == 5   # every stimulus: items without lists are only tags


def first_keys(model, study, pid, session, rng):
    """A simulated participant who answers every trial with key 1."""
    return {t.trial_index: "1" for t in study.trials(pid, session)}


def _items_conditions(study, pid):
    return {t.stimulus.item: t.stimulus.condition for t in study.trials(pid, 1) if t.stimulus.item}


def test_24_participants_use_every_order_and_list_equally_often(base, tmp_path):
    """Through the planning the runner uses (Study.trials and assign, which its header and
    rows record) and through simulate's files read back by the report's code."""
    from analysis.balance import assignments, balance_table
    from analysis.datafolder import DataFolder
    from studies.datafiles import read_rows
    from studies.simulation import simulate_sessions

    study = validate_study(balanced_spec(), base=base)
    cells, seen = Counter(), Counter()
    for k in range(1, 25):
        pid = f"P{k:03d}"
        a, trials = assign(study, pid), study.trials(pid, 1)
        cells[a.order, a.list] += 1
        blocks = [t.block for t in trials]
        assert sorted(set(blocks), key=blocks.index) == list(a.block_order)
        shown = _items_conditions(study, pid)
        assert shown == a.conditions["ratings"] and sorted(Counter(shown.values()).values()) == [1, 1]
        seen.update(t.stimulus.id for t in trials if t.block == "ratings")
    assert cells == {(o, li): 6 for o in (1, 2) for li in (1, 2)}
    assert set(seen.values()) == {12} and len(seen) == 4   # every item in every condition, equally often

    path = base / "study.yaml"
    path.write_text(json.dumps(balanced_spec()))
    data = tmp_path / "data"

    ids = simulate_sessions(path, 24, data, answers=first_keys, model=None, seed=1)
    assert ids == [f"P{k:03d}" for k in range(1, 25)]
    for pid in ("P001", "P004"):
        tsv = next(data.glob(f"sub-{pid}/ses-1/beh/*_beh.tsv"))
        header = json.loads(tsv.with_suffix(".json").read_text())["SessionInfo"]["counterbalance"]
        assert {r["counterbalance_list"] for r in read_rows(tsv)} == {str(header["list"])}
    folder = DataFolder(data)
    assert len(assignments(folder)) == 24
    table = balance_table(folder).data
    assert list(table["list_1"]) == [6, 6, 12] and list(table["list_2"]) == [6, 6, 12]
    assert list(table["total"]) == [12, 12, 24]
    assert "equally often (6 each)" in balance_table(folder).notes[0]


def test_an_unbalanced_sample_is_said_to_be(base, tmp_path):
    from analysis.balance import balance_table
    from analysis.datafolder import DataFolder
    from studies.simulation import simulate_sessions

    path = base / "study5.yaml"
    path.write_text(json.dumps(balanced_spec()))
    simulate_sessions(path, 5, tmp_path / "data", answers=first_keys, model=None)
    table = balance_table(DataFolder(tmp_path / "data"))
    assert "NOT balanced: from 1 to 2" in table.notes[0] and list(table.data["total"]) == [3, 2, 5]
    assert balance_table(DataFolder(tmp_path / "nothing")) is None


def test_the_report_shows_participants_per_order_and_list(base, tmp_path):
    """Through the shared driver every study type's report goes through
    (analysis.reporting.report_analysis), with a result whose page is the shared one."""
    from analysis.htmlreport import HtmlReport
    from analysis.reporting import report_analysis
    from analysis.results import AnalysisResult
    from studies.simulation import simulate_sessions

    class Result(AnalysisResult):
        report_name = "test report"

        def write_report(self, out, *, timing=None):
            return HtmlReport("t", synthetic=True).finish(out, timing)

    for name, spec in (("balanced", balanced_spec()), ("plain", {**balanced_spec(), "counterbalance": None})):
        path = base / f"{name}.yaml"
        path.write_text(json.dumps(spec))
        simulate_sessions(path, 8, tmp_path / name, answers=first_keys, model=None)
        report_analysis(tmp_path / name, tmp_path / f"{name}_out", lambda data: Result())
    page = (tmp_path / "balanced_out" / "report.html").read_text()
    assert "<h2>Counterbalancing</h2>" in page and "validation → ratings" in page and "List 2" in page
    assert "equally often (2 each)" in page and (tmp_path / "balanced_out" / "counterbalance.csv").exists()
    assert "Counterbalancing" not in (tmp_path / "plain_out" / "report.html").read_text()


def _spec_with(change):
    spec = balanced_spec()
    change(spec)
    return spec


def _extra_block(spec):
    spec["blocks"].append({**copy.deepcopy(spec["blocks"][0]), "name": f"b{len(spec['blocks'])}"})


@pytest.mark.parametrize("change, message", [
    (lambda s: s["counterbalance"].update(blocks=["validation", "rating"]),
     r"counterbalance.blocks\[1\]: no block named 'rating'; blocks are: validation, ratings"),
    (lambda s: s["counterbalance"].update(blocks=["ratings", "ratings"]),
     r"counterbalance.blocks\[1\]: block 'ratings' is named twice"),
    (lambda s: s["counterbalance"].update(blocks=["ratings"], lists=[]),
     r"counterbalance.blocks: needs at least 2 blocks to order; got only 'ratings'"),
    (lambda s: s.update(counterbalance={}), r"counterbalance: give blocks .* or lists"),
    (lambda s: s["counterbalance"].update(scheme="balanced"),
     r"counterbalance.scheme: must be one of 'williams', 'latin' or 'permutation'; got 'balanced'"),
    (lambda s: s["counterbalance"].update(order="latin"),
     r"counterbalance: unknown key 'order'; allowed: blocks, lists, rotate, scheme"),
    (lambda s: s["counterbalance"].update(lists=["validation"]),
     r"counterbalance.lists\[0\]: no stimulus of block 'validation' has an item"),
    (lambda s: s["blocks"][1]["stimuli"].pop(), r"counterbalance.lists\[0\]: item 'walk2' of block 'ratings' has 0 "
                                                 r"stimuli with condition 'full'; every item needs exactly one per "
                                                 r"condition \(HT, full\)"),
    (lambda s: s["blocks"][1]["stimuli"][1].update(condition="HT"),
     r"counterbalance.lists\[0\]: item 'walk1' of block 'ratings' has 2 stimuli with condition 'HT'"),
    (lambda s: s["blocks"][1]["stimuli"].extend([{**x, "id": x["id"] + "3", "item": "walk3"}
                                                 for x in s["blocks"][1]["stimuli"][:2]]),
     r"block 'ratings' has 3 items, not a multiple of its 2 condition values"),
    (lambda s: s["counterbalance"].update(rotate="class", lists=["ratings"]) or
     [x.update({"class": "happy"}) for x in s["blocks"][1]["stimuli"]],
     r"the items of block 'ratings' have one class only \('happy'\); lists rotate two or more"),
    (lambda s: s.update(participants=["P001", "ADA"]),
     r"participants\[1\]: 'ADA' does not end in a number of at least 1"),
    (lambda s: [_extra_block(s) for _ in range(5)] and s["counterbalance"].update(
        scheme="permutation", blocks=[b["name"] for b in s["blocks"]]),
     r"counterbalance.blocks: permutation orders at most 6 blocks \(5040 orders for 7\); use latin or williams"),
])
def test_bad_counterbalance_definitions(base, change, message):
    with pytest.raises(StudyConfigError, match=message):
        validate_study(_spec_with(change), base=base)


def test_a_bad_counterbalance_names_its_file_and_line(base):
    import yaml

    spec = balanced_spec(blocks=["validation", "ratingz"])
    path = base / "bad.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    line = next(k for k, text in enumerate(path.read_text().splitlines(), 1) if "ratingz" in text)
    with pytest.raises(StudyConfigError, match=rf"bad.yaml line {line}: counterbalance.blocks\[1\]: no block named"):
        load_study(path)


def test_a_participant_without_a_number_is_refused_before_a_window_opens(base):
    study = validate_study(balanced_spec(), base=base)
    from motion_core.errors import ParameterError

    with pytest.raises(ParameterError, match="'ADA' does not end in a number"):
        study.trials("ADA", 1)


@pytest.mark.slow
def test_24_real_autopilot_sessions_use_every_order_and_list_equally_often(base, tmp_path, monkeypatch):
    """24 real PsychoPy sessions (in this process, under Xvfb; the autopilot answers): each
    header's counterbalance and every row's counterbalance_list are what the runner's
    planning gives, the blocks come in the header's order with each item in its list's
    condition, and over the 24 every block order and list is used equally often (6 each),
    as the report's balance table, read from the real files, says."""
    from analysis.balance import balance_table
    from analysis.datafolder import DataFolder
    from studies.autopilot import Autopilot
    from studies.datafiles import read_rows
    from studies.session.runner import run_session

    from .autopilot_helpers import need_display
    from .test_trial_design import SHORT_FORM

    need_display()
    monkeypatch.setenv("AFFECTLAB_KEY_FILE", str(tmp_path / "key"))
    (base / "short_form.md").write_text(SHORT_FORM)   # one page: the shipped form is paged at every start
    spec = balanced_spec()
    spec["consent_form"] = "short_form.md"
    path = base / "real.yaml"
    path.write_text(json.dumps(spec))
    study = load_study(path)
    cells = Counter()
    for k in range(1, 25):
        pid = f"P{k:03d}"
        pilot = Autopilot({"consent": "agree", "fields": {"gender": "female", "age": "30"},
                           "responses": {"default": "random", "seed": k}, "delay_s": 0.0})
        outcome = run_session(path, participant=pid, data_dir=tmp_path / "data", autopilot=pilot)
        assert outcome.status == "completed" and outcome.participant_id == pid
        rows = read_rows(outcome.data_file)
        header = json.loads(open(outcome.data_file.replace(".tsv", ".json")).read())["SessionInfo"]["counterbalance"]
        planned = assign(study, pid)
        assert (header["scheme"], header["order"], header["list"], header["lists"]) == \
            ("williams", planned.order, planned.list, 2)
        blocks = [r["block"] for r in rows]
        assert sorted(set(blocks), key=blocks.index) == header["block_order"] == list(planned.block_order)
        assert {r["counterbalance_list"] for r in rows} == {str(planned.list)} and len(rows) == 3
        shown = {r["stimulus_id"].split("_")[0]: r["condition"] for r in rows if r["block"] == "ratings"}
        assert shown == header["conditions"]["ratings"] == _items_conditions(study, pid)
        cells[header["order"], header["list"]] += 1
    assert cells == {(o, li): 6 for o in (1, 2) for li in (1, 2)}
    table = balance_table(DataFolder(tmp_path / "data"))
    assert list(table.data["list_1"]) == [6, 6, 12] and list(table.data["list_2"]) == [6, 6, 12]
    assert "equally often (6 each)" in table.notes[0]