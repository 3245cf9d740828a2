"""Guided discovery's choice: typical members of unseen regions, steered by what the person did."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.learning import guided
from swarmatlas.learning.guided import (
    REASON_INTEREST,
    REASON_NEAR_SAVED,
    REASON_UNEXPLORED,
    choose_round,
    fit_interest,
    member_density,
    prepare_pool,
    reference_sample,
)


def mixture(seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eight dense blobs (200 members each, spread 0.3) on a ring of radius 10, plus 40 sparse
    outliers far out (radius 20-40): ``(points, blob of each row or -1, blob centres)``."""
    rng = np.random.default_rng(seed)
    angles = np.arange(8) * 2 * np.pi / 8
    centres = 10.0 * np.c_[np.cos(angles), np.sin(angles), np.zeros((8, 2))]
    blobs = [c + 0.3 * rng.standard_normal((200, 4)) for c in centres]
    direction = rng.standard_normal((40, 4))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    outliers = direction * rng.uniform(20, 40, size=(40, 1))
    points = np.concatenate([*blobs, outliers])
    owner = np.r_[np.repeat(np.arange(8), 200), np.full(40, -1)]
    order = rng.permutation(len(points))  # blob members and outliers interleaved by row
    return points[order], owner[order], centres


def test_first_picks_are_the_centres_of_the_dense_blobs_not_the_outliers() -> None:
    points, owner, centres = mixture()
    picks = choose_round(points, np.empty((0, 4)), n=8, seed=0)
    chosen = [p.index for p in picks]
    assert sorted(owner[chosen]) == list(range(8))  # one pick in every blob, none an outlier
    for i in chosen:  # near the blob's centre, not at its edge (spread 0.3 in 4 dims)
        assert np.linalg.norm(points[i] - centres[owner[i]]) < 0.6
    assert all(p.reason == REASON_UNEXPLORED for p in picks)


def test_the_same_inputs_and_seed_give_the_same_picks() -> None:
    points, _, _ = mixture(1)
    seen = points[:5]
    a = choose_round(points, seen, n=8, seed=3)
    b = choose_round(points.copy(), seen.copy(), n=8, seed=3)
    assert a == b


def test_picks_stay_away_from_what_was_seen() -> None:
    points, owner, _ = mixture()
    first_of = {b: int(np.flatnonzero(owner == b)[0]) for b in range(5)}
    seen = points[list(first_of.values())]  # one member of blobs 0-4 was shown
    picks = choose_round(points, seen, n=3, seed=0)
    assert sorted(owner[[p.index for p in picks]]) == [5, 6, 7]


def test_passed_over_regions_are_lowered_by_the_interest_model() -> None:
    points, owner, _ = mixture()
    rng = np.random.default_rng(5)
    judged = np.r_[
        rng.choice(np.flatnonzero(owner == 0), 3), rng.choice(np.flatnonzero(owner == 1), 3)
    ]
    interesting = owner[judged] == 1  # blob 1 saved, blob 0 passed over
    model = fit_interest(points[judged], interesting, seed=0)
    assert model is not None
    p = model.predict(points)
    assert p[owner == 0].mean() < 0.5 < p[owner == 1].mean()
    # with nothing else seen, a blob 0 member loses to the other blobs once the model speaks
    unseen = choose_round(points, np.empty((0, 4)), n=8, interest=p, seed=0)
    assert owner[unseen[-1].index] == 0
    assert any(x.reason == REASON_INTEREST for x in unseen)


def test_interest_needs_some_judgement() -> None:
    assert fit_interest(np.zeros((1, 3)), np.array([False]), seed=0) is None


def test_focus_picks_near_the_focus() -> None:
    points, owner, centres = mixture()
    picks = choose_round(points, centres[:1], n=4, focus=centres[3:4], seed=0)
    assert all(owner[p.index] == 3 for p in picks)
    assert all(p.reason == REASON_NEAR_SAVED for p in picks)
    assert len({p.index for p in picks}) == 4


def test_allowed_limits_the_choice_and_fewer_members_give_all_of_them() -> None:
    points, _, _ = mixture()
    allowed = np.zeros(len(points), dtype=bool)
    allowed[[3, 9, 11]] = True
    picks = choose_round(points, np.empty((0, 4)), n=8, allowed=allowed, seed=0)
    assert sorted(p.index for p in picks) == [3, 9, 11]
    assert choose_round(points, np.empty((0, 4)), n=8, allowed=~np.ones(len(points), bool)) == []
    assert choose_round(points, np.empty((0, 4)), n=0) == []
    one = choose_round(points[:1], np.empty((0, 4)), n=8)
    assert [p.index for p in one] == [0]


def test_prepared_pool_equals_the_one_computed_inside_and_per_block_densities_append() -> None:
    points, _, _ = mixture(2)
    prepared = prepare_pool(points, seed=4)
    assert choose_round(points, points[:3], n=8, seed=4, prepared=prepared) == choose_round(
        points, points[:3], n=8, seed=4
    )
    ref = reference_sample(points, seed=4)
    blocks = np.concatenate([member_density(b, ref) for b in np.array_split(points, 3)])
    assert np.array_equal(blocks, member_density(points, ref))


@pytest.mark.parametrize("dim", [1, 15, 32])
def test_picks_are_distinct_allowed_rows_in_any_dimension(dim: int) -> None:
    rng = np.random.default_rng(dim)
    points = rng.standard_normal((500, dim))
    picks = choose_round(points, points[:10], n=8, seed=0)
    rows = [p.index for p in picks]
    assert len(set(rows)) == 8 and all(0 <= r < 500 for r in rows)
    assert all(np.isfinite(p.score) for p in picks)


def test_reference_sample_is_bounded_and_seeded() -> None:
    points = np.random.default_rng(0).standard_normal((guided.DENSITY_SAMPLE + 10, 2))
    a, b = reference_sample(points, seed=1), reference_sample(points, seed=1)
    assert len(a) == guided.DENSITY_SAMPLE and np.array_equal(a, b)
    assert not np.array_equal(a, reference_sample(points, seed=2))


@pytest.mark.parametrize("k", [1, 11, 40])
def test_nearest_distances_are_the_k_smallest_of_each_row_ties_and_twins_included(k: int) -> None:
    rng = np.random.default_rng(3)
    ref = np.round(rng.standard_normal((40, 5)), 1)  # coarse values: many equal distances
    points = np.concatenate([ref[:7], np.round(rng.standard_normal((2100, 5)), 1)])  # twins
    got = guided._knn_distances(points, ref, k)
    d2 = ((points[:, None, :] - ref[None, :, :]) ** 2).sum(axis=2)
    want = np.sort(np.sqrt(d2), axis=1)[:, :k]
    assert got.shape == (len(points), k)
    np.testing.assert_allclose(got, want, atol=1e-6)  # |x|^2 + |y|^2 - 2xy rounds near 0
    assert np.all(np.diff(got, axis=1) >= 0)
    assert np.all(got[:7, 0] <= 1e-6)  # a twin of a reference row is at distance 0
