"""C3D marker trajectories through ezc3d, as a positions-only clip.

Each marker becomes a parentless joint with three position channels, so the usual
:meth:`MotionClip.positions` returns the trajectories unchanged and the rest of the
platform (regions, point-light display, resampling) treats markers like joints.
Missing samples (C3D residual < 0, or NaN) are filled by linear interpolation over time
and counted in ``metadata["gaps"]``; a marker that is never seen is an error.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .clip import MotionClip
from .errors import MotionFormatError, no_such
from .skeleton import POSITION_CHANNELS, Skeleton

__all__ = ["read_c3d"]


def read_c3d(path: str | os.PathLike, *, name: str | None = None) -> MotionClip:
    """Read the 3-D points of a C3D file.

    Parameters
    ----------
    path : str or path-like
        The C3D file.
    name : str, optional
        The clip's name; the file stem by default.

    Returns
    -------
    MotionClip
        One joint per marker label; values are ``(n_frames, 3 * n_markers)`` in the
        file's units (``metadata["units"]``, usually mm); ``metadata["up_axis"]`` is "z".
        Samples that were missing are interpolated; ``metadata["gaps"]`` counts them per
        marker. Empty or repeated labels get their index appended (``"marker_3"``).

    Raises
    ------
    MotionFormatError
        If the file does not exist, ezc3d cannot read it, it holds no points, or a marker
        has no valid sample.
    """
    import ezc3d  # imported here: a C extension only needed for this format

    path = Path(path)
    if not path.is_file():
        raise MotionFormatError(no_such("file", path), path)
    try:
        c3d = ezc3d.c3d(str(path))
    except Exception as exc:  # ezc3d raises plain RuntimeError/IOError with its own text
        raise MotionFormatError(f"not a readable C3D file ({exc})", path) from None
    points = np.asarray(c3d["data"]["points"], dtype=np.float64)  # (4, n_markers, n_frames)
    params = c3d["parameters"]["POINT"]
    labels = [str(s).strip() for s in params["LABELS"]["value"]]
    rate = float(params["RATE"]["value"][0])
    unit_values = params["UNITS"]["value"] if "UNITS" in params else []
    units = str(unit_values[0]).strip() if len(unit_values) else "mm"  # C3D's default unit
    if points.shape[1] == 0 or points.shape[2] == 0:
        raise MotionFormatError(f"no point data ({points.shape[1]} markers, {points.shape[2]} frames)", path)
    xyz = np.transpose(points[:3], (2, 1, 0)).copy()  # (n_frames, n_markers, 3)
    residuals = c3d["data"]["meta_points"]["residuals"] if "meta_points" in c3d["data"] else None
    missing = ~np.all(np.isfinite(xyz), axis=2)
    if residuals is not None:
        missing |= np.asarray(residuals)[0].T < 0
    gaps = {}
    frames = np.arange(xyz.shape[0])
    for m in range(xyz.shape[1]):
        bad = missing[:, m]
        if bad.all():
            raise MotionFormatError(f"marker {labels[m]!r} has no valid sample", path)
        if bad.any():
            gaps[labels[m]] = int(bad.sum())
            for axis in range(3):
                xyz[bad, m, axis] = np.interp(frames[bad], frames[~bad], xyz[~bad, m, axis])
    seen = {}
    for k, label in enumerate(labels):  # C3D allows repeated or empty labels
        if not label or label in seen:
            labels[k] = f"{label or 'marker'}_{k}"
        seen[labels[k]] = k
    n = len(labels)
    skeleton = Skeleton(names=tuple(labels), parents=(-1,) * n, offsets=np.zeros((n, 3)),
                        channels=(POSITION_CHANNELS,) * n)
    return MotionClip(skeleton=skeleton, values=xyz.reshape(xyz.shape[0], -1), fps=rate,
                      name=name or path.stem,
                      metadata={"source": str(path), "format": "c3d", "units": units,
                                "up_axis": "z", "gaps": gaps, "positions_only": True})
