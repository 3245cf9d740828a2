"""Clustering an archive's behaviour vectors into k clusters (spec §8, decisions table).

The exact methods (all on the raw vectors, Euclidean), the paper's algorithms:

- ``kmedoids``: FasterPAM (``kmedoids`` package) on the exact pairwise distance matrix,
  ``init="random"`` with ``random_state=seed`` and one thread (``n_cpu=1``), so a seed fixes
  the result; the medoids are real archive members.
- ``hierarchical``: scikit-learn Ward agglomerative clustering (deterministic, no seed).
- ``spectral``: scikit-learn spectral clustering, ``affinity="nearest_neighbors"`` (10
  neighbours), ``random_state=seed`` (fixes both the eigensolver start and the k-means step).

Above :data:`~swarmatlas.clustering.variants.EXACT_MAX_SAMPLES` vectors the family names run
the large-archive variants of ``scalable.py`` instead (the table in ``variants.py``); every
call first checks its memory estimate against a budget (``budget.py``).

Labels are renumbered canonically: cluster 0 holds the first vector, cluster 1 the first vector
not in cluster 0, and so on, so equal partitions always give equal labels.
"""

from __future__ import annotations

import warnings

import numpy as np
from numba import njit, prange

from swarmatlas.clustering.base import (
    DEFAULT_K,
    ClusterError,
    Clustering,
    canonical_labels,
    check_vectors,
)
from swarmatlas.clustering.budget import DEFAULT_MEMORY_BUDGET, check_budget
from swarmatlas.clustering.variants import (
    ALL_METHODS,
    EXACT_MAX_SAMPLES,
    METHODS,
    resolve_method,
)

__all__ = [
    "ALL_METHODS",
    "DEFAULT_K",
    "METHODS",
    "SPECTRAL_NEIGHBOURS",
    "ClusterError",
    "Clustering",
    "canonical_labels",
    "check_vectors",
    "cluster",
    "distance_matrix",
]

SPECTRAL_NEIGHBOURS = 10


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
    vectors: np.ndarray,
    method: str = "kmedoids",
    *,
    k: int = DEFAULT_K,
    seed: int = 0,
    memory_budget: int | None = DEFAULT_MEMORY_BUDGET,
    exact_max_samples: int = EXACT_MAX_SAMPLES,
) -> Clustering:
    """Cluster ``(n, D)`` vectors with one of :data:`ALL_METHODS`.

    A family name (``kmedoids``, ``hierarchical``, ``spectral``) runs the exact algorithm for
    ``n <= exact_max_samples`` and its large-archive variant above; ``result.variant`` says
    which. Before anything is allocated the memory estimate is checked against
    ``memory_budget`` bytes (None: no check).

    Raises:
        ClusterError: unknown method (the message lists them), bad k or vectors.
        ClusteringBudgetError: the estimate exceeds the budget (names ``samples`` or ``k``).
    """
    from swarmatlas.clustering import scalable

    shape = np.shape(vectors)
    n = int(shape[0]) if len(shape) >= 1 else 0
    family, variant = resolve_method(method, n, exact_max_samples=exact_max_samples)
    x = check_vectors(vectors, k)
    if memory_budget is not None:
        check_budget(f"{family}-{variant}", n, x.shape[1], int(k), budget=memory_budget)
    if variant == "clara":
        return scalable.clara_cluster(x, k, seed=seed)
    if variant == "knn":
        return scalable.hierarchical_knn_cluster(x, k, seed=seed)
    if variant == "lanczos":
        return scalable.spectral_lanczos_cluster(x, k, seed=seed)
    if family == "kmedoids":
        return kmedoids_cluster(x, k, seed=seed)
    if family == "hierarchical":
        return hierarchical_cluster(x, k, seed=seed)
    return spectral_cluster(x, k, seed=seed)
