"""scikit-learn's estimator checks over the RBF network and the two ensembles
(Etemad 2014, chapter 8).

``RBFNetwork`` is a plain 2-D regressor and passes every check. The ensembles take
trajectories, shape (n_samples, n_frames, n_components), not a 2-D array: run directly,
they pass the checks of the API (parameters, cloning, repr, tags, unfitted errors) and
the data checks are expected to fail, each with its reason below. For the classifier, a
thin adapter (:class:`OneFrameEnsemble`) reads a 2-D ``X`` as one-frame trajectories,
one component per column, so the data checks exercise the ensemble's own ``fit`` and
``predict``. The translator's fit takes two paired 3-D arrays (neutral and stylistic),
and, as scikit-learn's estimators, a 2-D ``X`` with its ``y`` (one DOF, one network):
it passes the data checks on those, and its contracts on 3-D data are checked at the end.

Checks listed as expected failures run with ``xfail_strict``: one that starts passing
fails the suite, so the lists stay true. Small networks (at most 5 to 10 neurons) keep
the whole file to a few seconds; the thesis defaults grow a neuron per training sample.
"""
import pickle

import numpy as np
import pytest
from scipy import sparse
from sklearn.base import clone
from sklearn.exceptions import NotFittedError
from sklearn.utils.estimator_checks import parametrize_with_checks

from motion_core.errors import ParameterError
from motion_core.recognition import RBFEnsembleClassifier, RBFNetwork, RBFTranslator, vote


class OneFrameEnsemble(RBFEnsembleClassifier):
    """The classifier on a 2-D ``X`` read as one-frame trajectories: sample ``i`` is
    ``X[i]`` as (1 frame, n_features components), PC 1 the first column."""

    def fit(self, X, y):
        return super().fit(_one_frame(X), y)

    def errors(self, X):
        return super().errors(_one_frame(X))


def _one_frame(X):
    """(n, f) -> (n, 1, f); anything else (sparse, 1-D, lists of lists) as the ensemble
    would see it, so its own validation answers."""
    if sparse.issparse(X):
        return X
    X = np.asarray(X)
    return X[:, None, :] if X.ndim == 2 else X


_THREE_D = ("fit takes (n_samples, n_frames, n_components) trajectories, not the check's 2-D array "
            "(checked through OneFrameEnsemble / the 3-D tests below)")
_DATA_CHECKS = ["check_classifier_data_not_an_array", "check_classifiers_classes", "check_classifiers_one_label",
                "check_classifiers_regression_target", "check_classifiers_train", "check_dict_unchanged",
                "check_dont_overwrite_parameters", "check_dtype_object", "check_estimators_dtypes",
                "check_estimators_fit_returns_self", "check_estimators_nan_inf", "check_estimators_overwrite_params",
                "check_estimators_pickle", "check_f_contiguous_array_estimator", "check_fit2d_1feature",
                "check_fit2d_1sample", "check_fit2d_predict1d", "check_fit_check_is_fitted", "check_fit_idempotent",
                "check_fit_score_takes_y", "check_methods_sample_order_invariance", "check_methods_subset_invariance",
                "check_n_features_in", "check_n_features_in_after_fitting", "check_pipeline_consistency",
                "check_positive_only_tag_during_fit", "check_readonly_memmap_input", "check_supervised_y_2d"]
_NO_FEATURE_COUNT = ("the ensemble reads PCs 1..n_pcs and accepts trajectories with more components (documented: "
                     "at least n_pcs), so the adapter's extra columns are ignored, not refused; it has no "
                     "n_features_in_ (its networks check the frames)")
ONE_FRAME_EXPECTED = {
    "check_n_features_in": _NO_FEATURE_COUNT,
    "check_n_features_in_after_fitting": _NO_FEATURE_COUNT,
    "check_classifiers_train": _NO_FEATURE_COUNT + "; and on one-frame blobs predicting column 2 from column 1 "
                               "per class is a weak classifier (accuracy below the check's 0.83)",
    "check_fit2d_1feature": "the ensemble needs n_pcs >= 2 components (PC 1 in, PCs 2.. out); its message names "
                            "the components, not scikit-learn's 'n_features = 1'",
    "check_estimators_empty_data_messages": "0 columns is 0 components: refused by the ensemble's own message "
                                            "(at least n_pcs columns), not scikit-learn's '0 feature(s)'",
    "check_fit2d_predict1d": "a 1-D X is refused naming the 3 dimensions needed, not with 'Reshape your data'",
}


def _expected_failures(estimator):
    if isinstance(estimator, OneFrameEnsemble):
        return ONE_FRAME_EXPECTED
    if isinstance(estimator, RBFEnsembleClassifier):
        return {**{c: _THREE_D for c in _DATA_CHECKS}, "check_requires_y_none": _THREE_D}
    if isinstance(estimator, RBFTranslator):
        return {"check_fit_score_takes_y": "fit names its arguments neutral and stylistic (the paired trajectories "
                                           "of Eqs. 8.9-8.10), not X and y; they are taken in that order"}
    return {}


@parametrize_with_checks([RBFNetwork(spread="median", max_neurons=10),
                          RBFNetwork(spread="median", max_neurons=8, selection="residual", goal=1e-3),
                          OneFrameEnsemble(n_pcs=2, max_neurons=5),
                          RBFEnsembleClassifier(n_pcs=2, max_neurons=5),
                          RBFTranslator(max_neurons=5)],
                         expected_failed_checks=_expected_failures, xfail_strict=True)
