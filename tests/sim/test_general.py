"""The general simulator (sim/general.py): the paper's model bit for bit, grid == all pairs,
M types, the sensor kinds, the seeded noise, determinism and the input checks."""

from __future__ import annotations

import math

import numpy as np
import pytest

from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import random_genomes
from swarmatlas.sim import general_kernel, grid
from swarmatlas.sim.general import simulate_general
from swarmatlas.sim.general_sensors import uniform
from swarmatlas.sim.simulate import initial_poses_batch, simulate_batch

INF = math.inf
PAPER_SENSOR = np.array([[0.0, 0.0, 0.0, INF, -1.0, 0.0, 0.0]])
#: Two sensors exercising every option: an angled ray of finite range seeing type 1 only, with
#: noise, and a field of view of finite range.
TWO_SENSORS = np.array(
    [[0.0, 0.4, 0.0, 180.0, 1.0, 0.05, 0.1], [1.0, -0.7, 0.35, 120.0, -1.0, 0.0, 0.0]]
)


def _random_run(rng, batch, n, m, sensors):
    ctrl = rng.integers(-10, 11, (batch, m, 1 << sensors.shape[0], 2)) / 10.0
    types = rng.integers(0, m, (batch, n)).astype(np.int8)
    seeds = rng.integers(0, 2**40, batch)
    x, y, theta = initial_poses_batch(seeds, n)
    return dict(controllers=ctrl, types=types, x=x, y=y, theta=theta, seeds=seeds, n_types=m)


def _run(args, sensors, steps, **kw):
    return simulate_general(**args, steps=steps, sensors=sensors, **kw)


def test_paper_model_is_bit_identical_to_simulate_batch():
    genomes = random_genomes(np.random.default_rng(19), 96)
    seeds = np.arange(1000, 1096)
    ref = simulate_batch(genomes, seeds, trajectory=True)
    x, y, theta = initial_poses_batch(seeds, 24)
    out = simulate_general(
        genomes[:, :8].reshape(-1, 2, 2, 2), ref.types, x, y, theta, steps=1200,
        sensors=PAPER_SENSOR, seeds=seeds, n_types=2, trajectory=True,
    )  # fmt: skip
    assert out.features.shape == (96, 15)
    assert out.features.tobytes() == ref.aware.tobytes()
    assert out.final_positions.tobytes() == ref.final_positions.tobytes()
    assert out.final_headings.tobytes() == ref.final_headings.tobytes()
    assert (out.final_sensors == ref.final_sensors).all()
    assert out.positions is not None and out.headings is not None and out.sensors is not None
    for b, tr in enumerate(ref.trajectories or []):
        assert out.positions[b].tobytes() == tr.positions.tobytes()
        assert out.headings[b].tobytes() == tr.headings.tobytes()
        assert (out.sensors[b] == tr.sensors).all()


def test_paper_model_is_bit_identical_in_a_crowd_and_with_the_grid():
    # 24 agents packed in a 40 x 40 box collide on every tick; the grid must agree there too
    genomes = random_genomes(np.random.default_rng(5), 16)
    seeds = np.arange(16)
    ref = simulate_batch(genomes, seeds, steps=300)
    x, y, theta = initial_poses_batch(seeds, 24)
    for force in ({"force_all_pairs": True}, {"force_grid": True}):
        out = simulate_general(
            genomes[:, :8].reshape(-1, 2, 2, 2), ref.types, x, y, theta, steps=300,
            sensors=PAPER_SENSOR, seeds=seeds, n_types=2, **force,
        )  # fmt: skip
        assert out.features.tobytes() == ref.aware.tobytes()
        assert out.final_positions.tobytes() == ref.final_positions.tobytes()


@pytest.mark.parametrize("n", [48, 96, 192])
@pytest.mark.parametrize("m", [2, 3])
@pytest.mark.parametrize("sensors", [PAPER_SENSOR, TWO_SENSORS], ids=["paper", "two"])
def test_grid_and_all_pairs_give_identical_trajectories(n, m, sensors):
    args = _random_run(np.random.default_rng(n + m), 4, n, m, sensors)
    grid = _run(args, sensors, 400, trajectory=True, force_grid=True)
    pairs = _run(args, sensors, 400, trajectory=True, force_all_pairs=True)
    default = _run(args, sensors, 400, trajectory=True)  # from 128 agents: the collision grid
    assert default.positions.tobytes() == pairs.positions.tobytes()  # type: ignore[union-attr]
    assert grid.positions is not None and pairs.positions is not None
    assert grid.positions.tobytes() == pairs.positions.tobytes()
    assert grid.headings.tobytes() == pairs.headings.tobytes()  # type: ignore[union-attr]
    assert grid.sensors.tobytes() == pairs.sensors.tobytes()  # type: ignore[union-attr]
    assert grid.features.tobytes() == pairs.features.tobytes()
    assert pairs.sensors.mean() > 0  # type: ignore[union-attr]  # the sensors did fire


