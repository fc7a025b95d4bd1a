"""The trial design from the study YAML (studies.session.design): fixation, inter-trial
interval, minimum viewing time, deadline with repeats and maximum presentation, in real
PsychoPy sessions under Xvfb and in simulated ones; bad designs refused naming the key."""
import dataclasses
import json

import pytest
import yaml

from consent.forms import REQUIRED_SECTIONS

from .study_fixture import study_spec
from .test_session_flow import stimuli  # noqa: F401 - the module's built stimuli (a fixture)

REFRESH = 1 / 60   # the study's nominal refresh: the screen flips at most this often


SHORT_FORM = "---\ntitle: A short form\nresearchers: Dr R\nethics: REB 42\n---\n" + "".join(
    f"## {section}\n" for section in REQUIRED_SECTIONS) + "\nOne line for every section.\n"


def tiny_spec(design, n_stimuli=2):
    """One choice block of ``n_stimuli`` trials with ``design`` as the block's design, and a
    one-page consent form (the shipped one is paged again at every start: seconds)."""
    spec = study_spec()
    spec["consent_form"] = "short_form.md"
    block = spec["blocks"][0]
    block["stimuli"] = block["stimuli"][:n_stimuli]
    block["design"] = design
    spec["blocks"] = [block]
    return spec


def write(folder, spec, name):
    (folder / "short_form.md").write_text(SHORT_FORM)
    path = folder / name
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def session(path, tmp_path, monkeypatch, plan, **options):
    from studies.autopilot import Autopilot
    from studies.session import run_session

    monkeypatch.setenv("AFFECTLAB_KEY_FILE", str(tmp_path / "key"))
    pilot = Autopilot({"consent": "agree", "fields": {"gender": "female", "age": "30"}, "delay_s": 0.02, **plan})
    return run_session(path, data_dir=tmp_path / "data", autopilot=pilot, **{"participant": "new", **options})


def test_fixation_interval_and_minimum_viewing_time_are_shown_as_planned(stimuli, tmp_path, monkeypatch):
    from studies.config import load_study
    from studies.datafiles import read_rows
    from studies.session.design import plan_trial

    design = {"fixation": {"duration_s": 0.3, "look": "dot", "size_px": 12, "colour": [255, 0, 0]},
              "iti_s": [0.25, 0.45], "min_view_s": 0.5, "max_presentation_s": 0.4, "deadline_s": 5.0}
    path = write(stimuli, tiny_spec(design), "shown.yaml")
    outcome = session(path, tmp_path, monkeypatch, {"press_early": True})
    assert outcome.status == "completed"
    rows = read_rows(outcome.data_file)
    study = load_study(path)
    assert len(rows) == 2
    for row, trial in zip(rows, study.trials(outcome.participant_id, 1)):
        assert float(row["fixation_s"]) == 0.3 and float(row["min_view_s"]) == 0.5
        assert float(row["deadline_s"]) == 5.0 and float(row["max_presentation_s"]) == 0.4
        # the range's draw is the one the session's seed gives this trial, and lies in the range
        assert float(row["iti_s"]) == plan_trial(study, trial, outcome.participant_id, 1).iti_s
        assert 0.25 <= float(row["iti_s"]) <= 0.45
        # what the flips show happened: each duration within one refresh of its plan
        assert abs(float(row["fixation_shown_s"]) - 0.3) <= REFRESH + 0.004, row
        assert abs(float(row["iti_shown_s"]) - float(row["iti_s"])) <= REFRESH + 0.004, row
        assert abs(float(row["stimulus_shown_s"]) - 0.4) <= REFRESH + 0.004, row   # gone before answers
        assert 0.5 <= float(row["answers_from_s"]) <= 0.5 + REFRESH + 0.004, row
        # the early key was ignored: the answer came after the minimum viewing time, unchanged
        assert int(row["early_keys"]) >= 1 and int(row["changes"]) == 0
        assert float(row["first_rt_s"]) >= 0.5
        assert row["timed_out"] == "false" and row["repeat_of"] == "n/a" and row["response"] != "n/a"
    header = __import__("json").loads(open(outcome.data_file.replace(".tsv", ".json")).read())
    assert header["SessionInfo"]["design"]["validation"]["fixation"]["look"] == "dot"
    assert header["timed_out"]["Description"].startswith("true when no answer")


