"""A study's BIDS data folder, each of its files read once.

Following one ``analyze`` through the readers of :mod:`analysis.sessions`,
:mod:`consent.registry` and :mod:`consent.provenance` used to read the tombstones three
times and every session file two or three times (the long rows, the simulated flags, the
display timing, the study type, the header descriptions, each on its own).
:class:`DataFolder` reads each file at most once, when it is first asked for (every
property is cached), and gives every analysis, export and report the same facts: the
long rows (withdrawn participants refused), ``participants.tsv``, the withdrawn ids, the
simulated flags, the display timing and the session headers' descriptions. The rules
stay where they were (:func:`consent.provenance.session_record`,
:func:`analysis.sessions.session_table`, :func:`consent.registry.read_tombstones`); this
object only keeps what they read. It holds a snapshot: make a new one after the folder
changed.
"""
from __future__ import annotations

import csv
import io
import json
from functools import cached_property
from pathlib import Path

import pandas as pd

from analysis.display_timing import TIMING_COLUMNS, session_timing
from consent.provenance import dataset_named_simulated, session_folders, session_info_of, session_record
from consent.registry import WithdrawnError, withdrawn_ids
from motion_core.errors import DataFileError
from motion_core.infrastructure.storage import complete_lines, read_text
from motion_core.infrastructure.docs import fill_doc

#: columns holding answers and the labels they set, read as text exactly as written
ANSWER_COLUMNS = ("response", "response_key", "text_answer", "group")
#: question types whose answer is typed text (``text_answer``)
TYPED_ITEMS = ("item_text", "item_free_text")
SESSION_FILES = "sub-*/ses-*/beh/*_beh.tsv"
SIDECARS = "sub-*/ses-*/beh/*_beh.json"


