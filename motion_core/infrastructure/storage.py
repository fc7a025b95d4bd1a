"""Files that must survive crashes, full disks and hostile folders.

* :func:`append_line` appends one line and makes it durable (flush + fsync) before it
  returns; a short write raises.
* :func:`replace_file` rewrites a whole file atomically and durably: the bytes go to a
  new temporary file of a unique name in the same folder (``mkstemp``: created
  exclusively, so a planted symlink at a guessable name cannot redirect it), every byte is
  written (a short write raises), the file and then the folder are fsync'ed, and only
  then does ``os.replace`` put it in place. A reader sees the old or the new file, never
  half of one; a failure leaves the old file as it was and removes the temporary one.
* :class:`StorageError` is the one error for all of this, with the file and the reason
  (disk full, read-only, permission) in one line.
"""
from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

from ..errors import StorageError, describe_os_error  # noqa: F401 (re-exported: readers of storage errors)

__all__ = ["StorageError", "append_line", "complete_lines", "fsync_folder", "read_jsonl", "read_text",
           "removed_on_failure", "replace_file", "write_all"]




def write_all(fd: int, data: bytes, path) -> None:
    """Write every byte of ``data`` to ``fd``; ``os.write`` may write fewer bytes than it
    is given (a nearly full disk does that), so loop and refuse a write that stalls.

    Parameters
    ----------
    fd : int
        An open file descriptor.
    data : bytes
        The bytes to write, all of them.
    path : str or Path
        The file behind ``fd``, for the message.

    Raises
    ------
    StorageError
        If a write makes no progress.
    OSError
        As ``os.write`` raises it (the callers turn it into :class:`StorageError`).
    """
    view = memoryview(data)
    while view:
        written = os.write(fd, view)
        if written <= 0:
            raise StorageError(f"{path}: short write ({len(view)} of {len(data)} bytes not written)")
        view = view[written:]


def fsync_folder(folder) -> None:
    """Make a rename or a new file in ``folder`` durable (POSIX: fsync the directory).

    Parameters
    ----------
    folder : str or Path
        The folder; a platform or file system that cannot open or fsync folders is
        silently accepted.
    """
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return  # some platforms cannot open folders; the rename itself is still atomic
    try:
        os.fsync(fd)
    except OSError:
        pass  # e.g. a file system that does not support fsync on folders
    finally:
        os.close(fd)


def append_line(path, line: str, *, mode: int = 0o600) -> None:
    """Append one line and make it durable (fsync) before returning; a new file gets
    ``mode`` (private by default).

    Parameters
    ----------
    path : str or Path
        The file; it and its folders are created if missing. A symbolic link is not
        followed (``O_NOFOLLOW`` where the platform has it).
    line : str
        The line; trailing newlines are replaced by exactly one.
    mode : int
        Permission bits of a new file, set whatever the umask.

    Raises
    ------
    StorageError
        If the line cannot be written durably; the message names the file and why.
    """
    path = Path(path)
    raw = (line.rstrip("\n") + "\n").encode("utf-8")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        new = not path.exists()
        fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), mode)
        try:
            if new:
                os.fchmod(fd, mode)  # whatever the umask
            write_all(fd, raw, path)
            os.fsync(fd)
        finally:
            os.close(fd)
        if new:
            fsync_folder(path.parent)
    except StorageError:
        raise
    except OSError as exc:
        raise StorageError(f"cannot append to {path}: {describe_os_error(exc)}") from None


def replace_file(path, data: bytes | str, *, mode: int = 0o600) -> None:
    r"""Replace ``path`` with ``data`` atomically and durably (see the module docstring).

    ``mode`` is set explicitly (whatever the umask); the default 0600 suits private files.

    Parameters
    ----------
    path : str or Path
        The file; its folders are created if missing.
    data : bytes or str
        The new content; a string is written as UTF-8.
    mode : int
        Permission bits of the new file.

    Raises
    ------
    StorageError
        If the file cannot be written; the previous version is then unchanged.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "notes.txt"
    >>> replace_file(target, "first\n")
    >>> replace_file(target, "second\n")
    >>> target.read_text(), oct(target.stat().st_mode & 0o777)
    ('second\n', '0o600')
    """
    path = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        try:
            os.fchmod(fd, mode)
            write_all(fd, raw, path)
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, path)
        tmp = None
        fsync_folder(path.parent)
    except StorageError:
        raise
    except OSError as exc:
        raise StorageError(f"cannot write {path}: {describe_os_error(exc)}; the previous version is "
                           f"unchanged") from None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass  # the folder may have turned read-only; the old file is intact either way


