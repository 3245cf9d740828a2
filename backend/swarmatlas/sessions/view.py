"""A session's state as the person sees it: the one function that builds it (reads only)."""

from __future__ import annotations

from sqlmodel import Session

from swarmatlas.capability.resolve import model_summary
from swarmatlas.sessions.base import BaseSession
from swarmatlas.sessions.vocabulary import Generation, ModelSummary, SessionState
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import taxonomies


def session_state(db: Session, runner: BaseSession, *, with_current: bool = True) -> SessionState:
    """The state of a session; ``with_current`` adds the shown generation's tiles."""
    row = session_rows.get_session_row(db, session_id=runner.id)
    shown = runner.shown_index()
    stored = runner.current_tiles() if with_current else None
    current = None
    if stored is not None:
        tiles = runner.tiles(
            stored, runner.tile_vectors(shown), model=runner.generation_model(shown)
        )
        current = Generation(index=shown, tiles=tiles)
    labels = taxonomies.distinct_labels(db, session_id=runner.id)
    return SessionState(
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
        pending=with_current and stored is None,
        can_back=runner.can_back(),
        discovery_count=taxonomies.discovery_count(labels),
        labels=labels,
        progress=runner.progress(),
        current=current,
        learning=runner.learning(),
        model=ModelSummary(**model_summary(runner.model)),
    )
