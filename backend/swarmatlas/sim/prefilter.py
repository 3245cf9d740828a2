"""A conservative float32 prefilter for the two all-pairs scans of an agent step (spec §2.3, §3).

Each agent step asks, over all other agents j, (a) whose cached collision box overlaps the
moving agent's box, |box_j - q| < 2r on both axes, and (b) whom its ray hits, a >= 0 and
|r_j|^2 - a^2 <= r^2 with r_j = p_j - q and a = r_j . (cos, sin). The exact float64 answers decide
the dynamics; this module only narrows down the candidates. One call of :func:`block_masks`
tests 8 agents at once in float32 (8 lanes of one 256-bit vector, straight-line vector code)
against thresholds widened by a proven error bound, so its candidates are a superset of the exact
ones; the kernels then run the exact float64 tests, in list order, on the few candidates only. The
outcome is therefore bit-identical to testing every pair in float64.

Error bound. Let B bound |coordinate| of every position, box and q during the run (see
:func:`thresholds`), u = 2^-24 (float32) and v = 2^-53 (float64). Rounding each coordinate to
float32 and subtracting there moves a difference by at most 4.02 uB; the float32 projection
a' = rx' C_x + ry' C_y and cross product k' = rx' C_y - ry' C_x (C = float32 of the float64 ray
direction) are within 21 uB of their real values a and k on the float64 differences, and the
float64 a is within 6 vB of its real value. By Lagrange's identity |r|^2 - a^2 = k^2 - eta |r|^2
with |eta| = |cos^2 + sin^2 - 1| <= 8v, and the float64 evaluation of |r|^2 - a^2 is within
200 vB^2 of k^2. Hence an exact box overlap implies |d'| < 2r + 8 uB, and an exact ray hit implies
a' >= -32 uB and |k'| <= r + 32 uB + 32 vB^2 (the factors carry slack, also for rounding the
thresholds to float32). Padding lanes hold NaN, which fails every comparison.
"""

from __future__ import annotations

import numba
import numpy as np
from llvmlite import ir
from numba import njit
from numba.core import cgutils, types
from numba.extending import intrinsic

#: Agents tested per :func:`block_masks` call; float32 arrays are padded to a multiple of it.
LANES = 8
_U32 = 2.0**-24
_U64 = 2.0**-53
#: Above this coordinate bound (or with non-finite coordinates) every agent is a candidate.
MAX_PREFILTER_COORD = 1.0e6


@njit(cache=True)
def thresholds(x, y, clamp_hi, reach, box_half, radius):
    """Float32 thresholds ``(box, ahead, perp)`` of :func:`block_masks` for one run.

    Args:
        x, y: ``(N,) float64`` initial positions, world units.
        clamp_hi: the wall clamp's upper bound; reach: the farthest collision pushes can carry an
            agent beyond the clamp box; box_half: half the box side (2r); radius: the ray's reach
            r around its line.

    Returns ``(box, ahead, perp)`` float32 scalars: a box is a candidate when |d'| < box on both
    axes, a ray hit when a' >= -ahead and |k'| <= perp. Infinite thresholds (every agent a
    candidate) when the coordinates are too large or not finite for a float32 bound.
    """
    b = clamp_hi + reach
    finite = True
    for i in range(x.shape[0]):
        ax = abs(x[i])
        ay = abs(y[i])
        if not (ax <= MAX_PREFILTER_COORD and ay <= MAX_PREFILTER_COORD):
            finite = False
        b = max(b, ax, ay)
    if not finite:
        inf = np.float32(np.inf)
        return inf, inf, inf
    box = np.float32(box_half + 8.0 * _U32 * b)
    ahead = np.float32(32.0 * _U32 * b)
    perp = np.float32(radius + 32.0 * _U32 * b + 32.0 * _U64 * b * b)
    return box, ahead, perp


if numba.config.DISABLE_JIT:  # type: ignore[attr-defined]

    def block_masks(mirror, base, qx, qy, cx, cy, box, ahead, perp):
        """Pure-Python twin of the vector version below (same float32 arithmetic)."""
        box_bits = 0
        ray_bits = 0
        for k in range(LANES):
            j = base + k
            dbx = abs(mirror[2, j] - qx)
            dby = abs(mirror[3, j] - qy)
            if dbx < box and dby < box:
                box_bits |= 1 << k
            rx = mirror[0, j] - qx
            ry = mirror[1, j] - qy
            a = rx * cx + ry * cy
            kk = abs(rx * cy - ry * cx)
            if a >= -ahead and kk <= perp:
                ray_bits |= 1 << k
        return box_bits | (ray_bits << LANES)

    def lowest_bit(m):
        """Index of the lowest set bit of ``m`` > 0."""
        return (int(m) & -int(m)).bit_length() - 1

    def bit_count(m):
        """Number of set bits of ``m`` >= 0."""
        return bin(int(m)).count("1")

    def set_lane(mirror, row, i, value):
        """``mirror[row, i] = value``."""
        mirror[row, i] = value

