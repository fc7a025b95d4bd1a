"""Default theme feature sets (Table 7.4 with a documented amplitude rule)."""
from __future__ import annotations

import numpy as np
import pytest

from motion_core import extract_cycle, generate_walk, remove_global_displacement, segment_cycles
from motion_core.errors import ParameterError
from motion_core.style import THEMES, default_feature_set, gait_measures, posture_movement_share, synthesise

from .conftest import BANDAI, requires_bandai

# Etemad (2014) Table 7.3, % posture features per theme
TABLE_7_3_POSTURE = {"happy": 28.6, "sad": 75.5, "energetic": 14.0, "tired": 87.1, "feminine": 41.0,
                     "masculine": 32.7}


def neutral_cycle():
    w = remove_global_displacement(generate_walk("neutral", cycles=3))
    return extract_cycle(w, segment_cycles(w, accepted_only=True)[1])


def test_every_theme_builds_with_ten_ranked_entries():
    n = neutral_cycle()
    for theme in THEMES:
        fs = default_feature_set(theme, n)
        assert len(fs.entries()) == 10 and not fs.metadata["skipped"], theme
        assert fs.top(4).entries() == fs.entries()[:4]
        # paired limb entries give both sides
        assert len(fs.features) >= 10


def test_posture_share_follows_table_7_3():
    n = neutral_cycle()
    shares = {t: posture_movement_share(default_feature_set(t, n))["posture_pct"] for t in THEMES}
    # sad and tired are mostly posture, the others mostly movement, as in Table 7.3
    for theme, thesis in TABLE_7_3_POSTURE.items():
        assert (shares[theme] > 50) == (thesis > 50), (theme, shares[theme], thesis)
    assert min(shares, key=shares.get) == "energetic" == min(TABLE_7_3_POSTURE, key=TABLE_7_3_POSTURE.get)


def test_directions_on_the_walker_and_inversion():
    n = neutral_cycle()
    base = gait_measures(n)
    sad = gait_measures(synthesise(n, default_feature_set("sad", n), k=10, w=1.0))
    sad_inv = gait_measures(synthesise(n, default_feature_set("sad", n), k=10, w=-0.7))
    happy = gait_measures(synthesise(n, default_feature_set("happy", n), k=10, w=1.0))
    assert sad["head_pitch_deg"] > base["head_pitch_deg"] + 5        # head tilted down
    assert sad["arm_swing_pct"] < base["arm_swing_pct"]               # decreased shoulder swing
    assert sad_inv["head_pitch_deg"] < base["head_pitch_deg"]         # inversion looks up
    assert happy["arm_swing_pct"] > base["arm_swing_pct"] + 2         # increased swing
    energetic = gait_measures(synthesise(n, default_feature_set("energetic", n), k=10, w=1.0))
    assert energetic["stride_pct"] > base["stride_pct"]


def test_more_features_and_weight_change_more():
    n = neutral_cycle()
    fs = default_feature_set("happy", n)
    change = lambda k, w: np.abs(synthesise(n, fs, k=k, w=w).values - n.values).sum()  # noqa: E731
    assert change(1, 1.0) < change(4, 1.0) < change(10, 1.0)
    assert change(4, 0.4) < change(4, 0.7) < change(4, 1.3)


def test_unknown_theme_lists_the_allowed():
    with pytest.raises(ParameterError, match="theme must be one of 'happy', 'sad', 'energetic', 'tired', 'feminine', 'masculine'; got 'proud'"):
        default_feature_set("proud", neutral_cycle())


@requires_bandai
def test_bandai_skeleton(load_bandai):
    w = remove_global_displacement(load_bandai(BANDAI / "dataset-1" / "dataset-1_walk_normal_001.bvh"))
    n = extract_cycle(w, segment_cycles(w, accepted_only=True)[1])
    base = gait_measures(n)
    for theme in THEMES:
        assert not default_feature_set(theme, n).metadata["skipped"], theme
    sad = gait_measures(synthesise(n, default_feature_set("sad", n), k=10, w=1.0))
    assert sad["head_pitch_deg"] > base["head_pitch_deg"] + 5
    assert sad["arm_swing_pct"] < base["arm_swing_pct"] - 2
    # Bandai's limbs have other local axes than the walker's: the channels come from geometry
    happy = gait_measures(synthesise(n, default_feature_set("happy", n), k=10, w=1.0))
    assert happy["arm_swing_pct"] > base["arm_swing_pct"] + 3 and happy["stride_pct"] > base["stride_pct"] + 3
