"""Numba kernels of the general simulator: M types, 1 or 2 sensors of two kinds, a spatial grid.

The motion, walls, collisions and the line-of-sight test are the paper's, operation for
operation as in ``kernels.step_ticks`` (reference spec §1-§3): every tick first turns every
agent (its turn depends only on its own sensor state), then each agent in list order moves on
its old heading, is clamped to [20, 480], pushes itself off the first overlapping agent of its
(stale) box candidates up to 10 times, stores its displacement and reads its sensors from where
it ended, along its new heading. ``kernels`` gets its speed from a float32 prefilter that only
selects candidates; here the candidates come from an all-pair scan (small swarms) or from the
uniform grid of ``grid.py`` (larger ones), and the exact float64 tests are the same, so the
three give the same bits.

Sensor state s = sum_k bit_k << k (sensor 0 is bit 0) picks the wheel speeds of the agent's
type for its next tick. Each sensor's kind and broad phase is one loop-invariant branch in
:func:`_sense` (numba cannot cache kernels specialised on function arguments, and a compiled
path per combination would multiply the cache).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from swarmatlas.sim import grid
from swarmatlas.sim.general_features import add_type_features
from swarmatlas.sim.general_sensors import (
    AGENT_RADIUS,
    ANGLE,
    FALSE_NEGATIVE,
    FALSE_POSITIVE,
    FIELD_OF_VIEW,
    HALF_ANGLE,
    KIND,
    R2,
    RANGE,
    SEES,
    fov_sees,
    noisy,
    ray_sees,
)
from swarmatlas.sim.kernels import AXLE, CLAMP_HI, CLAMP_LO, COLLISION_DIST, CONTACT_D2
from swarmatlas.sim.trig import cos_sin

COLLISION_PASSES = 10
#: ``grid_mode`` values: the collision broad phase on the grid, and the sensors too.
COLLISION_GRID = 1
SENSOR_GRID = 2


@njit(cache=True, inline="always")
def _visible(i, j, sees, types):
    """Whether agent i's sensor may see agent j: another agent, of the type it sees (or any)."""
    return j != i and (sees < 0 or types[j] == sees)


@njit(cache=True, inline="always")
def _ray_pairs(i, px, py, cx, cy, reach, sees, x, y, types):
    """``ray_sees`` on every other visible agent, without branches (so LLVM vectorises the
    loop: 30% faster than stopping at the first hit at N = 24; the reading is the same)."""
    hit = False
    for j in range(x.shape[0]):
        rx = x[j] - px
        ry = y[j] - py
        a = rx * cx + ry * cy
        hit |= (
            (a >= 0.0)
            & (rx * rx + ry * ry - a * a <= R2)
            & (a <= reach)
            & (j != i)
            & ((sees < 0) | (types[j] == sees))
        )
    return hit


@njit(cache=True, inline="always")
def _fov_pairs(i, px, py, cx, cy, half, reach, sees, x, y, types):
    for j in range(x.shape[0]):
        if _visible(i, j, sees, types) and fov_sees(x[j] - px, y[j] - py, cx, cy, half, reach):
            return True
    return False


@njit(cache=True, inline="always")
def _ray_grid(i, px, py, cx, cy, reach, sees, x, y, types, head, nxt, occ):
    """The line-of-sight test on the agents of the cells its half-strip (the centres within r
    of the ray) can reach, walked column by column along the ray's major axis from its start,
    within the cells ``occ`` that hold every agent (first/last column, first/last row)."""
    x_major = abs(cx) >= abs(cy)
    p_major, p_minor, d_major, d_minor = (px, py, cx, cy) if x_major else (py, px, cy, cx)
    first, last, s, lo, hi = grid.strip_columns(p_major, d_major, reach, AGENT_RADIUS)
    c0, c1, v0, v1 = (
        (occ[0], occ[1], occ[2], occ[3]) if x_major else (occ[2], occ[3], occ[0], occ[1])
    )
    if s > 0:
        first = max(first, c0)
        last = min(last, c1)
        if first > last:
            return False
    else:
        first = min(first, c1)
        last = max(last, c0)
        if first < last:
            return False
    slope = d_minor / d_major
    width = AGENT_RADIUS / abs(d_major) + grid.MARGIN
    u = first
    while True:
        r0, r1 = grid.column_rows(u, lo, hi, p_major, p_minor, slope, width)
        for v in range(max(r0, v0), min(r1, v1) + 1):
            j = head[u * grid.SIDE + v if x_major else v * grid.SIDE + u]
            while j >= 0:
                if _visible(i, j, sees, types) and ray_sees(x[j] - px, y[j] - py, cx, cy, reach):
                    return True
                j = nxt[j]
        if u == last:
            return False
        u += s


