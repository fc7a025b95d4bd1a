"""``affectlab online serve``: the data server of an online study (Starlette routes served
by uvicorn, as the editor's), writing the lab's BIDS session files from posted trials.

The site folder (``affectlab online build``) holds the page (``index.html``), its
scripts and vendored libraries (``static/``) and the built study it runs (``study/``:
``study.yaml``, ``manifest.json`` and the stimuli; the study's own files may also lie
at the site's top, ``SITE/study.yaml``). Served without a token: the page, ``static/``
and the study's stimulus files (each MP4 and points file, and each item's media, the
study names; no other file of the folder). The JSON API (``/api/...``, see the
contract in ``ONLINE.md``): ``GET /api/study`` (consent pages, fields, browser rules),
``POST /api/consent`` (issues the participant's token), then with the token in
``X-Affectlab-Participant-Token``: ``/api/resume``, ``/api/trial``, ``/api/finish``.

Each participant's session is one :class:`~studies.datafiles.SessionWriter`, created at
consent with the header the lab writes and an ``online`` entry (platform, browser
facts); each posted trial is validated against its planned trial
(:mod:`studies.online.rows`), written and fsync'ed before the answer; a post of a stored
trial is answered ``duplicate`` (the same answer) or 409 (another), so a retry is never
written twice. The same platform id again (a reload, a reopened tab) resumes the same
participant and session, one attempt more; a second tab while the first still posts is
refused (409). Platform ids go only to the identity store
(:mod:`studies.online.participants`).

Safe by default: only the Host names 127.0.0.1 and localhost (plus ``allow_hosts``
behind a reverse proxy) are served, and requests that a page of another origin makes
(its ``Origin``) are refused, as are API bodies that are not ``application/json`` (the
kind another site's page cannot post without asking); bodies are limited while they stream (64 KiB: a
trial is under 4 KiB); responses carry the editor's security headers (CSP
``default-src 'self'``, nosniff, no-referrer, no-store); no cookie is set; the token is
only in a header. Requests are rate-limited per client address (:mod:`studies.online.guard`).
Every error answers one line, ``{"error": "..."}``. What the site folder holds for the
server is :mod:`studies.online.sitefiles`.
"""
from __future__ import annotations

import hmac
import json
import platform as platform_lib
import re
import secrets
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictBool, StrictFloat, StrictInt, StrictStr, ValidationError
from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.middleware import Middleware
from starlette.responses import FileResponse, JSONResponse
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from consent.provenance import AUTOPILOT_KEY, COMPLETED_KEY, SIMULATED_KEY, mark_completed
from consent.registry import BusyError, StudyRegistry, WithdrawnError, now_iso
from motion_core.errors import AffectlabError, ParameterError

from . import plan as plans
from .guard import MAX_BODY, SECURITY_HEADERS, Guard, bind, json_error as _error
from .participants import enrol
from .rows import PostedRow, RowError, lab_row, one_line, same_answer
from .sitefiles import find_study, public_files, site_info, study_files

__all__ = ["MAX_BODY", "SECURITY_HEADERS", "Guard", "OnlineError", "OnlineStudy", "bind", "create_app", "find_study",
           "public_files", "serve", "site_info", "study_files"]

TOKEN_HEADER = "x-affectlab-participant-token"
TAB_HEADER = "x-affectlab-tab"
PILOT_HEADER = "x-affectlab-pilot-token"
"""The pilot token a server started with ``allow_pilot`` prints (``affectlab online pilot`` sends it at consent)."""
LIVE_S = 20.0
"""A tab that posted within this many seconds is live: another tab of the participant is refused."""
TabId = Annotated[StrictStr, Field(pattern=r"^[A-Za-z0-9_-]{8,64}$")]


class OnlineError(AffectlabError):
    """A request the server refuses; ``status`` is its HTTP status."""

    def __init__(self, message: str, status: int = 400):
        super().__init__(message)
        self.status = status


