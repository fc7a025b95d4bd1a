"""Weights, reference selection, the parameter search, baselines, clips and the CLI."""
from pathlib import Path

import numpy as np
import pytest

from motion_core.warping.clips import cotw_clip

from motion_core import ParameterError, generate_walk, read_bvh, write_bvh
from motion_core.preparation import unwrap_angles
from motion_core.warping import (align_all, choose_parameters, cotw, ctw_warp, dtw_warp,
                                 select_reference, similarity_index, utw, utw_warp, weight_preset,
                                 weighted_correlation)

from .conftest import BANDAI, requires_bandai, run_cli


def steady_walk(style="neutral", trial=1):
    walk = generate_walk(style, trial=trial, cycles=5, idle=0.0, fps=30)
    p = walk.metadata["cycle_period"] * walk.fps
    return walk.subclip(int(1.2 * p), int(4.6 * p))


def test_weights_choose_which_limbs_align():
    walk = steady_walk()
    ref = unwrap_angles(walk).values
    m = ref.shape[0]
    legs_w, arms_w = weight_preset(walk.skeleton, "legs"), weight_preset(walk.skeleton, "arms")
    legs = (legs_w > 0) & (arms_w == 0)
    arms = (arms_w > 0) & (legs_w == 0)
    t = np.arange(m, dtype=float)
    g_legs = t + 0.045 * m * np.sin(2 * np.pi * t / (m - 1))        # two different monotone warps
    g_arms = t - 0.045 * m * np.sin(2 * np.pi * t / (m - 1))
    x = ref.copy()
    for mask, g in ((legs, g_legs), (arms, g_arms)):
        for d in np.flatnonzero(mask):
            x[:, d] = np.interp(g, t, ref[:, d])
    corr = {}
    for preset in ("legs", "arms"):
        out = cotw(x, ref, 12, 8, weight_preset(walk.skeleton, preset)).warped
        corr[preset] = (weighted_correlation(out[:, legs], ref[:, legs]), weighted_correlation(out[:, arms], ref[:, arms]))
    assert corr["legs"][0] > corr["arms"][0] + 0.01  # legs align better with leg weights
    assert corr["arms"][1] > corr["legs"][1] + 0.01  # arms align better with arm weights


def test_weight_presets_follow_table_4_2(bandai_normal):
    sk = bandai_normal.skeleton
    legs, arms, full = (weight_preset(sk, p) for p in ("legs", "arms", "full"))
    col = sk.dof_index
    assert legs[col("UpperLeg_L.Xrotation")] == 1 and arms[col("UpperLeg_L.Xrotation")] == 0
    assert arms[col("Spine.Xrotation")] == 0.5 and legs[col("Spine.Xrotation")] == 0
    assert full[col("Toes_R.Zrotation")] == 0 and full[col("Head.Xrotation")] == 1
    assert arms[col("Hips.Xposition")] == 0 and arms[col("Hips.Xrotation")] == 1  # displacement vs orientation
    with pytest.raises(ParameterError, match=r"preset must be one of 'full', 'legs', 'arms'; got 'torso'"):
        weight_preset(sk, "torso")


def test_similarity_index_by_hand_and_choice():
    rng = np.random.default_rng(0)
    base = np.column_stack([np.sin(np.linspace(0, 6, 80)), np.cos(np.linspace(0, 9, 80))])
    seqs = [base + 0.05 * rng.normal(size=base.shape) for _ in range(4)] + [rng.normal(size=(80, 2))]
    P = similarity_index(seqs)
    expected = [sum(np.prod([abs(np.corrcoef(seqs[r][:, i], seqs[j][:, i])[0, 1]) for j in range(5) if j != r])
                    for i in range(2)) for r in range(5)]
    np.testing.assert_allclose(P, expected, rtol=1e-10)
    choice = select_reference(seqs)
    assert choice.index == int(np.argmax(expected)) and choice.index != 4
    for method in ("mean", "median", "max", "min"):
        other = select_reference(seqs, method=method)
        assert other.index is None and other.reference.shape == (80, 2)
    np.testing.assert_allclose(select_reference(seqs, method="max").reference, np.max(seqs, axis=0))
    with pytest.raises(ParameterError, match=r"method must be one of 'similarity', 'mean'"):
        select_reference(seqs, method="best")


