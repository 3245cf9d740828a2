"""Private numba kernel drawing the pictures for people into palette-index frames.

Palette layout for M types (indices into the palette built by ``gif.palette``), ``S = N_SHADES``:
``0`` background, ``1`` wall, ``2 + t S .. 2 + (t + 1) S - 1`` type t's trail shades (faint ->
strong) for t = 0..M-1, then the M bodies, then the M rims (:func:`body_index`,
:func:`rim_index`); a model's palette may add entries after those (the legend's ink). For the
paper's M = 2 this is the fixed 22-colour layout of the constants below.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from swarmatlas.render._raster import draw_line, draw_rect, fill_disc

N_SHADES = 8
BG = 0
WALL = 1
TRAIL0 = 2
BODY_A = TRAIL0 + 2 * N_SHADES
BODY_B = BODY_A + 1
RIM_A = BODY_A + 2
RIM_B = BODY_A + 3
N_COLOURS = RIM_B + 1


def body_index(n_types: int, t: int) -> int:
    """Palette index of type ``t``'s body colour in an ``n_types`` palette."""
    return TRAIL0 + n_types * N_SHADES + t


def rim_index(n_types: int, t: int) -> int:
    """Palette index of type ``t``'s rim colour in an ``n_types`` palette."""
    return TRAIL0 + n_types * N_SHADES + n_types + t


def colours_used(n_types: int) -> int:
    """Palette entries the kernel draws with for ``n_types`` types (2 + 8 M + 2 M)."""
    return TRAIL0 + n_types * (N_SHADES + 2)


@njit(cache=True)
def _thick_line(buf: np.ndarray, x0: int, y0: int, x1: int, y1: int, w: int, v: int) -> None:
    """A line stamped with a ``w x w`` square brush (``w = 1`` is the plain 1-px line)."""
    for oy in range(w):
        for ox in range(w):
            draw_line(buf, x0 + ox, y0 + oy, x1 + ox, y1 + oy, v)


@njit(cache=True)
def draw_frames(
    positions: np.ndarray,
    types: np.ndarray,
    frame_ticks: np.ndarray,
    size: int,
    trail_ticks: int,
    trail_width: int,
    body_radius: float,
    rim_width: float,
    n_types: int,
) -> np.ndarray:
    """Draw one palette-index frame per entry of ``frame_ticks``.

    Args:
        positions: ``(T+1, N, 2)`` float64 world units (500 x 500 world, y down).
        types: ``(N,)`` int8 in ``[0, n_types)``, 0 = A, 1 = B, ...
        frame_ticks: ``(F,)`` int64 ticks to draw, each in ``[0, T]``.
        size: output side in pixels; world point ``p`` lands at pixel ``p * size / 500``.
        trail_ticks: how many past ticks each agent's trail covers (0 = no trail).
        trail_width: trail brush side in pixels (>= 1).
        body_radius: filled body radius in pixels.
        rim_width: width of the darker rim of each body in pixels (0 = none).
        n_types: M, the palette's number of types (2 for the paper: indices as the constants).

    Returns:
        ``(F, size, size)`` uint8 palette indices, ``[frame, row = y, col = x]``.
    """
    n_frames = frame_ticks.shape[0]
    n_agents = positions.shape[1]
    scale = size / 500.0
    out = np.zeros((n_frames, size, size), dtype=np.uint8)
    half = (trail_width - 1) // 2
    # The wall spans world [15, 485): first and last pixel touching that band.
    w0 = int(np.floor(15 * scale))
    w1 = int(np.ceil(485 * scale)) - 1
    bodies = TRAIL0 + n_types * N_SHADES
    for f in range(n_frames):
        buf = out[f]
        draw_rect(buf, w0, w0, w1 - w0 + 1, w1 - w0 + 1, WALL)
        t = frame_ticks[f]
        start = max(0, t - trail_ticks)
        # Oldest segments first across all agents, so newer trail is always drawn on top.
        for k in range(start, t):
            # Shade by age t - k: oldest (age trail_ticks) faintest, newest strongest.
            shade = (trail_ticks - (t - k)) * N_SHADES // trail_ticks
            shade = min(max(shade, 0), N_SHADES - 1)
            for i in range(n_agents):
                x0 = int(np.floor(positions[k, i, 0] * scale)) - half
                y0 = int(np.floor(positions[k, i, 1] * scale)) - half
                x1 = int(np.floor(positions[k + 1, i, 0] * scale)) - half
                y1 = int(np.floor(positions[k + 1, i, 1] * scale)) - half
                base = TRAIL0 + N_SHADES * types[i]
                _thick_line(buf, x0, y0, x1, y1, trail_width, base + shade)
        for i in range(n_agents):
            cx = positions[t, i, 0] * scale
            cy = positions[t, i, 1] * scale
            if rim_width > 0:
                fill_disc(buf, cx, cy, body_radius, bodies + n_types + types[i])
            fill_disc(buf, cx, cy, body_radius - rim_width, bodies + types[i])
    return out
