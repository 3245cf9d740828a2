"""Pure numba kernels of the simulator: one tick, the sensor, collisions and the features.

Every kernel takes arrays and scalars and returns or fills arrays: no globals, no objects, no
I/O, no random numbers. Coordinates are world units (the 500 x 500 arena), x to the right, y
DOWN, headings in radians (never wrapped). Agents are processed in list order, type A first
(reference spec §2.2).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

WORLD_SIZE = 500.0
AGENT_RADIUS = 5.0
#: Walls clamp an agent's centre to [r + padding, W - r - padding] = [20, 480] (spec §1.1).
CLAMP_LO = 20.0
CLAMP_HI = 480.0
#: Turn rate divides the wheel difference by 2r (spec §2.1).
AXLE = 2.0 * AGENT_RADIUS
COLLISION_DIST = 2.0 * AGENT_RADIUS
COLLISION_PASSES = 10
#: Normaliser of the features: |(W/2, H/2)| (spec §1.1).
WORLD_RADIUS = math.sqrt(250.0**2 + 250.0**2)
RADIAL_VARIANCE_WEIGHT = 20.0
N_FEATURES = 5
N_AWARE_FEATURES = 15
FEATURE_WINDOW = 100


@njit(cache=True)
def step_tick(x, y, theta, cos_h, sin_h, sensor, box_x, box_y, vel_x, vel_y, controllers, types):
    """Advance every agent by one tick, in list order, in place.

    Args:
        x, y, theta: ``(N,) float64`` poses; agent i sees agents j < i already moved this tick.
        cos_h, sin_h: ``(N,) float64`` cos and sin of theta, kept in step with it (the heading an
            agent senses along is the one it moves on next tick, so each is computed once).
        sensor: ``(N,) int64`` sensor state left by each agent's previous step (drives this move).
        box_x, box_y: ``(N,) float64`` centres of the cached collision boxes (post-clamp,
            pre-correction position of each agent's own last step; spec §2.3 stale boxes).
        vel_x, vel_y: ``(N,) float64`` filled with each agent's actual displacement this tick.
        controllers: ``(2, 4) float64`` [v_l0, v_r0, v_l1, v_r1] for type A (row 0) and B (row 1).
        types: ``(N,) int8`` 0 = A, 1 = B.
    """
    n = x.shape[0]
    for i in range(n):
        t = types[i]
        s = sensor[i]
        v_l = controllers[t, 2 * s]
        v_r = controllers[t, 2 * s + 1]
        speed = v_l + v_r
        omega = (v_l - v_r) / AXLE
        old_x = x[i]
        old_y = y[i]
        # Move on the old heading, then turn.
        nx = old_x + speed * cos_h[i]
        ny = old_y + speed * sin_h[i]
        if omega != 0.0:
            theta[i] = theta[i] + omega
            cos_h[i] = math.cos(theta[i])
            sin_h[i] = math.sin(theta[i])
        nx = min(max(nx, CLAMP_LO), CLAMP_HI)
        ny = min(max(ny, CLAMP_LO), CLAMP_HI)
        box_x[i] = nx
        box_y[i] = ny
        nx, ny = _collide(i, nx, ny, x, y, box_x, box_y)
        x[i] = nx
        y[i] = ny
        vel_x[i] = nx - old_x
        vel_y[i] = ny - old_y
        sensor[i] = sense_dir(i, nx, ny, cos_h[i], sin_h[i], x, y)


@njit(cache=True)
def _collide(i, px, py, x, y, box_x, box_y):
    """Self-only collision push of agent i at (px, py); returns its corrected position.

    Up to 10 passes; each pass pushes agent i away from the first agent in list order whose cached
    box overlaps agent i's box (fixed at its post-clamp position for all passes) and whose centre is
    within 2r, by the overlap plus 0.01 (spec §2.3). The other agent never moves. Since no box
    changes during agent i's passes, the broad phase is done once, branch-free (vectorisable).
    """
    n = x.shape[0]
    bx = box_x[i]
    by = box_y[i]
    n_candidates = 0
    for j in range(n):
        n_candidates += (abs(box_y[j] - by) < COLLISION_DIST) & (
            abs(box_x[j] - bx) < COLLISION_DIST
        )
    if n_candidates <= 1:  # only agent i itself
        return px, py
    for _ in range(COLLISION_PASSES):
        hit = False
        dx = 0.0
        dy = 0.0
        d = 0.0
        for j in range(n):
            if j == i:
                continue
            if abs(box_y[j] - by) < COLLISION_DIST and abs(box_x[j] - bx) < COLLISION_DIST:
                dx = px - x[j]
                dy = py - y[j]
                d = math.sqrt(dx * dx + dy * dy)
                if d <= COLLISION_DIST:
                    hit = True
                    break
        if not hit:
            break
        push = (COLLISION_DIST - d + 0.01) / (d + 0.001)
        px = px + dx * push
        py = py + dy * push
    return px, py


@njit(cache=True)
def sense(i, px, py, heading, x, y):
    """Binary line-of-sight sensor of agent i at (px, py) looking along ``heading``.

    Returns 1 when some other agent's centre lies ahead (projection >= 0) within perpendicular
    distance r of the infinite ray, else 0. Walls are invisible; both types are seen (spec §3).
    """
    return sense_dir(i, px, py, math.cos(heading), math.sin(heading), x, y)


@njit(cache=True)
def sense_dir(i, px, py, cx, cy, x, y):
    """:func:`sense` with the ray's unit direction (cx, cy) given (branch-free, vectorisable)."""
    r2 = AGENT_RADIUS * AGENT_RADIUS
    hits = 0
    for j in range(x.shape[0]):
        rx = x[j] - px
        ry = y[j] - py
        a = rx * cx + ry * cy
        hits += (a >= 0.0) & (rx * rx + ry * ry - a * a <= r2)
    # agent i itself (rx = ry = 0) always passes the test above
    self_hit = 1  # a = 0 >= 0 and 0 <= r2
    return 1 if hits - self_hit > 0 else 0


@njit(cache=True)
def group_features(x, y, vel_x, vel_y, lo, hi, out, offset):
    """Brown et al.'s five features of agents ``lo..hi-1`` at one tick, added into ``out``.

    Writes ``out[offset + k] += feature_k`` for k in [speed, angular momentum, radial variance,
    scatter, group rotation] (spec §6.2), using the group's own centre of mass. An agent sitting
    exactly on the centre is skipped by group rotation (a one-agent group gives 0, never NaN).
    """
    n = hi - lo
    if n <= 0:
        return
    mx = 0.0
    my = 0.0
    for i in range(lo, hi):
        mx += x[i]
        my += y[i]
    mx /= n
    my /= n
    speed = 0.0
    ang = 0.0
    dist_sum = 0.0
    scatter = 0.0
    rot = 0.0
    for i in range(lo, hi):
        rx = x[i] - mx
        ry = y[i] - my
        vx = vel_x[i]
        vy = vel_y[i]
        speed += math.sqrt(vx * vx + vy * vy)
        cross = vx * ry - vy * rx
        ang += cross
        r2 = rx * rx + ry * ry
        r = math.sqrt(r2)
        dist_sum += r
        scatter += r2
        if r > 0.0:
            rot += cross / r
    mean_dist = dist_sum / n
    var = 0.0
    for i in range(lo, hi):
        rx = x[i] - mx
        ry = y[i] - my
        dev = math.sqrt(rx * rx + ry * ry) - mean_dist
        var += dev * dev
    rw = WORLD_RADIUS
    out[offset + 0] += speed / n
    out[offset + 1] += ang / (n * rw)
    out[offset + 2] += RADIAL_VARIANCE_WEIGHT * var / (n * rw * rw)
    out[offset + 3] += scatter / (n * rw * rw)
    out[offset + 4] += rot / n


@njit(cache=True)
def run(controllers, types, n_a, x, y, theta, steps, window, aware, traj_pos, traj_head, traj_sens):
    """Simulate one swarm for ``steps`` ticks from the given initial poses (modified in place).

    Args:
        controllers: ``(2, 4) float64``; types: ``(N,) int8``; n_a: number of type-A agents (first).
        x, y, theta: ``(N,) float64`` initial poses; hold the final poses on return.
        steps: number of ticks; window: features are the mean over the last ``window`` ticks.
        aware: ``(15,) float64`` output, [A(5), B(5), all(5)]; agnostic = ``aware[10:]``.
        traj_pos: ``(steps + 1, N, 2) float32`` or ``(0, N, 2)`` to skip recording; frame 0 is the
            initial placement and frame t the state after tick t. traj_head ``(steps + 1, N)``,
            traj_sens ``(steps + 1, N) uint8`` likewise.

    Returns:
        ``(N,) int64`` final sensor states.
    """
    n = x.shape[0]
    sensor = np.zeros(n, dtype=np.int64)
    box_x = x.copy()
    box_y = y.copy()
    vel_x = np.zeros(n)
    vel_y = np.zeros(n)
    cos_h = np.empty(n)
    sin_h = np.empty(n)
    for i in range(n):
        cos_h[i] = math.cos(theta[i])
        sin_h[i] = math.sin(theta[i])
    record = traj_pos.shape[0] > 0
    if record:
        _record(traj_pos, traj_head, traj_sens, 0, x, y, theta, sensor)
    aware[:] = 0.0
    first = max(steps - window, 0)
    for t in range(steps):
        step_tick(x, y, theta, cos_h, sin_h, sensor, box_x, box_y, vel_x, vel_y, controllers, types)
        if t >= first:
            group_features(x, y, vel_x, vel_y, 0, n_a, aware, 0)
            group_features(x, y, vel_x, vel_y, n_a, n, aware, 5)
            group_features(x, y, vel_x, vel_y, 0, n, aware, 10)
        if record:
            _record(traj_pos, traj_head, traj_sens, t + 1, x, y, theta, sensor)
    counted = steps - first
    if counted > 0:
        for k in range(aware.shape[0]):
            aware[k] /= counted
    return sensor


@njit(cache=True)
def _record(traj_pos, traj_head, traj_sens, frame, x, y, theta, sensor):
    for i in range(x.shape[0]):
        traj_pos[frame, i, 0] = x[i]
        traj_pos[frame, i, 1] = y[i]
        traj_head[frame, i] = theta[i]
        traj_sens[frame, i] = sensor[i]


@njit(cache=True, parallel=True)
def run_batch(
    controllers,
    types,
    n_a,
    x,
    y,
    theta,
    steps,
    window,
    aware,
    sensors,
    traj_pos,
    traj_head,
    traj_sens,
):
    """:func:`run` over a batch, in parallel over simulations (each one sequential inside).

    Args:
        controllers: ``(B, 2, 4)``; types ``(B, N) int8``; n_a ``(B,) int64``;
            x, y, theta ``(B, N)``
            initial poses, final on return; aware ``(B, 15)`` output; sensors ``(B, N) int64``
            output; traj_* ``(B, steps + 1, N, ...)``, or ``(B, 0, N, ...)`` to skip recording.

    Each simulation only touches its own rows, so results do not depend on the thread count.
    """
    for b in prange(x.shape[0]):
        sensors[b] = run(
            controllers[b],
            types[b],
            n_a[b],
            x[b],
            y[b],
            theta[b],
            steps,
            window,
            aware[b],
            traj_pos[b],
            traj_head[b],
            traj_sens[b],
        )
