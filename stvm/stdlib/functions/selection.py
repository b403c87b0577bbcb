"""SEL, MAX, MIN, LIMIT, MUX and the comparisons GT, GE, EQ, LE, LT, NE.

Values of one elementary type compare as their Python representation does (integers, ns counts,
floats with IEEE NaN rules, strings by character code, FALSE < TRUE), so one implementation per
arity serves every type. Comparisons chain: ``GT(a, b, c)`` is ``a > b AND b > c``.
MUX with a selector outside ``0..n-1`` faults (``range``); the standard leaves it undefined.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from stvm.stdlib.errors import RANGE, IecRuntimeError
from stvm.stdlib.functions._gen import compile_function, params

_CMP = {"GT": ">", "GE": ">=", "EQ": "==", "LE": "<=", "LT": "<", "NE": "!="}


def _sel(g: bool, in0: Any, in1: Any) -> Any:
    return in1 if g else in0


def _limit(mn: Any, x: Any, mx: Any) -> Any:
    """MIN(MAX(IN, MN), MX): with MN > MX the result is MX, as the definition gives."""
    if x < mn:
        x = mn
    return mx if x > mx else x


def _extreme(name: str, n: int) -> Callable[..., Any]:
    args = params(n)
    op = ">" if name == "MAX" else "<"
    lines = ["r = a0"] + [f"if {a} {op} r: r = {a}" for a in args[1:]] + ["return r"]
    return compile_function(f"{name}_{n}", args, "\n".join(lines), {})


def _mux(n: int) -> Callable[..., Any]:
    args = params(n)
    lines = [f"if k == {i}: return {a}" for i, a in enumerate(args)]
    lines.append(f"raise IecRuntimeError(RANGE, f'MUX selector {{k}} is outside 0..{n - 1}')")
    return compile_function(f"MUX_{n}", ["k", *args], "\n".join(lines),
                            {"IecRuntimeError": IecRuntimeError, "RANGE": RANGE})


def build(name: str, arg_types: Sequence[str]) -> Callable[..., Any]:
    """The implementation of a selection or comparison function for ``len(arg_types)`` inputs."""
    n = len(arg_types)
    if name == "SEL":
        return _sel
    if name == "LIMIT":
        return _limit
    if name in ("MAX", "MIN"):
        if n < 2:
            raise KeyError(f"{name} needs two inputs")
        return _extreme(name, n)
    if name == "MUX":
        if n < 2:
            raise KeyError("MUX needs K and one input")
        return _mux(n - 1)
    if name in _CMP:
        if n < 2 or (name == "NE" and n != 2):
            raise KeyError(f"{name} with {n} inputs")
        args = params(n)
        body = "return " + f" {_CMP[name]} ".join(args)  # Python chains like IEC extends
        return compile_function(f"{name}_{n}", args, body, {})
    raise KeyError(name)
