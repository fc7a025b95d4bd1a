"""A lab's pilot of the whole path: the observer autopilot answers real PsychoPy windows
as ``simulate`` would, the sessions stay real but say they were piloted, and the analysis
runs on them; and the display timing every report shows, with and without the fields
newer sessions record."""
import json

import pandas as pd
import pytest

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
        "display": {"width": 32, "height": 24, "dot_radius": 1, "line_width": 1, "fps": 10.0,
                    "window_width": 640, "window_height": 480},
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
    expected = cli("additivity", "analyze", simulated, "-o", tmp_path / "simulated_report").stdout.splitlines()[0]
    assert proc.stdout.splitlines()[0].replace(str(tmp_path / "report"), "R") == \
        expected.replace(str(tmp_path / "simulated_report"), "R")
    assert "analysed 4 of 4 participants" in proc.stdout
    assert "4 of 4 participants were answered by the autopilot (P001, P002, P003, P004)" in proc.stdout
    page = (tmp_path / "report" / "report.html").read_text()
    assert "answered by the autopilot" in page and "4 session(s) were answered by the autopilot" in page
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
