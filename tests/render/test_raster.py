"""The numba primitives against slow, obviously-correct NumPy versions of their definitions."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.render import _raster


def ref_line(shape: tuple[int, int], x0: int, y0: int, x1: int, y1: int) -> np.ndarray:
    """DDA by floats: n + 1 samples, each rounded half up, clipped to the buffer."""
    out = np.zeros(shape, dtype=bool)
    n = max(abs(x1 - x0), abs(y1 - y0))
    i = np.arange(n + 1)
    # (d * i) / n: an exact integer product, then one correctly rounded division, so exact
    # halves stay exact and round up.
    xs = np.floor(x0 + ((x1 - x0) * i) / max(n, 1) + 0.5).astype(int)
    ys = np.floor(y0 + ((y1 - y0) * i) / max(n, 1) + 0.5).astype(int)
    ok = (xs >= 0) & (xs < shape[1]) & (ys >= 0) & (ys < shape[0])
    out[ys[ok], xs[ok]] = True
    return out


def ref_circle(shape: tuple[int, int], cx: int, cy: int, r: int) -> np.ndarray:
    """Pixels whose distance d from the centre has |d - r| < 1/2."""
    rows, cols = np.indices(shape)
    d = np.hypot(cols - cx, rows - cy)
    if r == 0:
        return d == 0
    return np.abs(d - r) < 0.5


def ref_disc(shape: tuple[int, int], cx: float, cy: float, r: float) -> np.ndarray:
    """Pixels whose centre (col + 0.5, row + 0.5) is within r of (cx, cy)."""
    rows, cols = np.indices(shape)
    return (cols + 0.5 - cx) ** 2 + (rows + 0.5 - cy) ** 2 <= r * r


def _drawn(buf: np.ndarray) -> np.ndarray:
    return buf == 7


def test_line_matches_numpy_dda_on_random_segments_including_clipped_ones() -> None:
    rng = np.random.default_rng(1)
    shape = (40, 50)
    for _ in range(400):
        x0, x1 = rng.integers(-15, 65, size=2)
        y0, y1 = rng.integers(-15, 55, size=2)
        buf = np.zeros(shape, dtype=np.uint8)
        _raster.draw_line(buf, int(x0), int(y0), int(x1), int(y1), 7)
        np.testing.assert_array_equal(_drawn(buf), ref_line(shape, x0, y0, x1, y1))


def test_line_is_8_connected_and_has_one_pixel_per_major_step() -> None:
    buf = np.zeros((30, 30), dtype=np.uint8)
    _raster.draw_line(buf, 2, 3, 27, 14, 7)
    rows, cols = np.nonzero(buf)
    assert len(cols) == 26 and sorted(cols.tolist()) == list(range(2, 28))
    order = np.argsort(cols)
    assert np.all(np.abs(np.diff(rows[order])) <= 1)
    assert buf[3, 2] == 7 and buf[14, 27] == 7


def test_degenerate_line_is_one_pixel() -> None:
    buf = np.zeros((5, 5), dtype=np.uint8)
    _raster.draw_line(buf, 2, 1, 2, 1, 7)
    assert np.count_nonzero(buf) == 1 and buf[1, 2] == 7


@pytest.mark.parametrize("r", [0, 1, 2, 3, 5, 8, 13])
def test_circle_outline_matches_numpy_ring(r: int) -> None:
    shape = (40, 40)
    for cx, cy in [(20, 20), (1, 2), (38, 35), (-3, 20)]:
        buf = np.zeros(shape, dtype=np.uint8)
        _raster.draw_circle(buf, cx, cy, r, 7)
        np.testing.assert_array_equal(_drawn(buf), ref_circle(shape, cx, cy, r))


def test_radius_5_outline_is_a_thin_closed_ring_with_empty_inside() -> None:
    buf = np.zeros((21, 21), dtype=np.uint8)
    _raster.draw_circle(buf, 10, 10, 5, 7)
    assert buf[10, 10] == 0 and buf[10, 15] == 7 and buf[5, 10] == 7
    assert np.count_nonzero(buf[8:13, 8:13]) == 0  # not filled
    # Closed: walking the ring by 8-neighbours from one pixel reaches every ring pixel.
    ring = {(int(r), int(c)) for r, c in zip(*np.nonzero(buf), strict=True)}
    seen, todo = set(), [next(iter(ring))]
    while todo:
        p = todo.pop()
        if p in seen:
            continue
        seen.add(p)
        todo += [(p[0] + a, p[1] + b) for a in (-1, 0, 1) for b in (-1, 0, 1)]
        todo = [q for q in todo if q in ring]
    assert seen == ring and len(ring) == 28


def test_filled_disc_matches_numpy_on_random_float_centres() -> None:
    rng = np.random.default_rng(2)
    shape = (30, 35)
    for _ in range(200):
        cx, cy = rng.uniform(-5, 40), rng.uniform(-5, 35)
        r = rng.uniform(0.3, 9)
        buf = np.zeros(shape, dtype=np.uint8)
        _raster.fill_disc(buf, cx, cy, r, 7)
        np.testing.assert_array_equal(_drawn(buf), ref_disc(shape, cx, cy, r))


def test_rect_outline_has_the_requested_corners_and_size() -> None:
    buf = np.zeros((500, 500), dtype=np.uint8)
    _raster.draw_rect(buf, 15, 15, 470, 470, 7)
    rows, cols = np.nonzero(buf)
    assert (rows.min(), rows.max(), cols.min(), cols.max()) == (15, 484, 15, 484)
    assert np.count_nonzero(buf) == 4 * 469
    assert buf[200, 16] == 0


def test_primitives_never_write_outside_the_buffer() -> None:
    padded = np.zeros((30, 30), dtype=np.uint8)
    inner = padded[10:20, 10:20]
    _raster.draw_line(inner, -20, -5, 40, 25, 7)
    _raster.draw_circle(inner, 0, 0, 8, 7)
    _raster.fill_disc(inner, 9.5, 9.5, 6.0, 7)
    outside = padded.copy()
    outside[10:20, 10:20] = 0
    assert np.count_nonzero(outside) == 0
    assert np.count_nonzero(inner) > 0
