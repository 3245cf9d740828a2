"""A fixed archive-like set of vectors shared by the clustering tests."""

from __future__ import annotations

import numpy as np


def fixed_archive() -> np.ndarray:
    """``(471, 15) float64``: 12 blobs of different spreads and sizes, uniform noise, and 25
    exact duplicates (ties), shuffled; the same bytes on every run."""
    rng = np.random.default_rng(20240611)
    centres = rng.uniform(-3, 3, size=(12, 15))
    scales = rng.uniform(0.1, 1.0, size=12)
    sizes = rng.integers(5, 60, size=12)
    parts = [
        c + rng.normal(scale=s, size=(int(n), 15))
        for c, s, n in zip(centres, scales, sizes, strict=True)
    ]
    x = np.concatenate([*parts, rng.uniform(-4, 4, size=(80, 15))])
    x = np.concatenate([x, x[:25]])
    return x[rng.permutation(len(x))]


def blobs(
    seed: int = 0, sizes: tuple[int, ...] = (40, 25, 60, 15, 30), dim: int = 15
) -> tuple[np.ndarray, np.ndarray]:
    """Well separated Gaussian blobs, shuffled; returns (vectors ``(n, dim)``, true labels)."""
    rng = np.random.default_rng(seed)
    centres = rng.normal(size=(len(sizes), dim)) * 10
    x = np.concatenate(
        [c + rng.normal(scale=0.3, size=(n, dim)) for c, n in zip(centres, sizes, strict=True)]
    )
    y = np.repeat(np.arange(len(sizes)), sizes)
    order = rng.permutation(len(y))
    return x[order], y[order]
