"""A Gaussian RBF network designed neuron by neuron as MATLAB's ``newrb`` does
(Etemad 2014, 8.4, Eq. 8.11).

The network is ``y(x) = sum_j w_j exp(-(b ||x - c_j||)^2) + w_0`` with one fixed
``b = sqrt(-ln 0.5) / spread`` for every neuron, so a neuron's output falls to 0.5 at
``spread`` from its centre (MATLAB's ``radbas`` with bias ``0.8326 / spread``). Design:

1. start with no neuron (the output is the mean target; ``learning_curve_[0]``);
2. add a neuron centred on one training input that is not yet a centre;
3. solve the output weights and bias by linear least squares (Eq. 8.11);
4. stop when the mean squared error (over samples and outputs) falls below ``goal`` or
   ``max_neurons`` neurons are in (never more than the training inputs).

Which input step 2 takes (``selection``):

* ``"newrb"`` (default): what ``newrb`` really does. Its documentation says it adds the
  input "with the greatest error", but its code (``designrb`` in ``newrb.m``, The
  MathWorks 1992-2010, revision 1.1.6.9, kept verbatim in PRTools as ``pr_newrb.m``,
  github.com/bobduin/PRTools)
  is orthogonal least squares (Chen, Cowan & Grant 1991): each candidate neuron's
  output column over the training inputs is made orthogonal (Gram-Schmidt) to the
  columns already chosen, and the candidate with the largest error-reduction ratio
  ``(p_j' t)^2 / (t' t p_j' p_j)`` wins, summed over outputs as ``sum(err^2)``. That is
  the neuron that lowers the error of a fit *without* the bias most; the bias is only
  added when the weights are solved.
* ``"residual"``: the literal reading of the documentation (and of the issue): the
  training input whose current residual ``sum_outputs (t - y)^2`` is largest.

Two details follow ``newrb`` too: the goal is first tested after the second neuron
(``designrb`` checks it only inside its loop ``for k = 2:mn``), and ``goal`` is a mean
squared error, as in the 2010 code and its documentation (some older copies, such as the
SURROGATES toolbox's ``srgtsnewrb``, compare a sum of squares with it). Where this differs from
MATLAB: least squares uses ``numpy.linalg.lstsq`` (minimum-norm) where MATLAB's ``/``
returns a basic solution; both fit the training data equally, they differ only for
rank-deficient designs (repeated inputs). A candidate whose orthogonal remainder is
below ``1e-12`` of its original energy counts as no error reduction (MATLAB divides
round-off by round-off there).

Examples
--------
Three inputs on a line, one neuron; the hand computation is in the tests:

>>> import numpy as np
>>> net = RBFNetwork(spread=1.0, max_neurons=1).fit(np.array([[0.0], [1.0], [2.0]]), [0.0, 1.0, 0.0])
>>> net.centers_.ravel().tolist(), np.round(net.predict([[0.0], [1.0]]), 6).tolist()
([1.0], [0.0, 1.0])
"""
from __future__ import annotations

import numpy as np
from scipy.spatial.distance import cdist, pdist
from sklearn.base import BaseEstimator, RegressorMixin
from sklearn.utils.validation import check_is_fitted, validate_data

from .._checks import check_int, check_option, check_positive

#: ``b * spread``: a Gaussian ``exp(-(b d)^2)`` is 0.5 at ``d = spread``.
HALF_WIDTH = float(np.sqrt(-np.log(0.5)))
SELECTIONS = ("newrb", "residual")
_NEGLIGIBLE = 1e-12


def median_spread(X) -> float:
    """The median distance between distinct rows of ``X`` (1.0 when all coincide): a
    data-scaled spread, so that a neuron reaches about half of the other inputs.

    Parameters
    ----------
    X : array_like, shape (n_samples, n_features)
        The training inputs, one row per sample.

    Returns
    -------
    float
        In input units.

    Examples
    --------
    >>> median_spread([[0.0], [1.0], [3.0]])
    2.0
    """
    d = pdist(np.asarray(X, float))
    d = d[d > 0]
    return float(np.median(d)) if d.size else 1.0


def _activations(X, centers, b) -> np.ndarray:
    """``exp(-(b ||x_i - c_j||)^2)``, shape (n_samples, n_centers)."""
    return np.exp(-(b * cdist(X, centers)) ** 2)


def _solve_output(H, Y):
    """Output weights (n_neurons, n_outputs) and bias (n_outputs,) by least squares."""
    design = np.hstack([H, np.ones((H.shape[0], 1))])
    solution = np.linalg.lstsq(design, Y, rcond=None)[0]
    return solution[:-1], solution[-1]


def _ols_scores(P, Y, YY):
    """``newrb``'s score per candidate column of ``P``: sum over outputs of the squared
    error-reduction ratio ``(p' y)^2 / (y' y p' p)``."""
    PP = np.einsum("ij,ij->j", P, P)
    with np.errstate(divide="ignore", invalid="ignore"):
        err = (P.T @ Y) ** 2 / (PP[:, None] * YY[None, :])
    err[~np.isfinite(err)] = 0.0
    return (err ** 2).sum(axis=1), PP


