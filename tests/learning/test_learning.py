"""Learning from labels: suggestions with calibrated confidence, the NCA metric, the choosers."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.learning import (
    Scale,
    boring_mask,
    fit_label_model,
    fit_metric,
    identity_metric,
    most_novel,
    new_to_you,
)
from swarmatlas.learning.metric import Metric


def blobs(rng: np.random.Generator, centres: np.ndarray, n: int, spread: float) -> np.ndarray:
    return np.concatenate(
        [c + spread * rng.standard_normal((n, centres.shape[1])) for c in centres]
    )


def test_suggestions_rank_the_nearest_labels_and_sum_to_one() -> None:
    rng = np.random.default_rng(0)
    centres = np.array([[0.0, 0.0], [5.0, 0.0], [0.0, 5.0]])
    x = blobs(rng, centres, 6, 0.3)
    labels = [name for name in ("a", "b", "c") for _ in range(6)]
    model = fit_label_model(x, labels, scale=Scale.of(x))
    assert model.calibrated
    probs = model.probabilities(centres)
    assert np.allclose(probs.sum(axis=1), 1.0)
    assert [row[0][0] for row in model.suggest(centres)] == ["a", "b", "c"]
    assert all(len(row) == 3 for row in model.suggest(centres))
    twins = np.array([[0.0, 0.1], [0.0, -0.1], [5.0, 0.1], [5.0, -0.1]])
    even = fit_label_model(twins, ["a", "a", "b", "b"], scale=Scale.of(twins))
    between = even.suggest(np.array([[2.5, 0.0]]))[0]  # exactly as near to both
    assert {between[0][0], between[1][0]} == {"a", "b"}
    assert between[0][1] == pytest.approx(0.5) and between[1][1] == pytest.approx(0.5)


def test_confidence_is_calibrated_on_the_examples_themselves() -> None:
    """Well-separated labels give confident suggestions; overlapping ones do not."""
    rng = np.random.default_rng(1)
    centres = np.array([[0.0, 0.0], [3.0, 0.0]])
    labels = [name for name in ("a", "b") for _ in range(20)]
    far = blobs(rng, centres, 20, 0.2)
    near = blobs(rng, centres, 20, 2.0)
    scale = Scale(mean=np.zeros(2), std=np.ones(2))
    sure = fit_label_model(far, labels, scale=scale).probabilities(far).max(axis=1).mean()
    unsure = fit_label_model(near, labels, scale=scale).probabilities(near).max(axis=1).mean()
    assert sure > 0.95 and unsure < 0.8
    q = blobs(np.random.default_rng(2), centres, 200, 2.0)
    truth = np.repeat([0, 1], 200)
    p = fit_label_model(near, labels, scale=scale).probabilities(q)
    accuracy = float((p.argmax(axis=1) == truth).mean())
    assert abs(p.max(axis=1).mean() - accuracy) < 0.12  # stated confidence ~ hit rate


def test_one_example_per_label_is_not_calibrated_and_still_suggests() -> None:
    x = np.array([[0.0, 0.0], [1.0, 1.0]])
    model = fit_label_model(x, ["a", "b"], scale=Scale.of(x))
    assert not model.calibrated and model.suggest(x[:1])[0][0][0] == "a"
    with pytest.raises(ValueError, match="as many labels as vectors"):
        fit_label_model(x, ["a"], scale=Scale.of(x))


def test_scale_standardises_and_keeps_constant_dimensions() -> None:
    x = np.array([[1.0, 5.0], [3.0, 5.0]])
    s = Scale.of(x)
    assert np.allclose(s.apply(x), [[-1.0, 0.0], [1.0, 0.0]])


def test_the_metric_needs_two_classes_with_two_examples_each() -> None:
    z = np.zeros((3, 2))
    assert fit_metric(z, ["a", "a", "b"], seed=0) is None
    assert fit_metric(z[:2], ["a", "b"], seed=0) is None
    rng = np.random.default_rng(0)
    z4 = rng.standard_normal((4, 2))
    # one-of-a-kind labels learn together, as "other behaviours" against the bored ones
    pooled = fit_metric(z4, ["Random", "Random", "Snake", "Flail"], seed=0)
    assert pooled is not None and pooled.labels == 2 and pooled.examples == 4


def test_nca_learns_to_ignore_a_noisy_dimension_and_blends_with_the_identity() -> None:
    rng = np.random.default_rng(3)
    n = 30
    informative = np.repeat([0.0, 1.0], n)[:, None] + 0.1 * rng.standard_normal((2 * n, 1))
    noise = 5.0 * rng.standard_normal((2 * n, 1))
    z = np.hstack([informative, noise])
    labels = ["a"] * n + ["b"] * n
    metric = fit_metric(z, labels, seed=0)
    assert metric is not None and metric.kind == "nca"
    assert metric.labels == 2 and metric.examples == 2 * n
    assert metric.weight == pytest.approx(2 * n / (2 * n + 20))
    m = metric.matrix
    assert np.linalg.norm(m[:, 0]) > np.linalg.norm(m[:, 1])  # the signal weighs more
    again = fit_metric(z, labels, seed=0)
    assert again is not None and np.array_equal(again.matrix, metric.matrix)  # deterministic
    back = Metric.from_json(metric.to_json())
    assert np.array_equal(back.matrix, metric.matrix) and back.kind == "nca"
    assert np.array_equal(identity_metric(3).apply(np.eye(3)), np.eye(3))


def test_most_novel_keeps_order_and_respects_what_may_be_shown() -> None:
    nov = np.array([0.1, 0.9, 0.5, 0.9, 0.3])
    assert most_novel(nov, 3).tolist() == [1, 3, 2]
    allowed = np.array([True, False, True, True, True])
    assert most_novel(nov, 3, allowed=allowed).tolist() == [3, 2, 4]
    assert most_novel(nov, 3, allowed=np.zeros(5, dtype=bool)).tolist() == [1]


def test_new_to_you_avoids_what_was_seen_and_spreads_its_picks() -> None:
    points = np.array([[0.0, 0.0], [0.1, 0.0], [5.0, 0.0], [5.1, 0.0], [0.0, 5.0]])
    nov = np.array([1.0, 1.0, 0.9, 0.9, 0.5])
    picks = new_to_you(points, nov, np.zeros((0, 2)), 3)
    assert picks[0] == 0 and 1 not in picks[:2]  # the second pick is not the first's twin
    seen = np.array([[0.0, 0.0]])
    assert new_to_you(points, nov, seen, 1)[0] in (2, 3)  # far from what was seen wins
    # a tight generation that moved on: every member is many spacings from what was seen, yet
    # being the nearest to it still costs (most-novel would show member 0)
    line = np.array([[0.0, 0.0], [0.0, 0.1], [0.0, 0.2], [0.0, 0.3]])
    nov4 = np.array([1.0, 0.8, 0.8, 0.8])
    assert most_novel(nov4, 1)[0] == 0
    assert new_to_you(line, nov4, np.array([[0.0, -0.5]]), 1)[0] == 3
    allowed = np.array([False, False, False, False, True])
    assert new_to_you(points, nov, seen, 2, allowed=allowed).tolist() == [4]


def test_boring_means_nearest_to_a_random_discovery() -> None:
    labelled = np.array([[0.0, 0.0], [0.2, 0.0], [5.0, 5.0], [5.2, 5.0]])
    is_random = np.array([True, True, False, False])
    points = np.array([[0.1, 0.0], [5.1, 5.0], [2.5, 2.5]])
    assert boring_mask(points, labelled, is_random).tolist() == [True, False, False]
    assert not boring_mask(points, labelled, np.zeros(4, dtype=bool)).any()
