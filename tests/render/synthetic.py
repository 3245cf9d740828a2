"""Synthetic trajectories for the render tests (no simulator needed)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FakeTrajectory:
    """Plain holder with the ``TrajectoryLike`` attributes."""

    positions: np.ndarray  # (T+1, N, 2) float32
    headings: np.ndarray  # (T+1, N) float32
    sensors: np.ndarray  # (T+1, N) uint8
    types: np.ndarray  # (N,) int8


def circling(
    steps: int = 300, n_agents: int = 12, radius: float = 120.0, n_a: int | None = None
) -> FakeTrajectory:
    """Agents evenly spaced on a circle about (250, 250), all moving clockwise on screen.

    Every second agent's sensor reads 1. The first ``n_a`` agents (default half) are type A.
    """
    n_a = n_agents // 2 if n_a is None else n_a
    t = np.arange(steps + 1, dtype=np.float64)[:, None]
    phase = 2 * np.pi * np.arange(n_agents)[None, :] / n_agents + 0.01 * t
    pos = np.stack([250 + radius * np.cos(phase), 250 + radius * np.sin(phase)], axis=-1)
    headings = phase + np.pi / 2
    sensors = np.zeros((steps + 1, n_agents), dtype=np.uint8)
    sensors[1:, 1::2] = 1
    types = np.array([0] * n_a + [1] * (n_agents - n_a), dtype=np.int8)
    return FakeTrajectory(pos.astype(np.float32), headings.astype(np.float32), sensors, types)


def stationary(steps: int = 300, n_agents: int = 12, seed: int = 0) -> FakeTrajectory:
    """Agents at random fixed places inside the walls, random fixed headings, sensors off."""
    rng = np.random.default_rng(seed)
    xy = rng.uniform(30, 470, size=(n_agents, 2))
    theta = rng.uniform(0, 2 * np.pi, size=n_agents)
    pos = np.broadcast_to(xy, (steps + 1, n_agents, 2)).astype(np.float32)
    headings = np.broadcast_to(theta, (steps + 1, n_agents)).astype(np.float32)
    sensors = np.zeros((steps + 1, n_agents), dtype=np.uint8)
    types = np.array([i % 2 for i in range(n_agents)], dtype=np.int8)
    return FakeTrajectory(pos.copy(), headings.copy(), sensors, types)


def single(
    x: float, y: float, heading: float, *, steps: int = 1, sensor: int = 0, kind: int = 0
) -> FakeTrajectory:
    """One agent standing still at (x, y) with a fixed heading and sensor state."""
    pos = np.full((steps + 1, 1, 2), (x, y), dtype=np.float32)
    headings = np.full((steps + 1, 1), heading, dtype=np.float32)
    sensors = np.full((steps + 1, 1), sensor, dtype=np.uint8)
    return FakeTrajectory(pos, headings, sensors, np.array([kind], dtype=np.int8))
