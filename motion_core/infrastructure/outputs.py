"""One rule for every output folder a command or library function writes.

An output folder is accepted when it is new, empty, or an earlier output of the same
command (told by the file that command leaves in it: a report's ``report.json``, a
build's or a reproduction's ``manifest.json``, the demo's :data:`MARKER`). An earlier
output is replaced, and the replacing is said in one line on the terminal; a file, or a
folder of anything else, is refused in one line and left as it was.

No symbolic link is followed out of an output folder: before anything is written into a
folder that already holds files, every link under it (looked at, never followed) must
resolve inside it, or the folder is refused. A link that resolves inside is harmless: what
is written through it stays in the folder, and removing the folder removes the link, not
its target.

* :func:`refuse_links_out` - the links check alone (for a command that updates its
  earlier output in place, as ``reproduce`` does);
* :func:`output_state` - the check, returning ``"new"``, ``"empty"``, ``"earlier"`` (or
  ``"foreign"`` when the caller lets a folder of other things through);
* :func:`replacing` - the one line that says an earlier output is replaced;
* :func:`clear_folder` - empty an earlier output, links removed as links;
* :func:`replaced_when_complete` - write a new version beside the old one and swap it in
  only when complete (a rebuild whose failure must leave the old one as it was);
* :func:`replaced_in_place` - the same for an output known by its path: the old contents
  moved aside, removed when the new ones are complete, put back if they fail;
* :func:`recover_stale` - put right what a killed run of those two left beside the output
  (called before the check, on the next run);
* :func:`mark_output` / :func:`is_output_of` - the marker of commands that have no
  manifest of their own (the demo).
"""
from __future__ import annotations

import json
import os
import shutil
import stat
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Callable

from ..errors import ParameterError
from .docs import fill_doc

__all__ = ["MARKER", "clear_folder", "is_output_of", "links_out", "mark_output", "output_state",
           "recover_stale", "refuse_links_out", "replaced_in_place", "replaced_when_complete", "replacing"]

MARKER = "affectlab_output.json"
"""The marker a command without a manifest of its own leaves in its output folder
(``{"written_by": "affectlab", "command": ...}``)."""


def links_out(folder) -> list:
    """``(link, target)`` of every symbolic link under ``folder`` (links are not followed
    into) that resolves outside it; dangling links resolve to where they point.

    Parameters
    ----------
    folder : str or Path
        The folder searched (an existing one).

    Returns
    -------
    list of (Path, Path)
        Each link under ``folder`` and the resolved path it leads to.
    """
    folder = Path(folder)
    root = folder.resolve()
    found = []
    for dirpath, dirnames, filenames in os.walk(folder):      # os.walk does not descend into linked folders
        for name in dirnames + filenames:
            path = Path(dirpath) / name
            if path.is_symlink():
                target = path.resolve()
                if not target.is_relative_to(root):
                    found.append((path, target))
    return found


@fill_doc
def refuse_links_out(folder, *, flag: str = "-o", error=ParameterError) -> None:
    """Refuse ``folder`` in one line if a symbolic link under it resolves outside it
    (:func:`links_out`); nothing is changed.

    Parameters
    ----------
    folder : str or Path
        The output folder about to be written.
    %(flag)s
    %(error_type)s
    """
    outside = links_out(folder)
    if outside:
        link, target = outside[0]
        raise error(f"{flag} {folder}: {link.relative_to(folder)} is a symbolic link to {target}, outside the "
                    f"folder ({len(outside)} such link(s)); a command never writes through a link out of its "
                    f"folder: remove the link or give a new folder (nothing in {folder} was changed)")


@fill_doc
def output_state(out, *, ours: Callable[[Path], bool], what: str, flag: str = "-o", marker: str = "",
                 foreign_ok: bool = False, hint: str = "", error=ParameterError) -> str:
    """Check ``out`` against the rule of the module docstring; nothing is changed.

    Parameters
    ----------
    out : str or Path
        The output folder.
    ours : callable
        Whether a non-empty folder holds an earlier output of this command.
    %(what_output)s
    %(flag)s
    marker : str
        The file that tells an earlier output (named when a folder is refused).
    foreign_ok : bool
        Let a non-empty folder of other things through (``"foreign"``: an explicit
        ``--overwrite`` writing over same-named files); links out are refused all the same.
    hint : str
        What else the user may do, added to the line refusing a folder of other things.
    %(error_type)s

    Returns
    -------
    str
        ``"new"`` (missing), ``"empty"``, ``"earlier"`` or ``"foreign"``.
    """
    out = Path(out)
    if out.exists() and not out.is_dir() or out.is_symlink() and not out.exists():
        raise error(f"{flag} {out}: is a file, not a folder; give a new (or empty) folder")
    if not out.exists():
        return "new"
    if not any(out.iterdir()):
        return "empty"
    refuse_links_out(out, flag=flag, error=error)
    if ours(out):
        return "earlier"
    if foreign_ok:
        return "foreign"
    raise error(f"{flag} {out}: the folder is not empty and holds no earlier {what}"
                f"{f' ({marker})' if marker else ''}; give a new or empty folder{hint} (nothing in {out} was changed)")


