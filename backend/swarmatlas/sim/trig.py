"""``cos_sin(theta)``: glibc's ``sincos`` from numba kernels, bit-identical to ``cos`` and ``sin``.

A heading changes on almost every agent step, and its cosine and sine were a quarter of the
simulator's instructions as two separate libm calls. glibc computes ``sincos`` with the very code
paths of ``sin`` and ``cos`` (``s_sincos.c`` includes ``s_sin.c``), so one call gives the same two
doubles, bit for bit, for about the price of one (checked on 45 million headings, and by
``tests/sim/test_trig.py``). Where ``sincos`` is missing (not glibc) or the JIT is off, the two
plain calls are used instead, with identical results.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import math

import numba
from llvmlite import binding, ir
from numba import njit
from numba.core import cgutils, types
from numba.extending import intrinsic


def _libm_sincos_address() -> int | None:
    """Address of glibc's ``sincos`` in this process, or None where there is no such symbol."""
    for name in (ctypes.util.find_library("m"), "libm.so.6"):
        if not name:
            continue
        try:
            fn = ctypes.CDLL(name).sincos
        except (OSError, AttributeError):
            continue
        return ctypes.cast(fn, ctypes.c_void_p).value
    return None


_ADDRESS = _libm_sincos_address()
#: Whether the kernels call ``sincos`` (else ``cos`` and ``sin`` separately).
HAVE_SINCOS = _ADDRESS is not None and not numba.config.DISABLE_JIT  # type: ignore[attr-defined]

if HAVE_SINCOS:
    # The JIT (and numba's on-disk cache, which links by symbol name) resolves it from here.
    binding.add_symbol("sincos", _ADDRESS)

    @intrinsic
    def _sincos(typingctx, theta):
        """``(cos(theta), sin(theta))`` by one call of ``void sincos(double, double*, double*)``."""
        sig = types.UniTuple(types.float64, 2)(types.float64)

        def codegen(context, builder, signature, args):
            dbl = ir.DoubleType()
            fnty = ir.FunctionType(ir.VoidType(), [dbl, dbl.as_pointer(), dbl.as_pointer()])
            fn = cgutils.get_or_insert_function(builder.module, fnty, "sincos")
            s_ptr = cgutils.alloca_once(builder, dbl)
            c_ptr = cgutils.alloca_once(builder, dbl)
            builder.call(fn, [args[0], s_ptr, c_ptr])
            cos_sin = [builder.load(c_ptr), builder.load(s_ptr)]
            return context.make_tuple(builder, signature.return_type, cos_sin)

        return sig, codegen

    @njit(cache=True)
    def cos_sin(theta):
        """``(cos(theta), sin(theta))`` as two float64, theta in radians."""
        return _sincos(theta)  # type: ignore[call-arg]  # typingctx is numba's

else:

    @njit(cache=True)
    def cos_sin(theta):
        """``(cos(theta), sin(theta))`` as two float64, theta in radians."""
        return math.cos(theta), math.sin(theta)