class DataFolder:
    """One study's BIDS data folder, read lazily and once.

    Parameters
    ----------
    path : str or Path
        The data folder (``sub-*/ses-*/beh/*_beh.tsv`` and their ``*_beh.json`` sidecars,
        ``participants.tsv``, ``withdrawn.tsv``, ``dataset_description.json``).

    Notes
    -----
    Every property reads its files the first time it is asked and keeps the answer, so an
    analysis, its report and its export may ask as often as they like. Errors are those
    of the readers it replaces: :class:`~consent.registry.WithdrawnError` for the session
    file of a withdrawn participant, :class:`~motion_core.errors.DataFileError` naming an
    unreadable file.

    Examples
    --------
    >>> folder = DataFolder("no/such/folder")
    >>> folder.trials.empty, folder.withdrawn, folder.simulated
    (True, frozenset(), frozenset())
    """

    def __init__(self, path):
        self.path = Path(path)
        self._given = str(path)   # named in messages as the user gave it
        self._texts: dict = {}
        self._headers: dict = {}

    def __repr__(self) -> str:
        return f"DataFolder({self._given!r})"

    def __str__(self) -> str:
        return self._given

    @classmethod
    def of(cls, data) -> "DataFolder":
        """``data`` itself when it is a :class:`DataFolder`, else the folder at that path.

        Parameters
        ----------
        data : DataFolder or str or Path
            A data folder already read, or the path of one.
        """
        return data if isinstance(data, DataFolder) else cls(data)

    # -- the files, each read once ---------------------------------------------------------
    def session_text(self, tsv) -> str:
        """The complete lines of one session file (a torn last line left out), read once.

        Parameters
        ----------
        tsv : str or Path
            A session file (``sub-*/ses-*/beh/*_beh.tsv``) of the folder.
        """
        tsv = Path(tsv)
        if tsv not in self._texts:
            self._texts[tsv] = complete_lines(read_text(tsv))
        return self._texts[tsv]

    def session_header(self, sidecar, *, strict: bool = False) -> dict:
        """The ``SessionInfo`` of one sidecar, read once (as
        :func:`consent.provenance.session_info`: ``{}`` for an unreadable sidecar unless
        ``strict``, which raises naming it).

        Parameters
        ----------
        sidecar : str or Path
            A session's JSON sidecar.
        strict : bool, default False
            Raise for an unreadable sidecar (naming it) instead of giving ``{}``.
        """
        sidecar = Path(sidecar)
        if sidecar not in self._headers:
            try:
                self._headers[sidecar] = session_info_of(json.loads(read_text(sidecar)))
            except (OSError, ValueError) as exc:
                self._headers[sidecar] = exc
        got = self._headers[sidecar]
        if not isinstance(got, Exception):
            return got
        if not strict:
            return {}
        if isinstance(got, (OSError, DataFileError)):
            raise got
        raise DataFileError(f"not valid JSON: {got}", sidecar) from None

    @cached_property
    def session_files(self) -> list[Path]:
        """Every session data file (``sub-*/ses-*/beh/*_beh.tsv``), in order."""
        return sorted(self.path.glob(SESSION_FILES))

    @cached_property
    def sidecars(self) -> list[Path]:
        """Every session sidecar (``sub-*/ses-*/beh/*_beh.json``), in order."""
        return sorted(self.path.glob(SIDECARS))

    @cached_property
    def withdrawn(self) -> frozenset:
        """Bare ids withdrawn from the dataset (``withdrawn.tsv``: finished or pending)."""
        return frozenset(withdrawn_ids(self.path))

    @cached_property
    def participants(self) -> pd.DataFrame:
        """``participants.tsv`` as :func:`analysis.sessions.read_participants` gives it."""
        return read_participants(self.path)

    @cached_property
    def named_simulated(self) -> bool:
        """``dataset_description.json`` names the dataset SYNTHETIC
        (:func:`consent.provenance.dataset_named_simulated`)."""
        return dataset_named_simulated(self.path)

    # -- the long rows -----------------------------------------------------------------------
    @fill_doc
    def session_rows(self, *, task: str | None = None, practice: bool = False,
                     timed_out: bool = False) -> pd.DataFrame:
        """All trials of all sessions, one row per trial, as
        :func:`analysis.sessions.load_sessions` describes them (of ``task`` only when
        given; practice trials only with ``practice``, timed-out ones only with
        ``timed_out``).

        Parameters
        ----------
        %(task_practice)s
        """
        frames = []
        for tsv in self.session_files:
            if task and not tsv.name.endswith(f"_task-{task}_beh.tsv"):
                continue
            pid = tsv.parts[-4][4:]
            if pid in self.withdrawn:
                raise WithdrawnError(f"{tsv}: participant {pid} has withdrawn; their data must not be analysed "
                                     f"(run 'affectlab participant withdraw {pid}' again to delete it)")
            frames.append(session_table(tsv, self.session_text(tsv)))
        if not frames:
            return pd.DataFrame()
        trials = pd.concat(frames, ignore_index=True)
        if not practice and "practice" in trials.columns:   # practice trials are never analysed
            trials = trials[trials["practice"].astype(str).str.lower() != "true"].reset_index(drop=True)
        if not timed_out and "timed_out" in trials.columns:   # no answer by the deadline: nothing to analyse
            trials = trials[trials["timed_out"].astype(str).str.lower() != "true"].reset_index(drop=True)
        return trials

    @cached_property
    def trials(self) -> pd.DataFrame:
        """:meth:`session_rows` of every task without practice trials (an empty table when
        there are no session files); the answers every analysis reads."""
        return self.session_rows()

    # -- who is simulated --------------------------------------------------------------------
    @cached_property
    def records(self) -> list:
        """A :class:`consent.provenance.SessionRecord` per session folder, in order."""
        out = []
        for folder in session_folders(self.path):
            sidecars = sorted(folder.glob("beh/*_beh.json"))
            tsvs = sorted(folder.glob("beh/*_beh.tsv"))
            info = self.session_header(sidecars[0]) if sidecars else {}
            try:
                text = self.session_text(tsvs[0]) if tsvs else ""
            except (OSError, DataFileError):
                text = ""
            out.append(session_record(folder, info, text, named=self.named_simulated))
        return out

    @cached_property
    def simulated(self) -> frozenset:
        """Ids of the participants whose sessions are simulated
        (:func:`consent.provenance.simulated_participants`)."""
        return frozenset(r.participant_id for r in self.records if r.simulated)

    @cached_property
    def piloted(self) -> frozenset:
        """Ids of the participants with a session the autopilot answered (a pilot's session:
        real windows, no person's answers; :class:`consent.provenance.SessionRecord`)."""
        return frozenset(r.participant_id for r in self.records if r.piloted)

    @cached_property
    def synthetic_participants(self) -> dict:
        """Participant id -> True when their sessions are simulated, else False (every
        participant with a session), read by :func:`consent.provenance.session_record`:
        who is simulated, per participant rather than per folder."""
        out = {}
        for record in self.records:
            out[record.participant_id] = out.get(record.participant_id, False) or record.simulated
        return out

    @property
    def is_synthetic(self) -> bool:
        """The dataset is named SYNTHETIC or holds a simulated participant (by the one rule
        of :mod:`consent.provenance`: a sidecar says so, or the dataset is named
        SYNTHETIC): a fact about the folder. Reports label per participant
        (:attr:`simulated`)."""
        return self.named_simulated or bool(self.simulated)

    # -- what the session headers say -------------------------------------------------------
    def header_descriptions(self, key: str) -> dict:
        """The session headers' ``SessionInfo[key]`` dicts (e.g. ``items``,
        ``choice_blocks``), merged over the sessions; an unreadable sidecar is skipped.

        Parameters
        ----------
        key : str
            The ``SessionInfo`` entry, e.g. ``"items"`` or ``"choice_blocks"``.
        """
        out = {}
        for sidecar in self.sidecars:
            info = self.session_header(sidecar)
            if isinstance(info.get(key), dict):
                out.update(info[key])
        return out

    @cached_property
    def recorded_study_type(self) -> str | None:
        """The study type the first session header that names one records
        (``SessionInfo.study_type``), else None."""
        for sidecar in self.sidecars:
            info = self.session_header(sidecar)
            if isinstance(info.get("study_type"), str):
                return info["study_type"]
        return None

    @cached_property
    def display_timing(self) -> pd.DataFrame:
        """Display timing per session, from the session headers and files
        (:func:`analysis.display_timing.session_timing` reads it): ``participant_id``,
        ``session``, ``setting`` ("lab", or "online (PLATFORM)"), ``browser`` and ``window``
        (an online session's, empty in the lab), ``measured_hz`` and ``nominal_hz`` (the frame rate measured at the start
        and the monitor's refresh), ``timing_warnings`` (how many the runner gave before the
        first trial), ``keyboard_backend`` (the header's ``clock.keyboard_backend``, "not
        recorded" when absent), ``autopilot`` (how the autopilot answered, "no" for a person),
        ``trials``, ``refreshes`` (drawn during trials, estimated), ``dropped_frames`` (over the
        session), ``dropped_percent``, ``dropped_frames_max`` (in one trial),
        ``trials_with_drops``, ``repeated_frames`` and ``repeated_frames_max`` (empty when the
        session did not record them): :data:`analysis.display_timing.TIMING_COLUMNS`.
        Simulated sessions have no timing and are left out."""
        rows = []
        for sidecar in self.sidecars:
            pid = sidecar.parts[-4][4:]
            info = self.session_header(sidecar, strict=True)
            screen = info.get("screen") if isinstance(info.get("screen"), dict) else None
            tsv = sidecar.with_suffix(".tsv")
            if pid in self.withdrawn or screen is None or not tsv.exists():
                continue
            rows.append(session_timing(pid, info, session_table(tsv, self.session_text(tsv))))
        return pd.DataFrame(rows, columns=TIMING_COLUMNS)


def session_table(tsv, text: str) -> pd.DataFrame:
    """One session file ``tsv`` from its complete lines ``text`` (a torn last line already
    left out); a file without its header is refused naming it. The answer columns are text,
    only ``n/a`` missing.

    Parameters
    ----------
    tsv : str or Path
        The session file, named in errors.
    text : str
        Its complete lines (:meth:`DataFolder.session_text`).
    """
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


@fill_doc
def read_participants(data_dir) -> pd.DataFrame:
    """``participants.tsv`` of a data folder as ``participant_id`` (without a ``sub-``
    prefix), ``age`` (years, float; NaN where not given) and ``gender`` (text); an empty
    table when the file is missing.

    Parameters
    ----------
    %(data_dir)s
    """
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


