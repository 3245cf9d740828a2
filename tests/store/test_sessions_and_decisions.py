"""Store: generation payloads read in one query, and the "goto" decision."""

from __future__ import annotations

import pytest
from sqlmodel import Session

from swarmatlas.store import decisions, taxonomies
from swarmatlas.store import renders as render_rows
from swarmatlas.store import sessions as session_rows
from swarmatlas.store.errors import StoreError


def _session(db: Session) -> int:
    tax = taxonomies.ensure_default_taxonomy(db)
    assert tax.id is not None
    row = session_rows.create_session_row(db, mode="hil-ns", seed=0, taxonomy_id=tax.id, params={})
    assert row.id is not None
    return row.id


def test_generation_payloads_come_in_index_order_from_since(db: Session) -> None:
    sid, other = _session(db), _session(db)
    for index in (2, 0, 1):
        session_rows.save_generation(db, session_id=sid, index=index, payload={"i": index})
    session_rows.save_generation(db, session_id=other, index=0, payload={"i": 99})
    assert session_rows.generation_payloads(db, session_id=sid) == [
        (0, {"i": 0}),
        (1, {"i": 1}),
        (2, {"i": 2}),
    ]
    assert session_rows.generation_payloads(db, session_id=sid, since=2) == [(2, {"i": 2})]
    assert session_rows.generation_payloads(db, session_id=sid, since=3) == []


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
