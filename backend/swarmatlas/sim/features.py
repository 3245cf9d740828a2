"""Brown et al.'s five behaviour features of a group of agents at one tick (spec §6)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: Normaliser of the features: |(W/2, H/2)| (spec §1.1).
WORLD_RADIUS = math.sqrt(250.0**2 + 250.0**2)
RADIAL_VARIANCE_WEIGHT = 20.0


@njit(cache=True)
def add_swarm_features(x, y, vel_x, vel_y, n_a, out):
    """Brown et al.'s features of one tick, type-aware, added into ``out``: ``(15,) float64``.

    ``out[5 g + k] += feature_k`` of group g in [type A (agents 0..n_a-1), type B (the others),
    all], k in [speed, angular momentum, radial variance, scatter, group rotation] (spec §6.2-3),
    each group about its own centre of mass. ``x, y``: ``(N,) float64`` positions; ``vel_x,
    vel_y``: ``(N,)`` this tick's displacements. An agent sitting exactly on its centre is skipped
    by group rotation (a one-agent group gives 0, never NaN); an empty group adds nothing.

    The three groups in one pass over the agents: each sum still runs over its group in list
    order, so every number is the one of three separate passes.
    """
    n = x.shape[0]
    size = np.array([n_a, n - n_a, n], dtype=np.float64)
    acc = np.zeros((3, 8))  # per group: sum x, sum y, speed, ang, dist, scatter, rot, var
    dist = np.empty((2, n))  # |x_i - centre| in the agent's own group and in the swarm
    for i in range(n):
        g = 0 if i < n_a else 1
        for h in (g, 2):
            acc[h, 0] += x[i]
            acc[h, 1] += y[i]
    for h in range(3):
        if size[h] > 0:
            acc[h, 0] /= size[h]
            acc[h, 1] /= size[h]
    for i in range(n):
        g = 0 if i < n_a else 1
        vx = vel_x[i]
        vy = vel_y[i]
        speed = math.sqrt(vx * vx + vy * vy)
        for slot in range(2):
            h = g if slot == 0 else 2
            rx = x[i] - acc[h, 0]
            ry = y[i] - acc[h, 1]
            acc[h, 2] += speed
            cross = vx * ry - vy * rx
            acc[h, 3] += cross
            r2 = rx * rx + ry * ry
            r = math.sqrt(r2)
            dist[slot, i] = r
            acc[h, 4] += r
            acc[h, 5] += r2
            if r > 0.0:
                acc[h, 6] += cross / r
    for h in range(3):
        if size[h] > 0:
            acc[h, 4] /= size[h]  # now the mean distance
    for i in range(n):
        g = 0 if i < n_a else 1
        for slot in range(2):
            h = g if slot == 0 else 2
            dev = dist[slot, i] - acc[h, 4]
            acc[h, 7] += dev * dev
    rw = WORLD_RADIUS
    for h in range(3):
        m = size[h]
        if m > 0:
            out[5 * h + 0] += acc[h, 2] / m
            out[5 * h + 1] += acc[h, 3] / (m * rw)
            out[5 * h + 2] += RADIAL_VARIANCE_WEIGHT * acc[h, 7] / (m * rw * rw)
            out[5 * h + 3] += acc[h, 5] / (m * rw * rw)
            out[5 * h + 4] += acc[h, 6] / m
