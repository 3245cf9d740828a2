"""Evaluation pools on top of the :class:`~swarmatlas.workers.scheduler.Dispatcher`.

``WorkerPool`` runs the pure tasks of :mod:`swarmatlas.workers.tasks` in a spawn-mode process
pool: each worker runs one numba thread and is warmed by the pool's initializer, so no request
pays numba compilation. ``ThreadedPool`` runs the same tasks in one background thread of the
calling process (tests, ``--workers 0``), so nothing blocks an event loop. Both implement
:class:`~swarmatlas.workers.base.EvaluationPool` with priorities (interactive work goes first,
background work is shared round-robin by group) and the dispatcher's single retry layer: a
worker that dies costs a re-run of its chunk, and since a vector depends only on its (genome,
seed), the numbers are the same as without the failure.

``SerialPool`` (:mod:`swarmatlas.workers.serial`, re-exported here) runs the tasks in the
calling thread, synchronously.
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Hashable
from concurrent.futures import Executor, Future, ProcessPoolExecutor, ThreadPoolExecutor
from typing import Any

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles
from swarmatlas.sim.simulate import check_run_size
from swarmatlas.workers import tasks
from swarmatlas.workers.base import (
    EvaluationPool,
    WaitsForSubmitted,
    call_size,
    check_batch,
    is_paper,
    render_model,
    rep_dim,
)
from swarmatlas.workers.scheduler import Call, Dispatcher, Priority, WorkerError
from swarmatlas.workers.serial import SerialPool

__all__ = [
    "EvaluationPool",
    "Priority",
    "SerialPool",
    "ThreadedPool",
    "WorkerError",
    "WorkerPool",
    "default_workers",
]

#: Largest chunk of one batch: a new interactive task waits at most one chunk per worker
#: (32 simulations of 24 agents x 1200 ticks: well under 0.1 s).
MAX_CHUNK = 32


def _concat(parts: list[np.ndarray]) -> np.ndarray:
    return np.concatenate(parts, axis=0)


def _first(results: list[Any]) -> Any:
    return results[0]


class _DispatchingPool(WaitsForSubmitted):
    """What both pools share: chunking, priorities, the dispatcher. Subclasses set it up."""

    n_workers: int
    n_agents: int
    steps: int
    weights: WeightFiles
    _dispatcher: Dispatcher
    _task_kwargs: dict[str, Any]

    @property
    def restarts(self) -> int:
        """Times an executor was replaced because a worker died."""
        return self._dispatcher.restarts

    def _chunks(self, b: int) -> np.ndarray:
        per_worker = -(-b // max(1, self.n_workers))
        size = max(1, min(MAX_CHUNK, per_worker))
        return np.unique(np.r_[np.arange(0, b, size), b])

    def submit_evaluate(
        self,
        genomes: np.ndarray,
        seeds: np.ndarray,
        representation: str,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        priority: Priority = Priority.BACKGROUND,
        group: Hashable = None,
        model: CapabilityModel = PAPER_MODEL,
    ) -> Future[np.ndarray]:
        """Vectors ``(B, D) float64`` of ``genomes (B, L)`` with ``seeds (B,)``, as a Future.

        Bad input raises here, in the caller. ``n_agents``/``steps`` override the pool's sizes
        for this call; ``priority`` and ``group`` place its chunks in the queue; ``model`` is
        the capability model of the genomes (the workers receive it pickled with each chunk).
        """
        n, t = call_size(self, n_agents, steps, model)
        g, s = check_batch(genomes, seeds, representation, self.weights, model)
        if g.shape[0] == 0:
            done: Future[np.ndarray] = Future()
            done.set_result(np.zeros((0, rep_dim(representation, self.weights, model))))
            return done
        bounds = self._chunks(g.shape[0])
        kwargs = {**self._task_kwargs, "weights": self.weights}
        if not is_paper(model):  # the paper's calls stay exactly as they were
            kwargs["model"] = model
        calls: list[Call] = [
            (tasks.evaluate, (g[a:b], s[a:b], representation, n, t), kwargs)
            for a, b in zip(bounds[:-1], bounds[1:], strict=True)
        ]
        return self._dispatcher.submit(calls, combine=_concat, priority=priority, group=group)

    def submit_render(
        self,
        genome: np.ndarray,
        seed: int,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        priority: Priority = Priority.INTERACTIVE,
        group: Hashable = None,
        **kwargs: Any,
    ) -> Future[dict[str, Any]]:
        """Render one (genome, seed) in a worker; kwargs as :func:`tasks.render` (gif_path...)."""
        n, t = call_size(self, n_agents, steps, render_model(kwargs))
        call: Call = (tasks.render, (np.asarray(genome, dtype=np.float64), int(seed), n, t), kwargs)
        return self._dispatcher.submit([call], combine=_first, priority=priority, group=group)

    def submit_task(
        self,
        fn: Callable[..., Any],
        *args: Any,
        priority: Priority = Priority.BACKGROUND,
        group: Hashable = None,
        **kwargs: Any,
    ) -> Future[Any]:
        """Run one pure, importable function ``fn(*args, **kwargs)`` in a worker."""
        call: Call = (fn, args, kwargs)
        return self._dispatcher.submit([call], combine=_first, priority=priority, group=group)

    def promote(self, group: Hashable, to: Priority = Priority.INTERACTIVE) -> int:
        """Run the queued chunks of ``group`` at ``to`` (a person now waits for them)."""
        return self._dispatcher.promote(group, to)

    def queued(self) -> dict[str, int]:
        return self._dispatcher.queued()

    def close(self) -> None:
        """Stop the workers; pending jobs fail with WorkerError. Idempotent."""
        self._dispatcher.close()

    def __enter__(self) -> Any:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class WorkerPool(_DispatchingPool):
    """A spawn-mode process pool of ``n_workers`` single-threaded simulation workers.

    Args:
        n_workers: worker processes (>= 1); one per core is the sensible maximum.
        n_agents, steps: the simulation size a job uses unless it says otherwise.
        max_restarts: how many executors one job may lose a chunk in before it fails.
        weights: the files named representations are built from (sent with every task).
    """

    def __init__(
        self,
        n_workers: int,
        *,
        n_agents: int = DEFAULT_AGENTS,
        steps: int = DEFAULT_STEPS,
        max_restarts: int = 3,
        weights: WeightFiles = DEFAULT_WEIGHTS,
    ) -> None:
        if isinstance(n_workers, bool) or not isinstance(n_workers, int) or n_workers < 1:
            raise ValueError(f"n_workers must be an integer >= 1, got {n_workers!r}")
        check_run_size(n_agents, steps)
        self.n_workers, self.n_agents, self.steps = n_workers, n_agents, steps
        self.weights = weights
        self._ctx = multiprocessing.get_context("spawn")
        self._task_kwargs = {}
        self._dispatcher = Dispatcher(self._new_executor, n_workers, max_restarts=max_restarts)

    def _new_executor(self) -> Executor:
        return ProcessPoolExecutor(
            max_workers=self.n_workers,
            mp_context=self._ctx,
            initializer=tasks.init_pool_worker,  # exits with this process, even a SIGKILLed one
            initargs=(os.getpid(),),
        )

    def worker_pids(self) -> list[int]:
        """Process ids of the current executor's live workers (empty before the first job)."""
        procs = getattr(self._dispatcher.worker_executor(), "_processes", None) or {}
        return sorted(int(pid) for pid, p in dict(procs).items() if p.is_alive())

    def warm(self, timeout: float = 120.0) -> list[int]:
        """Start every worker and wait until each has loaded numba's kernels; returns pids."""
        deadline = time.monotonic() + timeout
        seen: set[int] = set()
        while True:
            calls: list[Call] = [(tasks.warm_up, (0.05,), {})] * self.n_workers
            pids = self._dispatcher.submit(calls, priority=Priority.INTERACTIVE).result()
            seen.update(pids)
            alive = set(self.worker_pids())
            if not alive:  # executor internals unavailable: one round is all we can do
                return sorted(set(pids))
            if alive <= seen or time.monotonic() > deadline:
                return sorted(alive & seen)


