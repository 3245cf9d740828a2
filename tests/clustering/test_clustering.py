"""Clustering on data with known structure; representatives matched back by index."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.clustering import METHODS, ClusterError, cluster, representatives, taxonomy
from swarmatlas.clustering.methods import canonical_labels
from swarmatlas.genome import random_genomes
from swarmatlas.search.archive import Archive
from tests.clustering.fixtures import blobs


@pytest.mark.parametrize("method", METHODS)
def test_every_method_recovers_separatedblobs(method: str) -> None:
    x, y = blobs()
    result = cluster(x, method, k=5, seed=0)
    assert result.labels.shape == (len(y),) and result.k == 5
    assert np.array_equal(result.labels, canonical_labels(y)[0])
    assert sorted(result.sizes().tolist()) == [15, 25, 30, 40, 60]


@pytest.mark.parametrize("method", METHODS)
def test_same_seed_same_labels(method: str) -> None:
    x = np.random.default_rng(1).normal(size=(200, 5))  # no structure: ties would show
    a, b = cluster(x, method, k=6, seed=3), cluster(x, method, k=6, seed=3)
    assert np.array_equal(a.labels, b.labels)
    assert a.labels[0] == 0  # canonical numbering


def test_kmedoids_medoids_are_members_of_their_own_cluster() -> None:
    x, _ = blobs(2)
    result = cluster(x, "kmedoids", k=5, seed=1)
    assert result.medoids is not None
    for c, m in enumerate(result.medoids):
        assert result.labels[m] == c
    reps = representatives(x, result)
    assert [r.index for r in reps] == result.medoids.tolist()


def test_mean_rule_picks_the_member_nearest_the_cluster_mean() -> None:
    x, _ = blobs(3)
    result = cluster(x, "hierarchical", k=5)
    for rep in representatives(x, result):
        members = result.members(rep.cluster)
        dist = np.linalg.norm(x[members] - x[members].mean(axis=0), axis=1)
        assert rep.index == members[np.argmin(dist)]
        assert rep.size == members.size
    with pytest.raises(ClusterError, match="no medoids"):
        representatives(x, result, rule="medoid")


def test_representatives_are_matched_back_by_index_not_by_value() -> None:
    # Equal vectors with different genomes: matching by value would return the first one.
    x, _ = blobs(4, sizes=(10, 10, 10))
    x = np.repeat(x, 2, axis=0)
    archive = Archive()
    archive.append(
        genomes=random_genomes(np.random.default_rng(0), len(x)),
        seeds=np.arange(len(x)),
        vectors=x,
        generation=0,
    )
    _, members = taxonomy(archive, "kmedoids", k=3, seed=0)
    for m in members:
        i = m.representative.index
        assert np.array_equal(m.entry.genome, archive.genomes[i]) and m.entry.seed == i
        assert m.to_json()["index"] == i


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"method": "dbscan"}, "allowed: kmedoids, hierarchical, spectral"),
        ({"k": 1}, r"k must be an integer in \[2, n = 30\]"),
        ({"k": 31}, "got 31"),
    ],
)
def test_bad_input_is_refused_with_the_allowed_values(kwargs, message) -> None:
    x = np.random.default_rng(0).normal(size=(30, 3))
    with pytest.raises(ClusterError, match=message):
        cluster(x, **kwargs)
    with pytest.raises(ClusterError, match="finite"):
        cluster(np.full((30, 3), np.nan), k=2)


def test_distance_matrix_is_exact_and_symmetric() -> None:
    from swarmatlas.clustering.methods import distance_matrix

    x = np.random.default_rng(5).normal(size=(40, 6))
    d = distance_matrix(x)
    ref = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
    assert np.allclose(d, ref, rtol=1e-13) and np.array_equal(d, d.T)
    assert np.all(np.diag(d) == 0.0)
