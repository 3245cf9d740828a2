"""The OpenAPI schema, with what FastAPI cannot see: the WebSocket's events.

``/openapi.json`` is FastAPI's schema of the REST routes plus, under ``components.schemas``,
every event model of :mod:`swarmatlas.sessions.vocabulary` and their union ``SessionEvent``
(discriminated by ``type``), so ``frontend/src/api/schema.d.ts`` carries the event types too.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic import TypeAdapter

from swarmatlas.sessions.vocabulary import SessionEvent

REF = "#/components/schemas/{model}"


def event_schemas() -> dict[str, Any]:
    """``{"SessionEvent": union, "<Event>": schema, ...}`` with refs into components."""
    schema = TypeAdapter(SessionEvent).json_schema(ref_template=REF)
    defs = schema.pop("$defs", {})
    return {**defs, "SessionEvent": schema}


def install_openapi(app: FastAPI) -> None:
    """Serve the REST schema extended with the event models (built once, on first request)."""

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
            app.openapi_schema = schema
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
