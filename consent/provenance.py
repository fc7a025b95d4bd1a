"""Where each session of a data folder came from and whether it finished: simulated or
real, completed or stopped part-way.

A session's sidecar (``sub-<id>/ses-<n>/beh/*_beh.json``) says both in its
``SessionInfo``: ``"synthetic"`` is true for a simulated session and false for one run
by a person (sessions written before this key existed by the runner lack it: absent
means real, since the simulator always wrote it); ``"autopilot"`` is null for a
session a person answered and says how the autopilot answered a pilot's session (a real
window, not simulated, but no person's data; absent in sessions written before it
existed: a person); ``"completed_utc"`` is null while the
session runs and the time it ended once the debriefing was shown (absent in sessions
written before it existed: unknown). A folder holds simulated or real sessions, never
both: :func:`refuse_mixing` stops ``simulate`` and ``run`` before they write anything.

This module is the one reader of a sidecar's ``SessionInfo`` (:func:`session_info`, for
the analyses' headers and the study type too) and of the simulated flag
(:func:`session_records`, :func:`simulated_participants`): reports, exports,
``participant list`` and the refusals all ask it, so a folder is never simulated to one
and real to another. One rule about the dataset: a folder whose
``dataset_description.json`` names it SYNTHETIC (as ``simulate`` writes) makes every
participant in it simulated, whatever a sidecar says.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

from motion_core.errors import DataFileError, ParameterError
from motion_core.infrastructure.storage import complete_lines, read_text
from motion_core.infrastructure.docs import fill_doc

SIMULATED_KEY = "synthetic"
AUTOPILOT_KEY = "autopilot"
COMPLETED_KEY = "completed_utc"


@dataclass(frozen=True)
class SessionRecord:
    """One session folder's facts, read from its sidecar and its data file.

    Attributes
    ----------
    participant_id : str
    session : str
        The session label (``ses-<label>``).
    simulated : bool
        The sidecar says ``"synthetic": true``, or the dataset is named SYNTHETIC.
    completed : bool or None
        True when it ended, False when it was started and never finished (killed or
        stopped), None when its sidecar predates the ``completed_utc`` key.
    rows : int
        Complete rows in its data file (answers confirmed).
    planned : int or None
        The trials and items it was to show (``trials`` in the header), when known.
    piloted : bool
        The autopilot answered it (``"autopilot"`` in the header): a pilot's session, real
        but no person's data.
    """

    participant_id: str
    session: str
    simulated: bool
    completed: bool | None
    rows: int
    planned: int | None
    piloted: bool = False


@fill_doc
def sidecars(data_dir) -> list[Path]:
    """Every session sidecar of ``data_dir`` (``sub-*/ses-*/beh/*_beh.json``), in order.

    Parameters
    ----------
    %(data_dir)s

    Returns
    -------
    list of Path
        Sorted by path (participant, then session).
    """
    return sorted(Path(data_dir).glob("sub-*/ses-*/beh/*_beh.json"))


def session_info(sidecar, *, strict: bool = False) -> dict:
    """The ``SessionInfo`` header of a session sidecar.

    Parameters
    ----------
    sidecar : str or Path
        A session's ``*_beh.json``.
    strict : bool
        Raise for a sidecar that cannot be read; else ``{}`` for it (such a session counts
        as real and of unknown completion; the analyses, reading strictly, name it).

    Raises
    ------
    DataFileError
        ``strict`` and the sidecar is not UTF-8 or not JSON, naming it.
    OSError
        ``strict`` and it cannot be read.
    """
    try:
        data = json.loads(read_text(sidecar))
    except (OSError, ValueError) as exc:
        if not strict:
            return {}
        if isinstance(exc, (OSError, DataFileError)):
            raise
        raise DataFileError(f"not valid JSON: {exc}", sidecar) from None
    return session_info_of(data)


def session_info_of(data) -> dict:
    """The ``SessionInfo`` of a sidecar's parsed JSON (``{}`` when it has none), with the
    simulated flag of an older layout (at the top) moved into it.

    Parameters
    ----------
    data : object
        A session sidecar's parsed JSON; anything but a dict gives ``{}``.
    """
    if not isinstance(data, dict):
        return {}
    info = data.get("SessionInfo") if isinstance(data.get("SessionInfo"), dict) else {}
    if data.get(SIMULATED_KEY) is True:   # an older layout put the flag at the top
        info = {**info, SIMULATED_KEY: True}
    return info


def session_records(data_dir, pid: str | None = None) -> list[SessionRecord]:
    """Every session folder of ``data_dir`` (or of participant ``pid``), in order.

    Parameters
    ----------
    data_dir : str or Path
        A study's BIDS data folder.
    pid : str, optional
        Only this participant's sessions.

    Returns
    -------
    list of SessionRecord
    """
    out = []
    named = dataset_named_simulated(data_dir)   # every participant of a SYNTHETIC dataset is simulated
    for folder in session_folders(data_dir, pid):
        sidecars = sorted(folder.glob("beh/*_beh.json"))
        tsvs = sorted(folder.glob("beh/*_beh.tsv"))
        info = session_info(sidecars[0]) if sidecars else {}
        try:
            text = complete_lines(read_text(tsvs[0])) if tsvs else ""
        except (OSError, DataFileError):
            text = ""
        out.append(session_record(folder, info, text, named=named))
    return out


def session_folders(data_dir, pid: str | None = None) -> list[Path]:
    """The session folders (``sub-*/ses-*``) of ``data_dir`` (or of participant ``pid``), in order.

    Parameters
    ----------
    data_dir : str or Path
        A study's BIDS data folder.
    pid : str, optional
        Only this participant's sessions.
    """
    return sorted(Path(data_dir).glob(f"sub-{pid or '*'}/ses-*"))


def session_record(folder, info: dict, text: str, *, named: bool) -> SessionRecord:
    """The :class:`SessionRecord` of one session folder from its sidecar's ``SessionInfo``
    (``{}`` when it has none or it is unreadable), its data file's complete lines
    (``""`` when it has none) and whether the dataset is named SYNTHETIC: the one rule
    for :func:`session_records` and :class:`analysis.datafolder.DataFolder`.

    Parameters
    ----------
    folder : str or Path
        The session folder (``sub-ID/ses-N``).
    info : dict
        Its sidecar's ``SessionInfo``.
    text : str
        The complete lines of its data file.
    named : bool
        Whether the dataset is named SYNTHETIC (then every session is simulated).
    """
    folder = Path(folder)
    done = info.get(COMPLETED_KEY, ...)
    planned = info.get("trials")
    return SessionRecord(folder.parent.name[4:], folder.name[4:], named or info.get(SIMULATED_KEY) is True,
                         None if done is ... else done is not None, max(text.count("\n") - 1, 0),
                         planned if isinstance(planned, int) else None, bool(info.get(AUTOPILOT_KEY)))


@fill_doc
def simulated_participants(data_dir) -> set:
    """Ids of the participants of ``data_dir`` whose sessions are simulated.

    Parameters
    ----------
    %(data_dir)s

    Returns
    -------
    set of str
        Bare ids (``P005``).
    """
    return {r.participant_id for r in session_records(data_dir) if r.simulated}


@fill_doc
def dataset_named_simulated(data_dir) -> bool:
    """Whether ``dataset_description.json`` names the dataset SYNTHETIC, the word in
    capitals as ``simulate`` writes it (``"NAME (SYNTHETIC simulated participants)"``): a
    real study called "Synthetic motion" is not one. Then every participant is simulated.

    Parameters
    ----------
    %(data_dir)s

    Returns
    -------
    bool
        False also when the description is missing or unreadable.
    """
    try:
        desc = json.loads(read_text(Path(data_dir) / "dataset_description.json"))
    except (OSError, ValueError):
        return False
    return isinstance(desc, dict) and re.search(r"\bSYNTHETIC\b", str(desc.get("Name", ""))) is not None


def _ids(pids) -> str:
    pids = sorted(set(pids))
    shown = ", ".join(pids[:5]) + (f" and {len(pids) - 5} more" if len(pids) > 5 else "")
    return f"{len(pids)} participant{'' if len(pids) == 1 else 's'}: {shown}"


def refuse_mixing(data_dir, *, simulated: bool) -> None:
    """Refuse to write simulated sessions (``simulated=True``) into a folder that holds a
    real session, or a real session into one that holds simulated sessions (or whose
    dataset is named SYNTHETIC), before anything is written.

    Parameters
    ----------
    data_dir : str or Path
        The data folder about to be written.
    simulated : bool
        What is about to be written.

    Raises
    ------
    ParameterError
        One line naming the folder and what it holds.
    """
    records = session_records(data_dir)
    if simulated:
        real = [r.participant_id for r in records if not r.simulated]
        if real:
            raise ParameterError(f"{data_dir} holds real sessions ({_ids(real)}); simulated participants are "
                                 f"never written beside real ones: simulate into a new folder")
        return
    sims = [r.participant_id for r in records if r.simulated]
    if sims:
        raise ParameterError(f"{data_dir} holds simulated sessions ({_ids(sims)}); a real session is never "
                             f"recorded beside simulated ones: give a new data folder with --data")
    if dataset_named_simulated(data_dir):
        raise ParameterError(f"{data_dir} is a simulated dataset (its dataset_description.json says SYNTHETIC); "
                             f"a real session is never recorded in it: give a new data folder with --data")


def mark_completed(sidecar, when: str) -> None:
    """Record in a session's sidecar that it ended at ``when`` (ISO time), atomically.

    Parameters
    ----------
    sidecar : str or Path
        The ``*_beh.json`` the session created.
    when : str
        The time the session ended, ISO 8601 (e.g. ``2026-12-20T04:15:00+00:00``).
    """
    from motion_core.infrastructure.storage import replace_file

    doc = json.loads(read_text(sidecar))
    doc.setdefault("SessionInfo", {})[COMPLETED_KEY] = when
    replace_file(sidecar, json.dumps(doc, indent=2) + "\n", mode=0o644)
