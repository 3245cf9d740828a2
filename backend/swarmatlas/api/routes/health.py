"""``GET /api/health``."""

from __future__ import annotations

from fastapi import APIRouter

from swarmatlas import __version__
from swarmatlas.api.deps import ServicesDep, SessionsDep
from swarmatlas.api.schemas import HealthPublic

router = APIRouter(tags=["health"])


@router.get("/health", response_model=HealthPublic)
def read_health(services: ServicesDep, sessions: SessionsDep) -> HealthPublic:
    """Liveness: the server answers, with its workers, restarts and what is running."""
    queued = getattr(services.compute.pool, "queued", None)
    return HealthPublic(
        status="ok",
        version=__version__,
        workers=services.settings.workers,
        worker_restarts=services.compute.restarts,
        sessions_running=sessions.running_count(),
        background_queued=int(queued()["background"]) if queued is not None else 0,
    )
