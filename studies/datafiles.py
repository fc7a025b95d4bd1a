"""Session data files in the BIDS layout for behavioural data, append-only.

``sub-<id>/ses-<n>/beh/sub-<id>_ses-<n>_task-<study>_beh.tsv`` holds one row per trial
and per questionnaire answer, written and fsync'ed as soon as the answer is confirmed;
the ``_beh.json`` sidecar describes every column and carries the session header (study,
version, seed, software, screen, frame rate). Files are created exclusively: an existing file is never
overwritten, and a new session of the same participant gets the next number. A crash can
at worst leave a torn last line, which readers skip and a resumed session removes (it
was never a confirmed answer).

No cell is ever empty: a value that is not given, including an optional comment left
empty, is written as BIDS's ``n/a`` (the readers treat only ``n/a`` as missing). An empty
typed answer is still told apart from an item not asked: its row is there.
"""
from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path

from motion_core.errors import DataFileError, StorageError
from motion_core.infrastructure.storage import describe_os_error, fsync_folder, write_all
from motion_core.infrastructure.docs import fill_doc

COLUMNS = {
    "participant_id": "pseudonymous participant id",
    "session": "session number",
    "attempt": "1 for the first run of the session, 2 after the first resume, ...",
    "block": "block name",
    "trial_index": "trial number within the session, from 0, in presentation order",
    "practice": "true for a practice trial (never analysed), false otherwise",
    "stimulus_id": "stimulus id from the study definition",
    "class": "the stimulus's class (affect or style)",
    "condition": "the stimulus's condition (e.g. the limbs substituted: HT, or neutral, full)",
    "regions": "the body regions whose motion is affective (H head/neck, T torso, A arms, L legs)",
    "question_type": "choice (forced choice) or rating (Likert) for a stimulus; item_ and the item's type for a "
                     "questionnaire answer (item_choice, item_rating, item_agreement, item_yes_no, item_number, "
                     "item_text, item_free_text)",
    "item_id": "the questionnaire item answered (n/a for a stimulus trial)",
    "item_group": "the item's group in the questionnaire, e.g. the component of a paradigm element (n/a: none)",
    "group": "the participant's group, once a background item has set it (e.g. experienced, naive; n/a: not set)",
    "counterbalance_list": "the counterbalancing list the participant had, from 1 (which condition each item was "
                           "shown in; the block order is in the sidecar's SessionInfo.counterbalance); 1 when only "
                           "the block order is counterbalanced; n/a when the study does not counterbalance",
    "response": "the confirmed answer: a choice label, a rating or a number (n/a for typed text)",
    "text_answer": "typed text of a text or free-text item, any letters; n/a for an item left empty (an optional "
                   "comment: the row says it was shown and confirmed) and for every other row; reports leave it "
                   "out unless asked",
    "response_source": "keyboard or mouse (the rating slider)",
    "response_key": "the key of the confirmed answer",
    "rt_s": "seconds from the stimulus's onset flip to the key that confirmed the answer (the keyboard's own time "
            "of the key: SessionInfo.clock.keyboard_backend)",
    "first_rt_s": "seconds from the stimulus's onset flip to the first answer (the key's or the mouse press's time)",
    "changes": "how many times the answer was changed before it was confirmed",
    "loops_seen": "complete loops of the stimulus shown before confirmation",
    "onset_utc": "stimulus onset, ISO 8601 UTC",
    "onset_s": "stimulus onset on the session clock (SessionInfo.clock): the time of the first flip that shows the "
               "stimulus, seconds",
    "confirmed_utc": "time the answer was confirmed, ISO 8601 UTC (n/a: none, a timed-out trial)",
    "frame_interval_mean_ms": "mean interval between screen flips during the trial, milliseconds",
    "frame_interval_sd_ms": "standard deviation of those intervals, milliseconds",
    "repeated_frames": "stimulus frames shown on more refreshes than planned, because a flip was late",
    "dropped_frames": "stimulus frames never shown, because a flip was late (a questionnaire item's screen: flip "
                      "intervals longer than 1.5 refresh periods)",
    # the trial design (studies.session.design): planned durations, then what the flips show happened
    "fixation_s": "planned fixation before the stimulus, seconds (0: none)",
    "fixation_shown_s": "the fixation as shown: from its first flip to the stimulus's first flip (n/a: none)",
    "iti_s": "planned blank interval before the trial, seconds (a range's draw for this trial; 0: none)",
    "iti_shown_s": "the interval as shown: from its blank flip to the fixation's (or stimulus's) first flip",
    "min_view_s": "minimum viewing time, seconds from onset before answers were taken (0: none)",
    "answers_from_s": "seconds from stimulus onset to the first frame on which answers were taken",
    "early_keys": "keys pressed before answers were taken (ignored)",
    "deadline_s": "seconds from stimulus onset to confirm an answer (n/a: no deadline)",
    "max_presentation_s": "seconds after which the stimulus disappeared (n/a: shown until the answer)",
    "stimulus_shown_s": "the stimulus as shown: from its first flip to the flip that removed it, or to the answer",
    "timed_out": "true when no answer was confirmed by the deadline (response n/a), false otherwise",
    "repeat_of": "the trial_index of the timed-out trial this trial repeats at the end of its block (n/a: none)",
    "seed": "the study seed",
    "software_version": "affectlab version",
}


