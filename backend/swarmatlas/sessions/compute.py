"""The async face of the worker pool: evaluate (behaviour vectors), simulate and render.

Sessions and routes ``await`` these calls; the work runs in the pool's processes (or, for the
in-process pool, in its thread), never on the event loop. Each call says how urgent it is
(:class:`Priority`: interactive, soon, background; see :mod:`swarmatlas.workers.scheduler`),
and work of one level is shared round-robin by ``group`` (a session id, a render key).
Retrying work lost to a dead worker is the pool's job, not this layer's.

A capability model other than the paper's is passed on as ``model=``; for the paper's model no
``model`` argument is passed at all, so its calls are exactly those made before models existed.
"""

from __future__ import annotations

import asyncio
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel
from swarmatlas.genome import ETA_INDEX, agent_counts
from swarmatlas.sessions.renders import RenderJob, render_group
from swarmatlas.workers.base import EvaluationPool
from swarmatlas.workers.scheduler import Priority

__all__ = ["Compute", "Priority", "SimSummary"]


@dataclass(frozen=True)
class SimSummary:
    """The playground's numbers for one run."""

    agnostic: list[float]
    aware: list[float]
    counts: tuple[int, ...]


def model_kwargs(model: CapabilityModel) -> dict[str, CapabilityModel]:
    """``{"model": model}`` for a model other than the paper's, ``{}`` for the paper's."""
    return {} if model.is_paper else {"model": model}


class Compute:
    """Awaitable evaluate / simulate / render on an :class:`EvaluationPool`."""

    def __init__(self, pool: EvaluationPool) -> None:
        self.pool = pool

    @property
    def restarts(self) -> int:
        """Times the pool replaced a dead worker."""
        return int(getattr(self.pool, "restarts", 0))

    async def evaluate(
        self,
        genomes: np.ndarray,
        seeds: np.ndarray,
        *,
        n_agents: int,
        steps: int,
        representation: str,
        priority: Priority = Priority.BACKGROUND,
        group: Hashable = None,
        model: CapabilityModel = PAPER_MODEL,
    ) -> np.ndarray:
        """Behaviour vectors ``(B, D) float64`` of ``genomes (B, L)`` with ``seeds (B,)``."""
        fut = self.pool.submit_evaluate(
            genomes,
            seeds,
            representation,
            n_agents=n_agents,
            steps=steps,
            priority=priority,
            group=group,
            **model_kwargs(model),
        )
        return np.asarray(await asyncio.wrap_future(fut), dtype=np.float64)

    async def simulate(
        self,
        genome: Sequence[float],
        seed: int,
        *,
        n_agents: int,
        steps: int,
        model: CapabilityModel = PAPER_MODEL,
    ) -> SimSummary:
        """One run for a person (interactive): the 5 (M + 1) type-aware features (the last 5
        are the type-agnostic ones) and the ``(M,)`` counts."""
        aware = await self.evaluate(
            np.asarray([genome], dtype=np.float64),
            np.asarray([seed], dtype=np.int64),
            n_agents=n_agents,
            steps=steps,
            representation="handcrafted-aware",
            priority=Priority.INTERACTIVE,
            model=model,
        )
        row = [float(x) for x in aware[0]]
        counts: tuple[int, ...]
        if model.is_paper:
            counts = agent_counts(float(genome[ETA_INDEX]), n_agents)
        else:
            counts = tuple(int(c) for c in model.counts(np.asarray(genome, dtype=np.float64)))
        return SimSummary(agnostic=row[-5:], aware=row, counts=counts)

    async def render(
        self,
        job: RenderJob,
        gif_path: Path,
        png_path: Path,
        *,
        priority: Priority = Priority.INTERACTIVE,
    ) -> None:
        """Write the GIF and PNG of one run to the given paths (in a worker)."""
        fut = self.pool.submit_render(
            np.asarray(job.genome),
            job.seed,
            n_agents=job.n_agents,
            steps=job.steps,
            gif_path=str(gif_path),
            png_path=str(png_path),
            priority=priority,
            group=render_group(job.key),
            **dict(job.settings),
            **model_kwargs(job.model),
        )
        await asyncio.wrap_future(fut)

    def promote(self, group: Hashable, to: Priority = Priority.INTERACTIVE) -> None:
        """A person now waits for ``group``'s queued work: run it at ``to``."""
        promote = getattr(self.pool, "promote", None)
        if promote is not None:
            promote(group, to)

    async def warm(self) -> None:
        await asyncio.to_thread(self.pool.warm)

    def close(self) -> None:
        self.pool.close()
