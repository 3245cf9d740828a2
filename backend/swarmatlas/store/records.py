"""A session's stored records, each of one kind, numbered within its kind.

A record never changes meaning: a read names its kind and never returns a record of another.
The kinds, who writes them and what their payload holds:

- ``generation`` (HIL-NS): a finished generation, number = the generation (0-based); the whole
  population (``genomes``, ``seeds``, ``vectors``, ``novelty``) and its ``top`` / ``tiles``.
- ``node`` (Swarm Chemistry): a node of the tree, number = the node id; its ``tiles``.
- ``round`` (Guided): a round shown, number = the round; its ``tiles`` (with their reasons),
  ``tile_vectors``, pool ``members``, the ``blocks`` it chose among and what it was chosen from.
- ``block`` (Automated, Guided): a finished block of the archive (Guided: of its pool, with its
  ``source``, "random" or "novelty"), number = the block (0-based);
  ``genomes``, ``seeds``, ``vectors`` and, for a novelty archive, ``novelty``.
- ``representatives`` (Automated): a page of the clustering's representatives, number 0 for the
  first clustering and one past the highest for each re-cluster; ``tiles``, ``archive_index``,
  ``labels`` (every archive member's cluster) and, re-clustered, the learned ``space``.

A new kind is one more name in :data:`RecordKind` (and a line above); a session names the kinds
it writes (``BaseSession.record_kinds``). Keyword-only access; errors from
:mod:`swarmatlas.store.errors`.
"""

from __future__ import annotations

from typing import Any, Literal, get_args

from sqlmodel import Session, col, func, select

from swarmatlas.store.errors import StoreError
from swarmatlas.store.models import SessionRecord

RecordKind = Literal["generation", "node", "block", "representatives", "round"]
RECORD_KINDS: tuple[str, ...] = get_args(RecordKind)


def _check(kind: str) -> None:
    if kind not in RECORD_KINDS:
        raise StoreError(f"record kind must be one of {', '.join(RECORD_KINDS)}, got {kind!r}")


def _where(session_id: int, kind: RecordKind) -> Any:
    _check(kind)
    return (SessionRecord.session_id == session_id) & (SessionRecord.kind == kind)


def save_record(
    db: Session, *, session_id: int, kind: RecordKind, number: int, payload: dict[str, Any]
) -> SessionRecord:
    """Insert or replace record ``number`` of ``kind``."""
    row = db.exec(
        select(SessionRecord).where(_where(session_id, kind), SessionRecord.number == number)
    ).first()
    if row is None:
        row = SessionRecord(session_id=session_id, kind=kind, number=number, payload=payload)
    else:
        row.payload = dict(payload)
    db.add(row)
    db.commit()
    db.refresh(row)
    return row


def get_record(
    db: Session, *, session_id: int, kind: RecordKind, number: int
) -> SessionRecord | None:
    return db.exec(
        select(SessionRecord).where(_where(session_id, kind), SessionRecord.number == number)
    ).first()


def record_payloads(
    db: Session, *, session_id: int, kind: RecordKind, since: int = 0
) -> list[tuple[int, dict[str, Any]]]:
    """``(number, payload)`` of the records of ``kind`` with ``number >= since``, in order.

    One query on two columns (no ORM objects): the behaviour map reads thousands of entries.
    """
    rows = db.exec(
        select(SessionRecord.number, SessionRecord.payload)
        .where(_where(session_id, kind), SessionRecord.number >= since)
        .order_by(col(SessionRecord.number))
    ).all()
    return [(int(number), dict(payload)) for number, payload in rows]


def count_records(db: Session, *, session_id: int, kind: RecordKind, since: int = 0) -> int:
    """How many records of ``kind`` a session has with ``number >= since``."""
    return int(
        db.exec(
            select(func.count())
            .select_from(SessionRecord)
            .where(_where(session_id, kind), SessionRecord.number >= since)
        ).one()
    )


def last_number(db: Session, *, session_id: int, kind: RecordKind) -> int | None:
    """The highest number of a record of ``kind`` (None when there is none)."""
    value = db.exec(select(func.max(SessionRecord.number)).where(_where(session_id, kind))).one()
    return None if value is None else int(value)
