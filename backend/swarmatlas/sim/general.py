"""``simulate_general``: the simulator for any capability model, taking plain arrays.

M behaviour types (1 to 4), any type of each agent, one or two sensors of two kinds (line of
sight at an angle, field-of-view cone) that may see one type only and may lie (false positive /
negative rates drawn from the run's seed), and a spatial grid for larger swarms. The paper's
model (M = 2, one line-of-sight sensor at angle 0 of infinite range seeing every agent, no
noise) gives, bit for bit, the positions, headings and features of ``simulate_batch``; the
paper's own kernel (``kernels.py``) stays its path. See docs/general-simulator.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import MAX_AGENTS, MAX_STEPS
from swarmatlas.sim import general_kernel
from swarmatlas.sim.general_sensors import (
    ANGLE,
    FALSE_NEGATIVE,
    FALSE_POSITIVE,
    HALF_ANGLE,
    KIND,
    N_SENSOR_COLUMNS,
    RANGE,
    SEES,
)
from swarmatlas.sim.kernels import FEATURE_WINDOW, N_FEATURES
from swarmatlas.sim.simulate import _threads

#: Swarms of at least this many agents use the grid for the collision broad phase, and of at
#: least ``RAY_GRID_MIN_AGENTS`` for the sensors too (docs/general-simulator.md: the vectorised
#: all-agent ray scan costs less than the grid walk for every N up to MAX_AGENTS = 200, so by
#: default the walk is not used; ``force_grid`` uses it). Every choice gives the same bits.
GRID_MIN_AGENTS = 128
RAY_GRID_MIN_AGENTS = 400
MAX_TYPES = 4
MAX_SENSORS = 2
#: The starts must lie in the arena: the grid holds every position reachable from there.
START_LO = 0.0
START_HI = 500.0


@dataclass(frozen=True)
class GeneralResult:
    """Outputs of :func:`simulate_general` for B runs of N agents, M types.

    Attributes:
        features: ``(B, 5 (M + 1)) float64``: the 5 features of type 0, ..., type M - 1, then of
            the whole swarm, each the mean of the last min(100, steps) ticks.
        final_positions: ``(B, N, 2) float64``; final_headings: ``(B, N) float64``;
        final_sensors: ``(B, N) uint8`` sensor states (bit k = sensor k).
        positions: ``(B, steps + 1, N, 2) float32`` or None; headings ``(B, steps + 1, N)
            float32`` or None; sensors ``(B, steps + 1, N) uint8`` or None (frame 0 the start,
            frame t after tick t), recorded when ``trajectory=True``.
    """

    features: np.ndarray
    final_positions: np.ndarray
    final_headings: np.ndarray
    final_sensors: np.ndarray
    positions: np.ndarray | None
    headings: np.ndarray | None
    sensors: np.ndarray | None


def _array(name: str, value, dtype, ndim: int) -> np.ndarray:
    try:
        a = np.asarray(value)
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{name} must be a numeric array", field=name) from exc
    if a.ndim != ndim:
        raise InvalidInputError(f"{name} must have {ndim} dimensions, got shape {a.shape}",
                                field=name)  # fmt: skip
    if dtype is np.int64 or dtype is np.int8:
        if a.dtype.kind not in "iu" and not (a.dtype.kind == "f" and np.all(a == np.rint(a))):
            raise InvalidInputError(f"{name} must hold integers", field=name)
    elif a.dtype.kind not in "iuf":
        raise InvalidInputError(f"{name} must be a numeric array", field=name)
    return np.ascontiguousarray(a, dtype=dtype)


def _check_sensors(sensors: np.ndarray, n_types: int) -> None:
    """Check every row of ``(B, K, 7)`` sensors."""
    for b, k in np.ndindex(sensors.shape[:2]):
        row = sensors[b, k]
        problems = []
        if row[KIND] not in (0.0, 1.0):
            problems.append("kind must be 0 (line of sight) or 1 (field of view)")
        if not math.isfinite(row[ANGLE]) or abs(row[ANGLE]) > math.pi:
            problems.append("angle must be in [-pi, pi]")
        if not 0.0 <= row[HALF_ANGLE] <= math.pi:
            problems.append("half_angle must be in [0, pi]")
        if not row[RANGE] > 0.0:
            problems.append("range must be > 0 (inf: unlimited)")
        if row[SEES] != -1.0 and row[SEES] not in range(n_types):
            problems.append(f"sees must be -1 (every agent) or a type in 0..{n_types - 1}")
        for col, label in ((FALSE_POSITIVE, "false_positive"), (FALSE_NEGATIVE, "false_negative")):
            if not 0.0 <= row[col] <= 1.0:
                problems.append(f"{label} must be in [0, 1]")
        if problems:
            where = f"sensors[{k}]" if b == 0 or sensors.shape[0] == 1 else f"sensors[{b}, {k}]"
            raise InvalidInputError(f"{where}: " + "; ".join(problems), field="sensors")


def _batch_sensors(sensors, batch: int) -> np.ndarray:
    """``(B, K, 7)`` sensors from ``(K, 7)`` (every run) or ``(B, K, 7)`` (one set per run)."""
    try:
        a = np.asarray(sensors, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidInputError("sensors must be a numeric array", field="sensors") from exc
    if a.ndim == 2:
        a = np.broadcast_to(a, (batch, *a.shape))
    if (
        a.ndim != 3
        or a.shape[0] != batch
        or not 1 <= a.shape[1] <= MAX_SENSORS
        or a.shape[2] != N_SENSOR_COLUMNS
    ):
        raise InvalidInputError(f"sensors must have shape (K, 7) or (B, K, 7) = ({batch}, K, 7) "
                                f"with K in 1..{MAX_SENSORS}, got {np.shape(sensors)}",
                                field="sensors")  # fmt: skip
    return np.ascontiguousarray(a)


def _validated(controllers, types, x, y, theta, sensors, seeds, n_types, steps):
    if not isinstance(n_types, int | np.integer) or not 1 <= n_types <= MAX_TYPES:
        raise InvalidInputError(f"n_types must be an integer in 1..{MAX_TYPES}", field="n_types")
    if not isinstance(steps, int | np.integer) or not 1 <= steps <= MAX_STEPS:
        raise InvalidInputError(f"steps must be an integer in [1, {MAX_STEPS}]", field="steps")
    c = _array("controllers", controllers, np.float64, 4)
    batch = c.shape[0]
    s = _batch_sensors(sensors, batch)
    _check_sensors(s, int(n_types))
    want = (batch, n_types, 1 << s.shape[1], 2)
    if c.shape != want:
        raise InvalidInputError(f"controllers must have shape (B, M, 2^K, 2) = {want}, got "
                                f"{c.shape}", field="controllers")  # fmt: skip
    if not (np.isfinite(c).all() and (np.abs(c) <= 1.0).all()):
        raise InvalidInputError("controllers must be wheel speeds in [-1, 1]", field="controllers")
    t = _array("types", types, np.int64, 2)
    n = t.shape[1]
    if t.shape[0] != batch or not 2 <= n <= MAX_AGENTS:
        raise InvalidInputError(f"types must have shape (B, N) = ({batch}, N) with N in "
                                f"2..{MAX_AGENTS}, got {t.shape}", field="types")  # fmt: skip
    if t.size and (t.min() < 0 or t.max() >= n_types):
        raise InvalidInputError(f"types must be in 0..{n_types - 1}", field="types")
    poses = []
    for name, v in (("x", x), ("y", y), ("theta", theta)):
        a = _array(name, v, np.float64, 2)
        if a.shape != t.shape:
            raise InvalidInputError(f"{name} must have shape {t.shape}, got {a.shape}", field=name)
        if not np.isfinite(a).all() or (
            name != "theta" and ((a < START_LO).any() or (a > START_HI).any())
        ):
            raise InvalidInputError(f"{name} must be finite" + ("" if name == "theta" else
                                    " and in [0, 500]"), field=name)  # fmt: skip
        poses.append(a.copy())
    sd = _array("seeds", seeds, np.int64, 1)
    if sd.shape[0] != batch or (sd < 0).any():
        raise InvalidInputError(f"seeds must be {batch} non-negative integers", field="seeds")
    return c, t.astype(np.int8), poses, s, sd


def simulate_general(
    controllers: np.ndarray,
    types: np.ndarray,
    x: np.ndarray,
    y: np.ndarray,
    theta: np.ndarray,
    *,
    steps: int,
    sensors: np.ndarray,
    seeds: np.ndarray,
    n_types: int,
    trajectory: bool = False,
    threads: int | None = None,
    force_all_pairs: bool = False,
    force_grid: bool = False,
) -> GeneralResult:
    """Simulate B swarms of N agents of ``n_types`` = M types with K sensors.

    Args:
        controllers: ``(B, M, 2^K, 2) float64`` (left, right) wheel speeds in [-1, 1] per type
            and sensor state s = sum_k bit_k << k (sensor 0 is bit 0).
        types: ``(B, N) int8`` type of each agent, agents in list order (N in 2..MAX_AGENTS).
        x, y, theta: ``(B, N) float64`` initial poses (x, y in [0, 500]; not modified).
        steps: ticks per run; features average the last min(100, steps) ticks.
        sensors: ``(K, 7) float64`` for every run, or ``(B, K, 7)`` one set per run (a model
            whose sensor angle is a gene), K in {1, 2}, rows [kind (0 line of sight, 1 field of
            view), angle, half_angle, range (inf: unlimited), sees (-1: every agent, else that
            type only), false_positive, false_negative] (``general_sensors``).
        seeds: ``(B,) int64`` each run's seed, from which its sensor noise is drawn.
        trajectory: also record every tick. threads: numba threads for this call.
        force_all_pairs: all-pair scans even above ``GRID_MIN_AGENTS``; force_grid: the grid
            for collisions and sensors at any N (the same results; for tests and benchmarks).

    Raises:
        InvalidInputError: a bad shape or value; ``field`` names the argument.
    """
    c, t, (px, py, ph), s, sd = _validated(
        controllers, types, x, y, theta, sensors, seeds, n_types, steps
    )
    batch, n = t.shape
    frames = steps + 1 if trajectory else 0
    traj_pos = np.zeros((batch, frames, n, 2), dtype=np.float32)
    traj_head = np.zeros((batch, frames, n), dtype=np.float32)
    traj_sens = np.zeros((batch, frames, n), dtype=np.uint8)
    features = np.zeros((batch, N_FEATURES * (n_types + 1)))
    states = np.zeros((batch, n), dtype=np.int64)
    if force_all_pairs and force_grid:
        raise InvalidInputError("force_all_pairs and force_grid exclude each other",
                                field="force_grid")  # fmt: skip
    mode = 0 if force_all_pairs or n < GRID_MIN_AGENTS else general_kernel.COLLISION_GRID
    if force_grid or (mode and n >= RAY_GRID_MIN_AGENTS):
        mode = general_kernel.SENSOR_GRID
    if batch:
        with _threads(threads), numba.parallel_chunksize(1):
            general_kernel.run_general_batch(c, t, int(n_types), px, py, ph, sd, s, int(steps),
                                             FEATURE_WINDOW, mode, features, states, traj_pos,
                                             traj_head, traj_sens)  # fmt: skip
    return GeneralResult(
        features=features,
        final_positions=np.stack([px, py], axis=-1),
        final_headings=ph,
        final_sensors=states.astype(np.uint8),
        positions=traj_pos if trajectory else None,
        headings=traj_head if trajectory else None,
        sensors=traj_sens if trajectory else None,
    )
