"""Style features (Etemad 2014, chapters 6-7): extraction of movement, posture and time
parts and style translation (chapter 6); Gaussian-RBF feature sets, their decomposition,
aggregation over experts, ranking, shape types, default theme sets and synthesis
(chapter 7); gait measures and foot-skate clean-up."""
from .extraction import StyleFeatures, extract_style, load_style_features, select_neutral, translate_style
from .measures import MEASURES, gait_measures
from .rbf import (RBF, Feature, FeatureSet, aggregate, decompose, gaussian, load_feature_set,
                  posture_movement_share, rank_features, rmse_curve, shape_type, synthesise)
from .themes import PLANES, THEMES, anatomical_channels, default_feature_set

__all__ = ["MEASURES", "PLANES", "RBF", "THEMES", "anatomical_channels", "Feature", "FeatureSet", "StyleFeatures", "aggregate", "decompose",
           "default_feature_set", "extract_style", "gait_measures", "gaussian", "load_feature_set",
           "load_style_features", "posture_movement_share", "rank_features", "rmse_curve", "select_neutral", "shape_type", "synthesise",
           "translate_style"]
