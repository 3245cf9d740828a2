"""The numba simulator against the naive NumPy version, plus invariants and determinism."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from swarmatlas.gallery import gallery
from swarmatlas.genome import GenomeError, agent_counts, random_genomes
from swarmatlas.sim import kernels
from swarmatlas.sim.simulate import initial_poses, simulate, simulate_batch
from tests.sim.naive import naive_simulate

GALLERY = [b.genome for b in gallery()]


def _kernel_run(genome, x, y, theta, n_a, steps, window=100):
    g = np.asarray(genome, dtype=float)
    n = len(x)
    types = np.array([0] * n_a + [1] * (n - n_a), dtype=np.int8)
    xs, ys, ts = (np.array(a, dtype=float) for a in (x, y, theta))
    aware = np.zeros(15)
    pos = np.zeros((steps + 1, n, 2), dtype=np.float32)
    head = np.zeros((steps + 1, n), dtype=np.float32)
    sens = np.zeros((steps + 1, n), dtype=np.uint8)
    kernels.run(
        g[:8].reshape(2, 4).copy(), types, n_a, xs, ys, ts, steps, window, aware, pos, head, sens
    )
    return aware, np.stack([xs, ys], axis=1), ts, pos


@pytest.mark.parametrize("index", [0, 4, 5, 7, 18, 20])
def test_kernel_matches_naive_numpy_on_gallery_genomes(index):
    genome = GALLERY[index]
    x, y, theta = initial_poses(index, 24)
    n_a, _ = agent_counts(genome[8], 24)
    steps = 160
    aware, final, heads, traj = _kernel_run(genome, x, y, theta, n_a, steps)
    ref_aware, ref_hist, ref_thetas = naive_simulate(genome, x, y, theta, n_a, steps)
    np.testing.assert_allclose(final, ref_hist[-1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(heads, ref_thetas[-1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(traj, ref_hist.astype(np.float32), rtol=0, atol=1e-3)
    np.testing.assert_allclose(aware, ref_aware, rtol=1e-9, atol=1e-12)


def test_kernel_matches_naive_numpy_in_a_crowd_with_many_collisions():
    # 24 agents packed into a 40 x 40 box: every tick runs several collision passes.
    rng = np.random.default_rng(7)
    x = rng.uniform(230, 270, 24)
    y = rng.uniform(230, 270, 24)
    theta = rng.uniform(0, 2 * np.pi, 24)
    genome = [-0.7, -1.0, 1.0, -1.0, 0.4, -0.7, 0.9, -0.5, 8 / 24]  # aggregators
    aware, final, _, traj = _kernel_run(genome, x, y, theta, 8, 120, window=50)
    ref_aware, ref_hist, _ = naive_simulate(genome, x, y, theta, 8, 120, window=50)
    np.testing.assert_allclose(final, ref_hist[-1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(aware, ref_aware, rtol=1e-9, atol=1e-12)
    # the crowd really collides: some pair ends a tick closer than 2r
    d = np.linalg.norm(traj[:, :, None, :] - traj[:, None, :, :], axis=-1)
    d[:, np.arange(24), np.arange(24)] = np.inf
    assert (d < 10).any()


def test_a_single_tick_by_hand():
    # Agent 0 drives right at speed v_l + v_r = 1.5 and turns by (v_l - v_r)/10 = 0.05.
    genome = [1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5]
    x = np.array([100.0, 300.0])
    y = np.array([100.0, 400.0])
    th = np.array([0.0, 0.0])
    _, final, heads, _ = _kernel_run(genome, x, y, th, 1, 1, window=1)
    assert final[0] == pytest.approx([101.5, 100.0])
    assert heads[0] == pytest.approx(0.05)
    assert final[1] == pytest.approx([300.0, 400.0])


def test_walls_clamp_to_20_480_and_sensor_sees_agents_not_walls():
    # Agent 0 faces the left wall and drives into it; agent 1 sits straight ahead of agent 2.
    genome = [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1 / 3]
    x = np.array([21.0, 300.0, 200.0])
    y = np.array([250.0, 100.0, 100.0])
    th = np.array([np.pi, 0.0, 0.0])
    _, final, _, _ = _kernel_run(genome, x, y, th, 1, 5, window=1)
    assert final[0, 0] == 20.0
    assert kernels.sense(2, 200.0, 100.0, 0.0, final[:, 0], final[:, 1]) == 1
    assert kernels.sense(0, 20.0, 250.0, np.pi, final[:, 0], final[:, 1]) == 0


def test_sensor_needs_the_centre_ahead_and_within_the_radius_of_the_ray():
    xs = np.array([0.0, 50.0])
    for dy, expected in [(0.0, 1), (4.99, 1), (5.01, 0), (-4.99, 1)]:
        ys = np.array([0.0, dy])
        assert kernels.sense(0, 0.0, 0.0, 0.0, xs, ys) == expected
    # behind the agent: never seen
    assert kernels.sense(0, 0.0, 0.0, np.pi, xs, np.array([0.0, 0.0])) == 0


def test_positions_stay_finite_and_inside_the_world_and_counts_sum_to_n():
    rng = np.random.default_rng(3)
    genomes = random_genomes(rng, 40)
    for n_agents in (2, 7, 24, 31):
        batch = simulate_batch(
            genomes, np.arange(40), n_agents=n_agents, steps=300, trajectory=True
        )
        assert (batch.counts.sum(axis=1) == n_agents).all()
        assert ((batch.types == 0).sum(axis=1) == batch.counts[:, 0]).all()
        for traj in batch.trajectories:
            assert np.isfinite(traj.positions).all()
            assert (traj.positions >= 0).all() and (traj.positions <= 500).all()
        assert np.isfinite(batch.aware).all()


def test_same_seed_same_numbers_alone_or_in_any_batch_on_any_thread_count():
    rng = np.random.default_rng(11)
    genomes = random_genomes(rng, 16)
    seeds = np.arange(100, 116)
    one = simulate_batch(genomes, seeds, steps=400, threads=1)
    two = simulate_batch(genomes, seeds, steps=400, threads=2)
    rev = simulate_batch(genomes[::-1], seeds[::-1], steps=400)
    assert np.array_equal(one.aware, two.aware)
    assert np.array_equal(one.final_positions, two.final_positions)
    assert np.array_equal(one.aware, rev.aware[::-1])
    alone = simulate(genomes[5], int(seeds[5]), steps=400)
    assert np.array_equal(alone.aware, one.aware[5])
    assert np.array_equal(alone.final_positions, one.final_positions[5])
    other_seed = simulate(genomes[5], 999, steps=400)
    assert not np.array_equal(other_seed.final_positions, alone.final_positions)


def test_one_agent_group_gives_finite_features_with_zero_spread():
    res = simulate([0.2, 0.7, -0.5, -0.1, 0.7, 1.0, 0.4, 0.5, 1 / 24], 0, steps=300)
    assert res.counts == (1, 23)
    assert np.isfinite(res.aware).all()
    # one agent: its own centre of mass, so angular momentum, variance, scatter, rotation are 0
    assert res.aware[1:5].tolist() == [0.0, 0.0, 0.0, 0.0]
    assert res.aware[0] > 0


def test_agnostic_is_the_whole_swarm_block_of_the_aware_vector():
    res = simulate(GALLERY[20], 1, steps=300)
    assert np.array_equal(res.agnostic, res.aware[10:15])


def test_cyclic_pursuit_forms_an_evenly_spread_ring_and_dispersal_spreads_out():
    ring = simulate(GALLERY[20], 0)  # cyclic pursuit
    centre = ring.final_positions.mean(axis=0)
    radii = np.linalg.norm(ring.final_positions - centre, axis=1)
    assert radii.std() < 0.1 * radii.mean()
    assert ring.agnostic[2] < 0.01  # radial variance: tiny for a ring
    dispersal = simulate(GALLERY[19], 0)
    assert dispersal.agnostic[3] > 2 * ring.agnostic[3]  # scatter: spread far wider than a ring


def test_bad_inputs_are_refused_with_a_clear_message():
    with pytest.raises(GenomeError, match="exactly 9 genes"):
        simulate([0.1] * 8, 0)
    with pytest.raises(GenomeError, match="gene 3"):
        simulate([0, 0, 0, 1.5, 0, 0, 0, 0, 0.5], 0)
    with pytest.raises(GenomeError, match="agents"):
        simulate(GALLERY[0], 0, n_agents=1)
    with pytest.raises(GenomeError, match="steps"):
        simulate(GALLERY[0], 0, steps=0)
    with pytest.raises(GenomeError, match="seeds"):
        simulate_batch([GALLERY[0]], [1, 2])


def test_kernels_run_the_same_with_the_jit_disabled():
    code = (
        "import json, numpy as np\n"
        "from swarmatlas.sim.simulate import simulate\n"
        f"r = simulate({GALLERY[5]!r}, 4, steps=60)\n"
        "print(json.dumps({'aware': r.aware.tolist(), 'pos': r.final_positions.tolist()}))\n"
    )
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    out = subprocess.run(
        [sys.executable, "-c", code],
        env=env,
        capture_output=True,
        text=True,
        check=True,
        timeout=300,
    )
    got = json.loads(out.stdout)
    jit = simulate(GALLERY[5], 4, steps=60)
    # the same IEEE operations in the same order, and cos, sin for sincos: the same bits
    np.testing.assert_array_equal(got["aware"], jit.aware)
    np.testing.assert_array_equal(got["pos"], jit.final_positions)
