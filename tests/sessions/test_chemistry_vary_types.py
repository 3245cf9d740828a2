"""A Swarm Chemistry session with ``vary_types``: an Advance may add or remove a type, each
tile then carries its own model, renders and saves under it, and a restart keeps it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from swarmatlas.capability import get_model
from swarmatlas.capability.resolve import resolve_model
from swarmatlas.search.chemistry import ChemistryTree
from tests.api.support import running_client

THREE = get_model("three-types")
FOUR = get_model("four-types")
# seed 16: the first Advance (tile 0 selected) adds a type (found offline with ChemistryTree)
BODY = {"mode": "swarm-chemistry", "model": "three-types", "seed": 16, "steps": 60}
VARY = {**BODY, "vary_types": True}


def _advance(client: TestClient, sid: int, selected: list[int]) -> dict[str, Any]:
    r = client.post(f"/api/sessions/{sid}/advance", json={"selected": selected})
    assert r.status_code == 200, r.text
    return dict(r.json())


def test_the_seed_adds_a_type_on_its_first_advance() -> None:
    tree = ChemistryTree(16, model=THREE, vary_types=True)
    assert tree.advance(0, [0]).model == FOUR


def test_an_advance_that_adds_a_type_shows_tiles_of_the_sibling_model(tmp_path: Path) -> None:
    data = tmp_path / "data"
    with running_client(data) as client:
        r = client.post("/api/sessions", json=VARY)
        assert r.status_code == 201, r.text
        first = r.json()
        assert first["params"]["vary_types"] is True
        assert all("model" not in t for t in first["current"]["tiles"])  # the session's own
        sid = first["id"]
        child = _advance(client, sid, [0])
        tiles = child["current"]["tiles"]
        assert child["model"]["name"] == "three-types"  # the session's model stays
        for t in tiles:
            assert t["model"]["name"] == "four-types" and t["model"]["n_types"] == 4
            assert len(t["genome"]) == t["model"]["genome_length"] == FOUR.genome_length
            FOUR.validate_genome(t["genome"])
        gif = client.get(tiles[0]["gif_url"])
        assert gif.status_code == 200 and gif.content[:3] == b"GIF"
        saved = client.post(
            f"/api/taxonomies/{child['taxonomy_id']}/discoveries",
            json={"session_id": sid, "generation": child["generation"], "tile": 0},
        )
        assert saved.status_code == 201, saved.text
        assert saved.json()["model"]["name"] == "four-types"
        own = resolve_model(saved.json()["model_definition"])
        assert (
            own == FOUR and list(own.validate_genome(saved.json()["genome"])) == tiles[0]["genome"]
        )
        assert saved.json()["gif_url"] == tiles[0]["gif_url"]
    with running_client(data) as client:  # a restart restores the node with its model
        again = client.get(f"/api/sessions/{sid}").json()
        assert again["generation"] == child["generation"]
        assert [t["model"]["name"] for t in again["current"]["tiles"]] == ["four-types"] * 8
        assert [t["genome"] for t in again["current"]["tiles"]] == [t["genome"] for t in tiles]
        nxt = _advance(client, sid, [1])
        for t in nxt["current"]["tiles"]:
            model = get_model(t["model"]["name"]) if "model" in t else THREE
            assert len(t["genome"]) == model.genome_length


def test_without_vary_types_the_tiles_name_no_model_and_params_omit_it(
    client: TestClient,
) -> None:
    body = client.post("/api/sessions", json=BODY).json()
    assert "vary_types" not in body["params"]
    child = _advance(client, body["id"], [0])
    for t in child["current"]["tiles"]:
        assert "model" not in t and len(t["genome"]) == THREE.genome_length
    paper = client.post("/api/sessions", json={"mode": "swarm-chemistry", "seed": 4}).json()
    assert "vary_types" not in paper["params"] and "model" not in paper["params"]
    assert all("model" not in t for t in paper["current"]["tiles"])


def test_vary_types_is_refused_where_the_model_cannot_vary(client: TestClient) -> None:
    own = THREE.to_json()
    own["name"] = "sees-one"
    own["sensors"] = [{**own["sensors"][0], "sees": 0}]
    r = client.post("/api/sessions", json={**VARY, "model": own})
    assert r.status_code == 422, r.text
    assert "vary_types" in r.text and "sees type 0" in r.text
    r = client.post("/api/sessions", json={**VARY, "model": "paper", "n_agents": 30})
    assert r.status_code == 422 and "n_agents" in r.text
    r = client.post("/api/sessions", json={**VARY, "vary_types": "yes"})
    assert r.status_code == 422 and "vary_types" in r.text
