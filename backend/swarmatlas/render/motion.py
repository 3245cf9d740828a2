"""Time-sliced density captures: the input of the self-supervised embedding (it sees motion).

The last :data:`WINDOW_TICKS` ticks of a run, sampled every :data:`FRAME_STRIDE` ticks
(:data:`WINDOW_FRAMES` frames ending at the last frame), are cut into :data:`SLICES` consecutive
slices. Each slice becomes one ``GRID x GRID`` image per channel: every agent centre of every
frame of the slice is splatted bilinearly onto the grid (cell ``(r, c)`` covers world
``[20 c, 20 c + 20) x [20 r, 20 r + 20)``, its centre at ``20 c + 10``), the sums are divided by
the slice's frame count (the mean number of agents near the cell) and square-rooted (to keep a
lone moving agent visible next to a packed aggregate). The slices in time order show where the
swarm is, and how it moves from one slice to the next.

- agnostic: ``(SLICES, GRID, GRID)`` = ``(8, 25, 25)``, channel k = slice k (20 ticks), every
  agent;
- type-aware: ``(2 SLICES, GRID, GRID)`` = ``(16, 25, 25)``, channel 2k = slice k of type A,
  2k + 1 = slice k of type B.

The grid is symmetric under the square arena's 8 rotations and reflections: turning the world
turns the image exactly (up to float rounding), which the training augmentations rely on.
Arrays are row-major ``[channel, row = y, col = x]`` float32. A run shorter than the window
uses every frame after the initial placement; with fewer frames than slices a frame is reused.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numba import njit, prange

from swarmatlas.render._input import WORLD_SIZE, RenderError

GRID = 25
SLICES = 8
WINDOW_TICKS = 160
FRAME_STRIDE = 2
WINDOW_FRAMES = WINDOW_TICKS // FRAME_STRIDE  # 80


def n_channels(aware: bool, slices: int = SLICES) -> int:
    """Channels of a capture: ``2 slices`` type-aware, ``slices`` agnostic."""
    return 2 * slices if aware else slices


def window_frames(
    n_frames: int, window: int = WINDOW_FRAMES, stride: int = FRAME_STRIDE
) -> np.ndarray:
    """Indices (time order) of the frames a capture reads from a ``T + 1``-frame trajectory.

    The last frame ``T`` and every ``stride``-th one before it, at most ``window`` of them and
    never frame 0 (the random initial placement): ``(L,) int64``, ``1 <= L <= window``.

    Raises:
        RenderError: fewer than 2 frames (no tick after the initial placement).
    """
    if n_frames < 2:
        raise RenderError(
            "trajectory.positions must hold at least one tick after the initial placement "
            f"(T+1 >= 2 frames) to be captured, got {n_frames} frame"
        )
    last = n_frames - 1
    count = min(window, (last - 1) // stride + 1)
    return np.arange(last - stride * (count - 1), last + 1, stride, dtype=np.int64)


@njit(cache=True)
def _slice_bounds(n_frames: int, slices: int, k: int) -> tuple[int, int]:
    """Frames ``[lo, hi)`` of slice k of ``n_frames`` (an even split; never empty)."""
    lo = (k * n_frames) // slices
    hi = ((k + 1) * n_frames) // slices
    if lo >= n_frames:
        lo = n_frames - 1
    if hi <= lo:
        hi = lo + 1
    return lo, hi


@njit(cache=True)
def density_slices(
    positions: np.ndarray, types: np.ndarray, aware: bool, slices: int, grid: int, out: np.ndarray
) -> None:
    """Fill ``out`` with the time-sliced densities of one run (see module doc).

    Args:
        positions: ``(L, N, 2)`` float32 or float64 world units, y down, the window's frames in
            time order (``L >= 1``).
        types: ``(N,)`` integer, 0 = type A, 1 = type B.
        aware: one channel per (slice, type) instead of one per slice.
        slices: number of slices K.
        grid: cells per side G.
        out: ``(C, G, G)`` float32 zeros, ``C = 2K`` if aware else ``K``; written in place.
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
                ch = 2 * k + (1 if types[i] == 1 else 0) if aware else k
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
        first = 2 * k if aware else k
        for ch in range(first, first + (2 if aware else 1)):
            for r in range(grid):
                for c in range(grid):
                    out[ch, r, c] = np.sqrt(out[ch, r, c] * scale)


