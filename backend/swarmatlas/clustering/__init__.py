"""Clustering archives into a taxonomy: k-medoids, Ward hierarchical, spectral + representatives."""

from swarmatlas.clustering.methods import (
    DEFAULT_K,
    METHODS,
    ClusterError,
    Clustering,
    cluster,
)
from swarmatlas.clustering.representatives import (
    Representative,
    TaxonomyMember,
    representatives,
    taxonomy,
)

__all__ = [
    "DEFAULT_K",
    "METHODS",
    "ClusterError",
    "Clustering",
    "Representative",
    "TaxonomyMember",
    "cluster",
    "representatives",
    "taxonomy",
]
