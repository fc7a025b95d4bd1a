"""The files that make a data folder a valid BIDS dataset (BIDS 1.9).

The official validator (``bids-validator`` 1.x) accepts a folder written here: the
description with its authors, a README, ``participants.tsv`` with ``sub-<id>`` ids and
its sidecar. ``withdrawn.tsv`` (tombstones) is not a BIDS file, so ``.bidsignore`` lists it.
Reports and exports made from the folder are listed in its registry of outputs
(:mod:`consent.outputs`) with the ids they included, so a withdrawal can say which
outputs hold the participant and take them out.
"""
from __future__ import annotations

import json
from pathlib import Path

from motion_core.infrastructure.storage import append_line, replace_file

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


def ensure_dataset_files(data_dir, name: str, participants_sidecar: dict, participants_header: str) -> None:
    """Create the dataset's description files if missing (never rewrites them).

    Writes ``dataset_description.json``, ``README``, ``.bidsignore`` (listing
    ``withdrawn.tsv``), ``participants.json`` and the header line of
    ``participants.tsv``, each atomically and durably.

    Parameters
    ----------
    data_dir : str or Path
        The data folder; created if missing.
    name : str
        The dataset's name (description and README title).
    participants_sidecar : dict
        The column descriptions of ``participants.tsv`` (its JSON sidecar).
    participants_header : str
        The tab-separated header line of ``participants.tsv``.

    Raises
    ------
    StorageError
        If a file cannot be written.
    """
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
