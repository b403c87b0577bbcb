"""``parse()``: ST text in, an AST and syntax diagnostics out; never an exception for bad input.

The pipeline: :mod:`comments` blanks comments and pragmas out (offsets unchanged), lark's LALR
parser with the contextual lexer builds nodes directly through :class:`build.Builder`
(tree-less), and :class:`recovery.Recovery` turns parse errors into diagnostics and carries on.

The analysed grammar is cached under the user's cache directory (``$XDG_CACHE_HOME/stvm`` or
``~/.cache/stvm``) so that a cold ``stvm check`` does not rebuild the LALR tables; when that
directory is not writable the parser is simply built in memory each time.

One lark parser (and one builder) serves every call, guarded by a lock: building it costs far
more than a parse of a small file, and its per-parse state is only the builder's file name and
diagnostics list.
"""

from __future__ import annotations

import os
import threading
from dataclasses import dataclass, field
from pathlib import Path

from lark import Lark, Token
from lark.exceptions import UnexpectedInput
from lark.lexer import PatternStr

from stvm.diagnostics import Diagnostic
from stvm.diagnostics.codes import (
    FILE_NOT_FOUND,
    FILE_UNREADABLE,
    INTERNAL_ERROR,
    SYNTAX_EMPTY_FILE,
    SYNTAX_ENCODING,
    SYNTAX_TOO_MANY_ERRORS,
    SYNTAX_UNTERMINATED_COMMENT,
    SYNTAX_UNTERMINATED_STRING,
)
from stvm.diagnostics.diagnostic import unique
from stvm.source import Span, decode_source
from stvm.syntax import nodes
from stvm.syntax.build import Builder
from stvm.syntax.comments import Comment, strip_comments
from stvm.syntax.recovery import MAX_REPORTED, Recovery

GRAMMAR_PATH = Path(__file__).with_name("st.lark")


@dataclass(slots=True)
class ParseResult:
    """The AST (None when nothing could be recovered), diagnostics, and the comments for fmt."""

    unit: nodes.CompilationUnit | None
    diagnostics: list[Diagnostic]
    comments: tuple[Comment, ...] = ()
    text: str = field(default="", repr=False)

    @property
    def ok(self) -> bool:
        return self.unit is not None and not any(d.is_error for d in self.diagnostics)


_lock = threading.Lock()
_state: dict[str, object] = {}
#: Upper-case keyword text -> terminal name, filled when the parser is built.
KEYWORDS: dict[str, str] = {}


def _reserve(tok: Token) -> Token:
    """An IDENT that spells a keyword is that keyword, even where the parser cannot take it.

    Without this, the contextual lexer would read ``x := END_IF;`` as a variable named END_IF;
    with it, the parser reports the misplaced keyword.
    """
    kind = KEYWORDS.get(tok.upper())
    if kind is not None:
        tok.type = kind
    return tok


def _cache_file() -> str | None:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    directory = os.path.join(base, "stvm")
    try:
        os.makedirs(directory, exist_ok=True)
    except OSError:
        return None
    if not os.access(directory, os.W_OK):
        return None
    return os.path.join(directory, "st-grammar.lark-cache")


def _build() -> tuple[Lark, Builder]:
    builder = Builder()
    options = dict(parser="lalr", lexer="contextual", maybe_placeholders=True,
                   transformer=builder, lexer_callbacks={"IDENT": _reserve})
    cache = _cache_file()
    try:
        parser = Lark.open(str(GRAMMAR_PATH), cache=cache or False, **options)
    except (OSError, EOFError, ValueError):  # a corrupt or unreadable cache: build afresh
        parser = Lark.open(str(GRAMMAR_PATH), **options)
    for t in parser.terminals:
        if isinstance(t.pattern, PatternStr) and t.pattern.value[0].isalpha():
            KEYWORDS[t.pattern.value.upper()] = t.name
    return parser, builder


def get_parser() -> tuple[Lark, Builder]:
    if "parser" not in _state:
        _state["parser"], _state["builder"] = _build()
    return _state["parser"], _state["builder"]  # type: ignore[return-value]


