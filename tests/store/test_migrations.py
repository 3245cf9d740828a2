"""An older data folder's ``generation_record`` rows (one ``index`` for every kind of record)
become ``session_record`` rows with their kind and their number in that kind, once."""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

from sqlmodel import Session

from swarmatlas.store import records as record_rows
from swarmatlas.store.db import init_db, make_engine
from tests.store.test_existing_data import make_old_folder

#: (session id, mode): one session of each mode that stored records
SESSIONS = ((1, "hil-ns"), (2, "swarm-chemistry"), (3, "automated"))
BLOCK = {"genomes": [[0.1] * 9], "seeds": [5], "vectors": [[0.2, 0.3]]}
PAGE = {"tiles": [{"genome": [0.1] * 9, "seed": 5, "score": 1.0}], "archive_index": [0]}
#: (session, old index, payload): two HIL-NS generations, two Chemistry nodes, an Automated
#: session with its representatives (0), three blocks (1..3) and a re-cluster page (4)
OLD_ROWS = (
    [(1, g, {"g": g}) for g in (0, 1)]
    + [(2, n, {"tiles": [], "node": n}) for n in (0, 1)]
    + [(3, 0, PAGE)]
    + [(3, i, {**BLOCK, "seeds": [i]}) for i in (1, 2, 3)]
    + [(3, 4, {**PAGE, "space": {"metric": "nca"}})]
)


def _old_folder(path: Path) -> None:
    make_old_folder(path)
    with sqlite3.connect(path) as conn:
        conn.execute("INSERT INTO taxonomy (id, name, labels, created_at) VALUES (1, 'T', '[]', 0)")
        for sid, mode in SESSIONS:
            conn.execute(
                "INSERT INTO discovery_session (id, mode, seed, taxonomy_id, params, state, "
                "status, created_at, updated_at) VALUES (?, ?, 0, 1, '{}', '{}', 'ready', 0, 0)",
                (sid, mode),
            )
        conn.executemany(
            'INSERT INTO generation_record (session_id, "index", payload, created_at) '
            "VALUES (?, ?, ?, '2026-01-01 00:00:00')",
            [(sid, index, json.dumps(payload)) for sid, index, payload in OLD_ROWS],
        )


def test_old_records_get_their_kind_and_number_and_the_old_table_goes(tmp_path: Path) -> None:
    path = tmp_path / "swarmatlas.db"
    _old_folder(path)
    engine = make_engine(f"sqlite:///{path}")
    init_db(engine)
    init_db(engine)  # every start runs it: nothing moves twice
    with Session(engine) as db:

        def read(sid: int, kind: record_rows.RecordKind) -> list[tuple[int, dict[str, object]]]:
            return record_rows.record_payloads(db, session_id=sid, kind=kind)

        assert read(1, "generation") == [(0, {"g": 0}), (1, {"g": 1})]
        assert read(2, "node") == [(0, {"tiles": [], "node": 0}), (1, {"tiles": [], "node": 1})]
        assert read(3, "block") == [(b, {**BLOCK, "seeds": [b + 1]}) for b in (0, 1, 2)]
        # the pages keep their numbers: the state's "shown" and saved discoveries name them
        assert read(3, "representatives") == [(0, PAGE), (4, {**PAGE, "space": {"metric": "nca"}})]
        assert read(1, "node") == read(2, "generation") == read(3, "generation") == []
        assert record_rows.last_number(db, session_id=3, kind="representatives") == 4
    engine.dispose()
    tables = {
        r[0]
        for r in sqlite3.connect(path).execute("SELECT name FROM sqlite_master WHERE type='table'")
    }
    assert "generation_record" not in tables and "session_record" in tables
