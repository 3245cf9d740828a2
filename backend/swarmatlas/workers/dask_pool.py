"""``DaskPool``: the :class:`~swarmatlas.workers.base.EvaluationPool` on a Dask cluster.

Needs the ``dask`` extra (``pip install "swarmatlas[dask]"``); nothing in SwarmAtlas imports this
module unless a scheduler is asked for (``--scheduler``, ``SWARMATLAS_DASK_SCHEDULER``), and
without the extra importing it raises :class:`DaskMissingError` naming the extra.

- **Chunks.** A batch is split into chunks, one Dask task each, running the pure
  :func:`swarmatlas.workers.tasks.evaluate` on one numba thread (a task is one core). A chunk
  holds between ``MIN_TASK_SECONDS`` and ``MAX_TASK_SECONDS`` of work, estimated from the
  measured cost of earlier chunks of the same (representation, agents, ticks), and within those
  bounds a batch is spread over every worker thread of the cluster. The lower bound keeps Dask's
  cost per task (a few milliseconds, measured by ``benchmarks/bench_dask.py``) under 5 % of the
  work; the upper one is how long work a person waits for can queue behind one running chunk.
  A vector depends only on its (genome, seed), so chunking never changes a number.
- **Priorities, promotion, retries, a lost scheduler:** see :mod:`~swarmatlas.workers.dask_jobs`
  (Dask's ``priority=``, one band per level, chunk-by-chunk turns; retries are the scheduler's
  ``allowed-failures``) and :mod:`~swarmatlas.workers.dask_cluster` (reconnection).
- **Renders** run on a worker and come back as bytes, written here: the workers need not share
  a file system with the caller.
"""

from __future__ import annotations

import functools
import math
import os
import threading
import time
from collections.abc import Callable, Hashable
from concurrent.futures import Future
from typing import Any

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles
from swarmatlas.sim.simulate import check_run_size
from swarmatlas.workers import tasks
from swarmatlas.workers.base import (
    WaitsForSubmitted,
    call_size,
    check_batch,
    is_paper,
    render_model,
    rep_dim,
)
from swarmatlas.workers.dask_cluster import (
    DaskLink,
    DaskMissingError,
    SchedulerError,
    worker_identity,
)
from swarmatlas.workers.dask_jobs import Chunk, DaskJobs
from swarmatlas.workers.scheduler import Priority, WorkerError

__all__ = ["DaskMissingError", "DaskPool", "SchedulerError", "WorkerError"]

#: Bounds of one chunk's work in seconds on one core (see the module docstring).
MIN_TASK_SECONDS = 0.05
MAX_TASK_SECONDS = 0.5
#: The cost of one simulation before any was measured: 24 agents x 1200 ticks with both feature
#: vectors took about 2.5 ms on one core; the pairwise scans grow as agents^2 x ticks.
PRIOR_SECONDS = 2.5e-3 / (24 * 24 * 1200)


def evaluate_timed(*args: Any, **kwargs: Any) -> tuple[np.ndarray, float]:
    """:func:`tasks.evaluate` and its seconds of compute (what the chunk sizes learn from)."""
    start = time.perf_counter()
    vectors = tasks.evaluate(*args, **kwargs)
    return vectors, time.perf_counter() - start


