"""Nearest-neighbour graphs for the large-archive variants, built without any n x n matrix.

The k-nearest-neighbour search is scikit-learn's (a k-d tree for D <= 15, blocked brute force
above), exact, so the graph is a function of the vectors alone. A disconnected graph is linked
along a spanning tree of its components (the minimum spanning tree of their centroids), each
link the exact nearest pair of vectors between two components, found by numba kernels that
stream over the vectors: memory O(n). (scikit-learn's own fix for a disconnected Ward graph
allocates a dense block per pair of components, up to n^2 / 4 floats: 20 GB at 100,000.)
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numba import njit, prange
from scipy.sparse.csgraph import connected_components


def knn_graph(x: np.ndarray, n_neighbors: int, *, include_self: bool) -> sp.csr_matrix:
    """``(n, n)`` 0/1 connectivity (row i marks the neighbours of i), not symmetric.

    Args:
        x: ``(n, D) float64`` vectors.
        n_neighbors: neighbours per row, capped at ``n - 1`` (``n`` with ``include_self``).
        include_self: count each vector as its own nearest neighbour (scikit-learn's
            ``SpectralClustering`` does; Ward's connectivity does not).
    """
    from sklearn.neighbors import NearestNeighbors

    n = x.shape[0]
    kk = min(n_neighbors, n if include_self else n - 1)
    nn = NearestNeighbors(n_neighbors=kk, algorithm="auto", n_jobs=-1).fit(x)
    graph = nn.kneighbors_graph(x if include_self else None, mode="connectivity")
    return sp.csr_matrix(graph)


@njit(cache=True)
def _centroid_tree(centres: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """Prim's minimum spanning tree of ``(C, D)`` points without a distance matrix: ``(C - 1,
    2) int64`` edges (parent, child) in the order they join, ties to the lower index."""
    count, dim = centres.shape
    best = np.full(count, np.inf)
    parent = np.zeros(count, dtype=np.int64)
    done = np.zeros(count, dtype=np.bool_)
    edges = np.empty((count - 1, 2), dtype=np.int64)
    current = 0
    done[0] = True
    for e in range(count - 1):
        for j in range(count):
            if done[j]:
                continue
            acc = 0.0
            for d in range(dim):
                diff = centres[current, d] - centres[j, d]
                acc += diff * diff
            if acc < best[j]:
                best[j] = acc
                parent[j] = current
        nxt = -1
        for j in range(count):
            if not done[j] and (nxt < 0 or best[j] < best[nxt]):
                nxt = j
        done[nxt] = True
        edges[e, 0] = parent[nxt]
        edges[e, 1] = nxt
        current = nxt
    return edges


@njit(cache=True, parallel=True)
def _nearest_pair(
    x: np.ndarray, a: np.ndarray, b: np.ndarray
) -> tuple[int, int]:  # pragma: no cover - compiled
    """The closest ``(i in a, j in b)`` (lowest positions on ties), streaming over ``a x b``."""
    dim = x.shape[1]
    best_d = np.empty(a.size)
    best_j = np.empty(a.size, dtype=np.int64)
    for r in prange(a.size):
        i = a[r]
        bd = np.inf
        bj = 0
        for s in range(b.size):
            j = b[s]
            acc = 0.0
            for d in range(dim):
                diff = x[i, d] - x[j, d]
                acc += diff * diff
            if acc < bd:
                bd = acc
                bj = s
        best_d[r] = bd
        best_j[r] = bj
    r = int(np.argmin(best_d))
    return a[r], b[best_j[r]]


def connect_components(x: np.ndarray, graph: sp.csr_matrix) -> sp.csr_matrix:
    """The symmetric graph, plus one edge per link of a spanning tree of its components.

    The components are linked along the minimum spanning tree of their centroids; each link
    is the exact nearest pair of vectors between its two components. Time O(C^2 D) for C
    components plus O(|a| |b| D) per link, memory O(n): no distance matrix.

    Args:
        x: ``(n, D) float64`` the vectors of the graph's nodes.
        graph: ``(n, n)`` sparse connectivity.

    Returns:
        ``(n, n)`` CSR, symmetric, connected, 0/1 values.
    """
    g = sp.csr_matrix(graph + graph.T, dtype=np.float64)
    g.data[:] = 1.0
    count, component = connected_components(g, directed=False)
    if count == 1:
        return g
    order = np.argsort(component, kind="stable")
    bounds = np.searchsorted(component[order], np.arange(count + 1))
    members = [order[bounds[c] : bounds[c + 1]] for c in range(count)]
    centres = np.stack([x[m].mean(axis=0) for m in members])
    pairs = [_nearest_pair(x, members[a], members[b]) for a, b in _centroid_tree(centres)]
    src = np.array([p[0] for p in pairs], dtype=np.int64)
    dst = np.array([p[1] for p in pairs], dtype=np.int64)
    extra = sp.csr_matrix(
        (np.ones(2 * src.size), (np.r_[src, dst], np.r_[dst, src])), shape=g.shape
    )
    g = sp.csr_matrix(g + extra)
    g.data[:] = 1.0
    return g
