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
:class:`OSError`, so generic handlers still catch them. :func:`path_text` and
:func:`system_error_text` are the one text for a path in a message and for what the
operating system or a decoder raised: the path whole (with how far it exists), never cut
where it may differ from what is on disk.
"""
from __future__ import annotations

import errno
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
    "no_such",
    "not_utf8",
    "path_text",
    "system_error_text",
]


class AffectlabError(Exception):
    """Base class of every error affectlab raises on purpose."""


class _WhereError(AffectlabError):
    """An error about a place in a file: ``reason`` prefixed by the file's name and line."""

    def __init__(self, reason: str, path: str | Path | None = None, line: int | None = None):
        self.reason = reason
        self.path = None if path is None else Path(path)
        self.filename = None if path is None else str(path)   # as OSError names its file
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


# -- error text ---------------------------------------------------------------------------
# The one place that turns a path, an OSError or a decode error into message text, so that
# every command says the same thing the same way.

def path_text(path, base=None) -> str:
    """A path for an error message: whole, never cut (a cut falls exactly where a typo
    is). A path that does not exist also says how far it does, and the nearest name there.

    Parameters
    ----------
    path : str or Path
        As the user gave it.
    base : str or Path, optional
        The folder a relative ``path`` is read from (default: the working folder).

    Examples
    --------
    >>> path_text("/no-such-folder/walk.bvh")
    "'/no-such-folder/walk.bvh' (/ exists but holds no 'no-such-folder')"
    """
    import difflib
    import os

    given = str(path)
    parts = Path(given).parts
    on_disk = (lambda p: p) if base is None else (lambda p: Path(base) / p)
    if not parts or os.path.lexists(on_disk(Path(given))):
        return repr(given)
    for k in range(len(parts) - 1, 0, -1):
        prefix = Path(*parts[:k])
        folder = on_disk(prefix)
        if os.path.isdir(folder):
            try:
                with os.scandir(folder) as entries:
                    names = [e.name for _, e in zip(range(5000), entries)]
            except OSError:
                names = []
            near = difflib.get_close_matches(parts[k], names, n=1)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            return f"{given!r} ({os.path.normpath(folder)} exists but holds no {parts[k]!r}{hint})"
        if os.path.lexists(folder):
            return f"{given!r} ({os.path.normpath(folder)} is a file, not a folder)"
    where = "the working folder" if base is None else str(base)
    return f"{given!r} (nothing of it exists in {where})"


def no_such(what: str, path, base=None) -> str:
    """``"no such file '...' (... exists but holds no ...)"``, for a ``what`` (file, folder)
    the user named; ``base``, the YAML's folder relative paths are read from, is said too.

    Parameters
    ----------
    what : str
        The kind of thing missing: ``"file"`` or ``"folder"``.
    path : str or Path
        The path as the user gave it; the text says how much of it exists.
    base : str or Path, optional
        The folder a relative ``path`` was read from (the YAML's); the working folder
        when omitted.

    Returns
    -------
    str
        One line, without a trailing period.
    """
    text = f"no such {what} {path_text(path, base)}"
    if base is not None and not Path(path).is_absolute():
        text += f" (relative paths are read from the YAML's folder {base})"
    return text


def not_utf8(path, exc: UnicodeDecodeError) -> DataFileError:
    """The :class:`DataFileError` for a file ``path`` that is not UTF-8 text, naming it whole
    (a decode error never says which file): raised where the file is read, since only that
    place knows which file it was.

    Parameters
    ----------
    path : str or Path
        The file that failed to decode.
    exc : UnicodeDecodeError
        The decode error; its byte offset and reason are in the message.

    Returns
    -------
    DataFileError
        The error to raise, its ``path`` and ``filename`` set to ``path``.
    """
    error = DataFileError(f"{path_text(path)}: is not UTF-8 text (byte {exc.start}: {exc.reason}); save it as "
                          f"UTF-8 text, or give the file the command expects")
    error.path, error.filename = Path(path), str(path)
    return error


def system_error_text(exc: BaseException) -> str:
    """One line for an ``OSError`` or ``UnicodeDecodeError`` that reached the command line,
    naming its file when the error carries one (``filename``, ``filename2``) and saying
    plainly that the file is not known otherwise. Never guessed from the traceback: a frame
    holds open files (``sys.stderr`` among them) that are not the one that failed. The
    readers of user files raise :class:`DataFileError` with the path instead
    (:func:`motion_core.infrastructure.storage.read_text`).

    Parameters
    ----------
    exc : BaseException
        An ``OSError`` or ``UnicodeDecodeError``.

    Returns
    -------
    str
        One line for the terminal.
    """
    files = [f for f in (getattr(exc, "filename", None), getattr(exc, "filename2", None)) if f is not None]
    where = " and ".join(path_text(f) for f in files) or "(the file is not known)"
    if isinstance(exc, UnicodeDecodeError):
        return (f"{where}: is not UTF-8 text (byte {exc.start}: {exc.reason}); save it as UTF-8 text, or give "
                f"the file the command expects")
    return f"{where}: {describe_os_error(exc)}"


_REASONS = {errno.ENOSPC: "the disk is full", errno.EROFS: "the file system is read-only",
            errno.EACCES: "permission denied", errno.EPERM: "operation not permitted",
            errno.EDQUOT: "the disk quota is exceeded", errno.ENAMETOOLONG: "the file name is too long"}


def describe_os_error(exc: OSError) -> str:
    """A short reason for an ``OSError`` (``"the disk is full"``, ...).

    Parameters
    ----------
    exc : OSError
        The error an operating-system call raised (its ``errno`` picks the words).

    Returns
    -------
    str
        A phrase for the common ``errno`` values (disk full, read-only, permission, quota,
        name too long), else the error's ``strerror``, else the first line of its message
        (a library's bare ``OSError("...")`` has neither errno nor strerror), else its
        class name.
    """
    first = str(exc).strip().split("\n", 1)[0] if exc.args else ""
    return _REASONS.get(exc.errno, exc.strerror or first or type(exc).__name__)