class DaskPool(WaitsForSubmitted):
    """Evaluations, renders and pure tasks on a Dask cluster.

    Args:
        scheduler: ``tcp://HOST:PORT`` of a running ``dask scheduler``, or ``local:N`` for a
            ``LocalCluster`` of N worker processes that this pool starts and stops.
        n_agents, steps: the simulation size a job uses unless it says otherwise.
        chunk: simulations per task, fixed (default None: chosen per batch, see above).
        weights: the files named representations are built from (sent with every task; the
            workers read them at the same paths).
        connect_timeout: seconds to reach the scheduler.
    """

    def __init__(
        self,
        scheduler: str,
        *,
        n_agents: int = DEFAULT_AGENTS,
        steps: int = DEFAULT_STEPS,
        chunk: int | None = None,
        weights: WeightFiles = DEFAULT_WEIGHTS,
        connect_timeout: float = 30.0,
    ) -> None:
        check_run_size(n_agents, steps)
        if chunk is not None and (isinstance(chunk, bool) or not isinstance(chunk, int)):
            raise ValueError(f"chunk must be an integer >= 1 or None, got {chunk!r}")
        if chunk is not None and chunk < 1:
            raise ValueError(f"chunk must be an integer >= 1 or None, got {chunk!r}")
        self.n_agents, self.steps, self.chunk = n_agents, steps, chunk
        self.weights = weights
        self._costs: dict[tuple[str, int, int], float] = {}
        self._costs_lock = threading.Lock()
        self._link = DaskLink(scheduler, connect_timeout=connect_timeout)
        self._jobs = DaskJobs(self._link)

    @property
    def scheduler(self) -> str:
        """What was asked for: ``tcp://HOST:PORT`` or ``local:N``."""
        return self._link.scheduler

    @property
    def address(self) -> str:
        """The scheduler's address (a ``local:N`` cluster's too)."""
        return self._link.address

    @property
    def n_workers(self) -> int:
        """Worker threads in the cluster (one task each), as last seen."""
        return self._link.threads

    @property
    def client(self) -> Any:
        """The connected ``distributed.Client`` (the dashboard, task streams, benchmarks)."""
        return self._link.client()

    def costs(self) -> dict[tuple[str, int, int], float]:
        """Measured seconds per simulation on one worker core, by (representation, agents,
        ticks): what the chunk sizes are chosen from."""
        with self._costs_lock:
            return dict(self._costs)

    @property
    def restarts(self) -> int:
        """Workers that died while in the cluster (the scheduler re-ran their tasks)."""
        return self._link.restarts

    def warm(self, timeout: float = 120.0) -> list[int]:
        """Wait for a worker, check that every worker runs this SwarmAtlas version (and has
        loaded the kernels: :class:`~swarmatlas.workers.dask_cluster.WarmWorkers`); pids."""
        from swarmatlas import __version__

        client = self._link.client()
        try:
            client.wait_for_workers(1, timeout=timeout)
        except TimeoutError:
            raise SchedulerError(
                f"no Dask worker joined the scheduler at {self.address} within {timeout:g} s "
                f"(start some: dask worker {self.address} --nthreads 1)"
            ) from None
        idents = client.run(worker_identity)
        other = {a: i["version"] for a, i in idents.items() if i["version"] != __version__}
        if other:
            raise SchedulerError(
                f"Dask workers run another SwarmAtlas than this process ({__version__}): "
                f"{other}; the same version must run everywhere"
            )
        self._link.threads = max(1, sum(client.nthreads().values()))
        return sorted(int(i["pid"]) for i in idents.values())

    def worker_pids(self) -> dict[str, int]:
        """``{worker address: process id}`` of the workers in the cluster now."""
        return {a: int(p) for a, p in self._link.client().run(os.getpid).items()}

    # --- chunking ------------------------------------------------------------------------------
    def _cost(self, key: tuple[str, int, int]) -> float:
        _, n, t = key
        with self._costs_lock:
            return self._costs.get(key, PRIOR_SECONDS * n * n * t)

    def _learn(self, key: tuple[str, int, int], rows: int, seconds: float) -> None:
        if rows <= 0:
            return
        measured = seconds / rows
        with self._costs_lock:
            old = self._costs.get(key)
            self._costs[key] = measured if old is None else 0.7 * old + 0.3 * measured

    def chunk_bounds(self, b: int, representation: str, n: int, t: int) -> np.ndarray:
        """Chunk boundaries ``(C + 1,) int64`` of a batch of ``b`` simulations: 0 first, b last."""
        if self.chunk is not None:
            return np.unique(np.r_[np.arange(0, b, self.chunk), b])
        per_sim = self._cost((representation, n, t))
        lo = max(1, math.ceil(MIN_TASK_SECONDS / per_sim))
        hi = max(lo, math.floor(MAX_TASK_SECONDS / per_sim))
        chunks = max(math.ceil(b / hi), min(self.n_workers, max(1, b // lo)))
        return np.unique(np.linspace(0, b, chunks + 1).round().astype(np.int64))

    # --- the EvaluationPool --------------------------------------------------------------------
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
        """Vectors ``(B, D) float64`` of ``genomes (B, L)`` (``model``'s) with ``seeds (B,)``,
        as a Future; bad input raises here, in the caller."""
        n, t = call_size(self, n_agents, steps, model)
        g, s = check_batch(genomes, seeds, representation, self.weights, model)
        if g.shape[0] == 0:
            done: Future[np.ndarray] = Future()
            done.set_result(np.zeros((0, rep_dim(representation, self.weights, model))))
            return done
        # another model's kernel costs differently: its cost is learnt apart from the paper's
        what = representation if is_paper(model) else f"{representation}@{model.digest()}"
        key = (what, n, t)
        bounds = self.chunk_bounds(g.shape[0], *key)
        extra = {} if is_paper(model) else {"model": model}
        fn = functools.partial(evaluate_timed, threads=1, weights=self.weights, **extra)
        calls: list[Chunk] = [
            (fn, (g[a:b], s[a:b], representation, n, t))
            for a, b in zip(bounds[:-1], bounds[1:], strict=True)
        ]

        def combine(parts: list[tuple[np.ndarray, float]]) -> np.ndarray:
            for vectors, seconds in parts:
                self._learn(key, vectors.shape[0], seconds)
            return np.concatenate([vectors for vectors, _ in parts], axis=0)

        return self._jobs.submit("evaluate", calls, combine, priority=priority, group=group)

    def submit_render(
        self,
        genome: np.ndarray,
        seed: int,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        priority: Priority = Priority.INTERACTIVE,
        group: Hashable = None,
        gif_path: str | None = None,
        png_path: str | None = None,
        **kwargs: Any,
    ) -> Future[dict[str, Any]]:
        """Render one (genome, seed) on a worker and write the files here (keyword arguments
        as :func:`tasks.render`); the Future resolves to the same summary."""
        n, t = call_size(self, n_agents, steps, render_model(kwargs))
        fn = functools.partial(
            tasks.render_bytes, gif=gif_path is not None, png=png_path is not None, **kwargs
        )
        call = (fn, (np.asarray(genome, dtype=np.float64), int(seed), n, t))

        def write(results: list[dict[str, bytes | None]]) -> dict[str, Any]:
            return tasks.write_render(results[0], gif_path, png_path)

        return self._jobs.submit("render", [call], write, priority=priority, group=group)

    def submit_task(
        self,
        fn: Callable[..., Any],
        *args: Any,
        priority: Priority = Priority.BACKGROUND,
        group: Hashable = None,
        **kwargs: Any,
    ) -> Future[Any]:
        """Run one pure function ``fn(*args, **kwargs)`` (importable on the workers) there."""
        call = (functools.partial(fn, **kwargs), args)
        return self._jobs.submit("task", [call], _first, priority=priority, group=group)

    def promote(self, group: Hashable, to: Priority = Priority.INTERACTIVE) -> int:
        """Run ``group``'s unfinished chunks at ``to`` (a person now waits for them)."""
        return self._jobs.promote(group, to)

    def queued(self) -> dict[str, int]:
        """Unfinished chunks at each level, queued or running (``running`` is not known)."""
        return {**self._jobs.queued(), "running": 0}

    def close(self) -> None:
        """Fail what is pending, disconnect, stop a ``local:N`` cluster. Idempotent."""
        if self._link.closed:
            return
        self._link.closed = True
        self._jobs.fail_all(WorkerError("the worker pool is closed"))
        self._link.close()

    def __enter__(self) -> DaskPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _first(results: list[Any]) -> Any:
    return results[0]