def test_align_all_makes_an_average_walk():
    walks = [unwrap_angles(steady_walk("sad", trial=k)).values for k in range(1, 5)]
    aligned = align_all(walks, 15, 10)
    r = aligned.reference.index
    np.testing.assert_allclose(aligned.results[r].frame_map, np.arange(len(walks[r])))
    assert aligned.warped.shape == (4,) + walks[r].shape
    before = np.mean([weighted_correlation(utw(w, len(walks[r])), walks[r]) for w in walks])
    after = np.mean([weighted_correlation(w, walks[r]) for w in aligned.warped])
    assert after > before


def test_parameter_search_matrices_and_choice():
    ref = unwrap_angles(steady_walk(trial=1)).values
    x = unwrap_angles(steady_walk("happy", trial=2)).values
    search = choose_parameters(x, ref, segment_lengths=[10, 16, 24], slacks=[0, 4, 8, 14])
    assert search.rho.shape == (3, 4)
    assert np.isnan(search.rho[0, 3]) and np.isnan(search.rho[1, 3])  # slack > lambda - 4
    i, j = np.unravel_index(np.nanargmax(search.objective), search.objective.shape)
    assert (search.segment_length, search.slack) == (search.segment_lengths[i], search.slacks[j])
    # every cell by brute force: warp, then rho as the mean of np.corrcoef per DOF and h
    # from the frame-to-frame path lengths, written out here
    xm = np.stack([np.interp(np.linspace(0, len(x) - 1, len(ref)), np.arange(len(x)), x[:, d])
                   for d in range(x.shape[1])], axis=1)            # UTW by hand
    for i, lam in enumerate(search.segment_lengths):
        for j, delta in enumerate(search.slacks):
            if delta > lam - 4:
                continue
            w = cotw(x, ref, lam, delta).warped
            live = [d for d in range(ref.shape[1]) if np.ptp(ref[:, d]) > 1e-6 and np.ptp(w[:, d]) > 1e-6]
            rho = np.mean([np.corrcoef(w[:, d], ref[:, d])[0, 1] for d in live])
            moving = [d for d in range(x.shape[1]) if np.abs(np.diff(xm[:, d])).sum() > 1e-9]
            h = np.mean([(np.linalg.norm(np.diff(w[:, d])) - np.linalg.norm(np.diff(xm[:, d])))
                         / np.linalg.norm(np.diff(xm[:, d])) for d in moving])
            assert search.rho[i, j] == pytest.approx(rho, abs=1e-9), (lam, delta)
            assert search.h[i, j] == pytest.approx(h, abs=1e-9), (lam, delta)
    # zero slack is uniform warping: no distortion
    assert search.h[0, 0] == pytest.approx(0.0, abs=1e-12)
    strict = choose_parameters(x, ref, v=100.0, segment_lengths=[10, 16, 24], slacks=[0, 4, 8, 14])
    assert abs(strict.h[np.unravel_index(np.nanargmax(strict.objective), strict.objective.shape)]) <= np.nanmin(np.abs(search.h)) + 1e-12


def rotated_copy_case(seed=0):
    """A 3-D curve, and a time-warped, rotated, scaled and shifted copy of it."""
    rng = np.random.default_rng(seed)
    m = 160
    s = np.linspace(0, 1, m)
    curve = lambda s: np.column_stack([np.sin(2 * np.pi * 2 * s), np.cos(2 * np.pi * 3 * s), np.sin(2 * np.pi * 5 * s + 1)])
    ref = curve(s)
    n_x = 140
    u = np.linspace(0, 1, n_x)
    g = u + 0.08 * np.sin(2 * np.pi * u)          # input time -> reference time (monotone)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    x = 3.0 * curve(g) @ q.T + np.array([5.0, -2.0, 1.0])
    true_map = np.interp(s, g, u) * (n_x - 1)      # reference frame -> input frame
    return x, ref, true_map


