"""The swarmsim world file: what it holds, read back exactly, deterministic; and the feature
path that measures swarmsim's run (run here on a run of ours). Needs nothing of swarmsim."""

from __future__ import annotations

import json

import numpy as np
import pytest

from swarmatlas.errors import InvalidInputError
from swarmatlas.gallery import find_behaviour
from swarmatlas.genome import GenomeError, agent_counts
from swarmatlas.sim.simulate import initial_poses, simulate
from swarmatlas.swarmsim_export import dump_world, world_config
from swarmatlas.swarmsim_export.compare import trajectory_features
from swarmatlas.swarmsim_export.world import _scalar, unicycle_controller

GENOME = [0.0, 0.5, 0.6, -0.1, 0.3, 0.7, 0.6, 0.0, 8 / 24]  # nested cycles


def test_world_holds_our_agents_types_controllers_and_starting_poses() -> None:
    config = world_config(GENOME, 7, n_agents=24, steps=1200)
    agents = config["agents"]
    n_a, n_b = agent_counts(GENOME[8], 24)
    assert (config["size"], config["time_step"], config["stop_at"]) == ([500.0, 500.0], 1.0, 1199)
    assert [a["team"] for a in agents] == ["A"] * n_a + ["B"] * n_b
    assert [a["name"] for a in agents] == [str(i) for i in range(24)]
    x, y, theta = initial_poses(7, 24)
    assert [a["position"] for a in agents] == [
        [float(p), float(q)] for p, q in zip(x, y, strict=True)
    ]
    assert [a["angle"] for a in agents] == [float(t) for t in theta]
    # speed vl + vr and turn rate (vl - vr) / 10, sensor off then on
    a_off, a_on = (0.0 + 0.5, (0.0 - 0.5) / 10), (0.6 - 0.1, (0.6 + 0.1) / 10)
    b_off, b_on = (0.3 + 0.7, (0.3 - 0.7) / 10), (0.6 + 0.0, (0.6 - 0.0) / 10)
    assert {tuple(a["controller"]["controller"]) for a in agents[:n_a]} == {(*a_off, *a_on)}
    assert {tuple(a["controller"]["controller"]) for a in agents[n_a:]} == {(*b_off, *b_on)}
    assert {a["type"] for a in agents} == {"MazeAgent"}
    assert {json.dumps(a["sensors"]) for a in agents} == {
        '[{"type": "BinaryFOVSensor", "theta": 0.0, "distance": 10000.0}]'
    }


def test_yaml_reads_back_as_the_same_world_to_the_last_bit() -> None:
    yaml = pytest.importorskip("yaml")  # swarmsim's own loader is PyYAML
    config = world_config(find_behaviour("milling").genome, 3, n_agents=30, steps=500)
    assert yaml.safe_load(dump_world(config, "yaml")) == config
    assert json.loads(dump_world(config, "json")) == config


def test_floats_in_exponent_form_stay_floats_for_yaml_1_1() -> None:
    yaml = pytest.importorskip("yaml")
    for value in (1e-05, -2.5e-07, 1e20, 0.1 + 0.2, 5.0):
        assert yaml.safe_load(_scalar(value)) == value


def test_same_run_same_bytes() -> None:
    a = dump_world(world_config(GENOME, 11, n_agents=24, steps=1200))
    b = dump_world(world_config(list(GENOME), 11, n_agents=24, steps=1200))
    assert a == b
    assert a != dump_world(world_config(GENOME, 12, n_agents=24, steps=1200))


def test_controllers_are_the_kernel_speeds_and_turn_rates() -> None:
    g = np.array([-0.7, 0.3, 1.0, 1.0, 0.9, -0.1, -0.3, 0.4, 0.5])
    assert unicycle_controller(g, 0) == [-0.7 + 0.3, (-0.7 - 0.3) / 10, 2.0, 0.0]
    b = [0.9 + -0.1, (0.9 + 0.1) / 10, -0.3 + 0.4, (-0.3 - 0.4) / 10]
    assert unicycle_controller(g, 1) == b


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"genome": GENOME[:8]}, None),
        ({"genome": [*GENOME[:8], 1.0]}, None),
        ({"seed": -1}, "seed"),
        ({"n_agents": 1}, None),
        ({"steps": 0}, None),
    ],
)
def test_bad_runs_are_refused_naming_what_is_wrong(kwargs: dict, field: str | None) -> None:
    args = {"genome": GENOME, "seed": 0, "n_agents": 24, "steps": 100, **kwargs}
    with pytest.raises(InvalidInputError) as err:
        world_config(args.pop("genome"), args.pop("seed"), **args)
    assert err.value.field == field
    name = {"n_agents": "agents", "genome": "gene"}.get(next(iter(kwargs)), next(iter(kwargs)))
    assert name in str(err.value) or isinstance(err.value, GenomeError)


def test_a_format_other_than_yaml_or_json_names_the_field() -> None:
    with pytest.raises(InvalidInputError, match="format must be one of yaml, json") as err:
        dump_world(world_config(GENOME, 0, n_agents=24, steps=10), "xml")
    assert err.value.field == "format"


def test_trajectory_features_of_our_own_run_are_our_features() -> None:
    """The path that measures swarmsim's run gives our kernel's numbers on our run (to the
    float32 rounding of the recorded trajectory)."""
    run = simulate(GENOME, 5, n_agents=24, steps=300, trajectory=True)
    assert run.trajectory is not None
    got = trajectory_features(run.trajectory.positions, run.counts[0])
    np.testing.assert_allclose(got, run.aware, rtol=1e-4, atol=1e-5)
