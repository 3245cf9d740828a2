"""The archive helpers behind the behaviour map, and Compute on top of a pool."""

from __future__ import annotations

import asyncio
from concurrent.futures import Future
from typing import Any

import numpy as np
import pytest

from swarmatlas.sessions.archive import ArchiveBuffer, payload_entries, sample_indices
from swarmatlas.sessions.compute import Compute
from swarmatlas.workers import WorkerError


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


# --- compute ----------------------------------------------------------------------------------


class _Dying:
    """A pool whose evaluation fails as a pool does when its workers keep dying."""

    def __init__(self) -> None:
        self.calls = 0

    def submit_evaluate(self, genomes: Any, seeds: Any, *args: Any, **kw: Any) -> Future[Any]:
        self.calls += 1
        fut: Future[Any] = Future()
        fut.set_exception(WorkerError("workers died 4 times while running one job; giving up"))
        return fut


def test_compute_leaves_retrying_to_the_pool() -> None:
    pool = _Dying()
    compute = Compute(pool)  # type: ignore[arg-type]
    with pytest.raises(WorkerError, match="giving up"):
        asyncio.run(
            compute.evaluate(
                np.full((2, 9), 0.5),
                np.arange(2),
                n_agents=4,
                steps=5,
                representation="handcrafted",
            )
        )
    assert pool.calls == 1  # one layer of retries, in the pool; none here
