"""Novelty scoring against a slow reference."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.search.knn import novelty_scores, novelty_scores_reference, sq_distances


@pytest.mark.parametrize(("n", "k"), [(50, 1), (300, 14), (20, 19), (10, 30)])
def test_novelty_matches_the_reference(n: int, k: int) -> None:
    x = np.random.default_rng(n).normal(size=(n, 15))
    q = np.arange(n - 7, n) if n > 7 else np.arange(n)
    assert np.allclose(novelty_scores(x, q, k), novelty_scores_reference(x, q, k), rtol=1e-12)


def test_self_is_excluded_but_duplicates_count_as_zero_distance() -> None:
    x = np.array([[0.0, 0.0], [0.0, 0.0], [3.0, 4.0]])
    assert novelty_scores(x, np.array([0]), 1)[0] == 0.0  # its twin, not itself
    assert novelty_scores(x, np.array([2]), 2)[0] == pytest.approx(5.0)
    assert novelty_scores(x, np.array([0]), 2)[0] == pytest.approx(2.5)


def test_lone_entry_scores_zero_and_bad_k_is_refused() -> None:
    assert novelty_scores(np.ones((1, 3)), np.array([0]), 14).tolist() == [0.0]
    with pytest.raises(ValueError, match="k must be >= 1"):
        novelty_scores(np.ones((3, 3)), np.array([0]), 0)


def test_squared_distances_are_exact() -> None:
    a = np.random.default_rng(0).normal(size=(7, 5))
    b = np.random.default_rng(1).normal(size=(9, 5))
    ref = ((a[:, None, :] - b[None, :, :]) ** 2).sum(-1)
    assert np.allclose(sq_distances(a, b), ref, rtol=1e-13)
    assert np.all(np.diag(sq_distances(a, a)) == 0.0)
