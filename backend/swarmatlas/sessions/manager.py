"""The session manager: creates, loads, starts, retries and closes the sessions of a server.

A session is *loaded* (rebuilt from the store, read-only: enough for every GET) or *live*
(started: its engine and background work run). Reads get a loaded session and never start one;
:meth:`SessionManager.act` starts a session the person acts on; a failed session stays failed,
and is neither resumed at start-up nor started by an action, until :meth:`SessionManager.retry`.
"""

from __future__ import annotations

import asyncio
import logging
from collections import OrderedDict

from swarmatlas.clustering import (
    DEFAULT_MEMORY_BUDGET,
    ClusteringBudgetError,
    check_budget,
)
from swarmatlas.errors import ConflictError, InvalidInputError
from swarmatlas.representations import RepresentationError, representation_names
from swarmatlas.representations.weights import WeightFiles
from swarmatlas.sessions.automated import AutomatedSession
from swarmatlas.sessions.base import BaseSession
from swarmatlas.sessions.chemistry import ChemistrySession
from swarmatlas.sessions.guided import GuidedSession
from swarmatlas.sessions.hil_ns import HilNsSession
from swarmatlas.sessions.hil_rand import HilRandSession
from swarmatlas.sessions.mode_options import (
    MODE_OPTIONS,
    AutomatedOptions,
    GuidedOptions,
    SessionOptions,
)
from swarmatlas.sessions.model_checks import check_model_options
from swarmatlas.sessions.options import check_representation as check_representation_here
from swarmatlas.sessions.options import representation_info
from swarmatlas.sessions.services import Services
from swarmatlas.sessions.vocabulary import Mode, StatusEvent
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import taxonomies

log = logging.getLogger(__name__)

SESSION_TYPES: dict[Mode, type[BaseSession]] = {
    cls.mode: cls
    for cls in (HilNsSession, ChemistrySession, HilRandSession, AutomatedSession, GuidedSession)
}
#: Loaded (not live) sessions kept in memory for reads.
LOADED_CACHE = 256
#: What an Automated session's clustering may take (the clustering package's default, 4 GiB).
MEMORY_BUDGET = DEFAULT_MEMORY_BUDGET


async def check_representation(rep: str, *, weights: WeightFiles) -> None:
    """A representation registered and runnable on this server, with its weights files (422 /
    409 otherwise)."""
    if rep not in representation_names():
        raise InvalidInputError(
            f"representation must be one of {', '.join(representation_names())}, got {rep!r}",
            field="representation",
        )
    try:  # off the loop: building a representation may read a weights file
        await asyncio.to_thread(check_representation_here, rep, weights)
    except RepresentationError as exc:  # registered, but this server lacks what it needs
        raise ConflictError(f"representation {rep!r} cannot run on this server: {exc}") from None


async def check_options(options: SessionOptions, *, weights: WeightFiles) -> None:
    """Checks the options model cannot make: engine names registered and runnable here, and
    (Automated) k within samples and a clustering that fits in memory; the run size and the
    representation under the capability model (:mod:`swarmatlas.sessions.model_checks`)."""
    check_model_options(options, weights)
    await check_representation(options.space, weights=weights)
    if isinstance(options, GuidedOptions) and options.block > options.pool_size:
        raise InvalidInputError(
            f"block ({options.block}) must not exceed pool_size ({options.pool_size})",
            field="block",
        )
    if isinstance(options, AutomatedOptions):  # its clustering is one of ALL_METHODS (typed)
        k, samples = options.k, options.samples
        if k > samples:
            raise InvalidInputError(f"k ({k}) must not exceed samples ({samples})", field="k")
        dim = representation_info(options.representation, weights).dim
        try:  # before anything is simulated: would the clustering fit in memory here?
            check_budget(options.clustering, samples, int(dim or 15), k, budget=MEMORY_BUDGET)
        except ClusteringBudgetError as exc:
            raise InvalidInputError(str(exc), field=exc.field) from None