@njit(cache=True, inline="always")
def _fov_grid(i, px, py, cx, cy, half, reach, sees, x, y, types, head, nxt):
    """The field-of-view test on the agents of the cells within range + r of (px, py)."""
    if reach == math.inf:
        return _fov_pairs(i, px, py, cx, cy, half, reach, sees, x, y, types)
    e = reach + AGENT_RADIUS + grid.MARGIN
    for u in range(grid.cell_index(px - e), grid.cell_index(px + e) + 1):
        for v in range(grid.cell_index(py - e), grid.cell_index(py + e) + 1):
            j = head[u * grid.SIDE + v]
            while j >= 0:
                seen = fov_sees(x[j] - px, y[j] - py, cx, cy, half, reach)
                if seen and _visible(i, j, sees, types):
                    return True
                j = nxt[j]
    return False


@njit(cache=True, inline="always")
def _sense(i, px, py, cx, cy, kind, half, reach, sees, x, y, types, use_grid, head, nxt, occ):
    """True reading of a sensor (kind, half-angle, range, sees: ``general_sensors``) of agent
    i at (px, py) looking along (cx, cy). Scalars, not the sensor's row: a view per call costs
    reference counting."""
    if kind == FIELD_OF_VIEW:
        if use_grid:
            return _fov_grid(i, px, py, cx, cy, half, reach, sees, x, y, types, head, nxt)
        return _fov_pairs(i, px, py, cx, cy, half, reach, sees, x, y, types)
    if use_grid:
        return _ray_grid(i, px, py, cx, cy, reach, sees, x, y, types, head, nxt, occ)
    return _ray_pairs(i, px, py, cx, cy, reach, sees, x, y, types)


@njit(cache=True, inline="always")
def _pair_candidates(i, nx, ny, bx, by, out):
    """All-pair broad phase: agents j != i whose box overlaps (nx, ny)'s, in increasing j."""
    k = 0
    for j in range(bx.shape[0]):
        if j != i and (abs(by[j] - ny) < COLLISION_DIST) & (abs(bx[j] - nx) < COLLISION_DIST):
            out[k] = j
            k += 1
    return k


@njit(cache=True, inline="always")
def _collide(px, py, x, y, cand, k):
    """The collision passes (spec §2.3): push (px, py) off the first candidate in contact."""
    for _ in range(COLLISION_PASSES if k > 0 else 0):
        hit = False
        dx = 0.0
        dy = 0.0
        for c in range(k):
            dx = px - x[cand[c]]
            dy = py - y[cand[c]]
            if dx * dx + dy * dy <= CONTACT_D2:
                hit = True
                break
        if not hit:
            break
        d = math.sqrt(dx * dx + dy * dy)
        push = (COLLISION_DIST - d + 0.01) / (d + 0.001)
        px = px + dx * push
        py = py + dy * push
    return px, py


@njit(cache=True)
def _occupied(x, y, occ):
    """``occ``: the first and last column and row of the cells holding the agents (x, y)."""
    occ[0] = occ[2] = grid.SIDE
    occ[1] = occ[3] = -1
    for j in range(x.shape[0]):
        _widen(occ, x[j], y[j])


@njit(cache=True, inline="always")
def _widen(occ, px, py):
    """Widen ``occ`` to hold (px, py): during a tick it only grows, so it holds the agents that
    moved and those still where the tick found them."""
    u = grid.cell_index(px)
    v = grid.cell_index(py)
    occ[0] = min(occ[0], u)
    occ[1] = max(occ[1], u)
    occ[2] = min(occ[2], v)
    occ[3] = max(occ[3], v)


