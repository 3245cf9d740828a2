"""A data folder made before study mode keeps working: its tables gain nothing that
``create_all`` cannot add (study mode only adds tables; a replaced table's rows are moved by
``init_db``), every row is served as before, and studies run in it."""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

from sqlmodel import SQLModel

from swarmatlas.store.db import make_engine
from tests.api.study_support import ADMIN_H, add_people, admin_client, begin, make_study

#: The tables (and their columns) of a data folder before study mode. ``init_db`` only creates
#: missing tables: a column added to one of these needs a migration (PRAGMA table_info, then
#: ALTER TABLE ... ADD COLUMN) so that such a folder keeps working.
EXISTING = {
    "taxonomy": ["id", "name", "labels", "created_at"],
    "discovery": [
        "id",
        "taxonomy_id",
        "genome",
        "seed",
        "n_agents",
        "steps",
        "label",
        "note",
        "session_id",
        "mode",
        "generation",
        "tile",
        "created_at",
    ],
    "discovery_session": [
        "id",
        "mode",
        "seed",
        "taxonomy_id",
        "params",
        "state",
        "status",
        "error",
        "created_at",
        "updated_at",
    ],
    "decision_event": [
        "id",
        "session_id",
        "taxonomy_id",
        "kind",
        "generation",
        "tile",
        "discovery_id",
        "label",
        "since_shown_s",
        "detail",
        "created_at",
    ],
    "render_spec": ["key", "genome", "seed", "n_agents", "steps", "settings", "created_at"],
}
#: Columns added since (``migrations.add_model_columns``: ALTER TABLE ... ADD COLUMN, last, NULL
#: in every older row = the paper's capability model).
ADDED: dict[str, list[str]] = {
    "discovery": ["model"],
    "discovery_session": ["model"],
    "render_spec": ["model"],
}
#: Tables of older folders that are replaced: ``init_db`` moves their rows (and drops them).
#: ``generation_record`` numbered every record of a session in one ``index``; its rows are now
#: ``session_record`` rows, each with a kind and its number in that kind (test_migrations.py).
REPLACED: dict[str, tuple[str, ...]] = {
    "generation_record": (
        """CREATE TABLE generation_record (
        id INTEGER NOT NULL,
        session_id INTEGER NOT NULL,
        "index" INTEGER NOT NULL,
        payload JSON NOT NULL,
        created_at DATETIME NOT NULL,
        PRIMARY KEY (id),
        UNIQUE (session_id, "index"),
        FOREIGN KEY(session_id) REFERENCES discovery_session (id)
    )""",
        "CREATE INDEX ix_generation_record_session_id ON generation_record (session_id)",
    ),
}


def make_old_folder(path: Path) -> None:
    """The database file of a data folder as an older version left it (no rows)."""
    engine = make_engine(f"sqlite:///{path}")
    old = [SQLModel.metadata.tables[name] for name in EXISTING]
    SQLModel.metadata.create_all(engine, tables=old)
    engine.dispose()
    with sqlite3.connect(path) as conn:
        for table, columns in ADDED.items():  # the older folder had not these columns
            for column in columns:
                conn.execute(f'ALTER TABLE "{table}" DROP COLUMN "{column}"')
        for statements in REPLACED.values():
            for ddl in statements:
                conn.execute(ddl)


def test_the_tables_of_older_data_folders_keep_their_columns() -> None:
    tables = SQLModel.metadata.tables
    for name, columns in EXISTING.items():
        added = ADDED.get(name, [])
        assert [c.name for c in tables[name].columns] == columns + added, (
            f"{name} changed: add a migration for data folders made before"
        )
    assert not set(REPLACED) & set(tables), "a replaced table is back: its rows were moved"


def test_a_data_folder_made_before_study_mode_is_served_and_runs_studies(tmp_path: Path) -> None:
    data = tmp_path / "data"
    data.mkdir()
    make_old_folder(data / "swarmatlas.db")  # the folder as an older version left it
    with sqlite3.connect(data / "swarmatlas.db") as conn:  # rows as the older version wrote
        conn.execute(
            "INSERT INTO taxonomy (name, labels, created_at) VALUES (?, ?, ?)",
            ("Mine", '["Snake"]', "2026-01-01 00:00:00"),
        )
        conn.execute(
            "INSERT INTO discovery (taxonomy_id, genome, seed, n_agents, steps, label, note,"
            " created_at) VALUES (1, ?, 3, 24, 100, 'Snake', '', '2026-01-01 00:00:00')",
            (json.dumps([0.5] * 9),),
        )
    with admin_client(data) as client:
        taxonomies = client.get("/api/taxonomies", headers=ADMIN_H).json()
        assert [(t["name"], t["discovery_count"]) for t in taxonomies] == [("Mine", 1)]
        detail = client.get(f"/api/taxonomies/{taxonomies[0]['id']}", headers=ADMIN_H).json()
        assert detail["discoveries"][0]["seed"] == 3
        assert detail["discoveries"][0]["model"]["name"] == "paper"  # older rows: the paper's
        study = make_study(client)
        token = add_people(client, study["id"], 1)[0]["token"]
        assert begin(client, token)["stage"] == "working"
    names = {
        row[0]
        for row in sqlite3.connect(data / "swarmatlas.db").execute(
            "SELECT name FROM sqlite_master WHERE type = 'table'"
        )
    }
    assert {"study", "participant", "participation", "render_use", "session_record"} <= names
    assert "generation_record" not in names