# -- request bodies ------------------------------------------------------------------------
class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Browser(_Body):
    """What the page's browser check measured."""

    refresh_hz: Annotated[StrictFloat | StrictInt, Field(ge=10, le=1000, allow_inf_nan=False)]
    width: Annotated[StrictInt, Field(ge=1, le=100000)]
    height: Annotated[StrictInt, Field(ge=1, le=100000)]
    device_pixel_ratio: Annotated[StrictFloat | StrictInt, Field(gt=0, le=16, allow_inf_nan=False)]
    user_agent: Annotated[StrictStr, Field(max_length=512)]
    touch: StrictBool
    mobile: StrictBool


class Fields(_Body):
    """The participant fields (:func:`studies.online.plan.participant_fields`)."""

    gender: Annotated[StrictStr, Field(max_length=40)]
    age: Annotated[StrictInt | StrictStr, Field(union_mode="left_to_right")]
    programme: Annotated[StrictStr, Field(max_length=200)] | None = None
    year: Annotated[StrictStr, Field(max_length=200)] | None = None
    nationality: Annotated[StrictStr, Field(max_length=200)] | None = None


class Consent(_Body):
    """What a consent carries, posted to the server or saved by a page without one
    (:class:`studies.online.importing.ConsentRecord`)."""

    platform: Literal["prolific", "id"]
    platform_id: Annotated[StrictStr, Field(max_length=64)]
    study_id: Annotated[StrictStr, Field(max_length=64)] | None = None
    session_id: Annotated[StrictStr, Field(max_length=64)] | None = None
    agreed: Literal[True]
    fields: Fields
    browser: Browser


class ConsentRequest(Consent):
    tab: TabId | None = None
    """The page's tab (or the ``X-Affectlab-Tab`` header): one is needed."""
    autopilot: dict | None = None


class ResumeRequest(_Body):
    tab: TabId | None = None


class TrialRequest(_Body):
    trial_index: Annotated[StrictInt, Field(ge=0, le=100000)]
    tab: TabId | None = None
    row: PostedRow


# -- middleware ------------------------------------------------------------------------------
# -- sessions --------------------------------------------------------------------------------
@dataclass
class Live:
    """One participant's session as the server holds it."""

    pid: str
    session: int
    tsv: Path
    sidecar: Path
    attempt: int
    platform: str
    token: str = ""
    tab: str | None = None
    seen: float = 0.0
    rows: list = field(default_factory=list)
    writer: object = None
    completed: bool = False


