"""Store: record payloads read in one query, one numbering per kind, and the "goto" decision."""

from __future__ import annotations

import pytest
from sqlmodel import Session

from swarmatlas.store import decisions, taxonomies
from swarmatlas.store import records as record_rows
from swarmatlas.store import renders as render_rows
from swarmatlas.store import sessions as session_rows
from swarmatlas.store.errors import StoreError


def _session(db: Session) -> int:
    tax = taxonomies.ensure_default_taxonomy(db)
    assert tax.id is not None
    row = session_rows.create_session_row(db, mode="hil-ns", seed=0, taxonomy_id=tax.id, params={})
    assert row.id is not None
    return row.id


def test_record_payloads_come_in_number_order_from_since(db: Session) -> None:
    sid, other = _session(db), _session(db)
    for number in (2, 0, 1):
        record_rows.save_record(
            db, session_id=sid, kind="generation", number=number, payload={"i": number}
        )
    record_rows.save_record(db, session_id=other, kind="generation", number=0, payload={"i": 99})
    assert record_rows.record_payloads(db, session_id=sid, kind="generation") == [
        (0, {"i": 0}),
        (1, {"i": 1}),
        (2, {"i": 2}),
    ]
    assert record_rows.record_payloads(db, session_id=sid, kind="generation", since=2) == [
        (2, {"i": 2})
    ]
    assert record_rows.record_payloads(db, session_id=sid, kind="generation", since=3) == []


def test_each_kind_has_its_own_numbering_and_a_read_never_returns_another(db: Session) -> None:
    sid = _session(db)
    for number in range(3):
        record_rows.save_record(
            db, session_id=sid, kind="block", number=number, payload={"block": number}
        )
    record_rows.save_record(
        db, session_id=sid, kind="representatives", number=0, payload={"page": 0}
    )
    record_rows.save_record(
        db, session_id=sid, kind="representatives", number=1, payload={"page": 1}
    )
    assert [p for _, p in record_rows.record_payloads(db, session_id=sid, kind="block")] == [
        {"block": 0},
        {"block": 1},
        {"block": 2},
    ]
    pages = record_rows.record_payloads(db, session_id=sid, kind="representatives")
    assert pages == [(0, {"page": 0}), (1, {"page": 1})]
    assert record_rows.count_records(db, session_id=sid, kind="block", since=1) == 2
    assert record_rows.last_number(db, session_id=sid, kind="representatives") == 1
    assert record_rows.last_number(db, session_id=sid, kind="node") is None
    rec = record_rows.get_record(db, session_id=sid, kind="block", number=1)
    assert rec is not None and rec.payload == {"block": 1}
    with pytest.raises(StoreError, match="record kind must be one of .*representatives"):
        record_rows.count_records(db, session_id=sid, kind="page")  # type: ignore[arg-type]


def test_goto_is_a_decision_kind(db: Session) -> None:
    sid = _session(db)
    event = decisions.log_event(db, kind="goto", session_id=sid, generation=3, detail={"to": 1})
    assert event.kind == "goto" and event.detail == {"to": 1}
    with pytest.raises(StoreError, match="kind must be one of .*goto"):
        decisions.log_event(db, kind="jump", session_id=sid)


def test_render_specs_are_registered_in_bulk_once_each(db: Session) -> None:
    spec = {"genome": [0.5] * 9, "seed": 1, "n_agents": 24, "steps": 10, "settings": {"size": 8}}
    a, b = {**spec, "key": "a" * 32}, {**spec, "key": "b" * 32, "seed": 2}
    specs = [a, b, a]
    assert render_rows.save_render_specs(db, specs=specs) == 2
    assert render_rows.save_render_specs(db, specs=specs) == 0
    assert render_rows.save_render_specs(db, specs=[]) == 0
    assert render_rows.get_render_spec(db, key="b" * 32).seed == 2
