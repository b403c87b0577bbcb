"""stvm.syntax: IEC 61131-3 Structured Text and textual SFC, text to AST and back.

``parse`` and ``parse_file`` never raise for bad input: problems come back as diagnostics in
the :class:`ParseResult`. ``print_unit`` prints any AST the parser can produce as canonical ST,
and ``parse(print_unit(unit)).unit == unit`` (spans aside). No lark type leaves this package.
"""

from stvm.syntax.parser import ParseResult, parse, parse_file
from stvm.syntax.printer import format_source, print_unit

__all__ = ["ParseResult", "format_source", "parse", "parse_file", "print_unit"]
