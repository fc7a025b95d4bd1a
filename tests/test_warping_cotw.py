"""CoTW: the dynamic programme against brute force, known warps, invariants, bad input."""
import itertools
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from motion_core import ParameterError
from motion_core.warping import ZeroVarianceWarning, cotw, distortion, utw, utw_matrix, weighted_correlation
from motion_core.warping._cotw_kernel import layout


def brute_force(x_lm, ref, lam, delta, u):
    """Every admissible eta vector, scored with numpy's corrcoef on the warped output."""
    m = ref.shape[0]
    X, L = layout(m, lam)
    c = len(L)
    best_score, best_Y = -np.inf, None
    for head in itertools.product(range(-delta, delta + 1), repeat=c - 1):
        last = -sum(head)
        if abs(last) > delta:
            continue
        Y = np.concatenate([[0], np.cumsum(L + np.array(head + (last,)))])
        fmap = np.interp(np.arange(m), Y, X)
        warped = np.column_stack([np.interp(fmap, np.arange(m), x_lm[:, i]) for i in range(x_lm.shape[1])])
        score = sum(u[i] * np.corrcoef(warped[Y[k]:Y[k + 1] + 1, i], ref[Y[k]:Y[k + 1] + 1, i])[0, 1]
                    for k in range(c) for i in range(ref.shape[1]))
        if score > best_score:
            best_score, best_Y = score, Y
    return best_score, best_Y