def test_a_trial_not_answered_times_out_is_repeated_and_resumes(stimuli, tmp_path, monkeypatch):
    from analysis.datafolder import DataFolder
    from studies.datafiles import read_rows

    design = {"deadline_s": 2.0, "repeat_timed_out": True, "min_view_loops": 1}
    path = write(stimuli, tiny_spec(design), "deadline.yaml")
    # trial 0 is not answered; the experimenter stops the session at its repeat (trial 2)
    first = session(path, tmp_path, monkeypatch, {"responses": {"0": "none", "1": 2, "2": "escape"}})
    assert first.status == "aborted"
    rows = read_rows(first.data_file)
    assert [r["trial_index"] for r in rows] == ["0", "1"]
    late = rows[0]
    assert late["timed_out"] == "true" and late["response"] == "n/a" and late["rt_s"] == "n/a"
    assert late["response_key"] == "n/a" and late["deadline_s"] == "2.0" and late["confirmed_utc"] == "n/a"
    assert float(late["stimulus_shown_s"]) >= 2.0 - REFRESH and late["answers_from_s"] != "n/a"
    loop_s = float(late["min_view_s"])
    assert 0.5 < loop_s < 2.0   # one loop of the stimulus, in seconds
    assert rows[1]["timed_out"] == "false" and float(rows[1]["first_rt_s"]) >= loop_s
    resumed = session(path, tmp_path, monkeypatch, {"responses": {"2": 3}}, participant=first.participant_id,
                      resume=True)
    assert resumed.status == "completed"
    rows = read_rows(resumed.data_file)
    assert [(r["trial_index"], r["repeat_of"], r["attempt"]) for r in rows] == [("0", "n/a", "1"), ("1", "n/a", "1"),
                                                                                  ("2", "0", "2")]
    repeat = rows[2]
    assert repeat["stimulus_id"] == late["stimulus_id"] and repeat["response_key"] == "3"
    assert repeat["timed_out"] == "false"
    data = DataFolder(tmp_path / "data")
    assert sorted(data.trials["trial_index"]) == [1, 2]        # the timed-out row is not analysed
    assert len(data.session_rows(timed_out=True)) == 3
    timing = data.display_timing
    assert timing["timed_out"].tolist() == [1] and timing["repeats"].tolist() == [1]


def test_simulated_sessions_follow_the_design(tmp_path):
    from analysis.datafolder import DataFolder
    from analysis.sessions import load_sessions
    from studies.datafiles import read_rows
    from studies.simulation import simulate_sessions, trial_answers

    (tmp_path / "stim").mkdir()
    for s in ("neutral", "happy", "sad"):
        (tmp_path / "stim" / f"{s}.mp4").write_bytes(b"")   # simulated sessions never open a video
    spec = tiny_spec({"deadline_s": 2.0, "repeat_timed_out": True, "min_view_s": 1.5}, n_stimuli=3)
    spec["design"] = {"fixation": {"duration_s": 0.5}, "iti_s": 1.0}
    path = write(tmp_path, spec, "study.yaml")

    @dataclasses.dataclass
    class Model:
        key: str = "2"

    answers = trial_answers(lambda model, study, pid, session, rng, trials: (lambda trial: model.key))
    # simulated people pace to the deadline (about 1% too late): 100 of them give a few timeouts
    ids = simulate_sessions(path, 100, tmp_path / "data", answers=answers, model=Model(), seed=1)
    rows = [r for pid in ids for r in read_rows(next((tmp_path / "data" / f"sub-{pid}").rglob("*_beh.tsv")))]
    late = [r for r in rows if r["timed_out"] == "true"]
    repeats = [r for r in rows if r["repeat_of"] != "n/a"]
    assert late and all(r["response"] == "n/a" and r["rt_s"] == "n/a" for r in late)
    assert len(late) < 0.05 * len(rows)   # a time limit paces the answers; it does not drop most of them
    # as a real session records it: nothing confirmed; and a simulated participant pressed no key
    assert all(r["confirmed_utc"] == "n/a" and r["first_rt_s"] == "n/a" for r in late)
    # every timed-out planned trial is repeated once, with the same answer, after the block's trials
    assert len(repeats) == sum(r["repeat_of"] == "n/a" for r in late)
    assert all(int(r["trial_index"]) >= 3 for r in repeats)
    assert all(r["response_key"] == "2" for r in repeats if r["timed_out"] == "false")   # a repeat may time out too
    answered = [r for r in rows if r["timed_out"] == "false"]
    assert all(1.5 <= float(r["rt_s"]) <= 2.0 for r in answered)
    assert {r["fixation_s"] for r in rows} == {"0.5"} and {r["iti_s"] for r in rows} == {"1.0"}
    analysed = load_sessions(tmp_path / "data")
    assert len(analysed) == len(rows) - len(late) and analysed["response"].notna().all()
    assert DataFolder(tmp_path / "data").display_timing.empty   # simulated sessions have no display timing
    header = json.loads(next((tmp_path / "data" / f"sub-{ids[0]}").rglob("*_beh.json")).read_text())
    assert header["SessionInfo"]["design"]["validation"]["deadline_s"] == 2.0   # as the runner's header records it


