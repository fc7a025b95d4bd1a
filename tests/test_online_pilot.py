"""``affectlab online pilot``: the real page (Debian's Chromium, Playwright) driven against
a pilot server (``online serve --allow-pilot`` as a subprocess on 127.0.0.1) for the small
study of tests/online_helpers.py made an additivity study (its ratings with conditions):
two participants, one by keys and one by the mouse; their sessions are complete, written
simulated, answered as ``additivity simulate`` answers the same participants and seed, and
``additivity analyze`` reads the folder and says SIMULATED."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.browser_helpers import CHROMIUM
from tests.online_helpers import OnlineServer, make_online_study, study_spec

pytestmark = [pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Debian's chromium is not installed at {CHROMIUM} "
                                                                f"(scripts/setup.sh installs it)"),
              pytest.mark.slow]
SEED = 3


def run_cli(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "studies", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def additivity_study(folder):
    """The online test study with rating stimuli in additivity conditions, written as by
    ``affectlab additivity build`` (its first line names the type)."""
    spec = study_spec()
    ratings = next(b for b in spec["blocks"] if b["name"] == "ratings")
    ratings["stimuli"] = [{"id": f"{c}_{k}", "file": f"stimuli/{c}.mp4", "class": c, "condition": k}
                          for c in ("happy", "sad") for k in ("neutral", "full", "A", "L", "AL")]
    make_online_study(folder, spec)
    path = folder / "study.yaml"
    path.write_text("# written by 'affectlab additivity build'\n" + path.read_text(encoding="utf-8"), encoding="utf-8")
    return folder


@pytest.fixture(scope="module")
def piloted(tmp_path_factory):
    from studies.online.site import build_site

    base = tmp_path_factory.mktemp("pilot")
    build_site(additivity_study(base / "study"), base / "site")
    server = OnlineServer(base / "site", base / "data", base / "identity.key", "--allow-pilot")
    token = next(line.split()[-1] for line in server.proc.stdout if line.startswith("pilot token:"))
    try:
        run = run_cli("online", "pilot", base / "site", "--server", server.base, "--pilot-token", token,
                      "--participants", 2, "--seed", SEED)
        refused = {name: _consent(server.base, headers) for name, headers in
                   (("none", {}), ("wrong", {"X-Affectlab-Pilot-Token": token[:-1] + "x"}))}
    finally:
        server.stop()
    yield base, run, refused


def _consent(base, headers):
    """A participant's consent posted to the pilot server by hand: (status, error)."""
    import urllib.error
    import urllib.request

    body = {"platform": "id", "platform_id": "someone-real", "agreed": True, "fields": {"gender": "female", "age": 30},
            "browser": {"refresh_hz": 60, "width": 1280, "height": 800, "device_pixel_ratio": 1, "user_agent": "x",
                        "touch": False, "mobile": False}, "tab": "tab-real-1"}
    request = urllib.request.Request(f"{base}/api/consent", data=json.dumps(body).encode(), method="POST",
                                     headers={"Content-Type": "application/json", **headers})
    try:
        with urllib.request.urlopen(request, timeout=10) as answer:
            return answer.status, None
    except urllib.error.HTTPError as exc:
        return exc.code, json.loads(exc.read())["error"]


def sessions(folder):
    from studies.datafiles import read_rows

    return {tsv.parts[-4][4:]: (read_rows(tsv), json.loads(tsv.with_suffix(".json").read_text())["SessionInfo"])
            for tsv in sorted(folder.glob("sub-*/ses-1/beh/*_beh.tsv"))}


