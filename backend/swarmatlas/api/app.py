"""The application factory: ``create_app(settings)``; services are built in the lifespan.

Nothing is created at import time, so tests build as many apps as they like, each with its own
data folder, database and pool.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.routing import APIRoute

from swarmatlas import __version__
from swarmatlas.api.auth import Authenticator
from swarmatlas.api.deps import AppState
from swarmatlas.api.errors import install_error_handlers
from swarmatlas.api.frontend import mount_frontend
from swarmatlas.api.guard import RequestGuard, guard_options
from swarmatlas.api.openapi import install_openapi
from swarmatlas.api.router import API_PREFIX, api_router
from swarmatlas.api.routes.gallery import gallery_jobs
from swarmatlas.config import Settings, get_settings
from swarmatlas.defaults import PAPER
from swarmatlas.sessions.discoveries import Discoveries
from swarmatlas.sessions.manager import SessionManager
from swarmatlas.sessions.services import build_services
from swarmatlas.store import taxonomies
from swarmatlas.studies.service import Studies

log = logging.getLogger(__name__)


def _operation_id(route: APIRoute) -> str:
    """Stable OpenAPI operation ids: the route function's name (frontend types use them)."""
    return route.name


def build_state(settings: Settings, admin_secret: str | None = None) -> AppState:
    """Services, session manager, decisions and studies for one app; the gallery's renders
    registered."""
    services = build_services(settings, render_url_prefix=f"{API_PREFIX}/renders")
    gallery = gallery_jobs(services.renders)
    services.renders.register(gallery)
    sessions = SessionManager(services)
    return AppState(
        services=services,
        sessions=sessions,
        discoveries=Discoveries(services, sessions),
        studies=Studies(services, sessions),
        admin_secret=admin_secret,
        gallery_keys=frozenset(job.key for job in gallery),
    )


def create_app(settings: Settings | None = None) -> FastAPI:
    """The SwarmAtlas server: all routes under ``/api``, the frontend at ``/``.

    Raises:
        AdminTokenError: the admin token setting cannot be used (e.g. a token file others
            can read).
    """
    settings = settings or get_settings()
    admin_secret = settings.admin_secret()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        state = build_state(settings, admin_secret)
        app.state.swarmatlas = state
        # spawn + numba cache load off the critical path; early jobs simply queue behind it
        warming = asyncio.create_task(state.services.compute.warm())
        # the gallery prior and the default taxonomy's labels, for the first suggestions
        with state.services.db() as db:
            first = taxonomies.ensure_default_taxonomy(db).id
        assert first is not None
        state.services.knowledge.refresh_later(first, PAPER.representation)
        if settings.resume_sessions:
            n = await state.sessions.resume_all()
            log.info("resumed %d sessions", n)
        try:
            yield
        finally:
            warming.cancel()
            await state.services.knowledge.close()
            await state.sessions.close()
            state.services.close()

    app = FastAPI(
        title="SwarmAtlas",
        version=__version__,
        description="Discover the emergent behaviours of heterogeneous computation-free swarms.",
        lifespan=lifespan,
        generate_unique_id_function=_operation_id,
    )
    install_error_handlers(app)
    install_openapi(app, token_required=admin_secret is not None)
    app.include_router(api_router)
    mount_frontend(app, settings.frontend_dir)
    # outermost last: the guard (host, origin, size) sees every request first, then CORS
    # (off unless configured; it answers preflights before any token is asked for), then
    # the token check
    app.add_middleware(Authenticator)
    if settings.cors_origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=list(settings.cors_origins),
            allow_methods=["*"],
            allow_headers=["authorization", "content-type"],
        )
    app.add_middleware(RequestGuard, **guard_options(settings))
    return app
