"""Clustering an archive's behaviour vectors into k clusters (spec §8, decisions table).

Methods (all on the raw vectors, Euclidean):

- ``kmedoids``: FasterPAM (``kmedoids`` package) on the exact pairwise distance matrix,
  ``init="random"`` with ``random_state=seed`` and one thread (``n_cpu=1``), so a seed fixes
  the result; the medoids are real archive members.
- ``hierarchical``: scikit-learn Ward agglomerative clustering (deterministic, no seed).
- ``spectral``: scikit-learn spectral clustering, ``affinity="nearest_neighbors"`` (10
  neighbours), ``random_state=seed`` (fixes both the eigensolver start and the k-means step).

Labels are renumbered canonically: cluster 0 holds the first vector, cluster 1 the first vector
not in cluster 0, and so on, so equal partitions always give equal labels.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

METHODS: tuple[str, ...] = ("kmedoids", "hierarchical", "spectral")
DEFAULT_K = 20
SPECTRAL_NEIGHBOURS = 10


class ClusterError(ValueError):
    """Bad clustering input: unknown method, k out of range, malformed vectors."""


@dataclass(frozen=True)
class Clustering:
    """A partition of n vectors.

    Attributes:
        method: one of :data:`METHODS`.
        k: number of clusters.
        seed: the seed it was computed with.
        labels: ``(n,) int64`` cluster of each vector, canonical numbering (see module doc).
        medoids: ``(k,) int64`` index of each cluster's medoid (kmedoids only, else None).
    """

    method: str
    k: int
    seed: int
    labels: np.ndarray
    medoids: np.ndarray | None = None

    def members(self, cluster: int) -> np.ndarray:
        """Indices ``(m,) int64`` of the vectors in one cluster, ascending."""
        return np.nonzero(self.labels == cluster)[0]

    def sizes(self) -> np.ndarray:
        """``(k,) int64`` number of members of each cluster."""
        return np.bincount(self.labels, minlength=self.k).astype(np.int64)


def check_vectors(vectors: np.ndarray, k: int) -> np.ndarray:
    """Validate ``(n, D)`` finite vectors and ``2 <= k <= n``; returns float64 contiguous."""
    x = np.ascontiguousarray(vectors, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] < 1:
        raise ClusterError(f"vectors must have shape (n, D), got {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ClusterError("vectors must be finite (no NaN or inf)")
    if isinstance(k, bool) or not isinstance(k, int | np.integer) or not 2 <= k <= x.shape[0]:
        raise ClusterError(f"k must be an integer in [2, n = {x.shape[0]}], got {k!r}")
    return x


def canonical_labels(labels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Renumber labels by first appearance; returns (new labels ``(n,)``, old->new map)."""
    lab = np.asarray(labels, dtype=np.int64)
    _, first = np.unique(lab, return_index=True)
    old_in_order = lab[np.sort(first)]
    mapping = np.full(int(lab.max()) + 1, -1, dtype=np.int64)
    mapping[old_in_order] = np.arange(old_in_order.size)
    return mapping[lab], mapping


@njit(cache=True, parallel=True)
def _pairwise(x: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """``(n, D) -> (n, n)`` Euclidean distances; each pair summed in dimension order once."""
    n, dim = x.shape
    out = np.zeros((n, n))
    for i in prange(n):
        for j in range(i):
            acc = 0.0
            for d in range(dim):
                diff = x[i, d] - x[j, d]
                acc += diff * diff
            dist = np.sqrt(acc)
            out[i, j] = dist
            out[j, i] = dist
    return out


def distance_matrix(vectors: np.ndarray) -> np.ndarray:
    """Exact Euclidean distances ``(n, n) float64``: zero diagonal, exactly symmetric, and the
    same bytes on any number of threads (every pair is computed once, in a fixed order)."""
    return _pairwise(np.ascontiguousarray(vectors, dtype=np.float64))


def kmedoids_cluster(
    vectors: np.ndarray, k: int = DEFAULT_K, *, seed: int = 0, max_iter: int = 100
) -> Clustering:
    """FasterPAM k-medoids; deterministic for a seed."""
    import kmedoids

    x = check_vectors(vectors, k)
    result = kmedoids.fasterpam(
        distance_matrix(x), int(k), max_iter=max_iter, init="random", random_state=seed, n_cpu=1
    )
    labels, mapping = canonical_labels(np.asarray(result.labels, dtype=np.int64))
    old_medoids = np.asarray(result.medoids, dtype=np.int64)
    medoids = np.empty(int(k), dtype=np.int64)
    medoids[mapping[np.arange(int(k))]] = old_medoids
    return Clustering("kmedoids", int(k), seed, labels, medoids)


def hierarchical_cluster(vectors: np.ndarray, k: int = DEFAULT_K, *, seed: int = 0) -> Clustering:
    """Ward agglomerative clustering; ``seed`` is recorded only (Ward is deterministic)."""
    from sklearn.cluster import AgglomerativeClustering

    x = check_vectors(vectors, k)
    labels = AgglomerativeClustering(n_clusters=int(k), linkage="ward").fit_predict(x)
    return Clustering("hierarchical", int(k), seed, canonical_labels(labels)[0])


def spectral_cluster(
    vectors: np.ndarray,
    k: int = DEFAULT_K,
    *,
    seed: int = 0,
    n_neighbors: int = SPECTRAL_NEIGHBOURS,
) -> Clustering:
    """Spectral clustering on a nearest-neighbours affinity graph; deterministic for a seed."""
    from sklearn.cluster import SpectralClustering

    x = check_vectors(vectors, k)
    model = SpectralClustering(
        n_clusters=int(k),
        affinity="nearest_neighbors",
        n_neighbors=min(n_neighbors, x.shape[0] - 1),
        random_state=seed,
        n_jobs=1,
    )
    with warnings.catch_warnings():
        # A disconnected neighbour graph is normal for archives with separated behaviours.
        warnings.filterwarnings("ignore", message="Graph is not fully connected")
        labels = model.fit_predict(x)
    return Clustering("spectral", int(k), seed, canonical_labels(labels)[0])


def cluster(
    vectors: np.ndarray, method: str = "kmedoids", *, k: int = DEFAULT_K, seed: int = 0
) -> Clustering:
    """Cluster ``(n, D)`` vectors with one of :data:`METHODS`.

    Raises:
        ClusterError: unknown method (the message lists them), bad k or vectors.
    """
    if method == "kmedoids":
        return kmedoids_cluster(vectors, k, seed=seed)
    if method == "hierarchical":
        return hierarchical_cluster(vectors, k, seed=seed)
    if method == "spectral":
        return spectral_cluster(vectors, k, seed=seed)
    raise ClusterError(f"unknown clustering method {method!r}; allowed: {', '.join(METHODS)}")
