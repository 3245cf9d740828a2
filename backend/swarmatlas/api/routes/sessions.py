"""Discovery sessions: create, list, read, the person's actions, decision log export."""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Awaitable, Callable
from typing import Any, Literal

from fastapi import APIRouter, Response
from sqlmodel import Session

from swarmatlas.api.deps import ServicesDep, SessionDep
from swarmatlas.api.links import register_render
from swarmatlas.api.schemas import (
    AdvanceRequest,
    EventCreate,
    EventPublic,
    GenerationPublic,
    GotoRequest,
    ProgressPublic,
    SessionCreate,
    SessionPublic,
    TilePublic,
)
from swarmatlas.sessions.base import BaseSession
from swarmatlas.store import records, repo
from swarmatlas.store.models import DecisionEvent

router = APIRouter(prefix="/sessions", tags=["sessions"])

EVENT_COLUMNS = (
    "id",
    "session_id",
    "taxonomy_id",
    "kind",
    "generation",
    "tile",
    "discovery_id",
    "label",
    "since_shown_s",
    "created_at",
    "detail",
)


def session_view(
    db: Session, services: Any, runner: BaseSession, *, with_current: bool = True
) -> SessionPublic:
    """The public state of a session; presenting a generation logs it as "shown"."""
    row = records.get_session_row(db, session_id=runner.id)
    shown = runner.shown_index()
    current = None
    tiles = runner.current_tiles() if with_current else None
    if tiles is not None:
        public = []
        for i, t in enumerate(tiles):
            _, links = register_render(
                db,
                services.renders,
                genome=t["genome"],
                seed=t["seed"],
                n_agents=runner.n_agents,
                steps=runner.steps,
            )
            public.append(
                TilePublic(
                    tile=i,
                    genome=t["genome"],
                    seed=t["seed"],
                    n_agents=runner.n_agents,
                    steps=runner.steps,
                    score=t.get("score"),
                    **links,
                )
            )
        current = GenerationPublic(index=shown, tiles=public)
        runner.mark_shown(shown, len(public))
    labels = repo.distinct_labels(db, session_id=runner.id)
    return SessionPublic(
        id=runner.id,
        mode=runner.mode,
        seed=runner.seed,
        taxonomy_id=runner.taxonomy_id,
        params=runner.params,
        status=runner.status,
        error=runner.error,
        created_at=row.created_at,
        updated_at=row.updated_at,
        generation=shown,
        depth=runner.shown_depth(),
        generation_number=runner.generation_number(),
        pending=with_current and tiles is None,
        can_back=runner.can_back(),
        discovery_count=repo.discovery_count(labels),
        labels=labels,
        progress=ProgressPublic(**runner.progress()),
        current=current,
    )


@router.post("", response_model=SessionPublic, status_code=201)
async def create_session(
    body: SessionCreate, services: ServicesDep, db: SessionDep
) -> SessionPublic:
    """Start a session; mode options are checked against the documented limits."""
    params = body.model_dump(exclude={"mode", "seed", "taxonomy_id"})
    runner = await services.sessions.create(
        db, mode=body.mode, seed=body.seed, taxonomy_id=body.taxonomy_id, params=params
    )
    return session_view(db, services, runner)


@router.get("", response_model=list[SessionPublic])
async def list_sessions(services: ServicesDep, db: SessionDep) -> list[SessionPublic]:
    out = []
    for row in services.sessions.list_rows(db):
        assert row.id is not None
        runner = await services.sessions.get(row.id)
        out.append(session_view(db, services, runner, with_current=False))
    return out


@router.get("/{session_id}", response_model=SessionPublic)
async def read_session(session_id: int, services: ServicesDep, db: SessionDep) -> SessionPublic:
    """State, the shown generation with its render URLs, progress and discovery count."""
    return session_view(db, services, await services.sessions.get(session_id))


async def _drive(
    session_id: int,
    services: ServicesDep,
    db: SessionDep,
    action: Callable[[BaseSession], Awaitable[Any]],
) -> SessionPublic:
    """Run one person's action on a session under its lock, then return the new state."""
    runner = await services.sessions.get(session_id)
    async with runner.lock:
        await action(runner)
    return session_view(db, services, runner)


@router.post("/{session_id}/advance", response_model=SessionPublic)
async def advance_session(
    session_id: int, body: AdvanceRequest, services: ServicesDep, db: SessionDep
) -> SessionPublic:
    """Swarm Chemistry: breed the next generation from 1 or 2 selected tiles."""
    return await _drive(session_id, services, db, lambda r: r.advance(body.selected))


@router.post("/{session_id}/back", response_model=SessionPublic)
async def back_session(session_id: int, services: ServicesDep, db: SessionDep) -> SessionPublic:
    """Return to the previous generation (Swarm Chemistry: exactly; HIL-NS/HIL-Rand: view)."""
    return await _drive(session_id, services, db, lambda r: r.back())


@router.post("/{session_id}/goto", response_model=SessionPublic)
async def goto_session(
    session_id: int, body: GotoRequest, services: ServicesDep, db: SessionDep
) -> SessionPublic:
    """Swarm Chemistry: show any generation of the tree again, exactly (logged as "goto")."""
    return await _drive(session_id, services, db, lambda r: r.goto(body.generation))


@router.post("/{session_id}/skip", response_model=SessionPublic)
async def skip_session(session_id: int, services: ServicesDep, db: SessionDep) -> SessionPublic:
    """Swarm Chemistry: 8 fresh random controllers."""
    return await _drive(session_id, services, db, lambda r: r.skip())


@router.post("/{session_id}/next", response_model=SessionPublic)
async def next_session(session_id: int, services: ServicesDep, db: SessionDep) -> SessionPublic:
    """HIL-NS / HIL-Rand: move on; ``pending`` is true until the generation is ready."""
    return await _drive(session_id, services, db, lambda r: r.next())


@router.post("/{session_id}/events", response_model=EventPublic, status_code=201)
async def create_session_event(
    session_id: int, body: EventCreate, services: ServicesDep, db: SessionDep
) -> DecisionEvent:
    """Log a decision made in the browser (tile shown, selected, deselected)."""
    runner = await services.sessions.get(session_id)
    return records.log_event(
        db,
        kind=body.kind,
        session_id=runner.id,
        taxonomy_id=runner.taxonomy_id,
        generation=body.generation,
        tile=body.tile,
        detail=body.detail,
    )


@router.get(
    "/{session_id}/events/export",
    responses={200: {"content": {"application/json": {}, "text/csv": {}}}},
)
def export_session_events(
    session_id: int, db: SessionDep, format: Literal["json", "csv"] = "json"
) -> Response:
    """The decision log with timestamps and the time since each behaviour was shown."""
    records.get_session_row(db, session_id=session_id)
    rows = [
        EventPublic.model_validate(e, from_attributes=True).model_dump(mode="json")
        for e in records.list_events(db, session_id=session_id)
    ]
    if format == "json":
        return Response(
            json.dumps({"session_id": session_id, "events": rows}, indent=1),
            media_type="application/json",
        )
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(EVENT_COLUMNS), lineterminator="\n")
    writer.writeheader()
    for r in rows:
        r["detail"] = json.dumps(r["detail"], sort_keys=True)
        writer.writerow({k: "" if r[k] is None else r[k] for k in EVENT_COLUMNS})
    return Response(
        out.getvalue(),
        media_type="text/csv",
        headers={"Content-Disposition": f'attachment; filename="session-{session_id}-events.csv"'},
    )
