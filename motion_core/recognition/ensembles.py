"""Ensembles of Gaussian RBF networks for recognition and translation of styles
(Etemad 2014, 8.3-8.4, Eqs. 8.5-8.10).

* :class:`RBFEnsembleClassifier`: one ensemble per class (theme or neutral); in it one
  network per principal component ``i = 2..n_pcs`` maps a cycle's PC-1 coefficient
  trajectory to its PC-i trajectory (Eqs. 8.7-8.8). An unknown cycle goes to every
  ensemble; :func:`vote` picks the class (Eqs. 8.5-8.6).
* :class:`RBFTranslator`: one network per DOF maps a neutral trajectory to the stylistic
  one (Eqs. 8.9-8.10).

Inputs are cycles on one time axis (CoTW-aligned to one reference), so every
trajectory has the same ``n_frames``: a network's input and output are whole
trajectories, and its training samples are cycles, as in the thesis's MATLAB layout
(``newrb(P, T)`` with one column of ``P`` per sequence).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.utils import check_array as sklearn_check_array
from sklearn.utils.multiclass import check_classification_targets
from sklearn.utils.validation import check_is_fitted, column_or_1d, validate_data

from .._checks import check_array, check_int
from ..errors import ParameterError
from .network import RBFNetwork


@dataclass(frozen=True)
class Vote:
    """The decision of Eqs. 8.5-8.6 for each sample.

    Attributes
    ----------
    winner : ndarray of int, shape (n_samples,)
        Index of the chosen class.
    votes : ndarray of int, shape (n_samples, n_classes)
        For how many targets (PCs) each class's ensemble predicted best (Eq. 8.5).
    summed_error : ndarray, shape (n_samples, n_classes)
        Each ensemble's error summed over the targets (Eq. 8.6).
    tied : ndarray of bool, shape (n_samples,)
        Whether the tie-break decided.
    """

    winner: np.ndarray
    votes: np.ndarray
    summed_error: np.ndarray
    tied: np.ndarray


def vote(errors) -> Vote:
    """Majority vote over targets, ties broken by the summed error (Eqs. 8.5-8.6).

    Parameters
    ----------
    errors : array_like, shape (n_samples, n_classes, n_targets)
        ``||Q_x^(i) - Q_y^(i)||_2`` of every class's ensemble ``y`` for every target PC
        ``i``. Where two ensembles predict one target equally well, the first class
        gets that target's vote.

    Returns
    -------
    Vote

    Raises
    ------
    ParameterError
        If ``errors`` is not a finite 3-D array.

    See Also
    --------
    RBFEnsembleClassifier : Computes the errors and votes (its ``vote`` method).

    References
    ----------
    .. [1] Etemad 2014, section 8.3, eqs. (8.5)-(8.6): S. A. Etemad, *Perceptually
       guided processing of style and affect in human motion for multimedia
       applications*, PhD thesis, Carleton University, Ottawa, 2014.

    Examples
    --------
    >>> v = vote([[[1.0, 5.0, 1.0], [2.0, 1.0, 2.0]]])    # class 0 wins PCs 1 and 3
    >>> v.winner.tolist(), v.votes.tolist(), v.tied.tolist()
    ([0], [[2, 1]], [False])
    """
    errors = check_array("errors", errors, ndim=3)
    n_samples, n_classes, _ = errors.shape
    best = np.argmin(errors, axis=1)                                   # (n_samples, n_targets)
    votes = np.stack([(best == c).sum(axis=1) for c in range(n_classes)], axis=1)
    summed = errors.sum(axis=2)
    leaders = votes == votes.max(axis=1, keepdims=True)
    winner = np.argmin(np.where(leaders, summed, np.inf), axis=1)
    return Vote(winner, votes, summed, leaders.sum(axis=1) > 1)


def _network(params) -> RBFNetwork:
    return RBFNetwork(goal=params.goal, spread=params.spread, max_neurons=params.max_neurons,
                      selection=params.selection)


def _trajectories(name, X, n_columns_min=1) -> np.ndarray:
    """``X`` as a float64 array of shape (n_samples, n_frames, n_columns), validated as
    scikit-learn validates inputs (dense, real, finite, at least one sample and frame),
    with scikit-learn's message in a :class:`ParameterError`."""
    try:
        X = sklearn_check_array(X, allow_nd=True, dtype=np.float64, ensure_2d=False, input_name=name)
    except ValueError as exc:   # TypeError for sparse input passes unchanged, as scikit-learn's
        raise ParameterError(f"{name}: {exc}") from None
    if X.ndim != 3:
        raise ParameterError(f"{name} must have 3 dimensions (n_samples, n_frames, n_columns); got shape {X.shape}")
    if X.shape[1] < 1 or X.shape[2] < n_columns_min:
        raise ParameterError(f"{name} needs at least 1 frame and {n_columns_min} columns on its last axis; "
                             f"got shape {X.shape}")
    return X


