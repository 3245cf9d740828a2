"""A real server process: SIGKILL mid-session and restart; a worker killed mid-generation.

Workers are held with SIGSTOP where a test needs work to be in flight: a stopped worker keeps
its task unfinished however fast this machine is, so no test depends on how long a
generation takes.
"""

from __future__ import annotations

import io
import os
import signal
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from swarmatlas.search.chemistry import ChemistryTree
from swarmatlas.search.novelty import NoveltySearch
from swarmatlas.sessions.hil_ns import novelty_config
from swarmatlas.workers.tasks import evaluate
from tests.api.support import without_suggestions
from tests.e2e_server.support import Server, wait_gone
from tests.support import computing, wait_for

pytestmark = pytest.mark.slow

# 70 genomes: more than one chunk (32) a generation, so a held worker leaves some queued
HIL_NS = {"mode": "hil-ns", "seed": 11, "steps": 3000, "population": 70, "generations": 6}
CHEM = {"mode": "swarm-chemistry", "seed": 12, "steps": 200}
PLAY = {"genome": [0.5, -0.5, 1.0, 0.2, -0.3, 0.4, 0.9, -1.0, 0.5], "seed": 3, "steps": 100}


@pytest.fixture
def servers() -> Iterator[list[Server]]:
    started: list[Server] = []
    yield started
    for s in started:
        s.stop()


def _ready(server: Server, sid: int) -> dict | None:
    body = server.get(f"/api/sessions/{sid}")
    return body if body["current"] is not None else None


def _wait_ready(server: Server, sid: int) -> dict:
    return wait_for(lambda: _ready(server, sid), timeout=120, what=f"session {sid} shows tiles")


def assert_real_gif(data: bytes) -> None:
    """A GIF that decodes, with more than one frame (an animation of the run)."""
    image = Image.open(io.BytesIO(data))
    assert image.format == "GIF"
    assert getattr(image, "n_frames", 1) > 1
    image.seek(image.n_frames - 1)
    image.load()  # every frame decodes


def _gifs(server: Server, state: dict) -> None:
    for tile in state["current"]["tiles"]:
        assert_real_gif(server.fetch(tile["gif_url"]))  # GET waits for an unfinished render


def _reference_archive(params: dict[str, Any], seed: int) -> list[list[float]]:
    """The vectors of every generation of the search, computed here."""
    search = NoveltySearch(novelty_config(params), seed)
    while not search.done:
        g, s = search.ask()
        search.tell(evaluate(g, s, params["representation"], params["n_agents"], params["steps"]))
    return search.archive.vectors.tolist()


def _vectors(server: Server, sid: int) -> list[list[float]]:
    return [e["vector"] for e in server.get(f"/api/sessions/{sid}/archive")["entries"]]


def _label_some(first: Server) -> tuple[int, int]:
    """A HIL-NS session at generation 1, its search as far ahead as it goes (generation 3), a
    Chemistry one two steps in, three discoveries; every shown GIF rendered."""
    ns = first.post("/api/sessions", HIL_NS)["id"]
    _wait_ready(first, ns)
    first.post(
        "/api/taxonomies/1/discoveries",
        {"session_id": ns, "generation": 0, "tile": 0, "label": "Milling"},
    )
    first.post(f"/api/sessions/{ns}/next")
    _gifs(first, _wait_ready(first, ns))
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
    _gifs(first, first.get(f"/api/sessions/{chem}"))
    wait_for(
        lambda: first.get(f"/api/sessions/{ns}")["progress"]["phase"] == "waiting",
        timeout=120,
        what="the search waits for the person (generations 0-3 done)",
    )
    return ns, chem


