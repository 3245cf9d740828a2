"""What every evaluation pool offers, and the input checks they share."""

from __future__ import annotations

from collections.abc import Callable, Hashable
from concurrent.futures import Future
from typing import Any, Protocol

import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.capability.resolve import run_agents
from swarmatlas.genome import GenomeError, validate_genomes
from swarmatlas.representations.registry import get_representation
from swarmatlas.representations.weights import WeightFiles
from swarmatlas.sim.simulate import check_run_size
from swarmatlas.workers.scheduler import Priority


def is_paper(model: CapabilityModel) -> bool:
    """``model.is_paper``, at once for the paper's own value: the property builds and checks a
    model (about 50 us), which a pool asks several times per call."""
    return model is PAPER_MODEL or model.is_paper


class EvaluationPool(Protocol):
    """What the search, the CLI and the web backend need from a pool.

    ``priority`` and ``group`` say where a call's work queues (interactive first, background
    round-robin by group); a pool without a queue (``SerialPool``) ignores them. Pools retry
    work lost to a dead worker themselves: callers never retry. ``submit_task`` runs one pure,
    importable function in a worker (a sweep's clusterings), queued like an evaluation.
    ``weights`` are the files named representations are built from, in every worker.
    """

    n_agents: int
    steps: int
    weights: WeightFiles

    def warm(self) -> list[int]: ...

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
    ) -> np.ndarray: ...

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
    ) -> Future[np.ndarray]: ...

    def render(
        self,
        genome: np.ndarray,
        seed: int,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        **kwargs: Any,
    ) -> dict[str, Any]: ...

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
    ) -> Future[dict[str, Any]]: ...

    def submit_task(
        self,
        fn: Callable[..., Any],
        *args: Any,
        priority: Priority = Priority.BACKGROUND,
        group: Hashable = None,
        **kwargs: Any,
    ) -> Future[Any]: ...

    def close(self) -> None: ...


class WaitsForSubmitted:
    """``evaluate`` and ``render`` of a pool whose work is submitted: its ``submit_*`` waited for
    (the queued pools, Dask's and the split one share this)."""

    def evaluate(
        self: EvaluationPool,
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
        """:meth:`submit_evaluate`, waiting for the result."""
        return self.submit_evaluate(
            genomes,
            seeds,
            representation,
            n_agents=n_agents,
            steps=steps,
            priority=priority,
            group=group,
            **({} if is_paper(model) else {"model": model}),
        ).result()

    def render(
        self: EvaluationPool,
        genome: np.ndarray,
        seed: int,
        *,
        n_agents: int | None = None,
        steps: int | None = None,
        **kwargs: Any,
    ) -> dict[str, Any]:
        """:meth:`submit_render`, waiting for the result."""
        return self.submit_render(genome, seed, n_agents=n_agents, steps=steps, **kwargs).result()


def call_size(
    pool: Any, n_agents: int | None, steps: int | None, model: CapabilityModel = PAPER_MODEL
) -> tuple[int, int]:
    """Per-call swarm size and run length, defaulting to the pool's; validated. A model other
    than the paper's fixes its own N (an explicit other ``n_agents`` is an InvalidInputError
    on ``n_agents``); the pool's N is the paper's model's."""
    if is_paper(model):
        n = pool.n_agents if n_agents is None else n_agents
    else:
        n = run_agents(model, n_agents)
    t = pool.steps if steps is None else steps
    check_run_size(n, t)
    return int(n), int(t)


def check_batch(
    genomes: np.ndarray,
    seeds: np.ndarray,
    representation: str,
    weights: WeightFiles,
    model: CapabilityModel = PAPER_MODEL,
) -> tuple[np.ndarray, np.ndarray]:
    """Validate in the caller's process, so bad input fails fast with a clear message
    (``representation`` is built from ``weights``, as the workers will; genomes ``(B, L)`` are
    checked by ``model``, whose errors name the genome and the gene)."""
    if is_paper(model):
        get_representation(representation, weights)
    else:  # a representation that does not fit the model: InvalidInputError on representation
        get_representation(representation, weights, model=model)
    g = validate_genomes(genomes) if is_paper(model) else model.validate_genomes(genomes)
    s = np.asarray(seeds)
    if s.shape != (g.shape[0],) or (s.size and not np.issubdtype(s.dtype, np.integer)):
        raise GenomeError(f"need {g.shape[0]} integer seeds, got shape {s.shape} {s.dtype}")
    if s.size and s.min() < 0:
        raise GenomeError("seeds must be non-negative integers")
    return g, s.astype(np.int64)


def rep_dim(representation: str, weights: WeightFiles, model: CapabilityModel = PAPER_MODEL) -> int:
    """The vector length D of ``representation`` under ``model`` (an empty batch's width)."""
    if is_paper(model):
        return get_representation(representation, weights).dim
    return get_representation(representation, weights, model=model).dim


def render_model(kwargs: dict[str, Any]) -> CapabilityModel:
    """The model a render call's keyword arguments name (``model=``; absent or None: the
    paper's), so that its run size is the model's N (``call_size``)."""
    model = kwargs.get("model")
    return PAPER_MODEL if model is None else model
