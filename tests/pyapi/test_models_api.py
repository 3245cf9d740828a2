"""``model=`` in the Python API: runs, batches, searches and random archives of any capability
model, the paper's unchanged, and bad input named."""

from __future__ import annotations

import numpy as np
import pytest

import swarmatlas as sa
from swarmatlas.capability import get_model
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GenomeError
from swarmatlas.sim.models import simulate_model_batch

STEPS = 40
THREE = get_model("three-types")


def test_a_run_of_three_types_has_its_features_counts_and_picture() -> None:
    g = THREE.random_genomes(np.random.default_rng(0), 2)
    run = sa.simulate(g[0], seed=3, steps=STEPS, model="three-types")
    want = simulate_model_batch(g[:1], [3], model=THREE, steps=STEPS)
    assert run.model == THREE and run.features.shape == (20,)
    assert np.array_equal(run.features, want.aware[0])
    assert run.feature_names[:1] == ("A.speed",) and run.feature_names[10] == "C.speed"
    assert run.feature_names[-1] == "all.group_rotation" and len(run.feature_names) == 20
    assert sum(run.counts) == 24 and len(run.counts) == 3 and run.gene_names[-1] == "t1_fraction"
    assert run.behaviour("handcrafted-aware").shape == (20,)
    assert run.gif(size=64)[:6] == b"GIF89a" and "three-types" in run.caption()
    runs = sa.simulate_many(g, seeds=[3, 4], steps=STEPS, model=THREE)
    assert np.array_equal(runs[0].features, run.features) and runs.features.shape == (2, 20)


def test_the_papers_runs_are_unchanged_by_model_none_or_paper() -> None:
    a = sa.simulate("Snake", seed=1, steps=STEPS)
    b = sa.simulate("Snake", seed=1, steps=STEPS, model="paper", agents=24)
    assert np.array_equal(a.positions, b.positions) and a.caption() == b.caption()
    assert a.feature_names == sa.FEATURE_NAMES and a.counts == b.counts


def test_searches_and_random_archives_of_a_model() -> None:
    search = sa.novelty_search(
        model="two-sensor", population=4, generations=2, steps=STEPS, k=2,
        representation="handcrafted",
    )  # fmt: skip
    archive = search.run()
    assert archive.model == get_model("two-sensor") and archive.genomes.shape == (8, 9)
    again = archive.runs([0])
    assert np.array_equal(again.behaviours("handcrafted"), archive.vectors[:1])
    rnd = sa.random_archive(model="large", samples=3, steps=STEPS, representation="handcrafted")
    assert rnd.agents == 96 and rnd.run().genomes.shape == (3, 9)


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: sa.simulate("Snake", model="three-types"), "genome"),
        (lambda: sa.simulate([0.5] * 9, model="three-types"), "genome"),
        (lambda: sa.simulate([0.5] * 9, model="nope"), "model"),
        (lambda: sa.simulate_many([[0.5] * 9], model="large", agents=24), "agents"),
        (lambda: sa.random_archive(model="three-types", representation="learned-aware"),
         "representation"),
    ],
)  # fmt: skip
def test_bad_models_and_genomes_name_the_argument(call, field) -> None:
    with pytest.raises((InvalidInputError, GenomeError)) as exc:
        call()
    assert exc.value.field == field
