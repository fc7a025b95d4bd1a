"""A request body limit for affectlab's web servers (the expert editor and the online
server), applied while the body streams.

Written here, not taken from Starlette: Starlette has no body limit of its own, and
uvicorn's ``--limit-concurrency`` and ``h11_max_incomplete_event_size`` bound connections
and headers, not bodies.
"""
from __future__ import annotations

__all__ = ["BodyLimit"]


class BodyTooLarge(Exception):
    """Raised inside the app when the bytes received pass the limit."""


class BodyLimit:
    """ASGI middleware: a body over ``limit`` bytes answers 413 as soon as it is known,
    from its Content-Length, or for a chunked body as the bytes that have arrived pass
    the limit; the rest is never read (uvicorn then closes the connection).

    Parameters
    ----------
    app : ASGI app
        The routes.
    limit : int
        The largest body, bytes.
    error : callable
        ``error(status, text, **headers)`` -> an ASGI response: how this server says what
        went wrong (plain text for the editor, one JSON line for the online server).
    """

    def __init__(self, app, limit: int, error):
        self.app, self.limit, self.error = app, limit, error

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        # "connection: close" makes uvicorn drop the connection rather than read on to the end
        too_large = self.error(413, f"request body over {self.limit} bytes", connection="close")
        declared = dict(scope["headers"]).get(b"content-length")
        if declared is not None:
            if not declared.isdigit():
                return await self.error(400, "Content-Length is not a number")(scope, receive, send)
            if int(declared) > self.limit:
                return await too_large(scope, receive, send)
        received, started = 0, False

        async def counted():
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.limit:
                    raise BodyTooLarge
            return message

        async def watched(message):
            nonlocal started
            started = started or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.app(scope, counted, watched)
        except BodyTooLarge:
            if started:  # pragma: no cover - every endpoint reads its body before answering
                raise
            await too_large(scope, receive, send)
