"""Small helpers shared by the function families: type kinds and specialised code generation.

Extensible functions (ADD with 5 inputs, GT with 3) are generated once per arity as real Python
functions (``def f(a0, a1, a2): return ...``) so that a call costs what the expression costs,
without ``*args`` packing or a loop.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from stvm.stdlib.signatures import (
    BIT_TYPES,
    DATE_TYPES,
    DURATION_TYPES,
    INT_TYPES,
    REAL_TYPES,
    STRING_TYPES,
)


def kind(type_name: str) -> str:
    """The representation class of an elementary type: bool, int, bits, real, duration, tod,
    date, dt or string. Raises KeyError for a name that is not elementary."""
    if type_name == "BOOL":
        return "bool"
    if type_name in INT_TYPES:
        return "int"
    if type_name in BIT_TYPES:
        return "bits"
    if type_name in REAL_TYPES:
        return "real"
    if type_name in DURATION_TYPES:
        return "duration"
    if type_name in ("TOD", "LTOD"):
        return "tod"
    if type_name in ("DATE", "LDATE"):
        return "date"
    if type_name in DATE_TYPES:
        return "dt"
    if type_name in STRING_TYPES:
        return "string"
    raise KeyError(type_name)


def params(n: int, prefix: str = "a") -> list[str]:
    return [f"{prefix}{i}" for i in range(n)]


def compile_function(name: str, args: Sequence[str], body: str, env: dict[str, Any]
                     ) -> Callable[..., Any]:
    """``def name(args): <body>`` compiled in ``env``; ``body`` is one or more lines."""
    lines = "\n".join("    " + line for line in body.splitlines())
    src = f"def {name}({', '.join(args)}):\n{lines}\n"
    namespace = dict(env)
    exec(compile(src, f"<stdlib {name}>", "exec"), namespace)  # noqa: S102 - our own template
    fn: Callable[..., Any] = namespace[name]
    return fn


def same_type(name: str, arg_types: Sequence[str]) -> str:
    """The one concrete type of a generic call whose arguments all bind T (KeyError if mixed)."""
    if not arg_types or any(t != arg_types[0] for t in arg_types):
        raise KeyError(f"{name}{tuple(arg_types)}: arguments must have one type")
    return arg_types[0]
