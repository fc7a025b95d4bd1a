"""Reading session data files (BIDS behavioural TSVs) into one long table.

Reads files only; never imports the runner. Withdrawn participants (``withdrawn.tsv``
tombstones) are refused: if any file of a withdrawn id is still in the dataset, loading
stops with an error rather than quietly analysing or skipping it.

Each function reads the folder afresh through a new
:class:`~analysis.datafolder.DataFolder`; an analysis that asks several of them keeps one
:class:`~analysis.datafolder.DataFolder` instead, which reads each file once.
"""
from __future__ import annotations

import pandas as pd

from analysis.datafolder import ANSWER_COLUMNS, TYPED_ITEMS, DataFolder, read_participants, session_table
from motion_core.infrastructure.docs import fill_doc

# the readers of this module (consent.registry has the tombstones and WithdrawnError)
__all__ = ["ANSWER_COLUMNS", "TYPED_ITEMS", "display_timing", "header_descriptions", "is_synthetic",
           "load_sessions", "read_participants", "session_table", "synthetic_participants"]


@fill_doc
def load_sessions(data_dir, *, task: str | None = None, practice: bool = False,
                  timed_out: bool = False) -> pd.DataFrame:
    """All trials of all sessions, one row per trial (long format).

    A torn last line (a crash mid-write) is skipped; practice trials are left out unless
    ``practice``, and timed-out trials (no answer by the deadline, response n/a) unless
    ``timed_out`` (their repeats, answered, are kept). Raises :class:`~consent.registry.WithdrawnError` if data of a withdrawn participant is
    present, :class:`DataFileError` for a file without its header. The answer columns
    (:data:`ANSWER_COLUMNS`) are text as written: only BIDS's ``n/a`` marks a missing
    value, so choices such as "None", "NA", "01" or "-2" stay what they were (readers
    convert ratings and numbers explicitly); the ``text_answer`` of a typed item (text,
    free text) written as ``n/a`` was left empty and is read as empty text ``""``, apart
    from the missing ``text_answer`` of every other row. The other columns are read as
    pandas does.

    Parameters
    ----------
    %(data_dir_or_folder)s
    %(task_practice)s
    """
    return DataFolder.of(data_dir).session_rows(task=task, practice=practice, timed_out=timed_out)


@fill_doc
def is_synthetic(data_dir) -> bool:
    """True when the dataset holds a simulated participant (by the one rule of
    :mod:`consent.provenance`: a sidecar says so, or the dataset is named SYNTHETIC) or is
    an empty dataset named SYNTHETIC: a fact about the folder. Reports label per
    participant (:func:`consent.provenance.simulated_participants`).

    Parameters
    ----------
    %(data_dir_or_folder)s
    """
    return DataFolder.of(data_dir).is_synthetic


@fill_doc
def synthetic_participants(data_dir) -> dict:
    """Participant id -> True when their sessions are simulated, else False (every
    participant with a session), read by :func:`consent.provenance.session_record`:
    who is simulated, per participant rather than per folder.

    Parameters
    ----------
    %(data_dir_or_folder)s
    """
    return DataFolder.of(data_dir).synthetic_participants


@fill_doc
def header_descriptions(data_dir, key: str) -> dict:
    """The session headers' ``SessionInfo[key]`` dicts (e.g. ``items``, ``choice_blocks``:
    what the study defines, written into every session file), merged over the sessions;
    an unreadable sidecar is skipped (reading the data reports it).

    Parameters
    ----------
    %(data_dir_or_folder)s
    key : str
        The ``SessionInfo`` entry, e.g. ``"items"`` or ``"choice_blocks"``.
    """
    return DataFolder.of(data_dir).header_descriptions(key)


@fill_doc
def display_timing(data_dir) -> pd.DataFrame:
    """Display timing per session, from the session headers and files: ``participant_id``,
    ``session``, ``measured_hz`` and ``nominal_hz`` (the frame rate measured at the start
    and the monitor's refresh), ``timing_warnings`` (how many the runner gave before the
    first trial), ``trials``, ``dropped_frames`` (over the session),
    ``dropped_frames_max`` (in one trial), ``timed_out`` (trials with no answer by their
    deadline, left out of the analyses) and ``repeats`` (trials shown again after timing
    out). Simulated sessions have no timing and are left out.

    Parameters
    ----------
    %(data_dir_or_folder)s
    """
    return DataFolder.of(data_dir).display_timing
