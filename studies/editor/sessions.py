"""Expert sessions on disk (Etemad 2014, 7.5.1): one folder per expert id, the practice
task and the six themes in a random order drawn once per expert, each step's feature set
saved as a draft while it is edited and as final when the expert finishes it, and the
time spent per step. Everything is written atomically (``motion_core.infrastructure.storage.replace_file``),
so a stopped browser or server loses at most the edit not yet saved.

Layout of a sessions folder::

    editor.json                   the folder's marker: which neutral the sessions edit (SHA-256)
    neutral.bvh                   a copy of that neutral
    experts/<ID>/session.json     progress (:class:`~studies.editor.schemas.SessionFile`)
    experts/<ID>/<step>.json      the step's feature set (project format)

A sessions folder is new, empty, or one this module made (its ``editor.json`` marker):
anything else is refused untouched, so a user's own ``neutral.bvh`` is never replaced.
No path comes from the page: an expert id and a step name are checked against strict
patterns, and every path is resolved and refused unless it lies inside the folder.

Every save carries the session's revision as the page last saw it; a save from a page
that is behind (a second tab on the same expert) is refused with :class:`StaleRevision`,
so a stale tab never finishes a theme over a draft saved since.
"""
from __future__ import annotations

import hashlib
import json
import re
import secrets
import threading
import time
from datetime import datetime, timezone
from pathlib import Path

from pydantic import ValidationError

from motion_core.infrastructure.storage import replace_file
from motion_core.errors import AffectlabError

from .schemas import EXPERT_PATTERN, STEPS, FeatureSetModel, SessionFile, StepState, one_line
from motion_core.infrastructure.docs import fill_doc

HEARTBEAT_GAP_S = 45.0
"""Longest gap between two heartbeats still counted as time on a step (the page beats every
15 s; a longer gap means the browser was closed or the machine slept)."""
FOLDER_FORMAT = "affectlab-editor-folder"


class EditorError(AffectlabError, ValueError):
    """A request the editor cannot carry out (a bad id, a step out of turn...)."""


class PathRefused(EditorError):
    """A path that would lie outside the sessions folder."""


class StaleRevision(EditorError):
    """A save from a page that has not seen the session's latest save (another tab)."""


def _marker(root: Path) -> dict | None:
    """The ``editor.json`` of an earlier sessions folder, or None if ``root`` holds none;
    a file of that name that is not ours is refused rather than taken for one."""
    info = root / "editor.json"
    if not info.exists() and not info.is_symlink():
        return None
    try:
        if info.is_symlink() or not info.is_file():
            raise ValueError("not a plain file")
        held = json.loads(info.read_text(encoding="utf-8"))
        if not isinstance(held, dict) or held.get("format") != FOLDER_FORMAT:
            raise ValueError(f"its format is not {FOLDER_FORMAT!r}")
    except (OSError, ValueError) as exc:
        raise EditorError(f"{root}: editor.json is not the marker an editor sessions folder holds ({exc}); give a "
                          f"new or empty folder (nothing in {root} was changed)") from None
    return held


def check_sessions_folder(root) -> dict | None:
    """The output-folder rule for a sessions folder: ``root`` is new, empty or an earlier
    sessions folder (returns its marker); anything else is refused and left as it was.
    ``root`` itself may be a link the user made; the files the editor writes must not be
    links (the lock file is opened with truncation, a link would empty its target).

    Parameters
    ----------
    root : str or Path
        The sessions folder.

    Raises
    ------
    EditorError
        If ``root`` is a file, or a non-empty folder that is no sessions folder.
    PathRefused
        If a file the editor writes there (``neutral.bvh``, ``experts``, the lock) is a
        symbolic link.
    """
    root = Path(root)
    if root.exists() and not root.is_dir():
        raise EditorError(f"{root}: is a file, not a folder; give a new or empty folder for the sessions")
    if not root.exists():
        return None
    entries = sorted(p.name for p in root.iterdir())
    held = _marker(root)
    if held is None and entries:
        shown = ", ".join(entries[:3]) + (f" and {len(entries) - 3} more" if len(entries) > 3 else "")
        raise EditorError(f"{root}: the folder holds {shown} and is not an editor sessions folder (no editor.json); "
                          f"give a new or empty folder (nothing in {root} was changed)")
    for name in ("neutral.bvh", "experts", ".editor.lock"):
        if (root / name).is_symlink():
            raise PathRefused(f"{root}: {name} is a symbolic link (to {(root / name).resolve()}); the editor writes "
                              f"only its own files in a sessions folder (nothing was changed)")
    return held


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def file_sha256(path) -> str:
    """The SHA-256 (hex) of a file's bytes.

    Parameters
    ----------
    path : str or Path
        The file.
    """
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@fill_doc
def check_expert(expert: str) -> str:
    """``expert`` itself, if it is a valid expert id.

    Parameters
    ----------
    %(expert)s

    Raises
    ------
    EditorError
        If it is not.
    """
    if not isinstance(expert, str) or not re.fullmatch(EXPERT_PATTERN, expert):
        raise EditorError(f"expert id must be 1-32 letters or digits (no names); got {expert!r}")
    return expert


