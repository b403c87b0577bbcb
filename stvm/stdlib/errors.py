"""The one exception the standard library raises at run time.

A standard function that cannot produce a value (division by zero, a MUX selector out of range,
a bit string that is not BCD) raises :class:`IecRuntimeError`. It never lets a Python
``ZeroDivisionError``, ``ValueError`` or ``OverflowError`` escape: the engine catches this one
class, turns it into a PLC fault with the POU, line and column of the call, and puts the outputs in
their safe state. ``kind`` is a stable, kebab-case word the engine maps to an ``F1xxx`` code.
"""

from __future__ import annotations

from typing import Final

DIVISION_BY_ZERO: Final = "division-by-zero"  # DIV/MOD/DIV_TIME with a zero divisor
RANGE: Final = "range"  # an argument outside what the function accepts (MUX selector, BCD)
DOMAIN: Final = "domain"  # reserved: a value outside a function's mathematical domain

KINDS: Final = (DIVISION_BY_ZERO, RANGE, DOMAIN)


class IecRuntimeError(Exception):
    """A run-time error of a standard function; ``kind`` is one of :data:`KINDS`."""

    __slots__ = ("kind", "message")

    def __init__(self, kind: str, message: str) -> None:
        super().__init__(f"{kind}: {message}")
        self.kind = kind
        self.message = message
