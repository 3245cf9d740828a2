"""Trajectory checking: anything with the arrays is accepted, bad input names the field."""

from __future__ import annotations

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from swarmatlas.render import RenderError, TrajectoryLike, check_trajectory
from swarmatlas.render.capture import capture_grey
from swarmatlas.render.gif import render_png
from tests.render.synthetic import circling


def test_any_object_with_the_four_arrays_is_accepted_and_converted() -> None:
    traj = circling(steps=5, n_agents=3)
    loose = SimpleNamespace(
        positions=traj.positions.tolist(),
        headings=traj.headings.astype(np.float64),
        sensors=traj.sensors.astype(bool),
        types=[0, 1, 1],
    )
    assert isinstance(loose, TrajectoryLike)
    arrays = check_trajectory(loose)
    assert arrays.positions.dtype == np.float64 and arrays.positions.shape == (6, 3, 2)
    assert arrays.sensors.dtype == np.uint8 and arrays.types.dtype == np.int8
    np.testing.assert_array_equal(capture_grey(loose), capture_grey(traj))


def _with(**changes: object) -> object:
    return dataclasses.replace(circling(steps=5, n_agents=3), **changes)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("traj", "field"),
    [
        (_with(positions=np.zeros((6, 3))), "positions"),
        (_with(positions=np.zeros((6, 0, 2))), "positions"),
        (_with(positions=np.full((6, 3, 2), np.nan)), "positions"),
        (_with(headings=np.zeros((5, 3))), "headings"),
        (_with(headings=np.full((6, 3), np.inf)), "headings"),
        (_with(sensors=np.full((6, 3), 4)), "sensors"),  # states 0..3 (two sensors)
        (_with(sensors=np.full((6, 3), -1)), "sensors"),
        (_with(sensors=np.zeros((6, 4))), "sensors"),
        (_with(sensors=np.zeros((6, 3), dtype=np.float32)), "sensors"),
        (_with(types=np.array([0, 1, 4])), "types"),  # types A..D are 0..3
        (_with(types=np.array([0, -1, 2])), "types"),
        (_with(types=np.array([0, 1])), "types"),
        (SimpleNamespace(positions=np.zeros((2, 1, 2))), "headings"),
    ],
)
def test_bad_trajectories_raise_an_error_naming_the_field(traj: object, field: str) -> None:
    with pytest.raises(RenderError, match=field):
        check_trajectory(traj)


def test_pictures_for_people_do_not_need_sensors_but_captures_do() -> None:
    traj = circling(steps=5, n_agents=3)
    no_sensors = SimpleNamespace(positions=traj.positions, headings=traj.headings, types=traj.types)
    assert render_png(no_sensors)[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(RenderError, match="sensors"):
        capture_grey(no_sensors)


def test_capture_needs_at_least_one_tick() -> None:
    traj = circling(steps=0, n_agents=3)
    with pytest.raises(RenderError, match="at least one tick"):
        capture_grey(traj)


def test_capability_models_types_and_two_sensor_states_are_accepted() -> None:
    arrays = check_trajectory(_with(types=np.array([0, 2, 3]), sensors=np.full((6, 3), 3)))
    assert arrays.types.tolist() == [0, 2, 3] and int(arrays.sensors.max()) == 3
