"""What every clustering variant shares: the result type, the input check, canonical labels."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DEFAULT_K = 20


class ClusterError(ValueError):
    """Bad clustering input: unknown method, k out of range, malformed vectors."""


@dataclass(frozen=True)
class Clustering:
    """A partition of n vectors.

    Attributes:
        method: the method family, one of ``kmedoids``, ``hierarchical``, ``spectral``.
        k: number of clusters.
        seed: the seed it was computed with.
        labels: ``(n,) int64`` cluster of each vector, canonical numbering (see
            :func:`canonical_labels`).
        medoids: ``(k,) int64`` index of each cluster's medoid (k-medoids only, else None).
        variant: how it was computed: ``exact`` (the paper's algorithm on all pairs) or the
            large-archive variant ``clara``, ``knn`` or ``lanczos`` (see
            :mod:`swarmatlas.clustering.variants`).
    """

    method: str
    k: int
    seed: int
    labels: np.ndarray
    medoids: np.ndarray | None = None
    variant: str = "exact"

    @property
    def exact(self) -> bool:
        """True when the paper's exact algorithm ran (the default up to 10,000 vectors)."""
        return self.variant == "exact"

    @property
    def name(self) -> str:
        """The explicit method name that reproduces this result, e.g. ``kmedoids-clara``."""
        return f"{self.method}-{self.variant}"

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
    """Renumber labels by first appearance: cluster 0 holds the first vector, cluster 1 the
    first vector not in cluster 0, and so on, so equal partitions always give equal labels.

    Returns:
        (new labels ``(n,) int64``, old->new map ``(max old + 1,) int64``, -1 for absent).
    """
    lab = np.asarray(labels, dtype=np.int64)
    _, first = np.unique(lab, return_index=True)
    old_in_order = lab[np.sort(first)]
    mapping = np.full(int(lab.max()) + 1, -1, dtype=np.int64)
    mapping[old_in_order] = np.arange(old_in_order.size)
    return mapping[lab], mapping
