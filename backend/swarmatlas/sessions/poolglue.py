"""Glue between :class:`~swarmatlas.sessions.compute.Compute` and the worker pools.

Sessions differ in swarm size and run length, while a :class:`~swarmatlas.workers.pool.
WorkerPool` fixes both at construction; :class:`ProcessPool` therefore maps the workers' own
pure tasks (:mod:`swarmatlas.workers.tasks`) with per-call sizes over the pool's executor, keeping
its dead-worker recovery. :class:`ThreadPool` runs the same tasks in one background thread
(``--workers 0``, tests), so nothing ever blocks the event loop.

Both offer ``submit_evaluate``, ``submit_render`` (returning ``concurrent.futures.Future``),
``warm``, ``restart`` and ``close``.
"""

from __future__ import annotations

from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

import numpy as np

from swarmatlas.genome import validate_genomes
from swarmatlas.representations import get_representation
from swarmatlas.workers import tasks
from swarmatlas.workers.pool import WorkerPool


def _render_task(genome: Any, seed: int, n_agents: int, steps: int, kwargs: dict[str, Any]) -> Any:
    return tasks.render(genome, seed, n_agents, steps, **kwargs)


class ThreadPool:
    """In-process pool: the workers' tasks run in background threads of this process."""

    n_workers = 0

    def __init__(self, threads: int = 1) -> None:
        self.threads = threads
        self._ex = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="swarmatlas")

    def warm(self) -> list[int]:
        return [tasks.warm_up()]

    def submit_evaluate(
        self,
        genomes: np.ndarray,
        seeds: np.ndarray,
        *,
        n_agents: int,
        steps: int,
        representation: str,
    ) -> Future[np.ndarray]:
        g = validate_genomes(genomes)
        get_representation(representation)
        return self._ex.submit(
            tasks.evaluate,
            g,
            np.asarray(seeds, dtype=np.int64),
            representation,
            n_agents,
            steps,
            threads=1,
        )

    def submit_render(
        self, genome: Any, seed: int, *, n_agents: int, steps: int, **kwargs: Any
    ) -> Future[dict[str, Any]]:
        return self._ex.submit(_render_task, genome, int(seed), n_agents, steps, kwargs)

    def restart(self) -> None:
        self._ex.shutdown(wait=False, cancel_futures=True)
        self._ex = ThreadPoolExecutor(max_workers=self.threads, thread_name_prefix="swarmatlas")

    def close(self) -> None:
        self._ex.shutdown(wait=True, cancel_futures=True)


class ProcessPool(WorkerPool):
    """A :class:`WorkerPool` whose jobs carry their own ``n_agents`` and ``steps``."""

    def __init__(self, n_workers: int, **kwargs: Any) -> None:
        super().__init__(n_workers, **kwargs)
        self._waiters = ThreadPoolExecutor(
            max_workers=max(8, 4 * n_workers), thread_name_prefix="swarmatlas-wait"
        )

    def evaluate_sized(
        self, genomes: np.ndarray, seeds: np.ndarray, representation: str, n_agents: int, steps: int
    ) -> np.ndarray:
        """``(B, 9), (B,) -> (B, D)``, chunked over the workers; lost chunks are re-run."""
        g = validate_genomes(genomes)
        s = np.asarray(seeds, dtype=np.int64)
        if g.shape[0] == 0:
            return np.zeros((0, get_representation(representation).dim))
        n_chunks = min(g.shape[0], self.n_workers * self.chunks_per_worker)
        bounds = np.linspace(0, g.shape[0], n_chunks + 1).astype(int)
        calls = [
            (tasks.evaluate, (g[a:b], s[a:b], representation, n_agents, steps))
            for a, b in zip(bounds[:-1], bounds[1:], strict=True)
        ]
        return np.concatenate(self._run(calls), axis=0)

    def submit_evaluate(  # type: ignore[override]
        self,
        genomes: np.ndarray,
        seeds: np.ndarray,
        *,
        n_agents: int,
        steps: int,
        representation: str,
    ) -> Future[np.ndarray]:
        get_representation(representation)
        g = validate_genomes(genomes)
        return self._waiters.submit(self.evaluate_sized, g, seeds, representation, n_agents, steps)

    def submit_render(  # type: ignore[override]
        self, genome: Any, seed: int, *, n_agents: int, steps: int, **kwargs: Any
    ) -> Future[dict[str, Any]]:
        call = (_render_task, (genome, int(seed), n_agents, steps, kwargs))
        return self._waiters.submit(lambda: self._run([call])[0])

    def restart(self) -> None:
        """Dead workers are replaced by the pool itself; nothing to do here."""

    def close(self) -> None:
        super().close()
        self._waiters.shutdown(wait=False, cancel_futures=True)


def make_pool(workers: int) -> ThreadPool | ProcessPool:
    """``workers`` processes, or the in-process pool for 0."""
    return ThreadPool() if workers == 0 else ProcessPool(workers)
