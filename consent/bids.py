"""The files that make a data folder a valid BIDS dataset (BIDS 1.9), and the record of
which reports used which participants.

The official validator (``bids-validator`` 1.x) accepts a folder written here: the
description with its authors, a README, ``participants.tsv`` with ``sub-<id>`` ids and
its sidecar. ``withdrawn.tsv`` (tombstones) is not a BIDS file, so ``.bidsignore`` lists it.
Reports made from the folder are listed in ``derivatives/affectlab_reports.tsv`` with the
ids they included, so a withdrawal can say which reports to make again.
"""
from __future__ import annotations

import json
from pathlib import Path

from motion_core.storage import append_line, replace_file

BIDS_VERSION = "1.9.0"
README = """# {name}

Behavioural data of a perception study recorded with affectlab: one folder per
participant (`sub-<id>`), one per session (`ses-<n>`), each with a `_beh.tsv` of one row
per trial and a `_beh.json` sidecar that describes every column and holds the session's
header (study version, seed, software, screen and timing).

Participant ids are pseudonymous; names and contact details are never stored here.
`withdrawn.tsv` lists the ids of participants who withdrew (id and time only); their data
has been deleted and their ids are never used again.
"""
REPORTS = "derivatives/affectlab_reports.tsv"


def ensure_dataset_files(data_dir, name: str, participants_sidecar: dict, participants_header: str) -> None:
    """Create the dataset's description files if missing (never rewrites them)."""
    import motion_core

    data_dir = Path(data_dir)
    data_dir.mkdir(parents=True, exist_ok=True)
    files = {
        "dataset_description.json": json.dumps({
            "Name": name, "BIDSVersion": BIDS_VERSION, "DatasetType": "raw",
            "Authors": ["the researchers named in the study's consent form"],
            "GeneratedBy": [{"Name": "affectlab", "Version": motion_core.__version__}]}, indent=2) + "\n",
        "README": README.format(name=name),
        ".bidsignore": "withdrawn.tsv\n",
        "participants.json": json.dumps(participants_sidecar, indent=2) + "\n",
    }
    for file, text in files.items():
        if not (data_dir / file).exists():
            replace_file(data_dir / file, text, mode=0o644)
    if not (data_dir / "participants.tsv").exists():
        append_line(data_dir / "participants.tsv", participants_header, mode=0o644)


def register_report(data_dir, report_dir, participant_ids) -> None:
    """Note that ``report_dir`` was made from ``data_dir`` with these participants."""
    from datetime import datetime, timezone

    path = Path(data_dir) / REPORTS
    if not path.exists():
        append_line(path, "report\ttime\tparticipants", mode=0o644)
    ids = ",".join(sorted(str(p) for p in participant_ids))
    now = datetime.now(timezone.utc).isoformat(timespec="milliseconds")
    append_line(path, f"{Path(report_dir).resolve()}\t{now}\t{ids}", mode=0o644)


def reports_including(data_dir, pid: str) -> list[str]:
    """Report folders made from ``data_dir`` that included ``pid`` (latest entry per folder)."""
    import csv
    import io

    from motion_core.storage import complete_lines

    path = Path(data_dir) / REPORTS
    if not path.exists():
        return []
    latest = {}
    for row in csv.DictReader(io.StringIO(complete_lines(path.read_text(encoding="utf-8"))), delimiter="\t"):
        latest[row["report"]] = set((row.get("participants") or "").split(","))
    return sorted(report for report, ids in latest.items() if pid in ids)
