"""Reading session data files (BIDS behavioural TSVs) into one long table.

Reads files only; never imports the runner. Withdrawn participants (``withdrawn.tsv``
tombstones) are refused: if any file of a withdrawn id is still in the dataset, loading
stops with an error rather than quietly analysing or skipping it.
"""
from __future__ import annotations

import io
from pathlib import Path

import pandas as pd

from consent.registry import WithdrawnError, withdrawn_ids
from motion_core.storage import complete_lines




def load_sessions(data_dir, *, task: str | None = None) -> pd.DataFrame:
    """All trials of all sessions, one row per trial (long format).

    A torn last line (a crash mid-write) is skipped. Raises :class:`WithdrawnError` if
    data of a withdrawn participant is present.
    """
    data_dir = Path(data_dir)
    gone = withdrawn_ids(data_dir)
    frames = []
    pattern = f"sub-*/ses-*/beh/*_task-{task}_beh.tsv" if task else "sub-*/ses-*/beh/*_beh.tsv"
    for tsv in sorted(data_dir.glob(pattern)):
        pid = tsv.parts[-4][4:]
        if pid in gone:
            raise WithdrawnError(f"{tsv}: participant {pid} has withdrawn; their data must not be analysed "
                                 f"(run 'affectlab participant withdraw {pid}' again to delete it)")
        text = complete_lines(tsv.read_text(encoding="utf-8"))
        frames.append(pd.read_csv(io.StringIO(text), sep="\t", dtype={"participant_id": str}))
    if not frames:
        return pd.DataFrame()
    return pd.concat(frames, ignore_index=True)
