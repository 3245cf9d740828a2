"""Discovery sessions: create, list, read (reads only), the person's actions, retry, decisions."""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Awaitable, Callable
from typing import Any, Literal

from fastapi import APIRouter, Response

from swarmatlas.api.deps import DbDep, DiscoveriesDep, SessionId, SessionsDep
from swarmatlas.api.errors import responses
from swarmatlas.api.schemas import (
    AdvanceRequest,
    EventCreate,
    EventPublic,
    GotoRequest,
    MoreRequest,
    SessionCreate,
    create_options,
)
from swarmatlas.sessions.base import BaseSession
from swarmatlas.sessions.manager import SessionManager
from swarmatlas.sessions.view import session_state
from swarmatlas.sessions.vocabulary import Mode, SessionState
from swarmatlas.store import decisions
from swarmatlas.store import sessions as session_rows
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
ACTION_ERRORS = responses(
    404, 409, 422, e409="not an action of this mode, not possible now, or the session failed"
)


@router.post(
    "",
    response_model=SessionState,
    status_code=201,
    responses=responses(
        404,
        409,
        422,
        e404="the taxonomy does not exist",
        e409="the representation cannot run on this server (see detail: what to install)",
    ),
)
async def create_session(body: SessionCreate, sessions: SessionsDep, db: DbDep) -> SessionState:
    """Start a session; mode options are checked against the documented limits."""
    runner = await sessions.create(
        mode=Mode(body.mode),
        seed=body.seed,
        taxonomy_id=body.taxonomy_id,
        options=create_options(body),
    )
    return session_state(db, runner)


@router.get("", response_model=list[SessionState])
async def list_sessions(sessions: SessionsDep, db: DbDep) -> list[SessionState]:
    """Every session (without its shown generation's tiles); starts none."""
    out = []
    for row in session_rows.list_session_rows(db):
        assert row.id is not None
        out.append(session_state(db, await sessions.get(row.id), with_current=False))
    return out


@router.get("/{session_id:int}", response_model=SessionState, responses=responses(404, 422))
async def read_session(session_id: SessionId, sessions: SessionsDep, db: DbDep) -> SessionState:
    """State, the shown generation with its render URLs, progress and discovery count.
    Reading writes nothing: the browser reports what it showed (``POST .../events``)."""
    return session_state(db, await sessions.get(session_id))


async def _act(
    session_id: int,
    sessions: SessionManager,
    db: DbDep,
    action: Callable[[BaseSession], Awaitable[Any]],
) -> SessionState:
    """Run one person's action on a (started) session under its lock; the new state."""
    runner = await sessions.act(session_id)
    async with runner.lock:
        await action(runner)
    return session_state(db, runner)


@router.post("/{session_id:int}/advance", response_model=SessionState, responses=ACTION_ERRORS)
async def advance_session(
    session_id: SessionId, body: AdvanceRequest, sessions: SessionsDep, db: DbDep
) -> SessionState:
    """Swarm Chemistry: breed the next generation from 1 or 2 selected tiles."""
    return await _act(session_id, sessions, db, lambda r: r.advance(body.selected))


@router.post("/{session_id:int}/back", response_model=SessionState, responses=ACTION_ERRORS)
async def back_session(session_id: SessionId, sessions: SessionsDep, db: DbDep) -> SessionState:
    """Return to the previous generation (Swarm Chemistry: exactly; HIL-NS/HIL-Rand: view)."""
    return await _act(session_id, sessions, db, lambda r: r.back())


@router.post("/{session_id:int}/goto", response_model=SessionState, responses=ACTION_ERRORS)
async def goto_session(
    session_id: SessionId, body: GotoRequest, sessions: SessionsDep, db: DbDep
) -> SessionState:
    """Swarm Chemistry: show any generation of the tree again, exactly (logged as "goto")."""
    return await _act(session_id, sessions, db, lambda r: r.goto(body.generation))


@router.post("/{session_id:int}/skip", response_model=SessionState, responses=ACTION_ERRORS)
async def skip_session(session_id: SessionId, sessions: SessionsDep, db: DbDep) -> SessionState:
    """Swarm Chemistry: 8 fresh random controllers."""
    return await _act(session_id, sessions, db, lambda r: r.skip())


@router.post("/{session_id:int}/next", response_model=SessionState, responses=ACTION_ERRORS)
async def next_session(session_id: SessionId, sessions: SessionsDep, db: DbDep) -> SessionState:
    """HIL-NS / HIL-Rand: move on; Guided: "something else" (a new round; the unsaved tiles of
    this one are passed over); ``pending`` is true until the generation is ready."""
    return await _act(session_id, sessions, db, lambda r: r.next())


@router.post("/{session_id:int}/more", response_model=SessionState, responses=ACTION_ERRORS)
async def more_session(
    session_id: SessionId, body: MoreRequest, sessions: SessionsDep, db: DbDep
) -> SessionState:
    """Guided: "more like this": the next round looks near a tile of the latest round
    (``pending`` is true until it is chosen)."""
    return await _act(session_id, sessions, db, lambda r: r.more(body.tile))


@router.post(
    "/{session_id:int}/recluster",
    response_model=SessionState,
    responses=responses(
        404,
        409,
        422,
        e409="not an automated session with learn_from_labels, not clustered "
        "yet, or too few labels (2 labels with 2 discoveries each)",
    ),
)
async def recluster_session(
    session_id: SessionId, sessions: SessionsDep, db: DbDep
) -> SessionState:
    """Automated with ``learn_from_labels``: cluster the archive again in the metric learned
    from the labels so far; the new representatives are shown (logged as "reclustered")."""
    return await _act(session_id, sessions, db, lambda r: r.recluster())


@router.post(
    "/{session_id:int}/retry",
    response_model=SessionState,
    responses=responses(404, 409, 422, e409="the session has not failed"),
)
async def retry_session(session_id: SessionId, sessions: SessionsDep, db: DbDep) -> SessionState:
    """Run a failed session again from its last finished generation (its ``error`` says why it
    failed); a session that has not failed is a 409."""
    return session_state(db, await sessions.retry(session_id))


@router.post(
    "/{session_id:int}/events",
    response_model=EventPublic,
    status_code=201,
    responses=responses(404, 422),
)
async def create_session_event(
    session_id: SessionId, body: EventCreate, discoveries: DiscoveriesDep, db: DbDep
) -> DecisionEvent:
    """Log a decision made in the browser: a generation shown (``tile`` null) or a tile shown,
    selected or deselected. The time since shown of later decisions counts from these."""
    return await discoveries.log_browser(
        db,
        session_id=session_id,
        kind=body.kind,
        generation=body.generation,
        tile=body.tile,
        detail=body.detail,
    )


@router.get(
    "/{session_id:int}/events/export",
    responses={
        200: {"content": {"application/json": {}, "text/csv": {}}},
        **responses(404, 422),
    },
)
def export_session_events(
    session_id: SessionId, db: DbDep, format: Literal["json", "csv"] = "json"
) -> Response:
    """The decision log with timestamps and the time since each behaviour was shown."""
    session_rows.get_session_row(db, session_id=session_id)
    rows = [
        EventPublic.model_validate(e, from_attributes=True).model_dump(mode="json")
        for e in decisions.list_events(db, session_id=session_id)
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
