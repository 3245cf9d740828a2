"""How much memory a clustering needs, and the check that refuses what cannot fit.

:func:`estimate_memory` bounds the peak resident memory a clustering adds to its process (the
vectors it is handed already loaded), from models fitted to peaks measured with
``python -m swarmatlas.clustering.probe`` (``VmHWM`` in a fresh process, on real
handcrafted-aware archives and on Gaussian mixtures of dimension 5 to 512), times
:data:`MARGIN`, plus :data:`OVERHEAD`:

- ``kmedoids-exact``: the ``n x n`` float64 distance matrix, ``8 n^2`` (80 GB at 100,000).
- ``hierarchical-exact``: SciPy's condensed distances and the copy its nearest-neighbour chain
  works on, ``2 x 4 n^2``.
- ``spectral-exact``: the sparse LU factors of the shift-invert eigensolver; their fill-in grew
  as about ``3.2 n^2`` bytes, the model takes ``6 n^2``.
- ``kmedoids-clara``: one sample's distance matrix, ``8 m^2`` (m = 4,000: 128 MB), plus O(n).
- ``hierarchical-knn``: the neighbour graph, the merge heap and neighbour lists (about 120
  bytes per graph edge) and the cluster sums ``(2n, D)`` float64.
- ``spectral-lanczos``: the graph and its Laplacian, the Lanczos basis ``n x (2k + 1)`` and the
  k-means copies ``n x 4k`` float64.

:func:`check_budget` runs that before anything is allocated and raises
:class:`ClusteringBudgetError` naming the field to change (``samples`` or ``k``) and what would
fit. :func:`max_samples` and :func:`max_k` give the largest sizes a budget admits.
"""

from __future__ import annotations

import math

from swarmatlas.clustering.base import DEFAULT_K, ClusterError
from swarmatlas.clustering.variants import (
    EXACT_MAX_SAMPLES,
    VARIANTS,
    resolve_method,
    scalable_method,
)

GIB = 2**30
#: The default budget for one clustering: 4 GiB (a 24 GiB machine shared by several users).
DEFAULT_MEMORY_BUDGET = 4 * GIB
MARGIN = 1.25
OVERHEAD = 64 * 2**20  # allocator slack; a first call also loads numba caches
#: Largest archive measured to run here within 2 minutes and 4 GiB with every family name
#: (k = 20, 15-dimensional vectors; benchmarks/bench_cluster_scale.py).
TESTED_MAX_SAMPLES = 100_000
_NEIGHBOURS = 10
_SEARCH_CAP = 10**9


class ClusteringBudgetError(ClusterError):
    """A clustering that would not fit the memory budget, refused before it allocates.

    Attributes:
        field: ``"samples"`` or ``"k"``: the input to change.
        method: the explicit method name that was checked, e.g. ``kmedoids-exact``.
        estimate: bytes the clustering would need; budget: bytes allowed.
        allowed: the largest value of ``field`` that fits (0 when none does).
    """

    def __init__(
        self, field: str, message: str, *, method: str, estimate: int, budget: int, allowed: int
    ) -> None:
        super().__init__(message)
        self.field = field
        self.method = method
        self.estimate = estimate
        self.budget = budget
        self.allowed = allowed


def _model(variant_name: str, n: float, dim: float, k: float) -> float:
    """Peak bytes before margin and overhead for an explicit variant name."""
    vectors = 8.0 * n * dim
    if variant_name in ("kmedoids-exact", "hierarchical-exact"):
        return 8.0 * n * n + 64.0 * n + vectors
    if variant_name == "spectral-exact":
        return 6.0 * n * n + 200.0 * n * _NEIGHBOURS + 8.0 * n * 5 * k + vectors
    if variant_name == "kmedoids-clara":
        from swarmatlas.clustering.scalable import clara_sample_size

        m = float(clara_sample_size(int(n), int(k)))
        return 8.0 * m * m + 8.0 * m * dim + 64.0 * n + 8.0 * n * k + vectors
    if variant_name == "hierarchical-knn":
        return 120.0 * n * _NEIGHBOURS + 16.0 * n * dim + vectors
    if variant_name == "spectral-lanczos":
        ncv = max(2 * k + 1, 20)
        return 150.0 * n * _NEIGHBOURS + 8.0 * n * (ncv + 4 * k) + vectors
    raise ClusterError(f"no memory model for {variant_name!r}")