else:

    @intrinsic
    def block_masks(typingctx, mirror, base, qx, qy, cx, cy, box, ahead, perp):
        """Candidate bits of agents ``base .. base + 7`` as one int64: bit k = agent base + k.

        Bits 0-7: box candidates; bits 8-15: ray candidates. ``mirror``: ``(4, M) float32``
        C-contiguous rows x, y, box x, box y, M a multiple of 8, NaN padded; ``q``, ``c``:
        float32 position and unit ray direction; thresholds from :func:`thresholds`.
        """
        if not (
            isinstance(mirror, types.Array)
            and mirror.ndim == 2
            and mirror.layout == "C"
            and mirror.dtype == types.float32
            and all(t == types.float32 for t in (qx, qy, cx, cy, box, ahead, perp))
        ):
            return None
        sig = types.int64(mirror, base, qx, qy, cx, cy, box, ahead, perp)
        return sig, _block_masks_codegen

    @intrinsic
    def lowest_bit(typingctx, m):
        """Index of the lowest set bit of ``m`` > 0 (one ``tzcnt``)."""

        def codegen(context, builder, signature, args):
            i64 = ir.IntType(64)
            fn = cgutils.get_or_insert_function(
                builder.module, ir.FunctionType(i64, [i64, ir.IntType(1)]), "llvm.cttz.i64"
            )
            return builder.call(fn, [args[0], ir.Constant(ir.IntType(1), 1)])

        return types.int64(types.int64), codegen

    @intrinsic
    def bit_count(typingctx, m):
        """Number of set bits of ``m`` >= 0 (one ``popcnt``)."""

        def codegen(context, builder, signature, args):
            i64 = ir.IntType(64)
            fn = cgutils.get_or_insert_function(
                builder.module, ir.FunctionType(i64, [i64]), "llvm.ctpop.i64"
            )
            return builder.call(fn, [args[0]])

        return types.int64(types.int64), codegen


    @intrinsic
    def set_lane(typingctx, mirror, row, i, value):
        """``mirror[row, i] = value`` (float32) as a store of agent i's whole block of 8.

        The prefilter loads whole blocks right after single agents change; a block load can take
        its data from an earlier store still in flight only if that store wrote the whole block
        (store-to-load forwarding), else it waits for the store to reach the cache.
        """
        if not (isinstance(mirror, types.Array) and mirror.layout == "C"):
            return None
        sig = types.none(mirror, row, i, value)

        def codegen(context, builder, signature, args):
            mirror_type = signature.args[0]
            ary = context.make_array(mirror_type)(context, builder, value=args[0])
            shape = cgutils.unpack_tuple(builder, ary.shape)
            strides = cgutils.unpack_tuple(builder, ary.strides)
            i64 = ir.IntType(64)
            lane = builder.and_(args[2], ir.Constant(i64, LANES - 1))
            base = builder.sub(args[2], lane)
            ptr = cgutils.get_item_pointer2(
                context, builder, ary.data, shape, strides, "C", [args[1], base]
            )
            vec = ir.VectorType(ir.FloatType(), LANES)
            vptr = builder.bitcast(ptr, vec.as_pointer())
            block = builder.load(vptr, align=4)
            builder.store(builder.insert_element(block, args[3], lane), vptr, align=4)
            return context.get_dummy_value()

        return sig, codegen


def _block_masks_codegen(context, builder, signature, args):
    f32 = ir.FloatType()
    vec = ir.VectorType(f32, LANES)
    undef = ir.Constant(vec, ir.Undefined)
    zeros = ir.Constant(ir.VectorType(ir.IntType(32), LANES), [0] * LANES)
    fabs = cgutils.get_or_insert_function(
        builder.module, ir.FunctionType(vec, [vec]), f"llvm.fabs.v{LANES}f32"
    )

    mirror_type = signature.args[0]
    ary = context.make_array(mirror_type)(context, builder, value=args[0])
    shape = cgutils.unpack_tuple(builder, ary.shape)
    strides = cgutils.unpack_tuple(builder, ary.strides)
    intp = context.get_value_type(types.intp)

    def load(row):
        index = [ir.Constant(intp, row), args[1]]
        ptr = cgutils.get_item_pointer2(
            context, builder, ary.data, shape, strides, mirror_type.layout, index
        )
        return builder.load(builder.bitcast(ptr, vec.as_pointer()), align=4)

    def splat(value):
        first = builder.insert_element(undef, value, ir.Constant(ir.IntType(32), 0))
        return builder.shuffle_vector(first, undef, zeros)

    px, py, bx, by = (load(k) for k in range(4))
    qx, qy, cx, cy, box, ahead, perp = (splat(a) for a in args[2:9])
    dbx = builder.call(fabs, [builder.fsub(bx, qx)])
    dby = builder.call(fabs, [builder.fsub(by, qy)])
    box_hit = builder.and_(builder.fcmp_ordered("<", dbx, box), builder.fcmp_ordered("<", dby, box))
    rx = builder.fsub(px, qx)
    ry = builder.fsub(py, qy)
    a = builder.fadd(builder.fmul(rx, cx), builder.fmul(ry, cy))
    k = builder.call(fabs, [builder.fsub(builder.fmul(rx, cy), builder.fmul(ry, cx))])
    ray_hit = builder.and_(
        builder.fcmp_ordered(">=", a, builder.fneg(ahead)), builder.fcmp_ordered("<=", k, perp)
    )
    i64 = ir.IntType(64)
    box_bits = builder.zext(builder.bitcast(box_hit, ir.IntType(LANES)), i64)
    ray_bits = builder.zext(builder.bitcast(ray_hit, ir.IntType(LANES)), i64)
    return builder.or_(box_bits, builder.shl(ray_bits, ir.Constant(i64, LANES)))


@njit(cache=True)
def float32_padded(values):
    """``(M,) float32`` copy of ``(N,) float64`` values, NaN padded to a multiple of LANES."""
    m = -(-values.shape[0] // LANES) * LANES
    out = np.full(m, np.nan, dtype=np.float32)
    out[: values.shape[0]] = values
    return out

