"""Who is calling: the owner (single-user mode), the researcher (admin token) or a participant.

A request carries its token as ``Authorization: Bearer TOKEN`` or, from the browser, in the
``swarmatlas_token`` cookie that ``POST /api/login`` sets (HttpOnly, SameSite=Strict, so no
script and no other site's page can use it). :class:`Authenticator`, an ASGI middleware in
front of every ``/api`` route (and the event WebSockets), decides before anything else is read:

- the admin token (compared in constant time) -> the researcher, who may call everything;
- a participant's token (looked up by its SHA-256) -> that participant, whose reach
  :mod:`swarmatlas.api.access` limits to their own study, sessions, discoveries and renders;
  a revoked one is a 401;
- no token: with an admin token configured, a 401 (``WWW-Authenticate: Bearer``); without
  one, the owner: the single-user app of before, everything reachable (the server refuses to
  listen beyond loopback then, see ``swarmatlas serve``);
- a token that is neither: a 401, in every mode.

The public routes need no token: ``/api/health`` (a container's health check),
``/api/auth`` (who am I, is a login needed), ``/api/login`` and ``/api/logout``.
"""

from __future__ import annotations

import hmac
import json
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from fastapi import Depends
from starlette.datastructures import Headers
from starlette.requests import HTTPConnection
from starlette.types import ASGIApp, Receive, Scope, Send

from swarmatlas.api.guard import refuse
from swarmatlas.errors import NotAuthenticatedError
from swarmatlas.store import studies as study_rows
from swarmatlas.studies.definition import suggestion_mode
from swarmatlas.studies.participants import hash_token

COOKIE = "swarmatlas_token"
PUBLIC_PATHS = frozenset({"/api/health", "/api/auth", "/api/login", "/api/logout"})
CALLER_KEY = "swarmatlas.caller"
AUTH_ERROR_KEY = "swarmatlas.auth_error"
#: The largest token looked at (anything longer is not a token of ours).
MAX_TOKEN = 512

Role = Literal["owner", "admin", "participant"]


@dataclass(frozen=True)
class Caller:
    """The identity of a request. Participants carry what their reach is checked against."""

    role: Role
    participant_id: int | None = None
    study_id: int | None = None
    taxonomy_id: int | None = None
    code: str | None = None
    show_gallery: bool = False
    #: the label suggestions the caller may get (a study's setting for its participants)
    suggestions: Literal["prior", "own", "off"] = "prior"

    @property
    def is_participant(self) -> bool:
        return self.role == "participant"


OWNER = Caller(role="owner")
ADMIN = Caller(role="admin")


def request_token(headers: Headers) -> str | None:
    """The bearer token of a request, else its cookie's; None when there is neither."""
    auth = headers.get("authorization")
    if auth is not None:
        scheme, _, value = auth.partition(" ")
        return value.strip() if scheme.lower() == "bearer" else auth
    for part in headers.get("cookie", "").split(";"):
        name, _, value = part.strip().partition("=")
        if name == COOKIE and value:
            return value.strip().strip('"')
    return None


def identify(state: Any, token: str | None) -> Caller:
    """The caller a token stands for.

    Raises:
        NotAuthenticatedError: no token where one is needed, an unknown or revoked token.
    """
    secret: str | None = state.admin_secret
    if token is None:
        if secret is None:
            return OWNER
        raise NotAuthenticatedError(
            "this server needs a token: send Authorization: Bearer <admin token> (or log in "
            "at /login), or open your participant link"
        )
    if secret is not None and hmac.compare_digest(token.encode(), secret.encode()):
        return ADMIN
    if len(token) <= MAX_TOKEN:
        with state.services.db() as db:
            person = study_rows.participant_by_token(db, token_hash=hash_token(token))
            if person is not None:
                if person.revoked_at is not None:
                    raise NotAuthenticatedError(
                        "this participant link was revoked; ask the researcher for a new one"
                    )
                study = study_rows.get_study(db, study_id=person.study_id)
                return Caller(
                    role="participant",
                    participant_id=person.id,
                    study_id=person.study_id,
                    taxonomy_id=person.taxonomy_id,
                    code=person.code,
                    show_gallery=study.show_gallery,
                    suggestions=suggestion_mode(study),
                )
    raise NotAuthenticatedError("the token is not valid (log out, then log in or open your link)")


class Authenticator:
    """Sets the caller of every ``/api`` request (401 where a token is needed and missing)."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        path = scope.get("path", "")
        if scope["type"] not in ("http", "websocket") or not (
            path == "/api" or path.startswith("/api/")
        ):
            await self.app(scope, receive, send)
            return
        state = scope["app"].state.swarmatlas
        try:
            scope[CALLER_KEY] = identify(state, request_token(Headers(scope=scope)))
        except NotAuthenticatedError as exc:
            if path not in PUBLIC_PATHS:
                await self.unauthorized(scope, receive, send, str(exc))
                return
            scope[CALLER_KEY] = None
            scope[AUTH_ERROR_KEY] = str(exc)
        await self.app(scope, receive, send)

    @staticmethod
    async def unauthorized(scope: Scope, receive: Receive, send: Send, detail: str) -> None:
        if scope["type"] == "websocket":
            await refuse(scope, receive, send, 401, detail)
            return
        body = json.dumps({"detail": detail}).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 401,
                "headers": [
                    (b"content-type", b"application/json"),
                    (b"content-length", str(len(body)).encode()),
                    (b"www-authenticate", b"Bearer"),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})


def get_caller(conn: HTTPConnection) -> Caller:
    """The caller (only public routes can be reached without one: they get the owner's
    identity only when no token is needed)."""
    caller = conn.scope.get(CALLER_KEY)
    if caller is None:
        raise NotAuthenticatedError(conn.scope.get(AUTH_ERROR_KEY) or "a token is needed")
    assert isinstance(caller, Caller)
    return caller


def optional_caller(conn: HTTPConnection) -> Caller | None:
    """The caller of a public route (None: a token was needed, or was not valid)."""
    caller = conn.scope.get(CALLER_KEY)
    return caller if isinstance(caller, Caller) else None


CallerDep = Annotated[Caller, Depends(get_caller)]
OptionalCallerDep = Annotated[Caller | None, Depends(optional_caller)]
