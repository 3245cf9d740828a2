"""A uniform spatial grid of agents for the general simulator's broad phases (``general.py``).

Square cells of ``CELL`` = 20 world units over [-100, 600]^2 (35 x 35 cells), which holds every
position an agent can reach: starts are in [0, 500]^2, a step's clamp keeps a centre in
[20, 480] and its at most 10 collision pushes move it by less than 10 x 10.01 more. Cell indices
are clamped to the grid anyway, which keeps every lookup below a superset (clamping is monotone
and never moves two indices further apart).

Each cell holds a singly linked list of agents (``head[cell]``, ``nxt[agent]``), moved when an
agent's point changes cell. Two grids per run: collision boxes, and positions for the sensors.
Every lookup returns a superset of the agents that the exact test can accept, so the caller's
exact tests (in list order where order matters) give the all-pair scan's results.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

CELL = 20.0
ORIGIN = -100.0
SIDE = 35
#: Margin (world units) added to every strip half-width: covers the rounding of the bounds.
MARGIN = 0.5


@njit(cache=True, inline="always")
def cell_index(v):
    """Clamped cell index of coordinate ``v``."""
    c = int(math.floor((v - ORIGIN) / CELL)) if v == v else 0
    return min(max(c, 0), SIDE - 1)


@njit(cache=True)
def new_grid(n):
    """Empty grid for n agents: ``head (SIDE^2,)``, ``nxt (N,)``, ``where (N,)``, all int64."""
    return (
        np.full(SIDE * SIDE, -1, dtype=np.int64),
        np.full(n, -1, dtype=np.int64),
        np.full(n, -1, dtype=np.int64),
    )


@njit(cache=True, inline="always")
def place(head, nxt, where, j, px, py):
    """Put agent j at (px, py): moves it between cells only when its cell changes."""
    c = cell_index(px) * SIDE + cell_index(py)
    old = where[j]
    if old == c:
        return
    if old >= 0:
        k = head[old]
        if k == j:
            head[old] = nxt[j]
        else:
            while nxt[k] != j:
                k = nxt[k]
            nxt[k] = nxt[j]
    nxt[j] = head[c]
    head[c] = j
    where[j] = c


@njit(cache=True, inline="always")
def box_candidates(head, nxt, i, nx, ny, bx, by, reach, out):
    """Agents j != i with |by[j] - ny| < reach and |bx[j] - nx| < reach (reach <= CELL), in
    increasing j, written to ``out``; returns their count. The 3 x 3 cells around (nx, ny)."""
    k = 0
    ux = cell_index(nx)
    uy = cell_index(ny)
    for gx in range(max(ux - 1, 0), min(ux + 2, SIDE)):
        for gy in range(max(uy - 1, 0), min(uy + 2, SIDE)):
            j = head[gx * SIDE + gy]
            while j >= 0:
                if j != i and (abs(by[j] - ny) < reach) & (abs(bx[j] - nx) < reach):
                    # insertion in order: the candidates are few
                    p = k
                    while p > 0 and out[p - 1] > j:
                        out[p] = out[p - 1]
                        p -= 1
                    out[p] = j
                    k += 1
                j = nxt[j]
    return k


@njit(cache=True)
def strip_columns(p_major, d_major, reach, radius):
    """First and last column (and the step, +-1) of a half-strip from ``p_major`` along the
    major axis (|d_major| >= 1/sqrt 2) of length ``reach`` and half-width ``radius``; also the
    strip's major-coordinate bounds (lo <= hi)."""
    s = 1 if d_major > 0.0 else -1
    back = radius + MARGIN
    front = reach + radius + MARGIN
    if s > 0:
        lo = p_major - back
        hi = p_major + front
        first = cell_index(lo)
        last = cell_index(hi) if hi < math.inf else SIDE - 1
    else:
        lo = p_major - front
        hi = p_major + back
        first = cell_index(hi)
        last = cell_index(lo) if lo > -math.inf else 0
    return first, last, s, lo, hi


@njit(cache=True, inline="always")
def column_rows(u, lo, hi, p_major, p_minor, slope, width):
    """Rows (minor-axis cells) of column u that a strip point can lie in: the line's minor
    coordinate at the column's ends (clipped to the strip's [lo, hi]) +- ``width``."""
    m0 = max(ORIGIN + u * CELL, lo)
    m1 = min(ORIGIN + (u + 1) * CELL, hi)
    l0 = p_minor + (m0 - p_major) * slope
    l1 = p_minor + (m1 - p_major) * slope
    return cell_index(min(l0, l1) - width), cell_index(max(l0, l1) + width)
