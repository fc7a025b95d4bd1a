"""The online server's guard: what every request passes before a route sees it (the
Host and Origin checks, the body limit while it streams, a rate limit per client
address) and the security headers on every response; each refusal one JSON line,
``{"error": "..."}`` (:mod:`studies.online.server`).

The rate limit is a token bucket per client address written here (a dozen lines):
neither ``slowapi`` nor ``limits`` is a dependency, and one bucket per address is all
that is needed. Behind a reverse proxy on the same machine uvicorn takes the client's
address from ``X-Forwarded-For`` (its ``forwarded_allow_ips`` default, 127.0.0.1).
"""
from __future__ import annotations

import threading
import time

from starlette.responses import JSONResponse

from motion_core.errors import ParameterError

from ..body_limit import BodyLimit

MAX_BODY = 64 << 10
SECURITY_HEADERS = [
    (b"content-security-policy", b"default-src 'self'; img-src 'self' data: blob:; media-src 'self' blob:; "
                                 b"object-src 'none'; base-uri 'none'; frame-ancestors 'none'; form-action 'none'"),
    (b"x-content-type-options", b"nosniff"), (b"referrer-policy", b"no-referrer"),
    (b"cache-control", b"no-store"), (b"cross-origin-opener-policy", b"same-origin")]


def json_error(status: int, text: str, **headers) -> JSONResponse:
    """An error answer: ``{"error": text}`` on one line (at most 500 characters).

    Parameters
    ----------
    status : int
        The HTTP status.
    text : str
        What went wrong; its line breaks become spaces.
    **headers
        Response headers (e.g. ``retry-after``).
    """
    return JSONResponse({"error": " ".join(str(text).split())[:500]}, status_code=status, headers=headers or None)


class Guard:
    """ASGI middleware: the Host check, the body limit while it streams, the rate limit per
    client address, and the security headers on every response; each refusal one JSON line.

    Parameters
    ----------
    app : ASGI app
        The routes.
    hosts : iterable of str
        The Host names served (without port).
    limit : int
        The largest body, bytes.
    rate : float
        Requests per second each client address may make on average.
    burst : int
        How many it may make at once.
    """

    def __init__(self, app, hosts, limit: int = MAX_BODY, rate: float = 20.0, burst: int = 200):
        self.app, self.hosts, self.limit = app, set(hosts), limit
        self.rate, self.burst, self.buckets, self.lock = rate, burst, {}, threading.Lock()

    def _allowed(self, client: str) -> bool:
        """A token bucket per client: ``burst`` tokens, ``rate`` added per second."""
        now = time.monotonic()
        with self.lock:
            tokens, then = self.buckets.get(client, (float(self.burst), now))
            tokens = min(float(self.burst), tokens + (now - then) * self.rate)
            if len(self.buckets) > 10000:   # forget idle clients rather than grow without end
                self.buckets = {k: v for k, v in self.buckets.items() if now - v[1] < 60}
            self.buckets[client] = (tokens - 1, now) if tokens >= 1 else (tokens, now)
            return tokens >= 1

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)

        async def secured(message):
            if message["type"] == "http.response.start":
                message["headers"] = list(message.get("headers", [])) + SECURITY_HEADERS
            await send(message)

        headers = dict(scope["headers"])
        host = headers.get(b"host", b"").decode("latin-1").rsplit(":", 1)[0].strip("[]").lower()
        if host not in self.hosts:
            return await json_error(400, f"host {host[:60]!r} is not served")(scope, receive, secured)
        origin = headers.get(b"origin")
        if origin is not None:   # a request a page of another origin makes (the browser says so)
            named = origin.decode("latin-1").split("://", 1)[-1].rsplit(":", 1)[0].strip("[]").lower()
            if named not in self.hosts:
                return await json_error(403, f"origin {named[:60]!r} is not served")(scope, receive, secured)
        client = (scope.get("client") or ("?", 0))[0]
        if not self._allowed(client):
            return await json_error(429, "too many requests; wait a moment", **{"retry-after": "2"})(
                scope, receive, secured)
        await BodyLimit(self.app, self.limit, json_error)(scope, receive, secured)


def bind(host: str, port: int):
    """A listening socket on ``host``:``port`` (0: a free port).

    Parameters
    ----------
    host : str
        The address to listen on (127.0.0.1 by default; behind a reverse proxy, still it).
    port : int
        The TCP port.

    Raises
    ------
    ParameterError
        If it cannot be listened on.
    """
    import socket

    sock = socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError as exc:
        sock.close()
        raise ParameterError(f"--host {host} --port {port}: cannot listen there ({exc.strerror}); pick another "
                             f"port or 0 for a free one") from None
    sock.listen(128)
    return sock
