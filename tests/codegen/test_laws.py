"""Laws: generated arithmetic equals Python/numpy arithmetic reduced to the IEC type.

One program per type is compiled once; hypothesis then drives its inputs through the Python
API and checks one scan's outputs.
"""

from __future__ import annotations

import functools

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import stvm
from stvm.stdlib.values import wrap

_INT_TYPES = {"SINT": 8, "INT": 16, "DINT": 32, "LINT": 64, "USINT": 8, "UINT": 16,
              "UDINT": 32, "ULINT": 64}


@functools.cache
def _int_plc(ty: str):
    src = (f"PROGRAM Main\nVAR a : {ty}; b : {ty}; s : {ty}; d : {ty}; p : {ty}; q : {ty};"
           f" r : {ty}; END_VAR\n"
           "s := a + b; d := a - b; p := a * b + a;\n"
           "IF b <> 0 THEN q := a / b; r := a MOD b; END_IF;\nEND_PROGRAM\n")
    return stvm.load_source(src).start()


def _range(ty: str) -> tuple[int, int]:
    bits = _INT_TYPES[ty]
    if ty.startswith("U"):
        return 0, (1 << bits) - 1
    return -(1 << (bits - 1)), (1 << (bits - 1)) - 1


@st.composite
def _int_case(draw):
    ty = draw(st.sampled_from(sorted(_INT_TYPES)))
    lo, hi = _range(ty)
    return ty, draw(st.integers(lo, hi)), draw(st.integers(lo, hi))


@settings(max_examples=300, deadline=None)
@given(_int_case())
def test_integer_arithmetic_when_any_operands_then_equals_python_reduced_to_width(case):
    ty, a, b = case
    plc = _int_plc(ty)
    plc["Main.a"], plc["Main.b"] = a, b
    plc.scan()
    assert plc["Main.s"] == wrap(a + b, ty)
    assert plc["Main.d"] == wrap(a - b, ty)
    assert plc["Main.p"] == wrap(a * b + a, ty)
    if b:
        q = abs(a) // abs(b) * (1 if (a < 0) == (b < 0) else -1)
        assert plc["Main.q"] == wrap(q, ty)
        assert plc["Main.r"] == wrap(a - b * q, ty)


@functools.cache
def _real_plc():
    src = ("PROGRAM Main\nVAR a : REAL; b : REAL; c : REAL; s : REAL; p : REAL; m : REAL;"
           " q : REAL; END_VAR\n"
           "s := a + b - c; p := a * b; m := a * b + c;\n"
           "IF b <> 0.0 THEN q := a / b; END_IF;\nEND_PROGRAM\n")
    return stvm.load_source(src).start()


_f32 = st.floats(width=32, allow_nan=False, allow_infinity=False)


@settings(max_examples=300, deadline=None)
@given(_f32, _f32, _f32)
def test_real_arithmetic_when_any_operands_then_equals_numpy_float32(a, b, c):
    plc = _real_plc()
    plc["Main.a"], plc["Main.b"], plc["Main.c"] = a, b, c
    plc.scan()
    f = np.float32
    with np.errstate(all="ignore"):
        expect = {"s": f(a) + f(b) - f(c), "p": f(a) * f(b), "m": f(a) * f(b) + f(c)}
        if b != 0.0:
            expect["q"] = f(a) / f(b)
    for k, v in expect.items():
        got = plc[f"Main.{k}"]
        assert got == float(v) or (np.isnan(v) and got != got), k


@functools.cache
def _conv_plc():
    src = ("PROGRAM Main\nVAR i : INT; d : DINT; r : REAL; back : INT; dback : DINT;"
           " lr : LREAL; END_VAR\n"
           "r := INT_TO_REAL(i); back := REAL_TO_INT(r);\n"
           "lr := DINT_TO_LREAL(d); dback := LREAL_TO_DINT(lr);\nEND_PROGRAM\n")
    return stvm.load_source(src).start()


@settings(max_examples=200, deadline=None)
@given(st.integers(-32768, 32767), st.integers(-(1 << 31), (1 << 31) - 1))
def test_conversions_when_widening_to_real_then_round_trip(i, d):
    plc = _conv_plc()
    plc["Main.i"], plc["Main.d"] = i, d
    plc.scan()
    assert plc["Main.back"] == i
    assert plc["Main.dback"] == d


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 40), st.integers(0, 60))
def test_ton_when_clock_advances_then_q_rises_exactly_when_elapsed_reaches_pt(pt_ticks, extra):
    src = ("PROGRAM Main\nVAR t : TON; pt : TIME; q : BOOL; END_VAR\n"
           "t(IN := TRUE, PT := pt); q := t.Q;\nEND_PROGRAM\n")
    plc = stvm.load_source(src).start(cycle="T#10ms")
    plc["Main.pt"] = pt_ticks * 10_000_000
    for k in range(pt_ticks + extra + 1):
        plc.scan()
        # the first scan starts the timer at t=0; scan k runs at t = k * 10 ms
        assert plc["Main.q"] == (k >= pt_ticks), k
