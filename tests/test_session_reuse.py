"""What a session makes once and shows again (studies.session): one slider per window, one
set of frame textures per stimulus video, texts shared by the pages that show them, the
layout check measured; counted in a real PsychoPy session under Xvfb, whose rows still
record each trial's own answer. And what a process keeps between sessions (decoded
videos, the whole-video check) is made again once the file changes."""
import json
import os

import pytest

from .study_fixture import make_study, study_spec
from .test_trial_design import SHORT_FORM


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """The fixture's study with one page of consent and its rating block only: three trials,
    two of them on the same video (happy)."""
    folder = tmp_path_factory.mktemp("reuse")
    make_study(folder)
    (folder / "short_form.md").write_text(SHORT_FORM)
    spec = study_spec()
    spec["consent_form"] = "short_form.md"
    ratings = spec["blocks"][1]
    ratings["stimuli"] = [ratings["stimuli"][1], {"id": "happy_again", "file": "stim/happy.mp4", "class": "happy"},
                          ratings["stimuli"][2]]
    spec["blocks"] = [ratings]
    path = folder / "reuse.yaml"
    path.write_text(json.dumps(spec))
    return path


def _counting(monkeypatch, cls):
    """Count ``cls``'s constructions (the real constructor runs)."""
    made = []
    original = cls.__init__

    def init(self, *args, **kwargs):
        made.append(self)
        original(self, *args, **kwargs)

    monkeypatch.setattr(cls, "__init__", init)
    return made


@pytest.mark.slow   # a real session, in real time
def test_a_session_makes_one_slider_and_one_texture_set_per_video(study, tmp_path, monkeypatch):
    from psychopy import visual

    from studies.autopilot import Autopilot
    from studies.datafiles import read_rows
    from studies.session import run_session
    from studies.session.layout import _POOL, _SLIDERS
    from studies.session.media import load_frames

    from .autopilot_helpers import need_display

    need_display()
    kept = len(_POOL), len(_SLIDERS)
    monkeypatch.setenv("AFFECTLAB_KEY_FILE", str(tmp_path / "key"))
    sliders, images = _counting(monkeypatch, visual.Slider), _counting(monkeypatch, visual.ImageStim)
    # the mouse answers: each rating trial's click lands on the one slider, reset between trials
    plan = {"consent": "agree", "fields": {"gender": "female", "age": "30"}, "input": "mouse", "delay_s": 0.0,
            "responses": {"default": "random", "seed": 4}}
    outcome = run_session(study, participant="P001", data_dir=tmp_path / "data", autopilot=Autopilot(plan))
    assert outcome.status == "completed"
    rows = read_rows(outcome.data_file)
    ratings = [r for r in rows if r["question_type"] == "rating"]
    assert len(rows) == len(ratings) == 3
    assert all(r["response_source"] == "mouse" and r["response"] == r["response_key"] for r in ratings)
    assert len({r["response"] for r in ratings}) > 1   # each trial its own click, not the last trial's rating

    assert len(sliders) == 1   # the layout check makes none, the three rating trials share one
    frames = {f: len(load_frames(study.parent / f, (160, 120))[0]) for f in ("stim/happy.mp4", "stim/sad.mp4")}
    page_images = 3   # each trial page's stimulus element (its first frame drawn from the frame textures)
    assert len(images) == sum(frames.values()) + page_images   # happy's frames made once for its two trials
    assert (len(_POOL), len(_SLIDERS)) == kept   # what the window's screens shared went with it


def test_the_layout_check_measures_and_still_refuses_what_does_not_fit(study, monkeypatch):
    from psychopy import visual

    from studies.config import load_study
    from studies.session.layout import LayoutError
    from studies.session.runner import check_layouts, consent_text

    from .autopilot_helpers import need_display

    need_display()
    s = load_study(study)
    facts = {str(x.file): {"duration_s": 1.0} for b in s.blocks for x in b.stimuli}
    _, text = consent_text(s, s.trials("P001", 1), facts)
    win = visual.Window((640, 480), units="pix", allowGUI=False, winType="pyglet", checkTiming=False)
    try:
        texts, sliders = _counting(monkeypatch, visual.TextStim), _counting(monkeypatch, visual.Slider)
        pages = check_layouts(win, s, (160, 120), text)
        again = len(texts)
        check_layouts(win, s, (160, 120), text)
        assert len(texts) == again and not sliders   # sizes measured once, nothing else made
        assert any("How happy is it?" == getattr(stim, "text", None) for p in pages for _, stim, _ in p.items)
        with pytest.raises(LayoutError, match=r"trial screen does not fit a 640x480 window"):
            check_layouts(win, s, (160, 400), text)
    finally:
        win.close()


def test_a_changed_video_is_checked_and_decoded_again(tmp_path):
    from motion_core.errors import MediaError
    from studies.config import load_study
    from studies.session.media import check_videos, decoded_frames

    path = make_study(tmp_path)
    study = load_study(path)
    facts = check_videos(study)
    video = tmp_path / "stim" / "sad.mp4"
    frames, fps = decoded_frames(video, (80, 60))
    assert decoded_frames(video, (80, 60))[0] is frames and fps == facts[str(video)]["fps"]   # unchanged: kept
    data = video.read_bytes()
    video.write_bytes(data[: len(data) // 2])   # damaged in place
    os.utime(video, ns=(1, 1))   # even with an old modification time: the change time and size differ
    with pytest.raises(MediaError, match=r"stimulus sad, sad_r \(stim/sad.mp4\)"):
        check_videos(study)
    video.write_bytes(data)
    assert decoded_frames(video, (80, 60))[0] is not frames   # written again: decoded again
