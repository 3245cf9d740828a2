"""Defences against attacks through the person's own browser, in every mode (single-user too).

One ASGI middleware, outermost, for HTTP requests and WebSocket handshakes alike:

1. **Host** (DNS rebinding): a page of ``evil.example`` whose name is made to resolve to
   127.0.0.1 reaches this server as ``Host: evil.example``; only the names the server is
   configured to serve are answered (:meth:`Settings.served_hosts
   <swarmatlas.config.Settings.served_hosts>`), anything else gets a 400.
2. **Origin** (CSRF, cross-site WebSockets): a state-changing request (any method but GET,
   HEAD, OPTIONS) or a WebSocket handshake that a browser sends from another site's page
   carries that page's ``Origin`` (or ``Sec-Fetch-Site: cross-site``); it is refused with a 403
   unless the origin is this server's own or one of ``cors_origins``. Requests without an
   ``Origin`` (command-line tools, scripts) are not from a page and pass.
3. **Size**: a request body over ``max_request_bytes`` is refused with a 413 (by its
   ``Content-Length`` at once, or while it streams in).

CORS stays off unless ``cors_origins`` is configured (no ``Access-Control-Allow-Origin`` is
ever sent otherwise), as Jupyter does for its local server.
"""

from __future__ import annotations

import json
from typing import Any
from urllib.parse import urlsplit

from starlette.datastructures import Headers
from starlette.types import ASGIApp, Message, Receive, Scope, Send

SAFE_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})


def host_name(host: str) -> str | None:
    """The name in a Host header (``"[::1]:8000"`` -> ``"::1"``), lowercased; None if bad."""
    try:
        parts = urlsplit(f"//{host}")
        _ = parts.port  # raises on a port that is not a number
    except ValueError:
        return None
    return parts.hostname


async def refuse(scope: Scope, receive: Receive, send: Send, status: int, detail: str) -> None:
    """Answer with ``{"detail"}`` (a WebSocket handshake: an HTTP denial when the server
    supports it, otherwise a close before accepting)."""
    body = json.dumps({"detail": detail}).encode()
    headers = [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]
    if scope["type"] == "websocket":
        if "websocket.http.response" in scope.get("extensions", {}):
            await send(
                {"type": "websocket.http.response.start", "status": status, "headers": headers}
            )
            await send({"type": "websocket.http.response.body", "body": body})
        else:
            await send({"type": "websocket.close", "code": 4000 + status, "reason": detail[:120]})
        return
    await send({"type": "http.response.start", "status": status, "headers": headers})
    await send({"type": "http.response.body", "body": body})


class RequestGuard:
    """Host, Origin and size checks in front of the whole app (see the module docstring)."""

    def __init__(
        self, app: ASGIApp, *, hosts: set[str] | None, cors_origins: list[str], max_body: int
    ) -> None:
        self.app = app
        self.hosts = hosts
        self.cors = {o.rstrip("/").lower() for o in cors_origins}
        self.max_body = max_body

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers = Headers(scope=scope)
        host = headers.get("host", "")
        name = host_name(host)
        if name is None or (self.hosts is not None and name not in self.hosts):
            served = "any" if self.hosts is None else ", ".join(sorted(self.hosts))
            await refuse(
                scope,
                receive,
                send,
                400,
                f"this server does not serve the host {host!r} (it serves {served}); to serve "
                "another name, add it to SWARMATLAS_ALLOWED_HOSTS or serve --allowed-hosts",
            )
            return
        unsafe = scope["type"] == "websocket" or scope.get("method", "GET") not in SAFE_METHODS
        if unsafe:
            problem = self.cross_site(headers, host)
            if problem is not None:
                await refuse(scope, receive, send, 403, problem)
                return
        if scope["type"] == "http" and scope.get("method") not in SAFE_METHODS:
            await self.limited(scope, receive, send, headers)
            return
        await self.app(scope, receive, send)

    def cross_site(self, headers: Headers, host: str) -> str | None:
        """Why a request came from another site's page, or None when it did not."""
        origin = headers.get("origin")
        if origin is not None:
            clean = origin.rstrip("/").lower()
            if clean in self.cors:
                return None
            if clean != "null" and urlsplit(clean).netloc == host.lower():
                return None
            return (
                f"a request from a page of {origin} is refused: only this server's own pages "
                "(or SWARMATLAS_CORS_ORIGINS) may change things here or open its event streams"
            )
        if headers.get("sec-fetch-site") == "cross-site":
            return "a request from another site's page is refused"
        return None

    async def limited(self, scope: Scope, receive: Receive, send: Send, headers: Headers) -> None:
        """Pass the request on with its body read in full, unless it is too large."""
        too_big = f"the request body is larger than the limit of {self.max_body} bytes"
        length = headers.get("content-length")
        if length is not None and length.isdigit() and int(length) > self.max_body:
            await refuse(scope, receive, send, 413, too_big)
            return
        chunks: list[bytes] = []
        size = 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.max_body:
                await refuse(scope, receive, send, 413, too_big)
                return
            chunks.append(chunk)
            if not message.get("more_body", False):
                break
        body = b"".join(chunks)
        replayed = False

        async def replay() -> Message:
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)


def guard_options(settings: Any) -> dict[str, Any]:
    """The middleware's options from :class:`~swarmatlas.config.Settings`."""
    return {
        "hosts": settings.served_hosts(),
        "cors_origins": list(settings.cors_origins),
        "max_body": int(settings.max_request_bytes),
    }
