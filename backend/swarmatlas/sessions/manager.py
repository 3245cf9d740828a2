"""The session manager: creates, loads, resumes and drives every session of the server.

It also owns the decisions that touch both a session and the store (saving a tile as a
discovery, relabelling, deleting), so each of them lands in the decision log.
"""

from __future__ import annotations

import asyncio
import logging
from typing import Any

from sqlmodel import Session

from swarmatlas.clustering import METHODS
from swarmatlas.representations import RepresentationError, representation_names
from swarmatlas.sessions.automated import AutomatedSession
from swarmatlas.sessions.base import BaseSession, SessionContext
from swarmatlas.sessions.chemistry import ChemistrySession
from swarmatlas.sessions.errors import SessionError
from swarmatlas.sessions.hil_ns import HilNsSession
from swarmatlas.sessions.hil_rand import HilRandSession
from swarmatlas.sessions.options import check_representation
from swarmatlas.store import records, repo
from swarmatlas.store.models import Discovery, DiscoverySession

log = logging.getLogger(__name__)

SESSION_TYPES: dict[str, type[BaseSession]] = {
    cls.mode: cls for cls in (HilNsSession, ChemistrySession, HilRandSession, AutomatedSession)
}
MODES: tuple[str, ...] = tuple(SESSION_TYPES)


def check_params(mode: str, params: dict[str, Any]) -> None:
    """Checks the schema cannot do: names that must be registered engines."""
    if mode not in SESSION_TYPES:
        raise SessionError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    rep = params.get("representation")
    if rep is not None and rep not in representation_names():
        raise SessionError(
            f"representation must be one of {', '.join(representation_names())}, got {rep!r}"
        )
    method = params.get("clustering")
    if method is not None and method not in METHODS:
        raise SessionError(f"clustering must be one of {', '.join(METHODS)}, got {method!r}")
    if mode == "automated" and params.get("k", 0) > params.get("samples", 0):
        raise SessionError(f"k ({params['k']}) must not exceed samples ({params['samples']})")


