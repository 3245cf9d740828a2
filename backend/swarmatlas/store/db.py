"""Database engine (SQLite in WAL mode) and table creation.

``synchronous=FULL`` makes every committed transaction durable across a SIGKILL of the server
(WAL + NORMAL is durable against a process crash too, but FULL also covers a power cut).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

from sqlalchemy import event
from sqlalchemy.engine import Engine
from sqlmodel import Session, SQLModel, create_engine

from swarmatlas.store import migrations, models, robustness  # noqa: F401  (they register the tables)


def _sqlite_pragmas(dbapi_connection: Any, _record: Any) -> None:
    cursor = dbapi_connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA synchronous=FULL")
    cursor.execute("PRAGMA foreign_keys=ON")
    cursor.execute("PRAGMA busy_timeout=10000")
    cursor.close()


def make_engine(url: str) -> Engine:
    """Build an engine; SQLite files get WAL mode, FULL sync, foreign keys and a busy timeout."""
    if url.startswith("sqlite"):
        path = url.split("///", 1)[-1]
        if path and path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        # An unbounded overflow: async routes may hold a session across an await (a render,
        # a simulation); with a bounded pool enough such requests would block the event loop
        # in checkout, and so the whole server. Idle connections beyond 8 are closed.
        engine = create_engine(
            url,
            connect_args={"check_same_thread": False, "timeout": 10},
            pool_size=8,
            max_overflow=-1,
        )
        event.listen(engine, "connect", _sqlite_pragmas)
    else:
        engine = create_engine(url)
    return engine


def init_db(engine: Engine) -> None:
    """Create every table that does not exist yet, then bring an older folder's rows up to
    date (:mod:`swarmatlas.store.migrations`)."""
    SQLModel.metadata.create_all(engine)
    migrations.move_generation_records(engine)
    migrations.add_model_columns(engine)


def session_scope(engine: Engine) -> Iterator[Session]:
    """Yield one database session (a FastAPI dependency generator)."""
    with Session(engine) as session:
        yield session