class ThreadedPool(_DispatchingPool):
    """The tasks in one background thread of this process (one numba thread): for tests and
    ``--workers 0``, with the same priorities and interface as :class:`WorkerPool`."""

    def __init__(
        self,
        *,
        n_agents: int = DEFAULT_AGENTS,
        steps: int = DEFAULT_STEPS,
        weights: WeightFiles = DEFAULT_WEIGHTS,
    ) -> None:
        check_run_size(n_agents, steps)
        self.n_workers, self.n_agents, self.steps = 0, n_agents, steps
        self.weights = weights
        self._task_kwargs = {"threads": 1}
        self._dispatcher = Dispatcher(self._new_executor, 1)

    @staticmethod
    def _new_executor() -> Executor:
        return ThreadPoolExecutor(max_workers=1, thread_name_prefix="swarmatlas-worker")

    def warm(self) -> list[int]:
        call: Call = (tasks.warm_up, (), {})
        return list(self._dispatcher.submit([call], priority=Priority.INTERACTIVE).result())


def make_pool(workers: int, *, weights: WeightFiles = DEFAULT_WEIGHTS) -> WorkerPool | ThreadedPool:
    """``workers`` worker processes, or the in-process threaded pool for 0; representations
    built from ``weights``."""
    if workers == 0:
        return ThreadedPool(weights=weights)
    return WorkerPool(workers, weights=weights)


def dask_pool(scheduler: str, **kwargs: Any) -> EvaluationPool:
    """A :class:`~swarmatlas.workers.dask_pool.DaskPool` on ``scheduler`` (``tcp://HOST:PORT``
    or ``local:N``); the ``dask`` extra is imported only now (``DaskMissingError`` without it).
    """
    from swarmatlas.workers.dask_pool import DaskPool

    return DaskPool(scheduler, **kwargs)


def default_workers() -> int:
    """One worker per available core."""
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1)
