"""Controllers on a differential-drive robot: hand-checked (v, omega), warnings, errors, CSV."""

from __future__ import annotations

import csv
import io
from dataclasses import replace

import numpy as np
import pytest

from swarmatlas.genome import agent_types
from swarmatlas.sim.robot import (
    CONTROLLER_COLUMNS,
    PRESETS,
    Robot,
    RobotError,
    controller_entries,
    controllers_csv,
    robot_from,
    start_poses_csv,
)
from swarmatlas.sim.simulate import initial_poses

#: A: straight ahead (off), spin in place clockwise (on); B: gentle left arc, reverse-turn left.
GENOME = [1.0, 1.0, 0.5, -0.5, 0.0, 0.2, -1.0, 0.0, 0.5]
ROBOT = Robot(wheel_radius=0.1, wheel_base=0.5, max_wheel_speed=10.0)


def test_entries_match_the_kinematics_by_hand() -> None:
    e = controller_entries(GENOME, ROBOT)
    got = [(x.type, x.sensor, x.v, x.omega) for x in e]
    # wheel speeds = gene * 10 rad/s; v = 0.1 (wl + wr) / 2; omega = 0.1 (wr - wl) / 0.5
    want = [("A", 0, 1.0, 0.0), ("A", 1, 0.0, -2.0), ("B", 0, 0.1, 0.4), ("B", 1, -0.5, 2.0)]
    for (t, s, v, w), (t2, s2, v2, w2) in zip(got, want, strict=True):
        assert (t, s) == (t2, s2)
        assert v == pytest.approx(v2) and w == pytest.approx(w2)
    assert e[2].genes == ("vB_l0", "vB_r0")
    assert (e[3].wheel_left, e[3].wheel_right) == (-10.0, 0.0)
    # the simulator's own units: v = l + r px/tick, omega = (l - r) / 10 rad/tick (clockwise)
    assert (e[1].sim_v, e[1].sim_omega) == (0.0, pytest.approx(0.1))
    assert all(not x.warnings for x in e)


def test_a_wheel_in_the_dead_zone_stops_with_a_warning() -> None:
    e = controller_entries(GENOME, replace(ROBOT, dead_zone=3.0))
    b_off = e[2]  # right wheel 2 rad/s < 3: does not turn
    assert b_off.realised_right == 0.0 and b_off.v == 0.0 and b_off.omega == 0.0
    assert len(b_off.warnings) == 1 and "dead zone" in b_off.warnings[0]
    assert [len(x.warnings) for x in e] == [0, 0, 1, 0]  # a commanded 0 is no warning


def test_a_wheel_above_the_limit_saturates_with_a_warning() -> None:
    e = controller_entries(GENOME, replace(ROBOT, speed_scale=12.0))
    a_off = e[0]
    assert (a_off.wheel_left, a_off.realised_left) == (12.0, 10.0)
    assert a_off.v == pytest.approx(1.0)
    assert len(a_off.warnings) == 2 and all("above max_wheel_speed" in w for w in a_off.warnings)
    assert [len(x.warnings) for x in e] == [2, 0, 0, 1]


@pytest.mark.parametrize(
    ("robot", "field"),
    [
        (replace(ROBOT, wheel_base=0.0), "wheel_base"),
        (replace(ROBOT, wheel_radius=-0.1), "wheel_radius"),
        (replace(ROBOT, max_wheel_speed=float("nan")), "max_wheel_speed"),
        (replace(ROBOT, speed_scale=0.0), "speed_scale"),
        (replace(ROBOT, dead_zone=-1.0), "dead_zone"),
        (replace(ROBOT, dead_zone=10.0), "dead_zone"),  # every wheel would be zero
    ],
)
def test_limits_that_cannot_realise_any_controller_name_the_field(robot: Robot, field: str) -> None:
    with pytest.raises(RobotError) as err:
        controller_entries(GENOME, robot)
    assert err.value.field == field and field in str(err.value)


def test_a_dead_zone_that_stops_every_wheel_of_a_controller_is_an_error() -> None:
    slow = [0.1, 0.0, -0.1, 0.1, 1.0, 1.0, 1.0, 1.0, 0.5]  # type A's wheels all 1 rad/s
    with pytest.raises(RobotError) as err:
        controller_entries(slow, replace(ROBOT, dead_zone=2.0))
    assert err.value.field == "dead_zone" and "type A" in str(err.value)


def test_presets_and_explicit_limits() -> None:
    assert robot_from("e-puck") == PRESETS["e-puck"]
    assert robot_from("e-puck", dead_zone=0.5).dead_zone == 0.5
    with pytest.raises(RobotError) as err:
        robot_from("r2d2")
    assert err.value.field == "robot"
    with pytest.raises(RobotError) as err:
        robot_from(None, wheel_radius=0.1, max_wheel_speed=1.0)
    assert err.value.field == "wheel_base"


def test_controllers_csv_has_the_columns_and_the_numbers() -> None:
    entries = controller_entries(GENOME, replace(ROBOT, dead_zone=3.0))
    rows = list(csv.DictReader(io.StringIO(controllers_csv(entries))))
    assert tuple(rows[0].keys()) == CONTROLLER_COLUMNS
    assert len(rows) == 4
    assert [r["type"] + r["sensor"] for r in rows] == ["A0", "A1", "B0", "B1"]
    assert [float(r["omega"]) for r in rows] == [x.omega for x in entries]
    assert rows[2]["genes"] == "vB_l0+vB_r0" and "dead zone" in rows[2]["warnings"]
    assert rows[0]["warnings"] == ""


def test_start_poses_csv_is_the_simulators_initial_placement() -> None:
    rows = list(csv.DictReader(io.StringIO(start_poses_csv(GENOME, 7, 10))))
    x, y, theta = initial_poses(7, 10)
    assert list(rows[0].keys()) == ["agent", "type", "x", "y", "heading"]
    np.testing.assert_array_equal([float(r["x"]) for r in rows], x)
    np.testing.assert_array_equal([float(r["y"]) for r in rows], y)
    np.testing.assert_array_equal([float(r["heading"]) for r in rows], theta)
    assert [r["type"] for r in rows] == ["AB"[t] for t in agent_types(0.5, 10)]
    assert [int(r["agent"]) for r in rows] == list(range(10))
