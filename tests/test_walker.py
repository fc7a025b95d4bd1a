"""The procedural walker: deterministic, labelled synthetic, styles move the right way."""
import json

import numpy as np
import pytest

from motion_core import STYLES, generate_walk, joint_map, read_bvh, write_walk
from motion_core.families import MARKERS, marker_positions
from motion_core.preparation import remove_global_displacement


def features(style, actor=1):
    walk = generate_walk(style, actor_index=actor, cycles=4, variation=0.0)
    jm = joint_map(walk.skeleton)
    m = marker_positions(remove_global_displacement(walk, method="all").positions(), jm)
    wrist, neck = (m[:, MARKERS.index(k)] for k in ("left_wrist", "neck"))
    ends = [j for j, e in enumerate(walk.skeleton.end_sites) if e is not None]
    head = remove_global_displacement(walk, method="all").positions(end_sites=True)[
        :, walk.skeleton.n_joints + ends.index(walk.skeleton.index("Head"))]  # top of the head
    pelvis_roll = walk.column("Hips.Zrotation")
    return {"period": walk.metadata["cycle_period"], "arm_swing": np.ptp(wrist[:, 2]),
            "head_forward": np.median(head[:, 2] - neck[:, 2]), "pelvis_roll": np.ptp(pelvis_roll),
            "speed": np.ptp(walk.positions()[:, 0, 2]) / walk.duration}


def test_same_seed_same_walk_other_trial_differs():
    a = generate_walk("sad", actor_index=2, trial=3)
    b = generate_walk("sad", actor_index=2, trial=3)
    c = generate_walk("sad", actor_index=2, trial=4)
    np.testing.assert_array_equal(a.values, b.values)
    assert a.n_frames != c.n_frames or np.abs(a.values - c.values).max() > 0.1


def test_styles_follow_the_cited_directions():
    neutral, sad, happy = features("neutral"), features("sad"), features("happy")
    tired, energetic = features("tired"), features("energetic")
    feminine, masculine = features("feminine"), features("masculine")
    assert sad["period"] > neutral["period"] > happy["period"]
    assert sad["arm_swing"] < 0.7 * neutral["arm_swing"] < happy["arm_swing"]
    assert sad["head_forward"] > neutral["head_forward"] + 2  # head down and forward
    assert tired["speed"] < neutral["speed"] < energetic["speed"]
    assert feminine["pelvis_roll"] > 1.3 * masculine["pelvis_roll"]


def test_every_style_and_actors_beyond_the_built_in_ones():
    for style in STYLES:
        assert generate_walk(style, cycles=1).metadata["style"] == style
    heights = {round(np.ptp(generate_walk("neutral", actor_index=a, cycles=1).positions(end_sites=True)[0, :, 1]))
               for a in range(1, 7)}
    assert len(heights) >= 5


def test_feet_touch_the_floor():
    p = generate_walk("neutral", cycles=2).positions(end_sites=True)
    assert p[:, :, 1].min() == pytest.approx(0.0, abs=1e-6)


def test_written_walk_is_labelled_synthetic(tmp_path):
    walk = generate_walk("happy", cycles=2)
    path = write_walk(walk, tmp_path / f"{walk.name}.bvh")
    assert path.name.startswith("synthetic_")
    sidecar = json.loads(path.with_suffix(".json").read_text())
    assert sidecar["synthetic"] is True and "SYNTHETIC" in sidecar["note"]
    np.testing.assert_allclose(read_bvh(path).values, walk.values, atol=1e-6)


def test_bad_style_names_the_choices():
    with pytest.raises(ValueError, match=r"style must be one of 'neutral', 'happy'.*; got 'angry'"):
        generate_walk("angry")
