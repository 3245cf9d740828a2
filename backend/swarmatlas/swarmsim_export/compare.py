"""Our features of any recorded run, so swarmsim's run of a world is measured as ours is.

:func:`trajectory_features` applies the simulator's own feature kernel
(:func:`swarmatlas.sim.features.add_swarm_features`, the one every run of ours uses) to the last
``window`` ticks of recorded positions, the velocity of a tick being its displacement, as in our
kernel. :func:`compare` runs one world both ways (ours, then swarmsim on the exported file) and
returns both 15-feature vectors.
"""

from __future__ import annotations

import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from swarmatlas.sim.features import add_swarm_features
from swarmatlas.sim.kernels import (
    AGENT_RADIUS,
    CLAMP_HI,
    CLAMP_LO,
    FEATURE_WINDOW,
    N_AWARE_FEATURES,
)
from swarmatlas.sim.simulate import simulate
from swarmatlas.swarmsim_export.world import dump_world, world_config

#: Names of the 15 type-aware features, [A(5), B(5), all(5)] as ``SimulationResult.aware``.
FEATURES = ("speed", "angular momentum", "radial variance", "scatter", "group rotation")
AWARE_NAMES = tuple(f"{g} {f}" for g in ("A", "B", "all") for f in FEATURES)


def trajectory_features(
    positions: np.ndarray, n_a: int, window: int = FEATURE_WINDOW
) -> np.ndarray:
    """``(15,) float64`` type-aware features, the mean over the last ``window`` ticks.

    Args:
        positions: ``(steps + 1, N, 2)`` world units, frame 0 the start; type A the first n_a.
        n_a: number of type-A agents.
        window: ticks averaged (ours: the last min(100, steps)).
    """
    pos = np.asarray(positions, dtype=np.float64)
    steps = pos.shape[0] - 1
    first = max(steps - window, 0)
    out = np.zeros(N_AWARE_FEATURES)
    for t in range(first + 1, steps + 1):
        vel = pos[t] - pos[t - 1]
        add_swarm_features(
            np.ascontiguousarray(pos[t, :, 0]),
            np.ascontiguousarray(pos[t, :, 1]),
            np.ascontiguousarray(vel[:, 0]),
            np.ascontiguousarray(vel[:, 1]),
            n_a,
            out,
        )
    return out / max(steps - first, 1)


@dataclass(frozen=True)
class Comparison:
    """One world run by both simulators.

    Attributes:
        ours: ``(15,)`` our run's features (``SimulationResult.aware``).
        swarmsim: ``(15,)`` the same features of swarmsim's run of the exported world.
        escaped: agents of swarmsim's run whose last centre is past where our walls stand
            (outside [15, 485]: the clamp range [20, 480] widened by one radius).
    """

    ours: np.ndarray
    swarmsim: np.ndarray
    escaped: int

    @property
    def agnostic_distance(self) -> float:
        """Euclidean distance of the whole-swarm features (``aware[10:]``)."""
        return float(np.linalg.norm(self.ours[10:] - self.swarmsim[10:]))


def compare(
    genome: Sequence[float] | np.ndarray,
    seed: int,
    *,
    n_agents: int,
    steps: int,
    walls: bool = False,
) -> Comparison:
    """Run ``(genome, seed)`` here and in swarmsim (needs the ``swarmsim`` extra); ``walls``:
    swarmsim with its ``Wall`` added around our arena (``run.add_walls``), beyond the file."""
    from swarmatlas.swarmsim_export.run import run_world

    config = world_config(genome, seed, n_agents=n_agents, steps=steps)
    ours = simulate(genome, seed, n_agents=n_agents, steps=steps)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "world.yaml"
        path.write_text(dump_world(config), encoding="utf-8")
        run = run_world(path, walls=walls)
    n_a = int(config["metadata"]["counts"][0])
    final = run.positions[-1]
    lo, hi = CLAMP_LO - AGENT_RADIUS, CLAMP_HI + AGENT_RADIUS
    escaped = int(np.sum(np.any((final < lo) | (final > hi), axis=1)))
    return Comparison(ours.aware.copy(), trajectory_features(run.positions, n_a), escaped)
