"""Brown et al.'s five features of each type's agents and of the whole swarm, for M types.

The generalisation of ``features.add_swarm_features`` (spec §6): group g < M is the agents of
type g, group M the whole swarm. Every group's sums run over its agents in list order with the
very operations of that function, so for M = 2 with the type-A agents first (the paper's swarm)
each number is bit-identical to its [A(5), B(5), all(5)].
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swarmatlas.sim.features import RADIAL_VARIANCE_WEIGHT, WORLD_RADIUS


@njit(cache=True)
def add_type_features(x, y, vel_x, vel_y, types, n_types, out):
    """Features of one tick added into ``out``: ``(5 (M + 1),) float64``.

    ``out[5 g + k] += feature_k`` of group g (type g for g < M, all for g = M), k in [speed,
    angular momentum, radial variance, scatter, group rotation]. ``x, y, vel_x, vel_y``:
    ``(N,) float64``; ``types``: ``(N,) int8`` in [0, M). An empty group adds nothing.
    """
    n = x.shape[0]
    groups = n_types + 1
    size = np.zeros(groups)
    acc = np.zeros((groups, 8))  # per group: sum x, sum y, speed, ang, dist, scatter, rot, var
    dist = np.empty((2, n))  # |x_i - centre| in the agent's own group and in the swarm
    for i in range(n):
        g = np.int64(types[i])
        size[g] += 1.0
        size[n_types] += 1.0
        for h in (g, n_types):
            acc[h, 0] += x[i]
            acc[h, 1] += y[i]
    for h in range(groups):
        if size[h] > 0:
            acc[h, 0] /= size[h]
            acc[h, 1] /= size[h]
    for i in range(n):
        g = np.int64(types[i])
        vx = vel_x[i]
        vy = vel_y[i]
        speed = math.sqrt(vx * vx + vy * vy)
        for slot in range(2):
            h = g if slot == 0 else n_types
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
    for h in range(groups):
        if size[h] > 0:
            acc[h, 4] /= size[h]  # now the mean distance
    for i in range(n):
        g = np.int64(types[i])
        for slot in range(2):
            h = g if slot == 0 else n_types
            dev = dist[slot, i] - acc[h, 4]
            acc[h, 7] += dev * dev
    rw = WORLD_RADIUS
    for h in range(groups):
        m = size[h]
        if m > 0:
            out[5 * h + 0] += acc[h, 2] / m
            out[5 * h + 1] += acc[h, 3] / (m * rw)
            out[5 * h + 2] += RADIAL_VARIANCE_WEIGHT * acc[h, 7] / (m * rw * rw)
            out[5 * h + 3] += acc[h, 5] / (m * rw * rw)
            out[5 * h + 4] += acc[h, 6] / m
