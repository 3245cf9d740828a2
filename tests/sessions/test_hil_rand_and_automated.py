"""HIL-Rand pages and the automated (archive -> clusters -> representatives) session."""

from __future__ import annotations

from fastapi.testclient import TestClient

from swarmatlas.search.random_archive import hil_rand_sequence
from tests.api.support import session_ready
from tests.support import wait_for


def test_hil_rand_serves_150_genomes_in_pages_of_8(client: TestClient) -> None:
    body = client.post("/api/sessions", json={"mode": "hil-rand", "seed": 2, "steps": 60}).json()
    sid = body["id"]
    genomes, seeds = hil_rand_sequence(2, 150)
    seen = []
    while True:
        seen += [(t["genome"], t["seed"]) for t in body["current"]["tiles"]]
        r = client.post(f"/api/sessions/{sid}/next")
        if r.status_code == 409:
            break
        body = r.json()
    assert body["progress"]["generations_total"] == 19
    assert len(seen) == 150
    assert seen == [(g.tolist(), int(s)) for g, s in zip(genomes, seeds, strict=True)]
    assert client.post(f"/api/sessions/{sid}/back").json()["generation"] == 17


def test_automated_random_archive_gives_k_representatives(client: TestClient) -> None:
    sid = client.post(
        "/api/sessions",
        json={
            "mode": "automated",
            "source": "random",
            "samples": 150,
            "k": 6,
            "steps": 80,
            "clustering": "hierarchical",
            "representation": "handcrafted",
        },
    ).json()["id"]
    body = wait_for(session_ready(client, sid))
    tiles = body["current"]["tiles"]
    assert len(tiles) == 6
    assert sum(t["score"] for t in tiles) == 150  # cluster sizes
    assert body["progress"]["simulations_done"] == 150
    for i, label in enumerate(["Random", "Random", "Milling", "Spiral"]):
        client.post(
            "/api/taxonomies/1/discoveries",
            json={"session_id": sid, "generation": 0, "tile": i, "label": label},
        )
    body = client.get(f"/api/sessions/{sid}").json()
    # "Random" is saved like any label but is not a discovered behaviour
    assert body["discovery_count"] == 2
    assert body["labels"] == ["Milling", "Random", "Spiral"]


def test_automated_novelty_archive(client: TestClient) -> None:
    sid = client.post(
        "/api/sessions",
        json={
            "mode": "automated",
            "source": "novelty",
            "samples": 40,
            "population": 20,
            "k": 4,
            "steps": 60,
            "clustering": "kmedoids",
        },
    ).json()["id"]
    body = wait_for(session_ready(client, sid))
    assert len(body["current"]["tiles"]) == 4
    assert body["progress"]["generations_done"] == 2
