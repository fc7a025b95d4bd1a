"""Questionnaire items in real PsychoPy windows under Xvfb: every item type answered with
keys and with the mouse through the autopilot (typed text, any letters, through pyglet's
on_text), a session killed in the middle of a questionnaire and resumed, and every item
screen laid out without overlaps at three window sizes."""
import json
import os
import random
import signal
import subprocess
import sys
import time

import pytest
import yaml

from studies.datafiles import read_rows

from .conftest import run_cli
from .study_fixture import CONSENT_VALUES
from .test_session_flow import SIZES, stimuli  # noqa: F401 (a fixture: the videos, or a skip without a display)

TYPED = "Zoë Ångström: ça va, Ελληνικά и кириллица"
KEYS = {"0": "yes", "1": "beginner", "2": 5, "3": 11, "4": 10, "5": "12", "6": "Informatik", "7": 6, "8": "yes",
        "9": 4, "10": TYPED}


def item_spec(size=(800, 600), stimulus_size=(320, 240)):
    """One item of every type, in trial order 0..10 (a description and an example before item 4)."""
    return {"study": "itemsession", "seed": 2, "consent_values": CONSENT_VALUES,
            "display": {"size": list(size), "stimulus_size": list(stimulus_size)},
            "blocks": [{"name": "background", "type": "questionnaire", "items": [
                {"id": "animation", "type": "choice", "question": "Do you have experience in animation?",
                 "choices": ["yes", "no"], "sets_group": {"yes": "experienced", "no": "naive"}},
                {"id": "level", "type": "choice", "question": "Your level of expertise?",
                 "choices": ["professional", "experienced", "working knowledge", "beginner"],
                 "ask_if": {"item": "animation", "answer": ["yes"]}},
                {"id": "happy", "type": "rating", "question": "How happy is this walk?", "media": "stim/happy.mp4",
                 "scale": {"min": 1, "max": 7, "low": "neutral", "high": "very happy"}},
                {"id": "happysad", "type": "rating", "question": "Happy or sad?",
                 "scale": {"min": 1, "max": 13, "low": "happy", "middle": "neutral", "high": "sad"}},
                {"id": "importance", "type": "rating", "question": "How important is it?", "group": "association",
                 "description": "Proper display of bodily actions.", "example": {"text": "A walk.",
                                                                                 "media": "example.png"},
                 "scale": {"min": 1, "max": 10, "low": "not important", "high": "very important"}},
                {"id": "years", "type": "number", "question": "Years of experience?", "min": 0, "max": 60},
                {"id": "programme", "type": "text", "question": "Your programme of study?"}]},
                {"name": "opinions", "type": "questionnaire", "items": [
                    {"id": "agree", "type": "agreement", "question": "Proper display of bodily actions is critical."},
                    {"id": "useful", "type": "yes_no", "question": "Is it useful?", "media": "example.png",
                     "follow_up": {"question": "How helpful (5 is the highest)?"}},
                    {"id": "comments", "type": "free_text", "question": "Any comments?", "max_length": 120}]}]}


@pytest.fixture(scope="module")
def folder(stimuli):  # noqa: F811 (the fixture imported above)
    """The session-flow tests' videos, an image and the study of every item type."""
    from PIL import Image

    folder = stimuli
    Image.new("RGB", (200, 150), (40, 90, 160)).save(folder / "example.png")
    (folder / "items.yaml").write_text(yaml.safe_dump(item_spec(), allow_unicode=True))
    return folder


def _session(folder, tmp_path, monkeypatch, **plan):
    from studies.autopilot import Autopilot
    from studies.session import run_session

    monkeypatch.setenv("AFFECTLAB_KEY_FILE", str(tmp_path / "key"))
    pilot = Autopilot({"consent": "agree", "fields": {"gender": "female", "age": "34"}, "delay_s": 0.02, **plan})
    outcome = run_session(folder / "items.yaml", participant="new", data_dir=tmp_path / "data", autopilot=pilot)
    assert outcome.status == "completed"
    return {r["item_id"]: r for r in read_rows(outcome.data_file)}, pilot


@pytest.mark.slow
def test_every_item_type_answered_with_keys_and_typed_text(folder, tmp_path, monkeypatch):
    rows, pilot = _session(folder, tmp_path, monkeypatch, responses=KEYS, change_first=True)
    assert list(rows) == ["animation", "level", "happy", "happysad", "importance", "years", "programme", "agree",
                          "useful", "useful.follow_up", "comments"]
    expected = {"animation": "yes", "level": "beginner", "happy": "5", "happysad": "11", "importance": "10",
                "years": "12", "agree": "6", "useful": "yes", "useful.follow_up": "4"}
    for item, value in expected.items():
        assert rows[item]["response"] == value and rows[item]["response_source"] == "keyboard", item
    assert rows["importance"]["response_key"] == "10" and rows["importance"]["item_group"] == "association"
    assert rows["happy"]["changes"] == "1" and rows["animation"]["changes"] == "1"   # corrected before Return
    assert rows["happysad"]["changes"] == "4"                  # arrows walk from the middle: 7, 8, ... 11
    assert rows["programme"]["text_answer"] == "Informatik" and rows["programme"]["response"] == "n/a"
    assert rows["comments"]["text_answer"] == TYPED            # typed through on_text, any letters
    assert {r["group"] for r in rows.values()} == {"experienced"}
    assert rows["happy"]["stimulus_id"] == "happy" and int(rows["happy"]["loops_seen"]) >= 0
    assert [n for n, _ in pilot.seen].count("item_description") == 1


