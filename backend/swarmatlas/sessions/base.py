"""What every session shares: persistence, tiles, events, the lifecycle and the default actions.

A session is a state machine the API drives. Its durable state is the ``discovery_session`` row
(``params``, ``state``, ``status``) plus its records, each of one kind numbered within its kind
(:mod:`swarmatlas.sessions.records`: a mode names the kinds it writes in ``record_kinds``); the
in-memory engine is always rebuilt from those, so a restart continues from the last finished
generation. Only the API process (whose event loop these objects live in) writes them.

Two steps bring a session to life, and they are kept apart so that reading never writes:

- :meth:`BaseSession.load` reads what the views need (the shown generation, progress) and
  writes nothing: every GET is served by a loaded session.
- :meth:`BaseSession.start` resumes the engine and its background work (and may write, e.g. a
  status). The manager starts sessions when the server starts, when they are created and when a
  person acts on one; never for a read, and never a failed one until the person retries it.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import Coroutine, Sequence
from typing import Any, ClassVar

import numpy as np
from sqlmodel import Session

from swarmatlas.capability import CapabilityModel
from swarmatlas.capability.resolve import model_summary
from swarmatlas.errors import ConflictError, NotFoundError
from swarmatlas.sessions.compute import Priority
from swarmatlas.sessions.knowledge import Run, SuggestionMode
from swarmatlas.sessions.mode_options import SessionOptions, stored_options
from swarmatlas.sessions.records import Records
from swarmatlas.sessions.renders import RenderJob
from swarmatlas.sessions.services import Services
from swarmatlas.sessions.tiles import make_tiles, register_tiles
from swarmatlas.sessions.vocabulary import (
    ErrorEvent,
    Learning,
    Mode,
    ModelSummary,
    Progress,
    ProgressEvent,
    Status,
    StatusEvent,
    StoredTile,
    Tile,
    TreeNode,
)
from swarmatlas.store import decisions
from swarmatlas.store import renders as render_rows
from swarmatlas.store import sessions as session_rows
from swarmatlas.store.decisions import DecisionKind
from swarmatlas.store.models import DiscoverySession
from swarmatlas.store.records import RecordKind

log = logging.getLogger(__name__)


def shown_number(state: dict[str, Any]) -> int:
    """The number of the record (or page) a session's stored ``state`` shows (0 at first)."""
    return int(state.get("shown", 0))


