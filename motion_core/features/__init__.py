"""Style features (Etemad 2014, chapters 6-7). So far: Gaussian-RBF feature sets, their
decomposition, aggregation over experts, ranking, shape types and synthesis (chapter 7)."""
from .rbf import (RBF, Feature, FeatureSet, aggregate, decompose, gaussian, load_feature_set, rank_features,
                  rmse_curve, shape_type, synthesise)

__all__ = ["RBF", "Feature", "FeatureSet", "aggregate", "decompose", "gaussian", "load_feature_set",
           "rank_features", "rmse_curve", "shape_type", "synthesise"]
