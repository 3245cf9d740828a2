"""A float32 prefilter with proven error bounds for the two all-pairs tests of an agent step.

Each agent step asks, over all other agents j, (a) whose cached collision box overlaps the moving
agent's box, |box_j - q| < 2r on both axes (spec §2.3), and (b) whether its ray hits j, a >= 0 and
|r_j|^2 - a^2 <= r^2 with r_j = p_j - q and a = r_j . (cos, sin) (spec §3). The exact float64
answers decide the dynamics. One call of :func:`block_masks` tests 8 agents at once in float32 (8
lanes of one 256-bit vector, straight-line vector code) against thresholds moved by a proven
error bound, and returns three bit sets: box candidates and possible ray hits (supersets of the
exact answers) and sure ray hits (a subset). The kernels run the exact float64 tests, in list
order, only on box candidates and on possible-but-not-sure ray hits, which are rare, so every
result is the one of the exact tests on all pairs, bit for bit.

Error bound. Let B bound |coordinate| of every position, box and q during the run (see
:func:`thresholds`), u = 2^-24 (float32) and v = 2^-53 (float64). Rounding coordinates to float32
and subtracting there moves a difference by at most 4.02 uB. The float32 projection
a' = rx' C_x + ry' C_y and cross product k' = rx' C_y - ry' C_x (C = float32 of the float64 ray
direction) are within 21 uB of the real values a and k on the float64 differences; the float64
projection is within 6 vB of a. By Lagrange's identity |r|^2 - a^2 = k^2 - eta |r|^2 with
|eta| = |cos^2 + sin^2 - 1| <= 8v, and the float64 value of |r|^2 - a^2 is within 200 vB^2 of
k^2. Hence, with m = 32 uB + 32 vB^2 (slack included, also for rounding the thresholds to
float32): an exact box overlap implies |d'| < 2r + 8 uB on both axes; an exact ray hit implies
a' >= -m and |k'| <= r + m; and a' > m with |k'| <= r - m implies an exact ray hit. NaN padding
lanes fail every comparison. Beyond ``MAX_PREFILTER_COORD`` (or for non-finite coordinates) the
bound is not used: every agent is a candidate and none is sure.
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
#: Bit offsets of the three 8-bit sets returned by :func:`block_masks`.
BOX_BITS, RAY_BITS, SURE_BITS = 0, 8, 16
_U32 = 2.0**-24
_U64 = 2.0**-53
MAX_PREFILTER_COORD = 1.0e6


@njit(cache=True)
def thresholds(x, y, clamp_hi, reach, box_half, radius, out):
    """Fill ``out``, ``(4,) float32``, with the thresholds of :func:`block_masks` for one run.

    Args:
        x, y: ``(N,) float64`` initial positions, world units.
        clamp_hi: the wall clamp's upper bound; reach: how far collision pushes can carry an
            agent beyond the clamp box in one step; box_half: half the box side (2r); radius:
            how close to the ray's line a centre must be (r).
        out: receives ``[box, ahead, near, far]``: a box candidate has |d'| < box on both axes,
            a possible ray hit a' >= -ahead and |k'| <= far, a sure one a' > ahead and
            |k'| <= near.

    Returns:
        True when the prefilter may be used, False when the coordinates are too large (or not
        finite) for the float32 bound, and every agent must be tested exactly.
    """
    b = clamp_hi + reach
    for i in range(x.shape[0]):
        ax = abs(x[i])
        ay = abs(y[i])
        if not (ax <= MAX_PREFILTER_COORD and ay <= MAX_PREFILTER_COORD):
            return False
        b = max(b, ax, ay)
    m = 32.0 * _U32 * b + 32.0 * _U64 * b * b
    out[0] = np.float32(box_half + 8.0 * _U32 * b)
    out[1] = np.float32(m)
    out[2] = np.float32(radius - m)
    out[3] = np.float32(radius + m)
    return True


@njit(cache=True)
def float32_padded(values):
    """``(M,) float32`` copy of ``(N,) float64`` values, NaN padded to a multiple of LANES."""
    m = -(-values.shape[0] // LANES) * LANES
    out = np.full(m, np.nan, dtype=np.float32)
    out[: values.shape[0]] = values
    return out


if numba.config.DISABLE_JIT:  # type: ignore[attr-defined]

    def block_masks(mirror, base, qx, qy, cx, cy, box, ahead, near, far):
        """Pure-Python twin of the vector version below (the same float32 arithmetic)."""
        bits = 0
        for k in range(LANES):
            j = base + k
            if abs(mirror[2, j] - qx) < box and abs(mirror[3, j] - qy) < box:
                bits |= 1 << (BOX_BITS + k)
            rx = mirror[0, j] - qx
            ry = mirror[1, j] - qy
            a = rx * cx + ry * cy
            kk = abs(rx * cy - ry * cx)
            if a >= -ahead and kk <= far:
                bits |= 1 << (RAY_BITS + k)
            if a > ahead and kk <= near:
                bits |= 1 << (SURE_BITS + k)
        return bits

    def lowest_bit(m):
        """Index of the lowest set bit of ``m`` > 0."""
        return (int(m) & -int(m)).bit_length() - 1

else:

    @intrinsic
    def block_masks(typingctx, mirror, base, qx, qy, cx, cy, box, ahead, near, far):
        """The prefilter's bit sets for agents ``base .. base + 7`` (bit k: agent base + k).

        Bits 0-7: box candidates; bits 8-15: possible ray hits; bits 16-23: sure ray hits.
        ``mirror``: ``(4, M) float32`` C-contiguous rows x, y, box x, box y, M a multiple of 8,
        NaN padded; ``q``, ``c``: float32 position and unit ray direction of the moving agent;
        thresholds as filled by :func:`thresholds`.
        """
        scalars = (qx, qy, cx, cy, box, ahead, near, far)
        if not (
            isinstance(mirror, types.Array)
            and mirror.ndim == 2
            and mirror.layout == "C"
            and mirror.dtype == types.float32
            and all(t == types.float32 for t in scalars)
        ):
            return None
        return types.int64(mirror, base, *scalars), _block_masks_codegen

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
        ptr = cgutils.get_item_pointer2(context, builder, ary.data, shape, strides, "C", index)
        return builder.load(builder.bitcast(ptr, vec.as_pointer()), align=4)

    def splat(value):
        first = builder.insert_element(undef, value, ir.Constant(ir.IntType(32), 0))
        return builder.shuffle_vector(first, undef, zeros)

    def bits(mask, shift):
        as_int = builder.zext(builder.bitcast(mask, ir.IntType(LANES)), ir.IntType(64))
        return builder.shl(as_int, ir.Constant(ir.IntType(64), shift))

    px, py, bx, by = (load(row) for row in range(4))
    qx, qy, cx, cy, box, ahead, near, far = (splat(a) for a in args[2:10])
    dbx = builder.call(fabs, [builder.fsub(bx, qx)])
    dby = builder.call(fabs, [builder.fsub(by, qy)])
    box_hit = builder.and_(builder.fcmp_ordered("<", dbx, box), builder.fcmp_ordered("<", dby, box))
    rx = builder.fsub(px, qx)
    ry = builder.fsub(py, qy)
    a = builder.fadd(builder.fmul(rx, cx), builder.fmul(ry, cy))
    k = builder.call(fabs, [builder.fsub(builder.fmul(rx, cy), builder.fmul(ry, cx))])
    possible = builder.and_(
        builder.fcmp_ordered(">=", a, builder.fneg(ahead)), builder.fcmp_ordered("<=", k, far)
    )
    sure = builder.and_(builder.fcmp_ordered(">", a, ahead), builder.fcmp_ordered("<=", k, near))
    out = builder.or_(bits(box_hit, BOX_BITS), bits(possible, RAY_BITS))
    return builder.or_(out, bits(sure, SURE_BITS))
