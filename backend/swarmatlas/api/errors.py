"""Error handlers: every 4xx body is ``{"detail": "<a sentence naming the field>", ...}``."""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse

from swarmatlas.genome import GenomeError
from swarmatlas.sessions.errors import SessionError
from swarmatlas.store.repo import NotFoundError, StoreError

_SKIP_LOC = {"body", "query", "path"}
_MODES = {"hil-ns", "swarm-chemistry", "hil-rand", "automated"}


def _field(loc: tuple[Any, ...] | list[Any]) -> str:
    parts = [str(p) for p in loc if str(p) not in _SKIP_LOC and str(p) not in _MODES]
    if not parts:
        return "body"
    out = parts[0]
    for p in parts[1:]:
        out += f"[{p}]" if p.isdigit() else f".{p}"
    return out


def _sentence(err: dict[str, Any]) -> str:
    field = _field(err.get("loc", ()))
    msg = str(err.get("msg", "is invalid"))
    msg = msg.removeprefix("Value error, ").removeprefix("Assertion failed, ")
    kind = err.get("type", "")
    if kind == "missing":
        return f"{field} is required"
    if kind == "extra_forbidden":
        return f"{field} is not a known field of this request"
    if kind == "union_tag_invalid":
        tag = (err.get("ctx") or {}).get("tag")
        return f"mode must be one of {', '.join(sorted(_MODES))}, got {tag!r}"
    if kind == "union_tag_not_found":
        return f"mode is required, one of {', '.join(sorted(_MODES))}"
    text = f"{field}: {msg[0].lower() + msg[1:] if msg else msg}"
    if "input" in err and kind not in {"value_error"} and not isinstance(err["input"], dict):
        got = err["input"]
        if not isinstance(got, list) or len(got) <= 20:
            text += f" (got {got!r})"
    return text


def _json_safe(errors: list[Any]) -> list[dict[str, Any]]:
    out = []
    for e in errors:
        out.append({"loc": [str(x) for x in e.get("loc", ())], "msg": str(e.get("msg", ""))})
    return out


async def _validation(_: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    errors = list(exc.errors())
    tag_errors = [e for e in errors if e.get("type", "").startswith("union_tag")]
    chosen = tag_errors or errors
    detail = "; ".join(dict.fromkeys(_sentence(e) for e in chosen)) or "invalid request"
    return JSONResponse(status_code=422, content={"detail": detail, "errors": _json_safe(errors)})


async def _not_found(_: Request, exc: Exception) -> JSONResponse:
    return JSONResponse(status_code=404, content={"detail": str(exc).strip("'\"")})


async def _unprocessable(_: Request, exc: Exception) -> JSONResponse:
    return JSONResponse(status_code=422, content={"detail": str(exc)})


async def _session(_: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, SessionError)
    return JSONResponse(status_code=exc.status_code, content={"detail": str(exc)})


def install_error_handlers(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, _validation)
    app.add_exception_handler(NotFoundError, _not_found)
    app.add_exception_handler(StoreError, _unprocessable)
    app.add_exception_handler(GenomeError, _unprocessable)
    app.add_exception_handler(SessionError, _session)