class SessionManager:
    """Every session of this server, loaded on demand from the database."""

    def __init__(self, services: Services) -> None:
        self.services = services
        self._live: dict[int, BaseSession] = {}
        self._loaded: OrderedDict[int, BaseSession] = OrderedDict()
        self._lock = asyncio.Lock()

    # --- lifecycle -----------------------------------------------------------------------
    async def resume_all(self) -> int:
        """Start every session that is not failed; returns how many were tried."""
        with self.services.db() as db:
            ids = [r.id for r in session_rows.list_session_rows(db) if r.status != "failed"]
        for sid in ids:
            assert sid is not None
            try:
                runner = await self.get(sid)
            except Exception as exc:  # an unreadable row must not stop the server
                log.error("session %s cannot be loaded: %r", sid, exc)
                continue
            await self._start(runner, why="resume failed")
        return len(ids)

    async def close(self) -> None:
        for runner in list(self._live.values()):
            await runner.close()
        self._live.clear()
        self._loaded.clear()

    def running_count(self) -> int:
        return sum(1 for r in self._live.values() if r.running)

    # --- access ----------------------------------------------------------------------------
    async def create(
        self, *, mode: Mode, seed: int, taxonomy_id: int | None, options: SessionOptions
    ) -> BaseSession:
        """A new session, started, with its mode's ``options`` (stored as its ``params``)."""
        if type(options) is not MODE_OPTIONS[mode]:
            raise TypeError(f"a {mode} session takes {MODE_OPTIONS[mode].__name__}")
        await check_options(options, weights=self.services.weights)
        params = options.stored()
        with self.services.db() as db:
            if taxonomy_id is None:
                tax_id = taxonomies.ensure_default_taxonomy(db).id
            else:
                tax_id = taxonomies.get_taxonomy(db, taxonomy_id=taxonomy_id).id
            assert tax_id is not None
            row = session_rows.create_session_row(
                db,
                mode=mode.value,
                seed=seed,
                taxonomy_id=tax_id,
                params=params,
                model=options.capability,
            )
        assert row.id is not None
        runner = await self.get(row.id)
        await self._start(runner, why="start failed")
        return runner

    def live(self, session_id: int) -> BaseSession | None:
        """The session if it runs in this server (None: not started, or finished)."""
        return self._live.get(session_id)

    async def get(self, session_id: int) -> BaseSession:
        """The session, for reading: live if it runs, otherwise loaded (never started here).

        Raises:
            NotFoundError: no such session.
        """
        runner = self._live.get(session_id) or self._loaded.get(session_id)
        if runner is not None:
            if session_id in self._loaded:
                self._loaded.move_to_end(session_id)
            return runner
        async with self._lock:
            runner = self._live.get(session_id) or self._loaded.get(session_id)
            if runner is not None:
                return runner
            with self.services.db() as db:
                row = session_rows.get_session_row(db, session_id=session_id)
            runner = SESSION_TYPES[Mode(row.mode)](self.services, row)
            await runner.load()
            self._loaded[session_id] = runner
            while len(self._loaded) > LOADED_CACHE:
                self._loaded.popitem(last=False)
            return runner

    async def act(self, session_id: int) -> BaseSession:
        """The session, started, for a person's action.

        Raises:
            NotFoundError: no such session.
            ConflictError: the session failed (it must be retried first).
        """
        runner = await self.get(session_id)
        if runner.status == "failed":
            raise ConflictError(
                f"session {session_id} failed ({runner.error}); retry it before acting on it"
            )
        if not runner.started:
            await self._start(runner, why="start failed")
            if runner.status == "failed":
                raise ConflictError(f"session {session_id} could not start: {runner.error}")
        return runner

    async def retry(self, session_id: int) -> BaseSession:
        """Run a failed session again from its stored state.

        Raises:
            ConflictError: the session has not failed.
        """
        old = await self.get(session_id)
        if old.status != "failed":
            raise ConflictError(
                f"session {session_id} is {old.status}, not failed: there is nothing to retry"
            )
        async with old.lock:
            await old.close()
            old.persist(status="running")
            self._live.pop(session_id, None)
            self._loaded.pop(session_id, None)
        runner = await self.get(session_id)
        self.services.hub.publish(
            StatusEvent(session_id=session_id, status=runner.status, error=None)
        )
        await self._start(runner, why="retry failed")
        return runner

    async def _start(self, runner: BaseSession, *, why: str) -> None:
        """Start a loaded session; a failure leaves it failed (loaded, not live), with why."""
        async with runner.lock:
            if runner.started or self._live.get(runner.id) is runner:
                return
            try:
                await runner.start()
            except Exception as exc:  # one broken session must not stop the server
                log.error("session %s: %s: %r", runner.id, why, exc)
                await runner.close()
                runner.fail(f"{why}: {exc}")
                return
            self._loaded.pop(runner.id, None)
            self._live[runner.id] = runner
