"""The outputs made from a study's data, registered so that a withdrawal can find them.

Every output that holds participants' data (a report folder of any study type, an export
file, an analysis of a ratings CSV) is registered in the data folder it came from, in
``derivatives/affectlab_outputs.jsonl``: one JSON object per line, appended durably
(:func:`motion_core.infrastructure.storage.append_line`) under the registry's lock::

    {"path": "/abs/report", "kind": "report", "what": "questionnaire report",
     "time": "2026-...", "participants": ["P001", "P002"],
     "files": [{"path": "/abs/report/report.html", "size": 5120, "sha256": "...",
                "inode": 1234, "mtime_ns": 1766...}, ...],
     "source": "/abs/data"}

``path`` and the files' paths are stored resolved. ``kind`` is ``report`` (a folder;
``files`` are those the report wrote) or ``export`` (a file; ``files`` the table and, for
a wide CSV, its codebook). Each file's size, SHA-256, inode and time say what was
written (:func:`file_check`): a purge touches only files that still match
(:meth:`Output.changed`), so a file written since by something else (the report of
another data folder made into the same folder) is left. A ratings CSV from elsewhere
(``--csv``) registers its outputs in the data folder whose tombstones it is checked
against: ``--withdrawn-from``, else the CSV's own folder (:func:`home_of`), so
``participant withdraw ID --data THAT_FOLDER`` finds them.
The registry of earlier versions, ``derivatives/affectlab_reports.tsv`` (report folder,
time, ids; no files), is read too.

A file belongs to the registration that wrote it last: a report made again into the same
folder takes over the files it rewrote, while files an earlier report left there stay
listed with the earlier report's participants. A report is registered once it is in
place (:func:`settled`): a failed re-run whose earlier report is put back registers
nothing, and a failed run registers only the files it leaves behind.
"""
from __future__ import annotations

import csv
import hashlib
import io
import json
import os
import stat
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

from motion_core.infrastructure.storage import append_line, complete_lines, read_jsonl, read_text, replace_file
from motion_core.infrastructure.docs import fill_doc

OUTPUTS = "derivatives/affectlab_outputs.jsonl"
LEGACY_REPORTS = "derivatives/affectlab_reports.tsv"
LOCK = "derivatives/.affectlab_outputs.lock"


@dataclass
@fill_doc
class Output:
    """One registered output and, per file, the participants of the registration that
    wrote it last.

    Attributes
    ----------
    path : Path
        The report folder or export file (resolved when registered).
    kind : str
        ``report`` or ``export``.
    what : str
        In words: ``questionnaire report``, ``SPSS export``, ...
    files : dict of Path to set, or None
        File -> participant ids; None for an entry of the old registry (the folder's
        files are not known).
    checks : dict
        File -> its :func:`file_check` when registered (None: not recorded).
    legacy_ids : set
        The ids of an old-registry entry.
    """

    path: Path
    kind: str
    what: str
    files: dict | None = field(default_factory=dict)
    checks: dict = field(default_factory=dict)
    legacy_ids: set = field(default_factory=set)

    def changed(self, f: Path) -> str:
        """Why ``f`` is not the file registered (``""`` when it still is): written again
        since, by something else, or no longer a regular file.

        Parameters
        ----------
        f : Path
            One of the registered files (a key of :attr:`files`), as registered.

        Returns
        -------
        str
            The reason, or ``""``.
        """
        now = file_check(f)
        if now is None:
            return "no longer a regular file"
        if self.checks.get(f) != now:
            return "changed since it was registered (written again since, perhaps by another data folder's output)"
        return ""

    def participants(self) -> set:
        ids = set(self.legacy_ids)
        for file_ids in (self.files or {}).values():
            ids |= file_ids
        return ids

    def files_of(self, pid: str) -> list[Path]:
        """The files that hold ``pid`` (by the registry) and still exist, in the order written.

        Parameters
        ----------
        %(pid)s
        """
        return [f for f, ids in (self.files or {}).items() if pid in ids and os.path.lexists(f)]


def file_check(path) -> dict | None:
    """``{"size", "sha256", "inode", "mtime_ns"}`` of the regular file ``path`` (a link
    is not followed), or None when it is missing or not a regular file (a FIFO is never
    opened). The checksum tells other contents; the inode and time tell a file written
    again with the same contents (a table describing columns, identical in two studies'
    reports), which is not the registered file either. Moving a file keeps both.

    Parameters
    ----------
    path : str or Path
        The file; a link is described as missing, not followed.

    Returns
    -------
    dict or None
        Size (bytes), SHA-256 (hex), inode and modification time (ns).
    """
    try:
        st = os.lstat(path)
        if not stat.S_ISREG(st.st_mode):
            return None
        digest = hashlib.sha256()
        with open(path, "rb", opener=lambda p, flags: os.open(p, flags | os.O_NOFOLLOW)) as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                digest.update(block)
    except OSError:
        return None
    return {"size": st.st_size, "sha256": digest.hexdigest(), "inode": st.st_ino, "mtime_ns": st.st_mtime_ns}


