"""Studies, their participants and participations (keyword-only access).

A participant's token is never stored: only its SHA-256 (``token_hash``). Errors from
:mod:`swarmatlas.store.errors`; an unknown id is a :class:`NotFoundError` naming it.
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import UTC, datetime
from typing import Any

from sqlmodel import Session, col, func, select

from swarmatlas.store.errors import NotFoundError
from swarmatlas.store.models import Participant, Participation, Study, utcnow


def as_utc(moment: datetime) -> datetime:
    """SQLite gives back naive datetimes; every time stored here is UTC."""
    return moment if moment.tzinfo is not None else moment.replace(tzinfo=UTC)


# --- studies ---------------------------------------------------------------------------------


def create_study(
    db: Session,
    *,
    name: str,
    instructions: str,
    order: str,
    conditions: Sequence[dict[str, Any]],
    labels: Sequence[str],
    show_gallery: bool,
    own_suggestions: bool,
) -> Study:
    study = Study(
        name=name,
        instructions=instructions,
        order=order,
        conditions=[dict(c) for c in conditions],
        labels=list(labels),
        show_gallery=show_gallery,
        own_suggestions=own_suggestions,
    )
    db.add(study)
    db.commit()
    db.refresh(study)
    return study


def get_study(db: Session, *, study_id: int) -> Study:
    study = db.get(Study, study_id)
    if study is None:
        raise NotFoundError(f"study {study_id} does not exist")
    return study


def list_studies(db: Session) -> list[Study]:
    return list(db.exec(select(Study).order_by(col(Study.id))).all())


def find_study(db: Session, *, ref: str) -> Study:
    """A study by id (digits) or by exact name (the newest of that name)."""
    if ref.isdigit():
        return get_study(db, study_id=int(ref))
    found = db.exec(select(Study).where(Study.name == ref).order_by(col(Study.id).desc())).first()
    if found is None:
        raise NotFoundError(f"no study is called {ref!r} (give its id or its exact name)")
    return found


# --- participants ----------------------------------------------------------------------------


def count_participants(db: Session, *, study_id: int) -> int:
    return int(
        db.exec(
            select(func.count()).select_from(Participant).where(Participant.study_id == study_id)
        ).one()
    )


def study_codes(db: Session, *, study_id: int) -> set[str]:
    return set(db.exec(select(Participant.code).where(Participant.study_id == study_id)).all())


def add_participant(
    db: Session,
    *,
    study_id: int,
    number: int,
    code: str,
    token_hash: str,
    order: Sequence[int],
    taxonomy_id: int,
) -> Participant:
    """Add a participant (not committed: the caller commits a batch at once)."""
    row = Participant(
        study_id=study_id,
        number=number,
        code=code,
        token_hash=token_hash,
        order=list(order),
        taxonomy_id=taxonomy_id,
    )
    db.add(row)
    return row


def list_participants(db: Session, *, study_id: int) -> list[Participant]:
    return list(
        db.exec(
            select(Participant)
            .where(Participant.study_id == study_id)
            .order_by(col(Participant.number))
        ).all()
    )


def get_participant(
    db: Session, *, participant_id: int, study_id: int | None = None
) -> Participant:
    row = db.get(Participant, participant_id)
    if row is None or (study_id is not None and row.study_id != study_id):
        where = "" if study_id is None else f" in study {study_id}"
        raise NotFoundError(f"participant {participant_id} does not exist{where}")
    return row


def participant_by_token(db: Session, *, token_hash: str) -> Participant | None:
    return db.exec(select(Participant).where(Participant.token_hash == token_hash)).first()


def set_token(db: Session, *, participant_id: int, token_hash: str) -> Participant:
    """A new token for a participant (the old one stops working; a revoked one works again)."""
    row = get_participant(db, participant_id=participant_id)
    row.token_hash = token_hash
    row.revoked_at = None
    return _save(db, row)


def revoke(db: Session, *, participant_id: int) -> Participant:
    """Stop the participant's token from working (their work is kept)."""
    row = get_participant(db, participant_id=participant_id)
    if row.revoked_at is None:
        row.revoked_at = utcnow()
    return _save(db, row)


def mark_joined(db: Session, *, participant_id: int) -> Participant:
    row = get_participant(db, participant_id=participant_id)
    if row.joined_at is None:
        row.joined_at = utcnow()
        return _save(db, row)
    return row


def _save(db: Session, row: Any) -> Any:
    db.add(row)
    db.commit()
    db.refresh(row)
    return row


# --- participations --------------------------------------------------------------------------


def participations(db: Session, *, participant_id: int) -> list[Participation]:
    return list(
        db.exec(
            select(Participation)
            .where(Participation.participant_id == participant_id)
            .order_by(col(Participation.position))
        ).all()
    )


def study_participations(db: Session, *, study_id: int) -> list[Participation]:
    """Every participation of a study's participants (one query)."""
    ids = select(Participant.id).where(Participant.study_id == study_id)
    return list(
        db.exec(
            select(Participation)
            .where(col(Participation.participant_id).in_(ids))
            .order_by(col(Participation.participant_id), col(Participation.position))
        ).all()
    )


def session_owner(db: Session, *, session_id: int) -> Participation | None:
    """The participation a session belongs to (None: not a study session)."""
    return db.exec(select(Participation).where(Participation.session_id == session_id)).first()


def participant_sessions(db: Session, *, participant_id: int) -> list[int]:
    return [
        int(sid)
        for sid in db.exec(
            select(Participation.session_id).where(Participation.participant_id == participant_id)
        ).all()
    ]


def add_participation(
    db: Session, *, participant_id: int, position: int, condition: int, session_id: int
) -> Participation:
    row = Participation(
        participant_id=participant_id, position=position, condition=condition, session_id=session_id
    )
    return _save(db, row)


def finish_participation(db: Session, *, participation_id: int, reason: str) -> Participation:
    row = db.get(Participation, participation_id)
    if row is None:
        raise NotFoundError(f"participation {participation_id} does not exist")
    if row.finished_at is None:
        row.finished_at = utcnow()
        row.end_reason = reason
    return _save(db, row)


def answer_participation(
    db: Session, *, participation_id: int, answers: dict[str, Any]
) -> Participation:
    row = db.get(Participation, participation_id)
    if row is None:
        raise NotFoundError(f"participation {participation_id} does not exist")
    row.answers = dict(answers)
    row.answered_at = utcnow()
    return _save(db, row)


def now() -> datetime:
    return utcnow()
