"""Brown et al.'s five behaviour features of a group of agents at one tick (spec §6)."""

from __future__ import annotations

import math

from numba import njit

#: Normaliser of the features: |(W/2, H/2)| (spec §1.1).
WORLD_RADIUS = math.sqrt(250.0**2 + 250.0**2)
RADIAL_VARIANCE_WEIGHT = 20.0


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