def _class_labels(y, n_samples) -> np.ndarray:
    """``y`` as one class label per sample; refuses a missing ``y`` and continuous targets
    with scikit-learn's messages; a column vector is raveled with a warning, as there."""
    if y is None:
        raise ParameterError("RBFEnsembleClassifier requires y to be passed, but the target y is None")
    try:
        y = column_or_1d(y, warn=True)
        check_classification_targets(y)
    except ValueError as exc:
        raise ParameterError(f"y: {exc}") from None
    if y.shape != (n_samples,):
        raise ParameterError(f"y must have one label per sample ({n_samples}); got shape {y.shape}")
    return y


class RBFEnsembleClassifier(ClassifierMixin, BaseEstimator):
    """Per class, networks from the PC-1 trajectory to PC-2 .. PC-``n_pcs``.

    Parameters
    ----------
    n_pcs : int, default 10
        PC 1 is the input; PCs 2 to ``n_pcs`` the targets (the thesis's 9 networks).
    goal, spread, max_neurons, selection
        Passed to each :class:`~motion_core.recognition.network.RBFNetwork`. The thesis
        gives no values for classification; the defaults here (MSE goal 0, spread the
        median distance between a class's PC-1 trajectories, at most 10 neurons) follow
        its translation finding that 5-10 neurons generalise.

    Attributes
    ----------
    classes_ : ndarray
    networks_ : list of list of RBFNetwork
        ``networks_[c][i - 2]`` maps PC 1 to PC ``i`` for class ``classes_[c]``.

    See Also
    --------
    RBFTranslator : The translation ensemble of the same system.
    vote : The decision of eqs. (8.5)-(8.6).
    motion_core.recognition.network.RBFNetwork : One network of the ensemble.
    motion_core.recognition.baselines.make_baseline : The KNN and SVM baselines of Table 8.1.

    Notes
    -----
    ``fit`` and ``predict`` take ``X`` of shape (n_samples, n_frames, n_components):
    each cycle's PC coefficient trajectories, PC 1 first.

    References
    ----------
    .. [1] Etemad 2014, sections 8.3-8.4, eqs. (8.5)-(8.8) and (8.11): S. A. Etemad,
       *Perceptually guided processing of style and affect in human motion for
       multimedia applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """

    def __init__(self, n_pcs=10, goal=0.0, spread="median", max_neurons=10, selection="newrb"):
        self.n_pcs = n_pcs
        self.goal = goal
        self.spread = spread
        self.max_neurons = max_neurons
        self.selection = selection

    def fit(self, X, y):
        """Train one ensemble per class on that class's cycles.

        Parameters
        ----------
        X : array_like, shape (n_samples, n_frames, n_components)
            PC coefficient trajectories, PC 1 first; at least ``n_pcs`` components.
        y : array_like, shape (n_samples,)
            Class labels.

        Returns
        -------
        RBFEnsembleClassifier
            ``self``, fitted.

        Raises
        ------
        ParameterError
            If ``n_pcs`` is not an integer >= 2, ``X`` is not a finite real 3-D array with
            enough components, ``y`` is missing, continuous or has not one label per
            sample, or a network's parameters are invalid.
        TypeError
            If ``X`` is sparse.
        """
        n_pcs = check_int("n_pcs", self.n_pcs, minimum=2)
        X = _trajectories("X", X, n_pcs)
        y = _class_labels(y, X.shape[0])
        self.classes_ = np.unique(y)
        self.networks_ = [[_network(self).fit(X[y == c, :, 0], X[y == c, :, i]) for i in range(1, n_pcs)]
                          for c in self.classes_]
        return self

    def errors(self, X) -> np.ndarray:
        """``||Q_x^(i) - Q_y^(i)||_2`` per sample, class and target PC: (n_samples,
        n_classes, n_pcs - 1), in PC coefficient units.

        Parameters
        ----------
        X : array_like, shape (n_samples, n_frames, n_components)
            As for :meth:`fit`, with the training's ``n_frames``.

        Returns
        -------
        ndarray, shape (n_samples, n_classes, n_pcs - 1)

        Raises
        ------
        ParameterError
            If ``X`` is not a finite 3-D array with enough components and the training's
            number of frames.
        sklearn.exceptions.NotFittedError
            If the classifier is not fitted.
        """
        check_is_fitted(self)
        X = _trajectories("X", X, len(self.networks_[0]) + 1)
        n_frames = self.networks_[0][0].n_features_in_   # a network's input is a whole PC-1 trajectory
        if X.shape[1] != n_frames:
            raise ParameterError(f"X must have the training's {n_frames} frames; got shape {X.shape}")
        out = np.empty((X.shape[0], len(self.classes_), len(self.networks_[0])))
        for c, nets in enumerate(self.networks_):
            for i, net in enumerate(nets):
                out[:, c, i] = np.linalg.norm(X[:, :, i + 1] - net.predict(X[:, :, 0]), axis=1)
        return out

    def vote(self, X) -> Vote:
        """Eqs. 8.5-8.6 for every sample of ``X``.

        Parameters
        ----------
        X : array_like, shape (n_samples, n_frames, n_components)
            PC trajectories of the cycles to classify, with at least ``n_pcs`` components
            and the training's frame count.

        Returns
        -------
        Vote
        """
        return vote(self.errors(X))

    def predict(self, X) -> np.ndarray:
        """The class of every sample (Eqs. 8.5-8.6).

        Parameters
        ----------
        X : array_like, shape (n_samples, n_frames, n_components)
            PC trajectories of the cycles to classify, with at least ``n_pcs`` components
            and the training's frame count.

        Returns
        -------
        ndarray, shape (n_samples,)
            Labels from ``classes_``.
        """
        check_is_fitted(self)   # before reading classes_, so an unfitted model says so
        return self.classes_[self.vote(X).winner]