def test_one_type_and_four_types():
    one = _run(_random_run(np.random.default_rng(1), 3, 24, 1, PAPER_SENSOR), PAPER_SENSOR, 200)
    assert one.features.shape == (3, 10)
    # one type: its group is the whole swarm
    assert one.features[:, :5].tobytes() == one.features[:, 5:].tobytes()
    args = _random_run(np.random.default_rng(2), 3, 24, 4, PAPER_SENSOR)
    args["types"][0] = np.arange(24) % 3  # run 0 has no agent of type 3
    four = _run(args, PAPER_SENSOR, 200)
    assert four.features.shape == (3, 25)
    assert (four.features[0, 15:20] == 0.0).all() and (four.features[1:, 15:20] != 0.0).any()


def _two_agents(sensor_row, heading=0.0):
    """Two still agents: agent 0 at (100, 100) heading ``heading``, agent 1 at (100, 200)."""
    return simulate_general(
        np.zeros((1, 1, 2, 2)), np.zeros((1, 2), np.int8), np.array([[100.0, 100.0]]),
        np.array([[100.0, 200.0]]), np.array([[heading, math.pi]]), steps=1,
        sensors=np.array([sensor_row]), seeds=np.array([0]), n_types=1,
    ).final_sensors[0, 0]  # fmt: skip


def test_by_hand_the_mounting_angle_turns_the_ray_y_down():
    # y is down: heading 0 looks along +x, +pi/2 looks at larger y, where agent 1 is
    assert _two_agents([0, math.pi / 2, 0, INF, -1, 0, 0]) == 1
    assert _two_agents([0, 0.0, 0, INF, -1, 0, 0]) == 0
    assert _two_agents([0, -math.pi / 2, 0, INF, -1, 0, 0]) == 0
    assert _two_agents([0, 0.0, 0, INF, -1, 0, 0], heading=math.pi / 2) == 1
    # range: the centre 100 ahead is seen from range 100 on, not at 99
    assert _two_agents([0, math.pi / 2, 0, 100.0, -1, 0, 0]) == 1
    assert _two_agents([0, math.pi / 2, 0, 99.0, -1, 0, 0]) == 0


def test_by_hand_field_of_view_edge_is_the_disc_touching_the_cone():
    # agent 1 sits at 90 degrees from heading 0, 100 away: its disc spans asin(5/100) either
    # side, so a cone sees it from half-angle pi/2 - asin(0.05) on, and not just below
    edge = math.pi / 2 - math.asin(0.05)
    assert _two_agents([1, 0.0, edge + 1e-9, INF, -1, 0, 0]) == 1
    assert _two_agents([1, 0.0, edge - 1e-9, INF, -1, 0, 0]) == 0
    assert _two_agents([1, 0.0, edge + 1e-9, 95.0, -1, 0, 0]) == 1  # disc reaches 95
    assert _two_agents([1, 0.0, edge + 1e-9, 94.0, -1, 0, 0]) == 0


def test_a_tiny_field_of_view_is_the_line_of_sight_and_a_full_one_always_fires():
    args = _random_run(np.random.default_rng(3), 4, 24, 2, PAPER_SENSOR)
    ray = _run(args, PAPER_SENSOR, 300, trajectory=True)
    tiny = _run(args, np.array([[1.0, 0.0, 1e-300, INF, -1.0, 0.0, 0.0]]), 300, trajectory=True)
    # the cone of half-angle ~0 is the ray, except that it also sees a disc that covers the
    # apex from behind; these swarms never overlap that much, so every reading agrees
    assert tiny.sensors.tobytes() == ray.sensors.tobytes()  # type: ignore[union-attr]
    full = _run(args, np.array([[1.0, 0.0, math.pi, INF, -1.0, 0.0, 0.0]]), 300, trajectory=True)
    assert (full.sensors[:, 1:] == 1).all()  # type: ignore[index]


