"""Method names: the paper's three families, each exact on small archives, scalable on large.

A *family* name (``kmedoids``, ``hierarchical``, ``spectral``; :data:`METHODS`) means "the
exact algorithm up to :data:`EXACT_MAX_SAMPLES` vectors, the large-archive variant above":

- ``kmedoids``: ``kmedoids-exact`` is FasterPAM on all n x n distances;
  ``kmedoids-clara`` runs FasterPAM on 5 samples of 4,000, assigns every vector to its nearest
  medoid, and keeps the medoids with the lowest total loss over all n.
- ``hierarchical``: ``hierarchical-exact`` is Ward on all pairs; ``hierarchical-knn`` is Ward
  that merges only clusters joined in the 10-nearest-neighbour graph (scikit-learn's structured
  Ward, compiled; its components linked by nearest pairs).
- ``spectral``: ``spectral-exact`` is the 10-NN affinity with the shift-invert ARPACK
  eigensolver at machine precision; ``spectral-lanczos`` is the same affinity, its
  eigenvectors from Lanczos (no factorisation) to a relative tolerance of 1e-4.

The explicit names (:data:`VARIANT_METHODS`) force one variant at any size. The result says
which ran (:attr:`Clustering.variant`), so a taxonomy always records how it was computed.
"""

from __future__ import annotations

from swarmatlas.clustering.base import ClusterError

METHODS: tuple[str, ...] = ("kmedoids", "hierarchical", "spectral")
#: The exact variant and the large-archive variant of each family, in that order.
VARIANTS: dict[str, tuple[str, str]] = {
    "kmedoids": ("exact", "clara"),
    "hierarchical": ("exact", "knn"),
    "spectral": ("exact", "lanczos"),
}
VARIANT_METHODS: tuple[str, ...] = tuple(f"{m}-{v}" for m in METHODS for v in VARIANTS[m])
#: Every name :func:`swarmatlas.clustering.cluster` accepts.
ALL_METHODS: tuple[str, ...] = METHODS + VARIANT_METHODS
#: Family names use the exact algorithm up to this many vectors (the paper's archives are 5,000).
EXACT_MAX_SAMPLES = 10_000


def resolve_method(
    method: str, n_samples: int, *, exact_max_samples: int = EXACT_MAX_SAMPLES
) -> tuple[str, str]:
    """``(family, variant)`` that ``method`` runs on ``n_samples`` vectors.

    Raises:
        ClusterError: unknown method (the message lists the allowed names).
    """
    if method in VARIANTS:
        exact, scalable = VARIANTS[method]
        return method, exact if n_samples <= exact_max_samples else scalable
    family, _, variant = method.partition("-")
    if family in VARIANTS and variant in VARIANTS[family]:
        return family, variant
    raise ClusterError(f"unknown clustering method {method!r}; allowed: {', '.join(ALL_METHODS)}")


def scalable_method(family: str) -> str:
    """The explicit name of a family's large-archive variant, e.g. ``kmedoids-clara``."""
    return f"{family}-{VARIANTS[family][1]}"
