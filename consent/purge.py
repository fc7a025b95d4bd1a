"""Take a withdrawn participant out of the outputs made from the study's data
(``participant withdraw --purge-outputs``).

What can be edited is edited: the participant's rows leave every CSV table with a
``participant_id`` column (exports, a report's ``typed_answers.csv`` and
``display_timing.csv``) and the SPSS file (rewritten with its labels, value labels,
measures, formats and file label). What cannot be edited is deleted: a report's page,
figures and tables computed from every participant (means, tests), and a report folder
they leave empty. An export's codebook holds no participant's rows and stays.

Only files the registry names are touched (:mod:`consent.outputs`), and none reached
through a symbolic link: a registered file or folder that is now a link, or lies behind
one, is left alone and named. Every edit is atomic (a temporary file renamed over the
old one).
"""
from __future__ import annotations

import csv
import io
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from motion_core.errors import StorageError
from motion_core.storage import describe_os_error, fsync_folder, replace_file

from .outputs import Output, forget

ID_COLUMN = "participant_id"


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


def drop_csv_rows(path: Path, pid: str) -> int | None:
    """Remove ``pid``'s rows from a CSV table with a ``participant_id`` column, keeping
    every other cell exactly as written; returns the rows removed, or None for a table
    without that column."""
    text = path.read_text(encoding="utf-8")
    rows = list(csv.reader(io.StringIO(text, newline="")))
    if not rows or ID_COLUMN not in rows[0]:
        return None
    k = rows[0].index(ID_COLUMN)
    kept = [rows[0]] + [r for r in rows[1:] if not (len(r) > k and r[k] in _ids(pid))]
    if len(kept) < len(rows):
        buf = io.StringIO(newline="")
        csv.writer(buf, lineterminator="\n").writerows(kept)
        replace_file(path, buf.getvalue(), mode=path.stat().st_mode & 0o777)
    return len(rows) - len(kept)


def drop_sav_rows(path: Path, pid: str) -> int:
    """Remove ``pid``'s rows from an SPSS file, rewritten through a temporary file beside
    it with the same labels, value labels, measures, formats, widths, missing values and
    file label; returns the rows removed."""
    import pyreadstat

    try:
        df, meta = pyreadstat.read_sav(str(path), user_missing=True)
    except pyreadstat.PyreadstatError as exc:
        raise StorageError(f"{path}: cannot read the SPSS file: {exc}") from None
    if ID_COLUMN not in df.columns:
        return None
    keep = ~df[ID_COLUMN].astype(str).isin(_ids(pid))
    if keep.all():
        return 0
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        pyreadstat.write_sav(df[keep].reset_index(drop=True), tmp, file_label=meta.file_label or "",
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
    """Rows removed from an editable table, or None when ``path`` is no such table."""
    suffix = path.suffix.lower()
    if suffix == ".sav":
        return drop_sav_rows(path, pid)
    if suffix in (".csv", ".tsv") and path.is_file():
        try:
            return drop_csv_rows(path, pid)
        except UnicodeDecodeError:
            return None
    return None


def _purge_export(out: Output, pid: str) -> list[Outcome]:
    done = []
    for f in out.files_of(pid):
        why = _moved(f)
        if why:
            done.append(Outcome(f, "left", why))
            continue
        removed = _edit(f, pid)
        if removed is None and f.name.endswith(".codebook.csv"):
            done.append(Outcome(f, "kept", "the codebook holds no participant's rows"))
        elif removed is None:
            done.append(Outcome(f, "left", f"has no {ID_COLUMN} column any more (changed since it was written): "
                                           f"check it by hand"))
        else:
            done.append(Outcome(f, "edited", f"removed {removed} row(s) of {pid}"))
    return done


def _purge_report(out: Output, pid: str) -> list[Outcome]:
    """Edit the report's tables of participants' rows, delete the rest it wrote, and the
    folder if nothing else is left in it (its marker aside)."""
    from analysis.htmlreport import REPORT_MARKER, is_report_folder

    folder = out.path
    why = _moved(folder)
    if why:
        return [Outcome(folder, "left", why)]
    if out.files is None:   # the old registry named only the folder
        if not is_report_folder(folder):
            return [Outcome(folder, "left", f"not an affectlab report folder (no {REPORT_MARKER}): the old registry "
                                            f"does not say which files the report wrote; delete them by hand")]
        shutil.rmtree(folder)
        return [Outcome(folder, "deleted", "the report folder (its page, figures and tables include them)")]
    edited, deleted, left = [], [], []
    files = out.files_of(pid)
    kept_tables = set()
    for f in files:
        why = _moved(f)
        if why:
            left.append(Outcome(f, "left", why))
            continue
        removed = _edit(f, pid) if f.name != REPORT_MARKER else None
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
                      f"({', '.join(sorted(p.name for p in deleted)[:6])}{', ...' if len(deleted) > 6 else ''}); "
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

    Returns
    -------
    list of Outcome
        Per output (and per file edited or left), what was done.

    Raises
    ------
    StorageError
        If a file cannot be rewritten (the files done before it stay done; the registry
        still names the rest, so a retry finishes the job).
    """
    done, cleaned = [], []
    for out in outputs:
        outcomes = _purge_report(out, pid) if out.kind == "report" else _purge_export(out, pid)
        done += outcomes
        if not any(o.action == "left" for o in outcomes):
            cleaned.append(out.path)
    forget(data_dir, pid, cleaned)
    return done
