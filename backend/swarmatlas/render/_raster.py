"""Private numba rasteriser: 1-px lines, 1-px circle outlines and filled discs into uint8 buffers.

Every primitive writes one value (a palette index or a grey level) into a 2-D ``uint8`` buffer
indexed ``[row = y, col = x]`` and silently skips pixels outside it. All geometry is in pixel
units. Integer primitives (``draw_line``, ``draw_circle``) take integer pixel coordinates, so the
caller decides how world positions are rounded; ``fill_disc`` takes a float centre and covers the
pixels whose centres ``(col + 0.5, row + 0.5)`` lie within the radius, which keeps small discs
sub-pixel accurate in the downscaled pictures for people.

Definitions (the tests compare each kernel with a slow NumPy version of exactly these):
- line ``(x0, y0) -> (x1, y1)``: with ``n = max(|dx|, |dy|)``, the ``n + 1`` pixels
  ``(x0 + round_half_up(i * dx / n), y0 + round_half_up(i * dy / n))`` for ``i = 0..n``
  (a DDA; 8-connected, both endpoints included, one pixel per step of the major axis);
- circle outline of integer radius ``r`` about an integer centre: the pixels whose distance ``d``
  from the centre satisfies ``r - 1/2 < d < r + 1/2`` (a gap-free, 1-px ring; for ``r = 0`` the
  centre pixel only);
- filled disc of radius ``r`` about a float centre ``(cx, cy)``: the pixels with
  ``(col + 0.5 - cx)^2 + (row + 0.5 - cy)^2 <= r^2``.

Numba's on-disk cache of the *callers* (``_frames``, ``_timeless``) does not notice edits to this
file; after changing a primitive, delete ``render/__pycache__/*.nb[ic]``.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def put_pixel(buf: np.ndarray, x: int, y: int, value: int) -> None:
    """Set ``buf[y, x] = value`` if ``(x, y)`` is inside ``buf`` (shape ``(H, W)`` uint8)."""
    if 0 <= y < buf.shape[0] and 0 <= x < buf.shape[1]:
        buf[y, x] = value


@njit(cache=True)
def _round_ratio(num: int, den: int) -> int:
    """``round_half_up(num / den)`` for ``den > 0`` in exact integer arithmetic."""
    return (2 * num + den) // (2 * den)


@njit(cache=True)
def draw_line(buf: np.ndarray, x0: int, y0: int, x1: int, y1: int, value: int) -> None:
    """Draw the 1-px DDA line from ``(x0, y0)`` to ``(x1, y1)`` inclusive (see module doc)."""
    dx = x1 - x0
    dy = y1 - y0
    n = max(abs(dx), abs(dy))
    if n == 0:
        put_pixel(buf, x0, y0, value)
        return
    for i in range(n + 1):
        put_pixel(buf, x0 + _round_ratio(i * dx, n), y0 + _round_ratio(i * dy, n), value)


@njit(cache=True)
def draw_circle(buf: np.ndarray, cx: int, cy: int, r: int, value: int) -> None:
    """Draw the 1-px outline of the circle of integer radius ``r >= 0`` about ``(cx, cy)``.

    A pixel at integer offset ``(dx, dy)`` is on the ring when ``(2r - 1)^2 < 4 (dx^2 + dy^2) <
    (2r + 1)^2``, i.e. ``|d - r| < 1/2`` evaluated exactly in integers.
    """
    if r <= 0:
        put_pixel(buf, cx, cy, value)
        return
    lo = (2 * r - 1) * (2 * r - 1)
    hi = (2 * r + 1) * (2 * r + 1)
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            d4 = 4 * (dx * dx + dy * dy)
            if lo < d4 < hi:
                put_pixel(buf, cx + dx, cy + dy, value)


@njit(cache=True)
def fill_disc(buf: np.ndarray, cx: float, cy: float, r: float, value: int) -> None:
    """Fill the pixels whose centres lie within ``r`` of the float point ``(cx, cy)``."""
    r2 = r * r
    row0 = max(int(np.floor(cy - r - 0.5)), 0)
    row1 = min(int(np.ceil(cy + r + 0.5)), buf.shape[0] - 1)
    col0 = max(int(np.floor(cx - r - 0.5)), 0)
    col1 = min(int(np.ceil(cx + r + 0.5)), buf.shape[1] - 1)
    for row in range(row0, row1 + 1):
        ddy = row + 0.5 - cy
        for col in range(col0, col1 + 1):
            ddx = col + 0.5 - cx
            if ddx * ddx + ddy * ddy <= r2:
                buf[row, col] = value


@njit(cache=True)
def draw_rect(buf: np.ndarray, x: int, y: int, w: int, h: int, value: int) -> None:
    """Draw the 1-px outline of the ``w x h`` rectangle with top-left pixel ``(x, y)``."""
    x1 = x + w - 1
    y1 = y + h - 1
    draw_line(buf, x, y, x1, y, value)
    draw_line(buf, x, y1, x1, y1, value)
    draw_line(buf, x, y, x, y1, value)
    draw_line(buf, x1, y, x1, y1, value)