class BaseSession:
    """Shared machinery; subclasses implement the engine and the actions they support."""

    mode: ClassVar[Mode]
    #: the kinds of record this mode writes, and the kind whose numbers the person is shown
    #: (``generation`` in the API; None when the shown pages are not records, as in HIL-Rand)
    record_kinds: ClassVar[tuple[RecordKind, ...]] = ()
    shown_kind: ClassVar[RecordKind | None] = None
    options: SessionOptions  # the mode's own model (``mode_options.MODE_OPTIONS``)

    def __init__(self, services: Services, row: DiscoverySession) -> None:
        assert row.id is not None
        self.services = services
        self.id: int = row.id
        self.seed: int = row.seed
        self.taxonomy_id: int = row.taxonomy_id
        self.params: dict[str, Any] = dict(row.params)  # as stored (the API shows them)
        self.options = stored_options(self.mode, self.params)  # what the session reads
        # its capability model: in params unless it is the paper's (rows from before models)
        self.model: CapabilityModel = self.options.capability
        self.state: dict[str, Any] = dict(row.state)
        self.status: Status = row.status  # type: ignore[assignment]
        self.error: str | None = row.error
        self.lock = asyncio.Lock()
        self.started = False
        self._tasks: set[asyncio.Task[Any]] = set()
        # shown record number -> its tiles, their behaviour vectors (records are final)
        self._tiles: dict[int, list[StoredTile]] = {}
        self._vectors: dict[int, np.ndarray] = {}

    # --- shape of the runs -------------------------------------------------------------------
    @property
    def n_agents(self) -> int:
        return self.options.n_agents

    @property
    def steps(self) -> int:
        return self.options.steps

    # --- persistence -------------------------------------------------------------------------
    def db(self) -> Session:
        return self.services.db()

    def persist(self, *, status: Status | None = None, error: str | None = None) -> None:
        """Write the state (and a new status; ``error`` only with status ``failed``)."""
        if status is not None:
            self.status = status
            self.error = error if status == "failed" else None
        with self.db() as db:
            session_rows.save_session_state(
                db,
                session_id=self.id,
                state=self.state,
                status=status,
                error=self.error,
                clear_error=status is not None and status != "failed",
            )

    def records(self, kind: RecordKind) -> Records:
        """This session's records of ``kind``; those of :attr:`shown_kind` keep the tile caches."""
        if kind not in self.record_kinds:
            raise ValueError(f"a {self.mode} session keeps no {kind!r} records")
        saved = self._saved_shown if kind == self.shown_kind else None
        return Records(self.db, self.id, kind, saved)

    def _saved_shown(self, number: int, payload: dict[str, Any]) -> None:
        if "tiles" in payload:
            self._tiles[number] = list(payload["tiles"])
        if payload.get("tile_vectors") is not None:
            self._vectors[number] = np.asarray(payload["tile_vectors"], dtype=np.float64)

    def load_shown(self, number: int) -> dict[str, Any] | None:
        """The record ``number`` of the kind a person is shown (None: not stored, or a mode
        whose pages are not records)."""
        return None if self.shown_kind is None else self.records(self.shown_kind).load(number)

    def generation_tiles(self, index: int) -> list[StoredTile] | None:
        """Tiles of a stored generation (cached: records never change once written)."""
        tiles = self._tiles.get(index)
        if tiles is None:
            payload = self.load_shown(index)
            if payload is None or "tiles" not in payload:
                return None
            tiles = self._tiles[index] = list(payload["tiles"])
        return tiles

    def tile_vectors(self, index: int) -> np.ndarray | None:
        """``(T, D)`` the behaviour vectors of a stored generation's tiles, in the session's
        representation (None when they were not kept)."""
        cached = self._vectors.get(index)
        if cached is None:
            payload = self.load_shown(index)
            if payload is None or payload.get("tile_vectors") is None:
                return None
            cached = self._vectors[index] = np.asarray(payload["tile_vectors"], dtype=np.float64)
        return cached

    # --- tiles, events, decisions ------------------------------------------------------------
    def generation_model(self, index: int) -> CapabilityModel:
        """The capability model of a shown generation's tiles: the session's (a Swarm
        Chemistry session that varies its types overrides it with each node's own)."""
        return self.model

    def register(
        self, stored: Sequence[StoredTile], *, model: CapabilityModel | None = None
    ) -> list[RenderJob]:
        """Register the renders of tiles this session has just made (under ``model``, the
        session's by default), and note that this session shows them (a participant may
        fetch exactly the renders of their sessions); returns their jobs."""
        jobs = register_tiles(
            self.services.renders,
            stored,
            n_agents=self.n_agents,
            steps=self.steps,
            model=self.model if model is None else model,
        )
        with self.db() as db:
            render_rows.record_render_uses(db, session_id=self.id, keys=[j.key for j in jobs])
        return jobs

    @property
    def representation(self) -> str:
        """The representation its behaviour vectors (and suggestions) are in."""
        return self.options.space

    @property
    def suggestion_mode(self) -> SuggestionMode:
        """The option; "off" under a model other than the paper's: suggestions compare a
        tile with the taxonomy's discoveries, whose vectors are the paper's runs'."""
        return self.options.suggestions if self.model.is_paper else "off"

    def tiles(
        self,
        stored: Sequence[StoredTile],
        vectors: np.ndarray | None = None,
        *,
        model: CapabilityModel | None = None,
    ) -> list[Tile]:
        """The tiles a person sees of stored tiles, with label suggestions when their
        ``vectors (T, D)`` are known (reads and writes nothing). Under a ``model`` other than
        the session's, each tile names its own (``Tile.model``); otherwise it has none, so the
        payloads of every session keep the bytes they had."""
        if model is not None and model != self.model:
            own = ModelSummary(**model_summary(model))
            plain = make_tiles(
                self.services.renders, stored, n_agents=self.n_agents, steps=self.steps, model=model
            )
            return [t.model_copy(update={"model": own}) for t in plain]
        suggestions = None
        if vectors is not None and len(vectors) == len(stored):
            suggestions = self.services.knowledge.suggest(
                self.taxonomy_id, self.representation, vectors, self.suggestion_mode
            )
        return make_tiles(
            self.services.renders,
            stored,
            n_agents=self.n_agents,
            steps=self.steps,
            suggestions=suggestions,
            model=self.model,
        )

    def learning(self) -> Learning | None:
        """What a learn_from_labels session learned (None for the others)."""
        return None

    def metric_space(self) -> Any:
        """The learned space its archive can be shown in (a ``learned.Space``), or None."""
        return None

    async def vectors_of(
        self, stored: Sequence[StoredTile], *, priority: Priority = Priority.INTERACTIVE
    ) -> np.ndarray | None:
        """The tiles' behaviour vectors for their suggestions (None when suggestions are off)."""
        if self.suggestion_mode == "off" or not stored:
            return None
        runs = [Run(tuple(t["genome"]), int(t["seed"]), self.n_agents, self.steps) for t in stored]
        try:
            return await self.services.knowledge.vectors(
                runs, self.representation, priority=priority
            )
        except Exception as exc:  # suggestions are an aid: the person's action goes on
            log.warning("session %s: no vectors for suggestions: %r", self.id, exc)
            return None

    def publish(self, event: Any) -> None:
        self.services.hub.publish(event)

    def publish_progress(self) -> None:
        self.publish(ProgressEvent(session_id=self.id, **self.progress().model_dump()))

    def log(self, kind: DecisionKind, **fields: Any) -> None:
        with self.db() as db:
            decisions.log_event(
                db, kind=kind, session_id=self.id, taxonomy_id=self.taxonomy_id, **fields
            )

    # --- lifecycle ---------------------------------------------------------------------------
    async def load(self) -> None:
        """Read what the views need from the store; writes nothing (subclasses extend it)."""

    async def start(self) -> None:
        """Resume the engine and its background work (subclasses extend it)."""
        self.started = True
        if self.suggestion_mode != "off":  # what the labels say, ready for the first views
            self.services.knowledge.refresh_later(self.taxonomy_id, self.representation)

    def discoveries_changed(self) -> None:
        """One of this session's discoveries was saved, relabelled or deleted (called on the
        event loop, after the change is stored). Nothing by default: a mode that prepares its
        next step from what the person judged (Guided) prepares it again."""

    def spawn(self, coro: Coroutine[Any, Any, Any]) -> asyncio.Task[Any]:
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
            self.fail(f"{type(exc).__name__}: {exc}")

    def fail(self, error: str) -> None:
        """Stop with an error: the session stays failed until the person retries it."""
        with contextlib.suppress(Exception):  # the store may be closing; the event still goes
            self.persist(status="failed", error=error)
        self.status, self.error = "failed", error
        self.publish(ErrorEvent(session_id=self.id, detail=error))
        self.publish(StatusEvent(session_id=self.id, status="failed", error=error))

    async def close(self) -> None:
        for task in list(self._tasks):
            task.cancel()
        for task in list(self._tasks):
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await task

    @property
    def running(self) -> bool:
        return bool(self._tasks)

    # --- the view ----------------------------------------------------------------------------
    def shown_index(self) -> int:
        return shown_number(self.state)

    def current_tiles(self) -> list[StoredTile] | None:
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

    def progress(self) -> Progress:
        return Progress(
            generations_done=0, generations_total=None, simulations_done=0, phase="ready"
        )

    def tile(self, generation: int, tile: int) -> StoredTile:
        """The tile ``tile`` of generation ``generation`` (for saving it as a discovery)."""
        tiles = self.generation_tiles(generation)
        if tiles is None:
            raise NotFoundError(
                f"generation {generation} of session {self.id} does not exist (yet)"
            )
        if not 0 <= tile < len(tiles):
            raise NotFoundError(f"tile {tile} does not exist: tiles are 0..{len(tiles) - 1}")
        return tiles[tile]

    # --- actions (default: not an action of this mode) ---------------------------------------
    def _unsupported(self, action: str) -> ConflictError:
        return ConflictError(f"{action} is not an action of a {self.mode} session")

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

    async def more(self, tile: int) -> None:
        raise self._unsupported("more")

    async def recluster(self) -> None:
        raise self._unsupported("recluster")

    def tree_nodes(self) -> list[TreeNode]:
        """The history tree (Swarm Chemistry)."""
        raise ConflictError(
            f"session {self.id} is a {self.mode} session; only swarm-chemistry sessions have a "
            "tree of generations"
        )

    async def archive(self, max_entries: int | None = None) -> dict[str, Any]:
        """The behaviour map's data: ``{"representation", "total", "entries"}`` (see archive)."""
        raise ConflictError(
            f"session {self.id} is a {self.mode} session, which computes no behaviour vectors; "
            "only hil-ns and automated sessions have an archive"
        )
