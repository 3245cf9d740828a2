"""Python's ``repr`` of float64 values, and the CLI's JSON lines, written by numba.

``swarmatlas simulate --json`` prints 125 floats a run; through ``json.dumps`` that is about 60 µs
a run (Python's shortest round-trip ``repr``, about 0.4 µs a float), 5 % of the simulation itself,
on the cores the simulation uses. Here the same characters are written in compiled code:

- :func:`shortest` finds the shortest decimal that reads back as the double (the closest one when
  several have that length, the even one on a tie), the digits Python's ``repr`` prints. It is
  the Schubfach method (R. Giulietti, "The Schubfach way to render doubles", 2020): the double
  ``c 2^q`` and the two halfway points to its neighbours are scaled by ``10^-k`` with one
  126-bit multiplication each, rounded to odd, so that the at most two candidates of the right
  length can be decided exactly. The 617 126-bit powers of ten are computed here, exactly, with
  Python integers.
- :func:`write_float` lays the digits out as ``repr`` does: positional notation for decimal
  exponents from -4 to 16, else ``d.ddde+XX``; ``.0`` after integers.
- Zero is written here too. NaN, infinities and subnormal numbers are not: :func:`json_lines`
  then returns None and the caller takes ``json.dumps``.

``tests/cli/test_floatrepr.py`` compares it with ``repr`` on millions of doubles of every
exponent and with ``json.dumps`` on real runs, byte for byte.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from swarmatlas.sim.placement import mul_hi64

K_MIN, K_MAX = -324, 292
_M63 = (1 << 63) - 1


def _flog2pow10(e: int) -> int:
    return (e * 913_124_641_741) >> 38


def _table() -> np.ndarray:
    """``(K_MAX - K_MIN + 1, 2) uint64``: g = floor(10^-k 2^(125 - floor(log2 10^-k))) + 1 as
    63-bit halves (g1, g0), for k = K_MIN .. K_MAX."""
    rows = []
    for k in range(K_MIN, K_MAX + 1):
        e = -k
        f = _flog2pow10(e)
        if e >= 0:
            p = 10**e
            assert 1 << f <= p < 1 << (f + 1)
            g = (p << (125 - f)) if f <= 125 else (p >> (f - 125))
        else:
            p = 10 ** (-e)  # 10^-k = 1 / p, 2^f <= 1 / p < 2^(f + 1)
            assert p <= 1 << -f < 2 * p
            g = (1 << (125 - f)) // p
        g += 1
        assert 1 << 125 < g <= 1 << 126
        rows.append((g >> 63, g & _M63))
    return np.array(rows, dtype=np.uint64)


G = _table()
_U63 = np.uint64(_M63)
_C_MIN = np.int64(1 << 52)
_POW10 = np.array([10**i for i in range(19)], dtype=np.int64)
_DIGITS_MAX = 25  # bytes a repr may take: the longest, "-d.dddddddddddddddde-XXX", has 24


@njit(cache=True, inline="always")
def _rop(g1, g0, cp):
    """g cp / 2^127 rounded to odd, g = g1 2^63 + g0 (all uint64)."""
    x1 = mul_hi64(g0, cp)
    y0 = g1 * cp  # the low 64 bits
    y1 = mul_hi64(g1, cp)
    z = (y0 >> np.uint64(1)) + x1
    vbp = y1 + (z >> np.uint64(63))
    return np.int64(vbp | (((z & _U63) + _U63) >> np.uint64(63)))


@njit(cache=True)
def shortest(c, q):
    """``(s, k)``: the shortest decimal s 10^k that reads back as the double c 2^q (c a normal
    significand, 2^52 <= c < 2^53), the closest such, the even one on a tie; s has no trailing
    zeros."""
    if 0 < -q < 53 and (c >> -q) << -q == c:  # an integer: exactly its digits
        s = c >> -q
        k = 0
    else:
        out = c & 1
        cb = c << 2
        cbr = cb + 2
        if c != _C_MIN or q == -1074:
            cbl = cb - 2
            k = (q * 661_971_961_083) >> 41
        else:  # the next double down is closer: a power of two
            cbl = cb - 1
            k = (q * 661_971_961_083 - 274_743_187_321) >> 41
        h = q + ((-k * 913_124_641_741) >> 38) + 2
        g1 = G[k - K_MIN, 0]
        g0 = G[k - K_MIN, 1]
        vb = _rop(g1, g0, np.uint64(cb << h))
        vbl = _rop(g1, g0, np.uint64(cbl << h))
        vbr = _rop(g1, g0, np.uint64(cbr << h))
        s = vb >> 2
        done = False
        if s >= 100:
            sp10 = (s // 10) * 10
            tp10 = sp10 + 10
            upin = vbl + out <= sp10 << 2
            wpin = (tp10 << 2) + out <= vbr
            if upin != wpin:
                s = sp10 if upin else tp10
                done = True
        if not done:
            t = s + 1
            uin = vbl + out <= s << 2
            win = (t << 2) + out <= vbr
            if uin != win:
                s = s if uin else t
            else:
                cmp = vb - ((s + t) << 1)
                s = s if (cmp < 0 or (cmp == 0 and (s & 1) == 0)) else t
    while s % 10 == 0:
        s //= 10
        k += 1
    return s, k


@njit(cache=True, inline="always")
def _put_digits(s, n, buf, pos):
    """The last ``n`` decimal digits of ``s`` (leading zeros included) at ``buf[pos:pos + n]``."""
    for i in range(n - 1, -1, -1):
        buf[pos + i] = 48 + s % 10
        s //= 10


@njit(cache=True)
def write_float(bits, buf, pos):
    """Write ``repr(x)`` of the double whose bits are the int64 ``bits`` into ``buf`` (uint8)
    at ``pos``; returns the new position, or -1 for what is not written here (NaN, infinities,
    subnormal numbers)."""
    be = (bits >> 52) & 0x7FF
    t = bits & ((1 << 52) - 1)
    if be == 0x7FF or (be == 0 and t != 0):
        return -1
    if bits < 0:
        buf[pos] = 45  # '-'
        pos += 1
    if be == 0:
        buf[pos] = 48
        buf[pos + 1] = 46
        buf[pos + 2] = 48
        return pos + 3  # "0.0"
    s, k = shortest(t | (1 << 52), be - 1075)
    n = 1
    while n < 19 and s >= _POW10[n]:
        n += 1
    decpt = n + k  # the value is 0.DIGITS x 10^decpt
    if -4 < decpt <= 0:  # 0.000ddd
        buf[pos] = 48
        buf[pos + 1] = 46
        for i in range(-decpt):
            buf[pos + 2 + i] = 48
        _put_digits(s, n, buf, pos + 2 - decpt)
        return pos + 2 - decpt + n
    if 0 < decpt <= 16:
        if decpt >= n:  # ddd000.0
            _put_digits(s, n, buf, pos)
            for i in range(n, decpt):
                buf[pos + i] = 48
            buf[pos + decpt] = 46
            buf[pos + decpt + 1] = 48
            return pos + decpt + 2
        frac = n - decpt  # ddd.ddd
        _put_digits(s // _POW10[frac], decpt, buf, pos)
        buf[pos + decpt] = 46
        _put_digits(s % _POW10[frac], frac, buf, pos + decpt + 1)
        return pos + n + 1
    buf[pos] = 48 + s // _POW10[n - 1]  # d.ddde+XX
    pos += 1
    if n > 1:
        buf[pos] = 46
        _put_digits(s % _POW10[n - 1], n - 1, buf, pos + 1)
        pos += n
    e = decpt - 1
    buf[pos] = 101  # 'e'
    buf[pos + 1] = 45 if e < 0 else 43
    pos += 2
    e = abs(e)
    if e >= 100:
        buf[pos] = 48 + e // 100
        pos += 1
    buf[pos] = 48 + (e // 10) % 10
    buf[pos + 1] = 48 + e % 10
    return pos + 2


@njit(cache=True)
def write_int(v, buf, pos):
    """Write the decimal digits of int64 ``v`` (``str(v)``); returns the new position."""
    if v < 0:
        buf[pos] = 45
        pos += 1
        v = -v
    n = 1
    while n < 19 and v >= _POW10[n]:
        n += 1
    for i in range(n - 1, -1, -1):
        buf[pos + i] = 48 + v % 10
        v //= 10
    return pos + n


@njit(cache=True)
def reprs(values):
    """``(bytes uint8, ends int64)``: ``repr`` of each of ``values`` (float64), the k-th being
    ``bytes[ends[k - 1]:ends[k]]``; ``ends[k] = -1`` where it is not written here."""
    buf = np.empty(values.shape[0] * _DIGITS_MAX, dtype=np.uint8)
    ends = np.empty(values.shape[0], dtype=np.int64)
    bits = values.view(np.int64)
    pos = 0
    for i in range(values.shape[0]):
        end = write_float(bits[i], buf, pos)
        ends[i] = end
        if end >= 0:
            pos = end
    return buf[:pos], ends


@njit(cache=True)
def _text(buf, pos, s):
    for i in range(s.shape[0]):
        buf[pos + i] = s[i]
    return pos + s.shape[0]


@njit(cache=True)
def _floats(buf, pos, values, sep):
    buf[pos] = 91  # '['
    pos += 1
    bits = values.view(np.int64)
    for i in range(values.shape[0]):
        if i:
            pos = _text(buf, pos, sep)
        pos = write_float(bits[i], buf, pos)  # every value writable: see json_lines
    buf[pos] = 93
    return pos + 1


@njit(cache=True)
def _ints(buf, pos, values, sep):
    buf[pos] = 91
    pos += 1
    for i in range(values.shape[0]):
        if i:
            pos = _text(buf, pos, sep)
        pos = write_int(np.int64(values[i]), buf, pos)
    buf[pos] = 93
    return pos + 1


def _b(text: str) -> np.ndarray:
    return np.frombuffer(text.encode(), dtype=np.uint8).copy()


_PIECES = (
    _b('{"genome": '),
    _b(', "seed": '),
    _b(', "steps": '),
    _b(', "n_agents": '),
    _b(', "counts": '),
    _b(', "features": {"agnostic": '),
    _b(', "aware": '),
    _b('}, "final": {"positions": ['),
    _b('], "headings": '),
    _b(', "types": '),
    _b("}}\n"),
    _b(", "),
)


@njit(cache=True)
def _lines(genomes, seeds, steps, n_agents, counts, aware, positions, headings, types, pieces):
    b, n = positions.shape[0], positions.shape[1]
    buf = np.empty(b * (1000 + 90 * n), dtype=np.uint8)  # at most 26 bytes a number
    (p_gen, p_seed, p_steps, p_agents, p_counts, p_agn, p_aware, p_pos, p_head, p_types, p_end,
     sep) = pieces  # fmt: skip
    pos = 0
    for r in range(b):
        pos = _text(buf, pos, p_gen)
        pos = _floats(buf, pos, genomes[r], sep)
        pos = _text(buf, pos, p_seed)
        pos = write_int(seeds[r], buf, pos)
        pos = _text(buf, pos, p_steps)
        pos = write_int(steps, buf, pos)
        pos = _text(buf, pos, p_agents)
        pos = write_int(n_agents, buf, pos)
        pos = _text(buf, pos, p_counts)
        pos = _ints(buf, pos, counts[r], sep)
        pos = _text(buf, pos, p_agn)
        pos = _floats(buf, pos, aware[r, 10:15], sep)
        pos = _text(buf, pos, p_aware)
        pos = _floats(buf, pos, aware[r], sep)
        pos = _text(buf, pos, p_pos)
        for i in range(n):
            if i:
                pos = _text(buf, pos, sep)
            pos = _floats(buf, pos, positions[r, i], sep)
        pos = _text(buf, pos, p_head)
        pos = _floats(buf, pos, headings[r], sep)
        pos = _text(buf, pos, p_types)
        pos = _ints(buf, pos, types[r], sep)
        pos = _text(buf, pos, p_end)
    return buf[:pos]


def _writable(values: np.ndarray) -> bool:
    """Whether :func:`write_float` writes every one of ``values``: finite, and zero or normal."""
    magnitude = np.abs(values)
    return bool(
        np.all(np.isfinite(values) & ((magnitude >= np.finfo(np.float64).tiny) | (values == 0)))
    )


def json_lines(batch) -> bytes | None:
    """The JSON lines of ``swarmatlas simulate --json`` for a ``SimulationBatch``, the bytes of
    ``json.dumps`` of each run's object (``cli.simulate.result_json``) plus a newline; None when
    a number is not written here (NaN, an infinity, a subnormal number)."""
    floats = (batch.genomes, batch.aware, batch.final_positions, batch.final_headings)
    if not all(_writable(np.asarray(a, dtype=np.float64)) for a in floats):
        return None
    out = _lines(
        np.ascontiguousarray(batch.genomes, dtype=np.float64),
        np.ascontiguousarray(batch.seeds, dtype=np.int64),
        int(batch.steps),
        int(batch.n_agents),
        np.ascontiguousarray(batch.counts, dtype=np.int64),
        np.ascontiguousarray(batch.aware, dtype=np.float64),
        np.ascontiguousarray(batch.final_positions, dtype=np.float64),
        np.ascontiguousarray(batch.final_headings, dtype=np.float64),
        np.ascontiguousarray(batch.types, dtype=np.int64),
        _PIECES,
    )
    return out.tobytes()
