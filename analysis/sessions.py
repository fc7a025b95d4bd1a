"""Reading session data files (BIDS behavioural TSVs) into one long table.

Reads files only; never imports the runner. Withdrawn participants (``withdrawn.tsv``
tombstones) are refused: if any file of a withdrawn id is still in the dataset, loading
stops with an error rather than quietly analysing or skipping it.

:func:`load_sessions` reads the folder afresh through a new
:class:`~analysis.datafolder.DataFolder`; what else a data folder says (who is simulated,
the session headers, the display timing) is the
:class:`~analysis.datafolder.DataFolder`'s, which reads each file once.
"""
from __future__ import annotations

import pandas as pd

from analysis.datafolder import ANSWER_COLUMNS, TYPED_ITEMS, DataFolder, read_participants, session_table
from motion_core.infrastructure.docs import fill_doc

# the readers of this module (consent.registry has the tombstones and WithdrawnError)
__all__ = ["ANSWER_COLUMNS", "TYPED_ITEMS", "load_sessions", "read_participants", "session_table"]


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
