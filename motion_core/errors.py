"""The exception family of affectlab.

Every error says where (file, line, key or parameter) and why, so that a user can fix
the input without reading the code. The command line prints any of them as one line and
exits with status 2. The tree::

    AffectlabError
    ├── MotionFormatError    a motion file (BVH, ASF/AMC, C3D) cannot be read as written
    ├── SkeletonError        a skeleton or joint map is inconsistent
    ├── SegmentationError    gait cycles cannot be found
    ├── ParameterError       a function or command got a value outside what it accepts
    ├── ConfigError          a configuration file (YAML) is malformed or invalid
    ├── DataFileError        a data file (session TSV, ratings CSV, JSON lines) is unreadable
    ├── MediaError           a video or image cannot be written or decoded (ffmpeg's reason)
    ├── ConsentError         consent forms, participant records, withdrawal
    └── StorageError         a file that matters could not be written durably

Value-like errors are also :class:`ValueError`, :class:`StorageError` also
:class:`OSError`, so generic handlers still catch them.
"""
from __future__ import annotations

from pathlib import Path

__all__ = [
    "AffectlabError",
    "MotionFormatError",
    "SkeletonError",
    "SegmentationError",
    "ParameterError",
    "ConfigError",
    "DataFileError",
    "MediaError",
    "ConsentError",
    "StorageError",
]


class AffectlabError(Exception):
    """Base class of every error affectlab raises on purpose."""


class _WhereError(AffectlabError):
    """An error about a place in a file: ``reason`` prefixed by the file's name and line."""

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


class MotionFormatError(_WhereError, ValueError):
    """A motion file (BVH, ASF/AMC, C3D) cannot be read as written.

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


class SkeletonError(AffectlabError, ValueError):
    """A skeleton or a joint map is inconsistent (unknown joint, missing semantic joint)."""


class SegmentationError(AffectlabError, ValueError):
    """Gait cycles cannot be found, or given frame ranges are invalid."""


class ParameterError(AffectlabError, ValueError):
    """A function or command was given a value outside what it accepts."""


class ConfigError(_WhereError, ValueError):
    """A configuration file (study, stimulus set, monitor, consent values, autopilot plan)
    is not valid YAML or breaks its schema; the message names the file, line or key path,
    what is allowed and what was given."""


class DataFileError(_WhereError, ValueError):
    """A data file (session TSV, ratings CSV, JSON lines) cannot be read as written."""


class MediaError(AffectlabError, ValueError):
    """A video or image file cannot be written (the encoder failed, say on a full disk) or
    decoded (a truncated or damaged stimulus); the message names the file or stimulus and
    gives ffmpeg's reason."""


class ConsentError(AffectlabError, ValueError):
    """Consent forms, participant records, identities and withdrawal: something is missing
    or not allowed; the message says which file or participant."""


class StorageError(AffectlabError, OSError):
    """A file that matters could not be written durably (disk full, read-only, permission);
    the message names it and why. Whatever was confirmed before stays on disk."""
