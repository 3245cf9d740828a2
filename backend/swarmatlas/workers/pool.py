"""Evaluation pools: a spawn-mode process pool and an in-process serial twin with one interface.

``WorkerPool`` maps the pure tasks of :mod:`swarmatlas.workers.tasks` over a
``ProcessPoolExecutor`` (spawn context). Each worker runs one numba thread and is warmed by the
pool's initializer, so no request pays numba compilation. When a worker dies (a
``BrokenProcessPool``), the executor is replaced and every lost chunk re-run; since a vector
depends only on its (genome, seed), the batch's numbers are the same as without the failure.

``SerialPool`` (:mod:`swarmatlas.workers.serial`, re-exported here) runs the same tasks in the
calling process.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import (
    FIRST_EXCEPTION,
    CancelledError,
    Future,
    ProcessPoolExecutor,
    ThreadPoolExecutor,
    wait,
)
from concurrent.futures.process import BrokenProcessPool
from typing import Any

import numpy as np

from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS
from swarmatlas.representations.registry import get_representation
from swarmatlas.sim.simulate import check_run_size
from swarmatlas.workers import tasks
from swarmatlas.workers.base import EvaluationPool, call_size, check_batch
from swarmatlas.workers.serial import SerialPool

__all__ = ["EvaluationPool", "SerialPool", "WorkerError", "WorkerPool", "default_workers"]


class WorkerError(RuntimeError):
    """The pool could not finish a job (workers kept dying, or the pool is closed)."""


class WorkerPool:
    """A spawn-mode process pool of ``n_workers`` single-threaded simulation workers.

    Args:
        n_workers: worker processes (>= 1); one per core is the sensible maximum.
        n_agents, steps: the simulation size every job uses.
        max_restarts: how many times one job may replace a broken executor before giving up.
        chunks_per_worker: a batch is split into ``n_workers * chunks_per_worker`` contiguous
            chunks (fewer for small batches) for load balancing.
    """

    def __init__(
        self,
        n_workers: int,
        *,
        n_agents: int = DEFAULT_AGENTS,
        steps: int = DEFAULT_STEPS,
        max_restarts: int = 3,
        chunks_per_worker: int = 2,
    ) -> None:
        if isinstance(n_workers, bool) or not isinstance(n_workers, int) or n_workers < 1:
            raise ValueError(f"n_workers must be an integer >= 1, got {n_workers!r}")
        check_run_size(n_agents, steps)
        self.n_workers, self.n_agents, self.steps = n_workers, n_agents, steps
        self.max_restarts, self.chunks_per_worker = max_restarts, max(1, chunks_per_worker)
        self.restarts = 0
        self._ctx = multiprocessing.get_context("spawn")
        self._lock = threading.Lock()
        self._closed = False
        self._epoch = 0
        self._executor = self._new_executor()
        # Threads that wait on process futures for submit_*; the processes do the work.
        self._dispatch = ThreadPoolExecutor(
            max_workers=max(4, 2 * n_workers), thread_name_prefix="swarmatlas-pool"
        )

    def _new_executor(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(
            max_workers=self.n_workers, mp_context=self._ctx, initializer=tasks.init_worker
        )

    def _current(self) -> tuple[ProcessPoolExecutor, int]:
        with self._lock:
            if self._closed:
                raise WorkerError("the worker pool is closed")
            return self._executor, self._epoch

    def _replace(self, epoch: int) -> None:
        """Swap in a fresh executor unless another thread already replaced this epoch's."""
        with self._lock:
            if self._closed or epoch != self._epoch:
                return
            old = self._executor
            self._executor = self._new_executor()
            self._epoch += 1
            self.restarts += 1
        old.shutdown(wait=False, cancel_futures=True)

    def worker_pids(self) -> list[int]:
        """Process ids of the current executor's live workers (empty before the first job)."""
        executor, _ = self._current()
        procs = getattr(executor, "_processes", None) or {}
        return sorted(int(pid) for pid, p in dict(procs).items() if p.is_alive())

    def _run(self, calls: Sequence[tuple[Callable[..., Any], tuple[Any, ...]]]) -> list[Any]:
        """Run ``fn(*args)`` calls on the workers; re-run calls lost to a dead worker."""
        results: list[Any] = [None] * len(calls)
        pending = set(range(len(calls)))
        failures = 0
        while pending:
            executor, epoch = self._current()
            futures: dict[Future[Any], int] = {}
            broken = False
            try:
                for i in sorted(pending):
                    fn, args = calls[i]
                    futures[executor.submit(fn, *args)] = i
            except (BrokenProcessPool, RuntimeError):
                broken = True  # broken, or shut down by another thread's replacement
            remaining = set(futures)
            while remaining:
                done, remaining = wait(remaining, return_when=FIRST_EXCEPTION)
                for fut in done:
                    try:
                        results[futures[fut]] = fut.result()
                        pending.discard(futures[fut])
                    except (BrokenProcessPool, CancelledError):
                        broken = True  # a worker died, or another thread replaced the executor
                    except Exception:
                        for other in remaining:
                            other.cancel()
                        raise
            if pending:
                if not broken:
                    raise WorkerError("worker jobs were lost without a broken pool")
                failures += 1
                if failures > self.max_restarts:
                    raise WorkerError(
                        f"workers died {failures} times while running one job; giving up"
                    )
                self._replace(epoch)
        return results

    def warm(self, timeout: float = 120.0) -> list[int]:
        """Start every worker and wait until each has loaded numba's kernels; returns pids."""
        deadline = time.monotonic() + timeout
        seen: set[int] = set()
        while True:
            pids = self._run([(tasks.warm_up, (0.05,))] * self.n_workers)
            seen.update(pids)
            alive = set(self.worker_pids())
            if not alive:  # executor internals unavailable: one round is all we can do
                return sorted(set(pids))
            if alive <= seen or time.monotonic() > deadline:
                return sorted(alive & seen)

    def evaluate(
        self,
        genomes: np.ndarray,
        seeds: np.ndarray,
        representation: str,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
    ) -> np.ndarray:
        """Evaluate a batch split into chunks across workers: ``(B, 9), (B,) -> (B, D)``.

        ``n_agents``/``steps`` override the pool's sizes for this call only.
        """
        n, t = call_size(self, n_agents, steps)
        g, s = check_batch(genomes, seeds, representation)
        if g.shape[0] == 0:
            return np.zeros((0, get_representation(representation).dim))
        n_chunks = min(g.shape[0], self.n_workers * self.chunks_per_worker)
        bounds = np.linspace(0, g.shape[0], n_chunks + 1).astype(int)
        calls = [
            (tasks.evaluate, (g[a:b], s[a:b], representation, n, t))
            for a, b in zip(bounds[:-1], bounds[1:], strict=True)
        ]
        return np.concatenate(self._run(calls), axis=0)

    def submit_evaluate(
        self,
        genomes: np.ndarray,
        seeds: np.ndarray,
        representation: str,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
    ) -> Future[np.ndarray]:
        """Like :meth:`evaluate`, returning at once with a Future of the ``(B, D)`` vectors."""
        n, t = call_size(self, n_agents, steps)
        g, s = check_batch(genomes, seeds, representation)
        return self._dispatch.submit(self.evaluate, g, s, representation, n_agents=n, steps=t)

    def render(
        self,
        genome: np.ndarray,
        seed: int,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        **kwargs: Any,
    ) -> dict[str, Any]:
        """Render one (genome, seed) in a worker; kwargs as :func:`tasks.render` (gif_path...)."""
        n, t = call_size(self, n_agents, steps)
        call = (_render_call, (genome, int(seed), n, t, kwargs))
        result: dict[str, Any] = self._run([call])[0]
        return result

    def submit_render(
        self,
        genome: np.ndarray,
        seed: int,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        **kwargs: Any,
    ) -> Future[dict[str, Any]]:
        n, t = call_size(self, n_agents, steps)
        return self._dispatch.submit(self.render, genome, seed, n_agents=n, steps=t, **kwargs)

    def close(self) -> None:
        """Stop the workers; pending jobs fail with WorkerError. Idempotent."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            executor = self._executor
        executor.shutdown(wait=True, cancel_futures=True)
        self._dispatch.shutdown(wait=False, cancel_futures=True)

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _render_call(
    genome: np.ndarray, seed: int, n_agents: int, steps: int, kwargs: dict[str, Any]
) -> dict[str, Any]:
    return tasks.render(genome, seed, n_agents, steps, **kwargs)


def default_workers() -> int:
    """One worker per available core."""
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1)
