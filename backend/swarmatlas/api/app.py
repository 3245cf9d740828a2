"""The application factory: ``create_app(settings)``; engine and pool are built in the lifespan.

Nothing is created at import time, so tests build as many apps as they like, each with its own
data folder, database and pool.
"""

from __future__ import annotations

import asyncio
import logging
import os
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.routing import APIRoute
from sqlmodel import Session

from swarmatlas import __version__
from swarmatlas.api.deps import Services
from swarmatlas.api.errors import install_error_handlers
from swarmatlas.api.frontend import mount_frontend
from swarmatlas.api.router import api_router
from swarmatlas.config import Settings, get_settings
from swarmatlas.sessions.base import SessionContext
from swarmatlas.sessions.compute import Compute
from swarmatlas.sessions.hub import EventHub
from swarmatlas.sessions.manager import SessionManager
from swarmatlas.sessions.poolglue import make_pool
from swarmatlas.sessions.renders import RenderStore
from swarmatlas.store import repo
from swarmatlas.store.db import init_db, make_engine

log = logging.getLogger(__name__)


def _operation_id(route: APIRoute) -> str:
    """Stable OpenAPI operation ids: the route function's name (frontend types use them)."""
    return route.name


def build_services(settings: Settings) -> Services:
    """Engine, pool, render store, hub and session manager for one app."""
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    engine = make_engine(settings.db_url)
    init_db(engine)
    with Session(engine) as db:
        repo.ensure_default_taxonomy(db)
    compute = Compute(make_pool(settings.workers))
    renders = RenderStore(
        settings.renders_dir,
        compute,
        {"size": settings.render_size, "frame_every": settings.render_frame_every},
    )
    hub = EventHub()
    ctx = SessionContext(
        settings=settings, engine=engine, compute=compute, renders=renders, hub=hub
    )
    return Services(
        settings=settings,
        engine=engine,
        compute=compute,
        renders=renders,
        hub=hub,
        sessions=SessionManager(ctx),
    )


def create_app(settings: Settings | None = None) -> FastAPI:
    """The SwarmAtlas server: all routes under ``/api``, the frontend at ``/``."""
    settings = settings or get_settings()
    # The representation modules and the spawned workers (which inherit the environment) read
    # the weights files from these variables, so they are set before the lifespan builds the pool.
    os.environ.update(settings.weights_environ())

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        services = build_services(settings)
        app.state.services = services
        # spawn + numba cache load off the critical path; early jobs simply queue behind it
        warming = asyncio.create_task(services.compute.warm())
        if settings.resume_sessions:
            n = await services.sessions.resume_all()
            log.info("resumed %d sessions", n)
        try:
            yield
        finally:
            warming.cancel()
            await services.sessions.close()
            services.compute.close()
            services.engine.dispose()

    app = FastAPI(
        title="SwarmAtlas",
        version=__version__,
        description="Discover the emergent behaviours of heterogeneous computation-free swarms.",
        lifespan=lifespan,
        generate_unique_id_function=_operation_id,
    )
    install_error_handlers(app)
    app.include_router(api_router)
    mount_frontend(app, settings.frontend_dir)
    return app
