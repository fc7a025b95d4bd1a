"""Reading session data files (BIDS behavioural TSVs) into one long table.

Reads files only; never imports the runner. Withdrawn participants (``withdrawn.tsv``
tombstones) are refused: if any file of a withdrawn id is still in the dataset, loading
stops with an error rather than quietly analysing or skipping it.
"""
from __future__ import annotations

import csv
import io
from pathlib import Path

import pandas as pd

from consent.registry import WithdrawnError, withdrawn_ids
from motion_core.errors import DataFileError
from motion_core.infrastructure.storage import complete_lines, read_text




#: columns holding answers and the labels they set, read as text exactly as written
ANSWER_COLUMNS = ("response", "response_key", "text_answer", "group")
#: question types whose answer is typed text (``text_answer``)
TYPED_ITEMS = ("item_text", "item_free_text")


def load_sessions(data_dir, *, task: str | None = None, practice: bool = False) -> pd.DataFrame:
    """All trials of all sessions, one row per trial (long format).

    A torn last line (a crash mid-write) is skipped; practice trials are left out unless
    ``practice``. Raises :class:`WithdrawnError` if data of a withdrawn participant is
    present, :class:`DataFileError` for a file without its header. The answer columns
    (:data:`ANSWER_COLUMNS`) are text as written: only BIDS's ``n/a`` marks a missing
    value, so choices such as "None", "NA", "01" or "-2" stay what they were (readers
    convert ratings and numbers explicitly); the ``text_answer`` of a typed item (text,
    free text) written as ``n/a`` was left empty and is read as empty text ``""``, apart
    from the missing ``text_answer`` of every other row. The other columns are read as
    pandas does.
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
        frames.append(_session_table(tsv))
    if not frames:
        return pd.DataFrame()
    trials = pd.concat(frames, ignore_index=True)
    if not practice and "practice" in trials.columns:   # practice trials are never analysed
        trials = trials[trials["practice"].astype(str).str.lower() != "true"].reset_index(drop=True)
    return trials


def _session_table(tsv) -> pd.DataFrame:
    """One session file; a torn last line is skipped, a file without its header refused.
    The answer columns are text, only ``n/a`` missing."""
    text = complete_lines(read_text(tsv))
    fields = text.split("\n", 1)[0].split("\t")
    if fields[0] != "participant_id":
        raise DataFileError("the first line is not the session header (the file was cut or edited)", tsv, 1)
    # the runner writes cells unquoted (tabs and line breaks become spaces): a quote is a letter
    table = pd.read_csv(io.StringIO(text), sep="\t", dtype={"participant_id": str}, quoting=csv.QUOTE_NONE)
    answers = [c for c in ANSWER_COLUMNS if c in fields]
    if answers:
        raw = pd.read_csv(io.StringIO(text), sep="\t", usecols=answers, dtype=str, keep_default_na=False,
                          quoting=csv.QUOTE_NONE)
        for column in answers:
            table[column] = raw[column].mask(raw[column] == "n/a").astype(object)
        if "text_answer" in answers and "question_type" in fields:
            # a typed item's n/a is an answer left empty (the writers put n/a for it, never an
            # empty cell): read as empty text, as before, unlike a row with no typed answer
            typed = table["question_type"].astype(str).isin(TYPED_ITEMS)
            table.loc[typed & table["text_answer"].isna(), "text_answer"] = ""
    return table


def read_participants(data_dir) -> pd.DataFrame:
    """``participants.tsv`` of a data folder as ``participant_id`` (without a ``sub-``
    prefix), ``age`` (years, float; NaN where not given) and ``gender`` (text); an empty
    table when the file is missing."""
    path = Path(data_dir) / "participants.tsv"
    if not path.exists():
        return pd.DataFrame({"participant_id": [], "age": [], "gender": []})
    text = read_text(path)   # a file not UTF-8 is named by it
    try:
        df = pd.read_csv(io.StringIO(text), sep="\t", dtype=str, keep_default_na=False)
    except pd.errors.ParserError as exc:
        raise DataFileError(f"cannot read participants table: {exc}", path) from None
    if "participant_id" not in df.columns:
        raise DataFileError("missing column participant_id", path)
    out = pd.DataFrame({"participant_id": df["participant_id"].str.removeprefix("sub-")})
    out["age"] = pd.to_numeric(df.get("age", pd.Series([""] * len(df))).replace("n/a", ""), errors="coerce")
    out["gender"] = df.get("gender", pd.Series(["n/a"] * len(df))).replace("", "n/a")
    return out


def is_synthetic(data_dir) -> bool:
    """True when the dataset holds a simulated participant (by the one rule of
    :mod:`consent.provenance`: a sidecar says so, or the dataset is named SYNTHETIC) or is
    an empty dataset named SYNTHETIC: a fact about the folder. Reports label per
    participant (:func:`consent.provenance.simulated_participants`)."""
    from consent.provenance import dataset_named_simulated, simulated_participants

    return dataset_named_simulated(data_dir) or bool(simulated_participants(data_dir))


def synthetic_participants(data_dir) -> dict:
    """Participant id -> True when their sessions are simulated, else False (every
    participant with a session), read by :func:`consent.provenance.session_records`:
    who is simulated, per participant rather than per folder."""
    from consent.provenance import session_records

    out = {}
    for record in session_records(data_dir):
        out[record.participant_id] = out.get(record.participant_id, False) or record.simulated
    return out


def header_descriptions(data_dir, key: str) -> dict:
    """The session headers' ``SessionInfo[key]`` dicts (e.g. ``items``, ``choice_blocks``:
    what the study defines, written into every session file), merged over the sessions;
    an unreadable sidecar is skipped (reading the data reports it)."""
    from consent.provenance import session_info, sidecars

    out = {}
    for sidecar in sidecars(data_dir):
        info = session_info(sidecar)
        if isinstance(info.get(key), dict):
            out.update(info[key])
    return out


def display_timing(data_dir) -> pd.DataFrame:
    """Display timing per session, from the session headers and files: ``participant_id``,
    ``session``, ``measured_hz`` and ``nominal_hz`` (the frame rate measured at the start
    and the monitor's refresh), ``timing_warnings`` (how many the runner gave before the
    first trial), ``trials``, ``dropped_frames`` (over the session) and
    ``dropped_frames_max`` (in one trial). Simulated sessions have no timing and are
    left out."""

    from consent.provenance import session_info, sidecars

    rows = []
    gone = withdrawn_ids(data_dir)
    for sidecar in sidecars(data_dir):
        pid = sidecar.parts[-4][4:]
        info = session_info(sidecar, strict=True)
        screen = info.get("screen") if isinstance(info.get("screen"), dict) else None
        tsv = sidecar.with_suffix(".tsv")
        if pid in gone or screen is None or not tsv.exists():
            continue
        dropped = pd.to_numeric(_session_table(tsv).get("dropped_frames", pd.Series(dtype=float)), errors="coerce")
        rows.append({"participant_id": pid, "session": info.get("session"),
                     "measured_hz": screen.get("measured_frame_rate_hz"), "nominal_hz": screen.get("nominal_frame_rate_hz"),
                     "timing_warnings": len(info.get("timing_warnings", [])), "trials": int(dropped.notna().sum()),
                     "dropped_frames": float(dropped.sum()), "dropped_frames_max": float(dropped.max())
                     if dropped.notna().any() else float("nan")})
    return pd.DataFrame(rows, columns=["participant_id", "session", "measured_hz", "nominal_hz", "timing_warnings",
                                       "trials", "dropped_frames", "dropped_frames_max"])
