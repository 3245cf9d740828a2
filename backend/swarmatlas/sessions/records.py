"""One kind of a session's stored records, as the session reads and writes them.

A session holds one :class:`Records` per kind it writes (``HilNsSession.generations``,
``AutomatedSession.blocks`` / ``pages``, ``ChemistrySession.nodes``); each reads and writes only
its own kind, so a block can never be read as a page (see :mod:`swarmatlas.store.records`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from sqlmodel import Session

from swarmatlas.store import records as record_rows
from swarmatlas.store.records import RecordKind

Payload = dict[str, Any]


class Records:
    """The records of one ``kind`` of session ``session_id``; ``saved(number, payload)`` is
    called after each write (the session keeps its caches of shown tiles with it)."""

    def __init__(
        self,
        db: Callable[[], Session],
        session_id: int,
        kind: RecordKind,
        saved: Callable[[int, Payload], None] | None = None,
    ) -> None:
        self._db, self.session_id, self.kind, self._saved = db, session_id, kind, saved

    def save(self, number: int, payload: Payload) -> None:
        """Write record ``number`` (insert or replace)."""
        with self._db() as db:
            record_rows.save_record(
                db, session_id=self.session_id, kind=self.kind, number=number, payload=payload
            )
        if self._saved is not None:
            self._saved(number, payload)

    def load(self, number: int) -> Payload | None:
        with self._db() as db:
            row = record_rows.get_record(
                db, session_id=self.session_id, kind=self.kind, number=number
            )
            return None if row is None else dict(row.payload)

    def payloads(self, since: int = 0) -> list[tuple[int, Payload]]:
        """``(number, payload)`` of the records with ``number >= since``, in order (one query)."""
        with self._db() as db:
            return record_rows.record_payloads(
                db, session_id=self.session_id, kind=self.kind, since=since
            )

    def count(self, since: int = 0) -> int:
        with self._db() as db:
            return record_rows.count_records(
                db, session_id=self.session_id, kind=self.kind, since=since
            )

    def next_number(self) -> int:
        """One past the highest number stored (0 when there is none)."""
        with self._db() as db:
            last = record_rows.last_number(db, session_id=self.session_id, kind=self.kind)
        return 0 if last is None else last + 1
