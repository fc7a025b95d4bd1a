"""The exception family of affectlab's motion core.

Every error says where (file, line, field or parameter) and why, so that a user can fix
the input without reading the code. All derive from :class:`AffectlabError`; the format
errors are also :class:`ValueError` so generic handlers still catch them.
"""
from __future__ import annotations

from pathlib import Path

__all__ = [
    "AffectlabError",
    "MotionFormatError",
    "SkeletonError",
    "SegmentationError",
    "ParameterError",
]


class AffectlabError(Exception):
    """Base class of every error affectlab raises on purpose."""


class MotionFormatError(AffectlabError, ValueError):
    """A motion file (BVH, ASF/AMC, C3D, YAML map) cannot be read as written.

    Parameters
    ----------
    reason : str
        What is wrong, with the expected and the found value.
    path : str or Path, optional
        The file; only its name is shown, the full path is kept in ``.path``.
    line : int, optional
        1-based line number in that file.

    Examples
    --------
    >>> str(MotionFormatError("expected 132 channel values, got 131", "walk.bvh", 57))
    'walk.bvh line 57: expected 132 channel values, got 131'
    """

    def __init__(self, reason: str, path: str | Path | None = None, line: int | None = None):
        self.reason = reason
        self.path = None if path is None else Path(path)
        self.line = line
        where = []
        if self.path is not None:
            where.append(self.path.name or str(self.path))
        if line is not None:
            where.append(f"line {line}")
        prefix = " ".join(where)
        super().__init__(f"{prefix}: {reason}" if prefix else reason)


class SkeletonError(AffectlabError, ValueError):
    """A skeleton or a joint map is inconsistent (unknown joint, missing semantic joint)."""


class SegmentationError(AffectlabError, ValueError):
    """Gait cycles cannot be found, or given frame ranges are invalid."""


class ParameterError(AffectlabError, ValueError):
    """A function or command was given a value outside what it accepts."""
