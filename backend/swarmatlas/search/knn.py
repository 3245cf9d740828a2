"""Novelty scoring: mean Euclidean distance to the k nearest *other* archive entries.

Brute force with an exact, fixed-order numba kernel for the squared distances and a numpy
partition for the k smallest: exact (a member's distance to itself is excluded by index, not by
value, so duplicates count as distance-0 neighbours, as in the reference's k + 1 query) and
byte-for-byte deterministic. 100 queries against 5000 x 15 take a few milliseconds.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def _sq_distances(queries: np.ndarray, points: np.ndarray) -> np.ndarray:  # pragma: no cover
    """``(m, D), (n, D) -> (m, n)`` squared Euclidean distances, summed in dimension order."""
    m, dim = queries.shape
    n = points.shape[0]
    out = np.empty((m, n))
    for i in range(m):
        for j in range(n):
            acc = 0.0
            for d in range(dim):
                diff = queries[i, d] - points[j, d]
                acc += diff * diff
            out[i, j] = acc
    return out


def sq_distances(queries: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Squared Euclidean distances ``(m, n) float64`` between ``(m, D)`` and ``(n, D)`` rows."""
    q = np.ascontiguousarray(queries, dtype=np.float64)
    p = np.ascontiguousarray(points, dtype=np.float64)
    if q.ndim != 2 or p.ndim != 2 or q.shape[1] != p.shape[1]:
        raise ValueError(f"need (m, D) and (n, D) arrays, got {q.shape} and {p.shape}")
    return _sq_distances(q, p)


def novelty_scores(vectors: np.ndarray, query_indices: np.ndarray, k: int) -> np.ndarray:
    """Novelty of some archive entries against the whole archive.

    novelty(i) = mean distance from vectors[i] to its k nearest entries other than i itself
    (entry i is excluded by index). With fewer than k other entries, the mean is over all of
    them; a lone entry scores 0.

    Args:
        vectors: ``(n, D) float64`` all archive vectors (the scored entries included).
        query_indices: ``(m,) int`` indices into ``vectors`` of the entries to score.
        k: number of neighbours, >= 1.

    Returns:
        ``(m,) float64`` novelty scores.
    """
    if k < 1:
        raise ValueError(f"k must be >= 1, got {k}")
    x = np.ascontiguousarray(vectors, dtype=np.float64)
    q = np.asarray(query_indices, dtype=np.int64)
    n = x.shape[0]
    m = q.shape[0]
    k_eff = min(k, n - 1)
    if m == 0:
        return np.zeros(0)
    if k_eff <= 0:
        return np.zeros(m)
    d2 = _sq_distances(x[q], x)
    d2[np.arange(m), q] = np.inf
    nearest = np.partition(d2, k_eff - 1, axis=1)[:, :k_eff]
    # Sorting the k values fixes the summation order regardless of the partition's internals.
    nearest.sort(axis=1)
    return np.sqrt(nearest).sum(axis=1) / k_eff


def novelty_scores_reference(vectors: np.ndarray, query_indices: np.ndarray, k: int) -> np.ndarray:
    """Slow, obviously-correct version of :func:`novelty_scores` for tests."""
    x = np.asarray(vectors, dtype=np.float64)
    out = []
    for i in np.asarray(query_indices):
        others = np.delete(x, i, axis=0)
        if len(others) == 0:
            out.append(0.0)
            continue
        dist = np.sort(np.sqrt(((others - x[i]) ** 2).sum(axis=1)))
        out.append(float(dist[:k].mean()))
    return np.array(out)