def test_scikit_learn_estimator_checks(estimator, check):
    check(estimator)


# -- the checks the 2-D suite cannot run, on trajectories -------------------------------
def _paired_trajectories(n_pairs=8, n_frames=6, n_dofs=3, seed=0):
    rng = np.random.default_rng(seed)
    neutral = rng.normal(size=(n_pairs, n_frames, n_dofs))
    return neutral, 2.0 * neutral + np.sin(neutral)


@pytest.mark.parametrize("make", [lambda: RBFTranslator(max_neurons=5),
                                  lambda: RBFEnsembleClassifier(n_pcs=3, max_neurons=5)])
def test_unfitted_ensembles_raise_not_fitted(make):
    neutral, _ = _paired_trajectories()
    with pytest.raises(NotFittedError):
        make().predict(neutral)


def _fit(estimator, neutral, stylistic):
    if isinstance(estimator, RBFTranslator):
        return estimator.fit(neutral, stylistic)
    return estimator.fit(np.concatenate([neutral, stylistic]), ["neutral"] * len(neutral) + ["styled"] * len(neutral))


@pytest.mark.parametrize("make", [lambda: RBFTranslator(max_neurons=5),
                                  lambda: RBFEnsembleClassifier(n_pcs=3, max_neurons=5)])
def test_ensembles_fit_idempotent_pickle_order_and_inputs_untouched(make):
    neutral, stylistic = _paired_trajectories()
    kept = neutral.copy(), stylistic.copy()
    fitted = _fit(make(), neutral, stylistic)
    assert _fit(make(), neutral, stylistic).predict(neutral).tolist() == fitted.predict(neutral).tolist()
    np.testing.assert_array_equal(kept[0], neutral)                      # fit does not write into its input
    np.testing.assert_array_equal(kept[1], stylistic)
    again = pickle.loads(pickle.dumps(fitted))
    np.testing.assert_array_equal(again.predict(neutral), fitted.predict(neutral))
    order = np.random.default_rng(1).permutation(len(neutral))
    np.testing.assert_array_equal(fitted.predict(neutral[order]), fitted.predict(neutral)[order])
    assert clone(fitted).get_params() == fitted.get_params() and not hasattr(clone(fitted), "networks_")


def test_translator_takes_a_2d_x_as_one_network_and_counts_its_features():
    neutral, stylistic = _paired_trajectories()
    three = RBFTranslator(max_neurons=5).fit(neutral, stylistic)
    assert three.n_features_in_ == neutral.shape[1] and len(three.networks_) == neutral.shape[2]
    one = RBFTranslator(max_neurons=5).fit(neutral[:, :, 0], stylistic[:, :, 0])     # one DOF: X and y
    assert one.n_features_in_ == neutral.shape[1] and one.n_frames_ is None
    np.testing.assert_allclose(one.predict(neutral[:, :, 0]), three.predict(neutral)[:, :, 0])
    with pytest.raises(ParameterError, match="3 dimensions"):
        three.predict(neutral[:, :, 0])
    with pytest.raises(ValueError, match=f"X has 5 features, but RBFTranslator is expecting {neutral.shape[1]}"):
        one.predict(neutral[:, :5, 0])


@pytest.mark.parametrize("bad, message", [(np.nan, "NaN"), (np.inf, "infinity"), (1j, "Complex data not supported")])
def test_ensembles_refuse_nan_infinite_and_complex_trajectories(bad, message):
    neutral, stylistic = _paired_trajectories()
    spoiled = neutral.astype(complex) if isinstance(bad, complex) else neutral.copy()
    spoiled[2, 3, 1] = bad
    with pytest.raises(ParameterError, match=message):
        RBFTranslator().fit(spoiled, stylistic)
    with pytest.raises(ParameterError, match=message):
        RBFEnsembleClassifier(n_pcs=3).fit(spoiled, ["a", "b"] * 4)


def test_ensembles_refuse_sparse_input_saying_so():
    with pytest.raises(TypeError, match="dense data is required"):
        RBFEnsembleClassifier(n_pcs=2).fit(sparse.csr_matrix(np.ones((4, 3))), [0, 1, 0, 1])


def test_classifier_refuses_continuous_or_missing_targets_and_other_frame_counts():
    neutral, stylistic = _paired_trajectories()
    X = np.concatenate([neutral, stylistic])
    with pytest.raises(ParameterError, match="Unknown label type"):
        RBFEnsembleClassifier(n_pcs=3).fit(X, np.linspace(0, 1, len(X)))
    with pytest.raises(ParameterError, match="target y is None"):
        RBFEnsembleClassifier(n_pcs=3).fit(X, None)
    fitted = RBFEnsembleClassifier(n_pcs=3, max_neurons=5).fit(X, [0] * 8 + [1] * 8)
    with pytest.raises(ParameterError, match="training's 6 frames"):
        fitted.predict(X[:, :5])


def test_vote_refuses_complex_errors_instead_of_dropping_the_imaginary_part():
    # numpy's float64 conversion keeps only the real part (with a ComplexWarning): the
    # shared check_array refuses complex input, as scikit-learn's does.
    with pytest.raises(ParameterError, match="must be real"):
        vote(np.array([[[1.0, 2.0], [1.0 + 1j, 1.0]]]))
