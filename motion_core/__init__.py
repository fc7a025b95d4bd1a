"""affectlab's motion core: motion clips, file formats, skeleton families, preparation,
gait cycles, temporal alignment (:mod:`~motion_core.warping`), style extraction and
synthesis (:mod:`~motion_core.style`) and affect recognition (:mod:`~motion_core.recognition`,
scikit-learn estimators). Computation only: no display and no PsychoPy. What every package
stands on (file schemas, YAML loading, durable storage, the output-folder rule) is kept
apart in :mod:`motion_core.infrastructure`.

>>> from motion_core import generate_walk, segment_cycles
>>> walk = generate_walk("sad", cycles=3)
>>> walk.metadata["synthetic"]
True
>>> len([c for c in segment_cycles(walk) if c.accepted]) >= 3
True
"""
from .asf_amc import read_amc, read_asf
from .bvh import parse_bvh, read_bvh, write_bvh
from .c3d import read_c3d
from .clip import MotionClip
from .cycles import GaitCycle, cycles_from_ranges, extract_cycle, segment_cycles
from .errors import AffectlabError, MotionFormatError, ParameterError, SegmentationError, SkeletonError
from .families import MARKERS, REGIONS, STICK_EDGES, JointMap, joint_map, marker_positions
from .io import describe, load_motion
from .kinematics import forward_kinematics
from .preparation import idle_range, lowpass, remove_global_displacement, resample, trim_idle, unwrap_angles
from .skeleton import Skeleton
from .walker import STYLES, generate_walk, write_walk



def _version() -> str:
    """The installed distribution's version (pyproject.toml is its only source)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("affectlab")
    except PackageNotFoundError:   # run from a source tree that was never installed
        return "0+unknown"


__version__ = _version()

__all__ = [
    "AffectlabError", "GaitCycle", "JointMap", "MARKERS", "MotionClip", "MotionFormatError",
    "ParameterError", "REGIONS", "STICK_EDGES", "STYLES", "SegmentationError", "Skeleton",
    "SkeletonError", "cycles_from_ranges", "describe", "extract_cycle", "forward_kinematics",
    "generate_walk", "idle_range", "joint_map", "load_motion", "lowpass", "marker_positions", "parse_bvh",
    "read_amc", "read_asf", "read_bvh", "read_c3d", "remove_global_displacement", "resample",
    "segment_cycles", "trim_idle", "unwrap_angles", "write_bvh", "write_walk",
]
