"""Runtime faults: the record a stopped PLC reports, and the exception that carries it.

A fault is what a real PLC shows after it halts: a code, the POU, the ST line and column, and a
sentence. Generated code never lets a Python exception reach the user. The scan loop catches
whatever a POU raised, finds the innermost frame that belongs to generated code, maps its
instruction position back to the ST source through the line map (``stvm.codegen.linemap``), and
builds a :class:`Fault`. The Python side then receives :class:`PlcFault` carrying that record.

Fault codes are the ``F1xxx`` family of ``stvm.diagnostics.codes``.
"""

from __future__ import annotations

from dataclasses import dataclass

from stvm.diagnostics import codes


@dataclass(frozen=True, slots=True)
class Fault:
    """What stopped the PLC. ``line``/``column`` are 1-based in ``file`` (0 when unknown)."""

    code: str
    pou: str
    line: int
    column: int
    message: str
    file: str = ""
    scan: int = 0
    time_ns: int = 0

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:{self.column}" if self.file else f"{self.line}:{self.column}"
        return f"fault {self.code} in {self.pou} at {where}: {self.message}"

    def as_dict(self) -> dict[str, object]:
        return {"code": self.code, "pou": self.pou, "file": self.file, "line": self.line,
                "column": self.column, "message": self.message, "scan": self.scan,
                "time_ns": self.time_ns}


class PlcFault(Exception):
    """Raised by ``Plc.scan``/``run_for`` when the PLC faults; ``fault`` is the record."""

    def __init__(self, fault: Fault) -> None:
        super().__init__(str(fault))
        self.fault = fault


class RuntimeTrap(Exception):
    """Raised by generated code and runtime helpers for conditions the PLC treats as faults.

    ``code`` is an F1xxx :class:`~stvm.diagnostics.codes.Code`. It never leaves the scan loop:
    the loop turns it into a :class:`Fault` with the location of the raising ST construct.
    """

    def __init__(self, code: codes.Code, message: str) -> None:
        super().__init__(message)
        self.code = code
        self.message = message


def trap_index(value: int, low: int, high: int) -> int:
    """Called by generated code when an array index is outside ``low..high``; always raises."""
    raise RuntimeTrap(codes.FAULT_INDEX_RANGE,
                      f"array index {value} is outside {low}..{high}")


def trap_subrange(value: int, low: int, high: int) -> int:
    """Called when a value stored into a subrange variable is outside ``low..high``."""
    raise RuntimeTrap(codes.FAULT_SUBRANGE,
                      f"value {value} is outside the subrange {low}..{high}")


def trap_null(what: str = "reference") -> object:
    """Called when a NULL reference is dereferenced."""
    raise RuntimeTrap(codes.FAULT_NULL_REFERENCE, f"dereference of a NULL {what}")


def trap_for_step() -> int:
    """Called when a FOR loop's BY value is zero (the loop would never end)."""
    raise RuntimeTrap(codes.FAULT_FOR_STEP, "FOR loop step (BY) is zero")


def classify(exc: BaseException) -> tuple[codes.Code, str]:
    """The fault code and message for an exception raised while a POU ran."""
    from stvm.stdlib.errors import DIVISION_BY_ZERO, RANGE, IecRuntimeError

    if isinstance(exc, RuntimeTrap):
        return exc.code, exc.message
    if isinstance(exc, IecRuntimeError):
        if exc.kind == DIVISION_BY_ZERO:
            return codes.FAULT_DIVISION_BY_ZERO, exc.message
        if exc.kind == RANGE:
            return codes.FAULT_RANGE, exc.message
        return codes.FAULT_RANGE, exc.message
    if isinstance(exc, ZeroDivisionError):
        return codes.FAULT_DIVISION_BY_ZERO, "division by zero"
    if isinstance(exc, RecursionError):
        return codes.FAULT_INTERNAL, "call nesting too deep (recursive POU calls?)"
    return codes.FAULT_INTERNAL, f"internal error in generated code: {type(exc).__name__}: {exc}"
