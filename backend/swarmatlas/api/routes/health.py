"""``GET /api/health``."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas import __version__
from swarmatlas.api.deps import ServicesDep
from swarmatlas.api.schemas import HealthPublic

router = APIRouter(tags=["health"])


@router.get("/health", response_model=HealthPublic)
def read_health(services: ServicesDep) -> HealthPublic:
    """Liveness: the server answers, with its worker count and running sessions."""
    return HealthPublic(
        status="ok",
        version=__version__,
        workers=services.settings.workers,
        worker_restarts=int(getattr(services.compute.pool, "restarts", 0))
        + services.compute.retries,
        sessions_running=services.sessions.running_count(),
    )
