"""The newrb-style RBF network (Etemad 2014, Eq. 8.11) on cases with known answers."""
import numpy as np
import pytest
from sklearn.base import clone
from sklearn.model_selection import cross_val_score

from motion_core.errors import ParameterError
from motion_core.recognition import RBFNetwork
from motion_core.recognition.network import HALF_WIDTH, median_spread

X3 = np.array([[0.0], [1.0], [2.0]])
T3 = np.array([1.0, 1.0, 0.0])


def test_hand_computed_three_points():
    # Hand computation, spread 1: b = sqrt(ln 2), so a neuron's output at distance d is
    # 2^(-d^2): 1/2 at d = 1, 1/16 at d = 2. Inputs 0, 1, 2; targets t = (1, 1, 0), t't = 2.
    # Candidate columns over the inputs: c0 = (1, 1/2, 1/16), c1 = (1/2, 1, 1/2),
    # c2 = (1/16, 1/2, 1).
    # newrb's ratio (c't)^2 / (t't c'c): c0: 1.5^2 / (2 * 321/256) = 0.897;
    # c1: 1.5^2 / (2 * 1.5) = 0.75; c2: 0.5625^2 / (2 * 321/256) = 0.126 -> input 0.
    # Least squares t = w c0 + w0: mean(c0) = 25/48, S_cc = 169/384, S_ct = 11/24,
    # w = 176/169, w0 = 2/3 - w * 25/48 = 21/169, SSE = 2/3 - S_ct^2 / S_cc = 96/507,
    # MSE = 32/507. Before any neuron the output is the mean 2/3: MSE = 2/9.
    net = RBFNetwork(spread=1.0, max_neurons=1).fit(X3, T3)
    assert net.selected_.tolist() == [0]
    assert net.coef_[0, 0] == pytest.approx(176 / 169, rel=1e-12)
    assert net.intercept_[0] == pytest.approx(21 / 169, rel=1e-12)
    assert net.learning_curve_ == pytest.approx([2 / 9, 32 / 507], rel=1e-12)
    assert net.predict([[0.0]])[0] == pytest.approx(176 / 169 + 21 / 169, rel=1e-12)


def test_residual_rule_picks_the_largest_residual():
    # The mean 2/3 leaves residuals (1/3, 1/3, -2/3): the residual rule takes input 2.
    # With c2 = (1/16, 1/2, 1): S_ct = 9/16 - 25/24 = -23/48, w = -184/169,
    # w0 = 2/3 + (184/169)(25/48) = 1251/1014, SSE = 2/3 - (23/48)^2 / (169/384) = 147/1014.
    # Here the residual rule fits better: newrb's ratio ignores the bias it adds later.
    net = RBFNetwork(spread=1.0, max_neurons=1, selection="residual").fit(X3, T3)
    assert net.selected_.tolist() == [2]
    assert net.coef_[0, 0] == pytest.approx(-184 / 169, rel=1e-12)
    assert net.intercept_[0] == pytest.approx(1251 / 1014, rel=1e-12)
    assert net.learning_curve_[-1] == pytest.approx(49 / 1014, rel=1e-12)


def _no_bias_sse(columns, t):
    w = np.linalg.lstsq(columns, t, rcond=None)[0]
    return float(np.sum((t - columns @ w) ** 2))


def test_newrb_adds_the_neuron_that_lowers_the_unbiased_error_most():
    # Brute force: among the inputs not yet used, the one whose neuron, added to those
    # chosen, leaves the smallest sum of squares of a least-squares fit without bias
    # (orthogonal least squares, which is what newrb.m's designrb computes).
    rng = np.random.default_rng(4)
    X = rng.normal(size=(25, 2))
    t = np.sin(X[:, 0]) + X[:, 1] ** 2
    spread = 1.3
    net = RBFNetwork(spread=spread, max_neurons=4).fit(X, t)
    A = np.exp(-(HALF_WIDTH / spread * np.linalg.norm(X[:, None] - X[None], axis=2)) ** 2)
    chosen = []
    for _ in range(4):
        left = [j for j in range(len(X)) if j not in chosen]
        chosen.append(min(left, key=lambda j: _no_bias_sse(A[:, chosen + [j]], t)))
    assert net.selected_.tolist() == chosen


def test_recovers_a_known_sum_of_gaussians():
    spread = 0.8
    b = HALF_WIDTH / spread
    x = np.linspace(-3, 3, 61)[:, None]

    def f(v):
        return 2.0 * np.exp(-(b * (v[:, 0] + 1.0)) ** 2) - 1.5 * np.exp(-(b * (v[:, 0] - 1.5)) ** 2)

    exact = RBFNetwork(spread=spread, goal=1e-20, selection="residual").fit(x, f(x))
    order = np.argsort(exact.centers_[:, 0])
    assert exact.centers_[order, 0] == pytest.approx([-1.0, 1.5], abs=1e-12)
    assert exact.coef_[order, 0] == pytest.approx([2.0, -1.5], abs=1e-9)
    assert abs(exact.intercept_[0]) < 1e-9
    newrb = RBFNetwork(spread=spread, goal=1e-20).fit(x, f(x))
    # newrb's first pick is -1.1 (best alone, without bias); a third neuron completes it
    assert newrb.n_neurons_ <= 3
    between = np.linspace(-2.95, 2.95, 40)[:, None]
    assert np.max(np.abs(newrb.predict(between) - f(between))) < 1e-8


def test_goal_is_tested_from_the_second_neuron_as_newrb_does():
    # one neuron already reaches MSE 32/507 = 0.063 < 0.1, but newrb's loop checks the
    # goal only from its second neuron on
    net = RBFNetwork(spread=1.0, goal=0.1).fit(X3, T3)
    assert net.n_neurons_ == 2
    assert len(net.learning_curve_) == 3
    assert np.all(np.diff(net.learning_curve_) <= 1e-12)


def test_spread_is_where_a_neuron_falls_to_one_half():
    net = RBFNetwork(spread=2.5, max_neurons=1).fit([[0.0, 0.0], [3.0, 4.0]], [1.0, 0.0])
    c = net.centers_[0]
    assert net.hidden([c + [2.5, 0.0]])[0, 0] == pytest.approx(0.5)
    assert median_spread([[0.0], [1.0], [3.0]]) == pytest.approx(2.0)


def test_is_a_scikit_learn_estimator():
    net = RBFNetwork(spread="median", max_neurons=5)
    assert clone(net).get_params() == {"goal": 0.0, "spread": "median", "max_neurons": 5, "selection": "newrb"}
    net.set_params(max_neurons=3)
    x = np.linspace(0, 6, 30)[:, None]
    scores = cross_val_score(net, x, np.sin(x[:, 0]), cv=3)
    assert scores.shape == (3,)
    assert net.fit(x, np.sin(x[:, 0])).n_neurons_ == 3


@pytest.mark.parametrize("params, message", [({"spread": -1.0}, "spread"), ({"goal": -0.1}, "goal"),
                                             ({"max_neurons": 0}, "max_neurons"),
                                             ({"selection": "largest"}, "selection")])
def test_bad_parameters_are_named(params, message):
    with pytest.raises(ParameterError, match=message):
        RBFNetwork(**params).fit(X3, T3)
