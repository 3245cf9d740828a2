"""Label suggestions: which saved behaviours a new one is nearest, with calibrated confidence.

A :class:`LabelModel` is fitted on labelled behaviour vectors (a taxonomy's discoveries, or the
paper's gallery as a prior). Vectors are standardised by a fixed reference scale (so distances
do not depend on how many discoveries there are) and optionally mapped by a learned metric. For a
query the score of a label is ``exp(-d / T)`` with ``d`` its nearest example's distance; the
scores are normalised over labels. The temperature ``T`` is calibrated on the model's own
examples: it maximises the leave-one-out likelihood of each example's true label (a grid over
multiples of the typical nearest-neighbour distance), so "0.8" means about 80 % of such
suggestions were right on the taxonomy itself.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

#: Temperature multipliers of the typical nearest-neighbour distance the calibration tries.
TEMPERATURES = np.geomspace(0.05, 20.0, 41)


@dataclass(frozen=True)
class Scale:
    """Standardisation of a representation's vectors: ``(v - mean) / std`` per dimension."""

    mean: np.ndarray  # (D,)
    std: np.ndarray  # (D,), > 0

    @classmethod
    def of(cls, vectors: np.ndarray) -> Scale:
        """The scale of reference vectors ``(N, D)`` (a constant dimension gets std 1)."""
        v = np.asarray(vectors, dtype=np.float64)
        std = v.std(axis=0)
        return cls(mean=v.mean(axis=0), std=np.where(std > 1e-12, std, 1.0))

    def apply(self, vectors: np.ndarray) -> np.ndarray:
        return (np.asarray(vectors, dtype=np.float64) - self.mean) / self.std


def pairwise(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distances ``(len(a), len(b))`` between row vectors."""
    sq = (a * a).sum(1)[:, None] + (b * b).sum(1)[None, :] - 2.0 * a @ b.T
    return np.sqrt(np.maximum(sq, 0.0))


def _label_distances(d: np.ndarray, codes: np.ndarray, n_labels: int) -> np.ndarray:
    """``(Q, L)``: each query's distance to its nearest example of each label (inf if none)."""
    out = np.full((d.shape[0], n_labels), np.inf)
    for code in range(n_labels):
        cols = codes == code
        if cols.any():
            out[:, code] = d[:, cols].min(axis=1)
    return out


def _probabilities(label_d: np.ndarray, temperature: float) -> np.ndarray:
    """Scores ``exp(-d / T)`` normalised over labels, computed stably: ``(Q, L)``."""
    z = -label_d / temperature
    z -= z.max(axis=1, keepdims=True)
    p = np.exp(z)
    return p / p.sum(axis=1, keepdims=True)


@dataclass(frozen=True)
class LabelModel:
    """Labelled examples in a (standardised, maybe learned) space, and a calibrated temperature.

    Attributes:
        labels: the distinct labels, in first-seen order.
        points: ``(N, D')`` the examples in the model's space.
        codes: ``(N,)`` each example's index into ``labels``.
        temperature: the calibrated ``T`` (distance units of the space).
        calibrated: whether ``T`` came from leave-one-out data (else the typical distance).
    """

    labels: tuple[str, ...]
    points: np.ndarray
    codes: np.ndarray
    scale: Scale
    transform: np.ndarray | None
    temperature: float
    calibrated: bool

    def embed(self, vectors: np.ndarray) -> np.ndarray:
        """Vectors ``(Q, D)`` in the model's space ``(Q, D')``."""
        z = self.scale.apply(np.atleast_2d(vectors))
        return z if self.transform is None else z @ self.transform.T

    def probabilities(self, vectors: np.ndarray) -> np.ndarray:
        """``(Q, L)`` the calibrated probability of each label for each query."""
        d = pairwise(self.embed(vectors), self.points)
        return _probabilities(_label_distances(d, self.codes, len(self.labels)), self.temperature)

    def suggest(self, vectors: np.ndarray, k: int = 3) -> list[list[tuple[str, float]]]:
        """The ``k`` most probable labels of each query, most probable first."""
        p = self.probabilities(vectors)
        order = np.argsort(-p, axis=1, kind="stable")[:, :k]
        return [[(self.labels[j], float(p[i, j])) for j in row] for i, row in enumerate(order)]


def fit_label_model(
    vectors: np.ndarray,
    labels: Sequence[str],
    *,
    scale: Scale,
    transform: np.ndarray | None = None,
) -> LabelModel:
    """A model of labelled vectors ``(N, D)``; at least one example.

    Raises:
        ValueError: no examples, or vectors and labels of different lengths.
    """
    v = np.atleast_2d(np.asarray(vectors, dtype=np.float64))
    if len(labels) == 0 or v.shape[0] != len(labels):
        raise ValueError(f"need as many labels as vectors (>= 1), got {len(labels)} and {v.shape}")
    names = tuple(dict.fromkeys(labels))
    codes = np.array([names.index(x) for x in labels], dtype=np.int64)
    z = scale.apply(v)
    points = z if transform is None else z @ transform.T
    temperature, calibrated = _calibrate(points, codes, len(names))
    return LabelModel(names, points, codes, scale, transform, temperature, calibrated)


def typical_distance(points: np.ndarray) -> float:
    """The median nearest-neighbour distance of points ``(N, D)`` (1.0 when undefined)."""
    if points.shape[0] < 2:
        return 1.0
    d = pairwise(points, points)
    np.fill_diagonal(d, np.inf)
    nn = d.min(axis=1)
    nn = nn[np.isfinite(nn) & (nn > 0)]
    return float(np.median(nn)) if nn.size else 1.0


def _calibrate(points: np.ndarray, codes: np.ndarray, n_labels: int) -> tuple[float, bool]:
    """Leave-one-out temperature: the most likely ``T`` of the examples' own labels."""
    d = pairwise(points, points)
    np.fill_diagonal(d, np.inf)
    typical = typical_distance(points)
    counts = np.bincount(codes, minlength=n_labels)
    usable = counts[codes] >= 2  # its label is still among the others when it is left out
    if n_labels < 2 or usable.sum() < 2:
        return typical, False
    label_d = _label_distances(d[usable], codes, n_labels)
    best, best_ll = typical, -np.inf
    for t in TEMPERATURES * typical:
        p = _probabilities(label_d, float(t))[np.arange(usable.sum()), codes[usable]]
        ll = float(np.log(np.maximum(p, 1e-12)).sum())
        if ll > best_ll + 1e-12:
            best, best_ll = float(t), ll
    return best, True