@fill_doc
def replacing(what: str, out) -> None:
    """Say on the terminal (stderr, one line) that the earlier ``what`` in ``out`` is replaced.

    Parameters
    ----------
    %(what_output)s
    out : str or Path
        The output folder, as the user named it.
    """
    print(f"replacing the earlier {what} in {out}", file=sys.stderr)


def clear_folder(folder) -> None:
    """Remove everything in ``folder`` (kept itself): files, folders, and links as links
    (their targets are never touched).

    Parameters
    ----------
    folder : str or Path
        An existing folder; it is left empty.
    """
    for path in Path(folder).iterdir():
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        else:
            path.unlink()


def _siblings(out: Path, kind: str) -> list:
    """The temporary siblings of ``out`` of ``kind`` (``"new"``, ``"old"``, ``"del"``) that
    :func:`replaced_when_complete` and :func:`replaced_in_place` make: real folders, never
    links, newest first."""
    found = [p for p in out.parent.glob(f".{out.name}.{kind}-*") if p.is_dir() and not p.is_symlink()]
    return sorted(found, key=lambda p: p.stat().st_mtime, reverse=True)


def _move_entries(source: Path, dest: Path, names, moved: list | None = None) -> list:
    """Move the entries ``names`` of ``source`` into ``dest`` (renames: a link moves as a
    link, a folder with everything in it), each name appended to ``moved`` once it has
    moved (so that an interruption knows which to move back); returns ``moved``."""
    moved = [] if moved is None else moved
    for name in names:
        os.replace(source / name, dest / name)
        moved.append(name)
    return moved


def _carried(old: Path, new: Path, carry) -> list:
    """The entries of ``old`` that ``carry`` keeps and ``new`` does not hold."""
    if carry is None:
        return []
    return sorted(p.name for p in old.iterdir() if carry(p.name) and not os.path.lexists(new / p.name))


def _named(names) -> str:
    return ", ".join(names[:6]) + (f" and {len(names) - 6} more" if len(names) > 6 else "")


@fill_doc
def recover_stale(out, *, in_place: bool, carry: Callable[[str], bool] | None = None) -> None:
    """Put right what a killed earlier run of :func:`replaced_when_complete` (``in_place``
    false) or :func:`replaced_in_place` (true) left beside ``out``, saying so in one line
    each: an earlier version under ``.NAME.old-*`` is restored when the run that moved it
    aside never completed (for a swap: ``out`` is missing; in place: the ``.old`` name
    itself says so, since a completed run renames it to ``.NAME.del-*`` before removing it);
    ``.NAME.new-*`` (an unfinished new version) and ``.NAME.del-*`` are removed, after the
    entries ``carry`` keeps (the user's, moved into the new version before a swap) are
    moved back into ``out``. Call it before checking ``out``.

    Parameters
    ----------
    out : str or Path
        The output folder (it may be missing: an interrupted swap leaves it so).
    in_place : bool
        Whether the earlier run was :func:`replaced_in_place` (true) or
        :func:`replaced_when_complete` (false).
    %(carry)s
    """
    out = Path(out)
    real = out.resolve()
    olds = _siblings(real, "old")
    aside = olds.pop(0) if olds and (in_place or not os.path.lexists(real)) else None
    if aside is not None and in_place:
        real.mkdir(exist_ok=True)
        clear_folder(real)                     # what the killed run had written of its new version
        _move_entries(aside, real, [p.name for p in aside.iterdir()])
        aside.rmdir()
    elif aside is not None:
        os.replace(aside, real)                # the swap never completed: the earlier version is whole
    if aside is not None:
        print(f"restored the earlier output in {out} from {aside.name}, left by an interrupted run", file=sys.stderr)
    for stale in _siblings(real, "new") + _siblings(real, "del") + olds:
        if os.path.isdir(real):
            _move_entries(stale, real, _carried(stale, real, carry))
        shutil.rmtree(stale)
        print(f"removed {stale.name} beside {out}, left by an interrupted run", file=sys.stderr)


