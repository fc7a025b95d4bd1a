"""Participants of one study: pseudonymous ids, consent records, withdrawal.

Layout (a valid BIDS dataset for the data; names and contacts only in the private folder)::

    DATA/                           the study's BIDS dataset: only pseudonymous ids
        dataset_description.json, README, .bidsignore
        participants.tsv, participants.json     participant_id (sub-<id>), age, gender
        withdrawn.tsv                           tombstones: participant_id, time, status
                                                (listed in .bidsignore: not a BIDS file)
        sub-P001/ses-1/beh/sub-P001_ses-1_task-<study>_beh.tsv (+ .json)
    PRIVATE/                        outside DATA (default: DATA + ".private"), mode 0700
        consent_records.jsonl       participant id, form version, time, experimenter
        identities.enc(.previous)   names, e-mails, phones: encrypted (see identity)
        active/<id>.json            sessions starting or running now (host, process, start
                                    time); stale after STALE_CLAIM_HOURS on another host
        access_log.jsonl            who looked up which participant's identity, when
        study.lock                  the study lock

Every change of who is in the study happens under one lock per study
(:meth:`StudyRegistry.lock`): choosing an id, recording a consent (identity, consent
record, ``participants.tsv`` row) and withdrawing. Two sessions started together get
different ids; the same participant cannot run two sessions at once.
"""
from __future__ import annotations

import csv
import io
import json
import os
import shutil
import socket
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path

from motion_core._checks import check_label
from motion_core.errors import ConsentError, ParameterError

from .identity import IdentityStore
from motion_core.infrastructure.storage import append_line, read_jsonl, read_text, replace_file
from motion_core.infrastructure.docs import fill_doc

GENDERS = ("female", "male", "non-binary", "other", "prefer not to say")
PARTICIPANTS_SIDECAR = {
    "participant_id": {"Description": "pseudonymous participant id (no names are stored in this dataset)"},
    "age": {"Description": "age at the session", "Units": "years"},
    "gender": {"Description": "gender as given by the participant", "Levels": {g: g for g in GENDERS}},
}
PARTICIPANTS_HEADER = "participant_id\tage\tgender"
TOMBSTONE_HEADER = "participant_id\ttime\tstatus"
LOCK_TIMEOUT_S = 20.0
#: a session claim from another host older than this is reported as stale and may be
#: released with ``participant unlock`` (no lab session lasts half a day)
STALE_CLAIM_HOURS = 12.0


class WithdrawnError(ConsentError, PermissionError):
    """The participant has withdrawn: no new data may be recorded or analysed."""


class BusyError(ConsentError):
    """Another session or command holds the study or the participant right now."""


def now_iso() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


def check_participant_id(pid) -> str:
    """A participant id: 1 to 32 letters and digits (a BIDS label), checked before any
    file is touched.

    Parameters
    ----------
    pid : object
        The id given.

    Returns
    -------
    str
        ``pid`` itself.

    Raises
    ------
    ParameterError
        If ``pid`` is not 1 to 32 ASCII letters and digits.

    Examples
    --------
    >>> check_participant_id("P012")
    'P012'
    """
    return check_label("participant id", pid)


def _tsv_rows(path: Path) -> list[dict]:
    from motion_core.infrastructure.storage import complete_lines

    if not path.exists():
        return []
    return list(csv.DictReader(io.StringIO(complete_lines(read_text(path))), delimiter="\t"))


def read_tombstones(path) -> dict:
    """Withdrawn id -> (time, status) from a ``withdrawn.tsv`` (latest line per id).

    Parameters
    ----------
    path : str or Path
        The file; a missing file has no tombstones, a torn last line is ignored.

    Returns
    -------
    dict of str to (str, str)
        Bare id -> (ISO time, ``"pending"`` or ``"complete"``); a line without a status
        counts as complete.
    """
    out = {}
    for r in _tsv_rows(Path(path)):
        out[bare_id(r.get("participant_id") or "")] = (r.get("time", ""), r.get("status") or "complete")
    return out


