"""A slow, obviously-correct NumPy version of one tick and of the features (spec §1-3, §6).

Written independently of the kernels, as directly from the spec as possible, to test them.
"""

from __future__ import annotations

import math

import numpy as np

R = 5.0
RW = math.hypot(250.0, 250.0)


def naive_tick(state: dict, controllers: np.ndarray, types: np.ndarray) -> None:
    """One sequential tick, in place. ``state`` holds pos (N, 2), theta (N,), sensor (N,),
    box (N, 2) (cached collision boxes) and vel (N, 2)."""
    pos, theta, sensor, box, vel = (state[k] for k in ("pos", "theta", "sensor", "box", "vel"))
    n = pos.shape[0]
    for i in range(n):
        c = controllers[types[i]]
        v_l, v_r = c[2 * sensor[i]], c[2 * sensor[i] + 1]
        v = v_l + v_r
        omega = (v_l - v_r) / (2 * R)
        old = pos[i].copy()
        new = old + v * np.array([math.cos(theta[i]), math.sin(theta[i])])
        theta[i] = theta[i] + omega
        new = np.clip(new, 20.0, 480.0)
        box[i] = new
        my_box = new.copy()
        others = np.array([j for j in range(n) if j != i])
        for _ in range(10):
            # broad phase: boxes are squares of side 2R around the cached centres
            lo_me, hi_me = my_box - R, my_box + R
            lo, hi = box[others] - R, box[others] + R
            overlap = (np.minimum(hi[:, 1], hi_me[1]) - np.maximum(lo[:, 1], lo_me[1]) > 0) & (
                np.minimum(hi[:, 0], hi_me[0]) - np.maximum(lo[:, 0], lo_me[0]) > 0
            )
            pushed = False
            for j in others[overlap]:
                delta = new - pos[j]
                d = math.sqrt(delta[0] ** 2 + delta[1] ** 2)
                if d <= 2 * R:
                    new = new + delta / (d + 0.001) * (2 * R - d + 0.01)
                    pushed = True
                    break
            if not pushed:
                break
        pos[i] = new
        vel[i] = new - old
        ray = np.array([math.cos(theta[i]), math.sin(theta[i])])
        rel = pos[others] - new
        along = rel @ ray
        perp2 = np.sum(rel * rel, axis=1) - along**2
        sensor[i] = int(np.any((along >= 0) & (perp2 <= R * R)))


def naive_features(pos: np.ndarray, vel: np.ndarray) -> np.ndarray:
    """The five features of one group at one tick: ``(5,)``."""
    n = pos.shape[0]
    mu = pos.mean(axis=0)
    rel = pos - mu
    dist = np.linalg.norm(rel, axis=1)
    cross = vel[:, 0] * rel[:, 1] - vel[:, 1] * rel[:, 0]
    speed = np.linalg.norm(vel, axis=1).mean()
    ang = cross.sum() / (n * RW)
    radvar = 20.0 * np.sum((dist - dist.mean()) ** 2) / (n * RW**2)
    scatter = np.sum(dist**2) / (n * RW**2)
    keep = dist > 0
    rot = np.sum(cross[keep] / dist[keep]) / n
    return np.array([speed, ang, radvar, scatter, rot])


def naive_simulate(genome, x, y, theta, n_a: int, steps: int, window: int = 100):
    """Run ``steps`` naive ticks; returns (aware (15,), positions (steps+1, N, 2), thetas)."""
    g = np.asarray(genome, dtype=float)
    controllers = g[:8].reshape(2, 4)
    n = len(x)
    types = np.array([0] * n_a + [1] * (n - n_a))
    state = {
        "pos": np.stack([x, y], axis=1).astype(float),
        "theta": np.array(theta, dtype=float),
        "sensor": np.zeros(n, dtype=int),
        "vel": np.zeros((n, 2)),
    }
    state["box"] = state["pos"].copy()
    history = [state["pos"].copy()]
    thetas = [state["theta"].copy()]
    feats = []
    for t in range(steps):
        naive_tick(state, controllers, types)
        history.append(state["pos"].copy())
        thetas.append(state["theta"].copy())
        if t >= steps - window:
            p, v = state["pos"], state["vel"]
            feats.append(
                np.concatenate(
                    [
                        naive_features(p[:n_a], v[:n_a]),
                        naive_features(p[n_a:], v[n_a:]),
                        naive_features(p, v),
                    ]
                )
            )
    return np.mean(feats, axis=0), np.array(history), np.array(thetas)
