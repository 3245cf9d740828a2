"""Time-sliced density captures: frames read, mass per slice, channels per type, errors."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.render import RenderError
from swarmatlas.render.motion import (
    GRID,
    SLICES,
    WINDOW_FRAMES,
    density_slices,
    density_slices_batch,
    motion_capture,
    motion_captures,
    window_frames,
)
from tests.render.synthetic import FakeTrajectory, circling


def _naive(frames: np.ndarray, types: np.ndarray, aware: bool) -> np.ndarray:
    """Obviously-correct twin of the kernel: per point, its 4 bilinear weights, then sqrt(mean)."""
    n = frames.shape[0]
    out = np.zeros((2 * SLICES if aware else SLICES, GRID, GRID))
    bounds = [
        (k * n // SLICES, max((k + 1) * n // SLICES, k * n // SLICES + 1)) for k in range(SLICES)
    ]
    for k, (lo, hi) in enumerate(bounds):
        lo = min(lo, n - 1)
        hi = max(hi, lo + 1)
        for t in range(lo, hi):
            for i, (x, y) in enumerate(frames[t]):
                u, v = x / 20 - 0.5, y / 20 - 0.5
                ch = 2 * k + int(types[i]) if aware else k
                for r in (int(np.floor(v)), int(np.floor(v)) + 1):
                    for c in (int(np.floor(u)), int(np.floor(u)) + 1):
                        if 0 <= r < GRID and 0 <= c < GRID:
                            out[ch, r, c] += (1 - abs(v - r)) * (1 - abs(u - c))
        chans = [2 * k, 2 * k + 1] if aware else [k]
        out[chans] = np.sqrt(out[chans] / (hi - lo))
    return out


def test_the_window_is_the_last_160_ticks_every_second_tick() -> None:
    idx = window_frames(1201)
    assert idx.size == WINDOW_FRAMES == 80
    assert idx[-1] == 1200 and idx[0] == 1200 - 158 and np.all(np.diff(idx) == 2)
    assert list(window_frames(6)) == [1, 3, 5]  # short run: every frame after the placement
    assert list(window_frames(2)) == [1]
    with pytest.raises(RenderError, match="at least one tick"):
        window_frames(1)


def test_the_kernel_matches_the_naive_twin() -> None:
    rng = np.random.default_rng(0)
    frames = rng.uniform(20, 480, size=(37, 9, 2))
    types = np.array([0, 0, 1, 0, 1, 1, 1, 0, 1], dtype=np.int8)
    for aware in (False, True):
        out = np.zeros((2 * SLICES if aware else SLICES, GRID, GRID), dtype=np.float32)
        density_slices(frames, types, aware, SLICES, GRID, out)
        assert np.allclose(out, _naive(frames, types, aware), atol=1e-5)


def test_every_slice_holds_every_agent_once_and_types_split_the_channels() -> None:
    traj = circling(steps=400, n_agents=12, n_a=5)
    agn = motion_capture(traj, aware=False)
    aware = motion_capture(traj, aware=True)
    assert agn.shape == (SLICES, GRID, GRID) and agn.dtype == np.float32
    assert aware.shape == (2 * SLICES, GRID, GRID)
    # squared values are mean agent counts: each slice sums to the agents drawn in it
    assert np.allclose((agn.astype(np.float64) ** 2).sum(axis=(1, 2)), 12, atol=1e-3)
    assert np.allclose((aware[0::2].astype(np.float64) ** 2).sum(axis=(1, 2)), 5, atol=1e-3)
    assert np.allclose((aware[1::2].astype(np.float64) ** 2).sum(axis=(1, 2)), 7, atol=1e-3)
    assert np.allclose(agn**2, aware[0::2] ** 2 + aware[1::2] ** 2, atol=1e-5)
    # the swarm turns: consecutive slices differ
    assert not np.allclose(agn[0], agn[-1], atol=1e-3)


def test_a_stationary_agent_on_a_cell_centre_lights_one_cell() -> None:
    pos = np.tile(np.array([[[110.0, 250.0]]], dtype=np.float32), (200, 1, 1))  # cell (12, 5)
    traj = FakeTrajectory(
        pos, np.zeros((200, 1), np.float32), np.zeros((200, 1), np.uint8), np.zeros(1, np.int8)
    )
    out = motion_capture(traj, aware=True)
    assert np.allclose(out[0::2, 12, 5], 1.0) and np.count_nonzero(out) == SLICES


def test_the_batch_kernel_is_the_single_kernel_on_each_window() -> None:
    rng = np.random.default_rng(1)
    pos = rng.uniform(20, 480, size=(3, 120, 6, 2)).astype(np.float32)
    types = np.array([[0, 0, 1, 1, 1, 1]] * 3, dtype=np.int8)
    ends = np.array([80, 100, 120])
    out = density_slices_batch(pos, types, ends, 80, True, SLICES, GRID, np.zeros(3, np.int64))
    for b in range(3):
        one = np.zeros((2 * SLICES, GRID, GRID), np.float32)
        density_slices(pos[b, ends[b] - 80 : ends[b]], types[b], True, SLICES, GRID, one)
        assert np.array_equal(out[b], one)


def test_captures_stack_and_bad_input_is_named() -> None:
    trajs = [circling(steps=50), circling(steps=300)]
    both = motion_captures(trajs, aware=False)
    assert both.shape == (2, SLICES, GRID, GRID)
    assert np.array_equal(both[1], motion_capture(trajs[1], aware=False))
    assert motion_captures([], aware=True).shape == (0, 2 * SLICES, GRID, GRID)
    with pytest.raises(RenderError, match="no 'positions' attribute"):
        motion_capture(object(), aware=False)
    with pytest.raises(RenderError, match=r"types must be \(N,\)"):
        motion_capture(
            FakeTrajectory(
                trajs[0].positions, trajs[0].headings, trajs[0].sensors, trajs[0].types[:3]
            ),
            aware=False,
        )
    bad = circling(steps=10)
    with pytest.raises(RenderError, match="finite"):
        pos = bad.positions.copy()
        pos[-1, 0, 0] = np.nan
        motion_capture(FakeTrajectory(pos, bad.headings, bad.sensors, bad.types), aware=False)


_NOJIT = """
import sys
import numpy as np
import numba
assert numba.config.DISABLE_JIT, "NUMBA_DISABLE_JIT not in effect"
from swarmatlas.render.motion import density_slices_batch, motion_capture
from tests.render.synthetic import circling

