"""One contract, every EvaluationPool: SerialPool, ThreadedPool, the process WorkerPool, the
DaskPool (on a LocalCluster and on real `dask scheduler` + `dask worker` processes) and the
server's SplitPool (interactive work local, the rest on Dask)."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from swarmatlas.genome import GenomeError, random_genomes
from swarmatlas.representations import RepresentationError
from swarmatlas.workers import Priority, SerialPool, ThreadedPool, WorkerPool, tasks
from swarmatlas.workers.base import EvaluationPool
from swarmatlas.workers.pool import MAX_CHUNK, make_pool

STEPS = 80
GENOMES = random_genomes(np.random.default_rng(11), 2 * MAX_CHUNK + 5)  # several chunks
SEEDS = np.arange(len(GENOMES), dtype=np.int64) + 7


def _dask(scheduler: str) -> Any:
    from swarmatlas.workers.dask_pool import DaskPool

    return DaskPool(scheduler, steps=STEPS)


@pytest.fixture(
    scope="module", params=["serial", "threaded", "processes", "dask-local", "dask-tcp", "split"]
)
def pool(request: Any) -> Iterator[EvaluationPool]:
    from swarmatlas.workers.split import SplitPool

    made: Any = {
        "serial": lambda: SerialPool(steps=STEPS),
        "threaded": lambda: ThreadedPool(steps=STEPS),
        "processes": lambda: WorkerPool(2, steps=STEPS),
        "dask-local": lambda: _dask("local:2"),
        "dask-tcp": lambda: _dask(request.getfixturevalue("dask_cluster").address),
        "split": lambda: SplitPool(
            ThreadedPool(steps=STEPS), _dask(request.getfixturevalue("dask_cluster").address)
        ),
    }[request.param]()
    made.warm()
    yield made
    made.close()


def test_every_pool_gives_the_same_numbers(pool: EvaluationPool) -> None:
    ref = tasks.evaluate(GENOMES, SEEDS, "handcrafted-aware", 24, STEPS)
    assert np.array_equal(pool.evaluate(GENOMES, SEEDS, "handcrafted-aware"), ref)
    for priority in Priority:
        fut = pool.submit_evaluate(GENOMES, SEEDS, "handcrafted-aware", priority=priority, group=1)
        assert np.array_equal(fut.result(timeout=120), ref)


def test_per_call_sizes_override_the_pools(pool: EvaluationPool) -> None:
    short = tasks.evaluate(GENOMES[:5], SEEDS[:5], "handcrafted", 9, 30)
    got = pool.submit_evaluate(GENOMES[:5], SEEDS[:5], "handcrafted", n_agents=9, steps=30)
    assert np.array_equal(got.result(timeout=60), short)
    empty = pool.evaluate(GENOMES[:0], SEEDS[:0], "handcrafted")
    assert empty.shape == (0, 5)


def test_bad_input_fails_in_the_caller(pool: EvaluationPool) -> None:
    with pytest.raises(RepresentationError, match="registered"):
        pool.submit_evaluate(GENOMES, SEEDS, "nope")
    with pytest.raises(GenomeError):
        pool.submit_evaluate(GENOMES[:, :8], SEEDS, "handcrafted")
    with pytest.raises(GenomeError, match="agents must be an integer"):
        pool.submit_evaluate(GENOMES, SEEDS, "handcrafted", n_agents=1)


def test_renders_are_the_same_bytes_everywhere(pool: EvaluationPool, tmp_path: Any) -> None:
    out = pool.submit_render(
        GENOMES[0], 3, n_agents=10, steps=40, gif_path=str(tmp_path / "a.gif"), size=48
    ).result(timeout=60)
    assert out["gif_bytes"] > 0
    ref = tasks.render(GENOMES[0], 3, 10, 40, gif_path=str(tmp_path / "b.gif"), size=48)
    assert ref["gif_bytes"] == out["gif_bytes"]
    assert (tmp_path / "a.gif").read_bytes() == (tmp_path / "b.gif").read_bytes()


def test_a_pure_task_runs_in_a_worker_with_its_arguments(pool: EvaluationPool) -> None:
    fut = pool.submit_task(np.linspace, 0.0, 1.0, num=5, group="t")
    assert np.array_equal(fut.result(timeout=60), np.linspace(0.0, 1.0, num=5))
    failing = pool.submit_task(tasks.evaluate, GENOMES[:2], SEEDS[:2], "nope")
    with pytest.raises(RepresentationError, match="registered"):
        failing.result(timeout=60)


def test_make_pool_picks_processes_or_the_thread() -> None:
    threaded = make_pool(0)
    try:
        assert isinstance(threaded, ThreadedPool)
    finally:
        threaded.close()
    processes = make_pool(1)
    try:
        assert isinstance(processes, WorkerPool) and processes.n_workers == 1
    finally:
        processes.close()


def test_a_process_exits_when_its_parent_is_gone(tmp_path) -> None:
    # a parent that starts a child watching it, then dies without a word (like a SIGKILL)
    import subprocess
    import sys

    script = (
        "import os, sys, time\n"
        "parent = os.getpid()\n"
        "pid = os.fork()\n"
        "if pid == 0:\n"
        "    from swarmatlas.workers.tasks import exit_with_parent\n"
        "    exit_with_parent(parent, every=0.05)\n"
        "    time.sleep(60)\n"
        "    os._exit(3)\n"
        "print(pid, flush=True)\n"
        "os._exit(0)\n"
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    child = int(out.stdout.split()[0])
    from tests.e2e_server.support import alive
    from tests.support import wait_for

    wait_for(lambda: not alive(child), timeout=20, what="the orphaned worker exits")
