"""Treadmill walks, resampling, unwrapping, filtering, trimming."""
import numpy as np
import pytest
from scipy import interpolate

from motion_core import MotionClip, ParameterError, generate_walk, lowpass, remove_global_displacement, resample, trim_idle
from motion_core.preparation import idle_range
from motion_core.preparation import drop_joints, unwrap_angles
from motion_core.skeleton import Skeleton


def one_channel(values, fps=100.0, channel="Yrotation"):
    sk = Skeleton(names=("r",), parents=(-1,), offsets=[[0, 0, 0]], channels=((channel,),))
    return MotionClip(sk, np.asarray(values, float).reshape(-1, 1), fps=fps)


def test_displacement_trend_follows_starts_and_stops_and_keeps_sway_and_bounce():
    walk = generate_walk("neutral", cycles=4, idle=1.0, variation=0.0)  # stands, speeds up, slows
    before = walk.positions()[:, 0]
    after = remove_global_displacement(walk).positions()[:, 0]
    assert np.ptp(before[:, 2]) > 300  # it walked several metres
    assert np.ptp(after[:, 2]) < 0.03 * np.ptp(before[:, 2])
    # a straight line cannot follow the standing start and end
    linear = remove_global_displacement(walk, method="linear").positions()[:, 0]
    assert np.ptp(linear[:, 2]) > 3 * np.ptp(after[:, 2])
    np.testing.assert_allclose(after[:, 1], before[:, 1])  # vertical bounce untouched
    assert np.ptp(after[:, 0]) > 1.0  # lateral sway kept


def test_displacement_all_holds_position_under_a_rotated_dummy_root():
    # dummy root turned 90 degrees: the hips' channels live in a rotated frame
    sk = Skeleton(names=("Root", "Hips"), parents=(-1, 0), offsets=[[0, 0, 0], [0, 90, 0]],
                  channels=(("Yrotation",), ("Xposition", "Yposition", "Zposition")))
    t = np.arange(50)
    values = np.column_stack([np.full(50, 90.0), 2.0 * t, 90 + np.sin(t), np.cos(t / 5)])
    clip = MotionClip(sk, values, fps=30)
    world = remove_global_displacement(clip, method="all").positions()[:, 1]
    assert np.ptp(world[:, 0]) < 1e-9 and np.ptp(world[:, 2]) < 1e-9
    np.testing.assert_allclose(world[:, 1], 90 + np.sin(t))


def test_displacement_on_bandai_dummy_root(bandai_normal):
    clip = remove_global_displacement(bandai_normal)
    hips = clip.positions()[:, clip.skeleton.index("Hips")]
    assert np.ptp(hips[:, 2]) < 20 and np.ptp(bandai_normal.positions()[:, 1, 2]) > 400


def test_unwrap_crosses_the_seam():
    clip = unwrap_angles(one_channel([170, 179, -179, -170]))
    np.testing.assert_allclose(clip.values.ravel(), [170, 179, 181, 190])


def test_resample_matches_scipy_and_keeps_time_span():
    x = np.sin(np.linspace(0, 6, 61)) * 100
    clip = one_channel(x, fps=30)
    up = resample(clip, 120)
    assert up.fps == 120 and up.n_frames == 241
    expected = interpolate.interp1d(np.arange(61) / 30, x)(np.arange(241) / 120)
    np.testing.assert_allclose(up.values.ravel(), expected, atol=1e-9)
    back = resample(up, 30)
    np.testing.assert_allclose(back.values.ravel(), x, atol=1e-9)
    cubic = resample(clip, 120, kind="cubic")
    np.testing.assert_allclose(cubic.values.ravel(), interpolate.CubicSpline(np.arange(61) / 30, x)(np.arange(241) / 120))


def test_resample_interpolates_the_short_way_round():
    half = resample(one_channel([179.0, -179.0], fps=1), 2)
    assert half.values[1, 0] == pytest.approx(180.0)  # not 0


def test_lowpass_is_zero_phase_and_removes_high_frequencies():
    fps = 100.0
    t = np.arange(400) / fps
    slow, fast = np.sin(2 * np.pi * 1.0 * t), 0.5 * np.sin(2 * np.pi * 15 * t)
    out = lowpass(one_channel(slow + fast, fps=fps), 4.0).values.ravel()
    middle = slice(100, 300)  # away from the ends
    assert np.abs(out[middle] - slow[middle]).max() < 0.02
    lags = np.arange(-20, 21)
    xcorr = [np.dot(out[100 + k:300 + k], slow[100:300]) for k in lags]
    assert lags[int(np.argmax(xcorr))] == 0  # no phase lag


def test_lowpass_rejects_cutoff_above_nyquist():
    with pytest.raises(ParameterError, match=r"cutoff_hz must be below the Nyquist frequency 15 Hz \(fps 30\); got 20"):
        lowpass(one_channel(np.zeros(10), fps=30), 20)


def test_trim_idle_finds_the_walk():
    walk = generate_walk("neutral", cycles=3, idle=1.0)
    trimmed, (start, stop) = trim_idle(walk), idle_range(walk)
    walk_start, walk_stop = walk.metadata["walk_frames"]
    fps = walk.fps
    assert walk_start <= start <= walk_start + 0.6 * fps  # the first cycle ramps up
    assert walk_stop - 0.6 * fps <= stop <= walk_stop
    assert trimmed.n_frames == stop - start


def test_trim_idle_leaves_a_steady_walk_alone():
    walk = generate_walk("neutral", cycles=4, idle=0.0)
    steady = walk.subclip(int(1.2 * walk.metadata["cycle_period"] * walk.fps),
                          int(4.8 * walk.metadata["cycle_period"] * walk.fps))
    start, stop = idle_range(steady)
    assert (start, stop) == (0, steady.n_frames)


def test_drop_joints_zeroes_toes(bandai_normal):
    clip = drop_joints(bandai_normal)
    col = clip.skeleton.dof_index("Toes_L.Xrotation")
    assert np.all(clip.values[:, col] == 0) and np.any(bandai_normal.values[:, col] != 0)


def test_turning_keeps_the_shape_and_sets_the_heading():
    from motion_core import generate_walk
    from motion_core.heading import face, heading, turn

    walk = generate_walk("happy", cycles=2)
    turned = turn(walk, 123.0)
    a, b = walk.positions(), turned.positions()
    # distances between joints and heights are unchanged; only the direction changes
    assert np.allclose(np.linalg.norm(a[:, 5] - a[:, 12], axis=1), np.linalg.norm(b[:, 5] - b[:, 12], axis=1))
    assert np.allclose(a[..., 1], b[..., 1])
    assert (heading(turned) - heading(walk)) % 360 == pytest.approx(123.0, abs=0.5)
    assert abs((heading(face(turned, -40.0)) + 40.0 + 180) % 360 - 180) < 0.5
