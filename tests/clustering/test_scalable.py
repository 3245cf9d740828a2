"""The large-archive variants: forced by name or by a low threshold, on small sets."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from swarmatlas.clustering import VARIANT_METHODS, cluster, representatives, taxonomy
from swarmatlas.clustering.base import canonical_labels
from swarmatlas.clustering.neighbours import connect_components, knn_graph
from swarmatlas.clustering.probe import mixture
from swarmatlas.clustering.scalable import (
    _nearest_medoid,
    _top_eigenvectors,
    clara_cluster,
    kmedoids_loss,
)
from swarmatlas.genome import random_genomes
from swarmatlas.search.archive import Archive
from tests.clustering.fixtures import blobs, fixed_archive

SCALABLE = ("kmedoids-clara", "hierarchical-knn", "spectral-lanczos")


@pytest.mark.parametrize("method", SCALABLE)
def test_same_seed_same_labels_and_every_cluster_is_used(method: str) -> None:
    x = fixed_archive()
    a, b = cluster(x, method, k=20, seed=4), cluster(x, method, k=20, seed=4)
    assert np.array_equal(a.labels, b.labels) and a.labels[0] == 0
    assert a.variant == method.split("-")[1] and not a.exact and a.name == method
    assert np.array_equal(np.unique(a.labels), np.arange(20))
    assert np.array_equal(a.labels, canonical_labels(a.labels)[0])
    if method == "kmedoids-clara":
        assert a.medoids is not None and b.medoids is not None
        assert np.array_equal(a.medoids, b.medoids)


@pytest.mark.parametrize("method", SCALABLE)
def test_every_variant_recovers_separated_blobs(method: str) -> None:
    # Separated blobs also give a disconnected neighbour graph: the component handling runs.
    x, y = blobs()
    result = cluster(x, method, k=5, seed=0)
    assert np.array_equal(result.labels, canonical_labels(y)[0])


@pytest.mark.parametrize("family", ["kmedoids", "hierarchical", "spectral"])
def test_family_names_switch_to_the_scalable_variant_above_the_threshold(family: str) -> None:
    x = fixed_archive()
    small = cluster(x, family, k=20, seed=0)
    assert small.exact and small.variant == "exact"
    assert np.array_equal(small.labels, cluster(x, f"{family}-exact", k=20, seed=0).labels)
    large = cluster(x, family, k=20, seed=0, exact_max_samples=len(x) - 1)
    forced = cluster(x, [m for m in SCALABLE if m.startswith(family)][0], k=20, seed=0)
    assert not large.exact and np.array_equal(large.labels, forced.labels)
    assert set(VARIANT_METHODS) >= {f"{family}-exact", forced.name}


def test_clara_medoids_are_members_of_their_own_cluster_and_representatives() -> None:
    x = mixture(900, 6, seed=3)
    result = clara_cluster(x, 12, seed=2, sample_size=200)
    assert result.medoids is not None and np.unique(result.medoids).size == 12
    for c, m in enumerate(result.medoids):
        assert result.labels[m] == c
    assert [r.index for r in representatives(x, result)] == result.medoids.tolist()
    # every vector is with its nearest medoid
    d = np.linalg.norm(x[:, None, :] - x[result.medoids][None], axis=2)
    assert np.array_equal(np.argmin(d, axis=1), result.labels)


def test_clara_loss_is_close_to_exact_kmedoids_on_a_small_set() -> None:
    x = mixture(1500, 8, seed=5)
    exact = cluster(x, "kmedoids-exact", k=15, seed=0)
    assert exact.medoids is not None
    best_exact = kmedoids_loss(x, exact.medoids)
    for seed in range(3):
        clara = clara_cluster(x, 15, seed=seed, sample_size=600)
        assert clara.medoids is not None
        assert kmedoids_loss(x, clara.medoids) <= 1.02 * best_exact


def test_clara_keeps_the_best_sample_of_several() -> None:
    x = mixture(1200, 5, seed=8)
    one = clara_cluster(x, 10, seed=1, sample_size=150, samples=1)
    many = clara_cluster(x, 10, seed=1, sample_size=150, samples=6)
    assert one.medoids is not None and many.medoids is not None
    assert kmedoids_loss(x, many.medoids) <= kmedoids_loss(x, one.medoids)


def test_scalable_representatives_are_matched_back_by_index() -> None:
    x, _ = blobs(4, sizes=(10, 10, 10))
    x = np.repeat(x, 2, axis=0)  # equal vectors with different genomes
    archive = Archive()
    archive.append(
        genomes=random_genomes(np.random.default_rng(0), len(x)),
        seeds=np.arange(len(x)),
        vectors=x,
        generation=0,
    )
    for method in SCALABLE:
        result, members = taxonomy(archive, method, k=3, seed=0)
        assert result.name == method and len(members) == 3
        for m in members:
            i = m.representative.index
            assert 0 <= i < len(x) and result.labels[i] == m.representative.cluster
            assert np.array_equal(m.entry.genome, archive.genomes[i]) and m.entry.seed == i


def test_nearest_medoid_kernel_matches_numpy() -> None:
    x = np.random.default_rng(2).normal(size=(300, 7))
    x[5] = x[9]  # a vector equidistant to two medoids: the lower position wins
    meds = np.array([9, 5, 40, 77])
    labels, dist = _nearest_medoid(x, meds)
    d = np.sqrt(((x[:, None, :] - x[meds][None]) ** 2).sum(-1))
    assert np.array_equal(labels, np.argmin(d, axis=1)) and np.allclose(dist, d.min(axis=1))
    assert labels[5] == 0 and labels[9] == 0


def test_top_eigenvectors_match_a_dense_eigendecomposition() -> None:
    # several components: the largest solved by Lanczos, the small ones densely
    parts = [mixture(900, 4, seed=1), mixture(60, 4, seed=2) + 50, mixture(30, 4, seed=3) - 50]
    x = np.concatenate(parts)
    g = knn_graph(x, 10, include_self=True)
    adj = sp.csr_matrix(0.5 * (g + g.T))
    # as scipy's (and so scikit-learn's) normalised Laplacian: self-loops are ignored
    a = adj.toarray()
    np.fill_diagonal(a, 0.0)
    deg = a.sum(axis=1)
    dense = a / np.sqrt(np.outer(deg, deg))
    ref_w, ref_v = np.linalg.eigh(dense)
    ref_w, ref_v = ref_w[::-1][:8], ref_v[:, ::-1][:, :8]
    w, v = _top_eigenvectors(adj, 8, np.random.default_rng(0), tol=1e-10)
    assert np.allclose(w, ref_w, atol=1e-8)
    parts_count = sp.csgraph.connected_components(adj, directed=False)[0]
    assert parts_count >= 3  # one eigenvalue 1 per component
    assert np.allclose(w[:parts_count], 1.0) and w[parts_count] < 1.0 - 1e-6
    # the eigenvectors (scaled by 1/sqrt(degree)) span the same space as the reference
    u = v * np.sqrt(deg)[:, None]
    q = np.linalg.qr(u)[0]
    assert np.allclose(q @ (q.T @ ref_v), ref_v, atol=1e-6)


def test_connect_components_links_the_centroid_tree_by_nearest_pairs() -> None:
    rng = np.random.default_rng(0)
    shifts = (0.0, 20.0, -9.0, 40.0)
    parts = [rng.normal(size=(n, 3)) + s for n, s in zip((40, 30, 12, 25), shifts, strict=True)]
    x = np.concatenate(parts)
    g = knn_graph(x, 4, include_self=False)
    count, comp = sp.csgraph.connected_components(g + g.T, directed=False)
    assert count == 4
    out = connect_components(x, g)
    assert sp.csgraph.connected_components(out, directed=False)[0] == 1
    assert (out != out.T).nnz == 0 and set(np.unique(out.data)) == {1.0}
    added = sp.triu(out - sp.csr_matrix(((g + g.T) > 0).astype(float))).tocoo()
    pairs = sorted(zip(added.row.tolist(), added.col.tolist(), strict=True))
    # the slow twin: SciPy's minimum spanning tree of the centroids, nearest pairs by numpy
    centres = np.stack([x[comp == c].mean(axis=0) for c in range(count)])
    tree = sp.csgraph.minimum_spanning_tree(np.linalg.norm(centres[:, None] - centres, axis=2))
    d = np.linalg.norm(x[:, None] - x[None], axis=2)
    expected = []
    for a, b in zip(*tree.nonzero(), strict=True):
        ia, ib = np.flatnonzero(comp == a), np.flatnonzero(comp == b)
        r, s = np.unravel_index(np.argmin(d[np.ix_(ia, ib)]), (ia.size, ib.size))
        expected.append(tuple(sorted((int(ia[r]), int(ib[s])))))
    assert pairs == sorted(expected)


@pytest.mark.parametrize("k", [2, 7, 20])
def test_compiled_structured_ward_merges_as_scikit_learn(k: int) -> None:
    from sklearn.cluster import AgglomerativeClustering

    from swarmatlas.clustering.ward import ward_labels

    for x in (fixed_archive(), mixture(700, 5, seed=4)):
        graph = connect_components(x, knn_graph(x, 10, include_self=False))
        model = AgglomerativeClustering(n_clusters=k, linkage="ward", connectivity=graph)
        expected = canonical_labels(model.fit_predict(x))[0]
        assert np.array_equal(ward_labels(x, graph, k), expected)


def test_compiled_ward_refuses_a_disconnected_graph() -> None:
    from swarmatlas.clustering.ward import ward_labels

    x, _ = blobs()
    with pytest.raises(ValueError, match="connected"):
        ward_labels(x, knn_graph(x, 3, include_self=False), 5)


def test_spectral_lanczos_limits_its_k_means_starts_only_where_the_work_is_large() -> None:
    from swarmatlas.clustering.scalable import KMEANS_STARTS, kmeans_starts

    assert kmeans_starts(100_000, 20) == KMEANS_STARTS == 10  # the measured k = 20 runs
    assert kmeans_starts(20_000, 44) == KMEANS_STARTS
    assert kmeans_starts(100_000, 30) == 4
    assert kmeans_starts(100_000, 100) == 1
    assert all(
        kmeans_starts(n, k) >= kmeans_starts(n, k + 1) >= 1
        for n in (10_001, 50_000, 100_000)
        for k in range(2, 100)
    )