def shown(path) -> str:
    """A path or file name on one line: quoted, with escapes, when it holds a tab, a
    newline or another control character (as JSON writes it).

    Parameters
    ----------
    path : str or Path
        The path shown.

    Returns
    -------
    str
    """
    text = str(path)
    return json.dumps(text, ensure_ascii=False) if any(ord(c) < 32 or ord(c) == 127 for c in text) else text


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


@contextmanager
def _locked(data_dir):
    """The registry's lock: appends and the rewrite after a purge never interleave."""
    from filelock import FileLock

    path = Path(data_dir) / LOCK
    path.parent.mkdir(parents=True, exist_ok=True)
    with FileLock(str(path), mode=0o644):
        yield


def home_of(source, *, csv: bool = False, withdrawn_from=None) -> Path:
    """The data folder whose registry lists the outputs made from ``source``: the data
    folder itself, or for a ratings CSV (``csv``) the folder whose tombstones it is
    checked against (``withdrawn_from``, default the CSV's folder).

    Parameters
    ----------
    source : str or Path
        What an analysis read: a data folder, or a ratings CSV when ``csv``.
    csv : bool, default False
        ``source`` is a ratings CSV, not a data folder.
    withdrawn_from : str or Path, optional
        The data folder whose withdrawals a CSV is checked against (``--withdrawn-from``);
        the CSV's folder by default. Ignored for a data folder.

    Returns
    -------
    Path

    Examples
    --------
    >>> str(home_of("data")), str(home_of("x/ratings.csv", csv=True))
    ('data', 'x')
    """
    if not csv:
        return Path(source)
    return Path(withdrawn_from) if withdrawn_from else Path(source).parent


def register_output(data_dir, path, *, kind: str, what: str, participants, files, source=None) -> None:
    """Append one output to the registry of ``data_dir``.

    Parameters
    ----------
    data_dir : str or Path
        The study's data folder (see :func:`home_of` for a ratings CSV).
    path : str or Path
        The report folder or export file.
    kind : {"report", "export"}
        What the output is: a purge (:mod:`consent.purge`) removes a participant's rows
        from an export's files, and from a report's tables while deleting the rest it wrote.
    what : str
        The output in words, for the withdrawal's listing.
    participants : iterable of str
        The ids the output includes.
    files : iterable of str or Path, or None
        The files written (for an export, the table first); None: the folder as a whole
        (as the old registry recorded reports).
    source : str or Path, optional
        What it was made from (default ``data_dir``).

    Raises
    ------
    StorageError
        If the line cannot be appended.
    """
    checks = None if files is None else {Path(f).resolve(): file_check(f) for f in files}
    _register(data_dir, path, kind=kind, what=what, participants=participants, checks=checks, source=source)


def _register(data_dir, path, *, kind, what, participants, checks, source) -> None:
    """Append the record of :func:`register_output`; ``checks``: resolved file -> its
    :func:`file_check` (files that are not regular files are not recorded)."""
    files = None if checks is None else [{"path": str(f), **c} for f, c in checks.items() if c is not None]
    record = {"path": str(Path(path).resolve()), "kind": kind, "what": what, "time": _now(),
              "participants": sorted({str(p) for p in participants}), "files": files,
              "source": str(Path(source if source is not None else data_dir).resolve())}
    with _locked(data_dir):
        append_line(Path(data_dir) / OUTPUTS, json.dumps(record, ensure_ascii=False), mode=0o644)


def _file_state(folder: Path) -> dict:
    """Regular files under ``folder`` (symlinks neither followed nor counted) -> what
    changes when a file is written: inode, time and size."""
    out = {}
    for root, _dirs, names in os.walk(folder, followlinks=False):
        for name in names:
            p = Path(root) / name
            try:
                st = p.lstat()
            except OSError:
                continue
            if stat.S_ISREG(st.st_mode):
                out[p] = (st.st_ino, st.st_mtime_ns, st.st_size)
    return out


_PENDING: ContextVar[list | None] = ContextVar("affectlab_pending_reports", default=None)


@contextmanager
def settled():
    """Hold the registrations of the reports written inside the block until it ends, then
    register each file only if it is still as the report left it. The report folder's
    guard (:func:`analysis.htmlreport.report_folder`) runs inside this block: when a
    re-run fails it puts the earlier report back, whose files are then not the failed
    run's (their earlier registration stands), and it removes what a failed run wrote in
    a new folder."""
    pending = []
    token = _PENDING.set(pending)
    try:
        yield
    finally:
        _PENDING.reset(token)
        for checks, kwargs in pending:
            kept = {f: c for f, c in checks.items() if c is not None and file_check(f) == c}
            if kept:
                _register(checks=kept, **kwargs)


