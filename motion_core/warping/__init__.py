"""Time warping: UTW, CoTW and its parameter search, reference selection, baselines."""
from ._utw import utw, utw_matrix
from .cotw import CoTWResult, ZeroVarianceWarning, cotw, distortion, weighted_correlation