def test_a_sensor_seeing_an_absent_type_never_fires_and_a_present_one_does():
    args = _random_run(np.random.default_rng(4), 4, 24, 2, PAPER_SENSOR)
    args["types"][:] = 0
    for kind in (0.0, 1.0):
        absent = np.array([[kind, 0.0, 0.5, INF, 1.0, 0.0, 0.0]])
        assert (_run(args, absent, 300, trajectory=True).sensors == 0).all()  # type: ignore[union-attr]
        present = np.array([[kind, 0.0, 0.5, INF, 0.0, 0.0, 0.0]])
        assert _run(args, present, 300, trajectory=True).sensors.any()  # type: ignore[union-attr]


def test_false_negative_one_never_fires_false_positive_one_always_fires():
    args = _random_run(np.random.default_rng(5), 4, 24, 2, PAPER_SENSOR)
    never = _run(args, np.array([[0, 0, 0, INF, -1, 0.0, 1.0]]), 300, trajectory=True)
    assert (never.sensors == 0).all()  # type: ignore[union-attr]
    always = _run(args, np.array([[0, 0, 0, INF, -1, 1.0, 0.0]]), 300, trajectory=True)
    assert (always.sensors[:, 1:] == 1).all()  # type: ignore[index]


def test_false_positive_rate_is_its_share_of_readings():
    args = _random_run(np.random.default_rng(6), 8, 48, 2, PAPER_SENSOR)
    args["types"][:] = 0
    out = _run(args, np.array([[0, 0, 0, INF, 1, 0.3, 0.0]]), 500, trajectory=True)
    share = out.sensors[:, 1:].mean()  # type: ignore[index]  # 192,000 readings
    assert abs(share - 0.3) < 0.01


def test_two_equal_sensors_give_states_zero_and_three_and_bit_zero_is_sensor_zero():
    args = _random_run(np.random.default_rng(7), 4, 24, 2, TWO_SENSORS)
    both = _run(args, np.array([PAPER_SENSOR[0], PAPER_SENSOR[0]]), 300, trajectory=True)
    assert set(np.unique(both.sensors)) == {0, 3}  # type: ignore[arg-type]
    # sensor 1 never fires: states 0 and 1 only, and the run is the one-sensor run
    blind = np.array([PAPER_SENSOR[0], [0, 0, 0, INF, -1, 0, 1.0]])
    two = _run(args, blind, 300, trajectory=True)
    one_args = dict(args, controllers=args["controllers"][:, :, :2])
    one = _run(one_args, PAPER_SENSOR, 300, trajectory=True)
    assert two.positions.tobytes() == one.positions.tobytes()  # type: ignore[union-attr]


def test_same_seeds_same_bytes_in_any_batch_order_and_thread_count():
    args = _random_run(np.random.default_rng(8), 8, 48, 3, TWO_SENSORS)
    a = _run(args, TWO_SENSORS, 300, threads=1)
    order = np.arange(8)[::-1].copy()
    shuffled = {k: (v[order] if isinstance(v, np.ndarray) else v) for k, v in args.items()}
    b = _run(shuffled, TWO_SENSORS, 300, threads=2)
    assert a.features.tobytes() == b.features[order].tobytes()
    assert a.final_positions.tobytes() == b.final_positions[order].tobytes()
    single = {k: (v[3:4] if isinstance(v, np.ndarray) else v) for k, v in args.items()}
    assert _run(single, TWO_SENSORS, 300).features.tobytes() == a.features[3:4].tobytes()
    other = dict(args, seeds=args["seeds"] + 1)  # the noise follows the seed
    assert _run(other, TWO_SENSORS, 300).features.tobytes() != a.features.tobytes()


BAD = [
    ("controllers", np.zeros((2, 2, 3, 2))),
    ("controllers", np.full((2, 2, 2, 2), 1.5)),
    ("types", np.zeros((2, 5), np.int8) + 2),
    ("types", np.zeros((3, 5), np.int8)),
    ("x", np.zeros((2, 4))),
    ("y", np.full((2, 5), 600.0)),
    ("theta", np.full((2, 5), np.nan)),
    ("sensors", np.zeros((3, 7))),
    ("sensors", np.zeros((3, 1, 7))),  # (B, K, 7) with the wrong B
    ("sensors", np.array([PAPER_SENSOR, [[0.0, 0, 0, INF, -1, 0, 2.0]]])),  # run 1's is bad
    ("sensors", np.array([[2.0, 0, 0, INF, -1, 0, 0]])),
    ("sensors", np.array([[0.0, 0, 0, INF, 5, 0, 0]])),
    ("sensors", np.array([[0.0, 0, 0, INF, -1, 1.5, 0]])),
    ("sensors", np.array([[1.0, 0, 4.0, INF, -1, 0, 0]])),
    ("sensors", np.array([[0.0, 0, 0, 0.0, -1, 0, 0]])),
    ("seeds", np.array([1])),
    ("n_types", 5),
    ("steps", 0),
]


