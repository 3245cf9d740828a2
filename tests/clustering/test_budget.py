"""Memory estimates bound what a clustering really takes; what cannot fit is refused first."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.clustering import (
    ALL_METHODS,
    DEFAULT_MEMORY_BUDGET,
    ClusterError,
    ClusteringBudgetError,
    check_budget,
    cluster,
    estimate_memory,
)
from swarmatlas.clustering.budget import GIB, TESTED_MAX_SAMPLES, max_k, max_samples
from swarmatlas.clustering.probe import probe


def test_default_budget_admits_every_family_at_the_tested_size_but_not_exact_kmedoids() -> None:
    assert DEFAULT_MEMORY_BUDGET == 4 * GIB
    for family in ("kmedoids", "hierarchical", "spectral"):
        assert check_budget(family, TESTED_MAX_SAMPLES, 15, 20) <= DEFAULT_MEMORY_BUDGET
        assert check_budget(family, TESTED_MAX_SAMPLES, 512, 100) <= DEFAULT_MEMORY_BUDGET
    with pytest.raises(ClusteringBudgetError) as info:
        check_budget("kmedoids-exact", 100_000, 15, 20)
    err = info.value
    assert isinstance(err, ValueError) and isinstance(err, ClusterError)
    assert err.field == "samples" and err.method == "kmedoids-exact"
    assert err.estimate > 70 * GIB and err.budget == DEFAULT_MEMORY_BUDGET
    assert 15_000 < err.allowed < 25_000
    text = str(err)
    assert text.startswith("samples: 100000 entries")
    assert "the memory budget is 4 GiB" in text
    assert "'kmedoids' or 'kmedoids-clara'" in text and f"at most {err.allowed} samples" in text


def test_exact_families_below_the_threshold_suggest_the_scalable_name_only() -> None:
    with pytest.raises(ClusteringBudgetError, match="use method 'hierarchical-knn'") as info:
        check_budget("hierarchical", 9000, 15, 20, budget=GIB // 4)
    assert info.value.field == "samples" and info.value.method == "hierarchical-exact"


def test_too_many_clusters_is_refused_naming_k() -> None:
    with pytest.raises(ClusteringBudgetError) as info:
        check_budget("spectral", 100_000, 15, 20_000)
    err = info.value
    assert err.field == "k" and err.method == "spectral-lanczos"
    assert str(err).startswith("k: ") and f"at most k = {err.allowed} clusters" in str(err)
    assert estimate_memory("spectral-lanczos", 100_000, 15, err.allowed) <= err.budget
    assert estimate_memory("spectral-lanczos", 100_000, 15, err.allowed + 1) > err.budget


@pytest.mark.parametrize("method", ALL_METHODS)
def test_max_samples_is_the_largest_size_that_passes_the_check(method: str) -> None:
    budget = GIB
    n = max_samples(method, 15, 20, budget=budget)
    assert n > 1000
    check_budget(method, n, 15, 20, budget=budget)
    if n < 10**9:
        with pytest.raises(ClusteringBudgetError):
            check_budget(method, n + 1, 15, 20, budget=budget)


def test_max_k_and_estimates_grow_with_the_inputs() -> None:
    assert max_k("kmedoids-exact", 30_000, 15) == 1  # no k makes 30,000 exact fit 4 GiB
    for method in ALL_METHODS:
        small, big = estimate_memory(method, 20_000, 15), estimate_memory(method, 40_000, 15)
        assert 0 < small < big
        assert estimate_memory(method, 20_000, 15, 100) >= small
    with pytest.raises(ClusterError, match="unknown clustering method"):
        estimate_memory("kmeans", 10, 2)


def test_cluster_refuses_before_it_allocates(monkeypatch) -> None:
    from swarmatlas.clustering import methods

    def explode(*args, **kwargs):
        raise AssertionError("allocated the distance matrix before checking the budget")

    monkeypatch.setattr(methods, "distance_matrix", explode)
    x = np.random.default_rng(0).normal(size=(400, 4))
    with pytest.raises(ClusteringBudgetError) as info:
        cluster(x, "kmedoids", k=5, memory_budget=2**20)
    assert info.value.field == "samples" and "a larger budget" in str(info.value)


@pytest.mark.parametrize("method", ALL_METHODS[3:])
def test_estimate_bounds_the_measured_peak_memory(method: str) -> None:
    # A fresh process: its peak resident memory while clustering, above what it held before.
    n = 2500
    result = probe(method, n, k=20, dim=15, timeout=300)
    assert result.variant == method.split("-")[1] and result.n_samples == n
    assert result.estimate_bytes == estimate_memory(method, n, 15, 20)
    assert 0 < result.peak_bytes <= result.estimate_bytes
    if method.endswith("-exact") and not method.startswith("spectral"):
        assert result.peak_bytes >= 8 * n * n / 2  # the all-pairs matrix really is there
