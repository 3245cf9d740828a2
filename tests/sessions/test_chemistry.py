"""Swarm Chemistry sessions: advance with 1-2 tiles, exact back, skip, restart."""

from __future__ import annotations

from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from swarmatlas.search.chemistry import ChemistryTree
from tests.api.support import running_client, without_suggestions

BODY = {"mode": "swarm-chemistry", "seed": 4, "steps": 100}


def _genomes(body: dict) -> list[list[float]]:
    return [t["genome"] for t in body["current"]["tiles"]]


def test_first_generation_is_the_trees_root(client: TestClient) -> None:
    body = client.post("/api/sessions", json=BODY).json()
    assert len(body["current"]["tiles"]) == 8
    assert _genomes(body) == ChemistryTree(4).root.genomes.tolist()
    assert not body["can_back"]


@pytest.mark.parametrize("selected", [[], [0, 1, 2], [8], [-1], [3, 3]])
def test_advance_needs_one_or_two_distinct_tiles(client: TestClient, selected: list[int]) -> None:
    sid = client.post("/api/sessions", json=BODY).json()["id"]
    r = client.post(f"/api/sessions/{sid}/advance", json={"selected": selected})
    assert r.status_code == 422
    assert "selected" in r.json()["detail"]
    assert client.get(f"/api/sessions/{sid}").json()["generation"] == 0


def test_advance_keeps_parents_and_back_is_exact(client: TestClient) -> None:
    first = client.post("/api/sessions", json=BODY).json()
    sid = first["id"]
    child = client.post(f"/api/sessions/{sid}/advance", json={"selected": [2, 5]}).json()
    tiles = child["current"]["tiles"]
    assert child["generation"] == 1 and child["can_back"]
    parents = first["current"]["tiles"]
    assert (tiles[5]["genome"], tiles[5]["seed"]) == (parents[2]["genome"], parents[2]["seed"])
    assert (tiles[6]["genome"], tiles[6]["seed"]) == (parents[5]["genome"], parents[5]["seed"])
    back = client.post(f"/api/sessions/{sid}/back").json()
    # exactly the same generation; its suggestions are what the taxonomy knows now (the gallery
    # prior may have finished loading in between)
    assert without_suggestions(back["current"]) == without_suggestions(first["current"])
    r = client.post(f"/api/sessions/{sid}/back")
    assert r.status_code == 409 and "initial generation" in r.json()["detail"]


def test_skip_gives_eight_new_random_controllers(client: TestClient) -> None:
    first = client.post("/api/sessions", json=BODY).json()
    skipped = client.post(f"/api/sessions/{first['id']}/skip").json()
    assert len(skipped["current"]["tiles"]) == 8
    assert not set(map(tuple, _genomes(skipped))) & set(map(tuple, _genomes(first)))
    events = client.get(f"/api/sessions/{first['id']}/events/export").json()["events"]
    assert "skipped" in [e["kind"] for e in events]


def test_all_eight_gifs_of_an_advance_are_fetchable(client: TestClient) -> None:
    sid = client.post("/api/sessions", json=BODY).json()["id"]
    body = client.post(f"/api/sessions/{sid}/advance", json={"selected": [0]}).json()
    for t in body["current"]["tiles"]:
        r = client.get(t["gif_url"])
        assert r.status_code == 200 and r.content[:3] == b"GIF"


def test_restart_continues_from_the_shown_generation(tmp_path: Path) -> None:
    data = tmp_path / "data"
    with running_client(data) as client:
        sid = client.post("/api/sessions", json=BODY).json()["id"]
        client.post(f"/api/sessions/{sid}/advance", json={"selected": [1]})
        shown = client.post(f"/api/sessions/{sid}/advance", json={"selected": [0, 7]}).json()
    with running_client(data) as client:
        again = client.get(f"/api/sessions/{sid}").json()
        assert again["generation"] == shown["generation"] == 2
        assert without_suggestions(again["current"]) == without_suggestions(shown["current"])
        nxt = client.post(f"/api/sessions/{sid}/advance", json={"selected": [3]}).json()
    with running_client(tmp_path / "other") as client:
        sid2 = client.post("/api/sessions", json=BODY).json()["id"]
        client.post(f"/api/sessions/{sid2}/advance", json={"selected": [1]})
        client.post(f"/api/sessions/{sid2}/advance", json={"selected": [0, 7]})
        straight = client.post(f"/api/sessions/{sid2}/advance", json={"selected": [3]}).json()
    assert _genomes(nxt) == _genomes(straight)
