"""The online data server (issue 23, ``affectlab online serve``): a whole session posted
trial by trial, on a real uvicorn server on 127.0.0.1 and through Starlette's test
client, for an additivity and a questionnaire study built small; the data folder holds
the rows a simulated session of the same participant with the same answers holds (every
column but the timing), passes the BIDS validator, and never holds the platform id.
Hostile posts are refused in one line with nothing written; a retry is written once; a
reload resumes the same participant and session with one attempt more; a second tab is
refused; ``participant contact`` and ``participant withdraw`` work for an online
participant."""
from __future__ import annotations

import json
import shutil
import subprocess
import threading
import time
from pathlib import Path

import httpx
import pytest
import yaml

from studies.datafiles import _cell, read_rows

from .conftest import ROOT, run_cli

BROWSER = {"refresh_hz": 60.0, "width": 1280, "height": 800, "device_pixel_ratio": 2, "user_agent": "Mozilla/5.0 test",
           "touch": False, "mobile": False}
TIMING = {"response_source": "keyboard", "rt_s": 1.25, "first_rt_s": 0.8, "changes": 1, "loops_seen": 1,
          "onset_s": 12.0, "frame_interval_mean_ms": 16.7, "frame_interval_sd_ms": 0.4, "repeated_frames": 0,
          "dropped_frames": 0, "fixation_shown_s": 0, "iti_shown_s": 0, "answers_from_s": 0, "early_keys": 0,
          "stimulus_shown_s": 1.25}
SAME = ("participant_id", "session", "attempt", "block", "trial_index", "practice", "stimulus_id", "class",
        "condition", "regions", "question_type", "item_id", "item_group", "group", "counterbalance_list", "response",
        "text_answer", "fixation_s", "iti_s", "min_view_s", "deadline_s", "max_presentation_s", "timed_out",
        "repeat_of", "seed", "software_version")
"""The columns a simulated session and an online one with the same answers share (all but timing)."""
PROLIFIC = "5f2b9c0e1d3a4b5c6d7e8f90"


