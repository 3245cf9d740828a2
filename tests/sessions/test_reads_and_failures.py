"""Reads write nothing; a failed session stays failed (says why) until the person retries it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from fastapi.testclient import TestClient

from tests.api.support import running_client, session_ready
from tests.support import wait_for

HIL_NS = {"mode": "hil-ns", "seed": 5, "steps": 60, "population": 6, "generations": 3}


def _events(client: TestClient, sid: int) -> list[dict[str, Any]]:
    return client.get(f"/api/sessions/{sid}/events/export").json()["events"]


def _rows(data: Path) -> list[tuple[Any, ...]]:
    import sqlite3

    with sqlite3.connect(data / "swarmatlas.db") as con:
        return con.execute(
            "SELECT id, status, error, state FROM discovery_session ORDER BY id"
        ).fetchall()


def test_any_number_of_reads_leaves_the_decision_log_and_the_store_as_they_were(
    client: TestClient,
) -> None:
    chem = client.post("/api/sessions", json={"mode": "swarm-chemistry", "seed": 1}).json()["id"]
    ns = client.post("/api/sessions", json=HIL_NS).json()["id"]
    wait_for(session_ready(client, ns))
    wait_for(lambda: client.get(f"/api/sessions/{ns}").json()["status"] == "ready")
    before = {sid: _events(client, sid) for sid in (chem, ns)}
    specs = client.app.state.swarmatlas.services.renders  # type: ignore[attr-defined]
    registered = set(specs._registered)
    for _ in range(5):
        for sid in (chem, ns):
            assert client.get(f"/api/sessions/{sid}").status_code == 200
        assert client.get("/api/sessions").status_code == 200
        assert client.get(f"/api/sessions/{ns}/archive").status_code == 200
        assert client.get(f"/api/sessions/{chem}/tree").status_code == 200
        assert client.get("/api/taxonomies/1").status_code == 200
        assert client.get("/api/gallery").status_code == 200
        with client.websocket_connect(f"/api/sessions/{ns}/events") as ws:
            assert ws.receive_json()["type"] == "hello"
    assert {sid: _events(client, sid) for sid in (chem, ns)} == before
    assert [e["kind"] for e in before[ns]] == []  # nothing is logged by reading
    assert set(specs._registered) == registered  # and no render was registered by a read
    r = client.post(f"/api/sessions/{ns}/events", json={"kind": "shown", "generation": 0})
    assert r.status_code == 201
    assert [e["kind"] for e in _events(client, ns)] == ["shown"]


def _break_the_pool(client: TestClient) -> None:
    """Every evaluation fails from now on, as when workers keep dying."""
    compute = client.app.state.swarmatlas.services.compute  # type: ignore[attr-defined]

    async def broken(*args: Any, **kwargs: Any) -> np.ndarray:
        raise RuntimeError("workers died 4 times while running one job; giving up")

    compute.evaluate = broken


def test_a_failed_session_stays_failed_across_reads_and_restarts_until_retried(
    tmp_path: Path,
) -> None:
    data = tmp_path / "data"
    with running_client(data) as client:
        _break_the_pool(client)
        sid = client.post("/api/sessions", json=HIL_NS).json()["id"]
        body = wait_for(
            lambda: (b := client.get(f"/api/sessions/{sid}").json())["status"] == "failed" and b
        )
        assert "RuntimeError: workers died" in body["error"]
        assert body["progress"]["phase"] == "failed"
        r = client.post(f"/api/sessions/{sid}/next")
        assert r.status_code == 409 and "retry it" in r.json()["detail"]
    failed_row = _rows(data)
    for _ in range(2):  # a restart resumes nothing failed, and listing starts nothing
        with running_client(data) as client:
            listed = client.get("/api/sessions").json()
            assert [(s["id"], s["status"]) for s in listed] == [(sid, "failed")]
            assert client.get(f"/api/sessions/{sid}").json()["error"] == failed_row[0][2]
            assert client.app.state.swarmatlas.sessions.running_count() == 0  # type: ignore[attr-defined]
        assert _rows(data) == failed_row  # nothing touched the stored session
    with running_client(data) as client:
        r = client.post(f"/api/sessions/{sid}/retry")
        assert r.status_code == 200 and r.json()["status"] == "running"
        assert r.json()["error"] is None
        done = wait_for(
            lambda: (b := client.get(f"/api/sessions/{sid}").json())["status"] == "ready" and b
        )
        assert done["progress"]["generations_done"] == 3 and done["current"] is not None
        r = client.post(f"/api/sessions/{sid}/retry")
        assert r.status_code == 409 and "not failed" in r.json()["detail"]


def test_retrying_resumes_from_the_last_finished_generation(tmp_path: Path) -> None:
    data = tmp_path / "data"
    with running_client(data) as client:
        sid = client.post("/api/sessions", json={**HIL_NS, "generations": 5}).json()["id"]
        wait_for(
            lambda: client.get(f"/api/sessions/{sid}").json()["progress"]["generations_done"] >= 2
        )
        _break_the_pool(client)
        client.post(f"/api/sessions/{sid}/next")
        failed = wait_for(
            lambda: (b := client.get(f"/api/sessions/{sid}").json())["status"] == "failed" and b
        )
        kept = failed["progress"]["generations_done"]
        assert kept >= 2
    with running_client(data) as client:
        resumed = client.post(f"/api/sessions/{sid}/retry").json()
        assert resumed["progress"]["generations_done"] == kept  # nothing finished is lost
        wait_for(
            lambda: (
                client.get(f"/api/sessions/{sid}").json()["progress"]["generations_done"]
                >= kept + 1
            )
        )
    with running_client(tmp_path / "fresh") as fresh:  # same seed, no failure: same tiles
        other = fresh.post("/api/sessions", json={**HIL_NS, "generations": 5}).json()["id"]
        fresh.post(f"/api/sessions/{other}/next")
        a = wait_for(session_ready(fresh, other))["current"]["tiles"]
    with running_client(data) as client:
        b = wait_for(session_ready(client, sid))["current"]["tiles"]
    assert [(t["genome"], t["seed"]) for t in a] == [(t["genome"], t["seed"]) for t in b]
