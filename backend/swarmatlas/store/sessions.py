"""Discovery sessions (one row each: params, state, status); their records are in
:mod:`swarmatlas.store.records`.

Keyword-only access; errors from :mod:`swarmatlas.store.errors`.
"""

from __future__ import annotations

from typing import Any

from sqlmodel import Session, col, select

from swarmatlas.capability import CapabilityModel
from swarmatlas.store.errors import NotFoundError
from swarmatlas.store.model_column import encode_model
from swarmatlas.store.models import DiscoverySession, utcnow
from swarmatlas.store.taxonomies import get_taxonomy


def create_session_row(
    db: Session,
    *,
    mode: str,
    seed: int,
    taxonomy_id: int,
    params: dict[str, Any],
    model: CapabilityModel | None = None,
) -> DiscoverySession:
    """A new session row; ``model`` its capability model (None: the paper's), recorded in the
    ``model`` column (the session reads it from ``params``, which hold it unless it is the
    paper's)."""
    get_taxonomy(db, taxonomy_id=taxonomy_id)
    row = DiscoverySession(
        mode=mode,
        seed=seed,
        taxonomy_id=taxonomy_id,
        params=params,
        state={},
        model=encode_model(model),
    )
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
