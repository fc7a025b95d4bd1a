"""Recognition and translation of styles with ensembles of Gaussian RBF networks
(Etemad 2014, chapter 8), with the thesis's KNN and SVM baselines.

* :class:`RBFNetwork`: a network designed as MATLAB's ``newrb`` (Eq. 8.11);
* :class:`RBFEnsembleClassifier` and :func:`vote` (Eqs. 8.5-8.8);
  :class:`RBFTranslator` (Eqs. 8.9-8.10);
* :func:`make_baseline`: 1-NN and SVM variants of Table 8.1 (scikit-learn);
* :class:`CycleSet`, :func:`cycle_set_from_walks`: cycles per class with their takes;
  :func:`fit_features`: CoTW to one reference and PCA (8.2);
* :func:`evaluate`: the thesis's folds and folds grouped by take;
* :func:`train_model`, :func:`save_model`, :func:`load_model`: a trained system, saved
  as JSON + ``.npz``, every part checked on loading (:class:`ModelError`).
"""
from .baselines import BASELINES, make_baseline
from .dataset import CycleSet, cycle_set_from_walks
from .ensembles import RBFEnsembleClassifier, RBFTranslator, Vote, vote
from .evaluation import CLASSIFIERS, PROTOCOLS, evaluate, grouped_folds, thesis_folds
from .features import FeatureSpace, fit_features
from .model import RecognitionModel, train_model
from .network import RBFNetwork
from .storage import ModelError, load_model, save_model

__all__ = ["BASELINES", "CLASSIFIERS", "CycleSet", "FeatureSpace", "ModelError", "PROTOCOLS", "RBFEnsembleClassifier", "RBFNetwork",
           "RBFTranslator", "RecognitionModel", "Vote", "cycle_set_from_walks", "evaluate", "fit_features",
           "grouped_folds", "load_model", "make_baseline", "save_model", "thesis_folds", "train_model", "vote"]
