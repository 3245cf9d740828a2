"""The square arena's 8 symmetries (rotations by quarter turns, reflections), on captures and
on the world. Which type is which never changes: a symmetry moves agents, not their types.

Symmetry ``k`` in 0..7 turns the image ``k % 4`` quarter turns (``rot90`` from the row axis
towards the column axis) and then, for ``k >= 4``, mirrors it left-right. :func:`world_map`
is the same map on world coordinates, so a run turned in the world has the turned capture
(tests/training checks this on real runs). Training turns the agents' positions (the kernel
``swarmatlas.render.motion._turn``, the same map) before capturing, which costs nothing extra.
"""

from __future__ import annotations

import numpy as np

from swarmatlas.render._input import WORLD_SIZE

N_SYMMETRIES = 8


def _check(k: int) -> int:
    if isinstance(k, bool) or not isinstance(k, int | np.integer) or not 0 <= k < N_SYMMETRIES:
        raise ValueError(f"symmetry must be an integer in 0..7, got {k!r}")
    return int(k)


def transform_image(image: np.ndarray, k: int) -> np.ndarray:
    """Symmetry ``k`` of ``(..., G, G)`` images (NumPy)."""
    out = np.rot90(image, _check(k) % 4, axes=(-2, -1))
    return np.flip(out, axis=-1) if k >= 4 else out


def world_map(positions: np.ndarray, k: int) -> np.ndarray:
    """Symmetry ``k`` of world positions ``(..., 2)`` [x, y] (y down), arena ``[0, 500]^2``."""
    _check(k)
    p = np.asarray(positions, dtype=np.float64)
    x, y = p[..., 0], p[..., 1]
    for _ in range(k % 4):  # one rot90 of the [row = y, col = x] image: (x, y) -> (y, 500 - x)
        x, y = y, WORLD_SIZE - x
    if k >= 4:
        x = WORLD_SIZE - x
    return np.stack([x, y], axis=-1)
