"""``sa.simulate`` and ``sa.simulate_many``: shapes, the same arrays as the simulator, the
animation inline, and bad input named."""

from __future__ import annotations

import numpy as np
import pytest

import swarmatlas as sa
from swarmatlas.gallery import find_behaviour
from swarmatlas.sim.simulate import simulate_batch
from tests.pyapi.support import inline_gifs

STEPS = 60
SNAKE = find_behaviour("Snake")


def test_the_surface_is_documented_and_every_name_resolves() -> None:
    for name in sa.__all__:
        value = getattr(sa, name)
        if callable(value):
            assert value.__doc__ and len(value.__doc__) > 40, f"sa.{name} has no docstring"
    assert {"simulate", "simulate_many", "novelty_search", "random_archive", "cluster"} <= set(
        sa.__all__
    )
    assert "open_taxonomy" in dir(sa)
    with pytest.raises(AttributeError, match="no attribute 'nothing_here'"):
        _ = sa.nothing_here  # type: ignore[attr-defined]


def test_a_run_has_the_simulators_arrays_with_their_shapes_and_dtypes() -> None:
    run = sa.simulate(SNAKE.genome, seed=3, steps=STEPS, agents=12)
    assert run.positions.shape == (STEPS + 1, 12, 2) and run.positions.dtype == np.float32
    assert run.headings.shape == (STEPS + 1, 12) and run.headings.dtype == np.float32
    assert run.sensors.shape == (STEPS + 1, 12) and run.sensors.dtype == np.uint8
    assert run.types.shape == (12,) and run.types.dtype == np.int8
    assert run.features.shape == (15,) and run.features.dtype == np.float64
    assert len(run.feature_names) == 15 and run.feature_names[10] == "all.speed"
    ref = simulate_batch([SNAKE.genome], [3], n_agents=12, steps=STEPS, trajectory=True)
    assert ref.trajectories is not None
    np.testing.assert_array_equal(run.positions, ref.trajectories[0].positions)
    np.testing.assert_array_equal(run.features, ref.aware[0])
    assert run.counts == tuple(int(c) for c in ref.counts[0])


def test_a_gallery_name_gives_the_gallery_genome() -> None:
    by_name = sa.simulate("snake", seed=1, steps=STEPS)
    assert by_name.name == "Snake"
    np.testing.assert_array_equal(by_name.genome, SNAKE.genome_array())
    np.testing.assert_array_equal(
        by_name.positions, sa.simulate(SNAKE, seed=1, steps=STEPS).positions
    )
    assert len(sa.behaviours()) == 23 and sa.behaviour("Snake") == SNAKE


def test_same_seed_same_arrays_and_another_seed_other_arrays() -> None:
    a = sa.simulate("Snake", seed=5, steps=STEPS)
    b = sa.simulate("Snake", seed=5, steps=STEPS)
    c = sa.simulate("Snake", seed=6, steps=STEPS)
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.behaviour("ssl"), b.behaviour("ssl"))
    assert a.gif() == b.gif()
    assert not np.array_equal(a.positions, c.positions)


def test_simulate_many_equals_one_run_at_a_time() -> None:
    genomes = ["Snake", find_behaviour("cyclic-pursuit").genome]
    runs = sa.simulate_many(genomes, seeds=[4, 9], steps=STEPS)
    assert len(runs) == 2 and runs.features.shape == (2, 15)
    for run, genome, seed in zip(runs, genomes, [4, 9], strict=True):
        alone = sa.simulate(genome, seed=seed, steps=STEPS)
        np.testing.assert_array_equal(run.positions, alone.positions)
        np.testing.assert_array_equal(run.features, alone.features)
    assert runs[0].name == "Snake" and runs[1].name is None  # given as numbers


def test_one_genome_over_several_seeds() -> None:
    runs = sa.simulate_many("Snake", seeds=range(3), steps=STEPS)
    assert [r.seed for r in runs] == [0, 1, 2]
    vectors = runs.behaviours("handcrafted")
    assert vectors.shape == (3, 5) and vectors.dtype == np.float64
    for b, run in enumerate(runs):
        np.testing.assert_array_equal(vectors[b], run.behaviour("handcrafted"))
        np.testing.assert_array_equal(run.behaviour("handcrafted"), run.features[10:])
    assert runs.behaviours("ssl").shape == (3, 32)
    once = sa.simulate_many("Snake", seeds=2, steps=STEPS)
    assert len(once) == 1
    np.testing.assert_array_equal(once[0].positions, runs[2].positions)


def test_a_run_shows_as_an_inline_animation() -> None:
    run = sa.simulate("Snake", seed=0, steps=STEPS)
    html = run._repr_html_()
    gifs = inline_gifs(html)
    assert len(gifs) == 1 and gifs[0].n_frames > 1
    assert "Snake" in html
    many = inline_gifs(sa.simulate_many("Snake", seeds=[0, 1], steps=STEPS)._repr_html_())
    assert len(many) == 2 and all(g.n_frames > 1 for g in many)


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: sa.simulate([0.1] * 8), ValueError, r"genome: .*exactly 9 genes"),
        (
            lambda: sa.simulate([2.0] + [0.0] * 7 + [0.5]),
            ValueError,
            r"gene 0 \(vA_l0\).*\[-1, 1\]",
        ),
        (lambda: sa.simulate("Snek"), ValueError, r"unknown behaviour 'Snek'.*snake"),
        (lambda: sa.simulate("Snake", seed=1.5), TypeError, r"seed must be an integer"),
        (lambda: sa.simulate("Snake", seed=-1), ValueError, r"seed must be an integer in \[0,"),
        (lambda: sa.simulate("Snake", steps=0), ValueError, r"steps must be an integer in \[1,"),
        (lambda: sa.simulate("Snake", agents=1), ValueError, r"agents must be an integer in \[2,"),
        (lambda: sa.simulate_many(["Snake", "Snake"], seeds=[1]), ValueError, r"2 genomes but 1"),
        (lambda: sa.simulate_many(["Snake", [9] * 9]), ValueError, r"genomes\[1\]: gene 0"),
        (lambda: sa.simulate_many("Snake", seeds=[0, "a"]), TypeError, r"seeds\[1\] must be"),
        (lambda: sa.behaviour("Nope"), ValueError, r"choose one of: .*snake"),
    ],
)
def test_bad_input_names_the_argument_and_what_is_allowed(call, error, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(error, match=message):
        call()


def test_an_unknown_representation_lists_the_registered_ones() -> None:
    run = sa.simulate("Snake", steps=STEPS)
    with pytest.raises(ValueError, match=r"unknown representation 'handcraft'.*handcrafted-aware"):
        run.behaviour("handcraft")
