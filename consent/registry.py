"""Participants of one study: pseudonymous ids, consent records, withdrawal.

Layout (BIDS for the data; METHODS' privacy rules for the rest)::

    DATA/                           the study's BIDS dataset: only pseudonymous ids
        dataset_description.json
        participants.tsv, participants.json     participant_id, age, gender
        withdrawn.tsv                           tombstones: participant_id, time
        sub-P001/ses-1/beh/sub-P001_ses-1_task-<study>_beh.tsv (+ .json)
    PRIVATE/                        outside DATA (default: DATA + ".private")
        consent_records.jsonl       participant id, form version, time, experimenter
        identities.enc              names, e-mails, phones: encrypted (see identity)
"""
from __future__ import annotations

import csv
import io
import json
import re
import shutil
from datetime import datetime, timezone
from pathlib import Path

from motion_core.errors import AffectlabError, ParameterError

from .identity import IdentityStore
from .storage import append_line, read_jsonl, replace_file

ID_PATTERN = re.compile(r"^[A-Za-z0-9]+$")  # BIDS labels: alphanumeric only
GENDERS = ("female", "male", "non-binary", "other", "prefer not to say")
PARTICIPANTS_SIDECAR = {
    "participant_id": {"Description": "pseudonymous participant id (no names are stored in this dataset)"},
    "age": {"Description": "age at the session", "Units": "years"},
    "gender": {"Description": "gender as given by the participant", "Levels": {g: g for g in GENDERS}},
}


class WithdrawnError(AffectlabError, PermissionError):
    """The participant has withdrawn: no new data may be recorded or analysed."""


def now_iso() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


def check_participant_id(pid: str) -> str:
    if not isinstance(pid, str) or not ID_PATTERN.match(pid):
        raise ParameterError(f"participant id must be letters and digits only (a BIDS label); got {pid!r}")
    return pid


