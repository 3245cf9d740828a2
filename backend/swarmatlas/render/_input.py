"""What the renderers accept: any object with trajectory arrays, checked into plain numpy arrays."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

#: World geometry shared with the simulator (spec §1.1): 500 x 500, agent radius 5, walls 15..485.
WORLD_SIZE = 500
AGENT_RADIUS = 5
WALL_ORIGIN = 15
WALL_SIZE = 470
#: Highest type index and sensor state a trajectory may hold (capability models: M <= 4 types,
#: K <= 2 sensors, so S = 2**K <= 4 states).
MAX_TYPE = 3
MAX_SENSOR_STATE = 3


@runtime_checkable
class TrajectoryLike(Protocol):
    """Anything carrying a run's arrays, e.g. ``swarmatlas.sim`` ``Trajectory`` or a loaded file.

    Attributes:
        positions: ``(T+1, N, 2)`` float, world units, y down; frame 0 is the initial placement.
        headings: ``(T+1, N)`` float, radians (any winding).
        sensors: ``(T+1, N)`` integer, the sensor state after each tick: 0 or 1 for one sensor,
            0..3 for two (bit k = sensor k, the capability models' state).
        types: ``(N,)`` integer, 0 = type A, 1 = type B, ... up to 3 = type D.
    """

    positions: Any
    headings: Any
    sensors: Any
    types: Any


class RenderError(ValueError):
    """A trajectory the renderers cannot draw; the message names the field and what is allowed."""


@dataclass(frozen=True)
class Arrays:
    """Checked, C-contiguous copies of a trajectory's arrays (shapes as in ``TrajectoryLike``)."""

    positions: np.ndarray  # (T+1, N, 2) float64
    headings: np.ndarray  # (T+1, N) float64
    sensors: np.ndarray  # (T+1, N) uint8
    types: np.ndarray  # (N,) int8


@dataclass(frozen=True)
class RunTrajectory:
    """One run's arrays as a ``TrajectoryLike`` (e.g. run b of ``sim.models.ModelRuns``, which
    records no sensors: the pictures for people do not draw them)."""

    positions: np.ndarray  # (T+1, N, 2)
    headings: np.ndarray  # (T+1, N)
    types: np.ndarray  # (N,)


def _field(traj: object, name: str) -> np.ndarray:
    if not hasattr(traj, name):
        raise RenderError(
            f"trajectory has no '{name}' attribute; expected an object with positions "
            "(T+1, N, 2), headings (T+1, N), sensors (T+1, N) and types (N,)"
        )
    try:
        return np.asarray(getattr(traj, name))
    except (TypeError, ValueError) as exc:
        raise RenderError(f"trajectory.{name} is not a numeric array: {exc}") from None


def _check_range(name: str, arr: np.ndarray, top: int, what: str) -> np.ndarray:
    if arr.dtype.kind not in "biu":
        raise RenderError(f"trajectory.{name} must hold integers 0 to {top}, got dtype {arr.dtype}")
    if arr.size and (arr.min() < 0 or arr.max() > top):
        raise RenderError(
            f"trajectory.{name} must be 0 to {top} ({what}), got values {np.unique(arr)}"
        )
    return arr


def check_trajectory(traj: object, *, need_sensors: bool = True) -> Arrays:
    """Validate ``traj`` (a ``TrajectoryLike``) and return its arrays as ``Arrays``.

    Args:
        traj: the object to read ``positions``, ``headings``, ``sensors``, ``types`` from.
        need_sensors: when False, ``sensors`` may be missing (zeros are used instead).

    Raises:
        RenderError: a missing field, a wrong shape, non-finite values, types not in 0..3 or
            sensor states not in 0..3.
    """
    positions = _field(traj, "positions")
    if positions.ndim != 3 or positions.shape[2] != 2 or positions.shape[0] < 1:
        raise RenderError(
            f"trajectory.positions must have shape (T+1, N, 2) with T+1 >= 1, got {positions.shape}"
        )
    frames, n_agents = positions.shape[0], positions.shape[1]
    if n_agents < 1:
        raise RenderError("trajectory.positions must hold at least one agent, got N = 0")
    if positions.dtype.kind not in "fiu" or not np.all(np.isfinite(positions)):
        raise RenderError("trajectory.positions must be finite real numbers (world units)")

    headings = _field(traj, "headings")
    if headings.shape != (frames, n_agents):
        raise RenderError(
            f"trajectory.headings must have shape (T+1, N) = {(frames, n_agents)} to match "
            f"positions, got {headings.shape}"
        )
    if headings.dtype.kind not in "fiu" or not np.all(np.isfinite(headings)):
        raise RenderError("trajectory.headings must be finite real numbers (radians)")

    if need_sensors or hasattr(traj, "sensors"):
        sensors = _field(traj, "sensors")
        if sensors.shape != (frames, n_agents):
            raise RenderError(
                f"trajectory.sensors must have shape (T+1, N) = {(frames, n_agents)} to match "
                f"positions, got {sensors.shape}"
            )
        _check_range("sensors", sensors, MAX_SENSOR_STATE, "bit k = sensor k on")
    else:
        sensors = np.zeros((frames, n_agents), dtype=np.uint8)

    types = _field(traj, "types")
    if types.shape != (n_agents,):
        raise RenderError(
            f"trajectory.types must have shape (N,) = ({n_agents},) to match positions, "
            f"got {types.shape}"
        )
    _check_range("types", types, MAX_TYPE, "0 = type A, 1 = type B, ..., 3 = type D")

    return Arrays(
        positions=np.ascontiguousarray(positions, dtype=np.float64),
        headings=np.ascontiguousarray(headings, dtype=np.float64),
        sensors=np.ascontiguousarray(sensors, dtype=np.uint8),
        types=np.ascontiguousarray(types, dtype=np.int8),
    )
