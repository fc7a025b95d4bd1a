"""The session a lab puts in front of participants: every screen type laid out without
overlaps at three window sizes, consent taken only after its last page, practice trials
flagged and never analysed, breaks and progress shown, timing checked, and a preview that
records nothing. Real PsychoPy windows under Xvfb."""
import json
import os

import pytest
import yaml

from .study_fixture import make_study, study_spec

SIZES = [((800, 600), (320, 240)), ((1280, 1024), (640, 480)), ((1920, 1080), (640, 480))]


@pytest.fixture(scope="module")
def stimuli(tmp_path_factory):
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: install Xvfb (pytest-xvfb starts it) to run PsychoPy sessions")
    folder = tmp_path_factory.mktemp("flow")
    make_study(folder)
    return folder


def flow_spec(size=(1024, 768), stimulus_size=(160, 120), **changes):
    """Three block types (choice, 1-7 rating, -7..+7 bipolar), practice and breaks."""
    spec = study_spec()
    spec["display"] = {"size": list(size), "stimulus_size": list(stimulus_size)}
    spec["blocks"][1]["practice"] = 1
    spec["blocks"].append({"name": "inversion", "type": "rating", "question": "{class} (+) or its opposite (-)?",
                           "scale": {"min": -7, "max": 7, "low": "the opposite", "high": "the style"},
                           "stimuli": [{"id": "sad_i", "file": "stim/sad.mp4", "class": "sad"}]})
    spec.update(break_every=4, **changes)
    return spec


def write_spec(folder, spec, name="flow.yaml"):
    path = folder / name
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


@pytest.mark.parametrize("size, stimulus_size", SIZES)
def test_every_screen_type_fits_without_overlap(stimuli, size, stimulus_size):
    from psychopy import visual

    from consent.registry import GENDERS
    from studies.config import load_study
    from studies.session import screens
    from studies.session.media import video_facts
    from studies.session.runner import check_layouts, consent_text
    from studies.session.trial import trial_page

    study = load_study(write_spec(stimuli, flow_spec(size, stimulus_size)))
    trials = study.trials("P001", 1)
    facts = {str(s.file): video_facts(s.file) for b in study.blocks for s in b.stimuli}
    _, text = consent_text(study, trials, facts)
    win = visual.Window(size, units="pix", allowGUI=False, winType="pyglet")
    try:
        check_layouts(win, study, stimulus_size, text)     # consent pages, fields, instructions, trials
        pages = [screens.consent_page(win, p, k + 1, 3) for k, p in enumerate(screens.consent_pages(win, text))]
        pages += [screens.choice_field_page(win, "Your gender:", GENDERS, 4, "Press the number of your answer first."),
                  screens.text_field_page(win, "Your e-mail (optional):", "someone.with.a.long.name@example.org"),
                  screens.message_page(win, "break", "A short break", "Rest your eyes for a moment."),
                  screens.message_page(win, "end", "The session is complete", "Please tell the researcher.")]
        pages += [trial_page(win, b, b.question, stimulus_size, "Trial 52 of 52") for b in study.blocks]
        kinds = set()
        for page in pages:
            page.check()
            boxes = page.boxes()
            assert all(b.inside(*size) for b in boxes.values())
            kinds.add(page.name)
        assert {"consent", "fields", "break", "end", "choice trial", "rating trial"} <= kinds
        bipolar = trial_page(win, study.blocks[2], "?", stimulus_size, "Trial 1 of 1")
        assert "slider" in bipolar.boxes() and not bipolar.boxes()["slider"].overlaps(bipolar.boxes()["answer"])
    finally:
        win.close()


def test_a_stimulus_too_large_for_the_window_is_refused_before_any_screen(stimuli, tmp_path):
    from studies.cli import main

    path = write_spec(stimuli, flow_spec((800, 600), (640, 480)), "toolarge.yaml")
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"consent": "agree"}))
    code = main(["session", "run", str(path), "--participant", "new", "--data", str(tmp_path / "data"),
                 "--key-file", str(tmp_path / "key"), "--autopilot", str(plan)])
    assert code == 2
    assert not (tmp_path / "data.private" / "consent_records.jsonl").exists()   # nobody saw a screen


def test_agree_is_taken_only_on_the_last_consent_page(stimuli):
    from psychopy import visual

    from studies.autopilot import Autopilot
    from studies.session import screens

    text = "\n\n".join(f"## Section {k}\n\n" + "A sentence of the form. " * 30 for k in range(8))
    win = visual.Window((800, 600), units="pix", allowGUI=False, winType="pyglet")
    try:
        pages = screens.consent_pages(win, text)
        assert len(pages) >= 2
        pilot = Autopilot({"consent": "agree", "delay_s": 0.02})
        pilot._consent_keys = lambda info: ["a", "a", "d"]     # agree on page 1 (too early), then refuse
        assert screens.consent_screen(screens.Screen(win, pilot), text) is False
        seen = [info["page"] for name, info in pilot.seen if name == "consent"]
        assert seen == [1]                                      # the early A was not taken
        pilot = Autopilot({"consent": "agree", "delay_s": 0.02})
        assert screens.consent_screen(screens.Screen(win, pilot), text) is True
        assert [info["page"] for name, info in pilot.seen if name == "consent"] == list(range(1, len(pages) + 1))
    finally:
        win.close()


