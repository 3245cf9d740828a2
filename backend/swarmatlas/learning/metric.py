"""A metric learned from labels: NeighborhoodComponentsAnalysis, blended with the identity.

Behaviour vectors are standardised first (:class:`~swarmatlas.learning.suggest.Scale`); the
metric is a linear map ``M`` of standardised vectors (distances are ``|M (z - z')|``). With few
labels NCA overfits, so it is blended with the identity: ``M = w A + (1 - w) I`` with
``w = n / (n + FEW)`` for ``n`` labelled examples, and ``A`` rescaled to the identity's size
(``|A|_F = sqrt(D)``) so the blend mixes shapes, not scales.

The classes NCA separates are the labels; labels with a single discovery (a person often saves
one example of a behaviour) are pooled into one class of "other behaviours", since a class of
one has no neighbour of its own to be drawn to. Learning starts once there are 2 classes with 2
discoveries each: for example 2 "Random" discoveries (what bores the person) and 2 behaviours
they named, or 2 labels with 2 discoveries each.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

#: Labelled examples at which the learned map and the identity weigh the same.
FEW = 20
#: What learning needs: at least MIN_LABELS labels with MIN_EXAMPLES examples each.
MIN_LABELS = 2
MIN_EXAMPLES = 2


@dataclass(frozen=True)
class Metric:
    """A linear map of standardised vectors and where it came from."""

    matrix: np.ndarray  # (D, D)
    kind: Literal["identity", "nca"]
    labels: int  # distinct labels it learned from
    examples: int  # labelled examples it learned from
    weight: float  # the weight of the learned part (0 for the identity)

    def apply(self, standardised: np.ndarray) -> np.ndarray:
        """``(N, D)`` standardised vectors in the metric's space."""
        return np.asarray(standardised, dtype=np.float64) @ self.matrix.T

    def to_json(self) -> dict[str, object]:
        return {
            "matrix": self.matrix.tolist(),
            "kind": self.kind,
            "labels": self.labels,
            "examples": self.examples,
            "weight": self.weight,
        }

    @classmethod
    def from_json(cls, data: dict[str, object]) -> Metric:
        return cls(
            matrix=np.asarray(data["matrix"], dtype=np.float64),
            kind="nca" if data["kind"] == "nca" else "identity",
            labels=int(data["labels"]),  # type: ignore[call-overload]
            examples=int(data["examples"]),  # type: ignore[call-overload]
            weight=float(data["weight"]),  # type: ignore[arg-type]
        )


def identity_metric(dim: int) -> Metric:
    return Metric(np.eye(dim), "identity", 0, 0, 0.0)


#: The class of the labels that have one discovery each.
OTHER = "\x00other behaviours"


def classes(labels: Sequence[str]) -> list[str]:
    """Each example's class: its label, or :data:`OTHER` for a label with one discovery."""
    counts: dict[str, int] = {}
    for label in labels:
        counts[label] = counts.get(label, 0) + 1
    return [label if counts[label] >= MIN_EXAMPLES else OTHER for label in labels]


def learnable(labels: Sequence[str]) -> list[str]:
    """The classes with at least MIN_EXAMPLES examples, if there are MIN_LABELS of them."""
    counts: dict[str, int] = {}
    for c in classes(labels):
        counts[c] = counts.get(c, 0) + 1
    usable = [c for c, n in counts.items() if n >= MIN_EXAMPLES]
    return usable if len(usable) >= MIN_LABELS else []


def fit_metric(standardised: np.ndarray, labels: Sequence[str], *, seed: int) -> Metric | None:
    """NCA on the labelled examples (classes as above), blended with the identity; None when
    the labels do not allow learning yet (fewer than 2 classes with 2 examples each)."""
    from sklearn.neighbors import NeighborhoodComponentsAnalysis

    z = np.atleast_2d(np.asarray(standardised, dtype=np.float64))
    usable = learnable(labels)
    if not usable:
        return None
    cls = classes(labels)
    keep = np.array([c in usable for c in cls])
    x, y = z[keep], np.array([usable.index(c) for c, k in zip(cls, keep, strict=True) if k])
    dim = z.shape[1]
    nca = NeighborhoodComponentsAnalysis(init="identity", max_iter=100, random_state=seed)
    nca.fit(x, y)
    a = np.asarray(nca.components_, dtype=np.float64)
    norm = np.linalg.norm(a)
    a = a * (np.sqrt(dim) / norm) if norm > 0 else np.eye(dim)
    n = int(keep.sum())
    w = n / (n + FEW)
    return Metric(w * a + (1.0 - w) * np.eye(dim), "nca", len(usable), n, w)
