"""ABS lives in arithmetic; here: SQRT, LN, LOG, EXP, the trigonometric functions, ATAN2, EXPT.

Like a PLC's FPU, these never stop the program: outside the domain they return NaN (SQRT(-1),
LN(-1), ASIN(2), SIN(inf)), at a pole the IEEE infinity (LN(0) = -inf), on overflow +-inf
(EXP(1000)). A Python ``ValueError``/``OverflowError`` never escapes. REAL results are computed in
double precision and rounded once to binary32 (correctly rounded for SQRT; within an ulp of the
float32 libm for the others).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

from stvm.stdlib import values as v
from stvm.stdlib.functions._gen import same_type

_INF = math.inf
_NAN = math.nan


def _sqrt(x: float) -> float:
    return math.sqrt(x) if x >= 0.0 else _NAN  # NaN >= 0 is False: NaN in, NaN out


def _log_with(f: Callable[[float], float]) -> Callable[[float], float]:
    def log(x: float) -> float:
        if x > 0.0:
            return f(x)
        if x == 0.0:
            return -_INF
        return _NAN

    return log


def _exp(x: float) -> float:
    try:
        return math.exp(x)
    except OverflowError:
        return _INF


def _guard(f: Callable[[float], float]) -> Callable[[float], float]:
    def guarded(x: float) -> float:
        try:
            return f(x)
        except ValueError:  # sin(inf), asin(2), acos(-3)
            return _NAN

    return guarded


def _is_odd_integer(y: float) -> bool:
    return math.isfinite(y) and y == math.floor(y) and math.fmod(y, 2.0) != 0.0


def expt(x: float, y: float) -> float:
    """IEEE pow (C99 Annex F): 0 ** -1 = inf, (-8) ** (1/3) = NaN, overflow gives +-inf."""
    try:
        return math.pow(x, y)
    except OverflowError:
        try:
            yf = float(y)
        except OverflowError:
            yf = _INF if y > 0 else -_INF
        if abs(x) < 1.0 and yf > 0:  # int exponent too large for a float: underflows to 0
            return 0.0
        negative = x < 0 and _is_odd_integer(yf)
        return -_INF if negative else _INF
    except ValueError:
        if x == 0.0:  # 0 ** negative: a pole
            return -_INF if math.copysign(1.0, x) < 0 and _is_odd_integer(float(y)) else _INF
        return _NAN  # negative ** non-integer


_UNARY: dict[str, Callable[[float], float]] = {
    "SQRT": _sqrt, "LN": _log_with(math.log), "LOG": _log_with(math.log10), "EXP": _exp,
    "SIN": _guard(math.sin), "COS": _guard(math.cos), "TAN": _guard(math.tan),
    "ASIN": _guard(math.asin), "ACOS": _guard(math.acos), "ATAN": math.atan,
}


def build(name: str, arg_types: Sequence[str]) -> Callable[..., Any]:
    """The implementation of a numeric function at REAL or LREAL (EXPT: any number as IN2)."""
    t = arg_types[0]
    if t not in ("REAL", "LREAL"):
        raise KeyError(f"{name}({t})")
    single = t == "REAL"
    to_real = v.to_real
    if name in _UNARY:
        same_type(name, arg_types)
        f = _UNARY[name]
        return (lambda x: to_real(f(x))) if single else f
    if name == "ATAN2":
        same_type(name, arg_types)
        atan2 = math.atan2
        return (lambda y, x: to_real(atan2(y, x))) if single else atan2
    if name == "EXPT":
        if len(arg_types) != 2:
            raise KeyError("EXPT takes two inputs")
        return (lambda x, y: to_real(expt(x, y))) if single else expt
    raise KeyError(name)
