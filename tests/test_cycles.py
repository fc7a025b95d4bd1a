"""Gait-cycle segmentation on the synthetic walker (known period) and on Bandai walks."""
import numpy as np
import pytest

from motion_core.errors import ParameterError

from motion_core import SegmentationError, cycles_from_ranges, extract_cycle, generate_walk, read_bvh, segment_cycles, trim_idle
from motion_core.cycles import estimate_period

from .conftest import bandai_files, requires_bandai


@pytest.mark.parametrize("style", ["neutral", "sad", "energetic"])
@pytest.mark.parametrize("method", ["hip", "foot"])
def test_walker_cycles_have_the_true_period(style, method):
    walk = trim_idle(generate_walk(style, cycles=6, fps=60))
    cycles = segment_cycles(walk, method=method)
    accepted = [c for c in cycles if c.accepted]
    assert len(accepted) >= 5
    period = walk.metadata["cycle_period"]
    assert np.median([c.duration for c in accepted]) == pytest.approx(period, rel=0.03)
    assert max(c.closure_relative for c in accepted) < 0.02


def test_estimate_period_of_a_sine():
    t = np.arange(600) / 60
    assert estimate_period(np.sin(2 * np.pi * t / 1.25), 60) == pytest.approx(1.25, rel=0.005)


def test_extract_cycle_loops_without_the_closing_frame():
    walk = generate_walk("happy", cycles=4)
    cycle = segment_cycles(walk, accepted_only=True)[0]
    sub = extract_cycle(walk, cycle)
    assert sub.n_frames == cycle.stop - cycle.start
    np.testing.assert_array_equal(sub.values[0], walk.values[cycle.start])


def test_manual_ranges_and_their_errors():
    walk = generate_walk("neutral", cycles=3)
    (c,) = cycles_from_ranges(walk, [(10, 70)])
    assert (c.start, c.stop) == (10, 70) and c.closure_error > 0
    with pytest.raises(ParameterError, match=r"range 0 stop must be <= "):
        cycles_from_ranges(walk, [(10, walk.n_frames + 5)])
    with pytest.raises(SegmentationError, match=r"range 0: expected \(start, stop\), got 5"):
        cycles_from_ranges(walk, [5])


def test_a_standing_clip_has_no_cycles():
    walk = generate_walk("neutral", cycles=1, idle=0.0)
    still = walk.with_values(np.repeat(walk.values[:1], 200, axis=0))
    with pytest.raises(SegmentationError, match=r"too short or too still"):
        segment_cycles(still)


@requires_bandai
def test_bandai_walks_segment_into_loopable_cycles():
    rows = []
    for path in bandai_files():
        cycles = segment_cycles(read_bvh(path))
        accepted = [c for c in cycles if c.accepted]
        assert accepted, f"{path.name}: no accepted cycle"
        rows.append((np.median([c.duration for c in accepted]), np.median([c.closure_relative for c in accepted])))
    durations, closures = np.array(rows).T
    assert 0.6 < durations.min() and durations.max() < 2.0
    assert np.median(durations) == pytest.approx(1.1, abs=0.15)  # Bandai cycles last 1.0-1.3 s
    assert np.median(closures) < 0.02 and closures.max() < 0.05
