"""Random archives and HIL-Rand: uniform, prefix-stable, resumable."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.genome import ETA_DOMAIN, VELOCITY_DOMAIN
from swarmatlas.search.novelty import SearchError
from swarmatlas.search.operators import to_indices
from swarmatlas.search.random_archive import (
    RandomSearch,
    build_random_archive,
    hil_rand_sequence,
    random_samples,
)


def test_samples_are_uniform_over_the_discrete_domain() -> None:
    genomes, seeds = random_samples(0, 5000)
    idx = to_indices(genomes)  # raises if any gene is off the grid
    counts = np.bincount(idx[:, :8].ravel(), minlength=VELOCITY_DOMAIN.size)
    assert np.allclose(counts / counts.sum(), 1 / 21, atol=0.004)
    eta = np.bincount(idx[:, 8], minlength=ETA_DOMAIN.size) / 5000
    assert np.allclose(eta, 0.2, atol=0.02)
    assert seeds.shape == (5000,) and len(set(seeds.tolist())) > 4990


def test_sequences_are_prefix_stable_and_seeded() -> None:
    g150, s150 = random_samples(4, 150)
    g5000, s5000 = random_samples(4, 5000)
    assert np.array_equal(g150, g5000[:150]) and np.array_equal(s150, s5000[:150])
    assert not np.array_equal(random_samples(5, 150)[0], g150)


def test_hil_rand_is_150_reproducible_genomes_distinct_from_the_archive_stream() -> None:
    genomes, seeds = hil_rand_sequence(0)
    assert genomes.shape == (150, 9) and seeds.shape == (150,)
    again, _ = hil_rand_sequence(0)
    assert np.array_equal(genomes, again)
    assert hil_rand_sequence(0, size=20)[0].shape == (20, 9)
    assert not np.array_equal(genomes, random_samples(0, 150)[0])


def test_random_search_fills_blocks_and_resumes_exactly(evaluate, tmp_path) -> None:
    full = build_random_archive(2, 250, evaluate)
    assert len(full) == 250 and np.isnan(full.novelty).all()
    assert full.generations.tolist() == [i // 100 for i in range(250)]
    genomes, seeds = random_samples(2, 250)
    assert np.array_equal(full.genomes, genomes) and np.array_equal(full.seeds, seeds)
    part = RandomSearch(2, 250)
    part.tell(evaluate(*part.ask()))
    part.archive.truncate(60)  # a crash inside the first block
    with pytest.raises(SearchError, match="generation 0 is incomplete"):
        RandomSearch.from_archive(2, 250, part.archive)
    resumed = RandomSearch.from_archive(2, 250, part.archive, drop_incomplete=True)
    assert len(resumed.archive) == 0
    while not resumed.done:
        resumed.tell(evaluate(*resumed.ask()))
    full.save(tmp_path / "a.jsonl")
    resumed.archive.save(tmp_path / "b.jsonl")
    assert (tmp_path / "a.jsonl").read_bytes() == (tmp_path / "b.jsonl").read_bytes()
    with pytest.raises(SearchError, match="belongs to another run"):
        RandomSearch.from_archive(3, 250, full)


def test_bad_sizes_are_refused() -> None:
    with pytest.raises(ValueError, match="samples must be an integer >= 1"):
        RandomSearch(0, 0)
    with pytest.raises(ValueError, match="seed must be an integer >= 0"):
        random_samples(-2, 10)