def parse(text: str, path: str = "<string>") -> ParseResult:
    """Parse one source text. Diagnostics are sorted by position; ``unit`` may be partial."""
    stripped = strip_comments(text)
    diagnostics: list[Diagnostic] = []
    suppress_eof = False
    for u in stripped.unclosed:
        span = Span(path, u.line, u.col, u.line, u.col + len(u.opener), u.start,
                    u.start + len(u.opener))
        if u.what == "string":
            line_start = text.rfind("\n", 0, u.start) + 1
            earlier = text.rfind(u.opener, line_start, u.start)
            if earlier >= 0:  # 'it's': the quote meant as text closed the string early
                hint = f"a quote inside a string is written ${u.opener}, as in 'it$'s'"
            else:
                hint = f"close it with {u.opener}; a line break inside a string is written $N"
            diagnostics.append(Diagnostic(
                SYNTAX_UNTERMINATED_STRING, span, "this string is never closed on its line", hint))
        else:
            suppress_eof = True
            closer = {"(*": "*)", "/*": "*/", "{": "}"}[u.opener]
            diagnostics.append(Diagnostic(
                SYNTAX_UNTERMINATED_COMMENT, span,
                f"this {u.what} is never closed: '{u.opener}' needs a matching '{closer}'",
                "(* *) comments nest: every (* inside needs its own *)" if u.opener == "(*"
                else None))
    with _lock:
        parser, builder = get_parser()
        builder.file = path
        builder.diagnostics = []
        recovery = Recovery(path, stripped.text, parser.terminals, KEYWORDS)
        recovery.suppress_eof = suppress_eof
        for u in stripped.unclosed:
            if u.what == "string":
                # the string is closed at the end of its line; what follows on the next line
                # is read as the start of a new statement, so its first token may be off
                eol = stripped.text.find("\n", u.start)
                nxt = len(text) if eol < 0 else eol + 1
                while nxt < len(text) and stripped.text[nxt].isspace():
                    nxt += 1
                # from the line's first string on: with 'it's', the text after the early
                # close is read as code, and its errors are echoes of this one
                line_start = text.rfind("\n", 0, u.start) + 1
                first = text.find(u.opener, line_start, u.start)
                recovery.quiet_zones.append((first if first >= 0 else u.start, nxt + 1))
        unit: nodes.CompilationUnit | None
        try:
            unit = parser.parse(stripped.text, on_error=recovery.on_error)
        except UnexpectedInput:
            unit = None
        except RecursionError:
            unit = None
            diagnostics.append(Diagnostic(INTERNAL_ERROR, Span(path, 1, 1, 1, 1),
                                          "the program is nested too deeply to parse"))
        except Exception as exc:  # noqa: BLE001 - a bug in stvm must not become a traceback
            unit = None
            diagnostics.append(Diagnostic(INTERNAL_ERROR, Span(path, 1, 1, 1, 1),
                                          f"internal parser error: {type(exc).__name__}: {exc}"))
        diagnostics.extend(recovery.diagnostics)
        diagnostics.extend(builder.diagnostics)
    if unit is not None and not unit.elements and not any(d.is_error for d in diagnostics):
        diagnostics.append(Diagnostic(SYNTAX_EMPTY_FILE, Span(path, 1, 1, 1, 1),
                                      "the file holds no declarations"))
    diagnostics = _unique_sorted(diagnostics)
    if len(diagnostics) > MAX_REPORTED:
        last = diagnostics[MAX_REPORTED - 1].span
        diagnostics = [d for d in diagnostics[:MAX_REPORTED] if d.code is not SYNTAX_TOO_MANY_ERRORS]
        diagnostics.append(Diagnostic(SYNTAX_TOO_MANY_ERRORS, last,
                                      "too many syntax errors; stopped checking this file"))
    return ParseResult(unit, diagnostics, stripped.comments, text)


def _unique_sorted(diagnostics: list[Diagnostic]) -> list[Diagnostic]:
    out = unique(diagnostics)
    out.sort(key=lambda d: (d.span.line, d.span.col))
    return out


def read_source(path: str | os.PathLike) -> tuple[str | None, list[Diagnostic]]:
    """Read and decode a file: its text (None if unreadable) and any file-level diagnostics."""
    name = str(path)
    where = Span(name, 0, 0, 0, 0)
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        return None, [Diagnostic(FILE_NOT_FOUND, where, f"no such file: {name}")]
    except IsADirectoryError:
        return None, [Diagnostic(FILE_UNREADABLE, where, f"{name} is a directory")]
    except OSError as exc:
        return None, [Diagnostic(FILE_UNREADABLE, where,
                                 f"cannot read {name}: {exc.strerror or exc}")]
    text, warning = decode_source(data)
    diags = []
    if warning:
        diags.append(Diagnostic(SYNTAX_ENCODING, Span(name, 1, 1, 1, 1), warning,
                                "save the file as UTF-8"))
    return text, diags


def parse_file(path: str | os.PathLike) -> ParseResult:
    """Read, decode and parse a file; I/O problems come back as diagnostics (S6001, S6002)."""
    text, diags = read_source(path)
    if text is None:
        return ParseResult(None, diags)
    result = parse(text, str(path))
    result.diagnostics[:0] = diags
    return result
