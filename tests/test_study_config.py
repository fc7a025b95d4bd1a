"""Study definitions are validated before a window opens; errors name the key."""
import copy

import pytest

from studies.config import StudyConfigError, validate_study

from .study_fixture import make_study, study_spec


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    folder = tmp_path_factory.mktemp("study")
    make_study(folder)
    return folder


def test_valid_study_and_its_deterministic_order(base):
    study = validate_study(study_spec(), base=base)
    a, b = study.trials("P001", 1), study.trials("P001", 1)
    assert [t.stimulus.id for t in a] == [t.stimulus.id for t in b]
    ratings = [t.stimulus.cls for t in a if t.block == "ratings"]
    assert len(ratings) == 3
    orders = {tuple(t.stimulus.id for t in study.trials(f"P{k:03d}", 1)) for k in range(1, 12)}
    assert len(orders) > 1  # participants get different orders


@pytest.mark.parametrize("change, message", [
    (lambda s: s["blocks"][1]["stimuli"][0].update({"class": "angry"}),
     r"blocks\[1\].stimuli\[0\].class: unknown class 'angry'; classes are: neutral, happy, sad"),
    (lambda s: s["blocks"][0]["stimuli"][2].update(file="stim/missing.mp4"),
     r"blocks\[0\].stimuli\[2\].file: no such file .*missing.mp4"),
    (lambda s: s.update(participants=["P001", "P002", "P001"]),
     r"participants\[2\]: duplicate participant id 'P001'"),
    (lambda s: s["blocks"][1]["scale"].update(max=12),
     r"blocks\[1\].scale.max: Input should be less than or equal to 10; got 12"),
    (lambda s: s["blocks"][1]["scale"].update(min=7, max=3), r"blocks\[1\].scale: min must be below max"),
    (lambda s: s["blocks"][1]["scale"].update(maximum=3), r"blocks\[1\].scale: unknown key 'maximum'; allowed: high, "
                                                          r"low, max, min"),
    (lambda s: s.update(colour="red"), r"\(top level\): unknown key 'colour'; allowed: blocks, break_every, "
                                       r"classes"),
    (lambda s: s["blocks"][0].update(type="slider"), r"blocks\[0\].type: must be one of 'choice', 'rating', "
                                                     r"'questionnaire'; got 'slider'"),
    (lambda s: s.update(study="my study"), r"study: must be 1 to 32 letters and digits"),
    (lambda s: s.update(study="P009\n"), r"study: must be 1 to 32 letters and digits"),
    (lambda s: s["blocks"][0].update(choices=5), r"blocks\[0\].choices: Input should be a valid list; got 5"),
    (lambda s: s["blocks"][1].update(scale=[1, 7]), r"blocks\[1\].scale: Input should be a valid dictionary"),
    (lambda s: s["display"].update(size="abc"), r"display.size: Input should be a valid tuple; got 'abc'"),
    (lambda s: s["blocks"][1].update(name="validation"), r"blocks\[1\].name: two blocks are named 'validation'"),
    (lambda s: s.update(seed=True), r"seed: Input should be a valid integer; got True"),
    (lambda s: s["blocks"][0]["stimuli"][1].update(id="neutral"), r"blocks\[0\].stimuli\[1\].id: duplicate "
                                                                  r"stimulus id 'neutral'"),
])
def test_bad_study_definitions(base, change, message):
    spec = copy.deepcopy(study_spec())
    change(spec)
    with pytest.raises(StudyConfigError, match=message):
        validate_study(spec, base=base)


def test_visual_angle_from_the_monitor_profile():
    from studies.session.runner import pixels_per_degree, stimulus_pixels

    from studies.config import Display

    display = Display(monitor={"width_cm": 52.0, "distance_cm": 60.0}, stimulus_size=[640, 480],
                      stimulus_height_deg=10)
    # 1920 px over 52 cm at 60 cm: 2 * 60 * tan(0.5 deg) cm per degree
    ppd = pixels_per_degree(display, (1920, 1080))
    assert ppd == pytest.approx(1920 / 52.0 * 2 * 60.0 * 0.0087268677, rel=1e-6)
    w, h = stimulus_pixels(display, (1920, 1080))
    assert h == round(10 * ppd) and w == round(h * 640 / 480)
    assert stimulus_pixels(Display(stimulus_size=[320, 240]), (1920, 1080)) == (320, 240)


def test_monitor_profile_is_validated(base):
    spec = copy.deepcopy(study_spec())
    spec["display"]["monitor"] = {"width_cm": -3, "distance_cm": 60}
    with pytest.raises(StudyConfigError, match=r"display.monitor.width_cm: Input should be greater than 0; got -3"):
        validate_study(spec, base=base)
