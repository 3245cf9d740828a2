"""The float32 prefilter never misses an exact candidate, its sure hits are exact hits, and the
helpers the kernels rely on are exact: sincos is cos and sin, the squared contact distance is the
square root's comparison. Configurations sit on the decision boundaries on purpose."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit

from swarmatlas.sim import kernels, prefilter
from swarmatlas.sim.prefilter import BOX_BITS, LANES, RAY_BITS, SURE_BITS
from swarmatlas.sim.trig import cos_sin
from tests.sim.naive import naive_simulate

R = kernels.AGENT_RADIUS


@njit(cache=True)
def _masks(mirror, qx, qy, cx, cy, limits):
    out = np.empty(mirror.shape[1] // LANES, dtype=np.int64)
    for b in range(out.shape[0]):
        out[b] = prefilter.block_masks(
            mirror,
            b * LANES,
            np.float32(qx),
            np.float32(qy),
            np.float32(cx),
            np.float32(cy),
            limits[0],
            limits[1],
            limits[2],
            limits[3],
        )
    return out


def _boundary_case(rng, n=64):
    """A moving agent at q with heading theta, and n others placed on or near the edges of the
    box test (|d| = 2r) and of the ray test (perpendicular distance r, projection 0)."""
    qx, qy = rng.uniform(-80, 580, 2)
    theta = rng.uniform(-300, 300)
    cx, cy = cos_sin(theta)
    eps = rng.choice([0.0, 1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 3e-3]) * rng.choice([-1, 1], n)
    along = rng.choice([rng.uniform(-400, 400), 0.0, 1e-7, -1e-7], n)
    across = np.where(rng.random(n) < 0.3, rng.uniform(-R, R, n), rng.choice([R, -R], n) + eps)
    px = qx + along * cx - across * cy
    py = qy + along * cy + across * cx
    off = rng.choice([-2 * R, 2 * R], (2, n)) + rng.choice([0.0, 1e-9, 1e-5, 1e-3], (2, n))
    bx = np.where(rng.random(n) < 0.5, qx + off[0], rng.uniform(-80, 580, n))
    by = np.where(rng.random(n) < 0.5, qy + off[1], rng.uniform(-80, 580, n))
    return qx, qy, cx, cy, px, py, bx, by


def test_the_prefilter_is_a_superset_of_box_and_ray_hits_and_its_sure_hits_are_exact():
    rng = np.random.default_rng(2025)
    checked = {"box": 0, "ray": 0, "sure": 0, "ray on the edge": 0}
    for _ in range(400):
        qx, qy, cx, cy, px, py, bx, by = _boundary_case(rng)
        n = px.shape[0]
        limits = np.zeros(4, dtype=np.float32)
        assert prefilter.thresholds(
            px, py, kernels.CLAMP_HI, kernels.COLLISION_REACH, 2 * R, R, limits
        )
        mirror = np.full((4, n), np.nan, dtype=np.float32)
        mirror[0], mirror[1], mirror[2], mirror[3] = px, py, bx, by
        masks = _masks(mirror, qx, qy, cx, cy, limits)
        for j in range(n):
            m = int(masks[j // LANES]) >> (j % LANES)
            box_exact = abs(by[j] - qy) < 2 * R and abs(bx[j] - qx) < 2 * R
            rx, ry = px[j] - qx, py[j] - qy
            a = rx * cx + ry * cy
            ray_exact = a >= 0.0 and rx * rx + ry * ry - a * a <= R * R
            if box_exact:
                assert m >> BOX_BITS & 1, (j, bx[j] - qx, by[j] - qy)
                checked["box"] += 1
            if ray_exact:
                assert m >> RAY_BITS & 1, (j, a, rx * rx + ry * ry - a * a)
                checked["ray"] += 1
                checked["ray on the edge"] += abs(rx * rx + ry * ry - a * a - R * R) < 1e-2
            if m >> SURE_BITS & 1:
                assert ray_exact, (j, a, rx * rx + ry * ry - a * a)
                checked["sure"] += 1
    assert min(checked.values()) > 500  # the cases really reach every branch


def test_nan_padding_is_never_a_candidate():
    mirror = np.full((4, 8), np.nan, dtype=np.float32)
    limits = np.array([10.1, 0.1, 4.9, 5.1], dtype=np.float32)
    assert _masks(mirror, 100.0, 100.0, 1.0, 0.0, limits)[0] == 0


@pytest.mark.parametrize("bad", [2e6, -3e6, np.inf, np.nan])
def test_coordinates_beyond_the_float32_bound_turn_the_prefilter_off(bad):
    x = np.array([100.0, 200.0, bad])
    limits = np.zeros(4, dtype=np.float32)
    assert not prefilter.thresholds(x, x, 480.0, 100.1, 10.0, 5.0, limits)


def test_a_run_with_the_prefilter_off_matches_the_naive_numpy_simulator():
    # one agent far outside the world: every pair is tested exactly
    genome = [0.3, 0.9, -0.4, 1.0, 0.8, 0.6, -1.0, 0.2, 0.5]
    rng = np.random.default_rng(5)
    x, y = rng.uniform(200, 260, 10), rng.uniform(200, 260, 10)
    x[7] = 2.5e6
    theta = rng.uniform(0, 2 * np.pi, 10)
    n = 10
    types = np.array([0] * 5 + [1] * 5, dtype=np.int8)
    xs, ys, ts = x.copy(), y.copy(), theta.copy()
    aware = np.zeros(15)
    empty = (np.zeros((0, n, 2), np.float32), np.zeros((0, n), np.float32))
    kernels.run(
        np.asarray(genome[:8]).reshape(2, 4), types, 5, xs, ys, ts, 60, 30, aware,
        *empty, np.zeros((0, n), np.uint8),
    )  # fmt: skip
    ref_aware, ref_hist, ref_thetas = naive_simulate(genome, x, y, theta, 5, 60, window=30)
    np.testing.assert_allclose(np.stack([xs, ys], axis=1), ref_hist[-1], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(ts, ref_thetas[-1], rtol=0, atol=1e-12)


def test_sincos_is_cos_and_sin_bit_for_bit():
    rng = np.random.default_rng(0)
    values = np.concatenate(
        [
            rng.uniform(-7, 7, 20000),
            rng.uniform(-400, 400, 20000),
            rng.uniform(-1e9, 1e9, 2000),
            [0.0, -0.0, 1e-300, -1e-20, 0.855469, 2.426265, 105414350.0, 1e300, math.pi / 4],
        ]
    )
    for v in values:
        c, s = cos_sin(v)
        assert (c, s) == (math.cos(v), math.sin(v)), v
        assert math.copysign(1, s) == math.copysign(1, math.sin(v))
    c, s = cos_sin(np.nan)
    assert math.isnan(c) and math.isnan(s)


def test_the_squared_contact_distance_is_the_square_roots_comparison():
    d2 = 100.0 + np.arange(-20000, 20000) * 2.0**-46
    exact = np.sqrt(d2) <= kernels.COLLISION_DIST
    assert np.array_equal(d2 <= kernels.CONTACT_D2, exact)
    assert exact.any() and not exact.all()