@njit(cache=True)
def _turn(sensor, speed, turn, theta, cos, sin, ncos, nsin, v):
    """Every agent's speed of this tick and new heading (its own sensor state only)."""
    for i in range(sensor.shape[0]):
        s = sensor[i]
        v[i] = speed[i, s]
        w = turn[i, s]
        if w != 0.0:
            theta[i] = theta[i] + w
            ncos[i], nsin[i] = cos_sin(theta[i])
        else:
            ncos[i] = cos[i]
            nsin[i] = sin[i]


@njit(cache=True)
def _tick(t, seed, sensors, types, grid_mode, pose, box, vel, motion, sensor, grids, cand, occ):
    """One tick of every agent in list order (module docstring), in place.

    ``pose``: ``(5, N)`` x, y, theta, cos, sin; ``box``: ``(2, N)`` box x, y; ``vel``: ``(2, N)``
    this tick's displacements (output); ``motion``: ``(3, N)`` scratch: speed, new cos, new sin;
    ``sensor``: ``(N,) int64`` states; ``grids``: ``(2, SIDE^2 + 2N) int64`` box and position
    grids (head, nxt, where), unused without the grid; ``cand``: ``(N,) int64`` scratch.
    """
    x, y, theta, cos, sin = pose[0], pose[1], pose[2], pose[3], pose[4]
    n = x.shape[0]
    cells = grid.SIDE * grid.SIDE
    b_head, b_nxt, b_where = grids[0, :cells], grids[0, cells : cells + n], grids[0, cells + n :]
    p_head, p_nxt, p_where = grids[1, :cells], grids[1, cells : cells + n], grids[1, cells + n :]
    bx, by = box[0], box[1]  # views made once: each costs reference counting
    if grid_mode == SENSOR_GRID:
        _occupied(x, y, occ)
    for i in range(n):
        nx = min(max(x[i] + motion[0, i] * cos[i], CLAMP_LO), CLAMP_HI)
        ny = min(max(y[i] + motion[0, i] * sin[i], CLAMP_LO), CLAMP_HI)
        bx[i] = nx
        by[i] = ny
        if grid_mode >= COLLISION_GRID:
            grid.place(b_head, b_nxt, b_where, i, nx, ny)
            k = grid.box_candidates(b_head, b_nxt, i, nx, ny, bx, by, COLLISION_DIST, cand)
        else:
            k = _pair_candidates(i, nx, ny, bx, by, cand)
        px, py = _collide(nx, ny, x, y, cand, k)
        vel[0, i] = px - x[i]
        vel[1, i] = py - y[i]
        x[i] = px
        y[i] = py
        if grid_mode == SENSOR_GRID:
            grid.place(p_head, p_nxt, p_where, i, px, py)
            _widen(occ, px, py)
        state = 0
        for kk in range(sensors.shape[0]):
            angle = sensors[kk, ANGLE]
            if angle == 0.0:
                cx, cy = motion[1, i], motion[2, i]
            else:
                cx, cy = cos_sin(theta[i] + angle)
            hit = _sense(i, px, py, cx, cy, sensors[kk, KIND], sensors[kk, HALF_ANGLE],
                         sensors[kk, RANGE], np.int64(sensors[kk, SEES]), x, y, types,
                         grid_mode == SENSOR_GRID, p_head, p_nxt, occ)  # fmt: skip
            if noisy(hit, seed, i, t, kk, sensors[kk, FALSE_POSITIVE], sensors[kk, FALSE_NEGATIVE]):
                state |= 1 << kk
        sensor[i] = state
        cos[i] = motion[1, i]
        sin[i] = motion[2, i]


