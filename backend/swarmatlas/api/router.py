"""Every ``/api`` route, gathered in one router."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas.api import events
from swarmatlas.api.routes import (
    discoveries,
    experiments,
    gallery,
    health,
    options,
    renders,
    session_data,
    sessions,
    simulations,
    taxonomies,
)

API_PREFIX = "/api"
api_router = APIRouter(prefix=API_PREFIX)
for module in (
    health,
    options,
    gallery,
    simulations,
    renders,
    taxonomies,
    discoveries,
    sessions,
    session_data,
    experiments,
    events,
):
    api_router.include_router(module.router)
