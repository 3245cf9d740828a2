"""Keyword-only data access for sessions, generations, the decision log and render specs.

Same conventions as :mod:`swarmatlas.store.repo` (whose errors it raises).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from sqlmodel import Session, col, select

from swarmatlas.store.models import (
    DecisionEvent,
    DiscoverySession,
    GenerationRecord,
    RenderSpec,
    utcnow,
)
from swarmatlas.store.repo import NotFoundError, StoreError, get_taxonomy

EVENT_KINDS: tuple[str, ...] = (
    "shown",
    "saved",
    "unsaved",
    "selected",
    "deselected",
    "advanced",
    "back",
    "skipped",
    "goto",
    "labelled",
    "relabelled",
)


# --- sessions and generations ----------------------------------------------------------------


def create_session_row(
    db: Session, *, mode: str, seed: int, taxonomy_id: int, params: dict[str, Any]
) -> DiscoverySession:
    get_taxonomy(db, taxonomy_id=taxonomy_id)
    row = DiscoverySession(mode=mode, seed=seed, taxonomy_id=taxonomy_id, params=params, state={})
    db.add(row)
    db.commit()
    db.refresh(row)
    return row


def get_session_row(db: Session, *, session_id: int) -> DiscoverySession:
    row = db.get(DiscoverySession, session_id)
    if row is None:
        raise NotFoundError(f"session {session_id} does not exist")
    return row


def list_session_rows(db: Session, *, status: str | None = None) -> list[DiscoverySession]:
    query = select(DiscoverySession).order_by(col(DiscoverySession.id))
    if status is not None:
        query = query.where(DiscoverySession.status == status)
    return list(db.exec(query).all())


def save_session_state(
    db: Session,
    *,
    session_id: int,
    state: dict[str, Any],
    status: str | None = None,
    error: str | None = None,
) -> DiscoverySession:
    row = get_session_row(db, session_id=session_id)
    row.state = dict(state)
    if status is not None:
        row.status = status
    if error is not None:
        row.error = error
    row.updated_at = utcnow()
    db.add(row)
    db.commit()
    db.refresh(row)
    return row


def save_generation(
    db: Session, *, session_id: int, index: int, payload: dict[str, Any]
) -> GenerationRecord:
    """Insert or replace a session's generation ``index``."""
    row = db.exec(
        select(GenerationRecord).where(
            GenerationRecord.session_id == session_id, GenerationRecord.index == index
        )
    ).first()
    if row is None:
        row = GenerationRecord(session_id=session_id, index=index, payload=payload)
    else:
        row.payload = dict(payload)
    db.add(row)
    db.commit()
    db.refresh(row)
    return row


def get_generation(db: Session, *, session_id: int, index: int) -> GenerationRecord | None:
    return db.exec(
        select(GenerationRecord).where(
            GenerationRecord.session_id == session_id, GenerationRecord.index == index
        )
    ).first()


def generation_payloads(
    db: Session, *, session_id: int, since: int = 0
) -> list[tuple[int, dict[str, Any]]]:
    """``(index, payload)`` of a session's generations with ``index >= since``, in index order.

    One query on two columns (no ORM objects): the behaviour map reads thousands of entries.
    """
    rows = db.exec(
        select(GenerationRecord.index, GenerationRecord.payload)
        .where(GenerationRecord.session_id == session_id, GenerationRecord.index >= since)
        .order_by(col(GenerationRecord.index))
    ).all()
    return [(int(index), dict(payload)) for index, payload in rows]


def list_generations(db: Session, *, session_id: int) -> list[GenerationRecord]:
    return list(
        db.exec(
            select(GenerationRecord)
            .where(GenerationRecord.session_id == session_id)
            .order_by(col(GenerationRecord.index))
        ).all()
    )


# --- decision events -------------------------------------------------------------------------


def last_shown(
    db: Session, *, session_id: int, generation: int | None, tile: int | None
) -> DecisionEvent | None:
    """The latest "shown" event of one tile (or of the whole generation when tile is None)."""
    query = select(DecisionEvent).where(
        DecisionEvent.session_id == session_id,
        DecisionEvent.kind == "shown",
        DecisionEvent.generation == generation,
    )
    if tile is not None:
        query = query.where(DecisionEvent.tile == tile)
    return db.exec(query.order_by(col(DecisionEvent.id).desc())).first()


def log_event(
    db: Session,
    *,
    kind: str,
    session_id: int | None = None,
    taxonomy_id: int | None = None,
    generation: int | None = None,
    tile: int | None = None,
    discovery_id: int | None = None,
    label: str | None = None,
    detail: dict[str, Any] | None = None,
    commit: bool = True,
) -> DecisionEvent:
    """Record a decision; ``since_shown_s`` is measured from the tile's latest "shown" event."""
    if kind not in EVENT_KINDS:
        raise StoreError(f"kind must be one of {', '.join(EVENT_KINDS)}, got {kind!r}")
    now = utcnow()
    since: float | None = None
    if session_id is not None and kind != "shown":
        shown = last_shown(db, session_id=session_id, generation=generation, tile=tile)
        if shown is not None:
            then = shown.created_at
            if then.tzinfo is None:
                then = then.replace(tzinfo=now.tzinfo)
            since = round((now - then).total_seconds(), 4)
    event = DecisionEvent(
        kind=kind,
        session_id=session_id,
        taxonomy_id=taxonomy_id,
        generation=generation,
        tile=tile,
        discovery_id=discovery_id,
        label=label,
        since_shown_s=since,
        detail=detail or {},
        created_at=now,
    )
    db.add(event)
    if commit:
        db.commit()
        db.refresh(event)
    return event


def list_events(db: Session, *, session_id: int) -> list[DecisionEvent]:
    return list(
        db.exec(
            select(DecisionEvent)
            .where(DecisionEvent.session_id == session_id)
            .order_by(col(DecisionEvent.id))
        ).all()
    )


# --- renders ---------------------------------------------------------------------------------


def upsert_render_spec(
    db: Session,
    *,
    key: str,
    genome: Sequence[float],
    seed: int,
    n_agents: int,
    steps: int,
    settings: dict[str, Any],
) -> RenderSpec:
    spec = db.get(RenderSpec, key)
    if spec is not None:
        return spec
    spec = RenderSpec(
        key=key,
        genome=[float(x) for x in genome],
        seed=int(seed),
        n_agents=int(n_agents),
        steps=int(steps),
        settings=dict(settings),
    )
    db.add(spec)
    db.commit()
    db.refresh(spec)
    return spec


def upsert_render_specs(db: Session, *, specs: Sequence[dict[str, Any]]) -> int:
    """Register many render specs (dicts with upsert_render_spec's fields) in one transaction.

    One query finds the keys already known; returns how many rows were added.
    """
    keys = list(dict.fromkeys(str(s["key"]) for s in specs))
    if not keys:
        return 0
    known = set(db.exec(select(RenderSpec.key).where(col(RenderSpec.key).in_(keys))).all())
    added = 0
    for spec in specs:
        key = str(spec["key"])
        if key in known:
            continue
        known.add(key)
        db.add(
            RenderSpec(
                key=key,
                genome=[float(x) for x in spec["genome"]],
                seed=int(spec["seed"]),
                n_agents=int(spec["n_agents"]),
                steps=int(spec["steps"]),
                settings=dict(spec["settings"]),
            )
        )
        added += 1
    db.commit()
    return added


def get_render_spec(db: Session, *, key: str) -> RenderSpec:
    spec = db.get(RenderSpec, key)
    if spec is None:
        raise NotFoundError(f"render {key} does not exist")
    return spec