traj = circling(steps=60, n_agents=5, n_a=2)
pos = np.ascontiguousarray(traj.positions[None, -40:].repeat(3, axis=0))
types = np.ascontiguousarray(traj.types[None].repeat(3, axis=0))
batch = density_slices_batch(pos, types, np.full(3, 40), 40, True, 8, 25, np.array([0, 3, 6]))
np.savez(sys.argv[1], one=motion_capture(traj, aware=True), batch=batch)
"""


def test_the_unjitted_kernels_give_the_jitted_numbers(tmp_path: Path) -> None:
    out = tmp_path / "nojit.npz"
    root = Path(__file__).resolve().parents[2]
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1"}
    subprocess.run(
        [sys.executable, "-c", _NOJIT, str(out)], cwd=root, env=env, check=True, timeout=300
    )
    got = np.load(out)
    traj = circling(steps=60, n_agents=5, n_a=2)
    pos = np.ascontiguousarray(traj.positions[None, -40:].repeat(3, axis=0))
    types = np.ascontiguousarray(traj.types[None].repeat(3, axis=0))
    batch = density_slices_batch(pos, types, np.full(3, 40), 40, True, 8, 25, np.array([0, 3, 6]))
    # plain Python keeps float32 positions in float32 (NumPy 2 promotion rules) where the
    # compiled kernel works in float64: the same numbers to float32 rounding, not bit for bit
    np.testing.assert_allclose(got["one"], motion_capture(traj, aware=True), atol=1e-5)
    np.testing.assert_allclose(got["batch"], batch, atol=1e-5)
