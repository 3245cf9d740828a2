"""Guided's coverage chooser: one exemplar per region of the pool that nothing seen covers."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.learning.guided import REASON_INTEREST, REASON_UNEXPLORED
from swarmatlas.learning.guided_cover import cover_round


def two_clusters(seed: int = 0, size: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """Two clusters of ``size`` (spread 1, 3 dims) 20 apart, rows interleaved:
    ``(points, cluster of each row)``."""
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((size, 3))
    b = rng.standard_normal((size, 3)) + np.array([20.0, 0.0, 0.0])
    owner = np.r_[np.zeros(size, dtype=int), np.ones(size, dtype=int)]
    order = rng.permutation(2 * size)
    return np.concatenate([a, b])[order], owner[order]


def rows(picks: list) -> list[int]:
    return [p.index for p in picks]


def test_the_same_generator_seed_gives_the_same_picks_and_another_seed_may_not() -> None:
    points = np.random.default_rng(3).standard_normal((2000, 8))
    seen = points[:20]
    a = cover_round(points, seen, n=8, rng=np.random.default_rng(5))
    b = cover_round(points.copy(), seen.copy(), n=8, rng=np.random.default_rng(5))
    assert a == b  # rows, reasons, sentences and scores
    others = [rows(cover_round(points, seen, n=8, rng=np.random.default_rng(s))) for s in range(6)]
    assert any(o != rows(a) for o in others)  # the draws do depend on the generator


@pytest.mark.parametrize("seed", range(5))
def test_with_one_cluster_covered_by_what_was_seen_the_picks_come_from_the_other(
    seed: int,
) -> None:
    points, owner = two_clusters(seed)
    in_a = np.flatnonzero(owner == 0)
    seen_rows, twins = in_a[:200], in_a[200:]
    # cluster 0 is covered: half of it was seen, the other half are near-twins of those
    jitter = 0.01 * np.random.default_rng(seed).standard_normal((200, 3))
    points[twins] = points[seen_rows] + jitter
    allowed = np.ones(len(points), dtype=bool)
    allowed[seen_rows] = False
    picks = cover_round(
        points, points[seen_rows], n=8, rng=np.random.default_rng(seed), allowed=allowed
    )
    assert len(picks) == 8 and len(set(rows(picks))) == 8
    assert set(owner[rows(picks)]) == {1}
    assert all(p.reason == REASON_UNEXPLORED and p.score > 0 for p in picks)
    # with nothing seen, both clusters are regions to cover
    both = cover_round(points, np.empty((0, 3)), n=8, rng=np.random.default_rng(seed))
    assert set(owner[rows(both)]) == {0, 1}


@pytest.mark.parametrize("seed", range(5))
def test_the_region_of_zero_weight_members_is_avoided(seed: int) -> None:
    points, owner = two_clusters(seed)
    weight = np.where(owner == 0, 0.0, 0.9)  # cluster 0 is like what the person passed over
    picks = cover_round(
        points, np.empty((0, 3)), n=8, rng=np.random.default_rng(seed), weight=weight
    )
    assert set(owner[rows(picks)]) == {1}
    assert all(p.reason == REASON_INTEREST and "90%" in p.detail for p in picks)


def test_picks_are_allowed_members_only_and_n_above_the_allowed_gives_all_of_them() -> None:
    points, owner = two_clusters(1)
    allowed = owner == 0
    picks = cover_round(
        points, np.empty((0, 3)), n=8, rng=np.random.default_rng(0), allowed=allowed
    )
    assert len(set(rows(picks))) == 8 and allowed[rows(picks)].all()
    few = np.zeros(len(points), dtype=bool)
    few[[3, 9, 11]] = True
    picks = cover_round(points, points[:5], n=8, rng=np.random.default_rng(0), allowed=few)
    assert sorted(rows(picks)) == [3, 9, 11]
    none = np.zeros(len(points), dtype=bool)
    assert cover_round(points, points[:5], n=8, rng=np.random.default_rng(0), allowed=none) == []
    assert cover_round(points, points[:5], n=0, rng=np.random.default_rng(0)) == []
    assert rows(cover_round(points[:1], np.empty((0, 3)), n=8, rng=np.random.default_rng(0))) == [0]


def test_a_pool_seen_entirely_still_gives_distinct_picks() -> None:
    # every row sits on a fixed centre (no distance left to draw by): no division by zero
    points = np.random.default_rng(2).standard_normal((50, 4))
    picks = cover_round(points, points, n=8, rng=np.random.default_rng(0))
    assert len(set(rows(picks))) == 8
    assert all(np.isfinite(p.score) for p in picks)


def test_the_sentence_names_the_region_share_of_the_pool() -> None:
    points, _ = two_clusters(0)
    picks = cover_round(points, np.empty((0, 3)), n=2, rng=np.random.default_rng(0))
    # two free centres and nothing seen: each covers one cluster, half the pool
    assert sorted(round(p.score) for p in picks) == [400, 400]
    assert all("50.0% of the pool" in p.detail for p in picks)
