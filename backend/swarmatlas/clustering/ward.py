"""Structured Ward (merges only along a connectivity graph) as one compiled loop.

The same algorithm as scikit-learn's ``ward_tree`` with a connectivity matrix, which runs its
merge loop in Python (about 1 ms per merge on this machine: minutes at 100,000): a heap of
``(inertia, row, col)`` tuples, the inertia of a pair computed with scikit-learn's formula and
operation order (``compute_ward_dist``), stale pairs skipped, and a merged cluster's
neighbours the current clusters of its children's neighbours. Heap order is a total order on
the tuples, so the merges (and the partition) are the same as scikit-learn's; a test checks it.
Current clusters are found by union-find with path halving instead of climbing the tree.
"""

from __future__ import annotations

import heapq

import numpy as np
import scipy.sparse as sp
from numba import njit

from swarmatlas.clustering.base import canonical_labels


@njit(cache=True)
def _pair_inertia(
    m1: np.ndarray, m2: np.ndarray, row: int, col: int
) -> float:  # pragma: no cover - compiled
    """scikit-learn's ``compute_ward_dist`` for one pair, in its operation order."""
    n = (m1[row] * m1[col]) / (m1[row] + m1[col])
    pa = 0.0
    for d in range(m2.shape[1]):
        diff = m2[row, d] / m1[row] - m2[col, d] / m1[col]
        pa += diff * diff
    return pa * n


@njit(cache=True)
def _find(root: np.ndarray, node: int) -> int:  # pragma: no cover - compiled
    while root[node] != node:
        root[node] = root[root[node]]
        node = root[node]
    return node


@njit(cache=True)
def _ward_children(
    x: np.ndarray, indptr: np.ndarray, indices: np.ndarray
) -> np.ndarray:  # pragma: no cover - compiled
    """``(n - 1, 2) int64`` the pair merged at each step (merge s creates node n + s).

    Args:
        x: ``(n, D) float64``; indptr, indices: a symmetric, connected CSR graph.
    """
    n, dim = x.shape
    n_nodes = 2 * n - 1
    m1 = np.zeros(n_nodes)
    m1[:n] = 1.0
    m2 = np.zeros((n_nodes, dim))
    m2[:n] = x
    root = np.arange(n_nodes)
    active = np.ones(n_nodes, dtype=np.bool_)
    mark = np.full(n_nodes, -1, dtype=np.int64)
    # neighbour lists: leaves from the CSR graph, merged nodes from a growing pool
    start = np.zeros(n_nodes + 1, dtype=np.int64)
    stop = np.zeros(n_nodes + 1, dtype=np.int64)
    pool = np.empty(max(16, indices.size), dtype=np.int64)
    used = 0
    heap = [(0.0, 0, 0)]
    heap.pop()
    for row in range(n):
        for p in range(indptr[row], indptr[row + 1]):
            col = indices[p]
            if col < row:
                heap.append((_pair_inertia(m1, m2, row, col), row, col))
    heapq.heapify(heap)
    children = np.empty((n - 1, 2), dtype=np.int64)
    for k in range(n, n_nodes):
        i = j = -1
        while heap:
            _, a, b = heapq.heappop(heap)
            if active[a] and active[b]:
                i, j = a, b
                break
        if i < 0:
            return children[: k - n]  # the graph was not connected
        children[k - n, 0] = i
        children[k - n, 1] = j
        active[i] = active[j] = False
        root[i] = k
        root[j] = k
        m1[k] = m1[i] + m1[j]
        for d in range(dim):
            m2[k, d] = m2[i, d] + m2[j, d]
        mark[k] = k
        start[k] = used
        for node in (i, j):
            if node < n:
                lo, hi, src = indptr[node], indptr[node + 1], indices
            else:
                lo, hi, src = start[node], stop[node], pool
            for p in range(lo, hi):
                head = _find(root, src[p])
                if mark[head] != k:
                    mark[head] = k
                    if used == pool.size:
                        bigger = np.empty(2 * pool.size, dtype=np.int64)
                        bigger[:used] = pool[:used]
                        pool = bigger
                        src = pool if node >= n else src
                    pool[used] = head
                    used += 1
        stop[k] = used
        for p in range(start[k], stop[k]):
            col = pool[p]
            heapq.heappush(heap, (_pair_inertia(m1, m2, k, col), k, col))
    return children


def ward_labels(x: np.ndarray, graph: sp.csr_matrix, k: int) -> np.ndarray:
    """Canonical ``(n,) int64`` labels of the k clusters left when the last k - 1 merges of
    structured Ward on ``graph`` (symmetric and connected) are undone, as scikit-learn's
    ``AgglomerativeClustering(connectivity=graph, linkage="ward")``."""
    n = x.shape[0]
    g = sp.csr_matrix(graph)
    g.sort_indices()
    children = _ward_children(
        np.ascontiguousarray(x, dtype=np.float64),
        g.indptr.astype(np.int64),
        g.indices.astype(np.int64),
    )
    if children.shape[0] != n - 1:
        raise ValueError("the connectivity graph must be connected")
    return canonical_labels(_cut(children, n, k))[0]


@njit(cache=True)
def _cut(children: np.ndarray, n: int, k: int) -> np.ndarray:  # pragma: no cover - compiled
    """``(n,)`` the topmost kept ancestor of each leaf when only the first n - k merges count
    (what scikit-learn's ``_hc_cut`` gets by undoing the last k - 1)."""
    top = np.arange(2 * n - 1)
    for s in range(n - k - 1, -1, -1):  # parents before children: ids only grow upwards
        top[children[s, 0]] = top[n + s]
        top[children[s, 1]] = top[n + s]
    return top[:n].copy()
