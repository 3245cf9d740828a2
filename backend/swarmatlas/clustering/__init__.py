"""Clustering archives into a taxonomy: k-medoids, Ward hierarchical, spectral + representatives.

Exact (the paper's algorithms) up to 10,000 vectors, large-archive variants above; every
clustering checks a memory estimate against a budget before it allocates (``budget.py``).
"""

from swarmatlas.clustering.base import DEFAULT_K, ClusterError, Clustering
from swarmatlas.clustering.budget import (
    DEFAULT_MEMORY_BUDGET,
    TESTED_MAX_SAMPLES,
    ClusteringBudgetError,
    check_budget,
    estimate_memory,
    max_k,
    max_samples,
)
from swarmatlas.clustering.methods import cluster
from swarmatlas.clustering.representatives import (
    Representative,
    TaxonomyMember,
    representatives,
    taxonomy,
)
from swarmatlas.clustering.variants import (
    ALL_METHODS,
    EXACT_MAX_SAMPLES,
    METHODS,
    VARIANT_METHODS,
    resolve_method,
)

__all__ = [
    "ALL_METHODS",
    "DEFAULT_K",
    "DEFAULT_MEMORY_BUDGET",
    "EXACT_MAX_SAMPLES",
    "METHODS",
    "TESTED_MAX_SAMPLES",
    "VARIANT_METHODS",
    "ClusterError",
    "Clustering",
    "ClusteringBudgetError",
    "Representative",
    "TaxonomyMember",
    "check_budget",
    "cluster",
    "estimate_memory",
    "max_k",
    "max_samples",
    "representatives",
    "resolve_method",
    "taxonomy",
]