@pytest.mark.parametrize(("name", "value"), BAD, ids=[f"{n}-{i}" for i, (n, _) in enumerate(BAD)])
def test_bad_input_names_the_argument(name, value):
    kw = dict(
        controllers=np.zeros((2, 2, 2, 2)), types=np.zeros((2, 5), np.int8),
        x=np.full((2, 5), 100.0), y=np.full((2, 5), 100.0), theta=np.zeros((2, 5)),
        steps=3, sensors=PAPER_SENSOR, seeds=np.array([1, 2]), n_types=2,
    )  # fmt: skip
    simulate_general(**kw)  # the good call runs
    kw[name] = value
    with pytest.raises(InvalidInputError) as err:
        simulate_general(**kw)
    assert err.value.field == name and name in str(err.value)


def test_by_hand_grid_lookups_equal_the_all_pair_scans():
    # clumps and spread agents, rays in every direction (axis-aligned ones included), from
    # inside and outside the arena, of finite and infinite range
    rng = np.random.default_rng(9)
    n = 60
    x = np.concatenate([rng.uniform(-80, 580, n // 2), rng.normal(250, 15, n // 2)])
    y = np.concatenate([rng.uniform(-80, 580, n // 2), rng.normal(250, 15, n // 2)])
    types = rng.integers(0, 2, n).astype(np.int8)
    head, nxt, where = grid.new_grid(n)
    for j in range(n):
        grid.place(head, nxt, where, j, x[j], y[j])
    cand = np.empty(n, dtype=np.int64)
    occ = np.zeros(4, dtype=np.int64)
    general_kernel._occupied(x, y, occ)
    assert list(occ) == [grid.cell_index(v) for v in (x.min(), x.max(), y.min(), y.max())]
    hits = 0
    for trial in range(400):
        i = int(rng.integers(n))
        angle = trial * math.pi / 4 if trial < 8 else rng.uniform(-math.pi, math.pi)
        cx, cy = math.cos(angle), math.sin(angle)
        reach = INF if trial % 2 else rng.uniform(5, 300)
        sees = int(rng.integers(-1, 2))
        want = general_kernel._ray_pairs(i, x[i], y[i], cx, cy, reach, sees, x, y, types)
        got = general_kernel._ray_grid(
            i, x[i], y[i], cx, cy, reach, sees, x, y, types, head, nxt, occ
        )
        assert got == want
        half = rng.uniform(0, 1)
        args = (i, x[i], y[i], cx, cy, half, reach, sees, x, y, types)
        assert general_kernel._fov_grid(*args, head, nxt) == general_kernel._fov_pairs(*args)
        hits += want
        k = grid.box_candidates(head, nxt, i, x[i], y[i], x, y, 20.0, cand)
        near = [j for j in range(n) if j != i and abs(y[j] - y[i]) < 20 and abs(x[j] - x[i]) < 20]
        assert list(cand[:k]) == near
    assert 50 < hits < 350  # both outcomes were tested


def test_by_hand_noise_draws_are_uniform_and_depend_on_every_counter():
    draws = np.array([uniform(7, a, t, k) for a in range(10) for t in range(50) for k in range(2)])
    assert ((draws >= 0) & (draws < 1)).all() and abs(draws.mean() - 0.5) < 0.03
    assert len(set(draws.tolist())) == draws.size
    assert uniform(7, 1, 2, 0) == uniform(7, 1, 2, 0) != uniform(8, 1, 2, 0)


def test_one_sensor_set_per_run_is_each_run_alone():
    # a model whose sensor angle is a gene: each run of the batch its own angle
    args = _random_run(np.random.default_rng(10), 3, 24, 2, PAPER_SENSOR)
    per_run = np.array([[[0.0, a, 0.0, INF, -1.0, 0.0, 0.0]] for a in (0.0, 0.5, -1.2)])
    batch = _run(args, per_run, 200)
    for b in range(3):
        alone = {k: (v[b : b + 1] if isinstance(v, np.ndarray) else v) for k, v in args.items()}
        one = _run(alone, per_run[b], 200)
        assert one.features.tobytes() == batch.features[b : b + 1].tobytes()
    assert batch.features[1].tobytes() != _run(args, PAPER_SENSOR, 200).features[1].tobytes()
