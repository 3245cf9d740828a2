"""A genome's controllers on a real differential-drive robot: (v, omega) per sensor state.

The mapping (stated in ``docs/exports.md``): a controller value ``c`` in [-1, 1] is a normalised
wheel speed (paper §III; reference spec §2.1 uses it as the wheel speed itself); on the robot it
commands the wheel's angular speed ``c * speed_scale`` rad/s, where ``speed_scale`` defaults to
the robot's ``max_wheel_speed`` (so 1.0 is full speed). With wheel radius ``r`` and wheel base
``L`` (distance between the wheels' contact points), the standard kinematics give

    v     = r (w_l + w_r) / 2          m/s, forward
    omega = r (w_r - w_l) / L          rad/s, counter-clockwise positive (y up, ROS REP 103)

A faster left wheel turns the robot to its right (clockwise, omega < 0), as in the simulator,
whose omega = (c_l - c_r) / 10 turns clockwise on its y-down screen. A wheel speed whose size is
above ``max_wheel_speed`` saturates there; one below ``dead_zone`` (but not zero) does not turn
the wheel: each gets a warning on its entry, and ``v, omega`` are what the robot then does.
Limits that cannot realise a controller at all raise :class:`RobotError` naming the field.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import asdict, dataclass, replace

import numpy as np

from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GENE_NAMES, agent_types, validate_genome


class RobotError(InvalidInputError):
    """Robot limits that cannot realise a controller; ``field`` names the limit (HTTP 422)."""


@dataclass(frozen=True)
class Robot:
    """A differential-drive robot: lengths in metres, wheel speeds in rad/s (of the wheel).

    ``speed_scale`` is the wheel speed a controller value of 1.0 commands (None: the robot's
    ``max_wheel_speed``); ``dead_zone``: wheel speeds smaller than this do not turn the wheel.
    """

    wheel_radius: float
    wheel_base: float
    max_wheel_speed: float
    dead_zone: float = 0.0
    speed_scale: float | None = None
    name: str = "custom"

    @property
    def scale(self) -> float:
        return self.max_wheel_speed if self.speed_scale is None else self.speed_scale


#: Illustrative robots (round figures as the makers publish them; check your own robot's
#: datasheet before you rely on them): e-puck (GCtronic/EPFL: 20.5 mm wheels, 53 mm apart,
#: 1000 steps/s = one turn a second), TurtleBot3 Burger (ROBOTIS: 33 mm wheels, 160 mm apart,
#: 0.22 m/s top speed), Thymio II (about 22 mm wheels, 95 mm apart, about 0.2 m/s).
PRESETS: dict[str, Robot] = {
    "e-puck": Robot(0.0205, 0.053, 2 * math.pi, name="e-puck"),
    "turtlebot3-burger": Robot(0.033, 0.160, 0.22 / 0.033, name="turtlebot3-burger"),
    "thymio-ii": Robot(0.022, 0.095, 0.2 / 0.022, name="thymio-ii"),
}


def _positive(field: str, value: float, what: str) -> None:
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise RobotError(f"{field} must be a positive number ({what}), got {value!r}", field=field)


def check_robot(robot: Robot) -> Robot:
    """Check the limits that every controller needs; returns ``robot``.

    Raises:
        RobotError: a non-positive or non-finite wheel radius, wheel base, max wheel speed or
            speed scale, a negative dead zone, or a dead zone at or above the max wheel speed
            (every wheel would stay still).
    """
    _positive("wheel_radius", robot.wheel_radius, "metres")
    _positive("wheel_base", robot.wheel_base, "metres between the wheels")
    _positive("max_wheel_speed", robot.max_wheel_speed, "rad/s of the wheel")
    if robot.speed_scale is not None:
        _positive("speed_scale", robot.speed_scale, "rad/s a controller value of 1 commands")
    dz = robot.dead_zone
    if not (isinstance(dz, int | float) and math.isfinite(dz) and dz >= 0):
        raise RobotError(f"dead_zone must be a number >= 0 (rad/s), got {dz!r}", field="dead_zone")
    if dz >= robot.max_wheel_speed:
        raise RobotError(
            f"dead_zone {dz:g} rad/s is not below max_wheel_speed {robot.max_wheel_speed:g} "
            "rad/s: every wheel would stay still; allowed: 0 <= dead_zone < max_wheel_speed",
            field="dead_zone",
        )
    return robot


def robot_from(preset: str | None = None, **limits: float | None) -> Robot:
    """A :class:`Robot` from a preset name and/or explicit limits (explicit ones win), checked.

    Raises:
        RobotError: an unknown preset (``field="robot"``), a missing limit, or bad limits.
    """
    given = {k: v for k, v in limits.items() if v is not None}
    if preset is not None:
        if preset not in PRESETS:
            raise RobotError(
                f"robot must be one of {', '.join(PRESETS)}, got {preset!r}", field="robot"
            )
        return check_robot(replace(PRESETS[preset], **given))  # type: ignore[arg-type]
    for field in ("wheel_radius", "wheel_base", "max_wheel_speed"):
        if field not in given:
            raise RobotError(
                f"{field} is needed (or a robot preset: {', '.join(PRESETS)})", field=field
            )
    return check_robot(Robot(**given))  # type: ignore[arg-type]


@dataclass(frozen=True)
class ControllerEntry:
    """One type's wheel command for one sensor state, on the robot.

    ``command_*``: the genome's normalised values; ``wheel_*``: commanded wheel speeds (rad/s);
    ``realised_*``: after saturation and the dead zone; ``v`` (m/s) and ``omega`` (rad/s, CCW
    positive) from the realised speeds; ``sim_v`` (px/tick) and ``sim_omega`` (rad/tick,
    clockwise on the y-down screen) as the simulator moves.
    """

    type: str
    sensor: int
    genes: tuple[str, str]
    command_left: float
    command_right: float
    wheel_left: float
    wheel_right: float
    realised_left: float
    realised_right: float
    v: float
    omega: float
    sim_v: float
    sim_omega: float
    warnings: tuple[str, ...]


def _realise(speed: float, robot: Robot, wheel: str) -> tuple[float, str | None]:
    """The wheel speed the robot turns at for a command of ``speed`` rad/s, and why not if not."""
    size = abs(speed)
    if size > robot.max_wheel_speed:
        clipped = math.copysign(robot.max_wheel_speed, speed)
        return clipped, (
            f"{wheel} wheel {speed:+.4g} rad/s is above max_wheel_speed "
            f"{robot.max_wheel_speed:.4g}: saturated to {clipped:+.4g}"
        )
    if 0 < size < robot.dead_zone:
        return 0.0, (
            f"{wheel} wheel {speed:+.4g} rad/s is in the dead zone (below {robot.dead_zone:.4g}):"
            " the wheel does not turn"
        )
    return speed, None


def controller_entries(genome: object, robot: Robot) -> list[ControllerEntry]:
    """Both types' controllers as four entries (A off, A on, B off, B on) on ``robot``.

    Args:
        genome: a 9-gene genome (validated here).
        robot: the robot (checked here).

    Raises:
        GenomeError: an invalid genome. RobotError: limits that cannot realise a controller,
            e.g. a dead zone that stops every wheel a controller moves.
    """
    g = validate_genome(genome)  # type: ignore[arg-type]
    check_robot(robot)
    entries = []
    for t, name in enumerate("AB"):
        entries.extend(_type_entries(g, t, name, robot))
    return entries


def _type_entries(g: np.ndarray, t: int, name: str, robot: Robot) -> list[ControllerEntry]:
    values = g[4 * t : 4 * t + 4]
    wheels = values * robot.scale
    if np.any(wheels != 0) and np.all(np.abs(wheels[wheels != 0]) < robot.dead_zone):
        raise RobotError(
            f"dead_zone {robot.dead_zone:g} rad/s stops every wheel type {name}'s controller "
            f"turns (the fastest is {np.abs(wheels).max():.4g} rad/s): the robot cannot realise "
            f"it; lower dead_zone or raise speed_scale",
            field="dead_zone",
        )
    out = []
    for s in (0, 1):
        cl, cr = float(values[2 * s]), float(values[2 * s + 1])
        left, why_l = _realise(float(wheels[2 * s]), robot, "left")
        right, why_r = _realise(float(wheels[2 * s + 1]), robot, "right")
        r = robot.wheel_radius
        out.append(
            ControllerEntry(
                type=name,
                sensor=s,
                genes=(GENE_NAMES[4 * t + 2 * s], GENE_NAMES[4 * t + 2 * s + 1]),
                command_left=cl,
                command_right=cr,
                wheel_left=float(wheels[2 * s]),
                wheel_right=float(wheels[2 * s + 1]),
                realised_left=left,
                realised_right=right,
                v=r * (left + right) / 2,
                omega=r * (right - left) / robot.wheel_base,
                sim_v=cl + cr,
                sim_omega=(cl - cr) / 10,
                warnings=tuple(w for w in (why_l, why_r) if w is not None),
            )
        )
    return out


CONTROLLER_COLUMNS: tuple[str, ...] = (
    "type",
    "sensor",
    "genes",
    "command_left",
    "command_right",
    "wheel_left",
    "wheel_right",
    "realised_left",
    "realised_right",
    "v",
    "omega",
    "sim_v",
    "sim_omega",
    "warnings",
)


def controllers_csv(entries: list[ControllerEntry]) -> str:
    """The entries as CSV, one row each, columns :data:`CONTROLLER_COLUMNS` (floats as repr;
    ``genes`` joined by ``+``, ``warnings`` by ``; ``)."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(CONTROLLER_COLUMNS)
    for e in entries:
        row = asdict(e)
        row["genes"] = "+".join(e.genes)
        row["warnings"] = "; ".join(e.warnings)
        writer.writerow([row[c] for c in CONTROLLER_COLUMNS])
    return buf.getvalue()


POSE_COLUMNS: tuple[str, ...] = ("agent", "type", "x", "y", "heading")


def start_poses_csv(genome: object, seed: int, n_agents: int) -> str:
    """The starting poses of a run as CSV: ``agent, type, x, y, heading`` per agent.

    x, y are world units (500 x 500 arena, y down, the simulator's frame), heading radians
    (clockwise on the screen from +x), exactly ``sim.simulate.initial_poses(seed, n_agents)``;
    type ``A`` for the first n_A agents (``genome.agent_types``).
    """
    from swarmatlas.sim.simulate import check_run_size, initial_poses

    g = validate_genome(genome)  # type: ignore[arg-type]
    check_run_size(n_agents, 1)
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise InvalidInputError(f"seed must be an integer >= 0, got {seed!r}", field="seed")
    x, y, theta = initial_poses(int(seed), int(n_agents))
    types = agent_types(float(g[8]), int(n_agents))
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(POSE_COLUMNS)
    for i in range(int(n_agents)):
        t = "AB"[int(types[i])]
        writer.writerow([i, t, repr(float(x[i])), repr(float(y[i])), repr(float(theta[i]))])
    return buf.getvalue()