@pytest.mark.parametrize("design, message", [
    ({"fixation": {"look": "square"}}, "blocks[0].design.fixation.look: must be one of 'cross' or 'dot'; got 'square'"),
    ({"iti_s": [2.0, 1.0]}, "blocks[0].design.iti_s: a range must be [lo, hi] with lo <= hi; got [2.0, 1.0]"),
    ({"iti_s": "long"}, "blocks[0].design.iti_s: must be seconds (a number) or a range [lo, hi] of seconds"),
    ({"deadline_s": 1.0, "min_view_s": 2.0}, "blocks[0].design.deadline_s: must be after min_view_s (2.0 s)"),
    ({"repeat_timed_out": True}, "blocks[0].design.repeat_timed_out: needs a deadline_s"),
    ({"min_view_s": 1.0, "min_view_loops": 1}, "blocks[0].design.min_view_loops: give min_view_s or min_view_loops"),
    ({"deadline": 3}, "blocks[0].design: unknown key 'deadline'; allowed: deadline_s, fixation, iti_s, "
                      "max_presentation_s, min_view_loops, min_view_s, repeat_timed_out"),
])
def test_a_bad_design_names_the_key_and_what_it_allows(tmp_path, design, message):
    from motion_core.errors import ConfigError
    from studies.config import load_study

    (tmp_path / "stim").mkdir()
    for s in ("neutral", "happy", "sad"):
        (tmp_path / "stim" / f"{s}.mp4").write_bytes(b"")
    path = write(tmp_path, tiny_spec(design), "study.yaml")
    with pytest.raises(ConfigError) as err:
        load_study(path)
    assert message in str(err.value) and "study.yaml" in str(err.value)


def test_a_block_changes_the_study_design_key_by_key(tmp_path):
    from studies.config import load_study

    (tmp_path / "stim").mkdir()
    for s in ("neutral", "happy", "sad"):
        (tmp_path / "stim" / f"{s}.mp4").write_bytes(b"")
    spec = study_spec()
    spec["design"] = {"fixation": {"duration_s": 0.5, "colour": [0, 255, 0]}, "deadline_s": 6.0}
    spec["blocks"][1]["design"] = {"fixation": {"look": "dot"}, "deadline_s": None}
    study = load_study(write(tmp_path, spec, "study.yaml"))
    first, second = (study.design_of(b) for b in study.blocks)
    assert first.fixation.look == "cross" and first.deadline_s == 6.0
    assert second.fixation.look == "dot" and second.fixation.duration_s == 0.5
    assert second.fixation.colour == (0, 255, 0) and second.deadline_s is None