@contextmanager
@fill_doc
def replaced_when_complete(out, *, what: str = "", carry: Callable[[str], bool] | None = None):
    """Yield a new, empty temporary folder beside ``out`` (an existing folder); when the
    block ends without an exception it takes ``out``'s place and the old folder is removed
    (with ``what``, :func:`replacing` says so just before). The entries of the old folder
    that ``carry(name)`` keeps (what the command did not write: the user's notes, data,
    reports) and the new version does not hold are moved into it before the swap, saying so
    in one line; nothing else of the old folder is kept.
    On an exception (or an interruption) the temporary folder is removed and ``out`` is as
    it was. The swap is two renames in one folder: a crash between them, or while the kept
    entries move, leaves siblings that :func:`recover_stale` puts right on the next run.

    Parameters
    ----------
    out : str or Path
        The existing output folder replaced; a link to a folder stays a link (to the new
        version).
    what : str, default ""
        What the command writes (``"build"``); when given, :func:`replacing` says that the
        earlier one is replaced.
    %(carry)s

    Yields
    ------
    Path
        The new, empty folder the block writes into.
    """
    from .storage import fsync_folder

    given = out
    out = Path(out).resolve()          # a link given as the folder stays a link, to the new version
    parent = out.parent
    work = Path(tempfile.mkdtemp(prefix=f".{out.name}.new-", dir=parent))
    os.chmod(work, stat.S_IMODE(out.stat().st_mode))       # mkdtemp's 0700 is not the build's mode
    moved = []
    try:
        yield work
        _move_entries(out, work, _carried(out, work, carry), moved)
    except BaseException:
        _move_entries(work, out, moved)
        shutil.rmtree(work, ignore_errors=True)
        raise
    if what:
        replacing(what, given)
    if moved:
        print(f"kept in {given} what the {what or 'command'} did not write: {_named(moved)}", file=sys.stderr)
    old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=parent))
    os.replace(out, old)                                   # onto the empty placeholder
    os.replace(work, out)
    fsync_folder(parent)
    shutil.rmtree(old)


@contextmanager
@fill_doc
def replaced_in_place(out, *, what: str):
    """Replace the earlier output ``out`` where it is, for outputs known by their path (a
    report that a later withdrawal names, the demo's summary): its contents are moved
    aside into a temporary folder beside it (``.NAME.old-*``) and the block writes into the
    emptied folder. When the block ends without an exception the old contents are removed
    (and :func:`replacing` says so); on an exception (or an interruption) what the block
    wrote is removed and the old contents are put back, so a failed rerun leaves the
    earlier output as it was. A run killed outright leaves the ``.old`` folder, which
    :func:`recover_stale` restores on the next run; a completed one renames it
    ``.NAME.del-*`` before removing it, so that a kill then leaves nothing to restore.

    Parameters
    ----------
    out : str or Path
        The existing output folder, replaced where it is.
    %(what_output)s

    Yields
    ------
    str or Path
        ``out`` itself, emptied, for the block to write into.
    """
    out = Path(out)
    real = out.resolve()
    aside = Path(tempfile.mkdtemp(prefix=f".{real.name}.old-", dir=real.parent))
    for path in real.iterdir():
        os.replace(path, aside / path.name)
    try:
        yield out
    except BaseException:
        clear_folder(real)
        for path in aside.iterdir():
            os.replace(path, real / path.name)
        aside.rmdir()
        raise
    replacing(what, out)
    done = aside.with_name(aside.name.replace(".old-", ".del-", 1))
    os.replace(aside, done)
    shutil.rmtree(done)


@fill_doc
def mark_output(folder, command: str) -> None:
    """Leave :data:`MARKER` in ``folder`` (created if missing): it holds ``command``'s output.

    Parameters
    ----------
    folder : str or Path
        The output folder; created (with its parents) if missing.
    %(marker_command)s
    """
    from .storage import replace_file

    Path(folder).mkdir(parents=True, exist_ok=True)
    replace_file(Path(folder) / MARKER, json.dumps({"written_by": "affectlab", "command": command}) + "\n",
                 mode=0o644)


@fill_doc
def is_output_of(folder, command: str) -> bool:
    """Whether ``folder`` holds :data:`MARKER` of ``command``.

    Parameters
    ----------
    folder : str or Path
        The folder looked into; a missing folder or an unreadable marker is not an output.
    %(marker_command)s

    Returns
    -------
    bool
    """
    try:
        marker = json.loads((Path(folder) / MARKER).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(marker, dict) and marker.get("written_by") == "affectlab" and marker.get("command") == command
