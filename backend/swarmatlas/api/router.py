"""Every ``/api`` route, gathered in one router."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas.api import events
from swarmatlas.api.routes import (
    discoveries,
    gallery,
    health,
    renders,
    sessions,
    simulations,
    taxonomies,
)

api_router = APIRouter(prefix="/api")
for module in (health, gallery, simulations, renders, taxonomies, discoveries, sessions, events):
    api_router.include_router(module.router)
