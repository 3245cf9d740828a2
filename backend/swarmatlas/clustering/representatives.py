"""One representative archive member per cluster, matched back to its genome and seed by index.

Rules (spec §8): ``medoid`` (k-medoids' own medoid, a real member) or ``mean`` (the member
nearest, in Euclidean distance, to the cluster's mean vector; ties go to the lower index). The
default is ``medoid`` for k-medoids and ``mean`` for the other methods, as in the paper. With
``kmedoids-clara`` the medoids are those of the best sample's clusters: real archive members,
each in its own cluster, but not always the exact medoid of the whole cluster.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from swarmatlas.clustering.base import DEFAULT_K, ClusterError, Clustering
from swarmatlas.clustering.budget import DEFAULT_MEMORY_BUDGET
from swarmatlas.clustering.exemplars import GUIDED, guided_clustering
from swarmatlas.clustering.methods import cluster
from swarmatlas.search.archive import Archive, ArchiveEntry

RULES: tuple[str, ...] = ("medoid", "mean")


@dataclass(frozen=True)
class Representative:
    """The member shown for one cluster: ``index`` into the clustered vectors (= archive index)."""

    cluster: int
    index: int
    size: int


@dataclass(frozen=True)
class TaxonomyMember:
    """A representative together with its archive entry (genome, seed, vector, generation)."""

    representative: Representative
    entry: ArchiveEntry

    def to_json(self) -> dict[str, Any]:
        return {
            "cluster": self.representative.cluster,
            "size": self.representative.size,
            "index": self.representative.index,
            **self.entry.to_json(),
        }


def default_rule(method: str) -> str:
    # guided's picks are its representatives, as k-medoids' medoids are
    return "medoid" if method in ("kmedoids", GUIDED) else "mean"


def representatives(
    vectors: np.ndarray, clustering: Clustering, *, rule: str | None = None
) -> list[Representative]:
    """Representatives of every non-empty cluster, in cluster order.

    Args:
        vectors: ``(n, D)`` the vectors that were clustered.
        rule: ``"medoid"``, ``"mean"`` or None for the method's default.

    Raises:
        ClusterError: unknown rule, ``medoid`` without medoids, or mismatched vectors.
    """
    x = np.asarray(vectors, dtype=np.float64)
    rule = default_rule(clustering.method) if rule is None else rule
    if rule not in RULES:
        raise ClusterError(f"unknown representative rule {rule!r}; allowed: {', '.join(RULES)}")
    if x.shape[0] != clustering.labels.shape[0]:
        raise ClusterError(
            f"{x.shape[0]} vectors but the clustering has {clustering.labels.shape[0]} labels"
        )
    if rule == "medoid" and clustering.medoids is None:
        raise ClusterError(f"the {clustering.method} clustering has no medoids; use rule='mean'")
    out = []
    sizes = clustering.sizes()
    for c in range(clustering.k):
        members = clustering.members(c)
        if members.size == 0:
            continue
        if rule == "medoid":
            assert clustering.medoids is not None
            idx = int(clustering.medoids[c])
        else:
            centre = x[members].mean(axis=0)
            dist = np.sqrt(((x[members] - centre) ** 2).sum(axis=1))
            idx = int(members[int(np.argmin(dist))])
        out.append(Representative(cluster=c, index=idx, size=int(sizes[c])))
    return out


def taxonomy(
    archive: Archive,
    method: str = "kmedoids",
    *,
    k: int = DEFAULT_K,
    seed: int = 0,
    rule: str | None = None,
    memory_budget: int | None = DEFAULT_MEMORY_BUDGET,
) -> tuple[Clustering, list[TaxonomyMember]]:
    """Cluster an archive's vectors and return the clustering and its representatives.

    ``method`` is one of the clustering methods or ``guided`` (:mod:`.exemplars`).

    Raises:
        ClusterError: empty archive, unknown method or rule, bad k.
        ClusteringBudgetError: the clustering would not fit ``memory_budget`` bytes.
    """
    if len(archive) == 0:
        raise ClusterError("the archive is empty: nothing to cluster")
    if method == GUIDED:
        result = guided_clustering(archive.vectors, k, seed=seed)
    else:
        result = cluster(archive.vectors, method, k=k, seed=seed, memory_budget=memory_budget)
    reps = representatives(archive.vectors, result, rule=rule)
    return result, [TaxonomyMember(r, archive.entry(r.index)) for r in reps]
