"""Style extraction and translation (Etemad 2014, chapter 6)."""
from __future__ import annotations

import numpy as np
import pytest

from motion_core import extract_cycle, generate_walk, remove_global_displacement, segment_cycles
from motion_core.errors import MotionFormatError, ParameterError
from motion_core.style.extraction import (extract_features, extract_style, load_style_features,
                                             select_neutral, translate_style)
from motion_core.style.footskate import pin_stance_foot, skate
from motion_core.style.measures import gait_measures
from motion_core.style.rbf import cycle_time, gaussian
from motion_core.style.splines import cue_frames, cue_spline, smoothing_spline
from motion_core.warping import utw

from .conftest import BANDAI, requires_bandai

_CYCLES = {}


def walker_cycle(style="neutral", actor=1, trial=1):
    key = (style, actor, trial)
    if key not in _CYCLES:
        w = remove_global_displacement(generate_walk(style, actor_index=actor, trial=trial, cycles=3))
        _CYCLES[key] = extract_cycle(w, segment_cycles(w, accepted_only=True)[1])
    return _CYCLES[key].copy()


# -- splines ---------------------------------------------------------------------------
def test_cue_spline_meets_eqs_6_17_to_6_22():
    rng = np.random.default_rng(1)
    y = np.cumsum(rng.normal(size=60))
    r = 7
    s = cue_spline(y, r)
    t = cue_frames(60, r)
    assert np.allclose(s[t], y[t])                                  # Eqs. 6.17-6.18
    from scipy.interpolate import CubicSpline

    spline = CubicSpline(t, y[t], bc_type=((1, y[1] - y[0]), (1, y[-1] - y[-2])))
    assert spline(t[0], 1) == pytest.approx(y[1] - y[0])           # Eq. 6.21
    assert spline(t[-1], 1) == pytest.approx(y[-1] - y[-2])        # Eq. 6.22
    for k in t[1:-1]:                                               # Eqs. 6.19-6.20: C2 at the cues
        assert spline(k - 1e-7, 2) == pytest.approx(spline(k + 1e-7, 2), abs=1e-4)


def test_smoothing_spline_equals_matlab_csaps():
    """csaps (the package) ports MATLAB's csaps; ours goes through SciPy with lam = (1-p)/p."""
    csaps = pytest.importorskip("csaps")
    rng = np.random.default_rng(2)
    y = np.repeat(rng.normal(size=9), 11) + 0.1 * rng.normal(size=99)
    x = np.arange(99.0)
    for p in (0.001, 0.01, 0.2, 0.9):
        assert np.allclose(smoothing_spline(y, p), csaps.csaps(x, y, x, smooth=p), atol=1e-9)


def test_smoothing_spline_solves_the_penalised_problem():
    """Independent check: the p = 0.01 spline's value vector beats nearby candidates on
    p*sum(err^2) + (1-p)*int(f''^2) computed by the natural-spline penalty matrix."""
    y = np.repeat([0.0, 2.0, -1.0, 1.0], 8)
    n, p = len(y), 0.01
    # Reinsch: int f''^2 = g' Q R^-1 Q' g for a natural cubic spline through values g (h = 1)
    Q = np.zeros((n, n - 2))
    for j in range(n - 2):
        Q[j, j], Q[j + 1, j], Q[j + 2, j] = 1.0, -2.0, 1.0
    R = np.diag(np.full(n - 2, 4 / 6)) + np.diag(np.full(n - 3, 1 / 6), 1) + np.diag(np.full(n - 3, 1 / 6), -1)
    K = Q @ np.linalg.solve(R, Q.T)
    g_direct = np.linalg.solve(p * np.eye(n) + (1 - p) * K, p * y)
    assert np.allclose(smoothing_spline(y, p), g_direct, atol=1e-8)
    assert not np.allclose(smoothing_spline(y, p), y, atol=0.05)


def test_smoothing_spline_rejects_bad_p():
    with pytest.raises(ParameterError, match=r"p must be in \(0, 1\]"):
        smoothing_spline(np.zeros(10), 1.5)


# -- extraction on a synthetic clip with known parts ------------------------------------
def _styled(neutral, *, ratio=1.2, posture_dofs=("LeftUpLeg.Xrotation", "Neck.Xrotation"),
            movement_dof="LeftArm.Xrotation"):
    m = int(round(neutral.n_frames * ratio))
    t = cycle_time(m)
    post = 8 * gaussian(t, 0.5, 0.3 ** 2)
    mov = 12 * gaussian(t, 0.3, 0.04 ** 2)
    values = utw(neutral.values, m)
    for d in posture_dofs:
        values[:, neutral.dof_names.index(d)] += post
    values[:, neutral.dof_names.index(movement_dof)] += mov
    return neutral.with_values(values, name="synthetic_styled"), post, mov


