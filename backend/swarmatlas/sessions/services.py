"""The services a server's sessions share, in one container built once per app.

``build_services(settings)`` makes the database engine (tables created, the default taxonomy
seeded), the worker pool (:func:`make_server_pool`) and its async face, the render store, the
event hub and the turns of background searches. Nothing is built at import time; tests build as
many as they like.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sqlalchemy.engine import Engine
from sqlmodel import Session

from swarmatlas.config import Settings
from swarmatlas.representations.weights import WeightFiles
from swarmatlas.sessions.compute import Compute
from swarmatlas.sessions.hub import EventHub
from swarmatlas.sessions.knowledge import Knowledge
from swarmatlas.sessions.renders import RenderStore
from swarmatlas.sessions.slots import SearchSlots
from swarmatlas.store import renders as render_rows
from swarmatlas.store import taxonomies
from swarmatlas.store.db import init_db, make_engine
from swarmatlas.store.renders import RenderSpecFields
from swarmatlas.workers.base import EvaluationPool
from swarmatlas.workers.pool import dask_pool, make_pool
from swarmatlas.workers.split import SplitPool


@dataclass
class Services:
    """Settings, database engine, compute, renders, live events, background turns and what the
    labels taught (vectors, suggestions, metrics); ``weights``: the files this server's
    representations are built from (its pools hand them to every task)."""

    settings: Settings
    weights: WeightFiles
    engine: Engine
    compute: Compute
    renders: RenderStore
    hub: EventHub
    slots: SearchSlots
    knowledge: Knowledge

    def db(self) -> Session:
        """A new database session (use it in a ``with`` block)."""
        return Session(self.engine)

    def close(self) -> None:
        self.compute.close()
        self.engine.dispose()


def spec_writer(engine: Engine) -> Callable[[list[RenderSpecFields]], int]:
    """A ``save_specs`` callable for :class:`RenderStore` that writes through ``engine``."""

    def save(specs: list[RenderSpecFields]) -> int:
        with Session(engine) as db:
            return render_rows.save_render_specs(db, specs=specs)

    return save


def make_server_pool(settings: Settings) -> EvaluationPool:
    """The local worker pool; with ``dask_scheduler`` set, a :class:`SplitPool` that sends
    searches running ahead (``SOON``/``BACKGROUND`` evaluations) to the Dask cluster and keeps
    renders and interactive simulations in the local workers. Both build representations from
    the settings' weights files."""
    weights = settings.weight_files()
    local = make_pool(settings.workers, weights=weights)
    if settings.dask_scheduler is None:
        return local
    try:
        remote = dask_pool(settings.dask_scheduler, weights=weights)
    except BaseException:
        local.close()
        raise
    return SplitPool(local, remote)


def build_services(settings: Settings, *, render_url_prefix: str) -> Services:
    """Everything one server's sessions need; ``render_url_prefix`` is where renders are served."""
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    engine = make_engine(settings.db_url)
    init_db(engine)
    with Session(engine) as db:
        taxonomies.ensure_default_taxonomy(db)
    compute = Compute(make_server_pool(settings))
    renders = RenderStore(
        settings.renders_dir,
        compute,
        {"size": settings.render_size, "frame_every": settings.render_frame_every},
        save_specs=spec_writer(engine),
        url_prefix=render_url_prefix,
    )
    return Services(
        settings=settings,
        weights=settings.weight_files(),
        engine=engine,
        compute=compute,
        renders=renders,
        hub=EventHub(),
        slots=SearchSlots(settings.background_searches),
        knowledge=Knowledge(engine, compute),
    )
