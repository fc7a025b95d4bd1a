"""``affectlab online import RESULTS -o DATA --study SITE``: the results of a site that ran
without a server (``online build --platform jatos|static``) into the study's BIDS data
folder, as ``affectlab online serve`` would have written them.

RESULTS is what the page saved, one JSON record per save (``affectlab-online-record/1``:
``consent``, then each ``trial``, then ``finish``; see ``studies/online/web/transport.js``),
in any of the files the platforms give:

* JATOS's results as text (the component results' data one after another: the page
  appends one JSON line per record with ``jatos.appendResultData``);
* JATOS's results archive (``.jrzip``/``.zip``: every ``.../data.txt`` in it is read);
* the static site's download (``<study>-<participant>-<run>.jsonl``), or the lines a
  ``post_url`` collected.

Every record is checked before anything is written: its schema (unknown keys refused),
the site it came from (``site`` must be the build's: ``SITE/public/platform.json``), the
consent (the study's consent form version, the browser rules, the platform id's form:
:mod:`studies.online.participants`), each trial's row against its planned trial exactly as
the server checks a post (:func:`studies.online.rows.lab_row`). A file that fails any check
is refused in one line naming the file, the line (and archive member) and the key;
nothing is written.

Each slot's participant is the slot's id (:mod:`studies.online.serverless`: the plan the
page ran is that id's); the platform id goes to the identity store with the consent, as
the server's :func:`studies.online.participants.enrol` keeps it (a keyed hash finds it
again). The rows are written by the lab's :class:`studies.datafiles.SessionWriter` with
the header the server writes, its ``online.server`` saying ``affectlab online import``;
``confirmed_utc`` is the browser's clock when the page saved the trial (no server saw it
arrive). Importing is idempotent: a trial already stored with the same answer is skipped
(a second import of the same file adds nothing and says so); with another answer the file
is refused. A session is marked completed when a ``finish`` record came and every planned
trial is stored.
"""
from __future__ import annotations

import json
import re
import zipfile
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictInt, StrictStr, ValidationError

from motion_core.errors import AffectlabError, ParameterError

from .rows import PostedRow, one_line
from .serverless import MAX_SLOTS, slot_ids
from .server import Consent

RECORD = "affectlab-online-record/1"
MAX_FILE = 256 * 1024 * 1024
"""The largest results file read (a session of 500 trials is about 300 KB)."""


