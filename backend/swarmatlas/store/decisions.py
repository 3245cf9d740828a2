"""The decision log: one row per human decision, with the time since the behaviour was shown.

Keyword-only access; errors from :mod:`swarmatlas.store.errors`.
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import datetime
from typing import Any, Literal, get_args

from sqlmodel import Session, col, func, or_, select

from swarmatlas.store.errors import StoreError
from swarmatlas.store.models import DecisionEvent, utcnow

#: What a person can decide; the browser logs "shown", "selected" and "deselected" itself.
#: "proposed": a Guided round was chosen (its detail says why each tile is shown).
DecisionKind = Literal[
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
    "reclustered",
    "proposed",
]
EVENT_KINDS: tuple[str, ...] = get_args(DecisionKind)


def last_shown(
    db: Session, *, session_id: int, generation: int | None, tile: int | None
) -> DecisionEvent | None:
    """The latest "shown" event of one tile: logged for that tile, or for its whole
    generation (tile null); with ``tile`` None, the latest of the generation."""
    query = select(DecisionEvent).where(
        DecisionEvent.session_id == session_id,
        DecisionEvent.kind == "shown",
        DecisionEvent.generation == generation,
    )
    if tile is not None:
        query = query.where(or_(DecisionEvent.tile == tile, col(DecisionEvent.tile).is_(None)))
    return db.exec(query.order_by(col(DecisionEvent.id).desc())).first()


def log_event(
    db: Session,
    *,
    kind: DecisionKind,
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


def first_shown(db: Session, *, session_id: int) -> datetime | None:
    """When the session first put something on screen (its earliest "shown" event)."""
    return db.exec(
        select(func.min(DecisionEvent.created_at)).where(
            DecisionEvent.session_id == session_id, DecisionEvent.kind == "shown"
        )
    ).one()


def events_of(db: Session, *, session_ids: Sequence[int]) -> list[DecisionEvent]:
    """The decisions of several sessions, in the order they were made."""
    if not session_ids:
        return []
    return list(
        db.exec(
            select(DecisionEvent)
            .where(col(DecisionEvent.session_id).in_(list(session_ids)))
            .order_by(col(DecisionEvent.id))
        ).all()
    )