class RBFTranslator(BaseEstimator):
    """Per DOF, a network from the neutral trajectory to the stylistic one (Eqs.
    8.9-8.10).

    Parameters
    ----------
    goal, spread, max_neurons, selection
        Passed to each network; at most 10 neurons by default (the thesis: 5 to 10
        generalise to unseen walks, more than 15 overfit).

    Attributes
    ----------
    networks_ : list of RBFNetwork
        One per DOF, in column order (one network for a 2-D ``X``).
    n_frames_ : int or None
        Frames of the trajectories it was fitted on; None when fitted on a 2-D ``X``.
    n_features_in_ : int
        What each network takes per sample: the frames of a trajectory, or the columns of
        a 2-D ``X``.

    See Also
    --------
    RBFEnsembleClassifier : The recognition ensemble of the same system.
    motion_core.recognition.network.RBFNetwork : One network of the ensemble.
    motion_core.style.extraction.translate_style : Style translation by extracted features (chapter 6).

    Notes
    -----
    ``fit(neutral, stylistic)`` takes paired arrays (n_pairs, n_frames, n_dofs);
    ``predict(neutral)`` returns the stylistic version, same shape as its input. As a
    scikit-learn estimator it also takes a 2-D ``X`` (n_samples, n_features) with its
    targets ``y`` (n_samples,) or (n_samples, n_outputs): one DOF's trajectories, one
    network (in a pipeline, or through scikit-learn's checks).

    References
    ----------
    .. [1] Etemad 2014, sections 8.3-8.4, eqs. (8.9)-(8.11): S. A. Etemad, *Perceptually
       guided processing of style and affect in human motion for multimedia
       applications*, PhD thesis, Carleton University, Ottawa, 2014.
    """

    def __init__(self, goal=0.0, spread="median", max_neurons=10, selection="newrb"):
        self.goal = goal
        self.spread = spread
        self.max_neurons = max_neurons
        self.selection = selection

    def fit(self, neutral, stylistic):
        """Train one network per DOF on paired neutral and stylistic cycles.

        Parameters
        ----------
        neutral, stylistic : array_like, shape (n_pairs, n_frames, n_dofs)
            Paired trajectories on one time axis (degrees for rotations). Or, as
            scikit-learn's ``X`` and ``y``: ``neutral`` 2-D (n_samples, n_features) and
            ``stylistic`` (n_samples,) or (n_samples, n_outputs), for one network.

        Returns
        -------
        RBFTranslator
            ``self``, fitted.

        Raises
        ------
        ParameterError
            If the arrays are not finite and real, not 3-D, or of different shapes, or a
            network's parameters are invalid (a ``ValueError`` with scikit-learn's message
            for a 2-D ``X``).
        TypeError
            If an array is sparse.
        """
        if np.ndim(neutral) == 2:     # scikit-learn's X and y: one network, validated as its estimators do
            X, y = validate_data(self, neutral, stylistic, multi_output=True, y_numeric=True, dtype=np.float64)
            self.networks_ = [_network(self).fit(X, y)]
            self.n_frames_ = None
            return self
        neutral = _trajectories("neutral", neutral)
        stylistic = _trajectories("stylistic", stylistic)
        if neutral.shape != stylistic.shape:
            raise ParameterError(f"neutral and stylistic must pair up with one shape; got {neutral.shape} "
                                 f"and {stylistic.shape}")
        self.networks_ = [_network(self).fit(neutral[:, :, d], stylistic[:, :, d]) for d in range(neutral.shape[2])]
        self.n_frames_ = self.n_features_in_ = neutral.shape[1]
        return self

    def predict(self, neutral) -> np.ndarray:
        """The stylistic version of neutral trajectories.

        Parameters
        ----------
        neutral : array_like, shape (n, n_frames, n_dofs)
            With the training's ``n_frames`` and ``n_dofs``; 2-D (n, n_features) for a
            translator fitted on a 2-D ``X``.

        Returns
        -------
        ndarray, shape (n, n_frames, n_dofs)
            Or the network's prediction, (n,) or (n, n_outputs), for a 2-D ``X``.

        Raises
        ------
        ParameterError
            If ``neutral`` has another shape.
        sklearn.exceptions.NotFittedError
            If the translator is not fitted.
        """
        check_is_fitted(self)
        if self.n_frames_ is None:    # fitted on a 2-D X
            return self.networks_[0].predict(validate_data(self, neutral, reset=False, dtype=np.float64))
        neutral = _trajectories("neutral", neutral)
        if neutral.shape[1:] != (self.n_frames_, len(self.networks_)):
            raise ParameterError(f"neutral must have shape (n, {self.n_frames_}, {len(self.networks_)}); "
                                 f"got {neutral.shape}")
        return np.stack([net.predict(neutral[:, :, d]) for d, net in enumerate(self.networks_)], axis=2)
