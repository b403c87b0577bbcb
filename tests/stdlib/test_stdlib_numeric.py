"""SQRT, LN, LOG, EXP, trigonometry, ATAN2, EXPT: float32/float64 results, never an exception."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from stvm.stdlib import impl

UNARY = ("SQRT", "LN", "LOG", "EXP", "SIN", "COS", "TAN", "ASIN", "ACOS", "ATAN")
_NP = {"SQRT": np.sqrt, "LN": np.log, "LOG": np.log10, "EXP": np.exp, "SIN": np.sin,
       "COS": np.cos, "TAN": np.tan, "ASIN": np.arcsin, "ACOS": np.arccos, "ATAN": np.arctan}


@given(st.sampled_from(UNARY), st.sampled_from(["REAL", "LREAL"]), st.floats(width=32))
def test_unary_when_any_float_then_no_exception_and_numpy_agrees(
        name: str, t: str, x: float) -> None:
    r = impl(name, [t])(x)
    assert isinstance(r, float)
    with np.errstate(all="ignore"):
        expected = float(_NP[name](np.float64(x)))
    if t == "REAL":
        with np.errstate(all="ignore"):
            expected = float(np.float32(expected))
    if math.isnan(expected):
        assert math.isnan(r)
    else:
        assert r == expected or math.isclose(r, expected, rel_tol=1e-12)


@given(st.floats(width=32, min_value=0.0, allow_infinity=False))
def test_sqrt_when_real_then_equals_numpy_float32_sqrt(x: float) -> None:
    assert impl("SQRT", ["REAL"])(x) == float(np.sqrt(np.float32(x)))


def test_domain_edges_when_out_of_domain_then_nan_or_inf() -> None:
    assert math.isnan(impl("SQRT", ["REAL"])(-1.0))
    assert impl("LN", ["REAL"])(0.0) == -math.inf
    assert math.isnan(impl("LN", ["LREAL"])(-1.0))
    assert math.isnan(impl("ASIN", ["REAL"])(2.0))
    assert math.isnan(impl("SIN", ["LREAL"])(math.inf))
    assert impl("EXP", ["REAL"])(1000.0) == math.inf
    assert impl("EXP", ["REAL"])(100.0) == math.inf  # fine in LREAL, overflows REAL
    assert impl("EXP", ["LREAL"])(100.0) == math.exp(100.0)


def test_expt_when_edge_cases_then_ieee_pow() -> None:
    expt = impl("EXPT", ["LREAL", "LREAL"])
    assert expt(2.0, 10.0) == 1024.0
    assert expt(0.0, -1.0) == math.inf
    assert expt(-0.0, -1.0) == -math.inf
    assert math.isnan(expt(-8.0, 1.0 / 3.0))
    assert expt(10.0, 400.0) == math.inf
    assert expt(-10.0, 401.0) == -math.inf
    assert impl("EXPT", ["REAL", "INT"])(2.0, 200) == math.inf
    assert impl("EXPT", ["LREAL", "LINT"])(0.5, 10**400) == 0.0
    assert impl("EXPT", ["REAL", "DINT"])(3.0, 2) == 9.0


def test_atan2_when_quadrants_then_full_circle() -> None:
    atan2 = impl("ATAN2", ["LREAL", "LREAL"])
    assert atan2(1.0, -1.0) == math.atan2(1.0, -1.0)
    assert impl("ATAN2", ["REAL", "REAL"])(1.0, 1.0) == float(np.float32(math.pi / 4))