def design_network(X, Y, *, spread: float, goal: float, max_neurons: int, selection: str):
    """The private kernel of :class:`RBFNetwork`: inputs already checked.

    Returns ``(chosen, coef, intercept, curve)``: indices of the training inputs used as
    centres in the order added, output weights, bias and the MSE after 0, 1, ... neurons.

    Parameters
    ----------
    X : ndarray, shape (n_samples, n_features)
        The training inputs, the candidate centres.
    Y : ndarray, shape (n_samples, n_outputs)
        Their targets.
    spread : float
        Distance at which a neuron's output falls to 0.5, input units.
    goal : float
        Mean squared error at which to stop (tested from the second neuron on).
    max_neurons : int
        The most neurons (never more than ``n_samples``).
    selection : {"newrb", "residual"}
        Which training input becomes the next centre (see :class:`RBFNetwork`).

    Returns
    -------
    chosen : ndarray of int, shape (n_neurons,)
    coef : ndarray, shape (n_neurons, n_outputs)
    intercept : ndarray, shape (n_outputs,)
    curve : ndarray, shape (n_neurons + 1,)
    """
    b = HALF_WIDTH / spread
    A = _activations(X, X, b)                    # column j: neuron at input j, over all inputs
    curve = [float(np.mean((Y - Y.mean(axis=0)) ** 2))]
    chosen, left = [], list(range(X.shape[0]))
    P, YY = A.copy(), np.einsum("ij,ij->j", Y, Y)
    energy = np.einsum("ij,ij->j", A, A)
    last = None
    coef, intercept = np.zeros((0, Y.shape[1])), Y.mean(axis=0)
    for k in range(min(max_neurons, X.shape[0])):
        if selection == "newrb":
            if last is not None and last @ last > 0:   # Gram-Schmidt against the last pick
                P = P - np.outer(last, last @ P / (last @ last))
            scores, PP = _ols_scores(P, Y, YY)
            scores[PP <= _NEGLIGIBLE * energy[left]] = 0.0
            pick = int(np.argmax(scores))
            last = P[:, pick].copy()
            P = np.delete(P, pick, axis=1)
        else:
            residual = ((Y - A[:, chosen] @ coef - intercept) ** 2).sum(axis=1)
            pick = int(np.argmax(residual[left]))
        chosen.append(left.pop(pick))
        coef, intercept = _solve_output(A[:, chosen], Y)
        curve.append(float(np.mean((Y - A[:, chosen] @ coef - intercept) ** 2)))
        if k >= 1 and curve[-1] < goal:   # newrb tests the goal from its second neuron on
            break
    return np.array(chosen, dtype=int), coef, intercept, np.array(curve)