def test_ctw_beats_dtw_on_a_rotated_and_scaled_copy():
    x, ref, true_map = rotated_copy_case()
    err = lambda res: np.mean(np.abs(res.frame_map - true_map))
    dtw_err, ctw_res = err(dtw_warp(x, ref)), ctw_warp(x, ref)
    assert err(ctw_res) < 2.0
    assert err(ctw_res) < 0.3 * dtw_err
    assert ctw_res.info["iterations"] >= 2  # it really iterates (unlike tslearn's ctw)


def test_dtw_identity_and_still_frames():
    ref = np.column_stack([np.sin(np.linspace(0, 6, 90))])
    same = dtw_warp(ref, ref)
    np.testing.assert_allclose(same.frame_map, np.arange(90))
    half = dtw_warp(ref[::2], ref)  # a shorter input: DTW repeats input frames
    assert half.repeated_frames > 10
    assert utw_warp(ref[::2], ref).repeated_frames == 0
    ddtw = dtw_warp(ref, ref, derivative=True)
    assert ddtw.method == "DDTW" and ddtw.warped.shape == ref.shape


def test_clip_method_and_skeleton_mismatch():
    a, b = steady_walk("neutral", 1), steady_walk("tired", 2)
    warped, res = cotw_clip(a, b, 15, 10, weights="legs")
    assert warped.n_frames == b.n_frames and warped.fps == b.fps
    assert warped.metadata["cotw"]["segment_length"] == 15
    other = read_bvh(write_bvh(a, Path(__import__("tempfile").mkdtemp()) / "a.bvh"))
    other = other.with_values(other.values[:, :-3], skeleton=other.skeleton.subset_channels(
        [c if j < other.skeleton.n_joints - 1 else () for j, c in enumerate(other.skeleton.channels)]))
    with pytest.raises(ParameterError, match=r"clip has \d+ DOFs, reference \d+"):
        cotw_clip(other, b, 15, 10)
    with pytest.raises(ParameterError, match=r"give both segment_length and slack, or neither"):
        cotw_clip(a, b, 15)


def test_cli_warp_writes_clip_and_plot(tmp_path):
    a, b = tmp_path / "a.bvh", tmp_path / "b.bvh"
    write_bvh(steady_walk("neutral", 1), a)
    write_bvh(steady_walk("sad", 2), b)
    out, png = tmp_path / "out.bvh", tmp_path / "warp.png"
    proc = run_cli("warp", a, b, "-o", out, "--segment", "15", "--slack", "10", "--weights", "legs", "--plot", png)
    assert proc.returncode == 0, proc.stderr
    assert read_bvh(out).n_frames == read_bvh(b).n_frames and png.stat().st_size > 20_000
    search_png = tmp_path / "search.png"
    proc = run_cli("warp", a, b, "-o", out, "--auto", "--search-plot", search_png)
    assert proc.returncode == 0, proc.stderr
    assert search_png.stat().st_size > 20_000
    proc = run_cli("warp", a, b, "-o", out, "--segment", "15")
    assert proc.returncode == 2 and "give --segment and --slack, or --auto" in proc.stderr
    proc = run_cli("warp", a, b, "-o", out, "--segment", "15", "--slack", "14")
    assert proc.returncode == 2 and "slack must be <= segment_length - 4 = 11" in proc.stderr


@requires_bandai
def test_bandai_walks_align_better_than_uniform(load_bandai):
    a = load_bandai(BANDAI / "dataset-1" / "dataset-1_walk_happy_001.bvh")
    b = load_bandai(BANDAI / "dataset-1" / "dataset-1_walk_happy_002.bvh")
    w = weight_preset(a.skeleton, "full")
    warped, res = cotw_clip(a, b, 30, 20)
    ref = unwrap_angles(b).values
    assert weighted_correlation(warped.values, ref, w) > weighted_correlation(utw(unwrap_angles(a).values, b.n_frames), ref, w)
