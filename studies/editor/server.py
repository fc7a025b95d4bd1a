"""The editor's web server: Starlette routes served by uvicorn on 127.0.0.1 only.

Safe by default: a random token, printed in the address's fragment (``#token=``, which a
browser never sends to a server); the page keeps it (in the tab's sessionStorage, which
only this origin, port included, can read), removes it from the address bar and sends it
in the ``X-Affectlab-Token`` header of every API call. No cookie is ever set: a browser
sends every cookie of 127.0.0.1 to every server there, whatever its port, so any local
page would receive it. Without the header every ``/api/`` route answers 403; only the page
and its static files (code and styles, nothing about the clip, the study or any expert)
are served without it. Only the Host names 127.0.0.1 and localhost are served (no DNS
rebinding); bodies are limited to 1 MiB while they stream (:class:`BodyLimit`) and parsed
by the pydantic models of :mod:`studies.editor.schemas`; no path comes from the page (see
:mod:`studies.editor.sessions`); a save from a tab that is behind answers 409.
"""
from __future__ import annotations

import hmac
import json
import secrets
import socket

from pydantic import ValidationError
from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.middleware import Middleware
from starlette.middleware.trustedhost import TrustedHostMiddleware
from starlette.responses import FileResponse, JSONResponse, PlainTextResponse
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from motion_core.errors import AffectlabError
from motion_core.infrastructure.shipped import shipped_path

from ..body_limit import BodyLimit as _BodyLimit
from .schemas import SetRequest, StartRequest, StepRequest, WorkRequest, one_line
from .sessions import EditorError, PathRefused, SessionStore, StaleRevision, check_expert
from .source import EditorSource, clip_payload
from motion_core.infrastructure.docs import fill_doc

TOKEN_HEADER = "x-affectlab-token"
PUBLIC = ("/", "/static/")
"""What is served without the token: the page (``index.html``) and ``static/`` (its
scripts, styles and the vendored libraries), files of the package that hold nothing of a
session. Everything under ``/api/`` (the clip, the study's name, the experts' sets) needs it."""
MAX_BODY = 1 << 20
SECURITY_HEADERS = [
    (b"content-security-policy", b"default-src 'self'; img-src 'self' data: blob:; object-src 'none'; "
                                 b"base-uri 'none'; frame-ancestors 'none'"),
    (b"x-content-type-options", b"nosniff"), (b"referrer-policy", b"no-referrer"),
    (b"cache-control", b"no-store")]


def _plain(status: int, text: str, **headers) -> PlainTextResponse:
    return PlainTextResponse(f"{status}: {text}", status_code=status, headers=headers)


class TokenGate:
    """ASGI middleware: refuse (403) a request for anything but :data:`PUBLIC` without the
    token in its header, and add the security headers to every response."""

    def __init__(self, app, token: str):
        self.app, self.token = app, token

    def _public(self, path: str) -> bool:
        return path == PUBLIC[0] or path.startswith(PUBLIC[1])

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)

        async def send_secured(message):
            if message["type"] == "http.response.start":
                message["headers"] = list(message.get("headers", [])) + SECURITY_HEADERS
            await send(message)

        given = dict(scope["headers"]).get(TOKEN_HEADER.encode(), b"")
        if not (hmac.compare_digest(given, self.token.encode()) or
                (scope["method"] in ("GET", "HEAD") and self._public(scope["path"]))):
            return await _plain(403, "this editor needs its token; open the address it printed when it "
                                     "started")(scope, receive, send_secured)
        await self.app(scope, receive, send_secured)


class BodyLimit(_BodyLimit):
    """:class:`studies.body_limit.BodyLimit` at the editor's :data:`MAX_BODY`, refusing in
    plain text."""

    def __init__(self, app, limit: int = MAX_BODY):
        super().__init__(app, limit, _plain)


def _api(handler, model=None):
    """An endpoint that parses the body with ``model``, runs ``handler(request, body)`` in
    a worker thread and answers JSON; errors answer one line under "error"."""
    async def endpoint(request):
        try:
            body = None
            if model is not None:
                raw = await request.body()   # at most MAX_BODY: BodyLimit stops a longer one
                try:
                    body = model.model_validate_json(raw)
                except ValidationError as exc:
                    return JSONResponse({"error": one_line(exc)}, status_code=422)
            return JSONResponse(await run_in_threadpool(handler, request, body))
        except PathRefused as exc:
            return JSONResponse({"error": str(exc)}, status_code=403)
        except StaleRevision as exc:
            return JSONResponse({"error": str(exc), "stale": True}, status_code=409)
        except (EditorError, AffectlabError) as exc:
            return JSONResponse({"error": str(exc)}, status_code=400)
    return endpoint


