"""GET /api/experiments/automated/table: Table I from the labels of the sweep's sessions."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from swarmatlas.experiments.plan import SweepConfig
from swarmatlas.experiments.sessions import SWEEP_TAXONOMY, create_sessions, open_store
from tests.api.support import GOOD_GENOME, running_client

TABLE = "/api/experiments/automated/table"
OTHER = [0.2, -0.4, 0.9, -1.0, 0.6, 0.1, -0.3, 0.8, 0.25]


def _taxonomy(rep: str, source: str, method: str, seed: int) -> dict[str, Any]:
    """A sweep taxonomy as ``run_sweep`` returns it, with two representatives."""
    return {
        "key": f"{rep}/{source}/{method}/s{seed}",
        "representation": rep,
        "source": source,
        "method": method,
        "seed": seed,
        "representatives": [
            {"genome": GOOD_GENOME, "seed": 3, "size": 7, "index": 0},
            {"genome": OTHER, "seed": 4, "size": 2, "index": 5},
        ],
    }


def _cell(table: dict[str, Any], row: str, column: str) -> dict[str, Any]:
    found = [c for c in table["cells"] if c["row"] == row and c["column"] == column]
    assert len(found) == 1
    return found[0]


def _label(client: TestClient, tax: int, session: int, tile: int, label: str) -> None:
    r = client.post(
        f"/api/taxonomies/{tax}/discoveries",
        json={"session_id": session, "generation": 0, "tile": tile, "label": label},
    )
    assert r.status_code == 201, r.text


def test_without_a_sweep_every_cell_is_there_and_empty(client: TestClient) -> None:
    r = client.get(TABLE)
    assert r.status_code == 200, r.text
    body = r.json()
    assert [row["title"] for row in body["rows"]] == [
        "Agnostic NS",
        "Aware NS",
        "Agnostic Random",
        "Aware Random",
    ]
    assert [c["family_title"] for c in body["columns"][::3]] == [
        "Hand-Crafted Features",
        "Learned Embedding",
        "Pretrained ResNet18",
    ]
    assert [c["method_title"] for c in body["columns"][:3]] == [
        "k-Medoids",
        "Hierarchical",
        "Spectral",
    ]
    assert len(body["cells"]) == 36
    assert {(c["row"], c["column"]) for c in body["cells"]} == {
        (r["key"], c["key"]) for r in body["rows"] for c in body["columns"]
    }
    assert all(
        c["n"] == 0 and c["mean"] is None and c["se"] is None and c["session_ids"] == []
        for c in body["cells"]
    )
    assert body["taxonomy"] == SWEEP_TAXONOMY and body["taxonomy_id"] is None


def test_labels_saved_from_sweep_sessions_fill_their_cell(tmp_path: Path) -> None:
    data = tmp_path / "data"
    config = SweepConfig.quick(representations=("handcrafted", "learned-aware"), seeds=(0, 1))
    taxonomies = [
        _taxonomy("handcrafted", "random", "kmedoids", 0),
        _taxonomy("handcrafted", "random", "kmedoids", 1),
        _taxonomy("learned-aware", "novelty", "spectral", 0),
    ]
    ids = create_sessions(open_store(data), config, taxonomies, tmp_path / "results")
    a, b = ids["handcrafted/random/kmedoids/s0"], ids["handcrafted/random/kmedoids/s1"]
    c = ids["learned-aware/novelty/spectral/s0"]
    with running_client(data) as client:
        body = client.get(TABLE).json()
        tax = body["taxonomy_id"]
        assert tax is not None
        cell = _cell(body, "random-agnostic", "handcrafted-kmedoids")
        assert (cell["n"], cell["labelled"], cell["unlabelled"], cell["mean"]) == (2, 0, 2, None)
        assert cell["session_ids"] == sorted([a, b]) == cell["unlabelled_session_ids"]
        assert _cell(body, "novelty-aware", "learned-spectral")["session_ids"] == [c]
        # aware and agnostic, novelty and random, are different rows
        assert _cell(body, "novelty-agnostic", "learned-spectral")["n"] == 0
        assert _cell(body, "random-aware", "handcrafted-kmedoids")["n"] == 0

        _label(client, tax, a, 0, "Milling")
        _label(client, tax, a, 1, "Dispersal")
        cell = _cell(client.get(TABLE).json(), "random-agnostic", "handcrafted-kmedoids")
        assert (cell["labelled"], cell["unlabelled"], cell["counts"]) == (1, 1, [2])
        assert (cell["mean"], cell["se"]) == (2.0, 0.0)
        assert cell["unlabelled_session_ids"] == [b]

        _label(client, tax, b, 0, "Milling")
        _label(client, tax, b, 1, "Milling")  # same label twice: one distinct behaviour
        cell = _cell(client.get(TABLE).json(), "random-agnostic", "handcrafted-kmedoids")
        assert (cell["n"], cell["labelled"], cell["unlabelled"]) == (2, 2, 0)
        assert sorted(cell["counts"]) == [1, 2]
        assert cell["mean"] == 1.5 and abs(cell["se"] - 0.5) < 1e-12
        assert cell["session_ids"] == sorted([a, b]) and cell["unlabelled_session_ids"] == []
