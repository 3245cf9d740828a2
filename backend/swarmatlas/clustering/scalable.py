"""The large-archive variants: no n x n matrix, memory linear in n (see ``variants.py``).

All randomness comes from ``derive_rng(seed, Purpose.CLUSTER_...)``; the BLAS and OpenMP
pools are held to one thread where floating-point sums would otherwise depend on the thread
count (and where two cores shared with other work made ARPACK and k-means 10x slower).
"""

from __future__ import annotations

import warnings

import numpy as np
import scipy.sparse as sp
from numba import njit, prange

from swarmatlas.clustering.base import Clustering, canonical_labels, check_vectors
from swarmatlas.clustering.neighbours import connect_components, knn_graph
from swarmatlas.rng import Purpose, derive_rng

CLARA_SAMPLES = 5
CLARA_SAMPLE_SIZE = 4000
WARD_NEIGHBOURS = 10
SPECTRAL_NEIGHBOURS = 10
LANCZOS_TOL = 1e-4
#: k-means on the spectral embedding (n x k) costs about n k^2 per iteration and start; the
#: starts (scikit-learn's 10, at least 1) are limited to this much n k^2 in all, so that k = 100
#: on 100,000 entries stays under 2 minutes (10 starts there take about 80 s, one 8 s).
KMEANS_WORK = 4.0e8
KMEANS_STARTS = 10
#: Components up to this size get a dense eigendecomposition instead of Lanczos.
DENSE_COMPONENT = 500


def clara_sample_size(n_samples: int, k: int) -> int:
    """Vectors per CLARA sample: 4,000 (or 10 k if larger), at most n."""
    return min(n_samples, max(CLARA_SAMPLE_SIZE, 10 * k))


