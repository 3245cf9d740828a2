"""The async face of the worker pool: simulate, evaluate (behaviour vectors) and render.

Sessions and routes ``await`` these calls; the work runs in the pool's processes (or, for the
in-process pool, in a thread), never on the event loop. A call whose worker died is retried on a
fresh pool, so a killed worker costs time, not a generation.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Callable, Sequence
from concurrent.futures import Future
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from swarmatlas.genome import ETA_INDEX, agent_counts
from swarmatlas.sessions.renders import RenderJob

log = logging.getLogger(__name__)
T = TypeVar("T")


@dataclass(frozen=True)
class SimSummary:
    """The playground's numbers for one run."""

    agnostic: list[float]
    aware: list[float]
    counts: tuple[int, int]


class Compute:
    """Awaitable simulate / evaluate / render on top of a pool object.

    The pool must offer ``submit_evaluate`` and ``submit_render`` returning
    ``concurrent.futures.Future``, ``warm()`` and ``close()``, and may offer ``restart()``
    (called before a retry; see :mod:`swarmatlas.sessions.poolglue`).
    """

    def __init__(self, pool: Any, *, attempts: int = 3) -> None:
        self.pool = pool
        self.attempts = attempts
        self.retries = 0

    async def _run(self, submit: Callable[[], Future[T]], what: str) -> T:
        last: BaseException | None = None
        for attempt in range(self.attempts):
            try:
                return await asyncio.wrap_future(submit())
            except (ValueError, TypeError):
                raise  # bad input: retrying cannot help
            except Exception as exc:  # a dead worker, a broken pool
                last = exc
                self.retries += 1
                log.warning("%s failed on attempt %d (%r); retrying", what, attempt + 1, exc)
                restart = getattr(self.pool, "restart", None)  # a WorkerPool heals itself
                if restart is not None:
                    await asyncio.to_thread(restart)
        assert last is not None
        raise last

    async def evaluate(
        self,
        genomes: np.ndarray,
        seeds: np.ndarray,
        *,
        n_agents: int,
        steps: int,
        representation: str,
    ) -> np.ndarray:
        """Behaviour vectors ``(B, D) float64`` of ``genomes (B, 9)`` with ``seeds (B,)``."""
        out = await self._run(
            lambda: self.pool.submit_evaluate(
                genomes, seeds, n_agents=n_agents, steps=steps, representation=representation
            ),
            "evaluate",
        )
        return np.asarray(out, dtype=np.float64)

    async def simulate(
        self, genome: Sequence[float], seed: int, *, n_agents: int, steps: int
    ) -> SimSummary:
        """The 15 type-aware features (the last 5 are the type-agnostic ones) and the counts."""
        aware = await self.evaluate(
            np.asarray([genome], dtype=np.float64),
            np.asarray([seed], dtype=np.int64),
            n_agents=n_agents,
            steps=steps,
            representation="handcrafted-aware",
        )
        row = [float(x) for x in aware[0]]
        return SimSummary(
            agnostic=row[10:15], aware=row, counts=agent_counts(float(genome[ETA_INDEX]), n_agents)
        )

    async def render(self, job: RenderJob, gif_path: Path, png_path: Path) -> None:
        """Write the GIF and PNG of one run to the given paths (in a worker)."""
        settings = dict(job.settings)
        await self._run(
            lambda: self.pool.submit_render(
                np.asarray(job.genome),
                job.seed,
                n_agents=job.n_agents,
                steps=job.steps,
                gif_path=str(gif_path),
                png_path=str(png_path),
                **settings,
            ),
            "render",
        )

    async def warm(self) -> None:
        await asyncio.to_thread(self.pool.warm)

    def close(self) -> None:
        self.pool.close()