@st.composite
def small_cases(draw):
    m = draw(st.integers(20, 56))
    lam = draw(st.integers(max(5, -(-m // 4)), m // 2))   # at most 4 segments
    delta = draw(st.integers(0, min(lam - 4, 3)))
    n = draw(st.integers(1, 3))
    m_x = draw(st.integers(m - 6, m + 6))
    seed = draw(st.integers(0, 2 ** 32 - 1))
    rng = np.random.default_rng(seed)
    x = np.cumsum(rng.normal(size=(m_x, n)), axis=0)
    ref = np.cumsum(rng.normal(size=(m, n)), axis=0)
    u = rng.uniform(0.1, 2.0, n)
    return x, ref, lam, delta, u


@settings(max_examples=60, deadline=None)
@given(case=small_cases())
def test_dynamic_programme_equals_brute_force(case):
    x, ref, lam, delta, u = case
    res = cotw(x, ref, lam, delta, u)
    score, Y = brute_force(utw(x, ref.shape[0]), ref, lam, delta, u)
    assert res.score == pytest.approx(score, abs=1e-9)
    np.testing.assert_array_equal(res.boundaries, Y)
    assert res.eta.sum() == 0 and np.all(np.abs(res.eta) <= delta)


def smooth(m, n=4, seed=0):
    t = np.linspace(0, 1, m)
    rng = np.random.default_rng(seed)
    return np.column_stack([np.sin(2 * np.pi * (k + 1.3) * t + rng.uniform(0, 6)) * (k + 1) for k in range(n)])


def test_identity():
    ref = smooth(200)
    res = cotw(ref, ref, 40, 20)
    np.testing.assert_allclose(res.frame_map, np.arange(200))
    np.testing.assert_array_equal(res.boundaries, res.input_boundaries)
    np.testing.assert_allclose(res.warped, ref)
    assert res.score == pytest.approx(len(res.eta) * ref.shape[1])


def test_a_known_piecewise_linear_warp_is_recovered():
    m, lam, delta = 240, 40, 12
    X, L = layout(m, lam)
    eta = np.array([9, -7, 11, -12, 5, -6])
    Y = np.concatenate([[0], np.cumsum(L + eta)])
    t = np.linspace(0, 3, m)
    signal = lambda s: np.column_stack([np.sin(2 * np.pi * s), np.cos(2 * np.pi * 1.7 * s), s ** 2])
    ref = signal(t)
    # the input shows, at its frame u, what the reference shows at the output frame mapped there
    x = signal(np.interp(np.interp(np.arange(m), X, Y), np.arange(m), t))
    res = cotw(x, ref, lam, delta)
    assert np.abs(res.boundaries - Y).max() <= 1
    assert weighted_correlation(res.warped, ref) > 0.999


def test_reference_is_never_modified_and_no_still_frames():
    ref = smooth(150, seed=1)
    x = smooth(180, seed=2)
    ref_copy, x_copy = ref.copy(), x.copy()
    res = cotw(x, ref, 30, 20)
    np.testing.assert_array_equal(ref, ref_copy)
    np.testing.assert_array_equal(x, x_copy)
    assert res.warped.shape == ref.shape
    assert np.all(np.diff(res.frame_map) > 0)  # strictly increasing: no output frame repeats
    assert np.all(np.abs(np.diff(res.warped, axis=0)).max(axis=1) > 0)
    assert res.frame_map[0] == 0 and res.frame_map[-1] == pytest.approx(179)


def test_output_is_as_smooth_as_the_input():
    # the time map is piecewise linear with slopes L/(L + delta) .. L/(L - delta) (L the
    # segment's input length), so no output step exceeds the input's largest step times the steepest
    # slope: no jumps (and, above, no still frames)
    lam, delta = 40, 16
    ref, x = smooth(200, seed=3), smooth(200, seed=4)
    res = cotw(x, ref, lam, delta)
    L = np.diff(res.input_boundaries)
    slopes = L / np.diff(res.boundaries)
    assert np.all(slopes <= L / (L - delta) + 1e-9)
    step_in = np.abs(np.diff(utw(x, 200), axis=0)).max(axis=0)
    step_out = np.abs(np.diff(res.warped, axis=0)).max(axis=0)
    assert np.all(step_out <= slopes.max() * step_in + 1e-9)


def test_zero_variance_segment_is_left_out_with_a_warning():
    ref = smooth(120, n=3, seed=5)
    x = smooth(120, n=3, seed=6)
    ref[:45, 2] = 1.0  # DOF 2 still at the start of the reference
    with pytest.warns(ZeroVarianceWarning, match=r"Hips\.Xrotation \(segments 0"):
        res = cotw(x, ref, 20, 10, dof_names=["a", "b", "Hips.Xrotation"])
    assert np.isfinite(res.score) and 2 in res.excluded[0]
    # a DOF constant everywhere is dropped quietly
    ref2 = ref.copy()
    ref2[:, 1] = 3.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ZeroVarianceWarning)
        assert 1 in cotw(x, ref2, 20, 10).constant_dofs


def test_renormalised_weights_keep_the_total():
    # with one of two equal-weight DOFs constant in every window, the score equals the
    # other DOF's correlation counted with the full weight
    ref = smooth(100, n=2, seed=7)
    ref[:, 1] = np.repeat(np.arange(5.0), 20)  # piecewise constant: constant in short windows
    x = ref.copy()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ZeroVarianceWarning)
        res = cotw(x, ref, 10, 0)
    for k, excluded in enumerate(res.excluded):
        if 1 in excluded:
            assert res.segment_scores[k] == pytest.approx(2.0)


@pytest.mark.parametrize("kwargs, message", [
    (dict(segment_length=40, slack=37), r"slack must be <= segment_length - 4 = 36"),
    (dict(segment_length=60, slack=10), r"segment_length must be <= m/2 = 50 for a reference of 100 frames"),
    (dict(segment_length=3, slack=0), r"segment_length must be >= 4; got 3"),
    (dict(segment_length=20, slack=-1), r"slack must be >= 0; got -1"),
    (dict(segment_length=20, slack=5, weights=[1, 1]), r"weights must have one value per DOF \(3\); got 2"),
    (dict(segment_length=20, slack=5, weights=[1, -1, 1]), r"weights must be >= 0; weight 1 is -1"),
    (dict(segment_length=20, slack=5, weights=[0, 0, 0]), r"weights are all zero"),
])
def test_bad_parameters(kwargs, message):
    ref = smooth(100, n=3)
    with pytest.raises(ParameterError, match=message):
        cotw(ref, ref, **kwargs)


def test_bad_arrays():
    ref = smooth(100, n=3)
    with pytest.raises(ParameterError, match=r"x and reference must have the same number of DOFs; got 2 and 3"):
        cotw(ref[:, :2], ref, 20, 5)
    bad = ref.copy()
    bad[17, 1] = np.nan
    with pytest.raises(ParameterError, match=r"x must be finite; found nan at frame 17, DOF 1"):
        cotw(bad, ref, 20, 5)
    with pytest.raises(ParameterError, match=r"reference must have shape \(n_frames, n_dofs\)"):
        cotw(ref, ref[None], 20, 5)


def test_utw_matrix_and_cubic():
    x = smooth(37, n=2)
    np.testing.assert_allclose(utw(x, 90), (x.T @ utw_matrix(37, 90)).T)
    W = utw_matrix(37, 90)
    assert np.all((W > 0).sum(axis=0) <= 2) and np.allclose(W.sum(axis=0), 1)
    cubic = utw(x, 90, kind="cubic")
    assert np.abs(cubic - utw(x, 90)).max() < 0.05
    np.testing.assert_allclose(cubic[[0, -1]], x[[0, -1]])
    np.testing.assert_allclose(utw(x, 37), x)


def test_distortion_by_hand():
    x = np.array([[0.0], [1.0], [2.0], [3.0]])
    w = np.array([[0.0], [2.0], [2.5], [3.0]])
    # ||diff w|| = sqrt(4 + .25 + .25), ||diff x|| = sqrt(3)
    assert distortion(w, x) == pytest.approx((np.sqrt(4.5) - np.sqrt(3)) / np.sqrt(3))