@pytest.mark.slow
def test_every_choice_and_rating_answered_with_the_mouse(folder, tmp_path, monkeypatch):
    clicks = {**KEYS, "0": "no", "1": None}
    plan = {k: v for k, v in clicks.items() if v is not None}
    rows, _ = _session(folder, tmp_path, monkeypatch, responses=plan, input="mouse", change_first=True)
    assert "level" not in rows                                  # "no": the follow-up question is not asked
    for item in ("animation", "happy", "happysad", "importance", "agree", "useful", "useful.follow_up"):
        assert rows[item]["response_source"] == "mouse" and rows[item]["changes"] == "1", item
    assert rows["animation"]["response"] == "no" and rows["happysad"]["response"] == "11"
    assert rows["importance"]["response"] == "10" and rows["useful.follow_up"]["response"] == "4"
    assert {r["group"] for r in rows.values()} == {"naive"}
    assert rows["comments"]["text_answer"] == TYPED


@pytest.mark.slow
def test_a_session_killed_in_the_middle_of_a_questionnaire_resumes_where_it_stopped(folder, tmp_path):
    env = {**os.environ, "AFFECTLAB_KEY_FILE": str(tmp_path / "key")}
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"consent": "agree", "fields": {"gender": "male", "age": "40"}, "responses": KEYS,
                                "delay_s": 0.04}, ensure_ascii=False))
    cmd = [sys.executable, "-m", "studies", "session", "run", str(folder / "items.yaml"), "--data",
           str(tmp_path / "data"), "--autopilot", str(plan), "--participant", "P003"]
    tsv = tmp_path / "data" / "sub-P003" / "ses-1" / "beh" / "sub-P003_ses-1_task-itemsession_beh.tsv"
    kill_after = random.Random().randint(2, 8)
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (tsv.exists() and len(read_rows(tsv)) >= kill_after):
        time.sleep(0.005)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    first = read_rows(tsv)
    assert len(first) >= kill_after
    # resumed in this process (run_cli): the kill needed a real one, the resume does not
    done = run_cli(*cmd[3:], "--resume", env={"AFFECTLAB_KEY_FILE": tmp_path / "key"})
    assert done.returncode == 0, done.stderr
    rows = read_rows(tsv)
    assert [int(r["trial_index"]) for r in rows] == list(range(11))    # every item exactly once
    assert rows[:len(first)] == first and {r["attempt"] for r in rows[len(first):]} == {"2"}
    assert {r["group"] for r in rows} == {"experienced"}                 # the group set before the kill holds
    assert [r["text_answer"] for r in rows if r["item_id"] == "comments"] == [TYPED]
    assert all(r["response"] == str(KEYS[r["trial_index"]]) for r in rows if r["text_answer"] == "n/a")


@pytest.mark.parametrize("size, stimulus_size", SIZES)
def test_every_item_screen_fits_without_overlap(folder, size, stimulus_size):
    from psychopy import visual

    from studies.config import load_study, validate_study
    from studies.questionnaire.build import build_questionnaire
    from studies.questionnaire.config import load_questionnaire
    from studies.session.questionnaire import layout_pages
    from studies.session.media import video_facts
    from studies.session.runner import check_layouts, consent_text

    from .conftest import ROOT

    study = validate_study(item_spec(size, stimulus_size), base=folder, source=folder / "items.yaml")
    studies = [study]
    if size == (800, 600):   # the shipped study's real texts on the smallest window
        shipped = folder / "pv"
        build_questionnaire(load_questionnaire(ROOT / "studies" / "questionnaire" / "examples" /
                                               "perceptual_validity.yaml"), shipped, progress=False)
        studies.append(load_study(shipped / "study.yaml"))
    win = visual.Window(size, units="pix", allowGUI=False, winType="pyglet")
    try:
        for s in studies:
            trials = s.trials("P001", 1)
            _, text = consent_text(s, trials, {f: video_facts(f) for f in s.video_files()})
            check_layouts(win, s, stimulus_size, text)              # raises LayoutError on any overlap
        pages = layout_pages(win, study, stimulus_size)
        kinds = {p.name for p in pages}
        assert kinds == {"choice item", "rating item", "number item", "text item", "agreement item", "yes_no item",
                         "free_text item", "item description"}
        for page in pages:
            boxes = page.check().boxes()
            assert all(b.inside(*size) for b in boxes.values())
            if page.name == "choice item":
                options = [b for n, b in boxes.items() if n.startswith("option")]
                assert len(options) >= 2 and not any(a.overlaps(b) for a in options for b in options if a is not b)
    finally:
        win.close()
