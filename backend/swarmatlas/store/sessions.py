"""Discovery sessions (one row each: params, state, status) and their finished generations.

Keyword-only access; errors from :mod:`swarmatlas.store.errors`.
"""

from __future__ import annotations

from typing import Any

from sqlmodel import Session, col, func, select

from swarmatlas.store.errors import NotFoundError
from swarmatlas.store.models import DiscoverySession, GenerationRecord, utcnow
from swarmatlas.store.taxonomies import get_taxonomy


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
    clear_error: bool = False,
) -> DiscoverySession:
    """Write a session's state; a new ``status`` and ``error`` when given (``clear_error``
    removes a stored error, when a failed session runs again)."""
    row = get_session_row(db, session_id=session_id)
    row.state = dict(state)
    if status is not None:
        row.status = status
    if error is not None:
        row.error = error
    elif clear_error:
        row.error = None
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


def count_generations(db: Session, *, session_id: int, since: int = 0) -> int:
    """How many generations a session has stored with ``index >= since``."""
    return int(
        db.exec(
            select(func.count())
            .select_from(GenerationRecord)
            .where(GenerationRecord.session_id == session_id, GenerationRecord.index >= since)
        ).one()
    )


def list_generations(db: Session, *, session_id: int) -> list[GenerationRecord]:
    return list(
        db.exec(
            select(GenerationRecord)
            .where(GenerationRecord.session_id == session_id)
            .order_by(col(GenerationRecord.index))
        ).all()
    )