def estimate_memory(method: str, n_samples: int, dim: int, k: int = DEFAULT_K) -> int:
    """Bytes of peak memory ``method`` adds when clustering ``(n_samples, dim)`` vectors.

    A family name is estimated as the variant it runs at that size (exact up to
    :data:`~swarmatlas.clustering.variants.EXACT_MAX_SAMPLES`).

    Raises:
        ClusterError: unknown method.
    """
    family, variant = resolve_method(method, n_samples)
    raw = _model(f"{family}-{variant}", float(n_samples), float(dim), float(k))
    return int(math.ceil(MARGIN * raw + OVERHEAD))


def _largest(fits, lo: int, hi: int) -> int:
    """Largest x in [lo, hi] with fits(x), for a fits that is monotone decreasing; lo - 1 if
    none."""
    if not fits(lo):
        return lo - 1
    while lo < hi:
        mid = (lo + hi + 1) // 2
        lo, hi = (mid, hi) if fits(mid) else (lo, mid - 1)
    return lo


def max_samples(
    method: str, dim: int, k: int = DEFAULT_K, *, budget: int = DEFAULT_MEMORY_BUDGET
) -> int:
    """The largest archive ``method`` can cluster within ``budget`` bytes (0: none), at most
    10^9. For a family name both of its regions count (exact up to 10,000, scalable above)."""

    def fits_as(name: str):
        return lambda n: estimate_memory(name, n, dim, k) <= budget

    lo = max(int(k), 2)
    if method in VARIANTS:
        exact = f"{method}-{VARIANTS[method][0]}"
        above = _largest(fits_as(scalable_method(method)), EXACT_MAX_SAMPLES + 1, _SEARCH_CAP)
        if above > EXACT_MAX_SAMPLES:
            return above
        largest = _largest(fits_as(exact), lo, EXACT_MAX_SAMPLES)
    else:
        resolve_method(method, lo)  # unknown names raise
        largest = _largest(fits_as(method), lo, _SEARCH_CAP)
    return largest if largest >= lo else 0


def max_k(method: str, n_samples: int, dim: int, *, budget: int = DEFAULT_MEMORY_BUDGET) -> int:
    """The largest k (at most ``n_samples``) that fits ``budget`` for this archive; 1 if none."""
    return _largest(
        lambda k: estimate_memory(method, n_samples, dim, k) <= budget, 2, max(2, n_samples)
    )


def _gib(nbytes: float) -> str:
    if nbytes < GIB:
        return f"{nbytes / 2**20:.3g} MiB"
    return f"{nbytes / GIB:.3g} GiB"


def check_budget(
    method: str,
    n_samples: int,
    dim: int,
    k: int = DEFAULT_K,
    *,
    budget: int = DEFAULT_MEMORY_BUDGET,
) -> int:
    """Refuse, before anything is allocated, a clustering whose estimate exceeds ``budget``.

    Returns:
        The estimate in bytes (it fits).

    Raises:
        ClusteringBudgetError: ``field`` is ``"k"`` when this archive would fit with fewer
            clusters, else ``"samples"``; the message says what is needed, the budget, and what
            would fit (another method, or at most so many samples / clusters).
        ClusterError: unknown method.
    """
    family, variant = resolve_method(method, n_samples)
    name = f"{family}-{variant}"
    need = estimate_memory(name, n_samples, dim, k)
    if need <= budget:
        return need
    head = f"{n_samples} entries of dimension {dim} with {name}, k = {k}, need about {_gib(need)}"
    tail = f"the memory budget is {_gib(budget)}"
    if estimate_memory(name, n_samples, dim, 2) <= budget:
        allowed = max_k(name, n_samples, dim, budget=budget)
        raise ClusteringBudgetError(
            "k",
            f"k: {head}; {tail}; use at most k = {allowed} clusters",
            method=name, estimate=need, budget=budget, allowed=allowed,
        )  # fmt: skip
    allowed = max_samples(name, dim, k, budget=budget)
    advice = f"at most {allowed} samples" if allowed > 0 else "a larger budget"
    scalable = scalable_method(family)
    if variant == VARIANTS[family][0]:
        other = estimate_memory(scalable, n_samples, dim, k)
        if other <= budget:
            names = (
                f"'{family}' or '{scalable}'" if n_samples > EXACT_MAX_SAMPLES else f"'{scalable}'"
            )
            advice = f"method {names} (about {_gib(other)} here) or {advice}"
    raise ClusteringBudgetError(
        "samples",
        f"samples: {head}; {tail}; use {advice}",
        method=name, estimate=need, budget=budget, allowed=allowed,
    )  # fmt: skip
