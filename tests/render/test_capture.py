"""The 50 x 50 timeless capture: content, window, orientation, downsampling, determinism."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.render import RenderError
from swarmatlas.render._timeless import box_mean_lut
from swarmatlas.render.capture import (
    CAPTURE_FRAMES,
    capture_both,
    capture_colour,
    capture_fullres,
    capture_grey,
)
from tests.render.synthetic import FakeTrajectory, circling, single, stationary

BLACK, RED, GREEN, WALL = (0, 0, 0), (255, 0, 0), (0, 255, 0), (200, 200, 200)


def _box_mean_ref(img: np.ndarray) -> np.ndarray:
    """10 x 10 box mean rounded half up, by reshaping."""
    h, w = img.shape[0] // 10, img.shape[1] // 10
    s = img.astype(np.int64).reshape(h, 10, w, 10, *img.shape[2:]).sum(axis=(1, 3))
    return ((s + 50) // 100).astype(np.uint8)


def _colours(img: np.ndarray) -> set[tuple[int, ...]]:
    return {tuple(int(v) for v in c) for c in np.unique(img.reshape(-1, 3), axis=0)}


def test_shapes_dtypes_and_both_equals_the_separate_captures() -> None:
    traj = circling(steps=300)
    grey, colour = capture_grey(traj), capture_colour(traj)
    assert grey.shape == (50, 50) and grey.dtype == np.uint8
    assert colour.shape == (50, 50, 3) and colour.dtype == np.uint8
    assert grey.max() > 0 and colour.max() > 0
    g2, c2 = capture_both(traj)
    np.testing.assert_array_equal(g2, grey)
    np.testing.assert_array_equal(c2, colour)


def test_full_res_grey_holds_only_0_200_255_and_colour_only_the_four_colours() -> None:
    traj = circling(steps=300)
    grey = capture_fullres(traj, variant="grey")
    colour = capture_fullres(traj, variant="colour")
    assert grey.shape == (500, 500) and colour.shape == (500, 500, 3)
    assert set(np.unique(grey).tolist()) == {0, 200, 255}
    assert _colours(colour) == {BLACK, RED, GREEN, WALL}


def test_downsampling_is_the_rounded_10x10_box_mean_of_the_full_res_drawing() -> None:
    traj = circling(steps=300, radius=150)
    np.testing.assert_array_equal(
        capture_grey(traj), _box_mean_ref(capture_fullres(traj, variant="grey"))
    )
    np.testing.assert_array_equal(
        capture_colour(traj), _box_mean_ref(capture_fullres(traj, variant="colour"))
    )


def test_box_mean_kernel_rounds_half_up_and_matches_numpy_on_random_codes() -> None:
    rng = np.random.default_rng(4)
    lut = rng.integers(0, 256, size=(6, 3), dtype=np.uint8)
    codes = rng.integers(0, 6, size=(40, 30), dtype=np.uint8)
    np.testing.assert_array_equal(box_mean_lut(codes, lut, 10), _box_mean_ref(lut[codes]))
    one = np.zeros((10, 10), dtype=np.uint8)
    one[3, 3] = 1
    half = np.array([[0], [250]], dtype=np.uint8)  # one pixel of 250 -> mean 2.5
    assert box_mean_lut(one, half, 10)[0, 0, 0] == 3


def test_drawing_order_and_colours_of_one_agent() -> None:
    # Facing +x at (250, 250): heading line to x = 260 in the body colour, ray on to x = 265.
    for sensor, ray in [(0, RED), (1, GREEN)]:
        for kind, body in [(0, RED), (1, GREEN)]:
            traj = single(250, 250, 0.0, sensor=sensor, kind=kind)
            colour = capture_fullres(traj, variant="colour")
            grey = capture_fullres(traj, variant="grey")
            assert tuple(colour[250, 258]) == body and grey[250, 258] == 255  # heading line
            assert tuple(colour[250, 263]) == ray and grey[250, 263] == 0  # ray: blue byte 0
            assert tuple(colour[250, 266]) == BLACK  # 15 px long, no further
            assert tuple(colour[245, 250]) == body and grey[245, 250] == 255  # outline
            assert grey[247, 248] == 0  # not filled
            assert grey[15, 100] == 200 and grey[484, 100] == 200 and grey[100, 484] == 200


def test_arrays_are_row_major_y_then_x() -> None:
    traj = single(100, 400, np.pi / 2)  # facing down the screen
    grey = capture_fullres(traj, variant="grey")
    assert grey[400, 95] == 255 and grey[400, 105] == 255  # outline left/right of the centre
    assert grey[410, 100] == 255 and grey[95, 400] == 0  # heading line goes down (+y)
    small = capture_grey(traj)
    inner = small[2:48, 2:48].astype(float)  # without the walls
    rows, cols = np.nonzero(inner)
    assert abs(rows.mean() + 2 - 40.5) < 1.0 and abs(cols.mean() + 2 - 10) < 1.0


def _jump(steps: int, switch: int) -> FakeTrajectory:
    """One agent at (100, 100) for frames < switch, at (300, 300) from frame switch on."""
    traj = single(300, 300, 0.0, steps=steps)
    traj.positions[:switch, 0] = (100, 100)
    return traj


def test_exactly_the_last_159_frames_are_overlaid() -> None:
    steps = 200  # frames 0..200; the last 159 are frames 42..200
    assert CAPTURE_FRAMES == 159
    excluded = capture_fullres(_jump(steps, 42), variant="grey")
    assert excluded[95:106, 95:111].max() == 0 and excluded[300, 295] == 255
    included = capture_fullres(_jump(steps, 43), variant="grey")
    assert included[100, 95] == 255


def test_a_short_run_overlays_every_frame_after_the_initial_placement() -> None:
    assert capture_fullres(_jump(5, 1), variant="grey")[95:106, 95:111].max() == 0
    assert capture_fullres(_jump(5, 2), variant="grey")[100, 95] == 255


def test_colour_channels_separate_the_types() -> None:
    traj = circling(steps=200, n_agents=10, n_a=10)  # all type A
    traj.sensors[:] = 0  # red rays only
    colour = capture_colour(traj)
    # Only the walls put anything in green and blue; red holds the bodies.
    np.testing.assert_array_equal(colour[..., 1], colour[..., 2])
    assert colour[..., 0].astype(int).sum() > 2 * colour[..., 1].astype(int).sum()


def test_capture_changes_with_the_behaviour() -> None:
    moving, still = circling(steps=300, n_agents=12), stationary(steps=300, n_agents=12)
    assert not np.array_equal(capture_grey(moving), capture_grey(still))
    assert not np.array_equal(capture_colour(moving), capture_colour(still))
    # A moving swarm leaves a longer record than a still one.
    assert capture_grey(moving).astype(int).sum() > capture_grey(still).astype(int).sum()


def test_capture_is_deterministic_and_does_not_modify_its_input() -> None:
    traj = circling(steps=300)
    before = traj.positions.copy()
    a, b = capture_both(traj), capture_both(circling(steps=300))
    assert a[0].tobytes() == b[0].tobytes() and a[1].tobytes() == b[1].tobytes()
    np.testing.assert_array_equal(traj.positions, before)


def test_bad_variant_is_rejected() -> None:
    with pytest.raises(RenderError, match="variant"):
        capture_fullres(circling(steps=5), variant="rgb")  # type: ignore[arg-type]
