from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from sqlmodel import Session

from swarmatlas.store.db import init_db, make_engine


@pytest.fixture
def db(tmp_path: Path) -> Iterator[Session]:
    """A database session on a fresh SQLite file."""
    engine = make_engine(f"sqlite:///{tmp_path / 'db' / 'x.db'}")
    init_db(engine)
    with Session(engine) as session:
        yield session
    engine.dispose()
