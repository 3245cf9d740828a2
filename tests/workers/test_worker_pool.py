"""The spawn-mode WorkerPool: same numbers as in-process, and survives a killed worker."""

from __future__ import annotations

import os
import signal

import numpy as np
import pytest
from tests.support import computing, wait_for

from swarmatlas.genome import random_genomes
from swarmatlas.representations import RepresentationError
from swarmatlas.workers import WorkerError, WorkerPool, tasks

STEPS = 200


@pytest.fixture(scope="module")
def pool():
    with WorkerPool(2, steps=STEPS) as p:
        p.warm()
        yield p


def test_warm_starts_every_worker(pool) -> None:
    pids = pool.warm()
    assert len(pids) == 2 and os.getpid() not in pids
    assert pids == pool.worker_pids()


def test_pool_gives_the_in_process_numbers(pool, tmp_path) -> None:
    genomes = random_genomes(np.random.default_rng(1), 13)
    seeds = np.arange(13, dtype=np.int64)
    ref = tasks.evaluate(genomes, seeds, "handcrafted-aware", 24, STEPS)
    assert np.array_equal(pool.evaluate(genomes, seeds, "handcrafted-aware"), ref)
    assert np.array_equal(pool.submit_evaluate(genomes, seeds, "handcrafted-aware").result(), ref)
    short = tasks.evaluate(genomes, seeds, "handcrafted", 10, 50)
    fut = pool.submit_evaluate(genomes, seeds, "handcrafted", n_agents=10, steps=50)
    assert np.array_equal(fut.result(), short)  # per-call sizes override the pool's
    out = pool.submit_render(genomes[0], 1, png_path=str(tmp_path / "x.png"), size=48).result()
    assert out["png_bytes"] > 0 and (tmp_path / "x.png").exists()


def test_bad_input_fails_in_the_caller(pool) -> None:
    with pytest.raises(RepresentationError, match="registered"):
        pool.submit_evaluate(np.zeros((1, 9)) + 0.5, np.array([0]), "nope")
    with pytest.raises(ValueError, match="n_workers must be an integer >= 1"):
        WorkerPool(0)


def test_a_worker_killed_mid_batch_is_replaced_and_the_batch_rerun() -> None:
    genomes = random_genomes(np.random.default_rng(2), 64)
    seeds = np.arange(64, dtype=np.int64) + 100
    steps = 5000
    ref = tasks.evaluate(genomes, seeds, "handcrafted", 24, steps)
    with WorkerPool(2, steps=steps) as pool:
        victims = pool.warm()
        fut = pool.submit_evaluate(genomes, seeds, "handcrafted")
        # the batch is the pool's only work: a worker computing is computing a chunk of it;
        # stopped, it holds that chunk until killed, however fast this machine is
        victim = wait_for(
            lambda: next((p for p in victims if computing(p)), None),
            what="a worker computes a chunk of the batch",
        )
        os.kill(victim, signal.SIGSTOP)
        assert not fut.done()
        os.kill(victim, signal.SIGKILL)
        vectors = fut.result(timeout=120)
        assert pool.restarts >= 1  # the batch saw the dead worker and was re-run
        assert victim not in pool.worker_pids()
        assert np.array_equal(vectors, ref)
        # the replacement pool keeps working
        assert np.array_equal(pool.evaluate(genomes[:4], seeds[:4], "handcrafted"), ref[:4])
    with pytest.raises(WorkerError, match="closed"):
        pool.evaluate(genomes[:1], seeds[:1], "handcrafted")
