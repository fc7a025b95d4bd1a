"""Session data files in the BIDS layout for behavioural data, append-only.

``sub-<id>/ses-<n>/beh/sub-<id>_ses-<n>_task-<study>_beh.tsv`` holds one row per trial,
written and fsync'ed as soon as the answer is confirmed; the ``_beh.json`` sidecar
describes every column and carries the session header (study, version, seed, software,
screen, frame rate). Files are created exclusively: an existing file is never
overwritten, and a new session of the same participant gets the next number. A crash can
at worst leave a torn last line, which readers skip and a resumed session removes (it
was never a confirmed answer).
"""
from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path

COLUMNS = {
    "participant_id": "pseudonymous participant id",
    "session": "session number",
    "attempt": "1 for the first run of the session, 2 after the first resume, ...",
    "block": "block name",
    "trial_index": "trial number within the session, from 0, in presentation order",
    "stimulus_id": "stimulus id from the study definition",
    "class": "the stimulus's class (affect or style)",
    "condition": "the stimulus's condition (e.g. the limbs substituted: HT, or neutral, full)",
    "regions": "the body regions whose motion is affective (H head/neck, T torso, A arms, L legs)",
    "question_type": "choice (forced choice) or rating (Likert)",
    "response": "the confirmed answer: a choice label or a rating",
    "response_source": "keyboard or mouse (the rating slider)",
    "response_key": "the key of the confirmed answer",
    "rt_s": "seconds from stimulus onset to the confirmed answer",
    "first_rt_s": "seconds from stimulus onset to the first answer key",
    "changes": "how many times the answer was changed before it was confirmed",
    "loops_seen": "complete loops of the stimulus shown before confirmation",
    "onset_utc": "stimulus onset, ISO 8601 UTC",
    "confirmed_utc": "time the answer was confirmed, ISO 8601 UTC",
    "frame_interval_mean_ms": "mean interval between screen flips during the trial, milliseconds",
    "frame_interval_sd_ms": "standard deviation of those intervals, milliseconds",
    "dropped_frames": "flip intervals longer than 1.5 frame periods during the trial",
    "seed": "the study seed",
    "software_version": "affectlab version",
}


def session_paths(data_dir, pid: str, session: int, task: str):
    folder = Path(data_dir) / f"sub-{pid}" / f"ses-{session}" / "beh"
    stem = f"sub-{pid}_ses-{session}_task-{task}_beh"
    return folder / f"{stem}.tsv", folder / f"{stem}.json"


def sessions_of(data_dir, pid: str) -> list[int]:
    base = Path(data_dir) / f"sub-{pid}"
    out = []
    for p in base.glob("ses-*"):
        try:
            out.append(int(p.name[4:]))
        except ValueError:
            continue
    return sorted(out)


def read_rows(tsv) -> list[dict]:
    """Rows of a session file; a torn (unterminated) last line is skipped."""
    from consent.storage import complete_lines

    text = complete_lines(Path(tsv).read_text(encoding="utf-8"))
    return list(csv.DictReader(io.StringIO(text), delimiter="\t"))


def _clean(value) -> str:
    return str(value).replace("\t", " ").replace("\n", " ").replace("\r", " ")


class SessionWriter:
    """Append-only writer of one session's rows.

    ``create`` makes new files (and fails if they exist); ``reopen`` continues a session
    after a crash, removing a torn last line first.
    """

    def __init__(self, tsv: Path, fh):
        self.tsv, self._fh = tsv, fh

    @classmethod
    def create(cls, tsv: Path, sidecar: Path, header: dict) -> "SessionWriter":
        tsv.parent.mkdir(parents=True, exist_ok=True)
        def describe(name, text):
            units = {"_s": "s", "_ms": "ms"}.get(name[name.rfind("_"):]) if "_" in name else None
            return {"Description": text, **({"Units": units} if units else {})}

        sidecar_doc = {**{k: describe(k, v) for k, v in COLUMNS.items()}, "SessionInfo": header}
        with open(sidecar, "x", encoding="utf-8") as fh:  # "x": never overwrite
            fh.write(json.dumps(sidecar_doc, indent=2) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
        fh = open(tsv, "x", encoding="utf-8", newline="\n")
        writer = cls(tsv, fh)
        writer._write("\t".join(COLUMNS))
        return writer

    @classmethod
    def reopen(cls, tsv: Path) -> "SessionWriter":
        raw = tsv.read_bytes()
        if raw and not raw.endswith(b"\n"):  # a torn row: never confirmed, never fsync'ed whole
            with open(tsv, "r+b") as fh:
                fh.truncate(raw.rfind(b"\n") + 1)
                fh.flush()
                os.fsync(fh.fileno())
        return cls(tsv, open(tsv, "a", encoding="utf-8", newline="\n"))

    def _write(self, line: str) -> None:
        self._fh.write(line + "\n")
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def write_row(self, row: dict) -> None:
        """Append one trial and make it durable before returning."""
        unknown = set(row) - set(COLUMNS)
        if unknown:
            raise KeyError(f"unknown column(s) {sorted(unknown)}")
        self._write("\t".join(_clean(row.get(c, "n/a")) for c in COLUMNS))

    def close(self) -> None:
        self._fh.close()
