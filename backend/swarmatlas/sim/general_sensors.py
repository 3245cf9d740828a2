"""Exact sensor tests and the seeded sensor noise of the general simulator (``general.py``).

Each test takes the offset ``(rx, ry)`` of another agent's centre from the sensing agent and the
unit direction ``(cx, cy)`` of the sensor (heading + mounting angle), and says whether that agent
is seen. Both kinds ignore walls and never see the sensing agent itself (the callers skip it).

* Line of sight (kind 0), the paper's ray (reference spec §3) with a range: the centre lies ahead
  (``a = r . d >= 0``), within r = 5 of the ray's line (``|r|^2 - a^2 <= 25``, the very
  operations of ``kernels._ray_hit``) and no further than ``range`` along it (``a <= range``;
  always true for an infinite range, so the paper's ray is unchanged).
* Field of view (kind 1), a cone of half-angle ``h`` around the sensor direction: seen when the
  other agent's disc contains the apex (``|r|^2 <= 25``), or when its disc touches the circle of
  radius ``range`` (``|r| <= range + 5``) and the angle phi between the sensor direction and the
  centre, ``atan2(|r x d|, r . d)`` in [0, pi], is at most ``h + asin(5 / |r|)`` (the disc's
  angular radius seen from the apex: exactly the rays of the cone that meet the disc). With an
  infinite range this is exactly "the disc meets the cone"; with a finite range it is the disc
  meeting the cone and the range circle, a little more generous than the sector near the two
  corners of its arc.

Noise: a reading of sensor k of agent i after tick t of the run with seed ``seed`` is flipped
with a uniform draw ``u = hash(seed, i, t, k)`` in [0, 1): a true 1 stays 1 when ``u >= fn``, a
true 0 becomes 1 when ``u < fp`` (the convention of ``perturbed._read``). The hash is a
counter-based SplitMix64 finaliser chain, so a draw depends on nothing but its four integers: not
on the batch, its order or the threads.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

AGENT_RADIUS = 5.0
R2 = AGENT_RADIUS * AGENT_RADIUS

#: Columns of a sensor row: kind, mounting angle, half-angle, range, sees, false +, false -.
KIND, ANGLE, HALF_ANGLE, RANGE, SEES, FALSE_POSITIVE, FALSE_NEGATIVE = range(7)
N_SENSOR_COLUMNS = 7
LINE_OF_SIGHT = 0
FIELD_OF_VIEW = 1

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)


@njit(cache=True, inline="always")
def ray_sees(rx, ry, cx, cy, reach):
    """Line-of-sight test (kind 0) of a centre at offset (rx, ry); ``reach``: the range."""
    a = rx * cx + ry * cy
    return a >= 0.0 and rx * rx + ry * ry - a * a <= R2 and a <= reach


@njit(cache=True, inline="always")
def fov_sees(rx, ry, cx, cy, half, reach):
    """Field-of-view test (kind 1) of a centre at offset (rx, ry): half-angle, range."""
    d2 = rx * rx + ry * ry
    if d2 <= R2:
        return True
    d = math.sqrt(d2)
    if d > reach + AGENT_RADIUS:
        return False
    phi = math.atan2(abs(rx * cy - ry * cx), rx * cx + ry * cy)
    return phi <= half + math.asin(AGENT_RADIUS / d)


@njit(cache=True, inline="always")
def _mix(z):
    z = (z ^ (z >> np.uint64(30))) * _M1
    z = (z ^ (z >> np.uint64(27))) * _M2
    return z ^ (z >> np.uint64(31))


@njit(cache=True)
def uniform(seed, agent, tick, sensor):
    """Draw in [0, 1) (53 bits) for the four non-negative integers; counter-based."""
    z = _mix(np.uint64(seed) + _GOLDEN)
    z = _mix(z ^ (np.uint64(agent) + _GOLDEN))
    z = _mix(z ^ (np.uint64(tick) + _GOLDEN))
    z = _mix(z ^ (np.uint64(sensor) + _GOLDEN))
    return np.float64(z >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@njit(cache=True)
def noisy(reading, seed, agent, tick, sensor, fp, fn):
    """The reported bit of a true ``reading`` (bool), flipped as the module says."""
    if fp == 0.0 and fn == 0.0:
        return reading
    u = uniform(seed, agent, tick, sensor)
    return u >= fn if reading else u < fp