def test_extraction_recovers_known_parts():
    neutral = walker_cycle()
    styled, post, mov = _styled(neutral)
    others = [walker_cycle(actor=2), walker_cycle(trial=2)]
    f = extract_style(styled, [others[0], neutral, others[1]])
    assert f.metadata["neutral"] == neutral.name                    # Eq. 6.14 picks the true one
    assert f.time_ratio == pytest.approx(1.2, rel=0.02)              # Eq. 6.29
    names = list(f.dof_names)
    for d in ("LeftUpLeg.Xrotation", "Neck.Xrotation"):              # a moving and a still DOF
        assert np.corrcoef(f.posture[:, names.index(d)], post)[0, 1] >= 0.9, d
    j = names.index("LeftArm.Xrotation")
    assert np.corrcoef(f.movement[:, j], mov)[0, 1] >= 0.9
    assert 2.0 <= np.nanmedian(f.omega) <= 12.0
    # untouched DOFs carry (nearly) no feature
    k = names.index("RightArm.Xrotation")
    assert np.abs(f.total()[:, k]).max() < 0.35 * np.abs(mov).max()


def test_extraction_of_a_neutral_against_itself_leaves_only_spline_error():
    n = walker_cycle()
    f = extract_style(n, [n])
    assert f.time_ratio == 1.0
    assert np.allclose(f.reference, n.values, atol=1e-9)          # CoTW of a clip onto itself: identity
    # what is left is the splines' own error: small beside the motion
    moving = np.ptp(n.values, axis=0) > 1.0
    rms = np.sqrt(np.mean(f.total()[:, moving] ** 2, axis=0))
    assert np.median(rms / n.values[:, moving].std(axis=0)) < 0.15


def test_features_round_trip_and_bad_files(tmp_path):
    n = walker_cycle()
    styled, _, _ = _styled(n)
    f = extract_style(styled, [n])
    path = f.save(tmp_path / "f.json")
    g = load_style_features(path)
    assert g.dof_names == f.dof_names and g.time_ratio == f.time_ratio
    assert np.allclose(g.movement, f.movement, atol=1e-6) and np.allclose(g.reference, f.reference, atol=1e-6)
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "affectlab-style-features", "dof_names": ["a"], "time_ratio": 1, '
                   '"movement": [[0, 1]], "posture": [[0, 1]]}')
    with pytest.raises(MotionFormatError, match=r"bad.json.*'movement' must be n_frames rows of 1 values"):
        load_style_features(bad)
    bad.write_text("{")
    with pytest.raises(MotionFormatError, match="not JSON"):
        load_style_features(bad)


def test_extraction_checks_input():
    n = walker_cycle()
    with pytest.raises(ParameterError, match="same shape"):
        extract_features(np.zeros((20, 3)), np.zeros((21, 3)), fs=30, m_neutral=20)
    with pytest.raises(ParameterError, match="r_values must lie in 1..19"):
        extract_features(np.zeros((20, 3)), np.zeros((20, 3)), fs=30, m_neutral=20, r_values=[40])
    with pytest.raises(ParameterError, match="at least one neutral"):
        select_neutral(n, [])


def test_translation_moves_measures_like_the_style():
    neutral, other = walker_cycle(), walker_cycle(actor=2)
    sad = walker_cycle("sad")
    f = extract_style(sad, [neutral])
    out = translate_style(f, other)
    assert out.n_frames == round(other.n_frames * f.time_ratio)
    m_n, m_s, m_t = gait_measures(other), gait_measures(sad), gait_measures(out)
    for key in ("head_pitch_deg", "arm_swing_pct", "cycle_s"):
        assert np.sign(m_t[key] - m_n[key]) == np.sign(m_s[key] - m_n[key]), key
    # the head-pitch change carries over almost whole
    assert (m_t["head_pitch_deg"] - m_n["head_pitch_deg"]) > 0.6 * (m_s["head_pitch_deg"] - m_n["head_pitch_deg"])
    aligned = translate_style(f, other, align="cotw")
    assert aligned.n_frames == sad.n_frames
    none = translate_style(f, other, time=False, movement=False, posture=False)
    assert np.allclose(none.values[:, ~other.skeleton.rotation_mask], other.values[:, ~other.skeleton.rotation_mask])


def test_translation_refuses_another_skeleton():
    from motion_core.style.extraction import StyleFeatures

    f = StyleFeatures(("a.Xrotation",), np.zeros((5, 1)), np.zeros((5, 1)), 1.0, np.zeros(1), np.zeros(1), 30.0)
    with pytest.raises(ParameterError, match="other DOFs than the features"):
        translate_style(f, walker_cycle())