@fill_doc
def session_paths(data_dir, pid: str, session: int, task: str):
    """The session's TSV file and JSON sidecar (BIDS ``beh`` names).

    Parameters
    ----------
    %(data_dir)s
    %(pid)s
    session : int
        The session number.
    task : str
        The BIDS task label (the study's name).

    Returns
    -------
    (Path, Path)
        ``sub-<pid>_ses-<n>_task-<task>_beh.tsv`` and ``.json``.
    """
    folder = Path(data_dir) / f"sub-{pid}" / f"ses-{session}" / "beh"
    stem = f"sub-{pid}_ses-{session}_task-{task}_beh"
    return folder / f"{stem}.tsv", folder / f"{stem}.json"


@fill_doc
def sessions_of(data_dir, pid: str) -> list[int]:
    """The numbers of the sessions a participant has folders of, in order.

    Parameters
    ----------
    %(data_dir)s
    %(pid)s
    """
    base = Path(data_dir) / f"sub-{pid}"
    out = []
    for p in base.glob("ses-*"):
        try:
            out.append(int(p.name[4:]))
        except ValueError:
            continue
    return sorted(out)


HEADER = "\t".join(COLUMNS)
MISSING = "n/a"   # BIDS's missing value: every cell without a value holds it
NO_HEADER = ("the session file does not start with its header (it was cut or edited), so it is not read or "
             "resumed; restore it from a backup, or start a new session")


def header_torn(tsv) -> bool:
    """True when a session file holds nothing but (part of) its header line: a crash while
    it was created. Such a file is written again on resume.

    Parameters
    ----------
    tsv : str or Path
        A session's TSV file.
    """
    raw = Path(tsv).read_bytes()
    return b"\n" not in raw and HEADER.encode("utf-8").startswith(raw)


def read_rows(tsv) -> list[dict]:
    """Rows of a session file; a torn (unterminated) last line is skipped. A file whose
    first line is not the header is refused: a data row must never be read as one.

    Parameters
    ----------
    tsv : str or Path
        A session's TSV file.

    Raises
    ------
    DataFileError
        If the first line is not the session files' header.
    """
    from motion_core.infrastructure.storage import complete_lines, read_text

    text = complete_lines(read_text(tsv))
    fields = text.split("\n", 1)[0].split("\t")
    if fields[0] != "participant_id" or not set(fields) <= set(COLUMNS):
        raise DataFileError(NO_HEADER, tsv, 1)
    return list(csv.DictReader(io.StringIO(text), delimiter="\t"))


def _clean(value) -> str:
    return str(value).replace("\t", " ").replace("\n", " ").replace("\r", " ")


