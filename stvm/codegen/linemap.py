"""The way back from generated Python to the ST source.

Every line the code generator emits carries the span of the ST construct it implements, or
none for prologue and epilogue lines (CPython's ``NO_LOCATION``). Inside a line, sub-expressions
that can fault (a division, an array index, a dereference, a call) are bracketed with invisible
markers while the line is built; :meth:`Emitter.finish` strips the markers and records the
column range each one occupies. CPython 3.11 keeps a column range for every instruction
(``code.co_positions()``), so a fault raised by ``a / b`` inside ``x := (c + a / b) * 2`` is
reported at the column of the division, not only at the statement.

Generated code is ASCII only (string literals are written with ``ascii()``), so the byte
offsets CPython reports are character offsets too.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import CodeType

from stvm.source import NO_SPAN, Span

_OPEN = "\x01"
_MID = "\x02"
_CLOSE = "\x03"


@dataclass(slots=True)
class LineInfo:
    span: Span | None
    segments: list[tuple[int, int, Span]] = field(default_factory=list)


@dataclass(slots=True)
class LineMap:
    """Generated line number (1-based) -> ST location of one generated source file."""

    filename: str
    pou: str
    lines: dict[int, LineInfo] = field(default_factory=dict)

    def lookup(self, line: int, col: int | None = None, end_col: int | None = None) -> Span | None:
        """The innermost ST span covering the instruction at ``line``/``col``..``end_col``."""
        info = self.lines.get(line)
        if info is None:
            return None
        best: tuple[int, Span] | None = None
        if col is not None:
            end = end_col if end_col is not None else col
            for start, stop, span in info.segments:
                if start <= col and end <= stop and (best is None or stop - start < best[0]):
                    best = (stop - start, span)
        return best[1] if best else info.span


class Emitter:
    """Collects generated lines with their indentation and ST spans."""

    def __init__(self, filename: str, pou: str) -> None:
        self.filename = filename
        self.pou = pou
        self._lines: list[tuple[int, str, Span | None]] = []
        self._spans: list[Span] = []
        self.indent = 0

    def mark(self, text: str, span: Span | None) -> str:
        """Bracket ``text`` (a Python expression) so that its columns map to ``span``."""
        if span is None or span is NO_SPAN or span.line == 0:
            return text
        self._spans.append(span)
        return f"{_OPEN}{len(self._spans) - 1}{_MID}{text}{_CLOSE}"

    def line(self, text: str, span: Span | None = None) -> None:
        self._lines.append((self.indent, text, span))

    def finish(self) -> tuple[str, LineMap]:
        """The source text with markers removed, and its line map."""
        lmap = LineMap(self.filename, self.pou)
        out: list[str] = []
        for number, (indent, text, span) in enumerate(self._lines, start=1):
            prefix = "    " * indent
            clean, segments = self._strip(text, len(prefix))
            out.append(prefix + clean)
            if span is not None and span.line == 0:
                span = None
            if span is not None or segments:
                lmap.lines[number] = LineInfo(span, segments)
        return "\n".join(out) + "\n", lmap

    def _strip(self, text: str, base: int) -> tuple[str, list[tuple[int, int, Span]]]:
        if _OPEN not in text:
            return text, []
        buf: list[str] = []
        stack: list[tuple[int, int]] = []  # (span index, start column)
        segments: list[tuple[int, int, Span]] = []
        i, n, col = 0, len(text), base
        while i < n:
            ch = text[i]
            if ch == _OPEN:
                j = text.index(_MID, i)
                stack.append((int(text[i + 1:j]), col))
                i = j + 1
            elif ch == _CLOSE:
                idx, start = stack.pop()
                segments.append((start, col, self._spans[idx]))
                i += 1
            else:
                buf.append(ch)
                col += 1
                i += 1
        return "".join(buf), segments


def instruction_position(code: CodeType, lasti: int) -> tuple[int | None, int | None, int | None]:
    """(line, column, end column) of the instruction at byte offset ``lasti`` of ``code``."""
    positions = list(code.co_positions())
    index = lasti // 2
    if 0 <= index < len(positions):
        line, _end_line, col, end_col = positions[index]
        return line, col, end_col
    return None, None, None