def withdrawn_ids(data_dir) -> set:
    """Ids withdrawn from the dataset in ``data_dir`` (finished or pending: neither may be analysed).

    Parameters
    ----------
    data_dir : str or Path
        The study's BIDS dataset.

    Returns
    -------
    set of str
        Bare ids.
    """
    return set(read_tombstones(Path(data_dir) / "withdrawn.tsv"))


def bare_id(value: str) -> str:
    """``sub-P001`` -> ``P001`` (``participants.tsv`` writes BIDS's form; older files the bare id).

    Parameters
    ----------
    value : str
        A participant id as a file gives it, with or without BIDS's ``sub-`` prefix.

    Returns
    -------
    str

    Examples
    --------
    >>> bare_id("sub-P001"), bare_id("P001")
    ('P001', 'P001')
    """
    return value[4:] if value.startswith("sub-") else value


def check_private(folder) -> None:
    """Refuse an existing private folder that is not private: not a folder, not the user's,
    or open to others (mode other than 0700). A folder the registry did not create is
    never chmod-ed: a shared folder (e.g. mode 1777) stays as it is. A missing one passes
    (:meth:`StudyRegistry.ensure_private` creates it).

    Parameters
    ----------
    folder : str or Path
        The private folder (``--private``, default the data folder + ``.private``).

    Raises
    ------
    ParameterError
        Naming the folder and why it is not private.
    """
    import stat

    folder = Path(folder)
    if not folder.exists() and not folder.is_symlink():
        return
    if not folder.is_dir():
        raise ParameterError(f"--private {folder}: is not a folder; give a new folder for the consent records, or "
                             f"one of yours with mode 0700")
    info = folder.stat()
    mode = stat.S_IMODE(info.st_mode)
    if info.st_uid != os.getuid() or mode != 0o700:
        raise ParameterError(f"--private {folder}: the folder exists and is not private (mode {mode:04o}, owner uid "
                             f"{info.st_uid}; needed: 0700, owner uid {os.getuid()}); give a new folder, or make "
                             f"this one private yourself (chmod 700 {folder}) if no one else uses it (nothing was "
                             f"changed)")


@dataclass(frozen=True)
class Claim:
    """A session's claim on a participant id (``PRIVATE/active/<id>.json``).

    Attributes
    ----------
    participant_id : str
    host, process, since : str, int or None, str
        Where and when the claiming session started (as it recorded them).
    state : str
        ``running`` (its process runs on this host), ``stopped`` (on this host, its
        process is gone), ``remote`` (another host, younger than
        :data:`STALE_CLAIM_HOURS`: it may still run), ``stale`` (another host, older) or
        ``damaged`` (the file cannot be read).
    """

    participant_id: str
    host: str
    process: int | None
    since: str
    state: str

    @property
    def what(self) -> str:
        """The claim in words, e.g. ``stale claim (host lab2, process 812, since ...)``."""
        where = f"host {self.host}, process {self.process}, since {self.since}"
        return {"running": f"in a session now ({where})", "stopped": f"claim of a stopped session ({where})",
                "remote": f"in a session on another machine ({where})",
                "stale": f"stale claim ({where}; older than {STALE_CLAIM_HOURS:g} h)",
                "damaged": "damaged claim file"}[self.state]

    def describe(self) -> str:
        """:attr:`what`, and what to do about it."""
        unlock = f"'affectlab participant unlock {self.participant_id}' releases it"
        hint = {"stopped": f"a new session of {self.participant_id} takes it over, or {unlock}",
                "remote": f"stale after {STALE_CLAIM_HOURS:g} h", "running": ""}.get(self.state, unlock)
        return self.what + (f"; {hint}" if hint else "")