@njit(cache=True, parallel=True)
def _nearest_medoid(
    x: np.ndarray, medoids: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """``(n,) int64`` position in ``medoids`` of each vector's nearest (lowest on ties), and
    ``(n,) float64`` the Euclidean distance to it, each summed in dimension order."""
    n, dim = x.shape
    labels = np.empty(n, dtype=np.int64)
    dist = np.empty(n)
    for i in prange(n):
        best = np.inf
        best_j = 0
        for j in range(medoids.size):
            m = medoids[j]
            acc = 0.0
            for d in range(dim):
                diff = x[i, d] - x[m, d]
                acc += diff * diff
            if acc < best:
                best = acc
                best_j = j
        labels[i] = best_j
        dist[i] = np.sqrt(best)
    return labels, dist


def kmedoids_loss(vectors: np.ndarray, medoids: np.ndarray) -> float:
    """Total k-medoids loss: the sum over all vectors of the distance to the nearest medoid.

    Args:
        vectors: ``(n, D)``; medoids: ``(k,)`` indices into them.
    """
    x = np.ascontiguousarray(vectors, dtype=np.float64)
    return float(_nearest_medoid(x, np.asarray(medoids, dtype=np.int64))[1].sum())


def _medoid_clustering(
    x: np.ndarray, medoids: np.ndarray, k: int, seed: int, variant: str
) -> Clustering:
    """Assign every vector to its nearest medoid; canonical labels, medoids renumbered alike.

    A medoid whose cluster is empty (it duplicates a lower-index medoid) keeps its index and
    takes one of the last cluster numbers, so every number in [0, k) has a medoid.
    """
    meds = np.sort(np.asarray(medoids, dtype=np.int64))
    raw, _ = _nearest_medoid(x, meds)
    labels, mapping = canonical_labels(raw)
    mapping = np.concatenate([mapping, np.full(k - mapping.size, -1, dtype=np.int64)])
    absent = np.flatnonzero(mapping < 0)
    mapping[absent] = np.arange(k - absent.size, k)
    out = np.empty(k, dtype=np.int64)
    out[mapping] = meds
    return Clustering("kmedoids", k, seed, labels, out, variant)


def clara_cluster(
    vectors: np.ndarray,
    k: int,
    *,
    seed: int = 0,
    samples: int = CLARA_SAMPLES,
    sample_size: int | None = None,
    max_iter: int = 100,
) -> Clustering:
    """CLARA k-medoids: FasterPAM on ``samples`` random samples, each scored on all vectors.

    Sample 0 is uniform with FasterPAM's random start; every later sample holds the best medoids
    so far plus uniform others, and FasterPAM starts from those medoids (Kaufman & Rousseeuw's
    CLARA, with FasterPAM inside as in Schubert & Rousseeuw 2021). The medoids with the lowest
    total loss over the whole archive are kept; every vector joins its nearest medoid. Memory:
    ``sample_size^2`` float64 (128 MB for 4,000) plus O(n k).
    """
    import kmedoids

    from swarmatlas.clustering.methods import distance_matrix

    x = check_vectors(vectors, k)
    n, k = x.shape[0], int(k)
    m = clara_sample_size(n, k) if sample_size is None else max(k, min(n, int(sample_size)))
    best: np.ndarray | None = None
    best_loss = np.inf
    for s in range(samples if m < n else 1):
        rng = derive_rng(seed, Purpose.CLUSTER_CLARA, s)
        if best is None:
            idx = np.sort(rng.choice(n, m, replace=False))
            init: int | np.ndarray = k
            start: int | None = int(rng.integers(2**31 - 1))
        else:
            others = np.setdiff1d(np.arange(n), best, assume_unique=True)
            idx = np.sort(np.concatenate([best, rng.choice(others, m - k, replace=False)]))
            init, start = np.searchsorted(idx, best), None
        result = kmedoids.fasterpam(
            distance_matrix(x[idx]), init, max_iter=max_iter, init="random",
            random_state=start, n_cpu=1,
        )  # fmt: skip
        meds = np.sort(idx[np.asarray(result.medoids, dtype=np.int64)])
        loss = kmedoids_loss(x, meds)
        if loss < best_loss:
            best, best_loss = meds, loss
    assert best is not None
    return _medoid_clustering(x, best, k, seed, "clara")


def hierarchical_knn_cluster(
    vectors: np.ndarray, k: int, *, seed: int = 0, n_neighbors: int = WARD_NEIGHBOURS
) -> Clustering:
    """Ward agglomeration restricted to the ``n_neighbors``-NN graph (scikit-learn's structured
    Ward, compiled: ``ward.py``): at each step the pair of *adjacent* clusters with the least
    increase in within-cluster variance merges. Deterministic; ``seed`` is recorded only."""
    from swarmatlas.clustering.ward import ward_labels

    x = check_vectors(vectors, k)
    graph = connect_components(x, knn_graph(x, n_neighbors, include_self=False))
    return Clustering("hierarchical", int(k), seed, ward_labels(x, graph, int(k)), None, "knn")


def _top_eigenvectors(
    adjacency: sp.csr_matrix, k: int, rng: np.random.Generator, tol: float
) -> tuple[np.ndarray, np.ndarray]:
    """The ``k`` largest eigenpairs of ``D^-1/2 A D^-1/2``, component by component.

    The matrix is block diagonal over the graph's components, so its spectrum is the union of
    theirs; solving each block keeps Lanczos away from the repeated eigenvalue 1 (one per
    component) that a single Krylov sequence cannot resolve.

    Returns:
        ``(values (k,), vectors (n, k))``, values descending, ties in component order.
    """
    from scipy.sparse.csgraph import connected_components, laplacian
    from scipy.sparse.linalg import eigsh
    from threadpoolctl import threadpool_limits

    n = adjacency.shape[0]
    lap, dd = laplacian(adjacency, normed=True, return_diag=True)
    norm_adj = sp.csr_matrix(sp.identity(n, format="csr") - lap)
    _, component = connected_components(adjacency, directed=False)
    values, owners, columns = [], [], []
    with threadpool_limits(1):
        for c in range(int(component.max()) + 1):
            rows = np.flatnonzero(component == c)
            block = norm_adj[rows][:, rows]
            want = min(k, rows.size)
            if rows.size <= max(DENSE_COMPONENT, 2 * want + 1):
                w, v = np.linalg.eigh(block.toarray())
                w, v = w[::-1][:want], v[:, ::-1][:, :want]
            else:
                # M + I has the same eigenvectors, spectrum in [0, 2]: its top end is M's.
                shifted = sp.csr_matrix(block + sp.identity(rows.size, format="csr"))
                v0 = rng.uniform(-1.0, 1.0, rows.size)
                w, v = eigsh(shifted, k=want, which="LA", tol=tol, v0=v0)
                order = np.argsort(-w, kind="stable")
                w, v = w[order] - 1.0, v[:, order]
            values.append(w)
            owners.append(np.full(w.size, c))
            columns.append((rows, v))
    vals = np.concatenate(values)
    pick = np.lexsort((np.concatenate(owners), -vals))[:k]
    vectors = np.zeros((n, k))
    offsets = np.cumsum([0] + [w.size for w in values])
    for out_col, j in enumerate(pick):
        c = int(np.searchsorted(offsets, j, side="right") - 1)
        rows, v = columns[c]
        vectors[rows, out_col] = v[:, j - offsets[c]]
    return vals[pick], vectors / dd[:, None]


def spectral_lanczos_cluster(
    vectors: np.ndarray,
    k: int,
    *,
    seed: int = 0,
    n_neighbors: int = SPECTRAL_NEIGHBOURS,
    tol: float = LANCZOS_TOL,
) -> Clustering:
    """Spectral clustering as scikit-learn's (10-NN connectivity with self, ``(A + A^T) / 2``,
    normalised Laplacian, k eigenvectors divided by ``sqrt(degree)``, sign-fixed, k-means with
    10 starts) but the eigenvectors come from Lanczos on the sparse matrix, not a sparse LU, and
    large n k^2 gets fewer k-means starts (:func:`kmeans_starts`)."""
    from sklearn.cluster import k_means
    from threadpoolctl import threadpool_limits

    x = check_vectors(vectors, k)
    graph = knn_graph(x, n_neighbors, include_self=True)
    adjacency = sp.csr_matrix(0.5 * (graph + graph.T))
    rng = derive_rng(seed, Purpose.CLUSTER_LANCZOS)
    _, embedding = _top_eigenvectors(adjacency, int(k), rng, tol)
    # scikit-learn's _deterministic_vector_sign_flip: the largest |entry| of each is positive
    top = np.argmax(np.abs(embedding), axis=0)
    embedding *= np.sign(embedding[top, np.arange(embedding.shape[1])])
    with threadpool_limits(1), warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Number of distinct clusters")
        starts = kmeans_starts(x.shape[0], int(k))
        _, labels, _ = k_means(embedding, int(k), random_state=seed, n_init=starts)
    return Clustering("spectral", int(k), seed, canonical_labels(labels)[0], None, "lanczos")


def kmeans_starts(n: int, k: int) -> int:
    """k-means starts on an ``n x k`` spectral embedding: ``KMEANS_WORK / (n k^2)``, clamped to
    [1, 10]. At 100,000 entries: 10 up to k = 20 (so k = 20 gives the bytes it always gave),
    4 at k = 30, 1 from k = 64."""
    return max(1, min(KMEANS_STARTS, int(KMEANS_WORK // max(1, n * k * k))))
