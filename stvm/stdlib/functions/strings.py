"""LEN, LEFT, RIGHT, MID, CONCAT, INSERT, DELETE, REPLACE, FIND (positions are 1-based).

The results are not truncated here: the declared length of the variable the result is stored in
decides (``values.store_string``). Arguments out of range never fault; they are clamped, as
CODESYS does (the standard calls them errors without saying what happens):

- LEFT/RIGHT: ``L <= 0`` gives '', ``L > LEN`` the whole string.
- MID: ``P < 1``, ``P > LEN`` or ``L <= 0`` gives ''; otherwise up to L characters from P.
- INSERT: P is clamped to ``0..LEN(IN1)`` (``P = 0`` inserts in front).
- DELETE: ``P < 1``, ``P > LEN`` or ``L <= 0`` leaves IN unchanged.
- REPLACE: P is clamped to ``1..LEN+1``, a negative L counts as 0.
- FIND: 0 when IN2 does not occur, and when IN2 is empty.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from stvm.stdlib.functions._gen import compile_function, kind, params


def LEN(s: str) -> int:  # noqa: N802 - IEC names
    return len(s)


def LEFT(s: str, n: int) -> str:  # noqa: N802
    return s[:n] if n > 0 else ""


def RIGHT(s: str, n: int) -> str:  # noqa: N802
    return s[-n:] if n > 0 else ""


def MID(s: str, n: int, p: int) -> str:  # noqa: N802
    if n <= 0 or p < 1 or p > len(s):
        return ""
    return s[p - 1:p - 1 + n]


def INSERT(s1: str, s2: str, p: int) -> str:  # noqa: N802
    p = min(max(p, 0), len(s1))
    return s1[:p] + s2 + s1[p:]


def DELETE(s: str, n: int, p: int) -> str:  # noqa: N802
    if n <= 0 or p < 1 or p > len(s):
        return s
    return s[:p - 1] + s[p - 1 + n:]


def REPLACE(s1: str, s2: str, n: int, p: int) -> str:  # noqa: N802
    p = min(max(p, 1), len(s1) + 1)
    n = max(n, 0)
    return s1[:p - 1] + s2 + s1[p - 1 + n:]


def FIND(s1: str, s2: str) -> int:  # noqa: N802
    return s1.find(s2) + 1 if s2 else 0


_FIXED: dict[str, Callable[..., Any]] = {
    "LEN": LEN, "LEFT": LEFT, "RIGHT": RIGHT, "MID": MID, "INSERT": INSERT, "DELETE": DELETE,
    "REPLACE": REPLACE, "FIND": FIND,
}


def build(name: str, arg_types: Sequence[str]) -> Callable[..., Any]:
    """The implementation of a string function (the same for STRING and WSTRING)."""
    if not arg_types or kind(arg_types[0]) != "string":
        raise KeyError(f"{name}{tuple(arg_types)}")
    if name == "CONCAT":
        args = params(len(arg_types))
        return compile_function(f"CONCAT_{len(args)}", args, "return " + " + ".join(args), {})
    return _FIXED[name]