def read_claim(path) -> Claim:
    """The claim in ``path`` and whether its session can still be running.

    Parameters
    ----------
    path : str or Path
        A ``PRIVATE/active/<id>.json``.

    Returns
    -------
    Claim
    """
    path = Path(path)
    try:
        info = json.loads(path.read_text(encoding="utf-8"))
        host, process, since = str(info["host"]), int(info["process"]), str(info["since"])
    except (OSError, ValueError, TypeError, KeyError, UnicodeDecodeError):
        return Claim(path.stem, "?", None, "?", "damaged")
    if host != socket.gethostname():   # another machine's session: cannot be checked, only aged
        try:
            started = datetime.fromisoformat(since)
            old = datetime.now(timezone.utc) - started > timedelta(hours=STALE_CLAIM_HOURS)
        except (ValueError, TypeError):
            old = True   # a time that cannot be read cannot show the session is recent
        return Claim(path.stem, host, process, since, "stale" if old else "remote")
    try:
        os.kill(process, 0)
    except ProcessLookupError:
        return Claim(path.stem, host, process, since, "stopped")
    except OSError:
        pass   # it exists but belongs to someone else: alive
    return Claim(path.stem, host, process, since, "running")


@fill_doc
class StudyRegistry:
    """The participants of the study whose BIDS dataset is ``data_dir``.

    Parameters
    ----------
    data_dir : str or Path
        The study's BIDS dataset (pseudonymous data only).
    private_dir : str or Path, optional
        The private folder (consent records, identities, claims, access log, lock);
        ``data_dir`` + ``".private"`` beside it by default.
    key_file : str or Path, optional
        The identity store's key (see :class:`~consent.identity.IdentityStore`).
    study : str
        The dataset's name in its description files.

    Raises
    ------
    ParameterError
        If one of the two folders contains the other.
    """

    def __init__(self, data_dir, private_dir=None, key_file=None, *, study: str = "study"):
        self.data_dir = Path(data_dir)
        self.private_dir = Path(private_dir) if private_dir else self.data_dir.with_name(self.data_dir.name + ".private")
        data, private = self.data_dir.resolve(), self.private_dir.resolve()
        if private.is_relative_to(data) or data.is_relative_to(private):
            raise ParameterError(f"the private folder {self.private_dir} and the data folder {self.data_dir} "
                                 f"must not contain each other")
        self.study = study
        check_private(self.private_dir)       # before anything is read or written
        self.identities = IdentityStore(self.private_dir / "identities.enc", key_file)
        self._lock = None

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

    @property
    def access_log(self) -> Path:
        return self.private_dir / "access_log.jsonl"

    def ensure_private(self) -> None:
        """Create the private folder, mode 0700 whatever the umask; an existing one must
        already be private (:func:`check_private`): it is never changed."""
        check_private(self.private_dir)
        if not self.private_dir.exists():
            self.private_dir.parent.mkdir(parents=True, exist_ok=True)
            self.private_dir.mkdir(mode=0o700)
            os.chmod(self.private_dir, 0o700)        # the umask may have taken bits of the 0700 away

    def ensure_dataset(self) -> None:
        """Create the dataset's description files if missing (never rewrites them)."""
        from .bids import ensure_dataset_files

        ensure_dataset_files(self.data_dir, self.study, PARTICIPANTS_SIDECAR, PARTICIPANTS_HEADER)

    @contextmanager
    def lock(self, timeout: float = LOCK_TIMEOUT_S):
        """The study lock: held while ids are chosen, consents recorded and withdrawals run.

        A context manager; nested holds by one registry are re-entrant.

        Parameters
        ----------
        timeout : float
            Seconds to wait for another holder.

        Raises
        ------
        BusyError
            If the lock is not free within ``timeout``.
        """
        from filelock import FileLock, Timeout

        self.ensure_private()
        if self._lock is None:   # one lock object per registry: nested holds are re-entrant
            self._lock = FileLock(str(self.private_dir / "study.lock"), mode=0o600)
        try:
            with self._lock.acquire(timeout=timeout):
                yield
        except Timeout:
            raise BusyError(f"the study in {self.data_dir} is locked by another session or command "
                            f"(waited {timeout:g} s); try again when it has finished") from None

    # -- who is here ---------------------------------------------------------------
    def participants(self) -> list[dict]:
        """Rows of ``participants.tsv`` with bare ids."""
        return [{**r, "participant_id": bare_id(r.get("participant_id") or "")} for r in _tsv_rows(self.participants_tsv)]

    def withdrawals(self) -> dict:
        """Withdrawn id -> (time, status), status ``pending`` until every file is gone."""
        return read_tombstones(self.tombstones)

    def withdrawn(self) -> dict:
        """Withdrawn id (complete or pending) -> time of withdrawal."""
        return {pid: t for pid, (t, _) in self.withdrawals().items()}

    def check_active(self, pid: str) -> None:
        """Raise unless ``pid`` may still take part (has not withdrawn).

        Parameters
        ----------
        %(pid)s

        Raises
        ------
        WithdrawnError
            If ``pid`` withdrew (also while the withdrawal is pending).
        """
        gone = self.withdrawals()
        if pid in gone:
            time, status = gone[pid]
            detail = "" if status == "complete" else " (the withdrawal is not finished: run 'participant withdraw' again)"
            raise WithdrawnError(f"participant {pid} withdrew on {time}{detail}; their id is not used again")

    def known_ids(self) -> set:
        """Every id this study has used: participants, consent records, session folders,
        tombstones and sessions starting now. None of them is handed out again."""
        return ({r["participant_id"] for r in self.participants()}
                | {r.get("participant_id") for r in self.consent_records() if r.get("participant_id")}
                | {p.name[4:] for p in self.data_dir.glob("sub-*")} | set(self.withdrawals())
                | {p.stem for p in (self.private_dir / "active").glob("*.json")})

    def next_id(self) -> str:
        """The next free ``P###`` id (used, withdrawn or reserved ids are never reused)."""
        used = self.known_ids()
        k = 1
        while f"P{k:03d}" in used:
            k += 1
        return f"P{k:03d}"

    # -- sessions in progress -----------------------------------------------------------
    def _active(self, pid: str) -> Path:
        return self.private_dir / "active" / f"{pid}.json"

    def claim(self, participant: str) -> str:
        """Choose (``"new"``) or check an id and mark it as in a session now, under the study
        lock; returns the id. The claim ends with :meth:`release`. A claim left by a
        process that is no longer running on this host is taken over.

        Parameters
        ----------
        participant : str
            ``"new"`` for the next free id (:meth:`next_id`), or an id.

        Returns
        -------
        str
            The id claimed.

        Raises
        ------
        ParameterError
            If the id is not a valid label.
        WithdrawnError
            If the participant has withdrawn.
        BusyError
            If the study lock is held too long, or the participant is in a session that is
            still running (or runs on another host).
        """
        with self.lock():
            pid = self.next_id() if participant == "new" else check_participant_id(participant)
            self.check_active(pid)
            path = self._active(pid)
            if path.exists() and self._claim_alive(path):
                claim = read_claim(path)
                if claim.state in ("stale", "damaged"):
                    raise BusyError(f"participant {pid} has a {claim.what}; if no session of {pid} runs, release it "
                                    f"with 'affectlab participant unlock {pid} --data {self.data_dir}'")
                raise BusyError(f"participant {pid} is {claim.what}; finish or stop that session first")
            replace_file(path, json.dumps({"process": os.getpid(), "host": socket.gethostname(),
                                           "since": now_iso()}) + "\n")
            return pid

    def release(self, pid: str) -> None:
        """End a session's claim on ``pid`` (nothing happens if there is none).

        Parameters
        ----------
        %(pid)s
        """
        try:
            self._active(pid).unlink()
        except FileNotFoundError:
            pass

    @staticmethod
    def _claim_alive(path: Path) -> bool:
        # another machine's claim, even a stale one, is released only by 'participant unlock'
        return read_claim(path).state != "stopped"

    def claims(self) -> dict:
        """Participant id -> :class:`Claim` of every session claim in the private folder."""
        return {p.stem: read_claim(p) for p in sorted((self.private_dir / "active").glob("*.json"))}

    def unlock(self, pid: str) -> Claim:
        """Release the claim on ``pid`` left by a session that no longer runs: a stopped
        one on this host, a stale one of another host (older than
        :data:`STALE_CLAIM_HOURS`) or a damaged file. Under the study lock.

        Parameters
        ----------
        %(pid)s

        Returns
        -------
        Claim
            The claim released.

        Raises
        ------
        ParameterError
            If the id is not valid or has no claim.
        BusyError
            If the claim's session runs on this host, or is on another host and younger
            than :data:`STALE_CLAIM_HOURS`.
        """
        check_participant_id(pid)
        with self.lock():
            path = self._active(pid)
            if not path.exists():
                raise ParameterError(f"participant {pid} has no session claim in {path.parent}; nothing to unlock")
            claim = read_claim(path)
            if claim.state == "running":
                raise BusyError(f"participant {pid} is in a session that is running on this host (process "
                                f"{claim.process}, since {claim.since}); it is not unlocked")
            if claim.state == "remote":
                raise BusyError(f"participant {pid} is in a session on {claim.host} (process {claim.process}, "
                                f"since {claim.since}) that may still run; a claim of another host is released "
                                f"only after {STALE_CLAIM_HOURS:g} h")
            self.release(pid)
            return claim

    # -- consent -------------------------------------------------------------------
    def record_consent(self, pid: str, form, *, experimenter: str, age: int, gender: str, identity: dict) -> None:
        """Store an agreement under the study lock: identity (encrypted, an entry even when
        every field is empty, so identities and consents agree in count), the
        ``participants.tsv`` row (age and gender, the only personal facts in the data) and
        the consent record. A failure part-way undoes what was done.

        Parameters
        ----------
        pid : str
            The participant id.
        form : ConsentForm
            The form agreed to; its file name and version are recorded.
        experimenter : str
            Who took the consent.
        age : int or str
            Years, 5 to 120.
        gender : str
            One of :data:`GENDERS`.
        identity : dict
            Identifying fields (see :meth:`consent.identity.IdentityStore.add`).

        Raises
        ------
        ParameterError
            If the id, age or gender is not allowed.
        WithdrawnError
            If the participant has withdrawn.
        BusyError
            If the study lock is not free.
        IdentityStoreError
            If an identity field is not allowed or the store cannot be used.
        StorageError
            If a file cannot be written.
        """
        check_participant_id(pid)
        age, gender = check_age(age), check_gender(gender)
        with self.lock():
            self.check_active(pid)
            self.ensure_dataset()
            new_participant = pid not in {r["participant_id"] for r in self.participants()}
            had_identity = pid in self.identities.load()
            self.identities.add(pid, identity, keep_empty=True)
            try:
                if new_participant:
                    append_line(self.participants_tsv, f"sub-{pid}\t{age}\t{gender}", mode=0o644)
                append_line(self.consent_log, json.dumps({
                    "participant_id": pid, "decision": "agreed", "form": form.path.name,
                    "form_version": form.version, "time": now_iso(), "experimenter": experimenter}))
            except Exception:
                if not had_identity:
                    self.identities.remove(pid)
                if new_participant:
                    self._drop_participant_row(pid)
                raise

    def record_refusal(self) -> None:
        """A refusal keeps nothing but its time."""
        append_line(self.consent_log, json.dumps({"decision": "refused", "time": now_iso()}))

    def consent_records(self) -> list[dict]:
        return read_jsonl(self.consent_log)

    def has_consented(self, pid: str) -> bool:
        """Whether the consent records hold an agreement of ``pid``.

        Parameters
        ----------
        %(pid)s

        Returns
        -------
        bool
        """
        return any(r.get("participant_id") == pid and r.get("decision") == "agreed" for r in self.consent_records())

    def _drop_participant_row(self, pid: str) -> None:
        rows = self.participants()
        kept = [r for r in rows if r["participant_id"] != pid]
        if len(kept) != len(rows):
            replace_file(self.participants_tsv, PARTICIPANTS_HEADER + "\n" + "".join(
                f"sub-{r['participant_id']}\t{r.get('age', 'n/a')}\t{r.get('gender', 'n/a')}\n" for r in kept),
                mode=0o644)

    # -- withdrawal ----------------------------------------------------------------
    def withdraw(self, pid: str) -> dict:
        """Withdraw ``pid`` completely, or change nothing.

        The key is checked and the identity store decrypted before anything is deleted;
        a ``pending`` tombstone is written first, so the id is never handed out again and
        its data never analysed even if this is interrupted; a retry finishes the job.
        Deletes the data files, the ``participants.tsv`` row, the consent records and the
        identity entry; the tombstone keeps only the id and the time. Returns what was
        removed.

        Parameters
        ----------
        %(pid)s

        Returns
        -------
        dict
            ``files`` (data files deleted), ``consent_records`` (records deleted),
            ``identity`` (whether an identity entry was deleted). The outputs that still
            include the participant are :func:`consent.outputs.outputs_including`'s.

        Raises
        ------
        ParameterError
            If the id is not valid or no such participant is in the study.
        WithdrawnError
            If the withdrawal is already complete.
        BusyError
            If the study lock is not free or the participant is in a running session.
        IdentityStoreError
            If the key is missing or the store does not decrypt (before anything is deleted).
        """
        check_participant_id(pid)
        with self.lock():
            self.identities.check_key()       # a missing or wrong key stops here, before any deletion
            state = self.withdrawals().get(pid)
            if state and state[1] == "complete":
                raise WithdrawnError(f"participant {pid} has already withdrawn ({state[0]})")
            if state is None:
                if pid not in self.known_ids() - {p.stem for p in (self.private_dir / "active").glob("*.json")}:
                    raise ParameterError(f"no participant {pid} in {self.data_dir}")
                if self._active(pid).exists() and self._claim_alive(self._active(pid)):
                    raise BusyError(f"participant {pid} is in a session now; stop it before withdrawing")
                self._tombstone(pid, "pending")
            removed = self._delete_everything_of(pid)
            self._tombstone(pid, "complete")
            self.release(pid)
        return removed

    def _tombstone(self, pid: str, status: str) -> None:
        self.ensure_dataset()
        if not self.tombstones.exists():
            append_line(self.tombstones, TOMBSTONE_HEADER, mode=0o644)
        append_line(self.tombstones, f"sub-{pid}\t{now_iso()}\t{status}", mode=0o644)

    def _delete_everything_of(self, pid: str) -> dict:
        removed = {"files": 0, "consent_records": 0, "identity": False}
        folder = self.data_dir / f"sub-{pid}"
        if folder.exists():
            removed["files"] = sum(1 for p in folder.rglob("*") if p.is_file())
            shutil.rmtree(folder)
        self._drop_participant_row(pid)
        records = self.consent_records()
        others = [r for r in records if r.get("participant_id") != pid]
        removed["consent_records"] = len(records) - len(others)
        if removed["consent_records"]:
            replace_file(self.consent_log, "".join(json.dumps(r) + "\n" for r in others))
        removed["identity"] = self.identities.remove(pid)
        return removed

    # -- reading ----------------------------------------------------------------------
    def contact(self, pid: str, *, who: str) -> dict:
        """One participant's identity for the researcher (compensation, follow-up); the
        access (id, time, who; no identity) is appended to the access log first.

        Parameters
        ----------
        %(pid)s
        who : str
            The person looking, for the access log.

        Returns
        -------
        dict
            The identifying fields held.

        Raises
        ------
        ParameterError
            If the id is not valid or not a participant of the study.
        WithdrawnError
            If the participant has withdrawn.
        IdentityStoreError
            If the store or its key cannot be used.
        """
        check_participant_id(pid)
        self.check_active(pid)
        if pid not in {r["participant_id"] for r in self.participants()}:
            raise ParameterError(f"no participant {pid} in {self.data_dir}")
        self.identities.check_key()
        append_line(self.access_log, json.dumps({"participant_id": pid, "time": now_iso(), "who": who,
                                                 "action": "contact"}))
        return self.identities.get(pid)

    def status(self) -> list[dict]:
        """Ids with their status, sessions, whether their data are simulated or real, and a
        note (a session stopped part-way, a session claim); never names.

        Returns
        -------
        list of dict
            ``participant_id``; ``status``: ``active``, ``incomplete`` (a session was
            started and never finished), ``in session`` (a claim whose session may run),
            ``claimed`` (a claim but no consent yet), ``withdrawn TIME`` or ``withdrawal
            pending since TIME``; ``sessions`` (count); ``data``: ``real``,
            ``simulated`` or ``-`` (no session); ``note``.
        """
        from .provenance import session_records

        claims, gone = self.claims(), self.withdrawals()
        known = [r["participant_id"] for r in self.participants()]
        out = []
        for pid in known + sorted(set(claims) - set(known) - set(gone)):
            records, claim = session_records(self.data_dir, pid), claims.get(pid)
            running = claim is not None and claim.state in ("running", "remote")
            stopped = [] if running else [r for r in records if r.completed is False]
            notes = [f"session {r.session} stopped after {r.rows}" + (f" of {r.planned}" if r.planned else "")
                     + " answers; resume it with --resume" for r in stopped] + ([claim.describe()] if claim else [])
            status = ("in session" if running else "incomplete" if stopped else
                      "active" if pid in known else "claimed")
            kinds = {"simulated" if r.simulated else "real" for r in records}
            out.append({"participant_id": pid, "status": status, "sessions": len(records),
                        "data": " and ".join(sorted(kinds)) or "-", "note": "; ".join(notes)})
        for pid, (time, status) in gone.items():
            label = f"withdrawn {time}" if status == "complete" else f"withdrawal pending since {time}"
            out.append({"participant_id": pid, "status": label, "sessions": 0, "data": "-", "note": ""})
        return out


def check_age(age) -> int:
    """Age in whole years, 5 to 120.

    Parameters
    ----------
    age : int or str
        A whole number, or text holding one.

    Returns
    -------
    int

    Raises
    ------
    ParameterError
        If ``age`` is a bool, not a whole number, or out of range.

    Examples
    --------
    >>> check_age(" 27 ")
    27
    """
    if isinstance(age, bool):
        raise ParameterError(f"age must be a whole number of years from 5 to 120; got {age!r}")
    try:
        value = int(str(age).strip())
    except ValueError:
        raise ParameterError(f"age must be a whole number of years from 5 to 120; got {str(age)[:40]!r}") from None
    if not 5 <= value <= 120:
        raise ParameterError(f"age must be a whole number of years from 5 to 120; got {age!r}")
    return value


def check_gender(gender) -> str:
    """``gender`` if it is one of :data:`GENDERS`.

    Parameters
    ----------
    gender : str
        The gender a participant or an operator gave.

    Returns
    -------
    str

    Raises
    ------
    ParameterError
        If it is not one of them.
    """
    if gender not in GENDERS:
        raise ParameterError(f"gender must be one of {', '.join(map(repr, GENDERS))}; got {str(gender)[:40]!r}")
    return gender