class RBFNetwork(RegressorMixin, BaseEstimator):
    """Gaussian RBF network trained as MATLAB's ``newrb`` (see the module docstring).

    Parameters
    ----------
    goal : float, default 0.0
        Mean squared error at which to stop adding neurons (the thesis's epsilon), in the
        squared units of the targets.
    spread : float or "median", default 1.0
        Distance (input units) at which a neuron's output falls to 0.5; ``"median"``
        takes the median distance between training inputs (:func:`median_spread`).
    max_neurons : int or None, default None
        At most this many neurons (None: as many as training inputs, newrb's default).
    selection : {"newrb", "residual"}, default "newrb"
        Which training input becomes the next centre.

    Attributes
    ----------
    centers_ : ndarray, shape (n_neurons, n_features)
    coef_ : ndarray, shape (n_neurons, n_outputs)
        Output weights.
    intercept_ : ndarray, shape (n_outputs,)
        Output bias.
    spread_ : float
        The spread used.
    selected_ : ndarray of int, shape (n_neurons,)
        Which training inputs became centres, in the order added.
    learning_curve_ : ndarray, shape (n_neurons + 1,)
        Training MSE with 0, 1, ..., n_neurons neurons (Fig. 8.7).
    n_features_in_ : int

    See Also
    --------
    motion_core.recognition.ensembles.RBFEnsembleClassifier : Per-class ensembles of these networks (recognition).
    motion_core.recognition.ensembles.RBFTranslator : Per-DOF networks, neutral to stylistic (translation).

    References
    ----------
    .. [1] Etemad 2014, section 8.4, eq. (8.11): S. A. Etemad, *Perceptually guided
       processing of style and affect in human motion for multimedia applications*, PhD
       thesis, Carleton University, Ottawa, 2014.
    .. [2] S. Chen, C. F. N. Cowan, P. M. Grant, "Orthogonal least squares learning
       algorithm for radial basis function networks", *IEEE Trans. Neural Netw.* 2
       (1991) 302-309.
    """

    def __init__(self, goal=0.0, spread=1.0, max_neurons=None, selection="newrb"):
        self.goal = goal
        self.spread = spread
        self.max_neurons = max_neurons
        self.selection = selection

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.target_tags.multi_output = True
        return tags

    def _checked_parameters(self, X):
        goal = check_positive("goal", self.goal, allow_zero=True)
        spread = median_spread(X) if self.spread == "median" else check_positive("spread", self.spread)
        limit = X.shape[0] if self.max_neurons is None else check_int("max_neurons", self.max_neurons, minimum=1)
        return goal, spread, limit, check_option("selection", self.selection, SELECTIONS)

    def fit(self, X, y):
        """Design the network on inputs ``X`` (n_samples, n_features) and targets ``y``
        (n_samples,) or (n_samples, n_outputs).

        Parameters
        ----------
        X : array_like, shape (n_samples, n_features)
            The training inputs, one row per sample; finite and real.
        y : array_like, shape (n_samples,) or (n_samples, n_outputs)
            Numeric targets.

        Returns
        -------
        RBFNetwork
            ``self``, fitted.

        Raises
        ------
        ParameterError
            If ``goal`` is negative, ``spread`` is neither ``"median"`` nor a number > 0,
            ``max_neurons`` is not an integer >= 1, or ``selection`` is unknown.
        ValueError
            If scikit-learn's input validation refuses ``X`` or ``y``.
        """
        X, y = validate_data(self, X, y, multi_output=True, y_numeric=True, dtype=np.float64)
        goal, spread, limit, selection = self._checked_parameters(X)
        Y = y.reshape(len(y), -1)
        chosen, coef, intercept, curve = design_network(X, Y, spread=spread, goal=goal, max_neurons=limit,
                                                        selection=selection)
        self._set_fitted(X[chosen], coef, intercept, spread, chosen, curve, y.ndim == 1)
        return self

    def _set_fitted(self, centers, coef, intercept, spread, selected, curve, single_output):
        self.centers_ = np.asarray(centers, float)
        self.coef_ = np.asarray(coef, float)
        self.intercept_ = np.asarray(intercept, float)
        self.spread_ = float(spread)
        self.selected_ = np.asarray(selected, int)
        self.learning_curve_ = np.asarray(curve, float)
        self.n_features_in_ = self.centers_.shape[1]
        self._single_output = bool(single_output)

    @property
    def n_neurons_(self) -> int:
        check_is_fitted(self)
        return len(self.centers_)

    def hidden(self, X) -> np.ndarray:
        """The radial layer's outputs, shape (n_samples, n_neurons).

        Parameters
        ----------
        X : array_like, shape (n_samples, n_features)
            Inputs with the training's number of features.

        Returns
        -------
        ndarray, shape (n_samples, n_neurons)
            In ``(0, 1]``.

        Raises
        ------
        sklearn.exceptions.NotFittedError
            If the network is not fitted.
        """
        check_is_fitted(self)
        X = validate_data(self, X, reset=False, dtype=np.float64)
        return _activations(X, self.centers_, HALF_WIDTH / self.spread_)

    def predict(self, X) -> np.ndarray:
        """Network outputs, shape (n_samples,) or (n_samples, n_outputs) as ``y`` was.

        Parameters
        ----------
        X : array_like, shape (n_samples, n_features)
            Inputs with the training's number of features.

        Returns
        -------
        ndarray, shape (n_samples,) or (n_samples, n_outputs)

        Raises
        ------
        sklearn.exceptions.NotFittedError
            If the network is not fitted.
        """
        out = self.hidden(X) @ self.coef_ + self.intercept_
        return out[:, 0] if self._single_output else out

    # -- saving without pickle ----------------------------------------------------------
    def to_arrays(self) -> dict:
        """The fitted state as plain arrays (for ``numpy.savez``), see :meth:`from_arrays`."""
        check_is_fitted(self)
        return {"centers": self.centers_, "coef": self.coef_, "intercept": self.intercept_,
                "selected": self.selected_, "learning_curve": self.learning_curve_,
                "spread": np.array(self.spread_), "single_output": np.array(self._single_output)}

    @classmethod
    def from_arrays(cls, arrays: dict, **params) -> "RBFNetwork":
        """A fitted network from :meth:`to_arrays` output and its parameters.

        Parameters
        ----------
        arrays : dict of str to ndarray
            The fields of :meth:`to_arrays`.
        **params
            The constructor's parameters (``goal``, ``spread``, ``max_neurons``,
            ``selection``).

        Returns
        -------
        RBFNetwork

        Raises
        ------
        KeyError
            If a field is missing.
        ParameterError
            If the spread is not a finite number > 0.
        """
        net = cls(**params)
        spread = check_positive("spread", float(arrays["spread"]))  # a distance: 0 would divide by zero
        net._set_fitted(arrays["centers"], arrays["coef"], arrays["intercept"], spread,
                        arrays["selected"], arrays["learning_curve"], bool(arrays["single_output"]))
        return net
