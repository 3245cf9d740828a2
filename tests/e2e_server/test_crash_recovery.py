"""A real server process: SIGKILL mid-session and restart; a worker killed mid-generation."""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.search.chemistry import ChemistryTree
from tests.api.support import without_suggestions
from tests.e2e_server.support import Server, wait_gone, wait_until

pytestmark = pytest.mark.slow

# big enough that a generation takes a noticeable time: the kill lands while one is running
HIL_NS = {"mode": "hil-ns", "seed": 11, "steps": 3000, "population": 30, "generations": 6}
CHEM = {"mode": "swarm-chemistry", "seed": 12, "steps": 200}


@pytest.fixture
def servers() -> Iterator[list[Server]]:
    started: list[Server] = []
    yield started
    for s in started:
        s.stop()


def _ready(server: Server, sid: int) -> dict | None:
    body = server.get(f"/api/sessions/{sid}")
    return body if body["current"] is not None else None


def test_sigkill_then_restart_loses_nothing(tmp_path: Path, servers: list[Server]) -> None:
    data = tmp_path / "data"
    first = Server(data, workers=1).start()
    servers.append(first)
    ns = first.post("/api/sessions", HIL_NS)["id"]
    wait_until(lambda: _ready(first, ns))
    first.post(
        "/api/taxonomies/1/discoveries",
        {"session_id": ns, "generation": 0, "tile": 0, "label": "Milling"},
    )
    first.post(f"/api/sessions/{ns}/next")
    wait_until(lambda: _ready(first, ns))
    first.post(
        "/api/taxonomies/1/discoveries",
        {"session_id": ns, "generation": 1, "tile": 2, "label": "Spiral"},
    )
    chem = first.post("/api/sessions", CHEM)["id"]
    first.post(f"/api/sessions/{chem}/advance", {"selected": [0, 1]})
    first.post(
        "/api/taxonomies/1/discoveries",
        {"session_id": chem, "generation": 1, "tile": 4, "label": "Dispersal"},
    )
    first.post(f"/api/sessions/{chem}/advance", {"selected": [4]})
    ns_before = first.get(f"/api/sessions/{ns}")
    chem_before = first.get(f"/api/sessions/{chem}")
    saved_before = first.get("/api/taxonomies/1/export?format=json")["discoveries"]
    done_before = first.get(f"/api/sessions/{ns}")["progress"]["generations_done"]
    workers = first.kill()  # the HIL-NS search is still running ahead when it dies
    assert workers  # its pool workers notice and exit by themselves: no orphans
    assert wait_gone(workers) == []

    second = Server(data, workers=1).start()
    servers.append(second)
    assert second.get("/api/taxonomies/1/export?format=json")["discoveries"] == saved_before
    assert len(saved_before) == 3
    ns_after = second.get(f"/api/sessions/{ns}")
    assert ns_after["generation"] == 1
    assert without_suggestions(ns_after["current"]) == without_suggestions(ns_before["current"])
    assert ns_after["progress"]["generations_done"] >= max(2, done_before)
    assert ns_after["discovery_count"] == 2
    for g in range(2, HIL_NS["generations"]):
        second.post(f"/api/sessions/{ns}/next")
        body = wait_until(lambda: _ready(second, ns))
        assert body["generation"] == g
    assert second.get(f"/api/sessions/{ns}")["status"] == "ready"

    chem_after = second.get(f"/api/sessions/{chem}")
    assert chem_after["generation"] == chem_before["generation"] == 2
    assert without_suggestions(chem_after["current"]) == without_suggestions(chem_before["current"])
    nxt = second.post(f"/api/sessions/{chem}/advance", {"selected": [2]})
    tree = ChemistryTree(CHEM["seed"])
    tree.advance(0, [0, 1])
    tree.advance(1, [4])
    expected = tree.advance(2, [2])
    np.testing.assert_array_equal([t["genome"] for t in nxt["current"]["tiles"]], expected.genomes)
    back = second.post(f"/api/sessions/{chem}/back")
    assert without_suggestions(back["current"]) == without_suggestions(chem_before["current"])
    for t in nxt["current"]["tiles"]:
        assert second.get(f"/api/sessions/{chem}")  # server still answers
        assert second.url and t["gif_url"].endswith(".gif")


def test_worker_killed_mid_generation_does_not_lose_it(
    tmp_path: Path, servers: list[Server]
) -> None:
    server = Server(tmp_path / "data", workers=2).start()
    servers.append(server)
    wait_until(lambda: len(server.worker_pids()) == 2)
    body = {"mode": "hil-ns", "seed": 5, "steps": 4000, "population": 40, "generations": 2}
    sid = server.post("/api/sessions", body)["id"]
    wait_until(lambda: server.get(f"/api/sessions/{sid}")["progress"]["phase"] == "simulating")
    victim = server.worker_pids()[0]
    os.kill(victim, signal.SIGKILL)
    wait_until(lambda: _ready(server, sid))
    server.post(f"/api/sessions/{sid}/next")
    final = wait_until(lambda: _ready(server, sid))
    assert final["status"] != "failed"
    assert final["progress"]["generations_done"] == 2
    assert server.get("/api/health")["worker_restarts"] >= 1
    assert victim not in server.worker_pids()
    # the numbers are those of a run without the failure (vectors depend on genome and seed)
    from swarmatlas.search.novelty import NoveltySearch
    from swarmatlas.sessions.hil_ns import novelty_config
    from swarmatlas.workers.tasks import evaluate

    params = {**body, "representation": "handcrafted-aware", "n_agents": 24, "top": 3}
    search = NoveltySearch(novelty_config(params), 5)
    report = None
    while not search.done:
        g, s = search.ask()
        report = search.tell(evaluate(g, s, "handcrafted-aware", 24, 4000))
    assert report is not None
    assert [t["score"] for t in final["current"]["tiles"]] == report.novelty[report.top].tolist()