class _Record(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    format: Literal["affectlab-online-record/1"]
    site: Annotated[StrictStr, Field(pattern=r"^[0-9a-f]{32}$")]
    slot: Annotated[StrictInt, Field(ge=1, le=MAX_SLOTS)]
    run: Annotated[StrictStr, Field(pattern=r"^[0-9a-f]{32}$")]
    attempt: Annotated[StrictInt, Field(ge=1, le=1000)]
    saved_utc: Annotated[StrictStr, Field(pattern=r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(\.\d{1,6})?Z$")]


class ConsentRecord(_Record, Consent):
    """The consent the page recorded (``POST /api/consent``'s body, without the tab)."""

    kind: Literal["consent"]
    consent_form_version: Annotated[StrictStr, Field(max_length=100)]


class TrialRecord(_Record):
    """One trial's row (``POST /api/trial``'s ``row``)."""

    kind: Literal["trial"]
    trial_index: Annotated[StrictInt, Field(ge=0, le=100000)]
    row: PostedRow


class FinishRecord(_Record):
    """The end of the session (every trial saved)."""

    kind: Literal["finish"]
    trials: Annotated[StrictInt, Field(ge=0, le=100000)]


KINDS = {"consent": ConsentRecord, "trial": TrialRecord, "finish": FinishRecord}


class PlatformInfo(BaseModel):
    """``SITE/public/platform.json`` as the import reads it."""

    model_config = ConfigDict(extra="ignore")
    format: Literal["affectlab-platform/1"]
    platform: Literal["jatos", "static"]
    site: Annotated[StrictStr, Field(pattern=r"^[0-9a-f]{32}$")]
    slots: Annotated[StrictInt, Field(ge=1, le=MAX_SLOTS)]


# -- reading ----------------------------------------------------------------------------------
def _refuse_constant(name):
    raise ValueError(f"{name} is not a number JSON allows")


def _values(text: str, where: str):
    """(where, line, value) of every JSON value in ``text``, one after another."""
    decoder = json.JSONDecoder(parse_constant=_refuse_constant)
    pos, n = 0, len(text)
    while True:
        while pos < n and text[pos] in " \t\r\n":
            pos += 1
        if pos >= n:
            return
        line = text.count("\n", 0, pos) + 1
        try:
            value, pos = decoder.raw_decode(text, pos)
        except ValueError as exc:
            msg = exc.msg if isinstance(exc, json.JSONDecodeError) else str(exc)
            raise ParameterError(f"{where}:{line}: not a JSON record ({msg}); the file is damaged or not "
                                 f"affectlab results") from None
        yield line, value


def _texts(path: Path):
    """(where, text) of each part of the results file: the file, or each ``data.txt`` of a
    JATOS results archive."""
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise ParameterError(f"RESULTS {path}: cannot be read ({exc.strerror})") from None
    if not path.is_file():
        raise ParameterError(f"RESULTS {path}: is not a file; give the results file JATOS exported or the "
                             f"static site's download")
    if size > MAX_FILE:
        raise ParameterError(f"RESULTS {path}: {size} bytes; at most {MAX_FILE} are read")
    if zipfile.is_zipfile(path):
        with zipfile.ZipFile(path) as z:
            members = [i for i in z.infolist() if i.filename.endswith("data.txt") and not i.is_dir()]
            if not members:
                raise ParameterError(f"RESULTS {path}: an archive without any data.txt (not JATOS results)")
            natural = [(tuple(int(n) for n in re.findall(r"\d+", i.filename)), i.filename, i) for i in members]
            for _, _, info in sorted(natural, key=lambda x: x[:2]):     # comp-result_9 before comp-result_10
                if info.file_size > MAX_FILE:
                    raise ParameterError(f"{path}:{info.filename}: {info.file_size} bytes; at most {MAX_FILE}")
                yield f"{path}:{info.filename}", _decode(z.read(info), f"{path}:{info.filename}")
        return
    yield str(path), _decode(path.read_bytes(), str(path))


def _decode(data: bytes, where: str) -> str:
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise ParameterError(f"{where}:{line}: not UTF-8 text (byte {exc.start}); the file is damaged") from None


def read_records(path) -> list:
    """Every record of a results file, checked against its schema: ``(where, record)``.

    Parameters
    ----------
    path : str or Path
        The results file (see the module docstring).

    Raises
    ------
    ParameterError
        The first record that is not JSON or not of the schema, naming the file and line.
    """
    out = []
    for where, text in _texts(Path(path)):
        for line, value in _values(text, where):
            kind = value.get("kind") if isinstance(value, dict) else None
            model = KINDS.get(kind) if isinstance(kind, str) else None
            if model is None:
                raise ParameterError(f"{where}:{line}: kind: must be one of {', '.join(KINDS)}; got "
                                     f"{str(kind)[:30]!r} (not an affectlab record)")
            try:
                out.append((f"{where}:{line}", model.model_validate(value)))
            except ValidationError as exc:
                raise ParameterError(f"{where}:{line}: {one_line(exc)}") from None
    if not out:
        raise ParameterError(f"RESULTS {path}: holds no record (an empty export?)")
    return out


# -- checking -----------------------------------------------------------------------------------
@dataclass
class Slot:
    """One participant slot's records and what importing them writes."""

    slot: int
    pid: str
    consent: tuple                       # (where, ConsentRecord): the first
    trials: list = field(default_factory=list)
    finished: bool = False
    new_participant: bool = False
    tsv: Path | None = None
    sidecar: Path | None = None
    rows: list = field(default_factory=list)       # stored rows (as read back)
    new_rows: list = field(default_factory=list)   # rows to write
    duplicates: int = 0
    complete: bool = False
    skipped: str | None = None


def _utc(saved: str) -> str:
    """The page's ISO time as the lab writes times (:func:`consent.registry.now_iso`)."""
    when = datetime.strptime(saved[:19], "%Y-%m-%dT%H:%M:%S").replace(tzinfo=timezone.utc)
    ms = int((saved[20:-1] + "000")[:3]) if "." in saved else 0
    return when.replace(microsecond=ms * 1000).isoformat(timespec="milliseconds")


def _group(records, conf: PlatformInfo, study, results) -> dict:
    ids = slot_ids(study, conf.slots)
    slots, runs = {}, {}
    for where, rec in records:
        if rec.site != conf.site:
            raise ParameterError(f"{where}: site: these results come from another build of the site ({rec.site}); "
                                 f"this site is {conf.site}: give the --study site that was deployed")
        if rec.slot > len(ids):
            raise ParameterError(f"{where}: slot: must be 1 to {len(ids)} (the site's participant slots); got "
                                 f"{rec.slot}")
        if isinstance(rec, ConsentRecord):
            s = slots.setdefault(rec.slot, Slot(rec.slot, ids[rec.slot - 1], (where, rec)))
            first = s.consent[1]
            if (first.platform, first.platform_id) != (rec.platform, rec.platform_id):
                raise ParameterError(f"{where}: slot {rec.slot}: was run by two participants (two platform ids, the "
                                     f"first at {s.consent[0]}); each needs a slot of their own: give each a "
                                     f"different n=, or build the site with more --slots")
            runs[rec.run] = rec.slot
    # a reloaded JATOS component starts a new component result: its records may come before the consent's
    for where, rec in records:
        if isinstance(rec, ConsentRecord):
            continue
        if runs.get(rec.run) != rec.slot:
            raise ParameterError(f"{where}: run: a {rec.kind} record of a run whose consent is not in {results}; "
                                 f"the file is incomplete or was edited")
        if isinstance(rec, TrialRecord):
            slots[rec.slot].trials.append((where, rec))
        else:
            slots[rec.slot].finished = True
    return slots


def _check_slot(online, s: Slot, key) -> None:
    """The slot's participant, consent and rows checked (nothing written); fills ``s``."""
    from consent.provenance import COMPLETED_KEY, session_info
    from consent.registry import WithdrawnError

    from ..config import check_participant_allowed
    from ..counterbalance import assign
    from ..datafiles import _cell, read_rows, session_paths
    from ..session.items import ItemState
    from ..session.trials import ItemTrial
    from . import plan as plans
    from .participants import check_platform, find_participant, platform_hash
    from .rows import lab_row, same_answer

    study, registry = online.study, online.registry
    where, c = s.consent
    try:
        check_platform(c.platform, c.platform_id, c.study_id, c.session_id)
        check_participant_allowed(study, s.pid)
        online._check_browser(c.browser)
    except AffectlabError as exc:
        raise ParameterError(f"{where}: {exc}") from None
    if c.consent_form_version != online.form.version:
        raise ParameterError(f"{where}: consent_form_version: the study's form is {online.form.version}; got "
                             f"{c.consent_form_version!r} (results of another version of the study)")
    owner = find_participant(registry, platform_hash(key, c.platform, c.platform_id)) if key else None
    if owner is not None and owner != s.pid:
        raise ParameterError(f"{where}: slot {s.slot}: this platform id is participant {owner} already (another "
                             f"slot); one participant takes one slot")
    if owner is None and s.pid in registry.known_ids():
        raise ParameterError(f"{where}: slot {s.slot}: participant {s.pid} is another participant's already (a lab "
                             f"session, a served one or another platform id); build the site with slots for new "
                             f"ids only")
    try:
        registry.check_active(s.pid)
    except WithdrawnError as exc:
        s.skipped = str(exc)
        return
    s.new_participant = owner is None
    s.tsv, s.sidecar = session_paths(registry.data_dir, s.pid, 1, study.name)
    s.rows = read_rows(s.tsv) if s.tsv.exists() else []
    completed = bool(s.tsv.exists() and session_info(s.sidecar).get(COMPLETED_KEY))
    balance = assign(study, s.pid)
    for where, rec in sorted(s.trials, key=lambda x: x[1].attempt):
        trials = {t.trial_index: t for t in plans.planned_trials(study, s.pid, 1, s.rows)}
        trial = trials.get(rec.trial_index)
        if trial is None:
            raise ParameterError(f"{where}: trial_index: {rec.trial_index} is not in participant {s.pid}'s plan (0 "
                                 f"to {max(trials)})")
        earlier = [r for r in s.rows if int(r["trial_index"]) != rec.trial_index]
        loop = None if isinstance(trial, ItemTrial) else online.facts[str(trial.stimulus.file)]["duration_s"]
        try:
            row = lab_row(study, trial, rec.row, pid=s.pid, session=1, attempt=rec.attempt, balance=balance,
                          state=ItemState.from_rows(earlier), received_utc=_utc(rec.saved_utc), loop_s=loop)
        except AffectlabError as exc:
            raise ParameterError(f"{where}: {exc}") from None
        stored = {int(r["trial_index"]): r for r in s.rows}
        if rec.trial_index in stored:
            if not same_answer(stored[rec.trial_index], row):
                raise ParameterError(f"{where}: trial {rec.trial_index} of {s.pid} is stored with another answer; "
                                     f"the results were edited, or are of another run (nothing is changed)")
            s.duplicates += 1
            continue
        if completed:
            raise ParameterError(f"{where}: {s.pid}'s session is complete; a new trial is not added to it")
        s.new_rows.append(row)
        s.rows.append({k: _cell(row.get(k, "n/a")) for k in row})
    state, done = ItemState.from_rows(s.rows), {int(r["trial_index"]) for r in s.rows}
    missing = [t for t in plans.planned_trials(study, s.pid, 1, s.rows) if t.trial_index not in done
               and not (isinstance(t, ItemTrial) and not state.asked(t.item))]
    s.complete = s.finished and not missing and not completed


# -- writing ------------------------------------------------------------------------------------
def _enrol(online, s: Slot, key: bytes) -> None:
    """Record the consent of a new slot participant under the slot's id (the server's
    :func:`~studies.online.participants.enrol` takes the next free id; here the plan the page
    ran fixed it)."""
    from .participants import platform_hash

    registry, (_, c) = online.registry, s.consent
    with registry.lock():
        pid = registry.claim(s.pid)
        try:
            fields = c.fields.model_dump(exclude={"gender", "age"}, exclude_none=True)
            identity = {**{k: str(v)[:200] for k, v in fields.items() if v not in (None, "")},
                        "platform": c.platform, "platform_id": c.platform_id, "platform_study_id": c.study_id,
                        "platform_session_id": c.session_id,
                        "platform_hash": platform_hash(key, c.platform, c.platform_id)}
            registry.record_consent(pid, online.form, experimenter=f"online ({c.platform}, imported)",
                                    age=c.fields.age, gender=c.fields.gender, identity=identity)
        finally:
            registry.release(pid)


def _write(online, s: Slot, platform: str) -> None:
    from consent.provenance import mark_completed
    from consent.registry import now_iso

    from ..datafiles import SessionWriter
    from .server import ConsentRequest

    if s.tsv.exists():
        writer = SessionWriter.reopen(s.tsv)
    else:
        c = s.consent[1]
        body = ConsentRequest(platform=c.platform, platform_id=c.platform_id, study_id=c.study_id,
                              session_id=c.session_id, agreed=True, fields=c.fields, browser=c.browser)
        header = online._header(s.pid, 1, body)
        header["started_utc"] = _utc(c.saved_utc)
        header["online"]["server"] = f"affectlab online import ({platform})"
        header["clock"]["confirmed_utc"] = ("the browser's clock when the page saved the trial (the site ran "
                                            "without a server)")
        writer = SessionWriter.create(s.tsv, s.sidecar, header)
    try:
        for row in s.new_rows:
            writer.write_row(row)
    finally:
        writer.close()
    if s.complete:
        mark_completed(s.sidecar, now_iso())


class _ServerLock:
    """The lock ``affectlab online serve`` holds on its data folder (``PRIVATE/online.lock``)."""

    def __init__(self, registry, data):
        self.registry, self.data, self.lock = registry, data, None

    def acquire(self) -> None:
        from filelock import FileLock, Timeout

        if self.lock is not None:
            return
        lock = FileLock(str(self.registry.private_dir / "online.lock"), mode=0o600)
        try:
            lock.acquire(timeout=0)
        except Timeout:
            raise ParameterError(f"-o {self.data}: is served by 'affectlab online serve' now; stop it, then "
                                 f"import") from None
        self.lock = lock

    def release(self) -> None:
        if self.lock is not None:
            self.lock.release()
            self.lock = None


def import_results(results, data, site, private=None, key_file=None) -> str:
    """Import a results file into ``data`` (see the module docstring); returns the summary line.

    Parameters
    ----------
    results : str or Path
        The results file (JATOS's text export or results archive, or the static site's
        download).
    data : str or Path
        The study's BIDS data folder (created when new).
    site : str or Path
        The site folder ``online build --platform jatos|static`` wrote (its ``study/`` and
        ``public/platform.json``).
    private : str or Path, optional
        Consent records and the identity store; ``DATA.private`` by default.
    key_file : str or Path, optional
        The identity store's key.

    Raises
    ------
    ParameterError
        A damaged or hostile file, a record of another site, a slot taken by someone
        else, ... (one line naming the file and line); nothing is written.
    """
    from .participants import hash_key
    from .server import OnlineStudy

    site, results = Path(site), Path(results)
    conf_path = site / "public" / "platform.json"
    try:
        conf = PlatformInfo.model_validate_json(conf_path.read_bytes())
    except FileNotFoundError:
        raise ParameterError(f"--study {site}: has no public/platform.json; give the site 'affectlab online build "
                             f"--platform jatos' or '--platform static' wrote") from None
    except ValidationError as exc:
        raise ParameterError(f"{conf_path}: {one_line(exc)}") from None
    records = read_records(results)
    online = OnlineStudy(site, data, private, key_file)
    slots = _group(records, conf, online.study, results)
    if not slots:
        raise ParameterError(f"RESULTS {results}: holds no consent record (no session began)")
    identities = online.registry.identities
    lock = _ServerLock(online.registry, data)
    if online.registry.private_dir.is_dir():
        lock.acquire()              # no server writes while the records are checked against the files
    try:
        key = hash_key(identities) if identities.path.exists() else None   # no store yet: everyone is new
        for s in slots.values():
            _check_slot(online, s, key)
        todo = [s for s in slots.values() if not s.skipped and (s.new_rows or s.new_participant or s.complete)]
        if todo:
            online.registry.ensure_private()
            lock.acquire()
            key = key or hash_key(identities)
            for s in todo:
                if s.new_participant:
                    _enrol(online, s, key)
                _write(online, s, conf.platform)
    finally:
        lock.release()
    added = sum(len(s.new_rows) for s in slots.values())
    dups = sum(s.duplicates for s in slots.values())
    skipped = [f"{s.pid} skipped: {s.skipped}" for s in slots.values() if s.skipped]
    who = ", ".join(s.pid for s in slots.values() if not s.skipped)
    if not todo:
        line = f"nothing new in {results}: its {dups} trial(s) of {who or 'no participant'} are stored already"
    else:
        done = [s.pid for s in todo if s.complete]
        line = (f"imported {added} trial(s) of {who} from {results} into {data}"
                + (f" ({dups} stored already)" if dups else "")
                + (f"; completed: {', '.join(done)}" if done else ""))
    return "; ".join([line, *skipped])
