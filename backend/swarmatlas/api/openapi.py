"""The OpenAPI schema, with what FastAPI cannot see: the WebSocket's events, and what the
guard and the token check answer before any route runs.

``/openapi.json`` is FastAPI's schema of the REST routes plus, under ``components.schemas``,
every event model of :mod:`swarmatlas.sessions.vocabulary` and their union ``SessionEvent``
(discriminated by ``type``), so ``frontend/src/api/schema.d.ts`` carries the event types too.
Every ``/api`` operation also documents 400 (a host not served), 401 (a token needed or not
valid; not on the public routes), 403 (state-changing ones: a request from another site's
page) and 413 (ones with a body: too large); with an admin token configured, the non-public
operations declare the bearer security scheme.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic import TypeAdapter

from swarmatlas.api.auth import COOKIE, PUBLIC_PATHS
from swarmatlas.api.errors import responses
from swarmatlas.sessions.vocabulary import SessionEvent

REF = "#/components/schemas/{model}"
METHODS = ("get", "put", "post", "patch", "delete")
SECURITY = {
    "bearer": {
        "type": "http",
        "scheme": "bearer",
        "description": "the admin token, or a participant's token (the browser sends it in the "
        f"HttpOnly cookie {COOKIE} that POST /api/login sets)",
    }
}


def _response(code: int) -> dict[str, Any]:
    entry = responses(code)[code]
    name = entry["model"].__name__
    return {
        "description": entry["description"],
        "content": {"application/json": {"schema": {"$ref": REF.format(model=name)}}},
    }


def add_guard_responses(schema: dict[str, Any], *, token_required: bool) -> None:
    """Document the guard's and the token check's answers on every ``/api`` operation."""
    for path, item in schema.get("paths", {}).items():
        if not path.startswith("/api"):
            continue
        public = path in PUBLIC_PATHS
        for method in METHODS:
            op = item.get(method)
            if op is None:
                continue
            out = op.setdefault("responses", {})
            codes = [400, *(() if public else (401,))]
            if method != "get":
                codes.append(403)
            if "requestBody" in op:
                codes.append(413)
            for code in codes:
                out.setdefault(str(code), _response(code))
            if token_required and not public:
                op["security"] = [{"bearer": []}]
    if token_required:
        schema.setdefault("components", {})["securitySchemes"] = SECURITY


def event_schemas() -> dict[str, Any]:
    """``{"SessionEvent": union, "<Event>": schema, ...}`` with refs into components."""
    schema = TypeAdapter(SessionEvent).json_schema(ref_template=REF)
    defs = schema.pop("$defs", {})
    return {**defs, "SessionEvent": schema}


def install_openapi(app: FastAPI, *, token_required: bool = False) -> None:
    """Serve the REST schema extended with the event models and the guard's answers (built
    once, on first request)."""

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            schema = get_openapi(
                title=app.title,
                version=app.version,
                description=app.description,
                routes=app.routes,
            )
            components = schema.setdefault("components", {}).setdefault("schemas", {})
            for name, part in event_schemas().items():
                components.setdefault(name, part)
            add_guard_responses(schema, token_required=token_required)
            app.openapi_schema = schema
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
