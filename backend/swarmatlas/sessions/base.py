"""What every session shares: persistence, tiles, render jobs, events and the default actions.

A session is a state machine the API drives. Its durable state is the ``discovery_session`` row
(``params``, ``state``, ``status``) plus one ``generation_record`` per finished generation; the
in-memory engine is always rebuilt from those, so a restart continues from the last finished
generation. Only the API process (which owns the event loop these objects live in) writes them.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np
from sqlalchemy.engine import Engine
from sqlmodel import Session

from swarmatlas.config import Settings
from swarmatlas.sessions.compute import Compute
from swarmatlas.sessions.errors import SessionError
from swarmatlas.sessions.hub import EventHub
from swarmatlas.sessions.renders import RenderJob, RenderStore, render_urls
from swarmatlas.store import records
from swarmatlas.store.models import DiscoverySession

log = logging.getLogger(__name__)


@dataclass
class SessionContext:
    """The services a session uses (built by the app's lifespan)."""

    settings: Settings
    engine: Engine
    compute: Compute
    renders: RenderStore
    hub: EventHub


@dataclass(frozen=True)
class Tile:
    """One behaviour shown to the person."""

    tile: int
    genome: tuple[float, ...]
    seed: int
    score: float | None = None


def tile_dicts(
    genomes: Sequence[Sequence[float]] | np.ndarray,
    seeds: Sequence[int] | np.ndarray,
    scores: Sequence[float | None] | None = None,
) -> list[dict[str, Any]]:
    """Tiles in their JSON form ``{"genome", "seed", "score"}``."""
    out = []
    for i, (g, s) in enumerate(zip(genomes, seeds, strict=True)):
        score = None if scores is None or scores[i] is None else float(scores[i])  # type: ignore[arg-type]
        out.append({"genome": [float(x) for x in g], "seed": int(s), "score": score})
    return out


class BaseSession:
    """Shared machinery; subclasses implement the engine and the actions they support."""

    mode: ClassVar[str] = ""

    def __init__(self, ctx: SessionContext, row: DiscoverySession) -> None:
        assert row.id is not None
        self.ctx = ctx
        self.id: int = row.id
        self.seed: int = row.seed
        self.taxonomy_id: int = row.taxonomy_id
        self.params: dict[str, Any] = dict(row.params)
        self.state: dict[str, Any] = dict(row.state)
        self.status: str = row.status
        self.error: str | None = row.error
        self.lock = asyncio.Lock()
        self._tasks: set[asyncio.Task[Any]] = set()
        self._shown_logged: int | None = None
        self._tiles: dict[int, list[dict[str, Any]]] = {}  # generation -> tiles, read-through

    # --- shape of the runs -------------------------------------------------------------
    @property
    def n_agents(self) -> int:
        return int(self.params["n_agents"])

    @property
    def steps(self) -> int:
        return int(self.params["steps"])

    # --- persistence -------------------------------------------------------------------
    def db(self) -> Session:
        return Session(self.ctx.engine)

    def persist(self, *, status: str | None = None, error: str | None = None) -> None:
        if status is not None:
            self.status = status
        if error is not None:
            self.error = error
        with self.db() as db:
            records.save_session_state(
                db, session_id=self.id, state=self.state, status=status, error=error
            )

    def save_generation(self, index: int, payload: dict[str, Any]) -> None:
        with self.db() as db:
            records.save_generation(db, session_id=self.id, index=index, payload=payload)
        if "tiles" in payload:
            self._tiles[index] = list(payload["tiles"])

    def generation_tiles(self, index: int) -> list[dict[str, Any]] | None:
        """Tiles of a stored generation (cached: records never change once written)."""
        tiles = self._tiles.get(index)
        if tiles is None:
            payload = self.load_generation(index)
            if payload is None or "tiles" not in payload:
                return None
            tiles = self._tiles[index] = list(payload["tiles"])
        return tiles

    def load_generation(self, index: int) -> dict[str, Any] | None:
        with self.db() as db:
            rec = records.get_generation(db, session_id=self.id, index=index)
            return None if rec is None else dict(rec.payload)

    def load_payloads(self, since: int = 0) -> list[tuple[int, dict[str, Any]]]:
        """``(index, payload)`` of the records with ``index >= since`` (one query)."""
        with self.db() as db:
            return records.generation_payloads(db, session_id=self.id, since=since)

    def load_generations(self) -> list[dict[str, Any]]:
        with self.db() as db:
            return [dict(r.payload) for r in records.list_generations(db, session_id=self.id)]

    # --- renders and events ------------------------------------------------------------
    def render_jobs(self, tiles: Sequence[dict[str, Any]]) -> list[RenderJob]:
        """Render jobs of tiles, their specs registered so a missing file can be re-made."""
        jobs = [
            self.ctx.renders.job(t["genome"], t["seed"], self.n_agents, self.steps) for t in tiles
        ]
        known = self.ctx.renders.registered
        new = [job for job in jobs if job.key not in known]
        if new:
            with self.db() as db:  # one transaction, not one commit per tile
                records.upsert_render_specs(
                    db,
                    specs=[
                        {
                            "key": job.key,
                            "genome": job.genome,
                            "seed": job.seed,
                            "n_agents": job.n_agents,
                            "steps": job.steps,
                            "settings": dict(job.settings),
                        }
                        for job in new
                    ],
                )
            known.update(job.key for job in new)
        return jobs

    def public_tiles(self, tiles: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
        """Tiles with their render links (the JSON pushed on the WebSocket)."""
        out = []
        for i, (t, job) in enumerate(zip(tiles, self.render_jobs(tiles), strict=True)):
            out.append(
                {
                    "tile": i,
                    **t,
                    "n_agents": self.n_agents,
                    "steps": self.steps,
                    "key": job.key,
                    **render_urls(job.key),
                }
            )
        return out

    def publish(self, kind: str, **data: Any) -> None:
        self.ctx.hub.publish(self.id, {"type": kind, **data})

    def log(self, kind: str, **fields: Any) -> None:
        with self.db() as db:
            records.log_event(
                db, kind=kind, session_id=self.id, taxonomy_id=self.taxonomy_id, **fields
            )

    def mark_shown(self, generation: int, n_tiles: int) -> None:
        """Log one "shown" event per tile the first time a generation is presented."""
        if self._shown_logged == generation:
            return
        self._shown_logged = generation
        with self.db() as db:
            for t in range(n_tiles):
                records.log_event(
                    db,
                    kind="shown",
                    session_id=self.id,
                    taxonomy_id=self.taxonomy_id,
                    generation=generation,
                    tile=t,
                    commit=False,
                )
            db.commit()

    def spawn(self, coro: Any) -> asyncio.Task[Any]:
        task = asyncio.create_task(coro)
        self._tasks.add(task)
        task.add_done_callback(self._task_done)
        return task

    def _task_done(self, task: asyncio.Task[Any]) -> None:
        self._tasks.discard(task)
        if task.cancelled():
            return
        exc = task.exception()
        if exc is not None:
            log.error("session %s background task failed: %r", self.id, exc, exc_info=exc)
            self.persist(status="failed", error=f"{type(exc).__name__}: {exc}")
            self.publish("error", detail=self.error)

    # --- lifecycle -----------------------------------------------------------------------
    async def start(self) -> None:
        """Build the engine from the stored state and (re)start background work."""

    async def close(self) -> None:
        for task in list(self._tasks):
            task.cancel()
        for task in list(self._tasks):
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await task

    @property
    def running(self) -> bool:
        return bool(self._tasks)

    # --- the view ------------------------------------------------------------------------
    def shown_index(self) -> int:
        return int(self.state.get("shown", 0))

    def current_tiles(self) -> list[dict[str, Any]] | None:
        """Tiles of the shown generation, or None while it is being computed."""
        tiles = self.generation_tiles(self.shown_index())
        return None if tiles is None else list(tiles)

    def can_back(self) -> bool:
        return False

    def shown_depth(self) -> int | None:
        """Depth of the shown generation in a tree of generations (Swarm Chemistry), else None."""
        return None

    def generation_number(self) -> int:
        """The 1-based number of the shown generation (or page) as a person counts it."""
        depth = self.shown_depth()
        return (self.shown_index() if depth is None else depth) + 1

    def progress(self) -> dict[str, Any]:
        return {
            "generations_done": 0,
            "generations_total": None,
            "simulations_done": 0,
            "phase": "ready",
        }

    def tile(self, generation: int, tile: int) -> dict[str, Any]:
        """The tile ``tile`` of generation ``generation`` (for saving it as a discovery)."""
        tiles = self.generation_tiles(generation)
        if tiles is None:
            raise SessionError(
                f"generation {generation} of session {self.id} does not exist (yet)",
                status_code=404,
            )
        if not 0 <= tile < len(tiles):
            raise SessionError(f"tile must be in [0, {len(tiles) - 1}], got {tile}")
        return dict(tiles[tile])

    # --- actions (default: not supported in this mode) ------------------------------------
    def _unsupported(self, action: str) -> SessionError:
        return SessionError(f"{action} is not an action of a {self.mode} session", status_code=409)

    async def next(self) -> None:
        raise self._unsupported("next")

    async def back(self) -> None:
        raise self._unsupported("back")

    async def skip(self) -> None:
        raise self._unsupported("skip")

    async def advance(self, selected: list[int]) -> None:
        raise self._unsupported("advance")

    async def goto(self, generation: int) -> None:
        raise self._unsupported("goto")

    def tree_nodes(self) -> list[dict[str, Any]]:
        """The history tree ``[{id, parent_id, origin, selected, depth}]`` (Swarm Chemistry)."""
        raise SessionError(
            f"session {self.id} is a {self.mode} session; only swarm-chemistry sessions have a "
            "tree of generations",
            status_code=409,
        )

    async def archive(self, max_entries: int | None = None) -> dict[str, Any]:
        """The behaviour map's data: ``{"representation", "total", "entries"}`` (see archive)."""
        raise SessionError(
            f"session {self.id} is a {self.mode} session, which computes no behaviour vectors; "
            "only hil-ns and automated sessions have an archive",
            status_code=409,
        )
