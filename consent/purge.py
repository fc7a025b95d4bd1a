"""Take a withdrawn participant out of the outputs made from the study's data
(``participant withdraw --purge-outputs``).

What can be edited is edited: the participant's rows leave every CSV table with a
``participant_id`` column (exports, a report's ``typed_answers.csv`` and
``display_timing.csv``) and the SPSS file (rewritten with its labels, value labels,
measures and formats). What cannot be edited is deleted: a report's page,
figures and tables computed from every participant (means, tests), and a report folder
they leave empty. An export's codebook holds no participant's rows and stays, its first
row (the file label, whether the participants are simulated) rewritten for the rows
left, as the ``.sav``'s file label is.

Only files the registry names are touched (:mod:`consent.outputs`), only while they are
as registered (size, SHA-256, inode and time), and none reached through a symbolic link:
a registered file or folder that is now a link, lies behind one, or was written again
since (by another study's report made into the same folder) is left alone and named.
Every edit is atomic (a temporary file renamed over the old one), and its new check is
recorded in the registry.
"""
from __future__ import annotations

import csv
import io
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

from motion_core.errors import StorageError
from motion_core.infrastructure.storage import describe_os_error, fsync_folder, replace_file

from .outputs import Output, forget, shown

ID_COLUMN = "participant_id"
#: what a report writes (an old-registry entry names only the folder): its page, marker,
#: tables and figures; a ``.json`` only as the sidecar of a table beside it
REPORT_FILES = ("report.html", "report.json", "*.csv", "*.png", "*.svg")


@dataclass(frozen=True)
class Outcome:
    """What the purge did to one output: ``action`` is ``edited``, ``deleted``, ``kept``
    or ``left`` (could not be cleaned: ``detail`` says why)."""

    path: Path
    action: str
    detail: str


def _ids(pid: str) -> set:
    return {pid, f"sub-{pid}"}


def _moved(path: Path) -> str:
    """Why ``path`` (stored resolved) may not be touched now, or ``""``."""
    if path.is_symlink():
        return "is now a symbolic link (not followed)"
    if os.path.lexists(path) and path.resolve() != path:
        return "now lies behind a symbolic link (not followed)"
    return ""


def _read_rows(path: Path) -> list:
    """The rows of a CSV table (a ``.tsv`` one split at tabs)."""
    text = path.read_text(encoding="utf-8")
    return list(csv.reader(io.StringIO(text, newline=""), delimiter="\t" if path.suffix.lower() == ".tsv" else ","))


def _write_rows(path: Path, rows: list) -> None:
    buf = io.StringIO(newline="")
    csv.writer(buf, delimiter="\t" if path.suffix.lower() == ".tsv" else ",", lineterminator="\n").writerows(rows)
    replace_file(path, buf.getvalue(), mode=path.stat().st_mode & 0o777)


def drop_csv_rows(path: Path, pid: str) -> int | None:
    """Remove ``pid``'s rows from a CSV (or TSV) table with a ``participant_id`` column,
    keeping every other cell exactly as written; returns the rows removed, or None for a
    table without that column.

    Parameters
    ----------
    path : Path
        The table; its delimiter is a tab for ``.tsv``, a comma otherwise. Rewritten
        atomically, with its mode, only when a row is removed.
    pid : str
        The withdrawn participant's bare id; a row holding it bare or with ``sub-`` matches.

    Returns
    -------
    int or None
    """
    rows = _read_rows(path)
    if not rows or ID_COLUMN not in rows[0]:
        return None
    k = rows[0].index(ID_COLUMN)
    kept = [rows[0]] + [r for r in rows[1:] if not (len(r) > k and r[k] in _ids(pid))]
    if len(kept) < len(rows):
        _write_rows(path, kept)
    return len(rows) - len(kept)


def _table_label(path: Path) -> str:
    """The file label of the table ``path`` by its ``simulated`` column now
    (:func:`analysis.export.simulated_label`), or ``""`` without that column."""
    from analysis.export import simulated_label

    rows = _read_rows(path)
    if not rows or "simulated" not in rows[0]:
        return ""
    k = rows[0].index("simulated")
    return simulated_label([r[k] for r in rows[1:] if len(r) > k])