class SessionManager:
    """Every session of this server, built on demand from the database."""

    def __init__(self, ctx: SessionContext) -> None:
        self.ctx = ctx
        self._live: dict[int, BaseSession] = {}
        self._loading = asyncio.Lock()

    # --- lifecycle -------------------------------------------------------------------------
    async def resume_all(self) -> int:
        """Load and restart every session that is not failed; returns how many."""
        with Session(self.ctx.engine) as db:
            ids = [r.id for r in records.list_session_rows(db) if r.status != "failed"]
        for sid in ids:
            assert sid is not None
            try:
                await self.get(sid)
            except Exception as exc:  # one broken session must not stop the server
                log.error("could not resume session %s: %r", sid, exc)
                with Session(self.ctx.engine) as db:
                    records.save_session_state(
                        db,
                        session_id=sid,
                        state=records.get_session_row(db, session_id=sid).state,
                        status="failed",
                        error=f"resume failed: {exc}",
                    )
        return len(ids)

    async def close(self) -> None:
        for runner in list(self._live.values()):
            await runner.close()
        self._live.clear()

    def running_count(self) -> int:
        return sum(1 for r in self._live.values() if r.running)

    # --- access ----------------------------------------------------------------------------
    async def create(
        self, db: Session, *, mode: str, seed: int, taxonomy_id: int | None, params: dict[str, Any]
    ) -> BaseSession:
        check_params(mode, params)
        rep = params.get("representation")
        if rep is not None:
            try:  # off the loop: building a representation may read a weights file
                await asyncio.to_thread(check_representation, rep)
            except RepresentationError as exc:
                raise SessionError(
                    f"representation {rep!r} cannot run on this server: {exc}"
                ) from None
        tax_id = taxonomy_id if taxonomy_id is not None else repo.ensure_default_taxonomy(db).id
        assert tax_id is not None
        row = records.create_session_row(
            db, mode=mode, seed=seed, taxonomy_id=tax_id, params=params
        )
        assert row.id is not None
        return await self.get(row.id)

    async def get(self, session_id: int) -> BaseSession:
        runner = self._live.get(session_id)
        if runner is not None:
            return runner
        async with self._loading:
            runner = self._live.get(session_id)
            if runner is not None:
                return runner
            with Session(self.ctx.engine) as db:
                row: DiscoverySession = records.get_session_row(db, session_id=session_id)
            runner = SESSION_TYPES[row.mode](self.ctx, row)
            await runner.start()
            self._live[session_id] = runner
            return runner

    def list_rows(self, db: Session) -> list[DiscoverySession]:
        return records.list_session_rows(db)

    # --- decisions that touch the store ------------------------------------------------------
    async def save_discovery(self, db: Session, *, taxonomy_id: int, body: Any) -> Discovery:
        """Save a behaviour; from a session tile the genome/seed/counts are copied from it."""
        repo.get_taxonomy(db, taxonomy_id=taxonomy_id)
        fields: dict[str, Any] = {"label": body.label, "note": body.note}
        if body.session_id is not None:
            runner = await self.get(body.session_id)
            if body.generation is None or body.tile is None:
                raise SessionError("saving from a session needs generation and tile")
            tile = runner.tile(body.generation, body.tile)
            fields.update(
                genome=tile["genome"],
                seed=tile["seed"],
                n_agents=runner.n_agents,
                steps=runner.steps,
                session_id=runner.id,
                mode=runner.mode,
                generation=body.generation,
                tile=body.tile,
            )
        else:
            if body.genome is None or body.seed is None:
                raise SessionError(
                    "genome and seed are required unless session_id, generation "
                    "and tile name a session tile"
                )
            fields.update(
                genome=body.genome,
                seed=body.seed,
                n_agents=body.n_agents or 24,
                steps=body.steps or 1200,
                generation=body.generation,
                tile=body.tile,
            )
        disc = repo.create_discovery(db, taxonomy_id=taxonomy_id, **fields)
        if disc.session_id is not None:
            for kind in ("saved", "labelled") if disc.label else ("saved",):
                records.log_event(
                    db,
                    kind=kind,
                    session_id=disc.session_id,
                    taxonomy_id=taxonomy_id,
                    generation=disc.generation,
                    tile=disc.tile,
                    discovery_id=disc.id,
                    label=disc.label or None,
                )
            self._announce(disc.session_id, db)
        return disc

    async def update_discovery(
        self, db: Session, *, discovery_id: int, label: str | None, note: str | None
    ) -> Discovery:
        before = repo.get_discovery(db, discovery_id=discovery_id).label
        disc = repo.update_discovery(db, discovery_id=discovery_id, label=label, note=note)
        if label is not None and disc.label != before and disc.session_id is not None:
            records.log_event(
                db,
                kind="relabelled" if before else "labelled",
                session_id=disc.session_id,
                taxonomy_id=disc.taxonomy_id,
                generation=disc.generation,
                tile=disc.tile,
                discovery_id=disc.id,
                label=disc.label,
                detail={"from": before},
            )
            self._announce(disc.session_id, db)
        return disc

    async def delete_discovery(self, db: Session, *, discovery_id: int) -> None:
        disc = repo.delete_discovery(db, discovery_id=discovery_id)
        if disc.session_id is not None:
            records.log_event(
                db,
                kind="unsaved",
                session_id=disc.session_id,
                taxonomy_id=disc.taxonomy_id,
                generation=disc.generation,
                tile=disc.tile,
                discovery_id=discovery_id,
                label=disc.label or None,
            )
            self._announce(disc.session_id, db)

    def _announce(self, session_id: int, db: Session) -> None:
        count = repo.discovery_count(repo.distinct_labels(db, session_id=session_id))
        self.ctx.hub.publish(session_id, {"type": "discoveries", "discovery_count": count})
