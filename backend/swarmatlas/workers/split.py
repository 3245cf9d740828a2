"""``SplitPool``: one :class:`~swarmatlas.workers.base.EvaluationPool` made of two.

The server's pool when a Dask scheduler is set: work a person waits for right now
(``Priority.INTERACTIVE`` evaluations: a playground simulation) and every render (GIFs and PNGs
are files the server serves, and a GIF someone asked for must not queue behind a cluster's
backlog) run on the *local* pool; evaluations at ``SOON`` and ``BACKGROUND`` (HIL-NS generations
running ahead or awaited, Automated archives) and pure tasks go to the *remote* pool. A session's
work therefore never mixes pools within one call, and the numbers are the same on either side.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from concurrent.futures import Future
from typing import Any

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.workers.base import EvaluationPool, WaitsForSubmitted, is_paper
from swarmatlas.workers.scheduler import Priority


class SplitPool(WaitsForSubmitted):
    """Interactive evaluations and renders on ``local``, everything else on ``remote``."""

    def __init__(self, local: EvaluationPool, remote: EvaluationPool) -> None:
        self.local, self.remote = local, remote
        self.n_agents, self.steps, self.weights = local.n_agents, local.steps, local.weights

    def _for(self, priority: Priority) -> EvaluationPool:
        return self.local if Priority(priority) == Priority.INTERACTIVE else self.remote

    @property
    def restarts(self) -> int:
        return sum(int(getattr(p, "restarts", 0)) for p in (self.local, self.remote))

    def warm(self) -> list[int]:
        return [*self.local.warm(), *self.remote.warm()]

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
        return self._for(priority).submit_evaluate(
            genomes,
            seeds,
            representation,
            n_agents=n_agents,
            steps=steps,
            priority=priority,
            group=group,
            **({} if is_paper(model) else {"model": model}),
        )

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
        return self.local.submit_render(
            genome, seed, n_agents=n_agents, steps=steps, priority=priority, group=group, **kwargs
        )

    def submit_task(
        self,
        fn: Callable[..., Any],
        *args: Any,
        priority: Priority = Priority.BACKGROUND,
        group: Hashable = None,
        **kwargs: Any,
    ) -> Future[Any]:
        return self._for(priority).submit_task(fn, *args, priority=priority, group=group, **kwargs)

    def promote(self, group: Hashable, to: Priority = Priority.INTERACTIVE) -> int:
        """Promote ``group`` on both sides (its work is queued on one of them)."""
        moved = 0
        for pool in (self.local, self.remote):
            promote = getattr(pool, "promote", None)
            if promote is not None:
                moved += int(promote(group, to))
        return moved

    def queued(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for pool in (self.local, self.remote):
            queued = getattr(pool, "queued", None)
            for level, n in (queued() if queued is not None else {}).items():
                out[level] = out.get(level, 0) + int(n)
        return out

    def close(self) -> None:
        try:
            self.local.close()
        finally:
            self.remote.close()

    def __enter__(self) -> SplitPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
