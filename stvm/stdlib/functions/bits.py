"""SHL, SHR, ROL, ROR, AND, OR, XOR, NOT on BOOL and BYTE..LWORD.

Bit strings are unsigned ints of their width, BOOL a Python bool (a shifted or rotated BOOL is a
one-bit string and comes back as a bool). Shift counts: ``N >= width`` shifts everything out,
a negative ``N`` leaves IN unchanged for SHL/SHR and rotates the other way for ROL/ROR (the
standard does not define negative counts).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from stvm.stdlib import values as v
from stvm.stdlib.functions._gen import compile_function, params, same_type

_SHIFTS = {"SHL": v.shl, "SHR": v.shr, "ROL": v.rol, "ROR": v.ror}
_LOGIC = {"AND": "&", "OR": "|", "XOR": "^"}


def build(name: str, arg_types: Sequence[str]) -> Callable[..., Any]:
    """The implementation of a bit-string function for the concrete type of IN."""
    t = arg_types[0]
    if t not in v.BIT_WIDTHS:
        raise KeyError(f"{name}({t})")
    bits = v.BIT_WIDTHS[t]
    if name in _SHIFTS:
        f = _SHIFTS[name]
        if t == "BOOL":
            return lambda x, n: bool(f(int(x), n, 1))
        return lambda x, n: f(x, n, bits)
    same_type(name, arg_types)
    if name in _LOGIC:
        args = params(len(arg_types))
        body = "return " + f" {_LOGIC[name]} ".join(args)  # bool & bool is a bool
        return compile_function(f"{name}_{t}", args, body, {})
    if name == "NOT":
        if t == "BOOL":
            return lambda x: not x
        mask = (1 << bits) - 1
        return lambda x: x ^ mask
    raise KeyError(name)