@njit(cache=True)
def _turn(positions: np.ndarray, k: int) -> np.ndarray:
    """Symmetry ``k`` (0..7) of the square arena applied to ``(L, N, 2)`` world positions.

    ``k % 4`` quarter turns (x, y) -> (y, 500 - x), then for ``k >= 4`` x -> 500 - x: the map
    that turns the capture image by ``rot90(k % 4)`` then mirrors it left-right
    (:mod:`swarmatlas.training.symmetry`). Types stay with their agents.
    """
    out = np.empty(positions.shape, dtype=np.float32)
    for t in range(positions.shape[0]):
        for i in range(positions.shape[1]):
            x = positions[t, i, 0]
            y = positions[t, i, 1]
            for _ in range(k % 4):
                x, y = y, WORLD_SIZE - x
            if k >= 4:
                x = WORLD_SIZE - x
            out[t, i, 0] = x
            out[t, i, 1] = y
    return out


@njit(cache=True, parallel=True)
def density_slices_batch(
    positions: np.ndarray,
    types: np.ndarray,
    ends: np.ndarray,
    window: int,
    aware: bool,
    slices: int,
    grid: int,
    symmetries: np.ndarray,
) -> np.ndarray:
    """Captures of B stored windows at once (the training path), parallel over runs.

    Args:
        positions: ``(B, F, N, 2)`` float32 world units, frames in time order.
        types: ``(B, N)`` integer.
        ends: ``(B,)`` integer, the window of run b is frames ``ends[b] - window .. ends[b] - 1``
            (``window <= ends[b] <= F``).
        symmetries: ``(B,)`` integer in 0..7, the arena symmetry applied to run b before it is
            captured (0 = none; see :func:`_turn`).

    Returns:
        ``(B, C, G, G)`` float32.
    """
    n = positions.shape[0]
    chans = 2 * slices if aware else slices
    out = np.zeros((n, chans, grid, grid), dtype=np.float32)
    for b in prange(n):
        e = ends[b]
        frames = _turn(positions[b, e - window : e], symmetries[b])
        density_slices(frames, types[b], aware, slices, grid, out[b])
    return out


def _check(positions: np.ndarray, types: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    pos = np.asarray(positions)
    if pos.ndim != 3 or pos.shape[2] != 2 or pos.shape[1] < 1:
        raise RenderError(f"trajectory.positions must have shape (T+1, N, 2), got {pos.shape}")
    typ = np.asarray(types)
    if typ.shape != (pos.shape[1],) or typ.dtype.kind not in "biu":
        raise RenderError(
            f"trajectory.types must be (N,) = ({pos.shape[1]},) integers, "
            f"got {typ.shape} {typ.dtype}"
        )
    return pos, typ


def motion_capture(
    traj: object, *, aware: bool, slices: int = SLICES, grid: int = GRID
) -> np.ndarray:
    """The time-sliced capture of a ``TrajectoryLike``: ``(C, grid, grid) float32`` (module doc).

    Only ``positions`` and ``types`` are read.

    Raises:
        RenderError: missing fields, wrong shapes, non-finite positions, or no tick to capture.
    """
    fields = []
    for name in ("positions", "types"):
        if not hasattr(traj, name):
            raise RenderError(f"trajectory has no '{name}' attribute")
        fields.append(getattr(traj, name))
    pos, typ = _check(*fields)
    if aware and typ.size and (typ.min() < 0 or typ.max() > 1):
        # the aware channels are (slice, type A | type B): a third type has no channel of its own
        raise RenderError(
            "an aware motion capture has channels for types A and B only (0 and 1), got types "
            f"{np.unique(typ).tolist()}; use aware=False for a model of other types"
        )
    frames = pos[window_frames(pos.shape[0])]
    if frames.dtype.kind != "f" or not np.all(np.isfinite(frames)):
        raise RenderError("trajectory.positions must be finite real numbers (world units)")
    if slices < 1 or grid < 1:
        raise RenderError(f"slices and grid must be >= 1, got {slices} and {grid}")
    out = np.zeros((n_channels(aware, slices), grid, grid), dtype=np.float32)
    pos32 = np.ascontiguousarray(frames)
    density_slices(pos32, np.ascontiguousarray(typ, dtype=np.int8), aware, slices, grid, out)
    return out


def motion_captures(
    trajectories: Sequence[object], *, aware: bool, slices: int = SLICES, grid: int = GRID
) -> np.ndarray:
    """:func:`motion_capture` of every trajectory: ``(B, C, grid, grid) float32``."""
    if not trajectories:
        return np.zeros((0, n_channels(aware, slices), grid, grid), dtype=np.float32)
    return np.stack(
        [motion_capture(t, aware=aware, slices=slices, grid=grid) for t in trajectories]
    )
