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
    assert [t["stimulus"].id for t in a] == [t["stimulus"].id for t in b]
    ratings = [t["stimulus"].cls for t in a if t["block"] == "ratings"]
    assert len(ratings) == 3
    orders = {tuple(t["stimulus"].id for t in study.trials(f"P{k:03d}", 1)) for k in range(1, 12)}
    assert len(orders) > 1  # participants get different orders


@pytest.mark.parametrize("change, message", [
    (lambda s: s["blocks"][1]["stimuli"][0].update({"class": "angry"}),
     r"blocks\[1\].stimuli\[0\].class: unknown class 'angry'; classes are: neutral, happy, sad"),
    (lambda s: s["blocks"][0]["stimuli"][2].update(file="stim/missing.mp4"),
     r"blocks\[0\].stimuli\[2\].file: no such file .*missing.mp4"),
    (lambda s: s.update(participants=["P001", "P002", "P001"]),
     r"participants\[2\]: duplicate participant id 'P001'"),
    (lambda s: s["blocks"][1]["scale"].update(max=12),
     r"blocks\[1\].scale: min and max must be whole numbers with -10 <= min < max <= 10 .*got min 1, max 12"),
    (lambda s: s.update(colour="red"), r"study: unknown key 'colour'; allowed: study, version"),
    (lambda s: s["blocks"][0].update(type="slider"), r"blocks\[0\].type: must be one of 'choice', 'rating'"),
    (lambda s: s.update(study="my study"), r"study: must be letters and digits only"),
])
def test_bad_study_definitions(base, change, message):
    spec = copy.deepcopy(study_spec())
    change(spec)
    with pytest.raises(StudyConfigError, match=message):
        validate_study(spec, base=base)


def test_visual_angle_from_the_monitor_profile():
    from studies.runner import pixels_per_degree, stimulus_pixels

    display = {"monitor": {"width_cm": 52.0, "distance_cm": 60.0}, "stimulus_size": [640, 480],
               "stimulus_height_deg": 10}
    # 1920 px over 52 cm at 60 cm: 2 * 60 * tan(0.5 deg) cm per degree
    ppd = pixels_per_degree(display, (1920, 1080))
    assert ppd == pytest.approx(1920 / 52.0 * 2 * 60.0 * 0.0087268677, rel=1e-6)
    w, h = stimulus_pixels(display, (1920, 1080))
    assert h == round(10 * ppd) and w == round(h * 640 / 480)
    assert stimulus_pixels({"stimulus_size": [320, 240]}, (1920, 1080)) == (320, 240)


def test_monitor_profile_is_validated(base):
    spec = copy.deepcopy(study_spec())
    spec["display"]["monitor"] = {"width_cm": -3, "distance_cm": 60}
    with pytest.raises(StudyConfigError, match=r"display.monitor.width_cm: must be a positive number of centimetres; got -3"):
        validate_study(spec, base=base)