@njit(cache=True)
def run_general(controllers, types, n_types, x, y, theta, seed, sensors, steps, window, grid_mode,
                features, traj_pos, traj_head, traj_sens):  # fmt: skip
    """Simulate one swarm for ``steps`` ticks from the given poses (final poses on return).

    Args:
        controllers: ``(M, S, 2) float64`` wheel speeds per type and sensor state;
        types: ``(N,) int8``; x, y, theta: ``(N,) float64``; seed: the run's seed (noise);
        sensors: ``(K, 7) float64``; window: features average the last ``window`` ticks;
        grid_mode: 0 all-pair scans, 1 the collision grid, 2 also the sensor grid (same results);
        features: ``(5 (M + 1),) float64`` output; traj_*: ``(steps + 1, N, ...)`` or
        ``(0, N, ...)`` to skip recording (frame 0 the start, frame t after tick t).

    Returns:
        ``(N,) int64`` final sensor states.
    """
    n = x.shape[0]
    n_states = controllers.shape[1]
    speed = np.empty((n, n_states))
    turn = np.empty((n, n_states))
    for i in range(n):
        for s in range(n_states):
            v_l = controllers[types[i], s, 0]
            v_r = controllers[types[i], s, 1]
            speed[i, s] = v_l + v_r
            turn[i, s] = (v_l - v_r) / AXLE
    pose = np.empty((5, n))
    pose[0], pose[1], pose[2] = x, y, theta
    for i in range(n):
        pose[3, i], pose[4, i] = cos_sin(theta[i])
    box = pose[:2].copy()
    vel = np.zeros((2, n))
    motion = np.zeros((3, n))
    sensor = np.zeros(n, dtype=np.int64)
    cells = grid.SIDE * grid.SIDE
    grids = np.full((2, cells + 2 * n), -1, dtype=np.int64)
    if grid_mode >= COLLISION_GRID:
        for i in range(n):
            grid.place(grids[0, :cells], grids[0, cells : cells + n], grids[0, cells + n :], i,
                       x[i], y[i])  # fmt: skip
            grid.place(grids[1, :cells], grids[1, cells : cells + n], grids[1, cells + n :], i,
                       x[i], y[i])  # fmt: skip
    cand = np.empty(n, dtype=np.int64)
    occ = np.zeros(4, dtype=np.int64)
    record = traj_pos.shape[0] > 0
    if record:
        _record(traj_pos, traj_head, traj_sens, 0, pose, sensor)
    features[:] = 0.0
    first = max(steps - window, 0)
    for t in range(steps):
        _turn(sensor, speed, turn, pose[2], pose[3], pose[4], motion[1], motion[2], motion[0])
        _tick(t, seed, sensors, types, grid_mode, pose, box, vel, motion, sensor, grids, cand, occ)
        if t >= first:
            add_type_features(pose[0], pose[1], vel[0], vel[1], types, n_types, features)
        if record:
            _record(traj_pos, traj_head, traj_sens, t + 1, pose, sensor)
    counted = steps - first
    if counted > 0:
        for k in range(features.shape[0]):
            features[k] /= counted
    x[:] = pose[0]
    y[:] = pose[1]
    theta[:] = pose[2]
    return sensor


@njit(cache=True)
def _record(traj_pos, traj_head, traj_sens, frame, pose, sensor):
    for i in range(sensor.shape[0]):
        traj_pos[frame, i, 0] = pose[0, i]
        traj_pos[frame, i, 1] = pose[1, i]
        traj_head[frame, i] = pose[2, i]
        traj_sens[frame, i] = sensor[i]


@njit(cache=True, parallel=True, nogil=True)
def run_general_batch(controllers, types, n_types, x, y, theta, seeds, sensors, steps, window,
                      grid_mode, features, states, traj_pos, traj_head, traj_sens):  # fmt: skip
    """:func:`run_general` over a batch, in parallel over simulations: ``controllers (B, M, S,
    2)``, types/x/y/theta ``(B, N)``, seeds ``(B,)``, sensors ``(B, K, 7)``, features
    ``(B, 5 (M + 1))`` and states ``(B, N)`` outputs, traj_* ``(B, frames, N, ...)``. Each run
    touches only its own rows."""
    for b in prange(x.shape[0]):
        states[b] = run_general(controllers[b], types[b], n_types, x[b], y[b], theta[b], seeds[b],
                                sensors[b], steps, window, grid_mode, features[b], traj_pos[b],
                                traj_head[b], traj_sens[b])  # fmt: skip