class OnlineStudy:
    """A study served online: its site, data folder and registry, and the live sessions.

    Parameters
    ----------
    site : str or Path
        The site folder (see the module docstring).
    data : str or Path
        The study's BIDS data folder (real sessions only).
    private : str or Path, optional
        Consent records and the identity store; ``DATA.private`` by default.
    key_file : str or Path, optional
        The identity store's key.
    completion_code : str, optional
        Prolific's completion code: ``/api/finish`` then gives the redirect address.
    allow_pilot : bool, default False
        A pilot server (``affectlab online pilot``): the data folder holds simulated
        sessions only (a folder with a real session is refused, and a real session is
        never written into this one afterwards: :func:`consent.provenance.refuse_mixing`);
        a consent is taken only with :attr:`pilot_token` in ``X-Affectlab-Pilot-Token``
        (a random token made at start, which :func:`serve` prints: the page alone can never
        make a session a pilot's), and its session is written simulated (``synthetic``
        true, the ``autopilot`` entry the pilot posts in the header). Without it, an
        ``autopilot`` entry or a pilot token is refused.
    """

    def __init__(self, site, data, private=None, key_file=None, *, completion_code: str | None = None,
                 allow_pilot: bool = False):
        from consent.provenance import refuse_mixing

        from ..config import load_study

        self.site = Path(site)
        self.study_path = find_study(self.site)
        self.study = load_study(self.study_path)
        self.study_dir = self.study_path.parent
        refuse_mixing(data, simulated=allow_pilot)
        # a pilot's dataset is named SYNTHETIC as simulate's, so no real session is ever recorded beside it
        name = f"{self.study.name} (SYNTHETIC simulated participants)" if allow_pilot else self.study.name
        self.registry = StudyRegistry(data, private, key_file, study=name)
        self.facts = plans.video_durations(self.study)
        self.info = plans.study_info(self.study, facts=self.facts)
        self.form = _consent_form(self.study, self.facts)
        self.files = study_files(self.study, public_files(self.site))
        if completion_code is not None and not re.fullmatch(r"[A-Za-z0-9]{1,32}", completion_code):
            raise ParameterError(f"--completion-code: must be 1 to 32 letters and digits; got {completion_code[:40]!r}")
        self.completion_code, self.allow_pilot = completion_code, allow_pilot
        self.pilot_token = secrets.token_urlsafe(24) if allow_pilot else None
        self.live: dict[str, Live] = {}
        self.tokens: dict[str, str] = {}
        self.lock = threading.RLock()

    # -- consent and resume -------------------------------------------------------------------
    def consent(self, body: ConsentRequest, tab: str | None, pilot: str | None = None) -> dict:
        """``POST /api/consent``: the participant of the platform id (a new one enrolled, a
        known one resumed with one attempt more), its session file, a new token and the plan.

        Parameters
        ----------
        body : ConsentRequest
            The posted consent.
        tab : str or None
            The tab id of the ``X-Affectlab-Tab`` header (the body's comes first).
        pilot : str or None
            The ``X-Affectlab-Pilot-Token`` header: needed, and only taken, by a pilot
            server (``allow_pilot``).
        """
        from ..config import check_participant_allowed

        tab = _need_tab(body.tab or tab)
        self._check_pilot(body, pilot)
        self._check_browser(body.browser)
        with self.lock:
            fields = body.fields.model_dump(exclude={"gender", "age"}, exclude_none=True)
            pid, new = enrol(self.registry, self.form, platform=body.platform, platform_id=body.platform_id,
                             study_id=body.study_id, session_id=body.session_id, age=body.fields.age,
                             gender=body.fields.gender, fields=fields,
                             check=lambda p: check_participant_allowed(self.study, p))
            try:
                live = self._open(pid, body, tab, new)
            finally:
                if new:
                    self.registry.release(pid)   # the server itself keeps one live tab per participant
            return {"participant_id": pid, "session": live.session, "token": live.token, "plan": self._plan(live)}

    def _check_pilot(self, body: ConsentRequest, pilot: str | None) -> None:
        """A real server refuses a pilot (its token or autopilot entry); a pilot server
        refuses a consent without its token (compared in constant time)."""
        if not self.allow_pilot:
            if body.autopilot is not None or pilot is not None:
                raise OnlineError("autopilot: this server takes real participants only (start it with --allow-pilot "
                                  "for a pilot)")
            return
        if pilot is None or not hmac.compare_digest(pilot.encode(), self.pilot_token.encode()):
            raise OnlineError("this server runs pilots only (--allow-pilot): a consent needs the pilot token it "
                              "printed (X-Affectlab-Pilot-Token); real participants go to a server without "
                              "--allow-pilot", 403)

    def _open(self, pid: str, body: ConsentRequest, tab, new: bool) -> Live:
        from ..datafiles import SessionWriter, header_torn, read_rows, session_paths, sessions_of

        live = self.live.get(pid)
        if live is not None:
            if live.completed:
                raise OnlineError(f"participant {pid} has completed the session already; thank you", 409)
            self._take_tab(live, tab, resume=True, token=True)
            return live
        sessions = sessions_of(self.registry.data_dir, pid)
        session = sessions[-1] if sessions else 1
        tsv, sidecar = session_paths(self.registry.data_dir, pid, session, self.study.name)
        if tsv.exists():
            from consent.provenance import session_info

            if session_info(sidecar).get(COMPLETED_KEY):
                raise OnlineError(f"participant {pid} has completed the session already; thank you", 409)
            rows = [] if header_torn(tsv) else read_rows(tsv)   # a header cut by a crash is written again
            live = Live(pid, session, tsv, sidecar, 1 + max([int(r["attempt"]) for r in rows] or [0]), body.platform,
                        rows=rows, writer=SessionWriter.reopen(tsv))
        else:
            live = Live(pid, session, tsv, sidecar, 1, body.platform)
            live.writer = SessionWriter.create(tsv, sidecar, self._header(pid, session, body))
        self.live[pid] = live
        self._take_tab(live, tab, resume=False, token=True)
        return live

    def _take_tab(self, live: Live, tab: str, *, resume: bool, token: bool) -> None:
        """The tab becomes the session's (one attempt more on a resume; with ``token`` a
        new token, the old one no longer served), unless another tab of it is live."""
        if live.tab is not None and tab != live.tab and time.monotonic() - live.seen < LIVE_S:
            raise OnlineError("this session is open in another tab or window; close it, wait a moment and reload",
                              409)
        if resume:
            live.attempt += 1
        if token:
            self.tokens.pop(live.token, None)
            live.token = secrets.token_urlsafe(24)
            self.tokens[live.token] = live.pid
        live.tab, live.seen = tab, time.monotonic()

    def resume(self, live: Live, body: ResumeRequest, tab) -> dict:
        """``POST /api/resume``: the plan again, one attempt more, for the tab that asks
        (unless another tab of the session is live).

        Parameters
        ----------
        live : Live
            The session of the request's token (:meth:`live_of`).
        body : ResumeRequest
            The posted body.
        tab : str or None
            The tab id of the ``X-Affectlab-Tab`` header (the body's comes first).
        """
        with self.lock:
            if live.completed:
                raise OnlineError("the session is complete; nothing more is recorded", 409)
            self._take_tab(live, _need_tab(body.tab or tab), resume=True, token=False)
            return {"plan": self._plan(live)}

    def _plan(self, live: Live) -> dict:
        return plans.session_plan(self.study, live.pid, live.session, live.attempt,
                                  {int(r["trial_index"]) for r in live.rows}, live.rows)

    def _check_browser(self, browser: Browser) -> None:
        rules = self.info["browser_rules"]
        if browser.mobile and not rules["allow_touch"]:
            raise OnlineError("this study needs a computer with a keyboard; phones and tablets cannot take part", 403)
        if browser.width < rules["min_width"] or browser.height < rules["min_height"]:
            raise OnlineError(f"browser.width, height: the window must be at least {rules['min_width']} x "
                              f"{rules['min_height']} pixels; got {browser.width} x {browser.height}", 403)
        if not rules["min_refresh_hz"] <= browser.refresh_hz <= rules["max_refresh_hz"]:
            raise OnlineError(f"browser.refresh_hz: the screen must refresh {rules['min_refresh_hz']:g} to "
                              f"{rules['max_refresh_hz']:g} times a second; got {browser.refresh_hz:g}", 403)

    def _header(self, pid: str, session: int, body: ConsentRequest) -> dict:
        import numpy as np

        import motion_core

        from ..counterbalance import assign, header_entry
        from ..session.runner import _items_header, design_header
        from ..simulation import built_type

        study, b = self.study, body.browser
        trials = study.trials(pid, session)
        return {"study": study.name, "study_type": built_type(self.study_path), "study_version": study.version,
                "study_file": self.study_path.name, "seed": study.seed, "participant_id": pid, "session": session,
                # a pilot server's sessions are all a pilot's (its token checked at consent)
                SIMULATED_KEY: self.allow_pilot,
                AUTOPILOT_KEY: (body.autopilot or {"responses": "online pilot"}) if self.allow_pilot else None,
                "started_utc": now_iso(), COMPLETED_KEY: None,
                "consent_form_version": self.form.version, "trials": len(trials),
                "practice_trials": sum(t.practice for t in trials),
                "software": {"affectlab": motion_core.__version__, "python": platform_lib.python_version(),
                             "numpy": np.__version__, "browser": b.user_agent},
                "screen": {"size": [b.width, b.height], "fullscreen": None,
                           "monitor": study.display.monitor.model_dump(), "screen_px": [b.width, b.height],
                           "pixels_per_degree": None, "stimulus_size_px": list(study.display.stimulus_size),
                           "nominal_frame_rate_hz": float(study.display.monitor.refresh_hz),
                           "measured_frame_rate_hz": round(float(b.refresh_hz), 2),
                           "device_pixel_ratio": float(b.device_pixel_ratio)},
                "clock": {"page": "the participant's browser: performance.now(), seconds; onset_s is the "
                                  "requestAnimationFrame time of the first stimulus frame",
                          "confirmed_utc": "the server's time when the trial arrived"},
                "timing_warnings": [], "design": design_header(study), **_items_header(study),
                **header_entry(assign(study, pid)),
                "online": {"platform": body.platform, "server": "affectlab online serve",
                           "browser": {"refresh_hz": float(b.refresh_hz), "width": b.width, "height": b.height,
                                       "device_pixel_ratio": float(b.device_pixel_ratio),
                                       "user_agent": b.user_agent, "touch": b.touch, "mobile": b.mobile},
                           "browser_rules": self.info["browser_rules"]}}

    # -- trials and the end ---------------------------------------------------------------------
    def live_of(self, token: str, tab) -> Live:
        """The session of ``token`` (compared in constant time); 403 for an unknown token,
        410 once the participant has withdrawn.

        Parameters
        ----------
        token : str
            The ``X-Affectlab-Participant-Token`` header.
        tab : str or None
            The tab id of the ``X-Affectlab-Tab`` header (the body's comes first).
        """
        with self.lock:
            pid = next((p for t, p in self.tokens.items() if hmac.compare_digest(t, token)), None) if token else None
            if pid is None:
                raise OnlineError("no session has this participant token; reload the page", 403)
            live = self.live[pid]
            try:
                self.registry.check_active(pid)
            except WithdrawnError:
                raise OnlineError(f"participant {pid} has withdrawn: nothing more is recorded", 410) from None
            return live

    def _own_tab(self, live: Live, tab) -> None:
        if _need_tab(tab) != live.tab:
            raise OnlineError("this session is open in another tab or window; this one is not recorded", 409)
        live.seen = time.monotonic()

    def trial(self, live: Live, body: TrialRequest, tab) -> dict:
        """``POST /api/trial``: the posted row checked against its planned trial, written
        and fsync'ed; a stored trial's same answer is a duplicate, another answer 409.

        Parameters
        ----------
        live : Live
            The session of the request's token (:meth:`live_of`).
        body : TrialRequest
            The posted trial.
        tab : str or None
            The tab id of the ``X-Affectlab-Tab`` header (the body's comes first).
        """
        from ..counterbalance import assign
        from ..datafiles import _cell
        from ..session.items import ItemState
        from ..session.trials import ItemTrial

        with self.lock:
            self._own_tab(live, body.tab or tab)
            if live.completed:
                raise OnlineError("the session is complete; nothing more is recorded", 409)
            trials = plans.planned_trials(self.study, live.pid, live.session, live.rows)
            by_index = {t.trial_index: t for t in trials}
            trial = by_index.get(body.trial_index)
            if trial is None:
                raise OnlineError(f"trial_index: {body.trial_index} is not in this session's plan (0 to "
                                  f"{max(by_index)})", 400)
            stored = {int(r["trial_index"]): r for r in live.rows}
            earlier = [r for r in live.rows if int(r["trial_index"]) != body.trial_index]
            loop = None if isinstance(trial, ItemTrial) else self.facts[str(trial.stimulus.file)]["duration_s"]
            row = lab_row(self.study, trial, body.row, pid=live.pid, session=live.session, attempt=live.attempt,
                          balance=assign(self.study, live.pid), state=ItemState.from_rows(earlier),
                          received_utc=now_iso(), loop_s=loop)
            if body.trial_index in stored:
                if same_answer(stored[body.trial_index], row):
                    return {"ok": True, "trial_index": body.trial_index, "duplicate": True}
                raise OnlineError(f"trial {body.trial_index} is stored with another answer; it is not changed", 409)
            live.writer.write_row(row)
            live.rows.append({k: _cell(row.get(k, "n/a")) for k in row})
            return {"ok": True, "trial_index": body.trial_index, "duplicate": False}

    def missing(self, live: Live) -> list:
        """The trial indices still to be stored: planned trials and repeats, but no item
        whose ``ask_if`` the stored answers do not meet.

        Parameters
        ----------
        live : Live
            The session of the request's token (:meth:`live_of`).
        """
        from ..session.items import ItemState
        from ..session.trials import ItemTrial

        state, done = ItemState.from_rows(live.rows), {int(r["trial_index"]) for r in live.rows}
        return [t.trial_index for t in plans.planned_trials(self.study, live.pid, live.session, live.rows)
                if t.trial_index not in done and not (isinstance(t, ItemTrial) and not state.asked(t.item))]

    def finish(self, live: Live, tab) -> dict:
        """``POST /api/finish``: once every planned trial is stored, the session is marked
        completed and Prolific's completion address given (null for another platform).

        Parameters
        ----------
        live : Live
            The session of the request's token (:meth:`live_of`).
        tab : str or None
            The tab id of the ``X-Affectlab-Tab`` header (the body's comes first).
        """
        with self.lock:
            self._own_tab(live, tab)
            missing = self.missing(live)
            if missing:
                shown = ", ".join(map(str, missing[:10])) + (" ..." if len(missing) > 10 else "")
                raise OnlineError(f"{len(missing)} trial(s) not stored yet: {shown}; send them first", 409)
            if not live.completed:
                mark_completed(live.sidecar, now_iso())
                live.writer.close()
                live.completed = True
            url = (f"https://app.prolific.com/submissions/complete?cc={self.completion_code}"
                   if self.completion_code and live.platform == "prolific" else None)
            return {"ok": True, "completion_url": url}

    def close(self) -> None:
        """Close every open session file (the server stops)."""
        with self.lock:
            for live in self.live.values():
                if live.writer is not None:
                    live.writer.close()


