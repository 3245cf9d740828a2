"""Runs under the imperfections of real robots: sensor noise, per-robot wheel gains, delay.

The paper's kernels (``kernels.run`` and ``kernels.run_batch``) stay untouched and remain the
path of every nominal run; this module is a separate compiled path, chosen at dispatch
(:func:`simulate_perturbed_batch` sends a nominal :class:`Perturbation` to
``simulate.simulate_batch``). It reuses the paper's tick (``kernels.step_ticks``) one tick at a
time: the sensor array handed to a tick is the only thing a tick reads of the sensor, so the
perturbation lives entirely between ticks.

- **Sensor noise**: after each tick, agent i's reading is flipped by a uniform draw
  ``u[t, i]``: a hit is kept when ``u >= false_negative``, a miss becomes a hit when
  ``u < false_positive``. With both rates 0 every reading is kept.
- **Actuation delay** of d ticks: the move of tick t + 1 + d uses the (noisy) reading taken
  after tick t; the first d ticks move as with the sensor off (the initial state).
- **Wheel gains**: each agent's left and right wheel velocities are multiplied by its own
  gains, drawn uniformly in ``[1 - spread, 1 + spread]``. The kernel indexes
  ``controllers[types[i]]``, so each agent gets its own controller row.

All draws come from ``rng.derive_rng(seed, purpose)`` outside the kernel, so the
same (genome, seed, swarm size, steps, perturbation) gives the same bytes, alone or in a batch.
The features are the paper's (``features.add_swarm_features`` over the last 100 ticks).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np
from numba import njit, prange

from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, GenomeError
from swarmatlas.rng import Purpose, derive_rng
from swarmatlas.sim import kernels
from swarmatlas.sim.features import add_swarm_features
from swarmatlas.sim.prefilter import LANES, thresholds
from swarmatlas.sim.simulate import (
    SimulationBatch,
    Trajectory,
    _threads,
    _validated,
    agent_counts_batch,
    check_run_size,
    initial_poses_batch,
    simulate_batch,
)

#: Largest actuation delay in ticks the kernel accepts (its ring buffer is delay + 1 rows).
MAX_DELAY = 1000


@dataclass(frozen=True)
class Perturbation:
    """What differs from the paper's ideal robots in one run.

    Attributes:
        false_positive: probability in [0, 1] that a sensor reading no agent reads a hit.
        false_negative: probability in [0, 1] that a reading a hit reads nothing.
        gain_spread: half-width in [0, 1) of each wheel's gain, uniform in [1 - s, 1 + s].
        delay: actuation delay in ticks, in [0, MAX_DELAY].
    """

    false_positive: float = 0.0
    false_negative: float = 0.0
    gain_spread: float = 0.0
    delay: int = 0

    def __post_init__(self) -> None:
        for name in ("false_positive", "false_negative"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and 0.0 <= value <= 1.0):
                raise GenomeError(f"{name} must be a probability in [0, 1], got {value!r}")
        if not (isinstance(self.gain_spread, int | float) and 0.0 <= self.gain_spread < 1.0):
            raise GenomeError(f"gain_spread must be in [0, 1), got {self.gain_spread!r}")
        if not (isinstance(self.delay, int | np.integer) and 0 <= self.delay <= MAX_DELAY):
            raise GenomeError(f"delay must be an integer in [0, {MAX_DELAY}], got {self.delay!r}")

    @property
    def nominal(self) -> bool:
        """True when nothing is perturbed (the paper's run)."""
        return (
            self.false_positive == 0.0
            and self.false_negative == 0.0
            and self.gain_spread == 0.0
            and self.delay == 0
        )

    @property
    def noisy(self) -> bool:
        return self.false_positive > 0.0 or self.false_negative > 0.0


def wheel_gains(seed: int, n_agents: int, spread: float) -> np.ndarray:
    """``(N, 2) float64`` left and right wheel gains of each agent, uniform in [1 - s, 1 + s]
    (exactly 1.0 when ``spread`` is 0)."""
    if spread == 0.0:
        return np.ones((n_agents, 2))
    rng = derive_rng(seed, Purpose.SIM_WHEEL_GAINS)
    return rng.uniform(1.0 - spread, 1.0 + spread, (n_agents, 2))


def noise_draws(seed: int, n_agents: int, steps: int, noisy: bool) -> np.ndarray:
    """``(steps, N) float64`` uniform draws in [0, 1) of each reading (``(0, N)`` if not noisy);
    row t is the reading taken after tick t + 1."""
    if not noisy:
        return np.zeros((0, n_agents))
    return derive_rng(seed, Purpose.SIM_SENSOR_NOISE).random((steps, n_agents))


def agent_controllers(controllers: np.ndarray, types: np.ndarray, gains: np.ndarray) -> np.ndarray:
    """``(N, 4) float64``: row i = ``controllers[types[i]]`` (``(2, 4)``) with its left wheels
    (columns 0, 2) times ``gains[i, 0]`` and right wheels (1, 3) times ``gains[i, 1]``."""
    rows = controllers[types.astype(np.int64)].copy()
    rows[:, 0::2] *= gains[:, 0:1]
    rows[:, 1::2] *= gains[:, 1:2]
    return rows


@njit(cache=True)
def _read(sensor, noise, t, fp, fn):
    """The noisy reading of each agent after tick t + 1, from the true ``sensor (N,)``."""
    if noise.shape[0] == 0:
        return
    for i in range(sensor.shape[0]):
        u = noise[t, i]
        sensor[i] = (u >= fn) if sensor[i] != 0 else (u < fp)


@njit(cache=True)
def run_perturbed(
    controllers,
    n_a,
    x,
    y,
    theta,
    steps,
    window,
    fp,
    fn,
    noise,
    delay,
    aware,
    traj_pos,
    traj_head,
    traj_sens,
):
    """``kernels.run`` with noisy, delayed readings and one controller row per agent.

    Args:
        controllers: ``(N, 4) float64`` agent i's wheel velocities (gains applied).
        n_a: type-A agents (the first n_a); x, y, theta: ``(N,) float64`` poses, final on return.
        steps, window: as ``kernels.run``; fp, fn: the false positive / negative rates.
        noise: ``(steps, N) float64`` draws in [0, 1), or ``(0, N)`` for exact readings.
        delay: actuation delay in ticks (>= 0).
        aware: ``(15,) float64`` output; traj_*: as ``kernels.run``, traj_sens holding the
            (noisy) readings.

    Returns:
        ``(N,) int64`` the last readings.
    """
    n = x.shape[0]
    rows = np.arange(n)
    state, mirror = kernels.initial_state(controllers, rows, x, y, theta)
    scratch = np.zeros(mirror.shape[1] // LANES + n, dtype=np.int64)
    limits = np.zeros(4, dtype=np.float32)
    prefilter = thresholds(
        x,
        y,
        kernels.CLAMP_HI,
        kernels.COLLISION_REACH,
        kernels.COLLISION_DIST,
        kernels.AGENT_RADIUS,
        limits,
    )
    sensor = np.zeros(n, dtype=np.int64)
    # history[f % (delay + 1)] = the reading after tick f (frame 0: the initial zeros)
    history = np.zeros((delay + 1, n), dtype=np.int64)
    px, py, heading = state[:, kernels.X], state[:, kernels.Y], state[:, kernels.THETA]
    record = traj_pos.shape[0] > 0
    if record:
        kernels._record(traj_pos, traj_head, traj_sens, 0, px, py, heading, sensor)
    aware[:] = 0.0
    first = max(steps - window, 0)
    for t in range(steps):
        if t >= delay:
            sensor[:] = history[(t - delay) % (delay + 1)]
        else:
            sensor[:] = 0
        kernels.step_ticks(state, sensor, mirror, scratch, limits, prefilter, 1)
        _read(sensor, noise, t, fp, fn)
        history[(t + 1) % (delay + 1)] = sensor
        if t >= first:
            add_swarm_features(px, py, state[:, kernels.VEL_X], state[:, kernels.VEL_Y], n_a, aware)
        if record:
            kernels._record(traj_pos, traj_head, traj_sens, t + 1, px, py, heading, sensor)
    counted = steps - first
    if counted > 0:
        for k in range(aware.shape[0]):
            aware[k] /= counted
    x[:] = px
    y[:] = py
    theta[:] = heading
    return sensor


@njit(cache=True, parallel=True, nogil=True)
def run_perturbed_batch(
    controllers,
    n_a,
    x,
    y,
    theta,
    steps,
    window,
    fp,
    fn,
    noise,
    delay,
    aware,
    sensors,
    traj_pos,
    traj_head,
    traj_sens,
):
    """:func:`run_perturbed` over a batch, parallel over simulations.

    Args:
        controllers: ``(B, N, 4)``; n_a ``(B,) int64``; x, y, theta ``(B, N)``; noise
            ``(B, steps, N)`` or ``(B, 0, N)``; aware ``(B, 15)``; sensors ``(B, N) int64``;
            traj_* ``(B, steps + 1, N, ...)`` or ``(B, 0, N, ...)``.
    """
    for b in prange(x.shape[0]):
        sensors[b] = run_perturbed(
            controllers[b],
            n_a[b],
            x[b],
            y[b],
            theta[b],
            steps,
            window,
            fp,
            fn,
            noise[b],
            delay,
            aware[b],
            traj_pos[b],
            traj_head[b],
            traj_sens[b],
        )


def _agent_controllers_batch(
    g: np.ndarray, types: np.ndarray, seeds: np.ndarray, spread: float
) -> np.ndarray:
    """``(B, N, 4)`` per-agent controllers of genomes ``(B, 9)`` with types ``(B, N)``."""
    rows = [
        agent_controllers(
            g[b, :8].reshape(2, 4), types[b], wheel_gains(seeds[b], types.shape[1], spread)
        )
        for b in range(g.shape[0])
    ]
    return np.stack(rows) if rows else np.zeros((0, types.shape[1], 4))


def simulate_perturbed_batch(
    genomes: Sequence[Sequence[float] | np.ndarray] | np.ndarray,
    seeds: Sequence[int] | np.ndarray,
    perturbation: Perturbation,
    *,
    n_agents: int = DEFAULT_AGENTS,
    steps: int = DEFAULT_STEPS,
    trajectory: bool = False,
    threads: int | None = None,
    force: bool = False,
) -> SimulationBatch:
    """``simulate_batch`` of B (genome, seed) pairs under ``perturbation``.

    A nominal perturbation runs the paper's kernel (``simulate.simulate_batch``) unless
    ``force`` (tests use it to check that this path then gives the same bytes). Gains and
    noise are drawn per run from its seed (:func:`wheel_gains`, :func:`noise_draws`).

    Returns:
        a :class:`~swarmatlas.sim.simulate.SimulationBatch` (``trajectories[b].sensors``: the
        readings after noise, before the delay).
    """
    if perturbation.nominal and not force:
        return simulate_batch(
            genomes, seeds, n_agents=n_agents, steps=steps, trajectory=trajectory, threads=threads
        )
    check_run_size(n_agents, steps)
    g = _validated(genomes)
    s = np.asarray(seeds, dtype=np.int64).reshape(-1)
    if s.shape[0] != g.shape[0] or (s < 0).any():
        raise GenomeError(f"need {g.shape[0]} non-negative seeds, got {s.tolist()}")
    batch = g.shape[0]
    counts = agent_counts_batch(g[:, 8], n_agents)
    n_a = np.ascontiguousarray(counts[:, 0])
    types = (np.arange(n_agents)[None, :] >= n_a[:, None]).astype(np.int8)
    controllers = _agent_controllers_batch(g, types, s, perturbation.gain_spread)
    noise = (
        np.stack([noise_draws(s[b], n_agents, steps, perturbation.noisy) for b in range(batch)])
        if batch
        else np.zeros((0, 0, n_agents))
    )
    x, y, theta = initial_poses_batch(s, n_agents)
    frames = steps + 1 if trajectory else 0
    traj_pos = np.zeros((batch, frames, n_agents, 2), dtype=np.float32)
    traj_head = np.zeros((batch, frames, n_agents), dtype=np.float32)
    traj_sens = np.zeros((batch, frames, n_agents), dtype=np.uint8)
    aware = np.zeros((batch, kernels.N_AWARE_FEATURES))
    sensors = np.zeros((batch, n_agents), dtype=np.int64)
    if batch:
        with _threads(threads), numba.parallel_chunksize(1):
            run_perturbed_batch(
                np.ascontiguousarray(controllers),
                n_a,
                x,
                y,
                theta,
                steps,
                kernels.FEATURE_WINDOW,
                float(perturbation.false_positive),
                float(perturbation.false_negative),
                np.ascontiguousarray(noise),
                int(perturbation.delay),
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