def _example(kind, name):
    return yaml.safe_load((ROOT / "studies" / kind / "examples" / name).read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """An additivity study (two classes, one substitution, a post-session questionnaire)
    and the perceptual-validity questionnaire, built small, each as a site folder."""
    from studies.additivity.build import build_study
    from studies.additivity.config import load_additivity
    from studies.questionnaire.build import build_questionnaire
    from studies.questionnaire.config import load_questionnaire

    base = tmp_path_factory.mktemp("online")
    spec = _example("additivity", "synthetic.yaml")
    spec["classes"] = {k: spec["classes"][k] for k in ("neutral", "happy")}
    for entry in spec["classes"].values():
        entry["walker"].update(actors=1, trials=1, cycles=3, fps=30)
    spec.update(cycles_per_class=2, combinations=["H"], regions=["H", "T"], display={"width": 96, "height": 72})
    (base / "additivity.yaml").write_text(yaml.safe_dump(spec))
    build_study(load_additivity(base / "additivity.yaml"), base / "additivity", progress=False)
    (base / "questionnaire.yaml").write_text(yaml.safe_dump(_example("questionnaire", "perceptual_validity.yaml")))
    build_questionnaire(load_questionnaire(base / "questionnaire.yaml"), base / "questionnaire", progress=False)
    sites = {}
    for kind in ("additivity", "questionnaire"):
        shutil.copytree(base / kind, base / f"site_{kind}" / "study")
        (base / f"site_{kind}" / "index.html").write_text("<!DOCTYPE html><title>page</title>")
        sites[kind] = base / f"site_{kind}"
    deadline = base / "site_deadline"   # the additivity study with a deadline and repeats of timed-out trials
    shutil.copytree(base / "additivity", deadline / "study")
    study = yaml.safe_load((deadline / "study" / "study.yaml").read_text())
    study["design"] = {"deadline_s": 6.0, "repeat_timed_out": True, "iti_s": [0.5, 1.0]}
    (deadline / "study" / "study.yaml").write_text(yaml.safe_dump(study))
    sites["deadline"] = deadline
    return sites


class Folders:
    def __init__(self, tmp_path):
        self.data, self.private, self.key = tmp_path / "data", tmp_path / "private", tmp_path / "identity.key"

    def cli(self, *args, stdin=""):
        return run_cli(*args, "--data", self.data, "--private", self.private, "--key-file", self.key, stdin=stdin)


def _client(site, folders, allow_pilot=False, **app_args):
    import warnings

    with warnings.catch_warnings():   # starlette 1.x would have httpx2, not installed here: httpx works as well
        warnings.simplefilter("ignore")
        from starlette.testclient import TestClient
    from studies.online.server import OnlineStudy, create_app

    online = OnlineStudy(site, folders.data, folders.private, folders.key, completion_code="C0DE42",
                         allow_pilot=allow_pilot)
    return TestClient(create_app(online, **app_args), base_url="http://127.0.0.1"), online


def _consent(client, platform_id=PROLIFIC, tab="tab-one-1", headers=None, **changes):
    body = {"platform": "prolific", "platform_id": platform_id, "study_id": "a" * 24, "session_id": "b" * 24,
            "agreed": True, "fields": {"gender": "female", "age": 31, "programme": "psychology"},
            "browser": BROWSER, "tab": tab, **changes}
    return client.post("/api/consent", json=body, headers=headers)


def _row(entry, answer) -> dict:
    """The row the page posts for ``entry`` answered ``answer`` (a stimulus trial's key, an item's answer)."""
    if entry["kind"] == "stimulus":
        q = entry["question"]
        if q["type"] == "choice":
            return {**TIMING, "response": next(c["label"] for c in q["choices"] if c["key"] == str(answer)),
                    "response_key": str(answer)}
        return {**TIMING, "response": int(answer), "response_key": str(int(answer))}
    timing = {k: TIMING[k] for k in ("response_source", "rt_s", "first_rt_s", "changes")}
    if entry["item"]["typed"]:
        return {**timing, "text_answer": str(answer)}
    return {**timing, "response": answer}


def _post(client, token, index, row, tab="tab-one-1"):
    return client.post("/api/trial", json={"trial_index": index, "tab": tab, "row": row},
                       headers={"X-Affectlab-Participant-Token": token})


def _simulated(site, kind):
    """Participant P001 as 'simulate' draws them, and the rows it writes."""
    from studies.counterbalance import assign, list_cell
    from studies.config import load_study
    from studies.simulation import simulated_participant

    if kind == "additivity":
        from studies.additivity.simulate import ObserverModel as Model, observer_answers as answers
    else:
        from studies.questionnaire.simulate import RespondentModel as Model, respondent_answers as answers
    path = site / "study" / "study.yaml"
    person = simulated_participant(path, "P001", answers=answers, model=Model())
    cell = list_cell(assign(load_study(path), "P001"))
    return person, [{**r, "counterbalance_list": cell} for r in person.rows]


def _whole_session(client, site, kind, folders):
    person, expected = _simulated(site, kind)
    reply = _consent(client)
    assert reply.status_code == 200, reply.text
    answer = reply.json()
    assert answer["participant_id"] == "P001" and answer["session"] == 1
    entries = {t["trial_index"]: t for t in answer["plan"]["trials"]}
    for index, given in person.answers.items():
        done = _post(client, answer["token"], index, _row(entries[index], given))
        assert done.status_code == 200 and done.json() == {"ok": True, "trial_index": index, "duplicate": False}, \
            done.text
    finished = client.post("/api/finish", headers={"X-Affectlab-Participant-Token": answer["token"],
                                                   "X-Affectlab-Tab": "tab-one-1"})
    assert finished.status_code == 200, finished.text
    assert finished.json()["completion_url"] == "https://app.prolific.com/submissions/complete?cc=C0DE42"
    tsv = next(folders.data.glob("sub-P001/ses-1/beh/*_beh.tsv"))
    rows = read_rows(tsv)
    assert [int(r["trial_index"]) for r in rows] == list(person.answers)
    for got, want in zip(rows, expected):
        items = want["item_id"] if "item_id" in want else None
        columns = SAME + (() if items else ("response_key",))   # simulate writes an item's label as its key
        assert {c: got[c] for c in columns} == {c: _cell(want.get(c, "n/a")) for c in columns}, got["trial_index"]
    assert rows[0]["rt_s"] == "1.2500" and rows[0]["first_rt_s"] == "0.8000"
    return tsv


def _no_platform_id_in(*folders):
    for folder in folders:
        for path in Path(folder).rglob("*"):
            if path.is_file():
                assert PROLIFIC.encode() not in path.read_bytes(), path


@pytest.fixture
def real_server(built, tmp_path):
    """``serve`` on 127.0.0.1 in a thread (a real uvicorn server), stopped after the test."""
    from studies.online.server import serve

    folders, started, holder = Folders(tmp_path), threading.Event(), {}

    def announce(url):
        holder["url"] = url

    def ready(server):
        holder["server"] = server
        started.set()

    thread = threading.Thread(target=serve, args=(built["additivity"], folders.data, folders.private, folders.key),
                              kwargs={"announce": announce, "ready": ready, "completion_code": "C0DE42"}, daemon=True)
    thread.start()
    assert started.wait(30)
    with httpx.Client(base_url=holder["url"], timeout=10) as client:
        for _ in range(100):   # until uvicorn listens
            try:
                client.get("/api/study")
                break
            except httpx.TransportError:
                time.sleep(0.05)
        yield client, folders
    holder["server"].should_exit = True
    thread.join(10)


def test_a_whole_session_on_a_real_server_writes_the_rows_of_a_simulated_session(built, real_server):
    client, folders = real_server
    assert client.get("/").headers["content-security-policy"].startswith("default-src 'self'")
    info = client.get("/api/study").json()
    assert [f["name"] for f in info["fields"]] == ["gender", "age", "programme", "year", "nationality"]
    assert "Perception of affect from limb motion" in info["consent_pages"][0] and len(info["consent_pages"]) >= 9
    tsv = _whole_session(client, built["additivity"], "additivity", folders)
    header = json.loads(tsv.with_suffix(".json").read_text())["SessionInfo"]
    assert header["synthetic"] is False and header["autopilot"] is None and header["completed_utc"]
    assert header["study_type"] == "additivity" and header["online"]["platform"] == "prolific"
    assert header["online"]["browser"]["device_pixel_ratio"] == 2.0 and header["trials"] >= len(read_rows(tsv))
    _no_platform_id_in(folders.data, folders.private)
    contact = folders.cli("participant", "contact", "P001")
    assert contact.returncode == 0 and f"platform_id\t{PROLIFIC}" in contact.stdout, contact.stderr
    if shutil.which("bids-validator"):
        proc = subprocess.run(["bids-validator", str(folders.data), "--json", "--ignoreNiftiHeaders"],
                              capture_output=True, text=True, timeout=300)
        errors = json.loads(proc.stdout)["issues"]["errors"]
        assert errors == [], [(e["key"], e.get("reason")) for e in errors]


def test_a_questionnaire_session_writes_the_rows_of_a_simulated_session(built, tmp_path):
    folders = Folders(tmp_path)
    client, _ = _client(built["questionnaire"], folders)
    tsv = _whole_session(client, built["questionnaire"], "questionnaire", folders)
    rows = read_rows(tsv)
    assert {r["question_type"] for r in rows} >= {"item_choice", "item_rating"}
    assert rows[-1]["group"] in ("experienced", "naive")


def test_hostile_posts_are_refused_in_one_line_and_nothing_is_written(built, tmp_path):
    folders = Folders(tmp_path)
    client, _ = _client(built["additivity"], folders)
    answer = _consent(client).json()
    token, plan = answer["token"], answer["plan"]
    entries = plan["trials"]
    choice = next(t for t in entries if t["kind"] == "stimulus" and t["question"]["type"] == "choice")
    rating = next(t for t in entries if t["kind"] == "stimulus" and t["question"]["type"] == "rating")
    comment = next(t for t in entries if t["kind"] == "item" and t["item"]["type"] == "free_text")
    assert _post(client, token, choice["trial_index"], _row(choice, 1)).status_code == 200
    tsv = next(folders.data.glob("sub-P001/ses-1/beh/*_beh.tsv"))
    before = tsv.read_bytes()
    other = _consent(client, platform_id="6a" + PROLIFIC[2:], tab="tab-two-2").json()
    cases = [
        (403, {"X-Affectlab-Participant-Token": "made-up-token"}, {"trial_index": rating["trial_index"],
                                                                   "row": _row(rating, 3)}),
        # another participant's token from this tab, this participant's from the other's tab
        (409, {"X-Affectlab-Participant-Token": other["token"]}, {"trial_index": rating["trial_index"],
                                                                  "row": _row(rating, 3)}),
        (409, {}, {"trial_index": rating["trial_index"], "tab": "tab-two-2", "row": _row(rating, 3)}),
        (400, {}, {"trial_index": rating["trial_index"], "tab": None, "row": _row(rating, 3)}),
        (400, {}, {"trial_index": len(entries) + 5, "row": _row(rating, 3)}),
        (422, {}, {"trial_index": rating["trial_index"], "row": {**_row(choice, 1), "response": "furious"}}),
        (422, {}, {"trial_index": rating["trial_index"], "row": _row(rating, 99)}),
        (422, {}, {"trial_index": rating["trial_index"], "row": {**_row(rating, 3), "rt_s": -1}}),
        (422, {}, {"trial_index": rating["trial_index"], "row": {**_row(rating, 3), "class": "happy"}}),
        (422, {}, {"trial_index": rating["trial_index"], "row": {**_row(rating, 3), "timed_out": True}}),
        (422, {}, {"trial_index": comment["trial_index"], "row": _row(comment, "x" * 301)}),
    ]
    for status, headers, body in cases:
        reply = client.post("/api/trial", json={"tab": "tab-one-1", **body},
                            headers={"X-Affectlab-Participant-Token": token, **headers})
        assert reply.status_code == status, (body, reply.text)
        assert list(reply.json()) == ["error"] and "\n" not in reply.json()["error"]
    nan = client.post("/api/trial", content=json.dumps({"trial_index": rating["trial_index"], "tab": "tab-one-1",
                                                        "row": {**_row(rating, 3), "rt_s": float("nan")}}),
                      headers={"X-Affectlab-Participant-Token": token, "content-type": "application/json"})
    assert nan.status_code == 422 and list(nan.json()) == ["error"]
    huge = client.post("/api/trial", content=b'{"row": "' + b"x" * (10 << 20) + b'"}',
                       headers={"X-Affectlab-Participant-Token": token})
    assert huge.status_code == 413 and list(huge.json()) == ["error"]
    evil = client.get("/api/study", headers={"host": "evil.example"})
    assert evil.status_code == 400 and list(evil.json()) == ["error"]
    forged = client.post("/api/consent", content=json.dumps({"platform": "id"}), headers={"content-type": "text/plain"})
    assert forged.status_code == 415 and list(forged.json()) == ["error"]
    across = client.get("/api/study", headers={"origin": "https://evil.example"})
    assert across.status_code == 403 and list(across.json()) == ["error"]
    assert client.get("/study/study.yaml").status_code == 404   # only the stimuli the study names are served
    assert tsv.read_bytes() == before
    assert len(read_rows(next(folders.data.glob(f"sub-{other['participant_id']}/ses-1/beh/*_beh.tsv")))) == 0
    script = "<script>alert(1)</script>\ttab"
    assert _post(client, token, comment["trial_index"], _row(comment, script)).status_code == 200
    stored = read_rows(tsv)[-1]["text_answer"]
    assert stored == "<script>alert(1)</script> tab"   # stored as typed (a report escapes it when it shows it)


def test_a_retry_is_written_once_and_another_answer_refused(built, tmp_path):
    folders = Folders(tmp_path)
    client, _ = _client(built["additivity"], folders)
    answer = _consent(client).json()
    first = answer["plan"]["trials"][0]
    assert _post(client, answer["token"], 0, _row(first, 1)).json()["duplicate"] is False
    again = _post(client, answer["token"], 0, _row(first, 1))
    assert again.status_code == 200 and again.json()["duplicate"] is True
    changed = _post(client, answer["token"], 0, _row(first, 2))
    assert changed.status_code == 409 and "another answer" in changed.json()["error"]
    assert len(read_rows(next(folders.data.glob("sub-P001/ses-1/beh/*_beh.tsv")))) == 1


def test_a_reload_resumes_and_a_second_tab_is_refused(built, tmp_path, monkeypatch):
    import studies.online.server as server

    folders = Folders(tmp_path)
    client, _ = _client(built["additivity"], folders)
    first = _consent(client).json()
    entries = first["plan"]["trials"]
    for entry in entries[:2]:
        assert _post(client, first["token"], entry["trial_index"], _row(entry, 1)).status_code == 200
    second_tab = _consent(client, tab="tab-other-9")
    assert second_tab.status_code == 409 and "another tab" in second_tab.json()["error"]
    reload = _consent(client)   # the same tab after a reload: the same participant and session
    assert reload.status_code == 200
    resumed = reload.json()
    assert (resumed["participant_id"], resumed["session"], resumed["plan"]["attempt"]) == ("P001", 1, 2)
    assert resumed["plan"]["confirmed"] == [0, 1]
    assert _post(client, first["token"], 2, _row(entries[2], 1)).status_code == 403   # the old token is gone
    assert _post(client, resumed["token"], 2, _row(entries[2], 1)).status_code == 200
    again = client.post("/api/resume", json={"tab": "tab-one-1"},
                        headers={"X-Affectlab-Participant-Token": resumed["token"]})
    assert again.status_code == 200 and again.json()["plan"]["attempt"] == 3
    early = client.post("/api/finish", headers={"X-Affectlab-Participant-Token": resumed["token"],
                                                "X-Affectlab-Tab": "tab-one-1"})
    assert early.status_code == 409 and "not stored yet" in early.json()["error"]
    monkeypatch.setattr(server, "LIVE_S", 0.0)   # the first tab went quiet: a new tab takes the session over
    taken = _consent(client, tab="tab-other-9")
    assert taken.status_code == 200 and taken.json()["plan"]["attempt"] == 4
    rows = read_rows(next(folders.data.glob("sub-P001/ses-1/beh/*_beh.tsv")))
    assert [(r["trial_index"], r["attempt"]) for r in rows] == [("0", "1"), ("1", "1"), ("2", "2")]


def test_a_timed_out_trial_is_repeated_at_the_end_of_its_block(built, tmp_path):
    folders = Folders(tmp_path)
    client, online = _client(built["deadline"], folders)
    answer = _consent(client).json()
    token, entries = answer["token"], answer["plan"]["trials"]
    stimulus = [t for t in entries if t["kind"] == "stimulus"]
    assert all(t["design"]["deadline_s"] == 6.0 and 0.5 <= t["design"]["iti_s"] <= 1.0 for t in stimulus)
    first = stimulus[0]
    timed_out = {"timed_out": True, "first_rt_s": 2.0, "changes": 0, "onset_s": 3.0, "stimulus_shown_s": 6.0}
    assert _post(client, token, first["trial_index"], timed_out).status_code == 200
    repeat_index = len(entries)
    resume = client.post("/api/resume", json={"tab": "tab-one-1"}, headers={"X-Affectlab-Participant-Token": token})
    planned = {t["trial_index"]: t for t in resume.json()["plan"]["trials"]}
    assert planned[repeat_index]["repeat_of"] == first["trial_index"]
    assert _post(client, token, repeat_index, _row(planned[repeat_index], 1)).status_code == 200
    rows = {r["trial_index"]: r for r in read_rows(next(folders.data.glob("sub-P001/ses-1/beh/*_beh.tsv")))}
    out, again = rows[str(first["trial_index"])], rows[str(repeat_index)]
    assert (out["timed_out"], out["response"], out["rt_s"], out["first_rt_s"]) == ("true", "n/a", "n/a", "2.0000")
    assert (again["repeat_of"], again["stimulus_id"]) == (str(first["trial_index"]), out["stimulus_id"])
    assert out["iti_s"] == str(first["design"]["iti_s"])


def test_withdrawal_through_the_cli_removes_the_online_participant(built, tmp_path):
    folders = Folders(tmp_path)
    client, _ = _client(built["additivity"], folders)
    answer = _consent(client).json()
    assert _post(client, answer["token"], 0, _row(answer["plan"]["trials"][0], 1)).status_code == 200
    listed = folders.cli("participant", "list")
    assert listed.returncode == 0 and "P001\t" in listed.stdout
    withdrawn = folders.cli("participant", "withdraw", "P001", "--yes")
    assert withdrawn.returncode == 0, withdrawn.stderr
    assert not (folders.data / "sub-P001").exists()
    late = _post(client, answer["token"], 1, _row(answer["plan"]["trials"][1], 1))
    assert late.status_code == 410 and list(late.json()) == ["error"]
    gone = folders.cli("participant", "contact", "P001")
    assert gone.returncode == 2 and len(gone.stderr.strip().splitlines()) == 1
    _no_platform_id_in(folders.data, folders.private)
    from consent.identity import IdentityStore

    assert "P001" not in IdentityStore(folders.private / "identities.enc", folders.key).load()
    back = _consent(client, tab="tab-new-77")   # the same platform id again: a new participant, not P001
    assert back.status_code == 200 and back.json()["participant_id"] != "P001"


def test_rate_limit_and_pilot_and_browser_rules(built, tmp_path):
    folders = Folders(tmp_path)
    client, _ = _client(built["questionnaire"], folders, rate=0.001, burst=3)
    assert [client.get("/api/study").status_code for _ in range(4)] == [200, 200, 200, 429]
    client, _ = _client(built["questionnaire"], folders)
    pilot = _consent(client, autopilot={"responses": "observer"})
    assert pilot.status_code == 400 and "allow-pilot" in pilot.json()["error"]
    phone = _consent(client, browser={**BROWSER, "mobile": True, "touch": True})
    assert phone.status_code == 403 and list(phone.json()) == ["error"]
    generic = _consent(client, platform="id", platform_id="pool-42", study_id=None, session_id=None)
    assert generic.status_code == 200 and generic.json()["participant_id"] == "P001"
    finish = client.post("/api/finish", headers={"X-Affectlab-Participant-Token": generic.json()["token"],
                                                 "X-Affectlab-Tab": "tab-one-1"})
    assert finish.status_code == 409   # nothing answered yet
    bad_id = _consent(client, platform_id="not-hex")
    assert bad_id.status_code == 400 and "24 lowercase hexadecimal" in bad_id.json()["error"]
    assert [p.name for p in folders.data.glob("sub-*")] == ["sub-P001"]
    piloted, online = _client(built["questionnaire"], Folders(tmp_path / "pilot"), allow_pilot=True)
    facts = {"responses": "observer", "planned_trials": 24, "input": "page"}
    assert _consent(piloted, autopilot=facts).status_code == 403       # a pilot server takes its token only
    pilot_token = {"X-Affectlab-Pilot-Token": online.pilot_token}
    assert _consent(piloted, autopilot=facts, headers=pilot_token).status_code == 200
    header = json.loads(next((tmp_path / "pilot" / "data").glob("sub-P001/ses-1/beh/*_beh.json")).read_text())
    assert header["SessionInfo"]["autopilot"] == facts and header["SessionInfo"]["synthetic"] is True
    assert _consent(client, headers=pilot_token).status_code == 400    # a real server takes no pilot


def test_cli_bad_input_is_one_line_and_status_2(built, tmp_path):
    served = run_cli("online", "serve", tmp_path / "nothing", "--data", tmp_path / "data")
    assert served.returncode == 2 and len(served.stderr.strip().splitlines()) == 1 and "SITE" in served.stderr
    build = run_cli("online", "build", built["additivity"] / "study", "-o", tmp_path / "site", "--platform", "mars")
    assert build.returncode == 2 and "--platform" in build.stderr and len(build.stderr.strip().splitlines()) == 1


def test_only_the_files_site_json_makes_public_are_served(built, tmp_path):
    site = tmp_path / "site"
    shutil.copytree(built["additivity"], site)
    (site / "site.json").write_text(json.dumps({"format": "affectlab-site/1", "study_file": "study/study.yaml",
                                                "public": ["stimuli/neutral.mp4", "study.yaml"]}))
    client, _ = _client(site, Folders(tmp_path))
    assert client.get("/stimuli/neutral.mp4").status_code == 200
    assert client.get("/stimuli/happy_full.mp4").status_code == 404   # a stimulus, but not public
    assert client.get("/study.yaml").status_code == 404                # public, but no stimulus
    (site / "site.json").write_text(json.dumps({"format": "affectlab-site/1", "study_file": "../x/study.yaml"}))
    refused = run_cli("online", "serve", site, "--data", tmp_path / "data2")
    assert refused.returncode == 2 and "study_file" in refused.stderr and len(refused.stderr.splitlines()) == 1
