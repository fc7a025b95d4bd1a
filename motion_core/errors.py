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
    "DataFileError",
]


class AffectlabError(Exception):
    """Base class of every error affectlab raises on purpose."""


class _FileError(AffectlabError, ValueError):
    """An error in a file: the message starts with the file's name and the line."""

    def __init__(self, reason: str, path: str | Path | None = None, line: int | None = None):
        self.reason = reason
        self.path = None if path is None else Path(path)
        self.line = line
        super().__init__(_located(reason, self.path, line))


class MotionFormatError(_FileError):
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


def _located(reason: str, path: Path | None, line: int | None) -> str:
    """``"<file name> line <n>: <reason>"``, leaving out what is not known."""
    where = []
    if path is not None:
        where.append(path.name or str(path))
    if line is not None:
        where.append(f"line {line}")
    prefix = " ".join(where)
    return f"{prefix}: {reason}" if prefix else reason


class SkeletonError(AffectlabError, ValueError):
    """A skeleton or a joint map is inconsistent (unknown joint, missing semantic joint)."""


class SegmentationError(AffectlabError, ValueError):
    """Gait cycles cannot be found, or given frame ranges are invalid."""


class ParameterError(AffectlabError, ValueError):
    """A function or command was given a value outside what it accepts."""


class DataFileError(_FileError):
    """A data file (a ratings CSV, a session or participants TSV) cannot be read as written.

    Takes the same arguments as :class:`MotionFormatError`; the message names the file
    and the line.

    Examples
    --------
    >>> str(DataFileError("rating must be a number; got 'lots'", "ratings.csv", 3))
    "ratings.csv line 3: rating must be a number; got 'lots'"
    """
