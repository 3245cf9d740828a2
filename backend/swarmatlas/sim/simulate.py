"""Public simulator API: ``simulate`` one (genome, seed) or ``simulate_batch`` many at once.

Batch first: one call simulates B swarms in parallel (numba threads over simulations) and returns
behaviour vectors with no Python work per tick. The same (genome, seed, n_agents, steps) always
gives the same numbers, alone or inside any batch, on any number of threads.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numba
import numpy as np

from swarmatlas.capability.model import PAPER_MODEL, CapabilityModel
from swarmatlas.genome import (
    DEFAULT_AGENTS,
    DEFAULT_STEPS,
    MAX_AGENTS,
    MAX_STEPS,
    GenomeError,
    validate_genomes,
)
from swarmatlas.sim import kernels
from swarmatlas.sim.placement import placements

#: Initial placement: x, y ~ U(5, 495), heading ~ U[0, 2 pi) (decisions table, spec §1.3).
PLACEMENT_LO = 5.0
PLACEMENT_HI = 495.0


@dataclass(frozen=True)
class Trajectory:
    """Every tick of one run.

    Attributes:
        positions: ``(steps + 1, N, 2) float32`` world units, y down; frame 0 is the initial
            placement, frame t the state after tick t.
        headings: ``(steps + 1, N) float32`` radians, never wrapped.
        sensors: ``(steps + 1, N) uint8`` sensor state after that tick (0 at frame 0).
        types: ``(N,) int8`` 0 = type A, 1 = type B (under a capability model: 0..M-1).
    """

    positions: np.ndarray
    headings: np.ndarray
    sensors: np.ndarray
    types: np.ndarray


@dataclass(frozen=True)
class SimulationBatch:
    """Outputs of :func:`simulate_batch` (or ``sim.models.simulate_model_batch``) for B
    simulations of N agents of M types under a capability model.

    Attributes:
        genomes: ``(B, L) float64`` (the paper: L = 9); seeds: ``(B,) int64``; steps, n_agents.
        aware: ``(B, 5 (M + 1)) float64`` type-aware features [type 0 (5), ..., all (5)] (the
            paper: ``(B, 15)`` [A(5), B(5), all(5)]).
        agnostic: ``(B, 5) float64`` whole-swarm features (= ``aware[:, -5:]``).
        final_positions: ``(B, N, 2) float64``; final_headings: ``(B, N) float64``;
        final_sensors: ``(B, N) uint8`` (bit k = sensor k); types: ``(B, N) int8``;
        counts: ``(B, M) int64``.
        trajectories: one :class:`Trajectory` per simulation, or None when not requested.
        model: the capability model they ran under (default: the paper's).
    """

    genomes: np.ndarray
    seeds: np.ndarray
    steps: int
    n_agents: int
    aware: np.ndarray
    final_positions: np.ndarray
    final_headings: np.ndarray
    final_sensors: np.ndarray
    types: np.ndarray
    counts: np.ndarray
    trajectories: list[Trajectory] | None
    model: CapabilityModel = PAPER_MODEL

    @property
    def agnostic(self) -> np.ndarray:
        # the whole swarm's 5 features are always the last 5 (the paper: columns 10-14)
        return self.aware[:, -5:]

    def __len__(self) -> int:
        return int(self.genomes.shape[0])

    def result(self, b: int) -> SimulationResult:
        """The b-th simulation as a :class:`SimulationResult`."""
        return SimulationResult(
            genome=self.genomes[b],
            seed=int(self.seeds[b]),
            steps=self.steps,
            n_agents=self.n_agents,
            aware=self.aware[b],
            final_positions=self.final_positions[b],
            final_headings=self.final_headings[b],
            final_sensors=self.final_sensors[b],
            types=self.types[b],
            counts=tuple(int(c) for c in self.counts[b]),
            trajectory=None if self.trajectories is None else self.trajectories[b],
            model=self.model,
        )


@dataclass(frozen=True)
class SimulationResult:
    """One simulation: the unbatched fields of :class:`SimulationBatch`."""

    genome: np.ndarray
    seed: int
    steps: int
    n_agents: int
    aware: np.ndarray
    final_positions: np.ndarray
    final_headings: np.ndarray
    final_sensors: np.ndarray
    types: np.ndarray
    counts: tuple[int, ...]
    trajectory: Trajectory | None
    model: CapabilityModel = PAPER_MODEL

    @property
    def agnostic(self) -> np.ndarray:
        return self.aware[-5:]


def initial_poses(seed: int, n_agents: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Initial ``(x, y, theta)``, each ``(N,) float64``, from a Generator seeded by ``seed``."""
    rng = np.random.default_rng(int(seed))
    x = rng.uniform(PLACEMENT_LO, PLACEMENT_HI, n_agents)
    y = rng.uniform(PLACEMENT_LO, PLACEMENT_HI, n_agents)
    theta = rng.uniform(0.0, 2.0 * math.pi, n_agents)
    return x, y, theta


def initial_poses_batch(seeds: np.ndarray, n_agents: int) -> tuple[np.ndarray, ...]:
    """:func:`initial_poses` of every seed of ``(B,) int64`` seeds: three ``(B, N) float64``.

    One kernel call (``placement.placements``), the same bits as B calls of
    :func:`initial_poses`, which cost 30 us each in Python (with the JIT off, it makes those calls).
    """
    batch = seeds.shape[0]
    x = np.empty((batch, n_agents))
    y = np.empty((batch, n_agents))
    theta = np.empty((batch, n_agents))
    if numba.config.DISABLE_JIT:  # type: ignore[attr-defined]
        for b in range(batch):
            x[b], y[b], theta[b] = initial_poses(int(seeds[b]), n_agents)
    else:
        placements(seeds, n_agents, PLACEMENT_LO, PLACEMENT_HI, x, y, theta)
    return x, y, theta


def agent_counts_batch(etas: np.ndarray, n_agents: int) -> np.ndarray:
    """``(B, 2) int64`` (n_A, n_B) of :func:`swarmatlas.genome.agent_counts` for ``(B,)`` etas.

    ``np.rint`` rounds half to even like Python's ``round``.
    """
    n_a = np.clip(np.rint(n_agents * etas.astype(np.float64)), 1, n_agents - 1).astype(np.int64)
    return np.stack([n_a, n_agents - n_a], axis=1)


def _validated(genomes) -> np.ndarray:
    """``(B, 9) float64`` genomes; one vectorised check, and the per-genome validation (with its
    messages) only when that check fails or the input is not a plain numeric ``(B, 9)`` array."""
    try:
        g = np.asarray(genomes, dtype=np.float64)
    except (TypeError, ValueError):
        return validate_genomes(genomes)
    if g.ndim == 2 and g.shape[1] == 9 and g.shape[0] > 0:
        v = g[:, :8]
        eta = g[:, 8]
        if (
            np.isfinite(g).all()
            and (v >= -1.0).all()
            and (v <= 1.0).all()
            and (eta > 0.0).all()
            and (eta < 1.0).all()
        ):
            return np.array(g, dtype=np.float64, order="C")
    return validate_genomes(genomes)


def check_run_size(n_agents: int, steps: int) -> None:
    """Raise :class:`GenomeError` unless 2 <= n_agents <= MAX_AGENTS and 1 <= steps <= MAX_STEPS."""
    if not isinstance(n_agents, int | np.integer) or not 2 <= n_agents <= MAX_AGENTS:
        raise GenomeError(f"agents must be an integer in [2, {MAX_AGENTS}], got {n_agents}")
    if not isinstance(steps, int | np.integer) or not 1 <= steps <= MAX_STEPS:
        raise GenomeError(f"steps must be an integer in [1, {MAX_STEPS}], got {steps}")


@contextlib.contextmanager
def _threads(n: int | None) -> Iterator[None]:
    if n is None:
        yield
        return
    previous = numba.get_num_threads()
    limit = int(numba.config.NUMBA_NUM_THREADS)  # type: ignore[attr-defined]
    numba.set_num_threads(max(1, min(int(n), limit)))
    try:
        yield
    finally:
        numba.set_num_threads(previous)


def simulate_batch(
    genomes: Sequence[Sequence[float] | np.ndarray] | np.ndarray,
    seeds: Sequence[int] | np.ndarray,
    *,
    n_agents: int = DEFAULT_AGENTS,
    steps: int = DEFAULT_STEPS,
    trajectory: bool = False,
    threads: int | None = None,
) -> SimulationBatch:
    """Simulate B (genome, seed) pairs in one call.

    Args:
        genomes: ``(B, 9)`` genomes (validated; errors name the genome index and the gene).
        seeds: ``(B,)`` integer seeds of the initial placements.
        n_agents: swarm size N (type A first, n_A = round(N eta) clamped to [1, N - 1]).
        steps: ticks per simulation; features average the last min(100, steps) ticks.
        trajectory: also record every tick (``(steps + 1, N, 2) float32`` positions per run).
        threads: numba threads for this call (default: numba's current setting).
    """
    check_run_size(n_agents, steps)
    g = _validated(genomes)
    s = np.asarray(seeds, dtype=np.int64).reshape(-1)
    if s.shape[0] != g.shape[0]:
        raise GenomeError(f"got {g.shape[0]} genomes but {s.shape[0]} seeds")
    if (s < 0).any():
        raise GenomeError(f"seeds must be non-negative integers, got {int(s[s < 0][0])}")
    batch = g.shape[0]
    controllers = np.ascontiguousarray(g[:, :8].reshape(batch, 2, 4))
    counts = agent_counts_batch(g[:, 8], n_agents)
    n_a = np.ascontiguousarray(counts[:, 0])
    types = (np.arange(n_agents)[None, :] >= n_a[:, None]).astype(np.int8)
    x, y, theta = initial_poses_batch(s, n_agents)
    frames = steps + 1 if trajectory else 0  # 0 frames: the kernel records nothing
    traj_pos = np.zeros((batch, frames, n_agents, 2), dtype=np.float32)
    traj_head = np.zeros((batch, frames, n_agents), dtype=np.float32)
    traj_sens = np.zeros((batch, frames, n_agents), dtype=np.uint8)
    aware = np.zeros((batch, kernels.N_AWARE_FEATURES))
    sensors = np.zeros((batch, n_agents), dtype=np.int64)
    if batch:
        # one simulation at a time handed out as threads free up: collision-heavy genomes take
        # twice as long, and a static split (or chunks of several) leaves a core idle at the end
        with _threads(threads), numba.parallel_chunksize(1):
            kernels.run_batch(
                controllers,
                types,
                n_a,
                x,
                y,
                theta,
                steps,
                kernels.FEATURE_WINDOW,
                aware,
                sensors,
                traj_pos,
                traj_head,
                traj_sens,
            )
    trajectories = None
    if trajectory:
        trajectories = [
            Trajectory(traj_pos[b], traj_head[b], traj_sens[b], types[b].copy())
            for b in range(batch)
        ]
    return SimulationBatch(
        genomes=g,
        seeds=s,
        steps=int(steps),
        n_agents=int(n_agents),
        aware=aware,
        final_positions=np.stack([x, y], axis=-1),
        final_headings=theta,
        final_sensors=sensors.astype(np.uint8),
        types=types,
        counts=counts,
        trajectories=trajectories,
    )


def simulate(
    genome: Sequence[float] | np.ndarray,
    seed: int = 0,
    *,
    n_agents: int = DEFAULT_AGENTS,
    steps: int = DEFAULT_STEPS,
    trajectory: bool = False,
) -> SimulationResult:
    """Simulate one (genome, seed); same numbers as the same pair inside any batch."""
    return simulate_batch(
        [genome], [seed], n_agents=n_agents, steps=steps, trajectory=trajectory, threads=1
    ).result(0)
