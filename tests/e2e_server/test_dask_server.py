"""``swarmatlas serve`` with a Dask scheduler: real server, scheduler and worker processes.

HIL-NS searches running ahead are computed on the cluster (the numbers are the local ones),
renders and playground simulations stay in the server's own workers; the scheduler going away
fails the session with a clear error while the person can still simulate, and Retry continues
the session from its last finished generation once the scheduler is back.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest

from swarmatlas.search.novelty import NoveltySearch
from swarmatlas.sessions.hil_ns import novelty_config
from swarmatlas.workers import SerialPool
from tests.dask_support import DaskProcesses
from tests.e2e_server.support import Server
from tests.support import hold, release, wait_for

pytestmark = pytest.mark.slow

# the cluster's workers are held (SIGSTOP) while the scheduler dies: a generation is running
# then however long one takes on this machine
HIL_NS = {"mode": "hil-ns", "seed": 21, "steps": 2000, "population": 20, "generations": 6}
PLAY = {"genome": [0.5, -0.5, 1.0, 0.2, -0.3, 0.4, 0.9, -1.0, 0.5], "seed": 3, "steps": 100}


def _cluster_ran(cluster: DaskProcesses) -> set[str]:
    """Task prefixes the scheduler has seen (``swarmatlas_evaluate``, ...)."""
    import distributed

    with distributed.Client(cluster.address, timeout=30, set_as_default=False) as client:
        prefixes = client.run_on_scheduler(
            lambda dask_scheduler: list(dask_scheduler.task_prefixes)
        )
    return {p for p in prefixes if p.startswith("swarmatlas")}


def _unfinished_evaluations(cluster: DaskProcesses) -> int:
    """Evaluation tasks the scheduler holds that have not finished (queued or on a worker)."""
    import distributed

    def count(dask_scheduler: Any) -> int:
        return sum(
            1
            for key, ts in dask_scheduler.tasks.items()
            if str(key).startswith("swarmatlas_evaluate") and ts.state != "memory"
        )

    with distributed.Client(cluster.address, timeout=30, set_as_default=False) as client:
        return int(client.run_on_scheduler(count))


def _reference(params: dict[str, Any], generations: int) -> np.ndarray:
    """The search's vectors for its first ``generations``, computed in this process."""
    search = NoveltySearch(novelty_config(params), HIL_NS["seed"])
    pool = SerialPool(steps=params["steps"])
    for _ in range(generations):
        genomes, seeds = search.ask()
        search.tell(pool.evaluate(genomes, seeds, params["representation"]))
    return search.archive.vectors


def _vectors(server: Server, sid: int) -> np.ndarray:
    entries = server.get(f"/api/sessions/{sid}/archive")["entries"]
    return np.array([e["vector"] for e in entries])


@pytest.fixture
def cluster(tmp_path: Path) -> Iterator[DaskProcesses]:
    with DaskProcesses(tmp_path / "dask", n_workers=1) as c:
        yield c


def test_searches_ahead_run_on_the_cluster_and_retry_continues_after_it_went_away(
    tmp_path: Path, cluster: DaskProcesses
) -> None:
    env = {"SWARMATLAS_DASK_SCHEDULER": cluster.address, "SWARMATLAS_HIL_NS_LOOKAHEAD": "1"}
    server = Server(tmp_path / "data", workers=1, env=env).start()
    try:
        sid = server.post("/api/sessions", HIL_NS)["id"]
        body = wait_for(lambda: (b := server.get(f"/api/sessions/{sid}"))["current"] and b)
        params = body["params"]
        assert server.post("/api/simulations", PLAY)["counts"]
        wait_for(
            lambda: server.get(f"/api/sessions/{sid}")["progress"]["generations_done"] >= 2,
            timeout=120,
            what="two generations are done",
        )
        assert _cluster_ran(cluster) == {"swarmatlas_evaluate"}  # renders stayed local
        assert np.array_equal(_vectors(server, sid), _reference(params, 2))

        held = cluster.worker_processes()
        hold(held)  # nothing the cluster runs can finish now
        try:
            server.post(f"/api/sessions/{sid}/next")  # the search runs ahead to generation 2
            wait_for(
                lambda: _unfinished_evaluations(cluster) > 0,
                what="generation 2 is on the cluster",
            )
            assert server.get(f"/api/sessions/{sid}")["progress"]["generations_done"] == 2
            cluster.kill_scheduler()
        finally:
            release(held)
        failed = wait_for(
            lambda: (b := server.get(f"/api/sessions/{sid}"))["status"] == "failed" and b,
            timeout=120,
            what="the session fails",
        )
        assert "Dask scheduler" in failed["error"]
        assert failed["progress"]["generations_done"] >= 2
        assert server.post("/api/simulations", PLAY)["counts"]  # the person can still simulate

        cluster.stop()
        back = DaskProcesses(cluster.log_dir, n_workers=1, port=cluster.port).start()
        try:

            def continued() -> bool:
                state = server.get(f"/api/sessions/{sid}")
                if state["status"] == "failed":  # the server may not have reconnected yet
                    httpx.post(f"{server.url}/api/sessions/{sid}/retry", timeout=60)
                    return False
                return bool(state["progress"]["generations_done"] >= 3)

            # one retry per look (every 0.5 s) until the server is connected again
            wait_for(continued, timeout=120, what="the session continues", every=0.5)
            for _ in range(2, HIL_NS["generations"]):
                server.post(f"/api/sessions/{sid}/next")
                wait_for(lambda: server.get(f"/api/sessions/{sid}")["current"], timeout=120)
            done = wait_for(
                lambda: (b := server.get(f"/api/sessions/{sid}"))["status"] == "ready" and b,
                timeout=120,
                what="the session is ready",
            )
            assert done["progress"]["generations_done"] == HIL_NS["generations"]
            assert np.array_equal(_vectors(server, sid), _reference(params, HIL_NS["generations"]))
        finally:
            back.stop()
    finally:
        server.stop()