def read_text(path) -> str:
    """The whole of a UTF-8 text file a user gave or a command wrote (participants.tsv,
    a session file or sidecar, a registry); one not UTF-8 is a
    :class:`~motion_core.errors.DataFileError` naming it (a decode error never says which
    file, and an ``OSError`` from here names it already).

    Parameters
    ----------
    path : str or Path
        The file to read; it must exist and be UTF-8.

    Returns
    -------
    str

    Raises
    ------
    DataFileError
        The file is not UTF-8 text: its path, the byte and the reason.
    OSError
        It cannot be read (its ``filename`` is the path).
    """
    from ..errors import not_utf8

    try:
        return Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise not_utf8(path, exc) from None


def complete_lines(text: str) -> str:
    r"""``text`` without a torn (unterminated) last line: a crash mid-write leaves at most
    that, and it was never a confirmed record.

    Parameters
    ----------
    text : str
        The contents of a line-oriented file (TSV, CSV, a registry), as read.

    Returns
    -------
    str
        ``text`` up to and including its last newline (all of it if it ends with one).

    Examples
    --------
    >>> complete_lines("a\tb\nc\td\nc\t")
    'a\tb\nc\td\n'
    """
    return text if text.endswith("\n") or not text else text[: text.rfind("\n") + 1]


def read_jsonl(path) -> list[dict]:
    """Records of a JSON-lines file; a torn last line (a crash mid-write) is skipped, any
    other unreadable line is an error naming the file and line.

    Parameters
    ----------
    path : str or Path
        The file; a missing file has no records.

    Returns
    -------
    list of dict
        The records in file order; blank lines are skipped.

    Raises
    ------
    DataFileError
        If a line other than an unterminated last one is not JSON.
    """
    from ..errors import DataFileError

    path = Path(path)
    if not path.exists():
        return []
    out = []
    lines = path.read_text(encoding="utf-8").split("\n")
    for k, line in enumerate(lines):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            if k == len(lines) - 1:  # only the unterminated last line may be torn
                continue
            raise DataFileError("not a JSON record (the file was edited or damaged)", path, k + 1) from None
    return out


@contextmanager
def removed_on_failure(folder):
    """On an exception inside the block, remove what it created under ``folder``, if the
    folder was new or empty when the block began: everything in it then, and the folders
    of ``folder``'s path the block made. A folder that already held files (an earlier
    build or report, or a folder given with ``--overwrite``) is left as the failure left
    it: other programs may be writing there, and nothing not created by this block may be
    removed. Only the top of the folder is looked at before the block.

    Parameters
    ----------
    folder : str or Path
        The output folder the block writes into; it need not exist yet.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> base = pathlib.Path(tempfile.mkdtemp())
    >>> (base / "mine.txt").write_text("kept")
    4
    >>> try:
    ...     with removed_on_failure(base / "out"):
    ...         (base / "out" / "sub").mkdir(parents=True)
    ...         raise ValueError("failed")
    ... except ValueError:
    ...     pass
    >>> sorted(p.name for p in base.iterdir())
    ['mine.txt']
    """
    import shutil

    folder = Path(folder)
    top = next((p for p in reversed((folder, *folder.parents)) if not p.exists()), None)
    fresh = top is not None or (folder.is_dir() and not any(folder.iterdir()))
    try:
        yield folder
    except BaseException:
        if fresh and folder.is_dir() and not folder.is_symlink():
            for path in folder.iterdir():
                if path.is_dir() and not path.is_symlink():
                    shutil.rmtree(path)
                else:
                    path.unlink(missing_ok=True)
            if top is not None and top.is_dir() and not top.is_symlink():
                shutil.rmtree(top)
        raise
