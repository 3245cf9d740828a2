"""DaskPool on real `dask scheduler` + `dask worker` processes: priorities, chunks, faults.

The pool contract (same numbers, renders, bad input) runs over the DaskPool in
``test_pool_contract.py``; here are what only a cluster has: Dask's priorities deciding what a
busy cluster runs next, chunk sizes, a worker SIGKILLed mid-batch, the scheduler going away and
coming back, the version check, and the extra being optional.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
from collections.abc import Iterator
from concurrent.futures import Future
from pathlib import Path

import numpy as np
import pytest
from tests.dask_support import DaskProcesses
from tests.support import hold, release, wait_for

from swarmatlas.config import Settings, check_scheduler
from swarmatlas.genome import random_genomes
from swarmatlas.workers import Priority, WorkerError, tasks
from swarmatlas.workers.dask_pool import (
    MAX_TASK_SECONDS,
    MIN_TASK_SECONDS,
    DaskPool,
    SchedulerError,
)

GENOMES = random_genomes(np.random.default_rng(5), 400)
SEEDS = np.arange(400, dtype=np.int64) + 3


@pytest.fixture(scope="module")
def pool(dask_cluster: DaskProcesses) -> Iterator[DaskPool]:
    with DaskPool(dask_cluster.address, chunk=4) as p:
        p.warm()
        yield p


def _running(pool: DaskPool) -> dict[str, int]:
    """``{worker address: process id}`` of the workers that have a task of ours now."""
    busy = {a for a, keys in pool.client.processing().items() if keys}
    return {a: pid for a, pid in pool.worker_pids().items() if a in busy}


def _finish_order(*futures: Future[object]) -> list[int]:
    """Indices of ``futures`` in the order they finished."""
    order: list[int] = []
    for i, fut in enumerate(futures):
        fut.add_done_callback(lambda _, i=i: order.append(i))
    for fut in futures:
        fut.result(timeout=300)
    return order


def test_interactive_work_submitted_to_a_busy_cluster_goes_first(pool: DaskPool) -> None:
    # 100 background chunks of ~20 ms on 2 workers (~1 s), then one interactive simulation:
    # in arrival order it would end last
    busy = pool.submit_evaluate(GENOMES, SEEDS, "handcrafted", steps=2000, group="bg")
    wait_for(lambda: _running(pool), what="the cluster is busy with the background job")
    urgent = pool.submit_evaluate(
        GENOMES[:1], SEEDS[:1], "handcrafted", steps=300, priority=Priority.INTERACTIVE
    )
    assert _finish_order(busy, urgent) == [1, 0]
    ref = tasks.evaluate(GENOMES[:1], SEEDS[:1], "handcrafted", 24, 300)
    assert np.array_equal(urgent.result(), ref)


def test_background_jobs_take_turns_chunk_by_chunk(pool: DaskPool) -> None:
    # an old large job does not hold back a new small one of the same level
    large = pool.submit_evaluate(GENOMES, SEEDS, "handcrafted", steps=2000, group="a")
    wait_for(lambda: _running(pool), what="the cluster is busy with the large job")
    small = pool.submit_evaluate(GENOMES[:12], SEEDS[:12], "handcrafted", steps=2000, group="b")
    assert _finish_order(large, small) == [1, 0]


def test_promote_runs_a_groups_queued_chunks_at_the_new_level(pool: DaskPool) -> None:
    # both workers busy first (12 urgent chunks of ~80 ms), so every chunk of "x" and "y" is
    # still queued when "y" is promoted: no race with how fast the machine runs them
    busy = pool.submit_evaluate(
        GENOMES[:48], SEEDS[:48], "handcrafted", steps=20_000, priority=Priority.INTERACTIVE
    )
    first = pool.submit_evaluate(GENOMES[:160], SEEDS[:160], "handcrafted", steps=2000, group="x")
    later = pool.submit_evaluate(
        GENOMES[160:320], SEEDS[160:320], "handcrafted", steps=2000, group="y"
    )
    assert pool.queued()["background"] > 60
    assert pool.promote("y", Priority.SOON) > 0
    # without the promotion "x" ends first (chunk i of x goes before chunk i of y)
    assert _finish_order(first, later) == [1, 0]
    busy.result(timeout=300)
    ref = tasks.evaluate(GENOMES[160:320], SEEDS[160:320], "handcrafted", 24, 2000)
    assert np.array_equal(later.result(), ref)  # the copies that lost changed nothing
    assert pool.queued() == {"interactive": 0, "soon": 0, "background": 0, "running": 0}


def test_chunks_hold_a_bounded_share_of_work_spread_over_the_workers(
    dask_cluster: DaskProcesses,
) -> None:
    with DaskPool(dask_cluster.address) as p:
        p.warm()
        assert p.n_workers == 2
        # before anything was measured: the prior, 2.5 ms per 24-agent 1200-tick simulation
        assert list(p.chunk_bounds(100, "handcrafted", 24, 1200)) == [0, 50, 100]
        assert list(p.chunk_bounds(10, "handcrafted", 24, 1200)) == [0, 10]  # < 0.1 s: one task
        assert len(p.chunk_bounds(5000, "handcrafted", 24, 1200)) - 1 == 25  # <= 0.5 s each
        vectors = p.evaluate(GENOMES[:40], SEEDS[:40], "handcrafted", steps=600)
        assert vectors.shape == (40, 5)
        cost = p._cost(("handcrafted", 24, 600))  # now measured on the workers
        assert cost != pytest.approx(2.5e-3 / 2, rel=1e-9)
        lo = math.ceil(MIN_TASK_SECONDS / cost)
        for b in (1, 7, 100, 3000):
            sizes = np.diff(p.chunk_bounds(b, "handcrafted", 24, 600))
            assert sizes.sum() == b and sizes.min() >= 1
            assert sizes.max() * cost <= MAX_TASK_SECONDS + cost
            if b >= 2 * lo:
                assert len(sizes) >= 2  # spread over both workers
                assert sizes.min() >= lo  # each at least MIN_TASK_SECONDS of work


@pytest.mark.slow
def test_a_worker_killed_mid_batch_costs_a_retry_not_the_numbers(
    dask_cluster: DaskProcesses,
) -> None:
    genomes, seeds = GENOMES[:96], SEEDS[:96]
    steps = 20000
    ref = tasks.evaluate(genomes, seeds, "handcrafted-aware", 24, steps)
    with DaskPool(dask_cluster.address, chunk=8) as p:
        p.warm()
        fut = p.submit_evaluate(genomes, seeds, "handcrafted-aware", steps=steps)
        # a worker running a chunk, stopped: the chunk is unfinished when it is killed
        victim = next(iter(wait_for(lambda: _running(p), what="a worker runs a chunk").values()))
        hold([victim])
        assert not fut.done()
        os.kill(victim, signal.SIGKILL)
        vectors = fut.result(timeout=300)
        assert np.array_equal(vectors, ref)
        assert p.restarts >= 1  # the scheduler saw the worker die and re-ran its chunk
        assert np.array_equal(
            p.evaluate(genomes[:2], seeds[:2], "handcrafted-aware", steps=steps), ref[:2]
        )
    dask_cluster.wait_for_workers(2)  # the nanny brought it back for the other tests


@pytest.mark.slow
def test_the_scheduler_going_away_fails_the_job_clearly_and_the_pool_reconnects(
    tmp_path: Path,
) -> None:
    cluster = DaskProcesses(tmp_path, n_workers=1).start()
    try:
        with DaskPool(cluster.address, chunk=2, connect_timeout=3.0) as p:
            p.warm()
            fut = p.submit_evaluate(GENOMES[:40], SEEDS[:40], "handcrafted", steps=20000, group="g")
            wait_for(lambda: _running(p), what="the job runs on the cluster")
            held = cluster.worker_processes()
            hold(held)  # the job cannot finish before the scheduler is gone
            assert not fut.done()
            cluster.kill_scheduler()
            release(held)
            assert p.promote("g", Priority.SOON) >= 0  # a person's action never raises here
            with pytest.raises(SchedulerError, match="lost the connection to the Dask scheduler"):
                fut.result(timeout=60)
            with pytest.raises(SchedulerError, match="not connected|lost the connection"):
                p.evaluate(GENOMES[:2], SEEDS[:2], "handcrafted")
            cluster.stop()
            cluster.start()  # a new scheduler on the same address, a new worker

            def evaluated() -> np.ndarray | None:
                try:
                    return p.evaluate(GENOMES[:6], SEEDS[:6], "handcrafted", steps=200)
                except SchedulerError:
                    return None  # not connected again yet

            vectors = wait_for(
                lambda: (v := evaluated()) is not None and [v],
                what="the pool reconnects",
                every=0.5,
            )[0]
            assert np.array_equal(
                vectors, tasks.evaluate(GENOMES[:6], SEEDS[:6], "handcrafted", 24, 200)
            )
    finally:
        cluster.stop()


def test_no_scheduler_there_is_a_clear_error() -> None:
    from tests.dask_support import free_port

    with pytest.raises(SchedulerError, match="cannot reach the Dask scheduler at tcp://127.0.0.1"):
        DaskPool(f"tcp://127.0.0.1:{free_port()}", connect_timeout=1.0)


def test_workers_of_another_version_are_refused(
    pool: DaskPool, monkeypatch: pytest.MonkeyPatch
) -> None:
    import swarmatlas

    monkeypatch.setattr(swarmatlas, "__version__", "0.0.0-elsewhere")
    with pytest.raises(SchedulerError, match="another SwarmAtlas"):
        pool.warm()


def test_a_closed_pool_fails_pending_work(dask_cluster: DaskProcesses) -> None:
    p = DaskPool(dask_cluster.address, chunk=2)
    fut = p.submit_evaluate(GENOMES[:60], SEEDS[:60], "handcrafted", steps=2000)
    p.close()
    with pytest.raises(WorkerError, match="closed"):
        fut.result(timeout=30)
    with pytest.raises(WorkerError, match="closed"):
        p.evaluate(GENOMES[:1], SEEDS[:1], "handcrafted")
    p.close()  # idempotent


def test_scheduler_choices_are_checked() -> None:
    assert check_scheduler(" tcp://10.0.0.5:8786 ") == "tcp://10.0.0.5:8786"
    assert check_scheduler("local:4") == "local:4"
    for bad in ("local:0", "local:x", "8786", "http://h:1", "tcp://", "tcp://h:1/x"):
        with pytest.raises(ValueError, match="tcp://HOST:PORT"):
            check_scheduler(bad)
    assert Settings(dask_scheduler="").dask_scheduler is None
    assert Settings(dask_scheduler="local:2").dask_scheduler == "local:2"
    with pytest.raises(ValueError, match="dask_scheduler"):
        Settings(dask_scheduler="somewhere")


_NO_DASK = "import sys; sys.modules['distributed'] = None; sys.modules['dask'] = None; "


def test_without_the_extra_nothing_imports_dask_and_asking_names_the_extra() -> None:
    code = (
        _NO_DASK + "import swarmatlas.cli, swarmatlas.api.app, swarmatlas.experiments.driver, "
        "swarmatlas.sessions.services, swarmatlas.workers.pool\n"
        "from swarmatlas.workers.pool import dask_pool\n"
        "try:\n    dask_pool('local:1')\n"
        "except ImportError as exc:\n    print('ERR', exc)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "ERR a Dask scheduler was asked for" in out.stdout
    assert 'pip install "swarmatlas[dask]"' in out.stdout
    cli = subprocess.run(
        [
            sys.executable,
            "-c",
            _NO_DASK + "from swarmatlas.cli import main; sys.exit(main())",
            "search",
            "random",
            "--samples",
            "10",
            "--out",
            "/nonexistent/never-written",
            "--scheduler",
            "local:1",
        ],
        capture_output=True,
        text=True,
    )
    assert cli.returncode == 1
    assert 'pip install "swarmatlas[dask]"' in cli.stderr
