"""Every ``/api`` route, gathered in one router; each HTTP route checks first what a
participant may reach (:func:`swarmatlas.api.access.authorize`; the event WebSocket checks it
in its handler)."""

from __future__ import annotations

from fastapi import APIRouter, Depends

from swarmatlas.api import events
from swarmatlas.api.access import authorize
from swarmatlas.api.routes import (
    auth,
    controllers,
    discoveries,
    experiments,
    gallery,
    health,
    me,
    models,
    options,
    renders,
    robustness,
    session_data,
    sessions,
    sharing,
    simulations,
    studies,
    swarmsim,
    taxonomies,
)

API_PREFIX = "/api"
api_router = APIRouter(prefix=API_PREFIX)
for module in (
    health,
    auth,
    options,
    models,
    gallery,
    simulations,
    renders,
    taxonomies,
    discoveries,
    robustness,
    controllers,
    sharing,
    sessions,
    session_data,
    experiments,
    studies,
    me,
    swarmsim,
):
    api_router.include_router(module.router, dependencies=[Depends(authorize)])
api_router.include_router(events.router)
