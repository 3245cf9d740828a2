"""``guided``: Guided discovery's exemplars as an extra method of the automated sweep."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.clustering import ClusterError, taxonomy
from swarmatlas.clustering.exemplars import GUIDED, guided_clustering
from swarmatlas.search.archive import Archive


def blobs_and_outliers(seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Five dense blobs of 60 (spread 0.2, 3 dims, centres 6 apart) and 15 far outliers."""
    rng = np.random.default_rng(seed)
    centres = 6.0 * np.eye(5, 3, dtype=np.float64) + np.array([[0, 0, 0]] * 5)
    centres[3] = [-6.0, 0.0, 0.0]
    centres[4] = [0.0, -6.0, 0.0]
    x = np.concatenate([c + 0.2 * rng.standard_normal((60, 3)) for c in centres])
    out = rng.standard_normal((15, 3))
    out = 25.0 * out / np.linalg.norm(out, axis=1, keepdims=True)
    owner = np.r_[np.repeat(np.arange(5), 60), np.full(15, -1)]
    order = rng.permutation(len(owner))
    return np.concatenate([x, out])[order], owner[order]


def test_the_exemplars_are_one_typical_member_per_blob_and_every_member_has_its_nearest() -> None:
    x, owner = blobs_and_outliers()
    result = guided_clustering(x, 5, seed=0)
    assert result.method == GUIDED and result.k == 5 and result.medoids is not None
    assert sorted(owner[result.medoids]) == [0, 1, 2, 3, 4]  # never an outlier
    for c, m in enumerate(result.medoids):
        assert result.labels[m] == c  # a pick is in its own cluster
    d = np.linalg.norm(x[:, None, :] - x[result.medoids][None], axis=2)
    assert np.array_equal(result.labels, d.argmin(axis=1))  # no ties in this data
    assert result.labels[0] == 0  # canonical numbering
    again = guided_clustering(x, 5, seed=0)
    assert np.array_equal(again.labels, result.labels)
    assert np.array_equal(again.medoids, result.medoids)


def test_taxonomy_with_guided_gives_the_picks_as_representatives() -> None:
    x, _ = blobs_and_outliers(1)
    archive = Archive()
    genomes = np.tile(np.array([0.1] * 8 + [0.5]), (len(x), 1))
    archive.append(genomes=genomes, seeds=np.arange(len(x)), vectors=x, generation=0)
    clustering, members = taxonomy(archive, GUIDED, k=5, seed=0)
    assert clustering.medoids is not None
    assert [m.representative.index for m in members] == [int(i) for i in clustering.medoids]
    assert sum(m.representative.size for m in members) == len(x)


def test_guided_checks_k_like_the_other_methods() -> None:
    x, _ = blobs_and_outliers()
    with pytest.raises(ClusterError, match="k must be an integer"):
        guided_clustering(x, 1)
