"""Private numba kernels of the "timeless" capture (spec §5): overlay drawing and box downsampling.

The overlay is drawn once into a ``(500, 500)`` uint8 buffer of *drawing codes* (below); each
variant of the capture is then a colour look-up of the same codes, so the grey and colour images
come from one drawing pass and agree pixel for pixel.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from swarmatlas.render._raster import draw_circle, draw_line, draw_rect

# Drawing codes: what was drawn last on a pixel.
EMPTY = 0
WALL = 1
RAY_OFF = 2  # sensor ray while the sensor reads 0 (drawn red)
RAY_ON = 3  # sensor ray while the sensor reads 1 (two sensors: while any reads 1; drawn green)
BODY_A = 4  # body outline or heading line of a type-A agent
BODY_B = 5  # ... of a type-B agent
BODY_C = 6  # ... of a type-C agent (capability models with 3 or 4 types)
BODY_D = 7  # ... of a type-D agent
N_CODES = 8

CANVAS = 500
RAY_LENGTH = 15  # 3 r
HEADING_LENGTH = 10  # 2 r
BODY_RADIUS = 5


@njit(cache=True)
def _round_px(v: float) -> int:
    """World coordinate -> pixel index, rounding half up (pixel k covers [k - 1/2, k + 1/2))."""
    return int(np.floor(v + 0.5))


@njit(cache=True)
def draw_overlay(
    positions: np.ndarray,
    headings: np.ndarray,
    sensors: np.ndarray,
    types: np.ndarray,
    first: int,
) -> np.ndarray:
    """Overlay frames ``first .. T`` onto one black canvas, without clearing between frames.

    Per frame: the wall rectangle (1 px, top-left (15, 15), 470 x 470), then per agent in list
    order its sensor ray (15 px along the heading, code ``RAY_ON`` if its sensor state is not 0,
    i.e. any of its sensors reads 1, else ``RAY_OFF``), its body outline (radius 5, 1 px) and its
    heading line (10 px), both in the body code of its type (``BODY_A + type``). Centres and
    line ends are rounded half up to whole pixels.

    Args:
        positions: ``(T+1, N, 2)`` float64 world units (= pixels), y down.
        headings: ``(T+1, N)`` float64 radians.
        sensors: ``(T+1, N)`` uint8 sensor states (0/1; 0..3 with two sensors).
        types: ``(N,)`` int8, 0 = A, 1 = B, ..., 3 = D.
        first: first frame drawn, in ``[0, T]``.

    Returns:
        ``(500, 500)`` uint8 drawing codes, ``[row = y, col = x]``.
    """
    canvas = np.zeros((CANVAS, CANVAS), dtype=np.uint8)
    n_agents = positions.shape[1]
    for t in range(first, positions.shape[0]):
        draw_rect(canvas, 15, 15, 470, 470, WALL)
        for i in range(n_agents):
            x = positions[t, i, 0]
            y = positions[t, i, 1]
            c = np.cos(headings[t, i])
            s = np.sin(headings[t, i])
            cx = _round_px(x)
            cy = _round_px(y)
            ray = RAY_ON if sensors[t, i] != 0 else RAY_OFF
            body = BODY_A + types[i]
            rx = _round_px(x + RAY_LENGTH * c)
            ry = _round_px(y + RAY_LENGTH * s)
            draw_line(canvas, cx, cy, rx, ry, ray)
            draw_circle(canvas, cx, cy, BODY_RADIUS, body)
            hx = _round_px(x + HEADING_LENGTH * c)
            hy = _round_px(y + HEADING_LENGTH * s)
            draw_line(canvas, cx, cy, hx, hy, body)
    return canvas


@njit(cache=True)
def box_mean_lut(codes: np.ndarray, lut: np.ndarray, block: int) -> np.ndarray:
    """Look codes up in ``lut`` and average ``block x block`` boxes, rounding half up.

    Args:
        codes: ``(H, W)`` uint8 drawing codes, ``H`` and ``W`` multiples of ``block``.
        lut: ``(N_CODES, C)`` uint8 channel values per code.
        block: box side in pixels.

    Returns:
        ``(H // block, W // block, C)`` uint8, each value ``floor(mean + 1/2)`` computed exactly
        as ``(sum + n // 2) // n`` with ``n = block^2``.
    """
    h = codes.shape[0] // block
    w = codes.shape[1] // block
    n_ch = lut.shape[1]
    n = block * block
    out = np.empty((h, w, n_ch), dtype=np.uint8)
    acc = np.zeros(n_ch, dtype=np.int64)
    for bi in range(h):
        for bj in range(w):
            acc[:] = 0
            for r in range(bi * block, (bi + 1) * block):
                for col in range(bj * block, (bj + 1) * block):
                    code = codes[r, col]
                    for ch in range(n_ch):
                        acc[ch] += lut[code, ch]
            for ch in range(n_ch):
                out[bi, bj, ch] = (acc[ch] + n // 2) // n
    return out