@fill_doc
def check_step(step: str) -> str:
    """``step`` itself, if it is a step of the editor's session.

    Parameters
    ----------
    %(step_editor)s

    Raises
    ------
    EditorError
        If it is not.
    """
    if step not in STEPS:
        raise EditorError(f"step must be one of {', '.join(STEPS)}; got {step!r}")
    return step


@fill_doc
class SessionStore:
    """The sessions folder ``root`` for one neutral clip.

    Parameters
    ----------
    root : path
        The sessions folder (created if missing).
    neutral_file : path
        The neutral BVH the experts edit; copied to ``root/neutral.bvh`` the first time.
        A folder started on another neutral is refused: Eq. 7.5 averages edits of one clip.
    dofs : iterable of str
        The DOFs a feature may name (the neutral's rotation channels).
    """

    def __init__(self, root, neutral_file, dofs):
        held = check_sessions_folder(root)
        self.root = Path(root).resolve()
        self.dofs = frozenset(dofs)
        self._lock = threading.Lock()
        self.neutral_sha256 = file_sha256(neutral_file)
        self.resumed = held is not None
        if held is not None and held.get("neutral_sha256") != self.neutral_sha256:
            raise EditorError(f"{self.root} holds sessions on another neutral (SHA-256 "
                              f"{str(held.get('neutral_sha256'))[:12]}...; {Path(neutral_file).name} is "
                              f"{self.neutral_sha256[:12]}...); use a new sessions folder for a new neutral")
        if held is None:  # the marker first: a start stopped half-way leaves a folder that is ours
            replace_file(self.root / "editor.json", json.dumps(
                {"format": FOLDER_FORMAT, "neutral_sha256": self.neutral_sha256,
                 "neutral_source": str(neutral_file), "created": _now()}, indent=2) + "\n", mode=0o644)
        if not (self.root / "neutral.bvh").exists():
            replace_file(self.root / "neutral.bvh", Path(neutral_file).read_bytes(), mode=0o644)
        (self.root / "experts").mkdir(exist_ok=True)

    # -- paths ---------------------------------------------------------------------------
    def path(self, expert: str, name: str) -> Path:
        """``experts/<expert>/<name>``, resolved, refused if it leaves the folder (a
        symbolic link pointing out, say).

        Parameters
        ----------
        %(expert)s
        name : str
            A file of the expert's (``session.json``, ``<step>.json``).

        Raises
        ------
        PathRefused
            If the path resolves outside the sessions folder.
        """
        path = (self.root / "experts" / check_expert(expert) / name).resolve()
        if not path.is_relative_to(self.root):
            raise PathRefused(f"refused: {name!r} of expert {expert!r} resolves outside the sessions folder")
        return path

    def experts(self) -> list[str]:
        return sorted(p.name for p in (self.root / "experts").iterdir()
                      if p.is_dir() and re.fullmatch(EXPERT_PATTERN, p.name))

    # -- sessions ------------------------------------------------------------------------
    def read(self, expert: str) -> SessionFile | None:
        """The expert's session file, or None before the expert started.

        Parameters
        ----------
        %(expert)s

        Raises
        ------
        EditorError
            If the file is not a valid session.
        """
        path = self.path(expert, "session.json")
        if not path.exists():
            return None
        try:
            return SessionFile.model_validate_json(path.read_text(encoding="utf-8"))
        except ValidationError as exc:
            raise EditorError(f"{path}: {one_line(exc)}") from None

    def _write(self, session: SessionFile) -> SessionFile:
        replace_file(self.path(session.expert, "session.json"), session.model_dump_json(indent=2) + "\n", mode=0o644)
        return session

    def open(self, expert: str) -> SessionFile:
        """The expert's session, created with a fresh random theme order if new.

        Parameters
        ----------
        %(expert)s
        """
        with self._lock:
            session = self.read(expert)
            if session is not None:
                return session
            order = list(STEPS[1:])
            secrets.SystemRandom().shuffle(order)  # per expert, against order effects (7.5.1)
            steps = {s: StepState() for s in STEPS}
            steps["practice"] = StepState(status="active", started=_now(), last_seen=time.time())
            return self._write(SessionFile(expert=expert, created=_now(), neutral_sha256=self.neutral_sha256,
                                           order=order, steps=steps, current="practice"))

    def _current(self, expert: str, step: str) -> SessionFile:
        session = self.read(expert)
        if session is None:
            raise EditorError(f"expert {expert!r} has no session; start one first")
        if session.current != check_step(step):
            now = session.current or "none (all steps finished)"
            raise EditorError(f"step {step!r} is not the current step of expert {expert!r}: {now}")
        return session

    def _count_time(self, state: StepState) -> None:
        now = time.time()
        if state.last_seen is not None and 0 < now - state.last_seen <= HEARTBEAT_GAP_S:
            state.seconds += now - state.last_seen
        state.last_seen = now

    def heartbeat(self, expert: str, step: str) -> SessionFile:
        """Count the time since the last beat on the current step (gaps over
        :data:`HEARTBEAT_GAP_S` are not counted).

        Parameters
        ----------
        %(expert)s
        %(step_editor)s
            It must be the expert's current step.
        """
        with self._lock:
            session = self._current(expert, step)
            self._count_time(session.steps[step])
            return self._write(session)

    def save(self, expert: str, step: str, fset: FeatureSetModel, *, finish: bool = False,
             revision: int | None = None) -> SessionFile:
        """Save the current step's set (a draft, or final with ``finish``, which moves the
        expert to the next step). ``revision``: the session's revision the caller last saw
        (the page always sends it); behind the file's, the save is refused untouched.

        Parameters
        ----------
        %(expert)s
        %(step_editor)s
            It must be the expert's current step.
        fset : FeatureSetModel
            The set, its features on the neutral's rotation channels (:meth:`check_dofs`).
        finish : bool, default False
            Save it as final and move the expert to the next step.
        revision : int, optional
            The session's revision the page last saw.

        Raises
        ------
        StaleRevision
            If ``revision`` is behind the file's (saved from another tab).
        """
        with self._lock:
            session = self.read(expert)
            if revision is not None and session is not None and session.revision != revision:
                raise StaleRevision(f"expert {expert!r}: this page is behind: the session was saved from another tab "
                                    f"or window (revision {session.revision}, this page has {revision}); reload the "
                                    f"page to continue from what was saved there (nothing was saved from this page)")
            session = self._current(expert, step)
            session.revision += 1
            state = session.steps[step]
            self._count_time(state)
            self.check_dofs(fset)
            state.saves += 1
            status = "finished" if finish else "draft"
            data = fset.model_dump()
            data["theme"] = step
            data["metadata"] = {"expert": expert, "step": step, "status": status, "seconds": round(state.seconds, 1),
                                "neutral_sha256": self.neutral_sha256, "saved": _now(),
                                "source": "affectlab editor (Etemad 2014, 7.4-7.5)"}
            fset.to_feature_set()  # the CLI's reader accepts it
            replace_file(self.path(expert, f"{step}.json"), json.dumps(data, indent=2) + "\n", mode=0o644)
            if finish:
                state.status, state.finished = "finished", _now()
                sequence = ["practice", *session.order]
                nxt = sequence.index(step) + 1
                session.current = sequence[nxt] if nxt < len(sequence) else None
                if session.current is not None:
                    session.steps[session.current] = StepState(status="active", started=_now(), last_seen=time.time())
            return self._write(session)

    def check_dofs(self, fset: FeatureSetModel) -> None:
        """Refuse a feature on a DOF that is not a rotation channel of the neutral.

        Parameters
        ----------
        fset : FeatureSetModel
            A set sent by the page.

        Raises
        ------
        EditorError
            Naming the first feature on another DOF.
        """
        for k, f in enumerate(fset.features):
            if f.dof not in self.dofs:
                raise EditorError(f"features[{k}].dof: {f.dof!r} is not a rotation channel of the neutral")

    def load_set(self, expert: str, step: str) -> dict:
        """A saved set of this expert (``step`` is practice or a theme).

        Parameters
        ----------
        %(expert)s
        %(step_editor)s

        Raises
        ------
        EditorError
            If the expert has no such set or it is not valid.
        """
        path = self.path(expert, f"{check_step(step)}.json")
        if not path.exists():
            raise EditorError(f"expert {expert!r} has no saved set {step!r}")
        try:
            return FeatureSetModel.model_validate_json(path.read_text(encoding="utf-8")).model_dump()
        except ValidationError as exc:
            raise EditorError(f"{path.name}: {one_line(exc)}") from None

    def saved_sets(self, expert: str) -> list[dict]:
        """Which steps have a saved set, with their status.

        Parameters
        ----------
        %(expert)s
        """
        out = []
        for step in STEPS:
            path = self.path(expert, f"{step}.json")
            if path.exists():
                meta = json.loads(path.read_text(encoding="utf-8")).get("metadata", {})
                out.append({"step": step, "status": meta.get("status", "draft"), "saved": meta.get("saved")})
        return out
