"""The batch preparation of simulate_batch gives what the per-genome path gave, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.genome import ETA_DOMAIN, GenomeError, agent_counts, random_genomes
from swarmatlas.sim.simulate import (
    agent_counts_batch,
    initial_poses,
    initial_poses_batch,
    simulate_batch,
)

SEEDS = np.concatenate(
    [
        np.arange(300),
        [2**31 - 1, 2**31, 2**32 - 1, 2**32, 2**32 + 1, 2**40 + 3, 2**62, 2**63 - 1],
        np.random.default_rng(9).integers(0, 2**63 - 1, 200),
    ]
).astype(np.int64)


@pytest.mark.parametrize("n_agents", [2, 7, 24, 31, 200])
def test_batched_placements_are_numpys_default_rng_draws_bit_for_bit(n_agents):
    x, y, theta = initial_poses_batch(SEEDS, n_agents)
    for b, seed in enumerate(SEEDS):
        ex, ey, et = initial_poses(int(seed), n_agents)
        assert np.array_equal(x[b], ex) and np.array_equal(y[b], ey), seed
        assert np.array_equal(theta[b], et), seed


def test_batched_agent_counts_are_agent_counts():
    etas = np.concatenate([ETA_DOMAIN, np.random.default_rng(1).uniform(1e-9, 1 - 1e-9, 500)])
    etas = np.concatenate([etas, [0.5, 1 / 48, 1 / 3, 0.0625, 0.125 + 1e-17, 0.99999]])
    for n in (2, 3, 7, 24, 25, 31, 48, 200):
        counts = agent_counts_batch(etas, n)
        assert counts.dtype == np.int64
        assert counts.tolist() == [list(agent_counts(e, n)) for e in etas]


def test_a_batch_from_lists_arrays_or_views_gives_the_same_numbers():
    g = random_genomes(np.random.default_rng(4), 6)
    ref = simulate_batch(g, np.arange(6), steps=80)
    for genomes in (g.tolist(), [row for row in g], np.asfortranarray(g), g[::1]):
        got = simulate_batch(genomes, list(range(6)), steps=80)
        assert np.array_equal(got.aware, ref.aware)
        assert np.array_equal(got.final_positions, ref.final_positions)


@pytest.mark.parametrize(
    ("genomes", "message"),
    [
        ([[0.1] * 8], "genome 0: genome must have exactly 9 genes"),
        ([[0, 0, 0, 0, 0, 0, 0, 0, 0.5], [0, 0, 1.5, 0, 0, 0, 0, 0, 0.5]], "genome 1: gene 2"),
        ([[0, 0, 0, 0, 0, 0, 0, 0, 1.0]], "genome 0: gene 8"),
        ([[0, 0, 0, float("nan"), 0, 0, 0, 0, 0.5]], "genome 0: gene 3 .* finite"),
        ([[0, 0, 0, 0, 0, 0, 0, 0, 0.5], [0.1] * 10], "genome 1: .* exactly 9 genes"),
    ],
)
def test_invalid_genomes_get_the_per_genome_message(genomes, message):
    with pytest.raises(GenomeError, match=message):
        simulate_batch(genomes, list(range(len(genomes))), steps=5)
