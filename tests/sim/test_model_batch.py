"""``simulate_model_batch``: a SimulationBatch for any capability model (what representations,
renderers and the workers read), the paper's model exactly ``simulate_batch``."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from swarmatlas.capability import PAPER_MODEL, get_model
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GenomeError, random_genomes
from swarmatlas.sim.models import simulate_model, simulate_model_batch
from swarmatlas.sim.simulate import simulate_batch

STEPS = 30


def _genomes(name: str, n: int = 3, seed: int = 0) -> np.ndarray:
    return get_model(name).random_genomes(np.random.default_rng(seed), n)


@pytest.mark.parametrize("n_agents", [None, 10])
def test_the_paper_model_is_simulate_batch_field_for_field(n_agents) -> None:
    g = random_genomes(np.random.default_rng(4), 3)
    got = simulate_model_batch(g, [1, 2, 3], n_agents=n_agents, steps=STEPS, trajectory=True)
    want = simulate_batch(g, [1, 2, 3], n_agents=n_agents or 24, steps=STEPS, trajectory=True)
    assert got.model is PAPER_MODEL and want.model is PAPER_MODEL
    for f in dataclasses.fields(want):
        a, b = getattr(got, f.name), getattr(want, f.name)
        if f.name == "trajectories":
            for ta, tb in zip(a, b, strict=True):
                assert all(np.array_equal(getattr(ta, k), getattr(tb, k)) for k in vars(tb))
        elif isinstance(b, np.ndarray):
            assert a.dtype == b.dtype and np.array_equal(a, b), f.name
        else:
            assert a == b, f.name
    assert np.array_equal(got.agnostic, want.aware[:, 10:15])


@pytest.mark.parametrize("name", ["homogeneous", "three-types", "four-types", "two-sensor"])
def test_other_models_give_features_counts_types_and_trajectories_of_their_layout(name) -> None:
    model = get_model(name)
    g = _genomes(name)
    batch = simulate_model_batch(g, [5, 6, 7], model=model, steps=STEPS, trajectory=True)
    m, n = model.n_types, model.n_agents
    assert batch.model == model and batch.n_agents == n and batch.genomes.shape == (3, len(g[0]))
    assert batch.aware.shape == (3, 5 * (m + 1))
    assert np.array_equal(batch.agnostic, batch.aware[:, -5:])
    assert batch.counts.shape == (3, m) and (batch.counts.sum(axis=1) == n).all()
    for b in range(3):
        assert np.array_equal(batch.types[b], model.types(g[b]))
        assert np.array_equal(batch.counts[b], model.counts(g[b]))
        traj = batch.trajectories[b]
        assert traj.positions.shape == (STEPS + 1, n, 2) and traj.headings.shape == (STEPS + 1, n)
        assert traj.sensors.shape == (STEPS + 1, n) and traj.sensors.dtype == np.uint8
        assert traj.sensors.max() < model.n_sensor_states
        assert np.array_equal(traj.types, batch.types[b])
        one = batch.result(b)
        assert one.counts == tuple(int(c) for c in batch.counts[b]) and one.model == model
    # the same numbers as the model runner's, and each run alone as inside the batch
    runs = simulate_model(g, [5, 6, 7], model=model, steps=STEPS, trajectory=True)
    assert np.array_equal(runs.features, batch.aware)
    alone = simulate_model_batch(g[1:2], [6], model=model, steps=STEPS)
    assert np.array_equal(alone.aware[0], batch.aware[1])


def test_a_two_sensor_run_reports_both_sensor_bits() -> None:
    model = get_model("two-sensor")
    g = _genomes("two-sensor", 6, seed=2)
    batch = simulate_model_batch(g, range(6), model=model, steps=200, trajectory=True)
    seen = np.unique(np.concatenate([t.sensors.ravel() for t in batch.trajectories]))
    assert {1, 2} <= set(seen.tolist())  # sensor 0 is bit 0, sensor 1 bit 1


def test_a_model_fixes_its_own_n_and_checks_the_genome_length() -> None:
    model = get_model("large")
    g = _genomes("large", 1)
    assert simulate_model_batch(g, [0], model=model, n_agents=96, steps=2).n_agents == 96
    with pytest.raises(InvalidInputError, match="N = 96") as exc:
        simulate_model_batch(g, [0], model=model, n_agents=24, steps=2)
    assert exc.value.field == "n_agents"
    three = get_model("three-types")
    with pytest.raises(GenomeError, match="exactly 14 genes.*t1_fraction.*got 9"):
        simulate_model_batch(g, [0], model=three, steps=2)
    empty = simulate_model_batch(np.zeros((0, 14)), [], model=three, steps=2, trajectory=True)
    assert empty.aware.shape == (0, 20) and empty.counts.shape == (0, 3)
