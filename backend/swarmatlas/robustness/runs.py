"""The runs of a report: one worker task per condition, all its seeds in one batch.

:func:`condition_vectors` is a pure, top-level function (picklable by reference), so the app's
worker pool runs it with ``submit_task`` like any other work; :func:`run_grid` runs the grid on
a pool, or in this process when there is none.
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from concurrent.futures import Future
from typing import Any

import numpy as np

from swarmatlas.representations.base import check_vectors, needs_trajectory
from swarmatlas.representations.registry import get_representation
from swarmatlas.representations.weights import DEFAULT_WEIGHTS, WeightFiles
from swarmatlas.robustness.conditions import Condition, RobustnessRequest
from swarmatlas.sim.perturbed import simulate_perturbed_batch
from swarmatlas.workers.scheduler import Priority


def condition_vectors(
    genome: Sequence[float] | np.ndarray,
    seeds: Sequence[int],
    condition: dict[str, Any],
    steps: int,
    representation: str,
    weights: WeightFiles = DEFAULT_WEIGHTS,
    threads: int | None = None,
) -> np.ndarray:
    """Behaviour vectors ``(S, D) float64`` of ``genome (9,)`` run once per seed ``(S,)``
    under one condition (``Condition.to_json()``): the paper's kernel when it is nominal."""
    cond = Condition(**condition)
    rep = get_representation(representation, weights)
    batch = simulate_perturbed_batch(
        np.repeat(np.asarray(genome, dtype=np.float64)[None, :], len(seeds), axis=0),
        np.asarray(seeds, dtype=np.int64),
        cond.perturbation,
        n_agents=cond.n_agents,
        steps=steps,
        trajectory=needs_trajectory(rep),
        threads=threads,
    )
    return check_vectors(rep, rep.embed(batch), len(seeds))


def submit_grid(
    pool: Any,
    genome: Sequence[float] | np.ndarray,
    request: RobustnessRequest,
    *,
    steps: int,
    representation: str,
    priority: Priority = Priority.SOON,
    group: Hashable = None,
) -> list[Future[np.ndarray]]:
    """One ``pool.submit_task`` per condition, in ``request.conditions`` order."""
    return [
        pool.submit_task(
            condition_vectors,
            [float(x) for x in genome],
            list(request.seeds),
            cond.to_json(),
            steps,
            representation,
            pool.weights,
            1,
            priority=priority,
            group=group,
        )
        for cond in request.conditions
    ]


def run_grid(
    genome: Sequence[float] | np.ndarray,
    request: RobustnessRequest,
    *,
    steps: int,
    representation: str,
    pool: Any = None,
    weights: WeightFiles = DEFAULT_WEIGHTS,
) -> np.ndarray:
    """``(C, S, D)`` vectors of every condition x seed, on ``pool`` or (None) here, all cores."""
    if pool is not None:
        futures = submit_grid(pool, genome, request, steps=steps, representation=representation)
        return np.stack([f.result() for f in futures])
    return np.stack(
        [
            condition_vectors(genome, request.seeds, c.to_json(), steps, representation, weights)
            for c in request.conditions
        ]
    )
