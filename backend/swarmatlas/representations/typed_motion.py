"""Time-sliced density captures with one channel set per type, for any number of types M.

:mod:`swarmatlas.render.motion` captures the paper's two types: channel ``2k`` is slice k of
type A, ``2k + 1`` of type B (and any other type falls into A's channel). A model with M types
needs ``M K`` channels: channel ``M k + t`` is slice k of type t. For M = 2 that is exactly the
paper's layout, so the paper's captures stay on the render module's own kernel (same bytes);
this module is used only for M != 2 (the ssl-aware network retrained for such a model).

The splat, the slicing and the square root are render.motion's (module doc there); only the
channel index differs. Arrays are row-major ``[channel, row = y, col = x]`` float32.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numba import njit, prange

from swarmatlas.render._input import WORLD_SIZE, RenderError
from swarmatlas.render.motion import GRID, SLICES, _slice_bounds, _turn, window_frames


@njit(cache=True)
def typed_density_slices(
    positions: np.ndarray, types: np.ndarray, n_types: int, slices: int, grid: int, out: np.ndarray
) -> None:
    """Fill ``out`` with the per-type time-sliced densities of one run.

    Args:
        positions: ``(L, N, 2)`` float world units, the window's frames in time order.
        types: ``(N,)`` integer types in ``0 .. n_types - 1``.
        n_types: M; slices: K; grid: G.
        out: ``(M K, G, G)`` float32 zeros, written in place (channel ``M k + t``).
    """
    n_frames = positions.shape[0]
    n_agents = positions.shape[1]
    cell = WORLD_SIZE / grid
    for k in range(slices):
        lo, hi = _slice_bounds(n_frames, slices, k)
        for t in range(lo, hi):
            for i in range(n_agents):
                u = positions[t, i, 0] / cell - 0.5
                v = positions[t, i, 1] / cell - 0.5
                c0 = int(np.floor(u))
                r0 = int(np.floor(v))
                fu = u - c0
                fv = v - r0
                ch = n_types * k + types[i]
                for dr in range(2):
                    r = r0 + dr
                    if r < 0 or r >= grid:
                        continue
                    wr = fv if dr == 1 else 1.0 - fv
                    for dc in range(2):
                        c = c0 + dc
                        if c < 0 or c >= grid:
                            continue
                        wc = fu if dc == 1 else 1.0 - fu
                        out[ch, r, c] += wr * wc
        scale = 1.0 / (hi - lo)
        for ch in range(n_types * k, n_types * (k + 1)):
            for r in range(grid):
                for c in range(grid):
                    out[ch, r, c] = np.sqrt(out[ch, r, c] * scale)


@njit(cache=True, parallel=True)
def typed_density_slices_batch(
    positions: np.ndarray,
    types: np.ndarray,
    ends: np.ndarray,
    window: int,
    n_types: int,
    slices: int,
    grid: int,
    symmetries: np.ndarray,
) -> np.ndarray:
    """Captures of B stored windows (the training path; render.motion.density_slices_batch's
    arguments with ``n_types`` for ``aware``): ``(B, M K, G, G) float32``."""
    n = positions.shape[0]
    out = np.zeros((n, n_types * slices, grid, grid), dtype=np.float32)
    for b in prange(n):
        e = ends[b]
        frames = _turn(positions[b, e - window : e], symmetries[b])
        typed_density_slices(frames, types[b], n_types, slices, grid, out[b])
    return out


def typed_motion_captures(
    trajectories: Sequence[object], *, n_types: int, slices: int = SLICES, grid: int = GRID
) -> np.ndarray:
    """Per-type captures of trajectories (``positions (T+1, N, 2)``, ``types (N,)``):
    ``(B, M K, grid, grid) float32``.

    Raises:
        RenderError: missing fields, wrong shapes, a type outside ``0 .. n_types - 1``.
    """
    out = np.zeros((len(trajectories), n_types * slices, grid, grid), dtype=np.float32)
    for b, traj in enumerate(trajectories):
        pos = np.asarray(getattr(traj, "positions", None))
        typ = np.asarray(getattr(traj, "types", None))
        if pos.ndim != 3 or pos.shape[2] != 2 or typ.shape != (pos.shape[1],):
            raise RenderError("a trajectory needs positions (T+1, N, 2) and types (N,)")
        if typ.dtype.kind not in "iu" or typ.size and not 0 <= typ.min() <= typ.max() < n_types:
            raise RenderError(f"trajectory.types must be type indices in [0, {n_types - 1}]")
        frames = np.ascontiguousarray(pos[window_frames(pos.shape[0])])
        if frames.dtype.kind != "f" or not np.all(np.isfinite(frames)):
            raise RenderError("trajectory.positions must be finite real numbers (world units)")
        typed_density_slices(
            frames, np.ascontiguousarray(typ, dtype=np.int64), n_types, slices, grid, out[b]
        )
    return out
