"""Discrete genetic operators: index space, wrap-around mutation, crossover, tournament."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.genome import ETA_DOMAIN, VELOCITY_DOMAIN, GenomeError, random_genomes
from swarmatlas.search.operators import (
    crossover,
    from_indices,
    mutate,
    next_population,
    to_indices,
    tournament,
)


def test_indices_round_trip_and_reject_off_grid_genes() -> None:
    genomes = random_genomes(np.random.default_rng(0), 50)
    idx = to_indices(genomes)
    assert idx.dtype == np.int64 and idx[:, :8].max() <= 20 and idx[:, 8].max() <= 4
    assert np.array_equal(from_indices(idx), genomes)
    bad = genomes.copy()
    bad[3, 2] = 0.55
    with pytest.raises(GenomeError, match=r"genome 3: gene 2 \(vA_l1\)"):
        to_indices(bad)


def test_mutation_rate_zero_and_one() -> None:
    rng = np.random.default_rng(1)
    idx = to_indices(random_genomes(rng, 200))
    assert np.array_equal(mutate(rng, idx, 0.0), idx)
    assert np.all(mutate(rng, idx, 1.0) != idx)


def test_mutation_steps_wrap_around_within_bounds() -> None:
    rng = np.random.default_rng(2)
    top = np.array([[20] * 8 + [0]] * 4000)  # velocity 1.0 everywhere, eta 12/24
    out = mutate(rng, top, 1.0)
    # +1..+4 from index 20 wraps to 0..3 (-1.0 .. -0.7); -1..-4 gives 16..19
    assert set(np.unique(out[:, :8])) == {0, 1, 2, 3, 16, 17, 18, 19}
    # eta: offsets -2, -1, +1, +2 from index 0 of 5 -> 3, 4, 1, 2 (wraps to the 1/24 end)
    assert set(np.unique(out[:, 8])) == {1, 2, 3, 4}
    assert np.allclose(np.bincount(out[:, 8], minlength=5)[1:] / 4000, 0.25, atol=0.03)


def test_mutation_hits_each_gene_at_the_given_rate() -> None:
    rng = np.random.default_rng(3)
    idx = to_indices(random_genomes(rng, 20000))
    changed = mutate(rng, idx, 0.15) != idx
    assert changed.mean() == pytest.approx(0.15, abs=0.005)
    assert np.allclose(changed.mean(axis=0), 0.15, atol=0.015)


def test_crossover_cuts_once_and_eta_comes_from_the_other_parent() -> None:
    rng = np.random.default_rng(4)
    a, b = np.arange(9), np.arange(100, 109)
    cuts = set()
    for _ in range(300):
        c1, c2 = crossover(rng, a, b, 1.0)
        cut = int(np.argmax(c1 >= 100))
        assert 1 <= cut <= 7
        assert np.array_equal(c1, np.r_[a[:cut], b[cut:]])
        assert np.array_equal(c2, np.r_[b[:cut], a[cut:]])
        cuts.add(cut)
    assert cuts == set(range(1, 8))
    c1, c2 = crossover(rng, a, b, 0.0)
    assert np.array_equal(c1, a) and np.array_equal(c2, b)


def test_tournament_with_p_one_always_takes_the_best_participant() -> None:
    scores = np.arange(100, dtype=float)
    winners = tournament(np.random.default_rng(5), scores, 500, size=10, p=1.0)
    participants = np.random.default_rng(5).integers(0, 100, size=(500, 10))
    assert np.array_equal(winners, participants.max(axis=1))


def test_tournament_intended_rule_picks_the_best_90_percent_of_the_time() -> None:
    # The reference's off-by-one never picks the best; the intended rule picks it w.p. 0.9.
    rng = np.random.default_rng(6)
    scores = rng.permutation(1000).astype(float)
    winners = tournament(np.random.default_rng(7), scores, 5000, size=10, p=0.9)
    parts = np.random.default_rng(7).integers(0, 1000, size=(5000, 10))
    ranked = -np.sort(-scores[parts], axis=1)
    best = scores[winners] == ranked[:, 0]
    second = scores[winners] == ranked[:, 1]
    assert best.mean() == pytest.approx(0.9, abs=0.015)
    assert second.mean() == pytest.approx(0.09, abs=0.015)


def test_tournament_ties_break_towards_the_higher_index() -> None:
    winners = tournament(np.random.default_rng(8), np.zeros(50), 200, size=10, p=1.0)
    parts = np.random.default_rng(8).integers(0, 50, size=(200, 10))
    assert np.array_equal(winners, parts.max(axis=1))


def test_next_population_is_on_grid_deterministic_and_sized() -> None:
    idx = to_indices(random_genomes(np.random.default_rng(9), 31))
    scores = np.random.default_rng(10).random(31)
    kw = {"crossover_rate": 0.7, "mutation_rate": 0.15}
    a = next_population(np.random.default_rng(11), idx, scores, **kw)
    b = next_population(np.random.default_rng(11), idx, scores, **kw)
    assert a.shape == (31, 9) and np.array_equal(a, b)
    from_indices(a)  # every index is inside its domain
    assert a[:, :8].max() < VELOCITY_DOMAIN.size and a[:, 8].max() < ETA_DOMAIN.size


def test_identical_children_are_re_mutated() -> None:
    # Identical parents give identical children before mutation; at a low rate a plain mutation
    # usually leaves both unchanged, and then only the re-mutation rule moves them off the parent.
    parent = to_indices(random_genomes(np.random.default_rng(12), 1))
    same = np.tile(parent, (2, 1))
    for s in range(100):
        kids = next_population(
            np.random.default_rng(s), same, np.zeros(2), crossover_rate=0.7, mutation_rate=0.03
        )
        assert not (np.array_equal(kids[0], parent[0]) and np.array_equal(kids[1], parent[0]))