def test_pilot_sessions_are_complete_simulated_and_answered_as_the_observer(piloted):
    from studies.autopilot import Autopilot

    base, run, _ = piloted
    assert run.returncode == 0, run.stderr
    lines = run.stdout.strip().splitlines()
    assert lines[0].startswith("pilot 1/2: P001 completed") and "by keys" in lines[0]
    assert lines[1].startswith("pilot 2/2: P002 completed") and "by mouse" in lines[1]
    assert "(SIMULATED)" in lines[-1]
    from studies.additivity.simulate import simulate_sessions

    simulate_sessions(base / "study" / "study.yaml", 2, base / "sim", seed=SEED)   # as 'additivity simulate'
    piloted_, simulated = sessions(base / "data"), sessions(base / "sim")
    assert sorted(piloted_) == ["P001", "P002"]
    for pid, (rows, header) in piloted_.items():
        assert header["synthetic"] is True and header["completed_utc"]
        assert header["autopilot"]["driver"] == "affectlab online pilot" and header["autopilot"]["seed"] == SEED
        assert header["autopilot"]["input"] == ("keys" if pid == "P001" else "mouse")
        assert header["online"]["browser"]["user_agent"]
        assert len({r["trial_index"] for r in rows}) == len(rows) == len(simulated[pid][0])   # each trial once
        answers = {r["trial_index"]: (r["response"], r["text_answer"]) for r in rows}
        assert answers == {r["trial_index"]: (r["response"], r["text_answer"]) for r in simulated[pid][0]}
        lab = Autopilot({"responses": {"default": "observer", "seed": SEED}})   # the lab's observer autopilot
        lab.start(base / "study" / "study.yaml", pid)
        assert {int(r["trial_index"]): r["response_key"] for r in rows if r["item_id"] == "n/a"} == \
            {k: str(v) for k, v in lab.observer.items() if k in {int(r["trial_index"]) for r in rows
                                                                  if r["item_id"] == "n/a"}}
    assert len({r["response"] for r in piloted_["P001"][0] if r["block"] == "ratings"}) > 1   # not one key always
    sources = {r["response_source"] for r in piloted_["P002"][0] if r["item_id"] in ("looked_at", "easy", "fun")}
    assert sources == {"mouse"}


def test_the_pilot_folder_is_analysed_as_simulated_and_never_takes_a_real_session(piloted, capsys):
    from studies.cli import main

    base, run, refused = piloted
    assert run.returncode == 0, run.stderr
    assert main(["additivity", "analyze", str(base / "data"), "-o", str(base / "report")]) == 0
    assert "analysed 2 of 2 participants" in capsys.readouterr().out
    assert "SIMULATED DATA" in (base / "report" / "report.html").read_text(encoding="utf-8")
    # a real participant can never claim to be a pilot, nor be written beside the pilots
    for name, (status, error) in refused.items():
        assert status == 403 and "pilot token" in error, name
    assert sorted(sessions(base / "data")) == ["P001", "P002"]
    assert main(["online", "serve", str(base / "site"), "--data", str(base / "data"), "--key-file",
                 str(base / "identity.key")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "holds simulated sessions" in err[0]


def test_pilot_bad_input_is_one_line_and_status_2(piloted, capsys):
    from studies.cli import main

    base = piloted[0]

    def pilot(*extra):
        status = main(["online", "pilot", str(base / "site"), "--server", "http://127.0.0.1:9", "--pilot-token", "x",
                       "--participants", "1", *map(str, extra)])
        return status, capsys.readouterr().err.strip().splitlines()

    status, err = pilot()
    assert status == 2 and len(err) == 1 and "--server" in err[0] and "did not answer" in err[0]
    model = base / "observers.yaml"
    model.write_text("noise: 0.5\nceiling: [1]\n", encoding="utf-8")
    status, err = pilot("--model", model)
    assert status == 2 and len(err) == 1 and "line 2" in err[0] and "ceiling" in err[0], err
    from studies.online.pilot import load_model
    from studies.study_types import registry

    model.write_text("noise: 0\nclasses: {happy: {weights: {H: 0.5, T: 0.5, A: 0.5, L: 0.5}, offset: 0.1}}\n",
                     encoding="utf-8")
    read = load_model(registry.get("additivity"), model)
    assert read.noise == 0 and read.classes["happy"]["offset"] == 0.1 and read.ceiling == 1.0
