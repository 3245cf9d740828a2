"""Pure numba kernels of the simulator: ticks, the sensor, collisions, a whole run, a batch.

Every kernel takes arrays and scalars and returns or fills arrays: no globals, no objects, no
I/O, no random numbers. Coordinates are world units (the 500 x 500 arena), x to the right, y
DOWN, headings in radians (never wrapped). Agents are processed in list order, type A first
(reference spec §2.2).

Where the time goes, per agent step: the cosine and sine of the new heading (one glibc
``sincos``, bit-identical to ``cos`` and ``sin``, see ``trig.py``), about a third; and the two
scans over all agents (collision broad phase and ray sensor), which run as one pass of the float32
prefilter of ``prefilter.py`` (8 agents per vector instruction) whose few candidates get the exact
float64 tests, in list order, so every result is the one of the exact all-pairs tests.

Numba's cache does not notice edits to the other modules these kernels call (``trig``,
``prefilter``, ``features``): after editing one of them, delete ``__pycache__`` here.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from swarmatlas.sim.features import RADIAL_VARIANCE_WEIGHT, WORLD_RADIUS, add_swarm_features
from swarmatlas.sim.prefilter import (
    BOX_BITS,
    LANES,
    RAY_BITS,
    SURE_BITS,
    block_masks,
    float32_padded,
    lowest_bit,
    thresholds,
)
from swarmatlas.sim.trig import cos_sin

__all__ = [
    "RADIAL_VARIANCE_WEIGHT",
    "WORLD_RADIUS",
    "add_swarm_features",
    "run",
    "run_batch",
    "sense",
]

WORLD_SIZE = 500.0
AGENT_RADIUS = 5.0
#: Walls clamp an agent's centre to [r + padding, W - r - padding] = [20, 480] (spec §1.1).
CLAMP_LO = 20.0
CLAMP_HI = 480.0
#: Turn rate divides the wheel difference by 2r (spec §2.1).
AXLE = 2.0 * AGENT_RADIUS
COLLISION_DIST = 2.0 * AGENT_RADIUS
COLLISION_PASSES = 10
#: How far the collision passes of one step can carry an agent: each push is < 2r + 0.01.
COLLISION_REACH = COLLISION_PASSES * (COLLISION_DIST + 0.01)
#: sqrt(d2) <= 2r exactly when d2 <= 100 + 2^-46 (the square root is correctly rounded), so the
#: narrow phase only takes the square root of the pair it pushes from.
CONTACT_D2 = float(np.nextafter(COLLISION_DIST * COLLISION_DIST, np.inf))
#: The ray sees an agent whose centre is within r of its line (spec §3).
R2 = AGENT_RADIUS * AGENT_RADIUS
N_FEATURES = 5
N_AWARE_FEATURES = 15
FEATURE_WINDOW = 100

#: Columns of the ``(N, 16) float64`` state of :func:`step_ticks`, one row per agent.
X, Y, THETA, COS, SIN, BOX_X, BOX_Y, VEL_X, VEL_Y = range(9)
V0, V1, W0, W1, SPEED, NEW_COS, NEW_SIN = range(9, 16)
N_STATE = 16


@njit(cache=True, error_model="numpy")
def step_ticks(state, sensor, mirror, scratch, limits, prefilter, ticks):
    """Advance every agent by ``ticks`` ticks, in list order each tick, in place.

    Args:
        state: ``(N, 16) float64``, row i = agent i: X, Y (position), THETA (heading), COS, SIN
            (of THETA), BOX_X, BOX_Y (its cached collision box: the post-clamp, pre-correction
            position of its own last step; spec §2.3 stale boxes), VEL_X, VEL_Y (filled with this
            tick's actual displacement), V0, V1, W0, W1 (speed v_l + v_r and turn rate
            (v_l - v_r) / 10 when its sensor is off / on), SPEED, NEW_COS, NEW_SIN (scratch of a
            tick). One row per agent because the agents' loop reads one agent at a time (5% faster
            than a row per quantity); the scans read the float32 mirror, a row per quantity.
            Agent i sees agents j < i already moved this tick (spec §2.2).
        sensor: ``(N,) int64`` sensor state left by each agent's previous step (drives this move).
        mirror: ``(4, M) float32`` rows x, y, box x, box y, M a multiple of 8, NaN padded.
        scratch: ``(M // 8 + N,) int64``: the prefilter's bits of each block of 8 agents, then
            the list of colliding candidates.
        limits: ``(4,) float32`` prefilter thresholds; prefilter: False to test every agent
            exactly (see ``prefilter.thresholds``).

    Each tick first turns every agent: an agent moves on its old heading and then turns by an
    amount that depends only on its own sensor state (spec §2.1), which no other agent's step
    changes before its own, so all turns (and their libm calls) can come first. Then each agent,
    in list order, moves, resolves its collisions and senses. One prefilter pass finds its box
    and ray candidates at the post-clamp position; only a collision push that moves the agent
    makes the ray look again, from where it ended.

    This is one long function on purpose: each array handed to a helper, even an inlined one,
    costs two atomic reference-counting operations, and those were a fifth of the time. Helpers
    run only on the rare rays the prefilter cannot decide. The error model "numpy" drops the
    zero-division checks; no denominator here can be zero.
    """
    box, ahead, near, far = limits[0], limits[1], limits[2], limits[3]
    n_blocks = mirror.shape[1] // LANES
    for _ in range(ticks):
        for i in range(sensor.shape[0]):  # turn
            on = sensor[i] != 0
            state[i, SPEED] = state[i, V1] if on else state[i, V0]
            w = state[i, W1] if on else state[i, W0]
            if w != 0.0:
                state[i, THETA] = state[i, THETA] + w
                state[i, NEW_COS], state[i, NEW_SIN] = cos_sin(state[i, THETA])
            else:
                state[i, NEW_COS] = state[i, COS]
                state[i, NEW_SIN] = state[i, SIN]
        for i in range(sensor.shape[0]):
            nx = min(max(state[i, X] + state[i, SPEED] * state[i, COS], CLAMP_LO), CLAMP_HI)
            ny = min(max(state[i, Y] + state[i, SPEED] * state[i, SIN], CLAMP_LO), CLAMP_HI)
            state[i, BOX_X] = nx
            state[i, BOX_Y] = ny
            cx = np.float32(state[i, NEW_COS])
            cy = np.float32(state[i, NEW_SIN])
            others = ~(np.int64(0x10101) << (i % LANES))  # clears agent i's own bits
            px = nx
            py = ny
            pushed = False
            while True:
                # The prefilter from (px, py): the post-clamp position, or where a collision push
                # moved the agent (then only the ray bits are used).
                qx = np.float32(px)
                qy = np.float32(py)
                seen = np.int64(0)
                for b in range(n_blocks):
                    if prefilter:
                        m = block_masks(mirror, b * LANES, qx, qy, cx, cy, box, ahead, near, far)
                    else:
                        m = _every_agent(b, sensor.shape[0])
                    m &= others if b == i // LANES else np.int64(-1)
                    scratch[b] = m
                    seen |= m
                if pushed or (seen >> BOX_BITS) & 0xFF == 0:
                    break
                # Collision passes (spec §2.3). No box and no other agent moves during agent i's
                # passes, so the overlapping boxes (the exact test on the box candidates) are
                # listed once, in order.
                k = n_blocks
                for b in range(n_blocks):
                    m = (scratch[b] >> BOX_BITS) & 0xFF
                    while m != 0:
                        j = b * LANES + lowest_bit(m)
                        m &= m - 1
                        if (abs(state[j, BOX_Y] - ny) < COLLISION_DIST) & (
                            abs(state[j, BOX_X] - nx) < COLLISION_DIST
                        ):
                            scratch[k] = j
                            k += 1
                for _ in range(COLLISION_PASSES if k > n_blocks else 0):
                    hit = False
                    dx = 0.0
                    dy = 0.0
                    for c in range(n_blocks, k):
                        dx = px - state[scratch[c], X]
                        dy = py - state[scratch[c], Y]
                        if dx * dx + dy * dy <= CONTACT_D2:
                            hit = True
                            break
                    if not hit:
                        break
                    d = math.sqrt(dx * dx + dy * dy)
                    push = (COLLISION_DIST - d + 0.01) / (d + 0.001)
                    px = px + dx * push
                    py = py + dy * push
                if px == nx and py == ny:
                    break
                pushed = True
            state[i, VEL_X] = px - state[i, X]
            state[i, VEL_Y] = py - state[i, Y]
            state[i, X] = px
            state[i, Y] = py
            # Sure hits decide most rays; the exact test runs on possible hits only when there is
            # no sure one (rare, so a predictable branch: the decision itself is data).
            sure = (seen >> SURE_BITS) & 0xFF
            sensor[i] = sure != 0
            if (sure == 0) & ((seen >> RAY_BITS) & 0xFF != 0):
                sensor[i] = _ray_hit(i, px, py, state, scratch, n_blocks)
            # Written after the agent's own scans (which ignore its own lane).
            mirror[0, i] = np.float32(px)
            mirror[1, i] = np.float32(py)
            mirror[2, i] = np.float32(nx)
            mirror[3, i] = np.float32(ny)
            state[i, COS] = state[i, NEW_COS]
            state[i, SIN] = state[i, NEW_SIN]


@njit(cache=True, inline="always")
def _every_agent(b, n):
    """Bits of :func:`block_masks` that make every agent of block b a box and ray candidate."""
    valid = (np.int64(1) << min(LANES, n - b * LANES)) - 1
    return (valid << BOX_BITS) | (valid << RAY_BITS)


@njit(cache=True)
def _ray_hit(i, qx, qy, state, scratch, n_blocks):
    """The exact sensor test (centre ahead, a >= 0, and |r|^2 - a^2 <= r^2) of agent i at
    (qx, qy) along its new heading, on the possible hits of ``scratch[:n_blocks]``, in order."""
    cx = state[i, NEW_COS]
    cy = state[i, NEW_SIN]
    for b in range(n_blocks):
        m = (scratch[b] >> RAY_BITS) & 0xFF
        while m != 0:
            j = b * LANES + lowest_bit(m)
            m &= m - 1
            rx = state[j, X] - qx
            ry = state[j, Y] - qy
            a = rx * cx + ry * cy
            if a >= 0.0 and rx * rx + ry * ry - a * a <= R2:
                return True
    return False


@njit(cache=True)
def sense(i, px, py, heading, x, y):
    """Binary line-of-sight sensor of agent i at (px, py) looking along ``heading``, exactly.

    Returns 1 when some other agent's centre lies ahead (projection >= 0) within perpendicular
    distance r of the infinite ray, else 0. Walls are invisible; both types are seen (spec §3).
    ``x, y``: ``(N,) float64`` positions, agent i's own at (px, py).
    """
    cx, cy = cos_sin(heading)
    r2 = AGENT_RADIUS * AGENT_RADIUS
    for j in range(x.shape[0]):
        rx = x[j] - px
        ry = y[j] - py
        a = rx * cx + ry * cy
        if j != i and a >= 0.0 and rx * rx + ry * ry - a * a <= r2:
            return 1
    return 0


@njit(cache=True)
def initial_state(controllers, types, x, y, theta):
    """The ``(N, 16) float64`` state of :func:`step_ticks` and its ``(4, M) float32`` mirror.

    Speeds v = v_l + v_r (world units per tick) and turn rates omega = (v_l - v_r) / 10
    (radians per tick, spec §2.1) of agent i's controller ``controllers[types[i]]``.
    """
    n = x.shape[0]
    state = np.zeros((n, N_STATE))
    state[:, X] = x
    state[:, Y] = y
    state[:, THETA] = theta
    state[:, BOX_X] = x
    state[:, BOX_Y] = y
    for i in range(n):
        state[i, COS], state[i, SIN] = cos_sin(theta[i])
        for s in range(2):  # sensor off, on
            v_l = controllers[types[i], 2 * s]
            v_r = controllers[types[i], 2 * s + 1]
            state[i, V0 + s] = v_l + v_r
            state[i, W0 + s] = (v_l - v_r) / AXLE
    px = float32_padded(x)
    py = float32_padded(y)
    mirror = np.empty((4, px.shape[0]), dtype=np.float32)
    mirror[0] = px
    mirror[1] = py
    mirror[2] = px
    mirror[3] = py
    return state, mirror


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
    state, mirror = initial_state(controllers, types, x, y, theta)
    scratch = np.zeros(mirror.shape[1] // LANES + n, dtype=np.int64)
    limits = np.zeros(4, dtype=np.float32)
    prefilter = thresholds(x, y, CLAMP_HI, COLLISION_REACH, COLLISION_DIST, AGENT_RADIUS, limits)
    sensor = np.zeros(n, dtype=np.int64)
    px, py, heading, vel_x, vel_y = (
        state[:, X],
        state[:, Y],
        state[:, THETA],
        state[:, VEL_X],
        state[:, VEL_Y],
    )
    record = traj_pos.shape[0] > 0
    if record:
        _record(traj_pos, traj_head, traj_sens, 0, px, py, heading, sensor)
    aware[:] = 0.0
    first = max(steps - window, 0)
    if not record:  # one call for the ticks before the feature window
        step_ticks(state, sensor, mirror, scratch, limits, prefilter, first)
    for t in range(first if not record else 0, steps):
        step_ticks(state, sensor, mirror, scratch, limits, prefilter, 1)
        if t >= first:
            add_swarm_features(px, py, vel_x, vel_y, n_a, aware)
        if record:
            _record(traj_pos, traj_head, traj_sens, t + 1, px, py, heading, sensor)
    counted = steps - first
    if counted > 0:
        for k in range(aware.shape[0]):
            aware[k] /= counted
    x[:] = px
    y[:] = py
    theta[:] = heading
    return sensor


@njit(cache=True)
def _record(traj_pos, traj_head, traj_sens, frame, x, y, theta, sensor):
    for i in range(x.shape[0]):
        traj_pos[frame, i, 0] = x[i]
        traj_pos[frame, i, 1] = y[i]
        traj_head[frame, i] = theta[i]
        traj_sens[frame, i] = sensor[i]


@njit(cache=True, parallel=True, nogil=True)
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
