"""The archive helpers behind the behaviour map, and the pools behind Compute."""

from __future__ import annotations

import asyncio
from concurrent.futures import Future
from typing import Any

import numpy as np
import pytest

from swarmatlas.genome import GenomeError, random_genomes
from swarmatlas.representations import RepresentationError
from swarmatlas.sessions.archive import ArchiveBuffer, payload_entries, sample_indices
from swarmatlas.sessions.compute import Compute
from swarmatlas.sessions.poolglue import ThreadPool, make_pool
from swarmatlas.workers import WorkerPool, tasks


def test_sample_indices_returns_everything_when_it_fits() -> None:
    assert sample_indices(5, None).tolist() == [0, 1, 2, 3, 4]
    assert sample_indices(5, 5, keep=[1]).tolist() == [0, 1, 2, 3, 4]
    assert sample_indices(0, 3).tolist() == []


def test_sample_indices_keeps_the_tiles_and_spaces_the_rest_evenly() -> None:
    idx = sample_indices(100, 10, keep=[97, 3, 3, 500])
    assert idx.tolist() == sorted(set(idx.tolist())) and len(idx) == 10
    assert {3, 97} <= set(idx.tolist())
    rest = [i for i in idx.tolist() if i not in (3, 97)]
    assert rest[0] == 0 and rest[-1] == 99  # both ends of the archive
    assert max(np.diff(rest)) - min(np.diff(rest)) <= 2  # even, around the two kept
    assert sample_indices(100, 2, keep=[5, 6, 7]).tolist() == [5, 6]


def test_payload_entries_checks_the_columns_agree() -> None:
    payload = {"genomes": [[0.5] * 9] * 2, "seeds": [1, 2], "vectors": [[1.0], [2.0]]}
    entries = payload_entries(payload, generation=4)
    assert entries[1] == {
        "generation": 4,
        "genome": [0.5] * 9,
        "seed": 2,
        "vector": [2.0],
        "novelty": None,
        "cluster": None,
    }
    assert payload_entries({**payload, "novelty": [0.1, 0.2]}, generation=0)[0]["novelty"] == 0.1
    with pytest.raises(ValueError, match="2 genomes, 1 seeds and 2 vectors must be as many"):
        payload_entries({**payload, "seeds": [1]}, generation=0)


def test_archive_buffer_tracks_shown_entries_and_clusters() -> None:
    buf = ArchiveBuffer()
    payload = {"genomes": [[0.5] * 9] * 3, "seeds": [1, 2, 3], "vectors": [[1.0]] * 3}
    buf.add(payload_entries(payload, generation=0), shown=[2])
    buf.add(payload_entries(payload, generation=1), shown=[0])
    assert buf.records == 2 and buf.keep == [2, 3]
    assert [e["generation"] for e in buf.view(2)] == [0, 1]
    view = buf.view(None, clusters=[0, 1, 0, 1, 0, 1])
    assert [e["cluster"] for e in view] == [0, 1, 0, 1, 0, 1]
    assert buf.entries[0]["cluster"] is None  # the stored entries are not changed
    with pytest.raises(ValueError, match="2 cluster labels for 6 entries"):
        buf.view(None, clusters=[0, 1])


# --- pools -------------------------------------------------------------------------------------


def test_make_pool_uses_the_worker_pool_itself() -> None:
    pool = make_pool(1)
    try:
        assert type(pool) is WorkerPool
    finally:
        pool.close()
    assert isinstance(make_pool(0), ThreadPool)


def test_thread_pool_gives_the_workers_numbers_at_the_callers_sizes(tmp_path: Any) -> None:
    pool = ThreadPool()
    try:
        genomes = random_genomes(np.random.default_rng(3), 4)
        seeds = np.arange(4, dtype=np.int64)
        got = pool.submit_evaluate(genomes, seeds, "handcrafted", n_agents=10, steps=40).result()
        assert np.array_equal(got, tasks.evaluate(genomes, seeds, "handcrafted", 10, 40))
        out = pool.submit_render(
            genomes[0], 1, n_agents=10, steps=40, png_path=str(tmp_path / "a.png"), size=32
        ).result()
        assert out["png_bytes"] > 0 and (tmp_path / "a.png").is_file()
        with pytest.raises(RepresentationError, match="registered"):
            pool.submit_evaluate(genomes, seeds, "nope")
        with pytest.raises(GenomeError):
            pool.submit_evaluate(genomes[:, :8], seeds, "handcrafted")
    finally:
        pool.close()


class _Flaky:
    """A pool without ``restart`` (like WorkerPool) whose first evaluation fails."""

    def __init__(self) -> None:
        self.calls = 0

    def submit_evaluate(self, genomes: Any, seeds: Any, **kw: Any) -> Future[Any]:
        self.calls += 1
        fut: Future[Any] = Future()
        if self.calls == 1:
            fut.set_exception(RuntimeError("a worker died"))
        else:
            fut.set_result(np.ones((len(genomes), 5)))
        return fut


def test_compute_retries_on_a_pool_that_heals_itself() -> None:
    pool = _Flaky()
    compute = Compute(pool)
    out = asyncio.run(
        compute.evaluate(
            np.full((2, 9), 0.5), np.arange(2), n_agents=4, steps=5, representation="handcrafted"
        )
    )
    assert out.shape == (2, 5) and pool.calls == 2 and compute.retries == 1