def relabel_codebook(path: Path, label: str) -> bool:
    """Rewrite the file label in a codebook's first row ``(file)``; False (nothing
    written) when it has no such row or it already reads ``label``.

    Parameters
    ----------
    path : Path
        The codebook CSV of an export.
    label : str
        The new file label (:func:`analysis.export.simulated_label`).

    Returns
    -------
    bool
        Whether the codebook was rewritten.
    """
    rows = _read_rows(path)
    if len(rows) < 2 or rows[1][:1] != ["(file)"] or len(rows[1]) < 2 or rows[1][1] == label:
        return False
    rows[1][1] = label
    _write_rows(path, rows)
    return True


def drop_sav_rows(path: Path, pid: str) -> int | None:
    """Remove ``pid``'s rows from an SPSS file, rewritten through a temporary file beside
    it with the same labels, value labels, measures, formats, widths, missing values and
    notes, the file label recomputed from the ``simulated`` column left (when it has
    one); returns the rows removed, or None for a file without a ``participant_id``.

    Parameters
    ----------
    path : Path
        The ``.sav`` file.
    pid : str
        The withdrawn participant's bare id; a row holding it bare or with ``sub-`` matches.

    Returns
    -------
    int or None

    Raises
    ------
    StorageError
        If the file cannot be read as SPSS.
    """
    import pyreadstat

    from analysis.export import simulated_label

    try:
        df, meta = pyreadstat.read_sav(str(path), user_missing=True)
    except pyreadstat.PyreadstatError as exc:
        raise StorageError(f"{path}: cannot read the SPSS file: {exc}") from None
    if ID_COLUMN not in df.columns:
        return None
    keep = ~df[ID_COLUMN].astype(str).isin(_ids(pid))
    if keep.all():
        return 0
    label = simulated_label(df.loc[keep, "simulated"]) if "simulated" in df.columns else meta.file_label or ""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        pyreadstat.write_sav(df[keep].reset_index(drop=True), tmp, file_label=label,
                             column_labels=meta.column_names_to_labels, note=meta.notes or None,
                             variable_value_labels=meta.variable_value_labels,
                             missing_ranges=meta.missing_ranges or None,
                             variable_display_width=meta.variable_display_width,
                             variable_measure={c: m for c, m in meta.variable_measure.items() if m != "unknown"},
                             variable_format=meta.original_variable_types)
        os.chmod(tmp, path.stat().st_mode & 0o777)
        os.replace(tmp, path)
        fsync_folder(path.parent)
    except (OSError, pyreadstat.PyreadstatError) as exc:
        reason = describe_os_error(exc) if isinstance(exc, OSError) else str(exc)
        raise StorageError(f"{path}: cannot rewrite the SPSS file: {reason}") from None
    finally:
        Path(tmp).unlink(missing_ok=True)
    return int((~keep).sum())


def _edit(path: Path, pid: str):
    """Rows removed from an editable table, or None when ``path`` is no such table (or
    not a regular file)."""
    suffix = path.suffix.lower()
    if path.is_symlink() or not path.is_file():
        return None
    if suffix == ".sav":
        return drop_sav_rows(path, pid)
    if suffix in (".csv", ".tsv"):
        try:
            return drop_csv_rows(path, pid)
        except UnicodeDecodeError:
            return None
    return None


def _untouchable(out: Output, f: Path) -> str:
    """Why the registered file ``f`` may not be touched, or ``""``."""
    return _moved(f) or out.changed(f)


def _purge_export(out: Output, pid: str) -> list[Outcome]:
    done, label = [], ""
    for f in out.files_of(pid):
        why = _untouchable(out, f)
        if why:
            done.append(Outcome(f, "left", why))
            continue
        try:
            removed = _edit(f, pid)
        except StorageError as exc:
            done.append(Outcome(f, "left", str(exc)))
            continue
        if removed is None and f.name.endswith(".codebook.csv"):
            if label and relabel_codebook(f, label):
                done.append(Outcome(f, "edited", f"its file label (first row) now reads: {label}"))
            else:
                done.append(Outcome(f, "kept", "the codebook holds no participant's rows"))
        elif removed is None:
            done.append(Outcome(f, "left", f"has no {ID_COLUMN} column any more (changed since it was written): "
                                           f"check it by hand"))
        else:
            done.append(Outcome(f, "edited", f"removed {removed} row(s) of {pid}"))
            if f.suffix.lower() == ".csv":
                label = _table_label(f)            # for the codebook beside a wide CSV
    return done


def _names(paths) -> str:
    """Up to six file names, each on one line (:func:`consent.outputs.shown`)."""
    names = sorted(p.name for p in paths)
    return ", ".join(shown(n) for n in names[:6]) + (", ..." if len(names) > 6 else "")