class SessionWriter:
    """Append-only writer of one session's rows.

    ``create`` makes new files (and fails if they exist); ``reopen`` continues a session
    after a crash: a torn last row is removed, an empty or torn header is written again,
    a file without its header is refused. A write that fails (disk full, read-only) raises
    :class:`~motion_core.errors.StorageError`; every row confirmed before it is on disk.
    """

    def __init__(self, tsv: Path, fd: int):
        self.tsv, self._fd = tsv, fd
        self.rows = 0   # rows written by this writer

    @classmethod
    def create(cls, tsv: Path, sidecar: Path, header: dict) -> "SessionWriter":
        """New session files: the sidecar (column descriptions and ``header``) written, the TSV created exclusively (never over an existing one).

        Parameters
        ----------
        tsv : Path
            The session's TSV file (its folder is created).
        sidecar : Path
            The session's JSON sidecar.
        header : dict
            The session's ``SessionInfo`` (study, participant, display, ...).

        Raises
        ------
        StorageError
            If either file exists or cannot be written.
        """
        def describe(name, text):
            units = {"_s": "s", "_ms": "ms"}.get(name[name.rfind("_"):]) if "_" in name else None
            return {"Description": text, **({"Units": units} if units else {})}

        sidecar_doc = {**{k: describe(k, v) for k, v in COLUMNS.items()}, "SessionInfo": header}
        try:
            tsv.parent.mkdir(parents=True, exist_ok=True)
            _write_new(sidecar, json.dumps(sidecar_doc, indent=2) + "\n")
            fd = os.open(tsv, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_APPEND, 0o644)  # never overwrite
        except FileExistsError as exc:
            raise StorageError(f"{exc.filename} exists already; a session file is never overwritten") from None
        except OSError as exc:
            raise StorageError(f"cannot create the session file {tsv}: {describe_os_error(exc)}") from None
        writer = cls(tsv, fd)
        writer._write(HEADER)
        fsync_folder(tsv.parent)
        return writer

    @classmethod
    def reopen(cls, tsv: Path) -> "SessionWriter":
        """Continue a session's TSV after a crash: a torn last row is cut off, an empty or torn header written again.

        Parameters
        ----------
        tsv : Path
            The session's TSV file.

        Raises
        ------
        DataFileError
            If the file does not start with the header.
        """
        raw = tsv.read_bytes()
        header = HEADER.encode("utf-8")
        if raw.startswith(header + b"\n"):
            keep = raw.rfind(b"\n") + 1        # a torn row was never confirmed: it goes
        elif header.startswith(raw.split(b"\n", 1)[0]) and b"\n" not in raw:
            keep = 0                             # an empty or torn header: written again below
        else:
            raise DataFileError(NO_HEADER, tsv, 1)
        try:
            with open(tsv, "r+b") as fh:
                fh.truncate(keep)
                fh.flush()
                os.fsync(fh.fileno())
            writer = cls(tsv, os.open(tsv, os.O_WRONLY | os.O_APPEND))
        except OSError as exc:
            raise StorageError(f"cannot reopen the session file {tsv}: {describe_os_error(exc)}") from None
        if keep == 0:
            writer._write(HEADER)
        return writer

    def _write(self, line: str) -> None:
        try:
            write_all(self._fd, (line + "\n").encode("utf-8"), self.tsv)
            os.fsync(self._fd)
        except OSError as exc:
            raise StorageError(f"cannot save to {self.tsv}: {describe_os_error(exc)}; every answer confirmed "
                               f"before this one is saved, and the session can be resumed with --resume") from None

    def write_row(self, row: dict) -> None:
        """Append one trial and make it durable before returning.

        Parameters
        ----------
        row : dict
            Column -> value, columns of :data:`COLUMNS` (a missing one is written ``n/a``).

        Raises
        ------
        KeyError
            Naming a column the session files do not have.
        """
        unknown = set(row) - set(COLUMNS)
        if unknown:
            raise KeyError(f"unknown column(s) {sorted(unknown)}")
        self._write("\t".join(_cell(row.get(c, MISSING)) for c in COLUMNS))
        self.rows += 1

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


def _cell(value) -> str:
    """A cell's text: booleans as true/false, and nothing (None, empty or blank text, such
    as an empty comment) as BIDS's ``n/a``, never an empty cell (the validator's
    TSV_EMPTY_CELL)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    text = _clean("" if value is None else value)
    return text if text.strip() else MISSING


def _write_new(path: Path, text: str) -> None:
    """Create ``path`` exclusively and make it durable."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
    try:
        write_all(fd, text.encode("utf-8"), path)
        os.fsync(fd)
    finally:
        os.close(fd)
