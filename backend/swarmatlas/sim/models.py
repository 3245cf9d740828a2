"""Simulate under a capability model: the paper's model on the paper's kernel, others on the
general kernel (:mod:`swarmatlas.sim.general`).

The one entry point, :func:`simulate_model`, takes a :class:`~swarmatlas.capability.CapabilityModel`
and genomes of its layout. The paper's model goes to :func:`~swarmatlas.sim.simulate.simulate_batch`
unchanged (every byte as before); any other model is decoded by the model (controllers per type
and sensor state, counts per type, sensor angles) and run by
:func:`~swarmatlas.sim.general.simulate_general` from the same placements
(:func:`~swarmatlas.sim.simulate.initial_poses_batch`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel, SensorSpec
from swarmatlas.capability.resolve import run_agents
from swarmatlas.defaults import PAPER
from swarmatlas.genome import GenomeError
from swarmatlas.sim.general import simulate_general
from swarmatlas.sim.simulate import (
    SimulationBatch,
    Trajectory,
    check_run_size,
    initial_poses_batch,
    simulate_batch,
)


@dataclass(frozen=True)
class ModelRuns:
    """B runs under one model.

    Attributes:
        model: the capability model they ran under.
        features: ``(B, 5 (M + 1)) float64``: Brown et al.'s 5 features of each type's agents,
            then of the whole swarm (for the paper's model its 15 type-aware features).
        types: ``(B, N) int8`` each agent's type (type 0 first).
        positions: ``(B, steps + 1, N, 2) float32`` or None (``trajectory=False``).
        headings: ``(B, steps + 1, N) float32`` or None.
    """

    model: CapabilityModel
    features: np.ndarray
    types: np.ndarray
    positions: np.ndarray | None
    headings: np.ndarray | None


def sensor_rows(sensors: Sequence[SensorSpec], angles: np.ndarray) -> np.ndarray:
    """``(K, 7) float64`` the general kernel's sensor rows; ``angles (K,)`` each sensor's
    mounting angle (the model's own, or its angle genes')."""
    rows = np.zeros((len(sensors), 7))
    for k, s in enumerate(sensors):
        rows[k] = (
            0.0 if s.kind == "line-of-sight" else 1.0,
            float(angles[k]),
            0.0 if s.half_angle is None else float(s.half_angle),
            float(s.range),
            -1.0 if s.sees is None else float(s.sees),
            float(s.false_positive),
            float(s.false_negative),
        )
    return rows


def _model_sensor_rows(model: CapabilityModel, genomes: np.ndarray) -> np.ndarray:
    """``(B, K, 7)`` one set of sensor rows per run (angle genes differ between genomes)."""
    angles = model.sensor_angles_batch(genomes)
    return (
        np.stack([sensor_rows(model.sensors, a) for a in angles])
        if len(angles)
        else (np.zeros((0, model.n_sensors, 7)))
    )


def _checked_seeds(seeds: Sequence[int] | np.ndarray, b: int) -> np.ndarray:
    s = np.asarray(seeds, dtype=np.int64).reshape(-1)
    if s.shape[0] != b:
        raise GenomeError(f"got {b} genomes but {s.shape[0]} seeds")
    if (s < 0).any():
        raise GenomeError(f"seeds must be non-negative integers, got {int(s[s < 0][0])}")
    return s


def simulate_model_batch(
    genomes: Sequence[Sequence[float] | np.ndarray] | np.ndarray,
    seeds: Sequence[int] | np.ndarray,
    *,
    model: CapabilityModel = PAPER_MODEL,
    n_agents: int | None = None,
    steps: int = PAPER.steps,
    trajectory: bool = False,
    threads: int | None = None,
) -> SimulationBatch:
    """Simulate B (genome, seed) pairs under ``model`` into a :class:`SimulationBatch`.

    What representations and renderers read, for any model: ``aware (B, 5 (M + 1))`` (the
    whole swarm's 5 last), ``counts (B, M)``, ``types (B, N)`` and, with ``trajectory``, one
    :class:`Trajectory` per run (positions, headings, sensor states with bit k = sensor k,
    types). ``batch.model`` is ``model``.

    Args:
        genomes: ``(B, L)`` genomes of the model's layout (validated by the model; an error
            names the genome index and the gene).
        seeds: ``(B,)`` non-negative integer seeds (placements, and sensor noise draws).
        model: the capability model (default: the paper's).
        n_agents: N; for the paper's model any N (default 24, its kernel and layout exactly as
            ``simulate_batch``); any other model fixes its own N (a different value raises
            InvalidInputError on ``n_agents``; see ``capability.resolve.run_agents``).
        steps: ticks per run; trajectory: record every tick; threads: numba threads.
    """
    n = run_agents(model, n_agents)
    if model.is_paper:
        batch = simulate_batch(
            genomes, seeds, n_agents=n, steps=steps, trajectory=trajectory, threads=threads
        )
        return batch if model is PAPER_MODEL else replace(batch, model=model)
    check_run_size(n, steps)
    g = model.validate_genomes(genomes)
    s = _checked_seeds(seeds, g.shape[0])
    counts = model.counts_batch(g) if g.shape[0] else np.zeros((0, model.n_types), np.int64)
    # agents in type order, type 0 first (the paper's order): agent i has type t when
    # counts[:t].sum() <= i < counts[:t + 1].sum()
    ends = np.cumsum(counts, axis=1)
    types = (np.arange(n)[None, :, None] >= ends[:, None, :]).sum(axis=2).astype(np.int8)
    x, y, theta = initial_poses_batch(s, n)
    out = simulate_general(
        np.ascontiguousarray(model.controllers_batch(g))
        if g.shape[0]
        else np.zeros((0, model.n_types, model.n_sensor_states, 2)),
        types,
        x,
        y,
        theta,
        steps=steps,
        sensors=_model_sensor_rows(model, g),
        seeds=s,
        n_types=model.n_types,
        trajectory=trajectory,
        threads=threads,
    )
    trajectories = None
    if trajectory:
        assert out.positions is not None and out.headings is not None and out.sensors is not None
        trajectories = [
            Trajectory(out.positions[b], out.headings[b], out.sensors[b], types[b].copy())
            for b in range(g.shape[0])
        ]
    return SimulationBatch(
        genomes=g,
        seeds=s,
        steps=int(steps),
        n_agents=int(n),
        aware=out.features,
        final_positions=out.final_positions,
        final_headings=out.final_headings,
        final_sensors=out.final_sensors,
        types=types,
        counts=counts,
        trajectories=trajectories,
        model=model,
    )


def simulate_model(
    genomes: Sequence[Sequence[float] | np.ndarray] | np.ndarray,
    seeds: Sequence[int] | np.ndarray,
    *,
    model: CapabilityModel = PAPER_MODEL,
    steps: int = PAPER.steps,
    trajectory: bool = False,
    threads: int | None = None,
) -> ModelRuns:
    """Simulate B (genome, seed) pairs under ``model`` (N = ``model.n_agents``).

    Args:
        genomes: ``(B, L)`` genomes of the model's layout (validated by the model; an error
            names the genome index and the gene).
        seeds: ``(B,)`` non-negative integer seeds (placements, and sensor noise draws).
        model: the capability model (default: the paper's).
        steps: ticks per run; trajectory: record every tick; threads: numba threads.

    The paper's model runs on the paper's kernel: the same bytes as ``simulate_batch``.
    """
    batch = simulate_model_batch(
        genomes, seeds, model=model, steps=steps, trajectory=trajectory, threads=threads
    )
    trajs = batch.trajectories
    return ModelRuns(
        model,
        batch.aware,
        batch.types,
        None if not trajs else np.stack([t.positions for t in trajs]),
        None if not trajs else np.stack([t.headings for t in trajs]),
    )
