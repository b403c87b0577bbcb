"""The IEC 61131-3 standard library: signatures as data, value semantics, implementations.

- :mod:`stvm.stdlib.signatures`: every standard function and FB as frozen dataclasses (read by
  semantics and codegen; imports nothing heavy).
- :mod:`stvm.stdlib.values`: the exact value semantics (wrap, float32 rounding, division...).
- :func:`impl`: the Python callable for one standard function at concrete argument types, bound
  once at compile time so that the generated code does no dispatch per call.
- :func:`fold`: the same implementations for constant folding (no fault at compile time).
- :func:`block_class`: the Python class of a standard FB (``stvm.stdlib.blocks``).
- :class:`IecRuntimeError`: the one exception an implementation raises (the engine's fault).

Implementations are imported lazily, so importing this package costs only the signature table.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from stvm.stdlib.errors import IecRuntimeError
from stvm.stdlib.signatures import (
    FUNCTION_BLOCKS,
    FUNCTIONS,
    conversion_functions,
    function,
    function_block,
)

__all__ = [
    "FUNCTIONS", "FUNCTION_BLOCKS", "IecRuntimeError", "block_class", "conversion_functions",
    "fold", "function", "function_block", "impl",
]


def impl(name: str, arg_types: Sequence[str], result_type: str | None = None
         ) -> Callable[..., Any]:
    """The implementation of standard function ``name`` for concrete argument types.

    ``arg_types`` are the elementary type names of the arguments as bound (after implicit
    widening; for an extensible call, one per argument). ``result_type`` is needed only where the
    arguments do not determine it (none of the current functions; accepted for symmetry).
    Raises KeyError for an unknown function or a type combination it does not support.
    """
    from stvm.stdlib.functions import lookup

    return lookup(name.upper(), tuple(t.upper() for t in arg_types), result_type)


def fold(name: str, arg_types: Sequence[str], args: Sequence[Any]) -> tuple[bool, Any]:
    """Evaluate a standard function at compile time, exactly as the run time would.

    Returns ``(True, value)``, or ``(False, None)`` when there is no implementation for these
    types or the call would fault at run time (the fault must then happen at run time, where it
    has a scan and a location). Constant folding that uses this agrees with the generated code by
    construction (``TIME_TO_DINT(T#1.5s)`` is 1500 in both).
    """
    try:
        f = impl(name, arg_types)
    except KeyError:
        return False, None
    try:
        return True, f(*args)
    except IecRuntimeError:
        return False, None


def block_class(name: str) -> type:
    """The Python class implementing standard FB type ``name`` (e.g. ``"TON"``, ``"CTU_DINT"``)."""
    from stvm.stdlib import blocks

    fb = function_block(name)
    if fb is None:
        raise KeyError(name)
    cls: type = getattr(blocks, fb.python_class)
    return cls
