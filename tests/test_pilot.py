"""A lab's pilot of the whole path: the observer autopilot answers real PsychoPy windows
as ``simulate`` would, the sessions stay real but say they were piloted, and the analysis
runs on them; and the display timing every report shows, with and without the fields
newer sessions record."""
import json

import pandas as pd
import pytest

from analysis.datafolder import DataFolder
from analysis.htmlreport import HtmlReport
from analysis.sessions import load_sessions
from studies.additivity.build import build_study
from studies.additivity.config import validate_additivity

from .autopilot_helpers import need_display
from .conftest import ROOT

# the smallest study the additivity builder takes: two classes, three regions, one
# combination and its two singles (5 stimuli, 7 trials), tiny frames at 10 fps
TINY = {"study": "pilot", "seed": 1, "cycles_per_class": 2, "neutral": "neutral",
        "classes": {"neutral": {"walker": {"style": "neutral", "actors": 1, "trials": 1, "cycles": 3}},
                    "happy": {"walker": {"style": "happy", "actors": 1, "trials": 1, "cycles": 3}}},
        "regions": ["H", "A", "L"], "combinations": ["A", "L", "AL"],
        "display": {"width": 32, "height": 24, "dot_radius": 1, "line_width": 1, "fps": 10.0},
        "consent_values": json.loads((ROOT / "tests" / "consent_values.json").read_text())}


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    out = tmp_path_factory.mktemp("pilot") / "study"
    build_study(validate_additivity(TINY), out, progress=False)
    return out


def headers(data) -> dict:
    return {p.parts[-4][4:]: json.loads(p.read_text())["SessionInfo"] for p in sorted(data.rglob("*_beh.json"))}


@pytest.mark.slow
def test_observer_autopilot_pilots_the_whole_path(tiny, tmp_path, monkeypatch, cli):
    need_display()
    from studies.autopilot import Autopilot
    from studies.session.runner import run_session

    monkeypatch.setenv("AFFECTLAB_KEY_FILE", str(tmp_path / "key"))
    simulated = tmp_path / "simulated"
    assert cli("additivity", "simulate", tiny, "--participants", 4, "-o", simulated, "--seed", 3).returncode == 0
    data = tmp_path / "data"
    for _ in range(4):
        pilot = Autopilot({"responses": {"default": "observer", "seed": 3}, "delay_s": 0.01})
        outcome = run_session(tiny / "study.yaml", participant="new", data_dir=data, autopilot=pilot)
        assert outcome.status == "completed", outcome
    key = ["participant_id", "trial_index"]
    real = load_sessions(data).sort_values(key).reset_index(drop=True)
    sim = load_sessions(simulated).sort_values(key).reset_index(drop=True)
    assert real["participant_id"].nunique() == 4 and len(real) == len(sim)
    assert real[key + ["stimulus_id", "response_key"]].astype(str).equals(sim[key + ["stimulus_id", "response_key"]]
                                                                          .astype(str))
    people = [pd.read_csv(d / "participants.tsv", sep="\t")[["participant_id", "age", "gender"]]
              for d in (data, simulated)]
    assert people[0].equals(people[1])      # the observer typed the age and gender simulate wrote
    for info in headers(data).values():     # real sessions, each saying the autopilot answered it
        assert info["synthetic"] is False and info["autopilot"]["responses"] == "observer"
        assert info["autopilot"]["seed"] == 3 and info["autopilot"]["study_type"] == "additivity"
    proc = cli("additivity", "analyze", data, "-o", tmp_path / "report")
    assert proc.returncode == 0, proc.stderr
    # the same answers as simulate's, so the same validation: none of seed 3's four fails it
    assert "analysed 4 of 4 participants (excluded by validation: none)" in proc.stdout
    assert "autopilot answered the sessions of 4 of 4 participants (P001, P002, P003, P004)" in proc.stdout
    page = (tmp_path / "report" / "report.html").read_text()
    assert "autopilot answered the sessions of 4 of 4" in page and "The autopilot answered 4 of these sessions" in page
    timing = pd.read_csv(tmp_path / "report" / "display_timing.csv")
    assert list(timing["autopilot"]) == ["observer"] * 4 and (timing["trials"] == 7).all()


def test_observer_plan_refuses_what_simulate_never_gives(tiny, tmp_path):
    from motion_core.errors import ParameterError
    from studies.autopilot import Autopilot

    pilot = Autopilot({"responses": {"default": "observer"}})
    with pytest.raises(ParameterError, match=r"one of its participants \(P001, P002, ...\); got participant 'ada'"):
        pilot.start(tiny / "study.yaml", "ada")
    with pytest.raises(ParameterError, match="answers a session run"):
        pilot.begin("trial", trial_index=0, keys=["1", "2"])
    (tmp_path / "hand.yaml").write_text("study: x\n")
    with pytest.raises(ParameterError, match="needs a built study"):
        pilot.start(tmp_path / "hand.yaml", "P001")


SCREEN = {"measured_frame_rate_hz": 59.94, "nominal_frame_rate_hz": 60}


