"""Three gallery behaviours exported and run in swarmsim itself (headless, the paper's 1,200
steps): swarmsim loads the file and runs our agents, types, controllers, sensor and poses.

Skipped only when swarmsim cannot be imported (the test command installs the extra)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.gallery import find_behaviour
from swarmatlas.genome import DEFAULT_AGENTS, DEFAULT_STEPS, agent_counts
from swarmatlas.sim.simulate import initial_poses
from swarmatlas.swarmsim_export import dump_world, world_config
from swarmatlas.swarmsim_export.run import (
    SwarmsimMissingError,
    import_swarmsim,
    open_world,
    run_world,
)
from swarmatlas.swarmsim_export.world import SENSOR_RANGE, unicycle_controller

try:
    import_swarmsim()
    MISSING = ""
except SwarmsimMissingError as exc:
    MISSING = str(exc)

pytestmark = [pytest.mark.slow, pytest.mark.skipif(bool(MISSING), reason=MISSING)]

BEHAVIOURS = ("nested-cycles", "spiral", "segments")


@pytest.mark.parametrize("slug", BEHAVIOURS)
def test_swarmsim_runs_the_exported_world_as_written(slug: str, tmp_path: Path) -> None:
    genome = np.asarray(find_behaviour(slug).genome)
    seed, n = 3, DEFAULT_AGENTS
    path = tmp_path / f"{slug}.yaml"
    path.write_text(dump_world(world_config(genome, seed, n_agents=n, steps=DEFAULT_STEPS)))
    run = run_world(path)

    assert run.steps == DEFAULT_STEPS
    assert run.positions.shape == (DEFAULT_STEPS + 1, n, 2)
    n_a, n_b = agent_counts(genome[8], n)
    assert run.teams == ("A",) * n_a + ("B",) * n_b
    assert run.names == tuple(str(i) for i in range(n))
    assert set(run.agent_types) == {"MazeAgent"}
    assert set(run.sensor_types) == {"BinaryFOVSensor"}
    assert (run.sensor_theta == 0.0).all() and (run.sensor_range == SENSOR_RANGE).all()
    assert (run.radii == 5.0).all() and run.dt == 1.0
    want = [unicycle_controller(genome, 0)] * n_a + [unicycle_controller(genome, 1)] * n_b
    np.testing.assert_array_equal(run.controllers, np.array(want))

    x, y, theta = initial_poses(seed, n)
    np.testing.assert_array_equal(run.positions[0], np.stack([x, y], axis=1))
    np.testing.assert_array_equal(run.headings[0], theta)
    # every sensor starts off, so the first step turns each agent by its type's omega0, exactly
    omega0 = np.array([row[1] for row in want])
    np.testing.assert_array_equal(run.headings[1], theta + omega0)
    # the sensor works (sees agents, not always) and the swarm moved, finitely
    assert 0 < run.sensors.mean() < 1
    assert np.isfinite(run.positions).all()
    assert np.abs(run.positions[-1] - run.positions[0]).max() > 10.0


def test_swarmsim_loads_the_json_form_as_the_same_world(tmp_path: Path) -> None:
    genome = find_behaviour("milling").genome
    config = world_config(genome, 1, n_agents=12, steps=5)
    (tmp_path / "w.json").write_text(dump_world(config, "json"))
    (tmp_path / "w.yaml").write_text(dump_world(config, "yaml"))
    a, b = run_world(tmp_path / "w.json"), run_world(tmp_path / "w.yaml")
    assert a.steps == b.steps == 5
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.controllers, b.controllers)


def test_swarmsim_window_opens_the_world_and_runs_it_to_the_end(tmp_path: Path) -> None:
    """``--open``: swarmsim's own GUI loop (drawn into SDL's dummy video driver here)."""
    assert os.environ.get("SDL_VIDEODRIVER") == "dummy"  # set by import_swarmsim above
    path = tmp_path / "w.yaml"
    path.write_text(
        dump_world(world_config(find_behaviour("spiral").genome, 0, n_agents=24, steps=8))
    )
    assert open_world(path) == 8


def test_the_walls_diagnostic_starts_inside_our_arena_and_keeps_the_file_as_it_is(
    tmp_path: Path,
) -> None:
    path = tmp_path / "w.yaml"
    config = world_config(find_behaviour("dispersal").genome, 2, n_agents=40, steps=5)
    path.write_text(dump_world(config))
    plain, walled = run_world(path), run_world(path, walls=True)
    assert ((walled.positions[0] >= 20.0) & (walled.positions[0] <= 480.0)).all()
    np.testing.assert_array_equal(walled.positions[0], np.clip(plain.positions[0], 20.0, 480.0))
    assert not ((plain.positions[0] >= 20.0) & (plain.positions[0] <= 480.0)).all()
