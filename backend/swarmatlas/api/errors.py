"""Errors at the HTTP boundary: every kind of error mapped to one status, every body one shape.

- :class:`~swarmatlas.errors.InvalidInputError` (and a request the schema refuses) -> 422,
- :class:`~swarmatlas.errors.NotFoundError` -> 404,
- :class:`~swarmatlas.errors.ConflictError` -> 409,
- :class:`~swarmatlas.errors.NotAuthenticatedError` -> 401 with ``WWW-Authenticate: Bearer``,
- a method a path does not have -> 405 with an ``Allow`` header listing every method it has.

What the guard and the token check answer before any route runs (400 for a host the server does
not serve, 401, 403 for a request from another site's page, 413 for a body too large) is
documented on every operation by :mod:`swarmatlas.api.openapi`.

Every error body is ``{"detail": "<a sentence naming the field and what is allowed>"}``; a 422
adds ``field`` when one field is to blame and, for schema errors, ``errors`` (each ``loc`` and
``msg``). :func:`responses` documents exactly these on each route.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from swarmatlas.errors import (
    ConflictError,
    InvalidInputError,
    NotAuthenticatedError,
    NotFoundError,
)
from swarmatlas.sessions.vocabulary import MODES


class ErrorPublic(BaseModel):
    """Every 4xx body."""

    detail: str = Field(description="what was wrong and what is allowed")


class ErrorItem(BaseModel):
    loc: list[str]
    msg: str


class ValidationErrorPublic(ErrorPublic):
    """A 422 body: ``field`` names the field to blame; ``errors`` lists the schema's findings."""

    field: str | None = None
    errors: list[ErrorItem] | None = None


_DESCRIPTIONS = {
    400: "the Host header names a host this server does not serve",
    401: "a token is needed (an admin token is configured), or the token is not valid or revoked",
    403: "the request came from another site's page (Origin), which may not change things here",
    413: "the request body is larger than the server's limit",
    404: "an id or a name in the request does not exist",
    409: "the request is not possible in the current state (see detail)",
    422: "a value is not allowed (detail names the field and what is allowed)",
}


def responses(*codes: int, **described: str) -> dict[int | str, dict[str, Any]]:
    """The ``responses=`` of a route that can answer with these error statuses.

    Keyword arguments ``e404="..."`` override a status's description.
    """
    out: dict[int | str, dict[str, Any]] = {}
    for code in codes:
        model = ValidationErrorPublic if code == 422 else ErrorPublic
        text = described.get(f"e{code}", _DESCRIPTIONS[code])
        out[code] = {"model": model, "description": text}
    return out


_SKIP_LOC = {"body", "query", "path"}
_UNION_TAGS = {*MODES, "tile", "run", "likert", "free-text"}


def _field(loc: tuple[Any, ...] | list[Any]) -> str:
    parts = [str(p) for p in loc if str(p) not in _SKIP_LOC and str(p) not in _UNION_TAGS]
    parts = [p for p in parts if not p.startswith(("function-", "tagged-union"))]
    if not parts:
        return "body"
    out = parts[0]
    for p in parts[1:]:
        out += f"[{p}]" if p.isdigit() else f".{p}"
    return out


def sentence(err: dict[str, Any]) -> str:
    """One schema error as a sentence naming the field."""
    return _sentence(err)


def _sentence(err: dict[str, Any]) -> str:
    field = _field(err.get("loc", ()))
    msg = str(err.get("msg", "is invalid"))
    msg = msg.removeprefix("Value error, ").removeprefix("Assertion failed, ")
    kind = err.get("type", "")
    if kind == "missing":
        return f"{field} is required"
    if kind == "extra_forbidden":
        return f"{field} is not a known field of this request"
    if kind == "json_invalid":
        return "the body is not valid JSON"
    if kind == "union_tag_invalid":
        tag = (err.get("ctx") or {}).get("tag")
        return f"mode must be one of {', '.join(sorted(MODES))}, got {tag!r}"
    if kind == "union_tag_not_found":
        return f"mode is required, one of {', '.join(sorted(MODES))}"
    text = f"{field}: {msg[0].lower() + msg[1:] if msg else msg}"
    if "input" in err and kind not in {"value_error"} and not isinstance(err["input"], dict):
        got = err["input"]
        if not isinstance(got, list) or len(got) <= 20:
            text += f" (got {got!r})"
    return text


async def _validation(_: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    errors = list(exc.errors())
    tag_errors = [e for e in errors if e.get("type", "").startswith("union_tag")]
    chosen = tag_errors or errors
    detail = "; ".join(dict.fromkeys(_sentence(e) for e in chosen)) or "invalid request"
    items = [
        {"loc": [str(x) for x in e.get("loc", ())], "msg": str(e.get("msg", ""))} for e in errors
    ]
    field = _field(chosen[0].get("loc", ())) if len(chosen) == 1 else None
    return JSONResponse(
        status_code=422, content={"detail": detail, "field": field, "errors": items}
    )


async def _invalid(_: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, InvalidInputError)
    return JSONResponse(status_code=422, content={"detail": str(exc), "field": exc.field})


async def _not_found(_: Request, exc: Exception) -> JSONResponse:
    return JSONResponse(status_code=404, content={"detail": str(exc)})


async def _conflict(_: Request, exc: Exception) -> JSONResponse:
    return JSONResponse(status_code=409, content={"detail": str(exc)})


async def _unauthenticated(_: Request, exc: Exception) -> JSONResponse:
    return JSONResponse(
        status_code=401, content={"detail": str(exc)}, headers={"WWW-Authenticate": "Bearer"}
    )


_METHODS = ("GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS", "TRACE")


def allowed_methods(app: FastAPI, scope: dict[str, Any]) -> set[str]:
    """Every method some route serves at this request's path (API paths: API routes only)."""
    path = scope.get("path", "")
    routes = [
        r
        for r in app.router.routes
        if not (path.startswith("/api") and getattr(r, "path", None) == "/{path:path}")
    ]  # the frontend's catch-all serves pages, not API paths
    allowed = set()
    for method in _METHODS:
        probe = {**scope, "type": "http", "method": method}
        if any(route.matches(probe)[0] is Match.FULL for route in routes):
            allowed.add(method)
    return allowed


async def _http(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, StarletteHTTPException)
    if exc.status_code == 405:
        allowed = allowed_methods(request.app, dict(request.scope))
        if not allowed:
            return JSONResponse(status_code=404, content={"detail": f"no route {request.url.path}"})
        allow = ", ".join(sorted(allowed))
        detail = f"{request.method} is not a method of {request.url.path}; it has {allow}"
        return JSONResponse(status_code=405, content={"detail": detail}, headers={"Allow": allow})
    detail = exc.detail if isinstance(exc.detail, str) else str(exc.detail)
    status = 422 if exc.status_code == 400 else exc.status_code  # e.g. a body that is not JSON
    return JSONResponse(status_code=status, content={"detail": detail}, headers=exc.headers)


def install_error_handlers(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, _validation)
    app.add_exception_handler(InvalidInputError, _invalid)
    app.add_exception_handler(NotFoundError, _not_found)
    app.add_exception_handler(ConflictError, _conflict)
    app.add_exception_handler(NotAuthenticatedError, _unauthenticated)
    app.add_exception_handler(StarletteHTTPException, _http)
