"""Source files and spans.

A :class:`Span` locates a piece of source text. Lines and columns are 1-based; ``end_col`` is
exclusive. Spans never take part in equality or hashing (every span equals every other), so two
ASTs that differ only in where they came from compare equal: that is what makes the printer's
round-trip law a one-line test.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True, eq=False)
class Span:
    file: str
    line: int
    col: int
    end_line: int
    end_col: int
    start: int = 0  # character offsets into the source text, end exclusive
    end: int = 0

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Span)

    def __hash__(self) -> int:
        return 0

    def __repr__(self) -> str:
        return f"Span({self.file}:{self.line}:{self.col})"

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"

    def merge(self, other: Span) -> Span:
        """The smallest span covering both ``self`` and ``other`` (same file)."""
        first, last = (self, other) if self.start <= other.start else (other, self)
        end = last if last.end >= first.end else first
        return Span(first.file, first.line, first.col, end.end_line, end.end_col,
                    first.start, end.end)


NO_SPAN = Span("<none>", 0, 0, 0, 0)


@dataclass(frozen=True, slots=True)
class SourceFile:
    """A file's name and decoded text."""

    path: str
    text: str

    def line_text(self, line: int) -> str:
        lines = self.text.splitlines()
        return lines[line - 1] if 0 < line <= len(lines) else ""


def decode_source(data: bytes) -> tuple[str, str | None]:
    """Decode source bytes: UTF-8 (with or without BOM), else Latin-1 as PLC editors write it.

    Returns the text and a warning message when a fallback was used (None otherwise).
    NUL bytes are kept; the lexer reports them as unexpected characters.
    """
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    try:
        return data.decode("utf-8"), None
    except UnicodeDecodeError as exc:
        return data.decode("latin-1"), (
            f"file is not valid UTF-8 (byte {exc.start}); read as Latin-1"
        )
