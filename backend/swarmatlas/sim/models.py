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
from dataclasses import dataclass

import numpy as np

from swarmatlas.capability import PAPER_MODEL, CapabilityModel, SensorSpec
from swarmatlas.defaults import PAPER
from swarmatlas.genome import GenomeError
from swarmatlas.sim.general import simulate_general
from swarmatlas.sim.simulate import check_run_size, initial_poses_batch, simulate_batch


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


def simulate_model(
    genomes: Sequence[Sequence[float] | np.ndarray] | np.ndarray,
    seeds: Sequence[int] | np.ndarray,
    *,
    model: CapabilityModel = PAPER_MODEL,
    steps: int = PAPER.steps,
    trajectory: bool = False,
    threads: int | None = None,
) -> ModelRuns:
    """Simulate B (genome, seed) pairs under ``model``.

    Args:
        genomes: ``(B, L)`` genomes of the model's layout (validated by the model; an error
            names the genome index and the gene).
        seeds: ``(B,)`` non-negative integer seeds (placements, and sensor noise draws).
        model: the capability model (default: the paper's).
        steps: ticks per run; trajectory: record every tick; threads: numba threads.

    The paper's model runs on the paper's kernel: the same bytes as ``simulate_batch``.
    """
    n = model.n_agents
    check_run_size(n, steps)
    s = np.asarray(seeds, dtype=np.int64).reshape(-1)
    if model.is_paper:
        batch = simulate_batch(
            genomes, s, n_agents=n, steps=steps, trajectory=trajectory, threads=threads
        )
        trajs = batch.trajectories if batch.trajectories else None
        return ModelRuns(
            model,
            batch.aware,
            batch.types,
            None if trajs is None else np.stack([t.positions for t in trajs]),
            None if trajs is None else np.stack([t.headings for t in trajs]),
        )
    g = model.validate_genomes(genomes)
    if s.shape[0] != g.shape[0]:
        raise GenomeError(f"got {g.shape[0]} genomes but {s.shape[0]} seeds")
    if (s < 0).any():
        raise GenomeError(f"seeds must be non-negative integers, got {int(s[s < 0][0])}")
    b = g.shape[0]
    m = model.n_types
    features = np.zeros((b, 5 * (m + 1)))
    types = np.zeros((b, n), dtype=np.int8)
    for i, row in enumerate(g):
        types[i] = model.types(row)
    positions = np.zeros((b, steps + 1, n, 2), np.float32) if trajectory else None
    headings = np.zeros((b, steps + 1, n), np.float32) if trajectory else None
    if b == 0:
        return ModelRuns(model, features, types, positions, headings)
    controllers = model.controllers_batch(g)
    angles = model.sensor_angles_batch(g)
    x, y, theta = initial_poses_batch(s, n)
    # one kernel call per distinct set of sensor angles (angle genes differ between genomes)
    groups: dict[tuple[float, ...], list[int]] = {}
    for i, a in enumerate(angles):
        groups.setdefault(tuple(float(v) for v in a), []).append(i)
    for key, rows in groups.items():
        idx = np.asarray(rows)
        out = simulate_general(
            np.ascontiguousarray(controllers[idx]),
            np.ascontiguousarray(types[idx]),
            np.ascontiguousarray(x[idx]),
            np.ascontiguousarray(y[idx]),
            np.ascontiguousarray(theta[idx]),
            steps=steps,
            sensors=sensor_rows(model.sensors, np.asarray(key)),
            seeds=s[idx],
            n_types=m,
            trajectory=trajectory,
            threads=threads,
        )
        features[idx] = out.features
        if positions is not None and headings is not None:
            positions[idx] = out.positions
            headings[idx] = out.headings
    return ModelRuns(model, features, types, positions, headings)