def _need_tab(tab):
    if tab is None:
        raise OnlineError("tab: every request of a session names its tab (in the body or the X-Affectlab-Tab "
                          "header); got none")
    return tab


def _consent_form(study, facts):
    from ..session.runner import consent_text

    pid = study.participants[0] if study.participants else "P001"
    return consent_text(study, study.trials(pid, 1), facts)[0]


# -- the app ---------------------------------------------------------------------------------
def _api(online: OnlineStudy, handler, model=None, *, token: bool = True, pilot: bool = False):
    """An endpoint: the body parsed with ``model``, the token's session found, ``handler``
    run in a worker thread (with ``pilot``, given the pilot token header too); every error
    one JSON line."""
    async def endpoint(request):
        try:
            body = None
            if model is not None:
                # a page of another site can post text/plain without asking: JSON only, which it cannot
                kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
                if kind != "application/json":
                    return _error(415, f"Content-Type: must be application/json; got {kind[:40]!r}")
                raw = await request.body()
                try:
                    body = model.model_validate_json(raw)
                except ValidationError as exc:
                    return _error(422, one_line(exc))
            tab = request.headers.get(TAB_HEADER)
            if tab is not None and not re.fullmatch(r"[A-Za-z0-9_-]{8,64}", tab):
                return _error(400, "X-Affectlab-Tab: must be 8 to 64 letters, digits, '_' or '-'")
            args = [body, tab] if model is not None else [tab]
            if pilot:
                args.append(request.headers.get(PILOT_HEADER))
            if token:
                live = await run_in_threadpool(online.live_of, request.headers.get(TOKEN_HEADER, ""), tab)
                args = [live] + args
            return JSONResponse(await run_in_threadpool(handler, *args))
        except OnlineError as exc:
            return _error(exc.status, str(exc))
        except RowError as exc:
            return _error(422, str(exc))
        except WithdrawnError as exc:
            return _error(410, str(exc))
        except BusyError as exc:
            return _error(503, str(exc))
        except AffectlabError as exc:
            return _error(400, str(exc))
    return endpoint


