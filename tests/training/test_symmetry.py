"""The 8 arena symmetries: a run turned in the world has the turned capture; torch = NumPy."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.render.motion import motion_capture
from swarmatlas.sim.simulate import simulate
from swarmatlas.training.symmetry import N_SYMMETRIES, transform_image, world_map
from tests.render.synthetic import FakeTrajectory


@pytest.fixture(scope="module")
def run():
    res = simulate(
        [0.7, 1.0, 0.3, 0.4, 0.2, 0.7, -0.5, -0.1, 0.5], seed=3, steps=400, trajectory=True
    )
    return res.trajectory


def test_the_eight_symmetries_are_distinct_and_form_the_square_group() -> None:
    img = np.arange(25 * 25, dtype=np.float64).reshape(25, 25)
    seen = {transform_image(img, k).tobytes() for k in range(N_SYMMETRIES)}
    assert len(seen) == 8
    for k in range(N_SYMMETRIES):  # every symmetry has an inverse among the 8
        once = transform_image(img, k)
        assert any(np.array_equal(transform_image(once, j), img) for j in range(N_SYMMETRIES))
    with pytest.raises(ValueError, match="0..7"):
        transform_image(img, 8)


@pytest.mark.parametrize("k", range(N_SYMMETRIES))
def test_turning_the_world_turns_the_capture_and_keeps_the_types(run, k: int) -> None:
    turned = FakeTrajectory(
        world_map(run.positions, k).astype(np.float32), run.headings, run.sensors, run.types
    )
    for aware in (False, True):
        expected = transform_image(motion_capture(run, aware=aware), k)
        assert np.allclose(motion_capture(turned, aware=aware), expected, atol=1e-4)


def test_world_map_keeps_the_arena() -> None:
    corners = np.array([[20.0, 20.0], [480.0, 20.0], [480.0, 480.0], [20.0, 480.0]])
    for k in range(N_SYMMETRIES):
        mapped = world_map(corners, k)
        assert {tuple(p) for p in mapped} == {tuple(p) for p in corners}


def test_the_training_kernel_turns_the_world_as_the_numpy_map(run) -> None:
    from swarmatlas.render.motion import GRID, SLICES, WINDOW_FRAMES, density_slices_batch

    window = np.ascontiguousarray(run.positions[-WINDOW_FRAMES:][None].repeat(8, axis=0))
    types = np.ascontiguousarray(run.types[None].repeat(8, axis=0))
    ends = np.full(8, WINDOW_FRAMES)
    plain = density_slices_batch(
        window, types, ends, WINDOW_FRAMES, True, SLICES, GRID, np.zeros(8, dtype=np.int64)
    )
    turned = density_slices_batch(
        window, types, ends, WINDOW_FRAMES, True, SLICES, GRID, np.arange(8)
    )
    for k in range(N_SYMMETRIES):
        assert np.allclose(turned[k], transform_image(plain[k], k), atol=1e-4)
    assert not np.allclose(turned[1], plain[1], atol=1e-2)
