"""Simulating under a capability model: the paper's model is the paper's kernel byte for byte;
other models run on the general kernel, deterministically, with the model's layout."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.capability import get_model
from swarmatlas.genome import GenomeError, random_genomes
from swarmatlas.sim.models import simulate_model
from swarmatlas.sim.simulate import simulate_batch


def test_the_paper_model_gives_the_paper_kernels_bytes() -> None:
    g = random_genomes(np.random.default_rng(3), 6)
    seeds = np.arange(6)
    runs = simulate_model(g, seeds, model=get_model("paper"), steps=300, trajectory=True)
    batch = simulate_batch(g, seeds, steps=300, trajectory=True)
    assert runs.features.tobytes() == batch.aware.tobytes()
    assert runs.types.tobytes() == batch.types.tobytes()
    assert runs.positions is not None and batch.trajectories is not None
    assert runs.positions[2].tobytes() == batch.trajectories[2].positions.tobytes()


@pytest.mark.parametrize("name", ["three-types", "four-types", "homogeneous", "two-sensor"])
def test_other_models_run_in_their_own_layout_and_repeat(name: str) -> None:
    model = get_model(name)
    g = model.random_genomes(np.random.default_rng(5), 4)
    seeds = np.array([0, 1, 2, 3])
    one = simulate_model(g, seeds, model=model, steps=200)
    assert one.features.shape == (4, 5 * (model.n_types + 1))
    assert np.isfinite(one.features).all()
    for i in range(4):
        assert np.bincount(one.types[i], minlength=model.n_types).tolist() == (
            model.counts(g[i]).tolist()
        )
    again = simulate_model(g[::-1], seeds[::-1], model=model, steps=200)
    assert again.features[::-1].tobytes() == one.features.tobytes()  # batch order is irrelevant


def test_a_genome_of_another_layout_is_refused_naming_it() -> None:
    paper_genome = random_genomes(np.random.default_rng(0), 1)
    with pytest.raises(GenomeError):
        simulate_model(paper_genome, [0], model=get_model("three-types"), steps=50)
