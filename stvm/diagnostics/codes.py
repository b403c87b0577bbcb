"""Every diagnostic and fault code of stvm, in one place.

A code is stable across releases; its name may change. A retired code stays here with
``removed=True`` and is never reused. Every code has a page ``docs/diagnostics/<CODE>.md``
(a test checks that the pages and this table agree); ``stvm check --explain CODE`` prints it.

The thousands digit is the category (as IronPLC does):

====  ===========================================
S0xxx syntax (lexing, parsing)
S2xxx declarations and types
S4xxx semantics (names, statements, calls, SFC)
S5xxx portability (``stvm check --strict``)
S6xxx files, configuration and the command line
S9xxx internal errors
F1xxx runtime faults (the PLC stops in FAULT)
====  ===========================================

Each stage adds its codes in its own section below, in code order.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final


@dataclass(frozen=True, slots=True)
class Code:
    code: str  # e.g. "S0001"
    name: str  # kebab-case, e.g. "unexpected-token"
    summary: str  # one line
    severity: str = "error"  # default severity: "error", "warning" or "note"
    removed: bool = False

    def __str__(self) -> str:
        return self.code


ALL_CODES: dict[str, Code] = {}


def _code(code: str, name: str, summary: str, severity: str = "error",
          removed: bool = False) -> Code:
    if code in ALL_CODES:
        raise ValueError(f"duplicate diagnostic code {code}")
    entry = Code(code, name, summary, severity, removed)
    ALL_CODES[code] = entry
    return entry


def lookup(code: str) -> Code | None:
    return ALL_CODES.get(code.upper())


# --- S0xxx: syntax ------------------------------------------------------------------------
SYNTAX_UNEXPECTED_TOKEN: Final = _code("S0001", "unexpected-token", "Unexpected token")
SYNTAX_UNEXPECTED_CHARACTER: Final = _code(
    "S0002", "unexpected-character", "Character that cannot start any token")
SYNTAX_UNEXPECTED_EOF: Final = _code("S0003", "unexpected-end-of-file", "File ends too early")
SYNTAX_UNTERMINATED_COMMENT: Final = _code(
    "S0004", "unterminated-comment", "A comment is never closed")
SYNTAX_UNTERMINATED_STRING: Final = _code(
    "S0005", "unterminated-string", "A string literal is never closed")
SYNTAX_INVALID_LITERAL: Final = _code(
    "S0006", "invalid-literal", "A literal is malformed or out of range for its form")
SYNTAX_MISSING_SEMICOLON: Final = _code(
    "S0007", "missing-semicolon", "A ';' is missing after a statement or END_* keyword")
SYNTAX_EQUALS_FOR_ASSIGN: Final = _code(
    "S0008", "equals-for-assignment", "'=' written where ':=' (assignment) is meant")
SYNTAX_ENCODING: Final = _code(
    "S0009", "source-encoding", "The file is not UTF-8 and was read as Latin-1", "warning")
SYNTAX_EMPTY_FILE: Final = _code(
    "S0010", "empty-file", "The file holds no declarations", "warning")

# --- S2xxx: declarations and types (semantics) ---------------------------------------------

# --- S4xxx: semantics ------------------------------------------------------------------------

# --- S5xxx: portability (--strict) -------------------------------------------------------------

# --- S6xxx: files, configuration, command line -------------------------------------------------
FILE_NOT_FOUND: Final = _code("S6001", "file-not-found", "A source path does not exist")
FILE_UNREADABLE: Final = _code("S6002", "file-unreadable", "A source file cannot be read")
FILE_NO_SOURCES: Final = _code(
    "S6003", "no-sources", "A directory holds no .st files")

# --- S9xxx: internal ---------------------------------------------------------------------------
INTERNAL_ERROR: Final = _code(
    "S9001", "internal-error", "stvm itself failed; please report this with the input")

# --- F1xxx: runtime faults ---------------------------------------------------------------------
