"""A data folder made before study mode keeps working: its tables gain nothing that
``create_all`` cannot add (study mode only adds tables), every row is served as before, and
studies run in it."""

from __future__ import annotations

import sqlite3
from pathlib import Path

from sqlmodel import Session, SQLModel

from swarmatlas.store import models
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
    "generation_record": ["id", "session_id", "index", "payload", "created_at"],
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


def test_the_tables_of_older_data_folders_keep_their_columns() -> None:
    tables = SQLModel.metadata.tables
    for name, columns in EXISTING.items():
        assert [c.name for c in tables[name].columns] == columns, (
            f"{name} changed: add a migration for data folders made before"
        )


def test_a_data_folder_made_before_study_mode_is_served_and_runs_studies(tmp_path: Path) -> None:
    data = tmp_path / "data"
    data.mkdir()
    engine = make_engine(f"sqlite:///{data / 'swarmatlas.db'}")
    old = [SQLModel.metadata.tables[name] for name in EXISTING]
    SQLModel.metadata.create_all(engine, tables=old)  # the folder as an older version left it
    with Session(engine) as db:
        tax = models.Taxonomy(name="Mine", labels=["Snake"])
        db.add(tax)
        db.commit()
        db.refresh(tax)
        db.add(
            models.Discovery(
                taxonomy_id=tax.id, genome=[0.5] * 9, seed=3, n_agents=24, steps=100, label="Snake"
            )
        )
        db.commit()
    engine.dispose()
    with admin_client(data) as client:
        taxonomies = client.get("/api/taxonomies", headers=ADMIN_H).json()
        assert [(t["name"], t["discovery_count"]) for t in taxonomies] == [("Mine", 1)]
        detail = client.get(f"/api/taxonomies/{taxonomies[0]['id']}", headers=ADMIN_H).json()
        assert detail["discoveries"][0]["seed"] == 3
        study = make_study(client)
        token = add_people(client, study["id"], 1)[0]["token"]
        assert begin(client, token)["stage"] == "working"
    names = {
        row[0]
        for row in sqlite3.connect(data / "swarmatlas.db").execute(
            "SELECT name FROM sqlite_master WHERE type = 'table'"
        )
    }
    assert {"study", "participant", "participation", "render_use"} <= names
