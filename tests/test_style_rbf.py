"""Gaussian-RBF features (Etemad 2014, chapter 7): decomposition, aggregation (Eq. 7.5),
shapes (Fig. 7.9), synthesis and inversion, feature sets as data."""
import numpy as np
import pytest

from motion_core import ParameterError, generate_walk
from motion_core.errors import ConfigError
from motion_core.style import (RBF, Feature, FeatureSet, aggregate, decompose, gaussian, load_feature_set,
                                  rank_features, rmse_curve, shape_type, synthesise)
from motion_core.style.rbf import cycle_time


def test_decomposition_recovers_known_rbfs():
    t = cycle_time(80)
    y = 6 * gaussian(t, 0.3, 0.05 ** 2) - 4 * gaussian(t, 0.7, 0.1 ** 2)
    rbfs, rmse = decompose(y + 0.02 * np.random.default_rng(1).normal(size=80), 2)
    (a, b) = rbfs
    assert a.alpha == pytest.approx(6, abs=0.1) and a.mu == pytest.approx(0.3, abs=0.01)
    assert np.sqrt(a.sigma2) == pytest.approx(0.05, abs=0.005)
    assert b.alpha == pytest.approx(-4, abs=0.1) and b.mu == pytest.approx(0.7, abs=0.01)
    assert rmse < 0.03


def test_rmse_falls_with_more_rbfs():
    t = cycle_time(60)
    signals = np.column_stack([np.sin(2 * np.pi * t) * 5, 3 * gaussian(t, 0.4, 0.01) + np.cos(4 * np.pi * t)])
    curve = rmse_curve(signals, Ms=range(1, 6))
    values = [curve[m] for m in range(1, 6)]
    assert all(b <= a + 1e-12 for a, b in zip(values, values[1:])) and values[-1] < 0.3 * values[0]


def test_aggregation_by_hand():
    # Eq. 7.5: slots sorted by mu, summed, divided by the experts who used that slot
    e1 = FeatureSet("sad", (Feature("Neck.Xrotation", (RBF(10, 0.6, 0.04), RBF(4, 0.1, 0.01))),))
    e2 = FeatureSet("sad", (Feature("Neck.Xrotation", (RBF(6, 0.2, 0.02),)), Feature("LeftArm.Xrotation", (RBF(-3, 0.5, 0.01),))))
    agg = aggregate([e1, e2])
    neck = agg.features[0]
    assert neck.dof == "Neck.Xrotation"  # used by both experts: ranked first
    first, second = neck.rbfs
    assert (first.alpha, first.mu, first.sigma2) == pytest.approx(((4 + 6) / 2, (0.1 + 0.2) / 2, (0.01 + 0.02) / 2))
    assert (second.alpha, second.mu) == pytest.approx((10, 0.6))  # only expert 1 used slot 2
    assert rank_features([e1, e2]) == [("Neck.Xrotation", 2), ("LeftArm.Xrotation", 1)]


def test_shape_types():
    assert shape_type([RBF(5, 0.5, 0.3 ** 2)]) == 1
    assert shape_type([RBF(5, 0.5, 0.05 ** 2)]) == 2
    assert shape_type([RBF(3, 0.25, 0.01), RBF(2, 0.75, 0.01)]) == 3
    assert shape_type([RBF(3, 0.25, 0.01), RBF(-2, 0.75, 0.01)]) == 4


def test_synthesis_adds_the_top_features_and_negative_w_inverts():
    walk = generate_walk("neutral", cycles=1, idle=0.0)
    fs = FeatureSet("sad", (Feature("Neck.Xrotation", (RBF(12, 0.5, 0.5),)),
                            Feature("LeftArm.Xrotation", (RBF(-5, 0.3, 0.01),))))
    col = walk.skeleton.dof_index("Neck.Xrotation")
    arm = walk.skeleton.dof_index("LeftArm.Xrotation")
    one = synthesise(walk, fs, k=1, w=0.7)
    expected = 0.7 * 12 * gaussian(cycle_time(walk.n_frames), 0.5, 0.5)
    np.testing.assert_allclose(one.values[:, col] - walk.values[:, col], expected)
    np.testing.assert_array_equal(one.values[:, arm], walk.values[:, arm])  # not in the top 1
    inverted = synthesise(walk, fs, w=-0.7)
    np.testing.assert_allclose(inverted.values[:, col] - walk.values[:, col], -expected)
    with pytest.raises(ParameterError, match=r"DOF 'Nope.Xrotation' is not in the clip"):
        synthesise(walk, FeatureSet("x", (Feature("Nope.Xrotation", (RBF(1, 0.5, 0.1),)),)))


def test_feature_sets_round_trip_and_validate(tmp_path):
    fs = FeatureSet("happy", (Feature("Head.Xrotation", (RBF(-4.5, 0.5, 0.2),)),), {"source": "test"})
    for name in ("set.json", "set.yaml"):
        again = load_feature_set(fs.save(tmp_path / name))
        assert again == fs
    (tmp_path / "bad.json").write_text('{"theme": "x", "features": [{"dof": "A.Xrotation", "rbfs": [{"alpha": 1, "mu": 0.5, "sigma2": -1}]}]}')
    with pytest.raises(ConfigError, match=r"bad.json line 1: features\[0\].rbfs\[0\].sigma2: Input should be greater "
                                          r"than 0; got -1"):
        load_feature_set(tmp_path / "bad.json")
    (tmp_path / "bad.yaml").write_text("theme: x\nfeatures:\n  - dof: A.Xrotation\n    rbf: []\n")
    with pytest.raises(ConfigError, match=r"bad.yaml line 4: features\[0\]: unknown key 'rbf'; allowed: dof, label, rbfs"):
        load_feature_set(tmp_path / "bad.yaml")


def test_analytic_jacobian_matches_finite_differences():
    from scipy.optimize import approx_fprime

    from motion_core.style.rbf import _jacobian, _model

    t = np.arange(40) / 40
    p = np.array([3.0, 0.3, np.log(0.1), -2.0, 0.7, np.log(0.05)])
    numeric = np.array([approx_fprime(p, lambda q, i=i: _model(q, t)[i], 1e-7) for i in range(t.size)])
    assert np.allclose(_jacobian(p, t), numeric, atol=1e-4)
