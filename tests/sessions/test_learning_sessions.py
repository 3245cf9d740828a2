"""Sessions that learn from the person: suggestions on every shown swarm, the learned metric,
new-to-you, re-clustering, and the errors that name the field."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from tests.api.support import GOOD_GENOME, running_client, session_ready
from tests.support import wait_for

HIL_NS = {"mode": "hil-ns", "seed": 2, "steps": 80, "population": 10, "generations": 8}


def _save(client: TestClient, sid: int, generation: int, tile: int, label: str) -> None:
    r = client.post(
        "/api/taxonomies/1/discoveries",
        json={"session_id": sid, "generation": generation, "tile": tile, "label": label},
    )
    assert r.status_code == 201, r.text


def _suggested(client: TestClient, sid: int) -> list[list[dict[str, Any]]]:
    body = client.get(f"/api/sessions/{sid}").json()
    return [t["suggestions"] for t in body["current"]["tiles"]] if body["current"] else []


def test_tiles_carry_gallery_suggestions_then_the_persons_own(client: TestClient) -> None:
    sid = client.post("/api/sessions", json={"mode": "hil-rand", "seed": 4, "steps": 80}).json()[
        "id"
    ]
    first = wait_for(lambda: (s := _suggested(client, sid)) and all(s) and s)
    assert all(1 <= len(row) <= 3 for row in first)
    assert all(x["source"] == "gallery" for row in first for x in row)  # a prior, marked so
    assert all(0 <= x["confidence"] <= 1 for row in first for x in row)
    _save(client, sid, 0, 0, "Wobble")
    _save(client, sid, 0, 1, "Wobble")

    def own() -> Any:
        rows = _suggested(client, sid)
        # both saves refresh the taxonomy in the background: wait for the second one too
        top = [row[0]["label"] if row else None for row in rows[:2]]
        return rows if top == ["Wobble", "Wobble"] else None

    rows = wait_for(own)
    assert rows[0][0]["source"] == rows[1][0]["source"] == "taxonomy"
    assert rows[0][0]["confidence"] > 0.5  # its own vector is in the taxonomy
    off = client.post(
        "/api/sessions", json={"mode": "hil-rand", "seed": 4, "steps": 80, "suggestions": "off"}
    ).json()
    assert all(t["suggestions"] == [] for t in off["current"]["tiles"])


def test_the_playground_and_the_suggestion_route_suggest_too(client: TestClient) -> None:
    body = {"genome": GOOD_GENOME, "seed": 1, "steps": 1200}
    sim = wait_for(
        lambda: (r := client.post("/api/simulations", json=body).json())["suggestions"] and r
    )
    assert sim["suggestions"][0]["source"] == "gallery"
    r = client.post("/api/taxonomies/1/suggestions", json={**body, "representation": "handcrafted"})
    assert r.status_code == 200 and len(r.json()) == 3
    labels = [s["label"] for s in r.json()]
    assert len(set(labels)) == 3
    r = client.post("/api/taxonomies/1/suggestions", json={**body, "representation": ""})
    assert r.status_code == 422 and "representation" in r.json()["detail"]
    r = client.post("/api/taxonomies/99/suggestions", json=body)
    assert r.status_code == 404


def test_bad_learning_options_name_the_field(client: TestClient) -> None:
    r = client.post("/api/sessions", json={**HIL_NS, "show": "everything"})
    assert r.status_code == 422 and "show" in r.json()["detail"]
    r = client.post("/api/sessions", json={"mode": "hil-rand", "learn_from_labels": True})
    assert r.status_code == 422 and "learn_from_labels" in r.json()["detail"]
    r = client.post("/api/sessions", json={"mode": "swarm-chemistry", "show": "new-to-you"})
    assert r.status_code == 422 and "show" in r.json()["detail"]
    r = client.post("/api/sessions", json={**HIL_NS, "suggestions": "sometimes"})
    assert r.status_code == 422 and "suggestions" in r.json()["detail"]


def _finished(client: TestClient, sid: int, n: int) -> dict[str, Any]:
    def check() -> Any:
        body = client.get(f"/api/sessions/{sid}").json()
        return body if body["progress"]["generations_done"] >= n else None

    return wait_for(check, timeout=120)


def test_learning_from_labels_switches_to_a_learned_metric_and_replays_after_restart(
    tmp_path: Path,
) -> None:
    data = tmp_path / "data"
    with running_client(data) as client:
        sid = client.post("/api/sessions", json={**HIL_NS, "learn_from_labels": True}).json()["id"]
        body = wait_for(session_ready(client, sid))
        assert (
            body["params"]["learn_from_labels"] is True and body["params"]["show"] == "most-novel"
        )
        assert body["learning"]["metric"] == "paper"  # no labels yet: the paper's novelty
        _save(client, sid, 0, 0, "Spin")
        _save(client, sid, 0, 1, "Spin")
        _save(client, sid, 0, 2, "Random")
        client.post(f"/api/sessions/{sid}/next")
        wait_for(session_ready(client, sid))
        _save(client, sid, 1, 0, "Random")
        for _ in range(3):  # the next generations are scored in the learned metric
            client.post(f"/api/sessions/{sid}/next")
        body = _finished(client, sid, 6)
        learning = wait_for(
            lambda: (
                (b := client.get(f"/api/sessions/{sid}").json())["learning"]["metric"] == "nca"
                and b["learning"]
            )
        )
        assert learning["labels"] == 2 and learning["discoveries"] == 4
        assert 0 < learning["weight"] < 1
        learned = client.get(f"/api/sessions/{sid}/archive?space=learned")
        assert learned.status_code == 200
        plain = client.get(f"/api/sessions/{sid}/archive").json()
        assert learned.json()["entries"][0]["vector"] != plain["entries"][0]["vector"]
        before = client.get(f"/api/sessions/{sid}/archive").json()["entries"]
    with running_client(data) as client:  # replay: the recorded metrics rescore exactly
        body = client.get(f"/api/sessions/{sid}").json()
        assert body["status"] != "failed" and body["learning"]["metric"] == "nca"
        client.post(f"/api/sessions/{sid}/next")  # starts it: the replay checks every novelty
        after = client.get(f"/api/sessions/{sid}").json()
        assert after["status"] != "failed", after["error"]
        again = client.get(f"/api/sessions/{sid}/archive").json()["entries"]
        assert again[: len(before)] == before


def _shown_sequence(client: TestClient, show: str, generations: int) -> list[Any]:
    sid = client.post("/api/sessions", json={**HIL_NS, "show": show}).json()["id"]
    seq = []
    for g in range(generations):
        body = wait_for(lambda: (b := client.get(f"/api/sessions/{sid}").json())["current"] and b)
        assert body["status"] != "failed", body["error"]
        assert body["generation"] == g and body["params"]["show"] == show
        tiles = body["current"]["tiles"]
        assert len(tiles) == 3 and len({(tuple(t["genome"]), t["seed"]) for t in tiles}) == 3
        seq.append([(tuple(t["genome"]), t["seed"]) for t in tiles])
        client.post(f"/api/sessions/{sid}/next")
    return seq


def test_new_to_you_shows_other_swarms_than_most_novel_from_the_same_search(
    client: TestClient,
) -> None:
    novel = _shown_sequence(client, "most-novel", 5)
    new = _shown_sequence(client, "new-to-you", 5)
    assert novel[0][0] == new[0][0]  # nothing seen yet: the same search, the same first pick
    assert novel != new  # then what was already shown pushes the picks elsewhere
    assert new == _shown_sequence(client, "new-to-you", 5)  # deterministic for the seed


def test_automated_reclusters_in_the_learned_metric_on_request(client: TestClient) -> None:
    params = {
        "mode": "automated",
        "source": "random",
        "samples": 40,
        "k": 4,
        "steps": 60,
        "learn_from_labels": True,
    }
    sid = client.post("/api/sessions", json=params).json()["id"]
    first = wait_for(session_ready(client, sid), timeout=120)
    r = client.post(f"/api/sessions/{sid}/recluster")
    assert r.status_code == 409 and "2 labels with 2 discoveries" in r.json()["detail"]
    for tile, label in ((0, "A"), (1, "A"), (2, "B"), (3, "B")):
        _save(client, sid, first["generation"], tile, label)
    r = wait_for(
        lambda: (x := client.post(f"/api/sessions/{sid}/recluster")).status_code == 200 and x
    )
    body = r.json()
    assert body["generation"] != first["generation"] and body["learning"]["metric"] == "nca"
    assert len(body["current"]["tiles"]) == 4
    _save(client, sid, body["generation"], 0, "A")  # the new page's tiles can be saved
    kinds = [e["kind"] for e in client.get(f"/api/sessions/{sid}/events/export").json()["events"]]
    assert "reclustered" in kinds
    plain = client.post("/api/sessions", json={**params, "learn_from_labels": False}).json()
    wait_for(session_ready(client, plain["id"]), timeout=120)
    r = client.post(f"/api/sessions/{plain['id']}/recluster")
    assert r.status_code == 409 and "learn_from_labels" in r.json()["detail"]
