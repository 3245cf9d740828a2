"""Store: WAL mode, labels, discoveries, decision log, render specs."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta
from pathlib import Path

import pytest
from sqlalchemy import text
from sqlmodel import Session

from swarmatlas.config import PAPER_LABELS
from swarmatlas.store import decisions, exchange, taxonomies
from swarmatlas.store import sessions as session_rows
from swarmatlas.store.db import init_db, make_engine
from swarmatlas.store.errors import NameTakenError, NotFoundError, StoreError

GENOME = [-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5]


def test_sqlite_runs_in_wal_mode_with_full_sync(db: Session) -> None:
    assert db.exec(text("PRAGMA journal_mode")).one()[0] == "wal"  # type: ignore[call-overload]
    assert db.exec(text("PRAGMA synchronous")).one()[0] == 2  # type: ignore[call-overload]


def test_default_taxonomy_is_created_once(db: Session) -> None:
    a = taxonomies.ensure_default_taxonomy(db)
    b = taxonomies.ensure_default_taxonomy(db)
    assert a.id == b.id
    assert a.labels == list(PAPER_LABELS)
    assert len(a.labels) == 24


def test_labels_are_cleaned_and_checked(db: Session) -> None:
    with pytest.raises(StoreError, match="non-empty"):
        taxonomies.create_taxonomy(db, name="t", labels=["  "])
    with pytest.raises(StoreError, match="at most 80"):
        taxonomies.create_taxonomy(db, name="t", labels=["x" * 81])
    tax = taxonomies.create_taxonomy(db, name="t", labels=[" a ", "b"])
    assert tax.labels == ["a", "b"]
    with pytest.raises(StoreError, match="valid Unicode"):
        taxonomies.create_taxonomy(db, name="t", labels=["bad \udc80 surrogate"])
    assert tax.id is not None
    with pytest.raises(NameTakenError, match="already exists"):  # a 409, not a 422
        taxonomies.rename_label(db, taxonomy_id=tax.id, old="a", new="b")


def test_merge_keeps_the_targets_position(db: Session) -> None:
    tax = taxonomies.create_taxonomy(db, name="t", labels=["a", "b", "c", "d"])
    assert tax.id is not None
    taxonomies.create_discovery(
        db, taxonomy_id=tax.id, genome=GENOME, seed=1, n_agents=24, steps=10, label="c"
    )
    out = taxonomies.merge_labels(db, taxonomy_id=tax.id, sources=["c", "a"], into="b")
    assert out.labels == ["b", "d"]
    assert [d.label for d in taxonomies.list_discoveries(db, taxonomy_id=tax.id)] == ["b"]


def test_event_since_shown_counts_from_the_latest_show(
    db: Session, monkeypatch: pytest.MonkeyPatch
) -> None:
    tax = taxonomies.ensure_default_taxonomy(db)
    assert tax.id is not None
    row = session_rows.create_session_row(
        db, mode="hil-rand", seed=0, taxonomy_id=tax.id, params={}
    )
    assert row.id is not None
    shown_at = datetime(2026, 1, 2, 3, 4, 5, tzinfo=UTC)
    clock = iter([shown_at, shown_at + timedelta(seconds=2.5), shown_at + timedelta(seconds=3)])
    monkeypatch.setattr(decisions, "utcnow", lambda: next(clock))  # the log's clock
    decisions.log_event(db, kind="shown", session_id=row.id, generation=0, tile=1)
    saved = decisions.log_event(db, kind="saved", session_id=row.id, generation=0, tile=1)
    other = decisions.log_event(db, kind="saved", session_id=row.id, generation=0, tile=2)
    assert saved.since_shown_s == 2.5
    assert other.since_shown_s is None
    with pytest.raises(StoreError, match="kind must be one of"):
        decisions.log_event(db, kind="danced", session_id=row.id)


def test_unknown_ids_raise_not_found_naming_them(db: Session) -> None:
    with pytest.raises(NotFoundError, match="taxonomy 7"):
        taxonomies.get_taxonomy(db, taxonomy_id=7)
    with pytest.raises(NotFoundError, match="discovery 8"):
        taxonomies.get_discovery(db, discovery_id=8)
    with pytest.raises(NotFoundError, match="session 9"):
        session_rows.get_session_row(db, session_id=9)


def test_committed_discovery_survives_a_new_engine(tmp_path: Path) -> None:
    url = f"sqlite:///{tmp_path / 'y.db'}"
    engine = make_engine(url)
    init_db(engine)
    with Session(engine) as db:
        tax = taxonomies.ensure_default_taxonomy(db)
        assert tax.id is not None
        taxonomies.create_discovery(
            db, taxonomy_id=tax.id, genome=GENOME, seed=3, n_agents=24, steps=5, label="Milling"
        )
    engine2 = make_engine(url)  # a second process's view: no close of the first engine
    with Session(engine2) as db:
        assert [d.label for d in taxonomies.list_discoveries(db)] == ["Milling"]
    engine.dispose()
    engine2.dispose()


def test_export_import_round_trip_in_the_store(db: Session) -> None:
    tax = taxonomies.create_taxonomy(db, name="t", labels=["a"])
    assert tax.id is not None
    taxonomies.create_discovery(
        db,
        taxonomy_id=tax.id,
        genome=GENOME,
        seed=3,
        n_agents=30,
        steps=5,
        label="a",
        mode="hil-ns",
        session_id=4,
        generation=2,
        tile=1,
        note="n",
    )
    doc = exchange.export_json(db, taxonomy_id=tax.id)
    new = exchange.import_json(db, payload=doc)
    assert new.id is not None
    again = exchange.export_json(db, taxonomy_id=new.id)
    # the session id names a session of the exporting data folder: the lineage keeps it
    drop = ("id", "lineage", "session_id")
    strip = [{k: v for k, v in d.items() if k not in drop} for d in doc["discoveries"]]
    assert [{k: v for k, v in d.items() if k not in drop} for d in again["discoveries"]] == strip
    assert again["discoveries"][0]["n_a"] == 15
    assert again["discoveries"][0]["session_id"] is None
    assert again["discoveries"][0]["lineage"][0]["original_session_id"] == 4
