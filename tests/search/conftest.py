"""Synthetic evaluators for search tests: deterministic vectors without simulating."""

from __future__ import annotations

import numpy as np
import pytest

_W = np.random.default_rng(123).normal(size=(9, 15))


def synthetic_vectors(genomes: np.ndarray, seeds: np.ndarray, dim: int = 15) -> np.ndarray:
    """A smooth, deterministic stand-in for simulate + represent: ``(B, 9), (B,) -> (B, dim)``."""
    g = np.asarray(genomes, dtype=np.float64)
    noise = (np.asarray(seeds, dtype=np.int64) % 1000)[:, None] * 1e-4
    return np.sin(g @ _W[:, :dim] * 2.0) + noise


@pytest.fixture
def evaluate():
    return synthetic_vectors
