"""HIL-NS sessions: generations ahead of the person, top-3 shown, saving, restart replay."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from fastapi.testclient import TestClient

from swarmatlas.search.novelty import NoveltySearch
from swarmatlas.sessions.hil_ns import novelty_config
from tests.api.support import running_client, session_ready, without_suggestions
from tests.support import wait_for

SMALL = {"mode": "hil-ns", "seed": 3, "steps": 120, "population": 12, "generations": 6}


def _done(client: TestClient, sid: int, n: int) -> bool:
    return client.get(f"/api/sessions/{sid}").json()["progress"]["generations_done"] >= n


def test_first_generation_shows_the_three_most_novel(client: TestClient) -> None:
    sid = client.post("/api/sessions", json=SMALL).json()["id"]
    body = wait_for(session_ready(client, sid))
    tiles = body["current"]["tiles"]
    assert len(tiles) == 3
    scores = [t["score"] for t in tiles]
    assert scores == sorted(scores, reverse=True)
    params = {
        **SMALL,
        "representation": "handcrafted-aware",
        "n_agents": 24,
        "top": 3,
        "novelty_k": None,
    }
    search = NoveltySearch(novelty_config(params), 3)
    genomes, _ = search.ask()
    assert all(any(np.allclose(t["genome"], g) for g in genomes) for t in tiles)
    for t in tiles:
        assert client.get(t["gif_url"]).status_code == 200


def test_search_runs_ahead_but_not_past_lookahead(client: TestClient) -> None:
    sid = client.post("/api/sessions", json=SMALL).json()["id"]
    wait_for(lambda: _done(client, sid, 3))  # shown 0 + lookahead 2
    body = client.get(f"/api/sessions/{sid}").json()
    assert body["progress"]["generations_done"] == 3
    assert body["progress"]["phase"] == "waiting"
    r = client.post(f"/api/sessions/{sid}/next")
    assert r.status_code == 200
    assert r.json()["generation"] == 1 and not r.json()["pending"]
    wait_for(lambda: _done(client, sid, 4))


def test_next_past_the_last_generation_is_409(client: TestClient) -> None:
    sid = client.post("/api/sessions", json={**SMALL, "generations": 1}).json()["id"]
    wait_for(session_ready(client, sid))
    r = client.post(f"/api/sessions/{sid}/next")
    assert r.status_code == 409 and "last" in r.json()["detail"]
    for action in ("advance", "skip"):
        r = client.post(f"/api/sessions/{sid}/{action}", json={"selected": [0]})
        assert r.status_code == 409 and "hil-ns" in r.json()["detail"]


def test_saving_a_tile_counts_distinct_labels_and_logs_decisions(client: TestClient) -> None:
    sid = client.post("/api/sessions", json=SMALL).json()["id"]
    wait_for(session_ready(client, sid))
    shown = client.post(f"/api/sessions/{sid}/events", json={"kind": "shown", "generation": 0})
    assert shown.status_code == 201 and shown.json()["tile"] is None  # the whole generation
    for tile, label in ((0, "Milling"), (1, "Milling"), (2, "Dispersal")):
        r = client.post(
            "/api/taxonomies/1/discoveries",
            json={"session_id": sid, "generation": 0, "tile": tile, "label": label},
        )
        assert r.status_code == 201
        assert r.json()["mode"] == "hil-ns" and r.json()["steps"] == 120
    body = client.get(f"/api/sessions/{sid}").json()
    assert body["discovery_count"] == 2
    assert body["labels"] == ["Dispersal", "Milling"]
    d = client.get("/api/taxonomies/1").json()["discoveries"][0]
    client.patch(f"/api/discoveries/{d['id']}", json={"label": "Spiral"})
    client.delete(f"/api/discoveries/{d['id']}")
    events = client.get(f"/api/sessions/{sid}/events/export").json()["events"]
    kinds = [e["kind"] for e in events]
    assert kinds[:1] == ["shown"] and kinds.count("shown") == 1  # reads logged nothing
    assert kinds.count("saved") == 3 and "relabelled" in kinds and "unsaved" in kinds
    saved = [e for e in events if e["kind"] == "saved"]
    assert all(e["since_shown_s"] is not None and e["since_shown_s"] >= 0 for e in saved)
    r = client.post(
        "/api/taxonomies/1/discoveries",
        json={"session_id": sid, "generation": 0, "tile": 3, "label": "x"},
    )
    assert r.status_code == 409 and "tile 3" in r.json()["detail"]  # named in the body
    r = client.post(
        "/api/taxonomies/1/discoveries",
        json={"session_id": sid, "generation": 40, "tile": 0, "label": "x"},
    )
    assert r.status_code == 409 and "generation 40" in r.json()["detail"]


def test_restart_continues_the_same_search(tmp_path: Path) -> None:
    data = tmp_path / "data"
    with running_client(data) as client:
        sid = client.post("/api/sessions", json=SMALL).json()["id"]
        wait_for(lambda: _done(client, sid, 3))
        client.post(f"/api/sessions/{sid}/next")
        before = client.get(f"/api/sessions/{sid}").json()
    with running_client(data) as client:
        after = client.get(f"/api/sessions/{sid}").json()
        assert after["generation"] == 1
        assert without_suggestions(after["current"]["tiles"]) == without_suggestions(
            before["current"]["tiles"]
        )
        for _ in range(4):
            wait_for(lambda: client.get(f"/api/sessions/{sid}").json()["current"])
            client.post(f"/api/sessions/{sid}/next")
        wait_for(lambda: _done(client, sid, 6))
        resumed = client.get(f"/api/sessions/{sid}").json()["current"]["tiles"]
    # the uninterrupted search, for comparison
    with running_client(tmp_path / "other") as client:
        sid2 = client.post("/api/sessions", json=SMALL).json()["id"]
        for _ in range(5):
            wait_for(lambda: client.get(f"/api/sessions/{sid2}").json()["current"])
            client.post(f"/api/sessions/{sid2}/next")
        straight = wait_for(session_ready(client, sid2))["current"]["tiles"]
    assert [t["genome"] for t in resumed] == [t["genome"] for t in straight]
    assert [t["score"] for t in resumed] == [t["score"] for t in straight]