@contextmanager
def report_registered(data_dir, out, what: str, participants, *, source=None):
    """Register the report written inside the block: the files under ``out`` the block
    created or rewrote, with ``participants``; also when the block fails part-way, the
    files it leaves hold the participants' data too. Inside :func:`settled` the
    registration waits until the report is in place (or put back).

    Parameters
    ----------
    data_dir : str or Path
        The data folder whose registry lists the report (:func:`home_of`).
    out : str or Path
        The report folder.
    what : str
        E.g. ``"additivity report"``.
    participants : iterable of str
        The ids the report includes (those a withdrawal must find in it).
    source : str or Path, optional
        What the report was made from, when not ``data_dir`` (a ratings CSV).
    """
    out = Path(out)
    before = _file_state(out)
    try:
        yield
    finally:
        checks = {p.resolve(): file_check(p) for p, state in _file_state(out).items() if before.get(p) != state}
        kwargs = dict(data_dir=data_dir, path=out, kind="report", what=what, participants=participants,
                      source=source)
        pending = _PENDING.get()
        if pending is not None:
            pending.append((checks, kwargs))
        elif checks:
            _register(checks=checks, **kwargs)


def _legacy_rows(data_dir) -> list[dict]:
    path = Path(data_dir) / LEGACY_REPORTS
    if not path.exists():
        return []
    text = complete_lines(read_text(path))
    return [{"path": r.get("report") or "", "kind": "report", "what": "report", "time": r.get("time", ""),
             "participants": [p for p in (r.get("participants") or "").split(",") if p], "files": None}
            for r in csv.DictReader(io.StringIO(text), delimiter="\t") if r.get("report")]


def _records(data_dir) -> list[dict]:
    """Old-registry rows (older than any JSON record), then the JSON records, in order."""
    return _legacy_rows(data_dir) + read_jsonl(Path(data_dir) / OUTPUTS)


@fill_doc
def read_outputs(data_dir) -> list[Output]:
    """Every registered output of ``data_dir``, each file with the participants of the
    registration that wrote it last (see the module's docstring).

    Parameters
    ----------
    %(data_dir)s

    Returns
    -------
    list of Output
        In the order they were first registered.

    Raises
    ------
    DataFileError
        If a line of the registry is not a JSON record.
    """
    outputs: dict[str, Output] = {}
    for r in _records(data_dir):
        out = outputs.setdefault(r["path"], Output(Path(r["path"]), r.get("kind", "report"), r.get("what", "")))
        out.kind, out.what = r.get("kind", out.kind), r.get("what", out.what)
        ids = set(r.get("participants") or ())
        if r.get("files") is None:           # the old registry: the folder as a whole
            out.files, out.legacy_ids = None, ids
            continue
        if out.files is None:                # a report made again where an old one was: it replaced it
            out.files, out.legacy_ids = {}, set()
        for entry in r["files"]:
            f, check = _entry(entry)
            out.files[f], out.checks[f] = ids, check
    return list(outputs.values())


def _entry(entry) -> tuple:
    """A registered file and its check (None for a bare path, written before checks were
    recorded: such a file is never taken to match)."""
    if isinstance(entry, str):
        return Path(entry), None
    return Path(entry["path"]), {k: entry.get(k) for k in ("size", "sha256", "inode", "mtime_ns")}


@fill_doc
def outputs_including(data_dir, pid: str) -> list[Output]:
    """The registered outputs of ``data_dir`` that include ``pid`` and still exist.

    Parameters
    ----------
    %(data_dir)s
    %(pid)s

    Returns
    -------
    list of Output
    """
    found = []
    for out in read_outputs(data_dir):
        if out.files is None:
            if pid in out.legacy_ids and os.path.lexists(out.path):
                found.append(out)
        elif out.files_of(pid):
            found.append(out)
    return found


@fill_doc
def forget(data_dir, pid: str, cleaned, rewritten=()) -> None:
    """After a purge: take ``pid`` out of the registry's records of the outputs in
    ``cleaned`` (paths; every file of theirs edited or deleted), record the new checks of
    the files the purge ``rewritten`` (so a later purge still finds them as registered),
    and drop the files and records that are gone, so the registry holds the id only where
    it still is. The old registry's rows go into the JSON file and it is removed. Atomic,
    under the lock.

    Parameters
    ----------
    %(data_dir)s
    %(pid)s
    cleaned : iterable of str or Path
        Output paths cleaned of ``pid``.
    rewritten : iterable of str or Path
        Registered files the purge edited.
    """
    cleaned = {str(p) for p in cleaned}
    rechecked = {str(f): file_check(f) for f in rewritten}
    with _locked(data_dir):
        kept = []
        for r in _records(data_dir):
            if r["path"] in cleaned:
                r = {**r, "participants": [p for p in r.get("participants") or () if p != pid]}
                if r.get("files") is None:
                    if not os.path.lexists(r["path"]):
                        continue
                else:
                    r["files"] = [f for f in r["files"] if os.path.lexists(str(_entry(f)[0]))]
                    if not r["files"]:
                        continue
            if r.get("files"):
                r["files"] = [_rechecked(f, rechecked) for f in r["files"]]
            kept.append(r)
        replace_file(Path(data_dir) / OUTPUTS, "".join(json.dumps(r, ensure_ascii=False) + "\n" for r in kept),
                     mode=0o644)
        (Path(data_dir) / LEGACY_REPORTS).unlink(missing_ok=True)


def _rechecked(entry, rechecked: dict):
    f = str(_entry(entry)[0])
    check = rechecked.get(f)
    return {"path": f, **check} if check else entry