def _purge_legacy_report(folder: Path) -> list[Outcome]:
    """An old-registry entry names only the folder: delete the regular files of the kinds
    a report writes (:data:`REPORT_FILES`, and a ``.json`` beside a ``.csv`` of its name),
    and the folder if that empties it; anything else in it is the user's and stays."""
    from analysis.htmlreport import REPORT_MARKER, is_report_folder

    if not is_report_folder(folder):
        return [Outcome(folder, "left", f"not an affectlab report folder (no {REPORT_MARKER}): the old registry "
                                        f"does not say which files the report wrote; delete them by hand")]
    ours = {p for pattern in REPORT_FILES for p in folder.glob(pattern)}
    ours |= {p.with_suffix(".json") for p in ours if p.suffix == ".csv"}
    ours = sorted(p for p in ours if p.is_file() and not p.is_symlink())
    for f in ours:
        f.unlink()
    rest = list(folder.iterdir())
    if not rest:
        folder.rmdir()
        return [Outcome(folder, "deleted", f"the report folder and its {len(ours)} file(s): its page, figures "
                                           f"and tables include them")]
    return [Outcome(folder, "deleted", f"{len(ours)} file(s) of the report ({_names(ours)}); the folder stays: "
                                       f"the old registry does not say which files the report wrote, and "
                                       f"{len(rest)} other(s) are not a report's ({_names(rest)}): check them by hand")]


def _purge_report(out: Output, pid: str) -> list[Outcome]:
    """Edit the report's tables of participants' rows, delete the rest it wrote, and the
    folder if nothing else is left in it (its marker aside)."""
    from analysis.htmlreport import REPORT_MARKER

    folder = out.path
    why = _moved(folder)
    if why:
        return [Outcome(folder, "left", why)]
    if out.files is None:   # the old registry named only the folder
        return _purge_legacy_report(folder)
    edited, deleted, left = [], [], []
    files = out.files_of(pid)
    kept_tables = set()
    for f in files:
        why = _untouchable(out, f)
        if why:
            left.append(Outcome(f, "left", why))
            continue
        try:
            removed = _edit(f, pid) if f.name != REPORT_MARKER else None
        except StorageError as exc:
            left.append(Outcome(f, "left", str(exc)))
            continue
        if removed is not None:
            edited.append(Outcome(f, "edited", f"removed {removed} row(s) of {pid}"))
            kept_tables.add(f.with_suffix(".json"))   # its sidecar describes the columns: no one's data
    for f in files:
        if f.name == REPORT_MARKER or f in kept_tables or any(o.path == f for o in edited + left):
            continue
        f.unlink(missing_ok=True)
        deleted.append(f)
    marker = folder / REPORT_MARKER
    if not edited and not left and {p.name for p in folder.iterdir()} <= {REPORT_MARKER}:
        marker.unlink(missing_ok=True)
        folder.rmdir()
        return [Outcome(folder, "deleted", f"the report folder and its {len(deleted)} file(s): its page, figures "
                                           f"and tables are computed from every participant")]
    summary = Outcome(folder, "deleted" if deleted else "kept",
                      f"{len(deleted)} file(s) of the report computed from every participant "
                      f"({_names(deleted)}); "
                      f"the folder stays: " + ("it holds the tables edited below" if edited or left else
                                               "it holds files the report did not write"))
    return [summary] + edited + left


def purge_outputs(data_dir, pid: str, outputs) -> list[Outcome]:
    """Take ``pid`` out of ``outputs`` (from :func:`consent.outputs.outputs_including`),
    then out of the registry's records of those cleaned.

    Parameters
    ----------
    data_dir : str or Path
        The data folder whose registry lists the outputs.
    pid : str
        A withdrawn participant.
    outputs : list of Output
        The registered outputs that hold ``pid``
        (:func:`consent.outputs.outputs_including`), each cleaned in turn.

    Returns
    -------
    list of Outcome
        Per output (and per file edited or left), what was done.

    A file that cannot be read or rewritten is ``left`` (named, with why) and the purge
    goes on; the registry still names it, so a retry finishes the job.
    """
    done, cleaned = [], []
    for out in outputs:
        outcomes = _purge_report(out, pid) if out.kind == "report" else _purge_export(out, pid)
        done += outcomes
        if not any(o.action == "left" for o in outcomes):
            cleaned.append(out.path)
    forget(data_dir, pid, cleaned, rewritten=[o.path for o in done if o.action == "edited" and o.path.is_file()])
    return done
