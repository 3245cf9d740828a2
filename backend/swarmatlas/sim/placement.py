"""Initial placements of a batch in one kernel call, bit-identical to NumPy's ``default_rng``.

``initial_poses(seed, n)`` in ``simulate.py`` draws x, y ~ U(5, 495) and heading ~ U(0, 2 pi)
from ``np.random.default_rng(seed)`` (reference spec §1.3). Building one Generator costs about
30 us in Python, a few percent of a whole simulation, so :func:`placements` does the same for a
batch of seeds in numba: NumPy's ``SeedSequence`` (pool of 4 uint32 words), ``PCG64`` (128-bit
LCG, XSL-RR output) and ``Generator.uniform`` (``low + (high - low) * (next_uint64 >> 11) *
2^-53``), with the same integer arithmetic, so every double is the same bit for bit
(``tests/sim/test_placement.py`` compares it with NumPy).
"""

from __future__ import annotations

import numpy as np
from numba import njit

_M32 = np.uint64(0xFFFFFFFF)
_INIT_A = np.uint64(0x43B0D7E5)
_MULT_A = np.uint64(0x931E8875)
_INIT_B = np.uint64(0x8B51F9DD)
_MULT_B = np.uint64(0x58F38DED)
_MIX_L = np.uint64(0xCA01F9DD)
_MIX_R = np.uint64(0x4973F715)
_POOL = 4
_MUL_HI = np.uint64(0x2360ED051FC65DA4)  # PCG64's 128-bit multiplier
_MUL_LO = np.uint64(0x4385DF649FCCF645)


@njit(cache=True)
def _hashmix(value, hash_const):
    """SeedSequence's hashmix on uint32 values held in uint64; returns (value, hash_const)."""
    value = (value ^ hash_const) & _M32
    hash_const = (hash_const * _MULT_A) & _M32
    value = (value * hash_const) & _M32
    return value ^ (value >> np.uint64(16)), hash_const


@njit(cache=True)
def _mix(x, y):
    result = (_MIX_L * x - _MIX_R * y) & _M32
    return result ^ (result >> np.uint64(16))


@njit(cache=True)
def _pool(seed):
    """The 4-word entropy pool of ``SeedSequence(seed)`` for an integer 0 <= seed < 2^63."""
    words = np.zeros(2, dtype=np.uint64)  # little-endian 32-bit words of the seed
    n_words = 1
    words[0] = np.uint64(seed) & _M32
    if np.uint64(seed) >> np.uint64(32):
        words[1] = np.uint64(seed) >> np.uint64(32)
        n_words = 2
    pool = np.zeros(_POOL, dtype=np.uint64)
    h = _INIT_A
    for i in range(_POOL):
        pool[i], h = _hashmix(words[i] if i < n_words else np.uint64(0), h)
    for src in range(_POOL):
        for dst in range(_POOL):
            if src != dst:
                mixed, h = _hashmix(pool[src], h)
                pool[dst] = _mix(pool[dst], mixed)
    return pool


@njit(cache=True)
def mul_hi64(a, b):
    """High 64 bits of the 128-bit product of two uint64."""
    a_lo = a & _M32
    a_hi = a >> np.uint64(32)
    b_lo = b & _M32
    b_hi = b >> np.uint64(32)
    lo_lo = a_lo * b_lo
    mid1 = a_hi * b_lo + (lo_lo >> np.uint64(32))
    mid2 = a_lo * b_hi + (mid1 & _M32)
    return a_hi * b_hi + (mid1 >> np.uint64(32)) + (mid2 >> np.uint64(32))


@njit(cache=True)
def _step(s_hi, s_lo, i_hi, i_lo):
    """One PCG64 LCG step, state * multiplier + increment mod 2^128, as (hi, lo) words."""
    lo = s_lo * _MUL_LO
    hi = mul_hi64(s_lo, _MUL_LO) + s_lo * _MUL_HI + s_hi * _MUL_LO
    new_lo = lo + i_lo
    carry = np.uint64(1) if new_lo < lo else np.uint64(0)
    return hi + i_hi + carry, new_lo


@njit(cache=True)
def _pcg64(seed):
    """PCG64 state and increment ``(s_hi, s_lo, i_hi, i_lo)`` as NumPy seeds it from ``seed``."""
    pool = _pool(seed)
    state = np.zeros(8, dtype=np.uint64)  # generate_state(4, uint64) as 8 uint32 words
    h = _INIT_B
    for i in range(8):
        value = (pool[i % _POOL] ^ h) & _M32
        h = (h * _MULT_B) & _M32
        value = (value * h) & _M32
        state[i] = value ^ (value >> np.uint64(16))
    seed_hi = state[0] | (state[1] << np.uint64(32))
    seed_lo = state[2] | (state[3] << np.uint64(32))
    inc_hi = state[4] | (state[5] << np.uint64(32))
    inc_lo = state[6] | (state[7] << np.uint64(32))
    i_hi = (inc_hi << np.uint64(1)) | (inc_lo >> np.uint64(63))
    i_lo = (inc_lo << np.uint64(1)) | np.uint64(1)
    s_hi, s_lo = _step(np.uint64(0), np.uint64(0), i_hi, i_lo)
    s_lo2 = s_lo + seed_lo
    carry = np.uint64(1) if s_lo2 < s_lo else np.uint64(0)
    s_hi, s_lo = _step(s_hi + seed_hi + carry, s_lo2, i_hi, i_lo)
    return s_hi, s_lo, i_hi, i_lo


@njit(cache=True)
def placements(seeds, n_agents, lo, hi, out_x, out_y, out_theta):
    """Fill ``out_x, out_y, out_theta`` (each ``(B, n_agents) float64``) with the draws of
    ``default_rng(seeds[b])``: ``uniform(lo, hi, n)`` twice, then ``uniform(0, 2 pi, n)``.

    ``seeds``: ``(B,) int64`` in [0, 2^63). World units and radians, as ``initial_poses``.
    """
    span = hi - lo
    turn = 2.0 * np.pi
    for b in range(seeds.shape[0]):
        s_hi, s_lo, i_hi, i_lo = _pcg64(seeds[b])
        for k in range(3 * n_agents):
            s_hi, s_lo = _step(s_hi, s_lo, i_hi, i_lo)
            x = s_hi ^ s_lo
            r = s_hi >> np.uint64(58)
            word = (x >> r) | (x << ((np.uint64(64) - r) & np.uint64(63)))
            u = np.float64(word >> np.uint64(11)) * (1.0 / 9007199254740992.0)
            if k < n_agents:
                out_x[b, k] = lo + span * u
            elif k < 2 * n_agents:
                out_y[b, k - n_agents] = lo + span * u
            else:
                out_theta[b, k - 2 * n_agents] = 0.0 + turn * u
