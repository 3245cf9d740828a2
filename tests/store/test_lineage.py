"""A data folder made before lineage existed opens, gains the lineage table, keeps its rows,
imports with lineage, and a discovery's lineage goes with it."""

from __future__ import annotations

import sqlite3
from pathlib import Path

from sqlmodel import Session

from swarmatlas.store import exchange, lineage, models
from swarmatlas.store import taxonomies as repo
from swarmatlas.store.db import init_db, make_engine
from tests.store.test_existing_data import make_old_folder


def _tables(path: Path) -> set[str]:
    with sqlite3.connect(path) as conn:
        return {r[0] for r in conn.execute("SELECT name FROM sqlite_master WHERE type='table'")}


def test_an_old_data_folder_gains_lineage_and_keeps_its_rows(tmp_path: Path) -> None:
    path = tmp_path / "swarmatlas.db"
    make_old_folder(path)
    with sqlite3.connect(path) as conn:
        conn.execute(
            "INSERT INTO taxonomy (id, name, labels, created_at) "
            "VALUES (1, 'T', '[\"Eye\"]', '2026-01-01 00:00:00')"
        )
        conn.execute(
            "INSERT INTO discovery (id, taxonomy_id, genome, seed, n_agents, steps, label, note, "
            "created_at) VALUES (5, 1, '[0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5]', 3, 24, 100, "
            "'Eye', '', '2026-01-01 00:00:00')"
        )
    assert "lineage" not in _tables(path)
    engine = make_engine(f"sqlite:///{path}")
    init_db(engine)
    init_db(engine)  # every start runs it
    assert "lineage" in _tables(path)
    with Session(engine) as db:
        exported = exchange.export_json(db, taxonomy_id=1)
        assert exported["taxonomy"]["lineage"] == [] and exported["discoveries"][0]["id"] == 5
        tax = exchange.import_json(db, payload=exported, name="copy")
        assert tax.id is not None
        (copy,) = repo.list_discoveries(db, taxonomy_id=tax.id)
        assert copy.id is not None
        steps = lineage.discovery_lineages(db, discovery_ids=[copy.id])[copy.id]
        assert steps[0]["original_id"] == 5 and steps[0]["source"]["taxonomy_name"] == "T"
        assert lineage.taxonomy_lineage(db, taxonomy_id=tax.id)[0]["source"]["taxonomy_id"] == 1
        repo.delete_discovery(db, discovery_id=copy.id)  # its lineage row goes with it
        assert db.get(models.LineageRecord, 2) is None
        assert lineage.discovery_lineages(db, discovery_ids=[copy.id]) == {}
    engine.dispose()


def test_an_imported_discovery_keeps_its_source_session_in_the_lineage_only(
    tmp_path: Path,
) -> None:
    engine = make_engine(f"sqlite:///{tmp_path / 'db.sqlite'}")
    init_db(engine)
    with Session(engine) as db:
        tax = repo.create_taxonomy(db, name="T", labels=["Eye"])
        payload = exchange.export_json(db, taxonomy_id=tax.id or 0)
        record = {"id": 40, "genome": [0.5] * 9, "seed": 1, "n_agents": 24, "steps": 50}
        payload["discoveries"] = [{**record, "session_id": 12, "mode": "hil-ns"}]
        new = exchange.import_json(db, payload=payload)
        (disc,) = repo.list_discoveries(db, taxonomy_id=new.id)
        # session 12 is a session of the other data folder, not of this one
        assert disc.session_id is None and disc.mode == "hil-ns"
        step = lineage.discovery_lineages(db, discovery_ids=[disc.id or 0])[disc.id or 0][0]
        assert (step["original_id"], step["original_session_id"]) == (40, 12)
    engine.dispose()
