"""The pools behind :class:`~swarmatlas.sessions.compute.Compute`.

``workers >= 1``: a :class:`~swarmatlas.workers.pool.WorkerPool` used through its public API
(each call passes its session's ``n_agents`` and ``steps``); it replaces dead workers and re-runs
their chunks by itself. ``workers == 0``: :class:`ThreadPool`, the in-process
:class:`~swarmatlas.workers.serial.SerialPool` run in one background thread, so nothing ever
blocks the event loop (tests, ``--workers 0``).

Both offer ``submit_evaluate``, ``submit_render`` (returning ``concurrent.futures.Future``),
``warm`` and ``close``; ``ThreadPool`` also ``restart``.
"""

from __future__ import annotations

from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

import numpy as np

from swarmatlas.workers.base import check_batch
from swarmatlas.workers.pool import WorkerPool
from swarmatlas.workers.serial import SerialPool


class ThreadPool:
    """In-process pool: :class:`SerialPool` calls (one numba thread) in a background thread."""

    n_workers = 0

    def __init__(self, threads: int = 1) -> None:
        self.threads = threads
        self._serial = SerialPool(threads=1)
        self._ex = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="swarmatlas")

    def warm(self) -> list[int]:
        return self._serial.warm()

    def submit_evaluate(
        self,
        genomes: np.ndarray,
        seeds: np.ndarray,
        representation: str,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
    ) -> Future[np.ndarray]:
        """Vectors ``(B, D)`` of ``genomes (B, 9)``; bad input raises here, in the caller."""
        g, s = check_batch(genomes, seeds, representation)
        return self._ex.submit(
            self._serial.evaluate, g, s, representation, n_agents=n_agents, steps=steps
        )

    def submit_render(
        self,
        genome: np.ndarray,
        seed: int,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        **kwargs: Any,
    ) -> Future[dict[str, Any]]:
        return self._ex.submit(
            self._serial.render, genome, int(seed), n_agents=n_agents, steps=steps, **kwargs
        )

    def restart(self) -> None:
        self._ex.shutdown(wait=False, cancel_futures=True)
        self._ex = ThreadPoolExecutor(max_workers=self.threads, thread_name_prefix="swarmatlas")

    def close(self) -> None:
        self._ex.shutdown(wait=True, cancel_futures=True)


def make_pool(workers: int) -> ThreadPool | WorkerPool:
    """``workers`` worker processes, or the in-process pool for 0."""
    return ThreadPool() if workers == 0 else WorkerPool(workers)