def create_app(online: OnlineStudy, *, allow_hosts=(), rate: float = 20.0, burst: int = 200) -> Starlette:
    """The online server's ASGI app.

    Parameters
    ----------
    online : OnlineStudy
        The study served.
    allow_hosts : iterable of str, default ()
        Host names served besides 127.0.0.1 and localhost (a reverse proxy's).
    rate : float, default 20.0
        Requests per second per client address, on average.
    burst : int, default 200
        Requests a client may make at once.
    """
    site = online.site
    info = json.loads(json.dumps(online.info))

    async def study_file(request):
        path = online.files.get(request.path_params["path"])
        if path is None or not path.is_file():
            return _error(404, "not found")
        return FileResponse(path)

    async def page(request):
        index = site / "index.html"
        return FileResponse(index) if index.is_file() else _error(404, "the site has no index.html")

    async def not_found(request, exc):
        return _error(exc.status_code, exc.detail if isinstance(exc.detail, str) else "error")

    routes = [Route("/", page),
              Route("/api/study", lambda request: JSONResponse(info)),
              Route("/api/consent", _api(online, online.consent, ConsentRequest, token=False, pilot=True), methods=["POST"]),
              Route("/api/resume", _api(online, online.resume, ResumeRequest), methods=["POST"]),
              Route("/api/trial", _api(online, online.trial, TrialRequest), methods=["POST"]),
              Route("/api/finish", _api(online, online.finish), methods=["POST"])]
    if (site / "static").is_dir():
        routes.append(Mount("/static", StaticFiles(directory=site / "static"), name="static"))
    routes.append(Route("/{path:path}", study_file))
    hosts = ["127.0.0.1", "localhost", *allow_hosts]
    return Starlette(routes=routes, middleware=[Middleware(Guard, hosts=hosts, rate=rate, burst=burst)],
                     exception_handlers={HTTPException: not_found})