def test_skate_cleanup_plants_the_stance_foot():
    walk = generate_walk("neutral", cycles=3)
    treadmill = remove_global_displacement(walk, method="all")    # a walk in place skates backwards
    before = skate(treadmill)
    fixed = pin_stance_foot(treadmill)
    after = skate(fixed)
    assert np.median(before) > 0.2
    assert np.median(after) < 1e-6 and after.max() < 1e-6
    assert fixed.metadata["skate_cleanup"] == "stance foot pinned"


@requires_bandai
def test_bandai_sad_translation(load_bandai):
    def first_cycles(name, k):
        w = remove_global_displacement(load_bandai(BANDAI / "dataset-1" / f"{name}.bvh"))
        return [extract_cycle(w, c) for c in segment_cycles(w, accepted_only=True)[:k]]

    normal = first_cycles("dataset-1_walk_normal_001", 4)
    sad = first_cycles("dataset-1_walk_sad_001", 2)[1]
    f = extract_style(sad, normal[:3])
    assert 1.2 < f.time_ratio < 1.8                      # sad walks are slower (Table 6.3: 1.23)
    assert 2.0 <= np.nanmean(f.omega) <= 8.0             # the thesis's range
    out = translate_style(f, normal[3])
    m_n, m_s, m_t = gait_measures(normal[3]), gait_measures(sad), gait_measures(out)
    for key in ("head_pitch_deg", "arm_swing_pct", "cycle_s"):
        assert np.sign(m_t[key] - m_n[key]) == np.sign(m_s[key] - m_n[key]), key


def test_style_cli_extract_translate_synthesise(tmp_path):
    from motion_core import read_bvh, write_walk
    from studies.cli import main

    paths = {}
    for style, actor in (("sad", 1), ("neutral", 1), ("neutral", 2)):
        paths[(style, actor)] = write_walk(generate_walk(style, actor_index=actor, cycles=3),
                                           tmp_path / f"{style}{actor}.bvh")
    feats = tmp_path / "sad.json"
    assert main(["style", "extract", str(paths[("sad", 1)]), str(paths[("neutral", 1)]), "-o", str(feats),
                 "--plot", str(tmp_path / "sad")]) == 0
    assert (tmp_path / "sad_omega.png").stat().st_size > 0 and (tmp_path / "sad_parts.png").stat().st_size > 0
    out = tmp_path / "translated.bvh"
    assert main(["style", "translate", str(feats), str(paths[("neutral", 2)]), "-o", str(out),
                 "--skate-cleanup"]) == 0
    assert read_bvh(out).n_frames > 10
    assert main(["style", "translate", str(feats), str(paths[("neutral", 2)]), "-o", str(out),
                 "--parts", "time,colour"]) == 2
    syn = tmp_path / "happy.bvh"
    assert main(["style", "synthesise", str(paths[("neutral", 2)]), "-o", str(syn), "--theme", "happy",
                 "-k", "4", "-w", "-0.7"]) == 0
    assert main(["style", "synthesise", str(paths[("neutral", 2)]), "-o", str(syn), "--theme", "proud"]) == 2


def test_neutral_at_another_frame_rate_is_resampled():
    from motion_core.preparation import resample

    neutral = walker_cycle()
    styled, _, _ = _styled(neutral, ratio=1.1)
    f = extract_style(styled, [resample(neutral, 120.0)])
    assert f.time_ratio == pytest.approx(1.1, rel=0.03)
    with pytest.raises(ParameterError, match="has 5 frames; extraction needs at least 8"):
        extract_features(np.zeros((5, 2)), np.zeros((5, 2)), fs=30, m_neutral=5)


def test_opposite_headings_are_turned_before_comparing():
    """A take walking the other way gives the same features (root lean included) and its
    translation keeps its own heading."""
    from motion_core.heading import heading, turn

    neutral, other = walker_cycle(), walker_cycle(actor=2)
    sad = walker_cycle("sad")
    f = extract_style(sad, [neutral])
    g = extract_style(sad, [turn(neutral, 180.0)])
    assert np.allclose(f.total(), g.total(), atol=1e-6)
    back = turn(other, 180.0)
    out = translate_style(f, back)
    assert abs((heading(out) - heading(back) + 180) % 360 - 180) < 3.0
    m_fwd, m_back = gait_measures(translate_style(f, other)), gait_measures(out)
    for key in ("head_pitch_deg", "trunk_lean_deg", "arm_swing_pct"):
        assert m_back[key] == pytest.approx(m_fwd[key], abs=0.01), key