def give_timing(data, pid: str, dropped, *, repeated=None, backend=None) -> None:
    """Give ``pid``'s simulated session what a real one records: the screen in its header,
    dropped frames and frame intervals in its rows, and, when given, the newer fields
    (``repeated_frames`` per trial, the header's ``clock.keyboard_backend``)."""
    sidecar = next((data / f"sub-{pid}").rglob("*_beh.json"))
    doc = json.loads(sidecar.read_text())
    doc["SessionInfo"].update(screen=SCREEN, synthetic=False, **({"clock": {"name": "ptb", "keyboard_backend": backend}}
                                                               if backend else {}))
    sidecar.write_text(json.dumps(doc))
    tsv = sidecar.with_suffix(".tsv")
    table = pd.read_csv(tsv, sep="\t", dtype=str, keep_default_na=False)
    table["dropped_frames"] = [str(dropped[k % len(dropped)]) for k in range(len(table))]
    table["frame_interval_mean_ms"] = "16.683"
    if repeated is not None:
        table["repeated_frames"] = [str(repeated[k % len(repeated)]) for k in range(len(table))]
    table.to_csv(tsv, sep="\t", index=False)


def test_display_timing_reads_new_fields_and_says_what_was_not_recorded(tiny, tmp_path, cli):
    data = tmp_path / "data"
    assert cli("additivity", "simulate", tiny, "--participants", 3, "-o", data, "--seed", 3).returncode == 0
    (data / "dataset_description.json").write_text(json.dumps({"Name": "pilot", "BIDSVersion": "1.9.0"}))
    give_timing(data, "P001", [0, 5], repeated=[0, 1], backend="ptb <script>")   # one trial drops 5 frames
    give_timing(data, "P002", [0], backend="iohub")        # an older runner: no repeated_frames column
    give_timing(data, "P003", [0])                         # nor a keyboard backend in its header
    # the section every report ends with (HtmlReport.finish), without a type's whole analysis
    report, out = HtmlReport("Pilot report", synthetic=False), tmp_path / "report"
    out.mkdir()
    report.finish(out, DataFolder(data).display_timing)
    timing = pd.read_csv(out / "display_timing.csv")
    assert list(timing["keyboard_backend"]) == ["ptb <script>", "iohub", "not recorded"]
    rows = load_sessions(data)
    assert timing["dropped_frames"].tolist() == [float(sum(5 * (k % 2) for k in range(len(rows) // 3))), 0.0, 0.0]
    assert timing.loc[0, "repeated_frames"] == sum(k % 2 for k in range(len(rows) // 3))
    assert timing["repeated_frames"].isna().tolist() == [False, True, True]   # empty: not recorded
    assert timing["refreshes"].notna().all() and (timing["trials"] == len(rows) // 3).all()
    page = (out / "report.html").read_text()
    section = page[page.index("<h2>Display timing</h2>"):]
    assert "ptb &lt;script&gt;" in section and "<script>" not in page
    assert "keyboard: iohub (1 session), not recorded (1 session), ptb &lt;script&gt; (1 session)" in section
    assert "not recorded in 2 session(s)" in section and "refresh measured at 59.9–59.9 Hz (nominal 60 Hz)" in section
    assert "A trial dropped more than 3 frames in P001 (session 1)." in section
    assert "More than 1% of the refreshes were dropped in P001 (session 1)." in section
    assert "P002 (session 1)" not in section and "autopilot answered" not in section


def test_every_built_in_type_has_the_observer_simulate_uses():
    from studies.study_types import registry

    for name in ("additivity", "style", "recognition", "questionnaire"):
        answers, model = registry.get(name).observer()
        assert callable(answers) and type(model).__module__ == f"studies.{name}.simulate"


def test_observer_answers_a_repeat_as_the_trial_it_repeats():
    # a repeat's own index is the next free one, which in simulate's session may be another
    # trial's repeat: the observer must answer the trial repeated, as simulate does
    from studies.autopilot import Autopilot

    pilot = Autopilot({"responses": {"default": "observer"}, "delay_s": 0.0})
    pilot.observer = {0: "1", 1: "2", 7: "1"}   # 7: simulate's repeat of trial 0
    pilot.begin("trial", trial_index=7, repeat_of=1, keys=["1", "2"], values=None, arrows=False, midpoint=0)
    pilot.begin("trial", trial_index=0, repeat_of=None, keys=["1", "2"], values=None, arrows=False, midpoint=0)
    assert [key for _, key in pilot.queue] == ["2", "return", "1", "return"]


def test_a_timed_out_trial_counts_its_refreshes_in_the_dropped_share():
    from analysis.display_timing import session_timing

    # an answered trial of 1 s and a timed-out one shown 2 s, at 10 ms a refresh; the timed-out
    # trial has no answer time, but its drops count, so its refreshes must too
    table = pd.DataFrame({"dropped_frames": ["0", "3"], "rt_s": ["1.0", "n/a"], "frame_interval_mean_ms": ["10", "10"],
                          "timed_out": ["false", "true"], "stimulus_shown_s": ["1.0", "2.0"],
                          "repeat_of": ["n/a", "n/a"]})
    row = session_timing("P001", {"session": 1}, table)
    assert row["refreshes"] == 300 and row["dropped_percent"] == pytest.approx(1.0) and row["timed_out"] == 1
