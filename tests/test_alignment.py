"""The shared alignment rules (motion_core.alignment): one CoTW default, one turn, one
heading, one average."""
import numpy as np
import pytest

from motion_core import ParameterError, generate_walk
from motion_core.alignment import align_cycles, average_cycles, default_cotw_parameters
from motion_core.cycles import walk_cycles
from motion_core.heading import heading, turn


def test_default_parameters_respect_the_slack_bound_for_every_length():
    for m in range(2, 400):
        lam, delta = default_cotw_parameters(m)
        assert lam >= 5 and 0 <= delta <= lam - 4 and delta <= lam // 2


@pytest.mark.parametrize("bad", [1, 0, -3, 2.5, True, "40"])
def test_default_parameters_refuse_what_is_not_a_frame_count(bad):
    with pytest.raises(ParameterError, match="n_frames must be a whole number >= 2"):
        default_cotw_parameters(bad)


def test_average_of_a_cycle_a_turn_higher_and_turned_away_is_the_cycle():
    cycle = walk_cycles(generate_walk("neutral", cycles=4, fps=30), order="middle")[0]
    higher = cycle.copy()
    higher.values[:, higher.skeleton.rotation_mask] += 360.0      # the same pose, unwrapped one turn up
    away = turn(cycle, 180.0)                                      # the same walk the other way
    average = average_cycles([cycle, higher, away])
    assert abs(((heading(average) - heading(cycle)) + 180) % 360 - 180) < 1.0
    np.testing.assert_allclose(average.positions(), cycle.positions(), atol=1e-6 * np.ptp(cycle.positions()))


def test_a_given_reference_index_is_used_and_checked():
    cycles = walk_cycles(generate_walk("sad", cycles=4, fps=30))[:3]
    assert align_cycles(cycles, reference=2).reference_index == 2
    with pytest.raises(ParameterError, match="reference must be an index from 0 to 2; got 5"):
        align_cycles(cycles, reference=5)


def test_clips_of_other_skeletons_are_refused(tmp_path):
    from motion_core import parse_bvh, write_bvh

    a = walk_cycles(generate_walk("neutral", cycles=3, fps=30))[0]
    text = write_bvh(a, tmp_path / "a.bvh").read_text()
    b = parse_bvh(text.replace("LeftToeBase", "LeftToe"))
    assert b.dof_names != a.dof_names
    with pytest.raises(ParameterError, match="another skeleton"):
        average_cycles([a, b])
