"""Formatting of diagnostics: the only module that turns them into text or JSON.

Text form (one block per diagnostic)::

    path/to/file.st:5:8: error[S4001]: undeclared variable 'y'
        5 |   x := y + 1;
          |        ^
      = hint: did you mean 'x'?
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable

from stvm.diagnostics.diagnostic import Diagnostic

LineSource = Callable[[str, int], str]


def text_lines(text: str) -> LineSource:
    """A line source over one text already read (any file name maps to it)."""
    lines = text.split("\n")
    return lambda _file, n: lines[n - 1] if 0 < n <= len(lines) else ""


def file_lines() -> LineSource:
    """A line source that reads each named file once, when a diagnostic first needs it."""
    cache: dict[str, list[str]] = {}

    def line_of(path: str, line: int) -> str:
        if path not in cache:
            try:
                with open(path, encoding="utf-8", errors="replace") as fh:
                    cache[path] = fh.read().splitlines()
            except OSError:
                cache[path] = []
        lines = cache[path]
        return lines[line - 1] if 0 < line <= len(lines) else ""

    return line_of


def _printable(text: str) -> str:
    """Replace control characters one for one, so a garbage line cannot drive the terminal and
    the caret stays under its column."""
    return "".join(ch if ch.isprintable() else "\ufffd" for ch in text)


def render_text(diag: Diagnostic, line_of: LineSource | None = None) -> str:
    span = diag.span
    head = f"{span.file}:{span.line}:{span.col}: {diag.severity.value}[{diag.code.code}]: {diag.message}"
    out = [head]
    text = line_of(span.file, span.line) if line_of and span.line > 0 else ""
    if text:
        text = _printable(text.expandtabs(1).rstrip("\r\n"))
        gutter = str(span.line)
        pad = " " * len(gutter)
        width = 1
        if span.end_line == span.line and span.end_col > span.col:
            width = span.end_col - span.col
        width = max(1, min(width, len(text) - span.col + 2))
        out.append(f"  {gutter} | {text}")
        out.append(f"  {pad} | {' ' * (span.col - 1)}{'^' * width}")
    for label in diag.labels:
        out.append(f"  note: {label.span.file}:{label.span.line}:{label.span.col}: {label.message}")
    if diag.hint:
        out.append(f"  = hint: {diag.hint}")
    return "\n".join(out)


def render_all_text(diags: Iterable[Diagnostic], line_of: LineSource | None = None) -> str:
    return "\n".join(render_text(d, line_of) for d in diags)


def to_json_obj(diag: Diagnostic) -> dict:
    s = diag.span
    return {
        "code": diag.code.code,
        "name": diag.code.name,
        "severity": diag.severity.value,
        "message": diag.message,
        "hint": diag.hint,
        "file": s.file,
        "line": s.line,
        "column": s.col,
        "end_line": s.end_line,
        "end_column": s.end_col,
        "labels": [
            {"file": lb.span.file, "line": lb.span.line, "column": lb.span.col,
             "message": lb.message}
            for lb in diag.labels
        ],
    }


def render_json(diags: Iterable[Diagnostic]) -> str:
    return json.dumps([to_json_obj(d) for d in diags], indent=2)
