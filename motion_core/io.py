"""Load any supported motion file by its extension, and describe a clip."""
from __future__ import annotations

import os
from pathlib import Path

from .clip import MotionClip
from .errors import MotionFormatError, SkeletonError, no_such
from .families import REGIONS, joint_map

FORMATS = {".bvh": "BVH", ".amc": "AMC (with its ASF)", ".c3d": "C3D"}


def load_motion(path: str | os.PathLike, *, asf: str | os.PathLike | None = None,
                fps: float | None = None) -> MotionClip:
    """Read a BVH, AMC or C3D file.

    For AMC the skeleton comes from ``asf``, or else from the only ``.asf`` file in the
    same folder (or the one with the AMC's subject prefix, CMU style ``07_01.amc`` ->
    ``07.asf``). ``fps`` is needed for AMC only (default 120).

    Parameters
    ----------
    path : str or path-like
        The motion file; its extension (``.bvh``, ``.amc``, ``.c3d``, any letter case)
        picks the reader.
    asf : str or path-like, optional
        The ASF skeleton of an AMC file. An ASF of the same stem is tried first, then the
        subject's ASF, then the only ``.asf`` in the folder.
    fps : float, optional
        Frame rate of an AMC file in Hz (AMC does not store it); 120 when omitted. BVH and
        C3D files carry their own rate and ignore it.

    Returns
    -------
    MotionClip

    Raises
    ------
    MotionFormatError
        If the extension is not supported, the file does not exist, no ASF can be found
        for an AMC file, or the reader cannot parse the file.
    """
    from .asf_amc import read_amc
    from .bvh import read_bvh
    from .c3d import read_c3d

    path = Path(path)
    ext = path.suffix.lower()
    if ext not in FORMATS:
        raise MotionFormatError(f"unknown file type {path.suffix!r}; allowed: "
                                f"{', '.join(f'{k} ({v})' for k, v in FORMATS.items())}", path)
    if not path.is_file():
        raise MotionFormatError(no_such("file", path), path)
    if ext == ".bvh":
        return read_bvh(path)
    if ext == ".c3d":
        return read_c3d(path)
    if asf is None:
        asf = _find_asf(path)
    return read_amc(path, asf, fps=fps or 120.0)


def _find_asf(amc: Path) -> Path:
    subject = amc.stem.split("_")[0]
    for cand in (amc.with_suffix(".asf"), amc.parent / f"{subject}.asf"):
        if cand.is_file():
            return cand
    found = sorted(amc.parent.glob("*.asf"))
    if len(found) == 1:
        return found[0]
    raise MotionFormatError(
        f"AMC needs its ASF skeleton: found {len(found)} .asf files beside it; give one with --asf", amc)


def describe(clip: MotionClip) -> dict:
    """Facts about a clip as plain data (what ``affectlab info`` prints).

    Keys: ``name``, ``source``, ``format``, ``frames``, ``fps``, ``duration``, ``n_joints``,
    ``n_dofs``, ``joints``, ``family`` (None when not detected), ``regions``
    (region letter -> joint names), ``semantic_joints``, ``synthetic``.

    Parameters
    ----------
    clip : MotionClip
        The clip to describe (frames, frame rate, joints, channels, units).

    Returns
    -------
    dict
        ``duration`` in seconds, ``fps`` in Hz; ``semantic_joints`` maps semantic joint
        names (``"left_knee"``, ...) to the skeleton's names. A skeleton of no known family
        gives ``family`` None, empty regions and no semantic joints.
    """
    try:
        jmap = joint_map(clip.skeleton, family=clip.metadata.get("family"))
        family, regions = jmap.family, jmap.regions()
        semantic = {s: clip.skeleton.names[j] for s, j in jmap.joints.items()}
    except SkeletonError:
        family, regions, semantic = None, {r: [] for r in REGIONS}, {}
    return {"name": clip.name, "source": clip.metadata.get("source"), "format": clip.metadata.get("format"),
            "frames": clip.n_frames, "fps": clip.fps, "duration": clip.duration,
            "n_joints": clip.skeleton.n_joints, "n_dofs": clip.n_dofs, "joints": list(clip.skeleton.names),
            "family": family, "regions": regions, "semantic_joints": semantic,
            "synthetic": bool(clip.metadata.get("synthetic", False))}
