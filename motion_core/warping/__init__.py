"""Time warping (Etemad 2014, chapter 4: UTW 4.2.1, CoTW 4.2-4.4).

* :func:`utw`, :func:`utw_matrix`: uniform time warping.
* :func:`cotw`: correlation-optimized time warping, with :func:`distortion` (Eq. 4.7),
  :func:`choose_parameters` (Eq. 4.8) and :func:`weight_preset` (Table 4.2).
* :func:`select_reference` (Eq. 4.9 and alternatives), :func:`align_all`.
* Baselines: :func:`dtw_warp` (DTW, derivative DTW), :func:`ctw_warp` (CTW).
* :func:`cotw_clip`: the same on motion clips.
"""
from ._utw import utw, utw_matrix
from .baselines import WarpResult, ctw_warp, dtw_warp, utw_warp
from .clips import cotw_clip
from .cotw import CoTWResult, ZeroVarianceWarning, cotw, distortion, weighted_correlation
from .reference import AlignedSet, ReferenceChoice, align_all, select_reference, similarity_index
from .search import ParameterSearch, choose_parameters
from .weights import TABLE_4_2, weight_preset

__all__ = ["AlignedSet", "CoTWResult", "ParameterSearch", "ReferenceChoice", "TABLE_4_2", "WarpResult",
           "ZeroVarianceWarning", "align_all", "choose_parameters", "cotw", "cotw_clip", "ctw_warp",
           "distortion", "dtw_warp", "select_reference", "similarity_index", "utw", "utw_matrix",
           "utw_warp", "weight_preset", "weighted_correlation"]