def test_sigkill_then_restart_loses_nothing(tmp_path: Path, servers: list[Server]) -> None:
    data = tmp_path / "data"
    first = Server(data, workers=1).start()
    servers.append(first)
    ns, chem = _label_some(first)
    # the only worker held, then Next: the search computes generation 4, which cannot finish
    # before the server dies (its chunks wait behind the held worker)
    worker = wait_for(first.worker_pids, what="the server's worker")[0]
    os.kill(worker, signal.SIGSTOP)
    first.post(f"/api/sessions/{ns}/next")
    wait_for(
        lambda: first.get("/api/health")["background_queued"] > 0,
        what="generation 4 is queued behind the held worker",
    )
    ns_before = first.get(f"/api/sessions/{ns}")
    assert ns_before["generation"] == 2 and ns_before["progress"]["phase"] == "simulating"
    done_before = ns_before["progress"]["generations_done"]
    assert done_before == 4
    vectors_before = _vectors(first, ns)
    assert len(vectors_before) == done_before * HIL_NS["population"]
    chem_before = first.get(f"/api/sessions/{chem}")
    saved_before = first.get("/api/taxonomies/1/export?format=json")["discoveries"]
    workers = first.kill()
    os.kill(worker, signal.SIGCONT)  # it notices that the server is gone and exits by itself
    assert workers == [worker]
    assert wait_gone(workers) == []

    second = Server(data, workers=1).start()
    servers.append(second)
    assert second.get("/api/taxonomies/1/export?format=json")["discoveries"] == saved_before
    assert len(saved_before) == 3
    ns_after = second.get(f"/api/sessions/{ns}")
    assert ns_after["generation"] == 2 and ns_after["discovery_count"] == 2
    assert without_suggestions(ns_after["current"]) == without_suggestions(ns_before["current"])
    assert ns_after["progress"]["generations_done"] >= done_before
    assert _vectors(second, ns)[: len(vectors_before)] == vectors_before  # finished ones kept
    _gifs(second, ns_after)  # rendered now: the first server's worker was held
    for g in range(3, HIL_NS["generations"]):
        second.post(f"/api/sessions/{ns}/next")
        assert _wait_ready(second, ns)["generation"] == g
    assert second.get(f"/api/sessions/{ns}")["status"] == "ready"
    # generation 4, lost with the server, was computed again: the numbers of a run without it
    assert _vectors(second, ns) == _reference_archive(ns_before["params"], HIL_NS["seed"])

    chem_after = second.get(f"/api/sessions/{chem}")
    assert chem_after["generation"] == chem_before["generation"] == 2
    assert without_suggestions(chem_after["current"]) == without_suggestions(chem_before["current"])
    _gifs(second, chem_after)
    nxt = second.post(f"/api/sessions/{chem}/advance", {"selected": [2]})
    tree = ChemistryTree(CHEM["seed"])
    tree.advance(0, [0, 1])
    tree.advance(1, [4])
    expected = tree.advance(2, [2])
    np.testing.assert_array_equal([t["genome"] for t in nxt["current"]["tiles"]], expected.genomes)
    _gifs(second, nxt)
    back = second.post(f"/api/sessions/{chem}/back")
    assert without_suggestions(back["current"]) == without_suggestions(chem_before["current"])


def test_worker_killed_mid_generation_does_not_lose_it(
    tmp_path: Path, servers: list[Server]
) -> None:
    server = Server(tmp_path / "data", workers=2).start()
    servers.append(server)
    pids = wait_for(lambda: len(p := server.worker_pids()) == 2 and p, what="two workers")
    # first everything else the server computes: the gallery prior (a playground run's
    # suggestions wait for it) and a render; then the workers have nothing to do
    play = server.post("/api/simulations", PLAY)
    assert_real_gif(server.fetch(play["gif_url"]))
    wait_for(lambda: not any(computing(p) for p in pids), what="idle workers")
    body = {"mode": "hil-ns", "seed": 5, "steps": 4000, "population": 40, "generations": 2}
    sid = server.post("/api/sessions", body)["id"]
    # the session's first generation is the only work: a worker computing is computing it;
    # stopped, it keeps its chunk unfinished until it is killed
    victim = wait_for(
        lambda: next((p for p in pids if computing(p)), None),
        what="a worker computes the session's first generation",
    )
    os.kill(victim, signal.SIGSTOP)
    progress = server.get(f"/api/sessions/{sid}")["progress"]
    assert progress["generations_done"] == 0 and progress["phase"] == "simulating"
    os.kill(victim, signal.SIGKILL)
    _wait_ready(server, sid)
    server.post(f"/api/sessions/{sid}/next")
    # the second generation is computed after the first one is shown: wait for it to be done
    # (the session shows tiles the whole time, so "shows tiles" alone can be read before it)
    final = wait_for(
        lambda: (
            (b := server.get(f"/api/sessions/{sid}"))["progress"]["generations_done"] == 2 and b
        ),
        timeout=120,
        what=f"session {sid} finishes its second generation",
    )
    assert final["status"] != "failed"
    assert server.get("/api/health")["worker_restarts"] >= 1
    assert victim not in server.worker_pids()
    # the numbers are those of a run without the failure (vectors depend on genome and seed)
    params = {**body, "representation": "handcrafted-aware", "n_agents": 24, "top": 3}
    search = NoveltySearch(novelty_config(params), 5)
    report = None
    while not search.done:
        g, s = search.ask()
        report = search.tell(evaluate(g, s, "handcrafted-aware", 24, 4000))
    assert report is not None
    assert [t["score"] for t in final["current"]["tiles"]] == report.novelty[report.top].tolist()
    _gifs(server, final)