def test_practice_breaks_progress_and_debriefing(stimuli, tmp_path, monkeypatch):
    from analysis.sessions import load_sessions
    from studies.autopilot import Autopilot
    from studies.datafiles import read_rows
    from studies.session import run_session

    monkeypatch.setenv("AFFECTLAB_KEY_FILE", str(tmp_path / "key"))
    spec = flow_spec(debriefing="The study is about how people see emotion in walking.")
    path = write_spec(stimuli, spec, "practice.yaml")
    fields = {"gender": "non-binary", "age": "41", "name": "Zoë Ångström", "email": "zoe@example.org"}
    pilot = Autopilot({"consent": "agree", "fields": fields, "responses": {"default": "random", "seed": 2},
                       "delay_s": 0.02})
    outcome = run_session(path, participant="new", data_dir=tmp_path / "data", autopilot=pilot)
    assert outcome.status == "completed"
    rows = read_rows(outcome.data_file)
    practice = [r for r in rows if r["practice"] == "true"]
    assert len(practice) == 1 and practice[0]["block"] == "ratings" and len(rows) == 8
    analysed = load_sessions(tmp_path / "data")
    assert len(analysed) == 7 and set(analysed["practice"].astype(str).str.lower()) == {"false"}
    screens_seen = [name for name, _ in pilot.seen]
    assert screens_seen.count("instructions") == 3 and "practice_end" in screens_seen
    assert screens_seen.count("break") == 1 and screens_seen[-2:] == ["debriefing", "end"]
    header = json.loads(open(outcome.data_file.replace(".tsv", ".json")).read())["SessionInfo"]
    assert header["trials"] == 8 and header["practice_trials"] == 1
    assert header["screen"]["measured_frame_rate_hz"] is None or header["screen"]["nominal_frame_rate_hz"] == 60.0
    # Xvfb flips without vertical sync: the mismatch is warned about and recorded
    assert any("differs from the monitor's nominal" in w or "could not be measured" in w
               for w in header["timing_warnings"])
    from consent.identity import IdentityStore

    store = IdentityStore(tmp_path / "data.private" / "identities.enc", tmp_path / "key").load()
    assert store == {"P001": {"name": "Zoë Ångström", "email": "zoe@example.org"}}   # typed, any letters


def test_progress_text_counts_main_trials_only(tmp_path):
    from studies.session.runner import _progress

    from studies.config import Stimulus
    from studies.session.trials import StimulusTrial

    (tmp_path / "w.mp4").write_bytes(b"")
    walk = Stimulus.model_validate({"id": "w", "file": str(tmp_path / "w.mp4"), "class": "happy"})
    trials = [StimulusTrial(k, "b", 0, walk, practice=k < 2) for k in range(4)]

    class S:
        progress = True

    main = [t for t in trials if not t.practice]
    assert _progress(S, trials[1], trials, main) == "Practice trial 2 of 2"
    assert _progress(S, trials[3], trials, main) == "Trial 2 of 2"


def test_whole_frame_warning():
    from studies.session.timing import whole_frame_warnings

    assert whole_frame_warnings([30.0, 60.0], 60.0) == []
    assert "25 fps cannot be shown in whole frames at 60 Hz" in whole_frame_warnings([25.0], 60.0)[0]
    assert whole_frame_warnings([25.0], 50.0) == []


def test_preview_plays_the_stimuli_and_writes_nothing(stimuli):
    from studies.session.preview import preview

    before = sorted(p.name for p in stimuli.rglob("*"))
    shown = preview(write_spec(stimuli, flow_spec(), "preview.yaml"), autopilot={"delay_s": 0.02}, seconds=2)
    assert shown == ["neutral", "happy", "sad", "neutral_r", "happy_r", "sad_r", "sad_i"]
    assert sorted(p.name for p in stimuli.rglob("*")) == sorted(before + ["preview.yaml"])
    assert preview(stimuli / "preview.yaml", stimulus="sad_i", autopilot={"delay_s": 0.02}) == ["sad_i"]


def test_typing_is_taken_in_the_order_it_was_typed(stimuli):
    """A fast typist: characters, Return and the next field's characters arrive in one
    frame; each field gets exactly what was typed before its Return."""
    from psychopy import visual
    from pyglet.window import key

    from studies.session import screens

    class Burst:       # everything at the first frame, as a loaded machine delivers it
        def __init__(self):
            self.sent = False

        def begin(self, name, **info):
            pass

        def tick(self, win):
            if self.sent:
                return
            self.sent = True
            h = win.winHandle
            for item in ["5", "5", "5", key.RETURN, "a", "d", "a", key.BACKSPACE, "é", key.RETURN]:
                if isinstance(item, str):
                    h.dispatch_event("on_text", item)
                else:
                    h.dispatch_event("on_key_press", item, 0)
                    h.dispatch_event("on_key_release", item, 0)

    win = visual.Window((800, 600), units="pix", allowGUI=False, winType="pyglet")
    try:
        scr = screens.Screen(win, Burst())
        assert screens.type_field(scr, "phone", "Phone:") == "555"
        assert screens.type_field(scr, "name", "Name:") == "adé"
    finally:
        win.close()