class StudyRegistry:
    """The participants of the study whose BIDS dataset is ``data_dir``."""

    def __init__(self, data_dir, private_dir=None, key_file=None, *, study: str = "study"):
        self.data_dir = Path(data_dir)
        self.private_dir = Path(private_dir) if private_dir else self.data_dir.with_name(self.data_dir.name + ".private")
        if self.private_dir.resolve().is_relative_to(self.data_dir.resolve()):
            raise ParameterError(f"the private folder {self.private_dir} must be outside the data folder {self.data_dir}")
        self.study = study
        self.identities = IdentityStore(self.private_dir / "identities.enc", key_file)

    # -- files ---------------------------------------------------------------------
    @property
    def participants_tsv(self) -> Path:
        return self.data_dir / "participants.tsv"

    @property
    def tombstones(self) -> Path:
        return self.data_dir / "withdrawn.tsv"

    @property
    def consent_log(self) -> Path:
        return self.private_dir / "consent_records.jsonl"

    def ensure_dataset(self) -> None:
        """Create the dataset's description files if missing (never rewrites them)."""
        self.data_dir.mkdir(parents=True, exist_ok=True)
        desc = self.data_dir / "dataset_description.json"
        if not desc.exists():
            import motion_core

            replace_file(desc, json.dumps({"Name": self.study, "BIDSVersion": "1.9.0", "DatasetType": "raw",
                                           "GeneratedBy": [{"Name": "affectlab",
                                                            "Version": motion_core.__version__}]}, indent=2) + "\n",
                         mode=0o644)
        side = self.data_dir / "participants.json"
        if not side.exists():
            replace_file(side, json.dumps(PARTICIPANTS_SIDECAR, indent=2) + "\n", mode=0o644)
        if not self.participants_tsv.exists():
            append_line(self.participants_tsv, "participant_id\tage\tgender")

    def participants(self) -> list[dict]:
        if not self.participants_tsv.exists():
            return []
        return list(csv.DictReader(io.StringIO(self.participants_tsv.read_text(encoding="utf-8")), delimiter="\t"))

    def withdrawn(self) -> dict:
        """Withdrawn id -> time of withdrawal."""
        if not self.tombstones.exists():
            return {}
        rows = csv.DictReader(io.StringIO(self.tombstones.read_text(encoding="utf-8")), delimiter="\t")
        return {r["participant_id"]: r["time"] for r in rows}

    def check_active(self, pid: str) -> None:
        if pid in self.withdrawn():
            raise WithdrawnError(f"participant {pid} withdrew on {self.withdrawn()[pid]}; "
                                 f"their id is not used again")

    def next_id(self) -> str:
        """The next free ``P###`` id (withdrawn ids are never reused)."""
        used = {r["participant_id"] for r in self.participants()} | set(self.withdrawn())
        k = 1
        while f"P{k:03d}" in used:
            k += 1
        return f"P{k:03d}"

    # -- consent -------------------------------------------------------------------
    def record_consent(self, pid: str, form, *, experimenter: str, age: int, gender: str, identity: dict) -> None:
        """Store an agreement: consent record (private), identity (encrypted), and age
        and gender in participants.tsv (the only personal facts in the data)."""
        check_participant_id(pid)
        self.check_active(pid)
        check_age(age)
        check_gender(gender)
        self.ensure_dataset()
        append_line(self.consent_log, json.dumps({"participant_id": pid, "decision": "agreed",
                                                  "form": form.path.name, "form_version": form.version,
                                                  "time": now_iso(), "experimenter": experimenter}))
        self.identities.add(pid, identity)
        if pid not in {r["participant_id"] for r in self.participants()}:
            append_line(self.participants_tsv, f"{pid}\t{int(age)}\t{gender}")

    def record_refusal(self) -> None:
        """A refusal keeps nothing but its time."""
        append_line(self.consent_log, json.dumps({"decision": "refused", "time": now_iso()}))

    def consent_records(self) -> list[dict]:
        return read_jsonl(self.consent_log)

    def has_consented(self, pid: str) -> bool:
        return any(r.get("participant_id") == pid and r.get("decision") == "agreed" for r in self.consent_records())

    # -- withdrawal ----------------------------------------------------------------
    def withdraw(self, pid: str) -> dict:
        """Delete every data file, consent record and identity entry of ``pid``; leave a
        tombstone with the id and time only. Returns what was removed."""
        check_participant_id(pid)
        if pid in self.withdrawn():
            raise WithdrawnError(f"participant {pid} has already withdrawn ({self.withdrawn()[pid]})")
        known = ({r["participant_id"] for r in self.participants()}
                 | {r.get("participant_id") for r in self.consent_records()}
                 | {p.name[4:] for p in self.data_dir.glob("sub-*")})
        if pid not in known:
            raise ParameterError(f"no participant {pid} in {self.data_dir}")
        removed = {"files": 0, "consent_records": 0, "identity": False}
        folder = self.data_dir / f"sub-{pid}"
        if folder.exists():
            removed["files"] = sum(1 for p in folder.rglob("*") if p.is_file())
            shutil.rmtree(folder)
        rows = self.participants()
        kept = [r for r in rows if r["participant_id"] != pid]
        if len(kept) != len(rows):
            replace_file(self.participants_tsv, "participant_id\tage\tgender\n" + "".join(
                f"{r['participant_id']}\t{r['age']}\t{r['gender']}\n" for r in kept), mode=0o644)
        records = self.consent_records()
        others = [r for r in records if r.get("participant_id") != pid]
        removed["consent_records"] = len(records) - len(others)
        if removed["consent_records"]:
            replace_file(self.consent_log, "".join(json.dumps(r) + "\n" for r in others))
        removed["identity"] = self.identities.remove(pid)
        if not self.tombstones.exists():
            append_line(self.tombstones, "participant_id\ttime")
        append_line(self.tombstones, f"{pid}\t{now_iso()}")
        return removed

    def status(self) -> list[dict]:
        """Ids with their status and sessions; never names."""
        out = []
        for r in self.participants():
            pid = r["participant_id"]
            sessions = sorted(p.name for p in (self.data_dir / f"sub-{pid}").glob("ses-*"))
            out.append({"participant_id": pid, "status": "active", "sessions": len(sessions)})
        for pid, time in self.withdrawn().items():
            out.append({"participant_id": pid, "status": f"withdrawn {time}", "sessions": 0})
        return out


def check_age(age) -> int:
    if isinstance(age, bool):
        raise ParameterError(f"age must be a whole number of years from 5 to 120; got {age!r}")
    try:
        value = int(str(age).strip())
    except ValueError:
        raise ParameterError(f"age must be a whole number of years from 5 to 120; got {age!r}") from None
    if not 5 <= value <= 120:
        raise ParameterError(f"age must be a whole number of years from 5 to 120; got {age!r}")
    return value


def check_gender(gender) -> str:
    if gender not in GENDERS:
        raise ParameterError(f"gender must be one of {', '.join(map(repr, GENDERS))}; got {gender!r}")
    return gender