def serve(site, data, private=None, key_file=None, host: str = "127.0.0.1", port: int = 0, *, allow_hosts=(),
          completion_code: str | None = None, allow_pilot: bool = False, announce=print, ready=None,
          announce_pilot=None) -> None:
    """Serve the online study until interrupted; ``announce`` gets the address.

    Parameters
    ----------
    site : str or Path
        The site folder (``affectlab online build``).
    data : str or Path
        The study's BIDS data folder.
    private : str or Path, optional
        Consent records and the identity store; ``DATA.private`` by default.
    key_file : str or Path, optional
        The identity store's key.
    host : str, default "127.0.0.1"
        The address to listen on.
    port : int, default 0
        The TCP port (0: a free one).
    allow_hosts : iterable of str, default ()
        Host names served besides 127.0.0.1 and localhost (behind a reverse proxy).
    completion_code : str, optional
        Prolific's completion code.
    allow_pilot : bool, default False
        A pilot server: its sessions are ``affectlab online pilot``'s, written simulated
        (:class:`OnlineStudy`).
    announce : callable, default print
        Called with the address (one line).
    announce_pilot : callable, optional
        With ``allow_pilot``: called with the pilot token (``announce`` gets
        ``"pilot token: TOKEN"`` when omitted).
    ready : callable, optional
        Called with the uvicorn server once it is set up (a test stops it with
        ``server.should_exit = True``).
    """
    import uvicorn
    from filelock import FileLock, Timeout

    online = OnlineStudy(site, data, private, key_file, completion_code=completion_code, allow_pilot=allow_pilot)
    online.registry.ensure_private()
    lock = FileLock(str(online.registry.private_dir / "online.lock"), mode=0o600)
    try:
        lock.acquire(timeout=0)
    except Timeout:
        raise ParameterError(f"{data} is served by another online server already; stop it first") from None
    try:
        sock = bind(host, port)
        app = create_app(online, allow_hosts=allow_hosts)
        shown = f"[{host}]" if ":" in host else host
        announce(f"http://{shown}:{sock.getsockname()[1]}/")
        if online.pilot_token is not None:
            (announce_pilot or (lambda t: announce(f"pilot token: {t}")))(online.pilot_token)
        config = uvicorn.Config(app, log_level="warning", access_log=False, lifespan="off",
                                timeout_graceful_shutdown=2)
        server = uvicorn.Server(config)
        if ready is not None:
            ready(server)
        server.run(sockets=[sock])
    finally:
        online.close()
        lock.release()