class _Handlers:
    """The API's actions on one source and sessions store; each takes the request and its
    parsed body and returns what is sent back as JSON."""

    def __init__(self, source: EditorSource, store: SessionStore):
        self.source, self.store = source, store

    def _view(self, expert_id, session):
        current = None
        if session.current is not None and self.store.path(expert_id, f"{session.current}.json").exists():
            current = self.store.load_set(expert_id, session.current)
        return {"session": json.loads(session.model_dump_json()), "saved": self.store.saved_sets(expert_id),
                "current_set": current}

    def start(self, request, body: StartRequest):
        return self._view(body.expert, self.store.open(body.expert))

    def session(self, request, _):
        expert_id = check_expert(request.path_params["expert"])
        session = self.store.read(expert_id)
        if session is None:
            raise EditorError(f"expert {expert_id!r} has no session")
        return self._view(expert_id, session)

    def heartbeat(self, request, body: StepRequest):
        self.store.heartbeat(request.path_params["expert"], body.step)
        return {"ok": True}

    def save(self, request, body: WorkRequest, *, finish=False):
        expert_id = request.path_params["expert"]
        return self._view(expert_id, self.store.save(expert_id, body.step, body.set, finish=finish,
                                                     revision=body.revision))

    def finish(self, request, body: WorkRequest):
        return self.save(request, body, finish=True)

    def load_set(self, request, _):
        return self.store.load_set(request.path_params["expert"], request.path_params["step"])

    def validate(self, request, body: SetRequest):
        self.store.check_dofs(body.set)
        body.set.to_feature_set()
        return {"set": body.set.model_dump()}

    def visibility(self, request, body: SetRequest):
        self.store.check_dofs(body.set)
        return self.source.visibility(body.set.to_feature_set())


def create_app(source: EditorSource, store: SessionStore, token: str, *, expert: str | None = None) -> Starlette:
    """The editor's ASGI app for ``source`` with sessions in ``store``.

    Parameters
    ----------
    source : EditorSource
        The neutral clip edited and its display.
    store : SessionStore
        The experts' sessions.
    token : str
        The secret every request must carry (the address announced holds it).
    expert : str, optional
        Open the page for this expert only; any expert by default.
    """
    payload = json.loads(json.dumps(clip_payload(source)))
    config = {"expert": expert, "source": source.file.name, "study": source.study}
    h = _Handlers(source, store)
    static = shipped_path("studies.editor", "static")
    routes = [
        Route("/", lambda request: FileResponse(static / "index.html")),
        Route("/api/clip", lambda request: JSONResponse(payload)),
        Route("/api/config", lambda request: JSONResponse(config)),
        Route("/api/session", _api(h.start, StartRequest), methods=["POST"]),
        Route("/api/session/{expert}", _api(h.session)),
        Route("/api/session/{expert}/heartbeat", _api(h.heartbeat, StepRequest), methods=["POST"]),
        Route("/api/session/{expert}/save", _api(h.save, WorkRequest), methods=["POST"]),
        Route("/api/session/{expert}/finish", _api(h.finish, WorkRequest), methods=["POST"]),
        Route("/api/session/{expert}/sets/{step}", _api(h.load_set)),
        Route("/api/validate", _api(h.validate, SetRequest), methods=["POST"]),
        Route("/api/visibility", _api(h.visibility, SetRequest), methods=["POST"]),
        Mount("/static", StaticFiles(directory=static), name="static"),
    ]
    middleware = [Middleware(TrustedHostMiddleware, allowed_hosts=["127.0.0.1", "localhost"]),
                  Middleware(TokenGate, token=token), Middleware(BodyLimit)]
    return Starlette(routes=routes, middleware=middleware)


def bind(port: int) -> socket.socket:
    """A listening socket on 127.0.0.1 (``port`` 0: a free one).

    Parameters
    ----------
    port : int
        The TCP port on 127.0.0.1; 0 picks a free one.

    Raises
    ------
    EditorError
        If the port cannot be listened on.
    """
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind(("127.0.0.1", port))
    except OSError as exc:
        sock.close()
        raise EditorError(f"--port {port}: cannot listen on 127.0.0.1:{port} ({exc.strerror}); "
                          f"pick another port or 0 for a free one") from None
    sock.listen(64)
    return sock


@fill_doc
def serve(source: EditorSource, sessions_dir, *, expert: str | None = None, port: int = 0,
          announce=print) -> None:
    """Run the editor until interrupted; ``announce`` gets the address to open.

    Parameters
    ----------
    source : EditorSource
        The neutral clip edited and its display (:func:`~studies.editor.source.load_source`).
    sessions_dir : str or Path
        The sessions folder (:func:`~studies.editor.sessions.check_sessions_folder`).
    %(expert)s
        Only this expert's page; any expert by default.
    port : int, default 0
        The TCP port on 127.0.0.1 (0: a free one).
    announce : callable, default print
        Called with the address to open (one line).
    """
    import uvicorn
    from filelock import FileLock, Timeout

    if expert is not None:
        check_expert(expert)
    store = SessionStore(sessions_dir, source.file, [d for d in source.neutral.dof_names if d.endswith("rotation")])
    lock = FileLock(str(store.root / ".editor.lock"))
    try:
        lock.acquire(timeout=0)
    except Timeout:
        raise EditorError(f"{store.root} is in use by another editor server; stop it first") from None
    try:
        token = secrets.token_urlsafe(24)
        sock = bind(port)
        app = create_app(source, store, token, expert=expert)
        url = f"http://127.0.0.1:{sock.getsockname()[1]}/" + (f"?expert={expert}" if expert else "") + f"#token={token}"
        announce(url)
        config = uvicorn.Config(app, log_level="warning", access_log=False, lifespan="off", timeout_graceful_shutdown=2)
        uvicorn.Server(config).run(sockets=[sock])
    finally:
        lock.release()
