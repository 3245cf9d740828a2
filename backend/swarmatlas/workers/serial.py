"""``SerialPool``: the worker-pool interface, run in the calling process.

Same tasks as the process pool, but numba's parallel batch uses all cores in this process;
futures come back already resolved. Tests and the CLI's default (``--workers 0``) use it.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from concurrent.futures import Future
from typing import Any

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles
from swarmatlas.sim.simulate import check_run_size
from swarmatlas.workers import tasks
from swarmatlas.workers.base import call_size, check_batch, is_paper, render_model
from swarmatlas.workers.scheduler import Priority


class SerialPool:
    """In-process pool with the :class:`WorkerPool` interface (numba-parallel batches)."""

    def __init__(
        self,
        *,
        n_agents: int = DEFAULT_AGENTS,
        steps: int = DEFAULT_STEPS,
        threads: int | None = None,
        weights: WeightFiles = DEFAULT_WEIGHTS,
    ) -> None:
        check_run_size(n_agents, steps)
        self.n_agents, self.steps, self.threads = n_agents, steps, threads
        self.n_workers = 1
        self.weights = weights

    def warm(self) -> list[int]:
        return [tasks.warm_up()]

    def evaluate(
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
    ) -> np.ndarray:
        """``(B, L), (B,) -> (B, D) float64``; n_agents/steps override the pool's for this call
        (``priority`` and ``group`` are ignored: every call runs at once, here); ``model`` is
        the genomes' capability model."""
        n, t = call_size(self, n_agents, steps, model)
        g, s = check_batch(genomes, seeds, representation, self.weights, model)
        extra = {} if is_paper(model) else {"model": model}
        return tasks.evaluate(
            g, s, representation, n, t, threads=self.threads, weights=self.weights, **extra
        )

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
        n, t = call_size(self, n_agents, steps, model)  # bad input raises here, as with any pool
        g, s = check_batch(genomes, seeds, representation, self.weights, model)
        return _resolved(
            lambda: self.evaluate(g, s, representation, n_agents=n, steps=t, model=model)
        )

    def render(
        self,
        genome: np.ndarray,
        seed: int,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        **kwargs: Any,
    ) -> dict[str, Any]:
        """See :func:`tasks.render`; keyword arguments: gif_path, png_path, size, frame_every."""
        n, t = call_size(self, n_agents, steps, render_model(kwargs))
        return tasks.render(genome, seed, n, t, **kwargs)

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
        return _resolved(
            lambda: self.render(genome, seed, n_agents=n_agents, steps=steps, **kwargs)
        )

    def submit_task(
        self,
        fn: Callable[..., Any],
        *args: Any,
        priority: Priority = Priority.BACKGROUND,
        group: Hashable = None,
        **kwargs: Any,
    ) -> Future[Any]:
        """``fn(*args, **kwargs)`` here and now, as a resolved Future."""
        return _resolved(lambda: fn(*args, **kwargs))

    def close(self) -> None:
        """Nothing to release."""

    def __enter__(self) -> SerialPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _resolved(fn: Callable[[], Any]) -> Future[Any]:
    fut: Future[Any] = Future()
    try:
        fut.set_result(fn())
    except Exception as exc:  # the caller sees it from fut.result(), as with a real pool
        fut.set_exception(exc)
    return fut
