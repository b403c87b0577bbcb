"""``stvm fmt FILE...``: print ST sources in canonical form (or check / rewrite them).

Comments are kept: each goes back before the statement or declaration that followed it, or
at the end of the line it trailed (see :mod:`stvm.syntax.printer`). A file with syntax errors
is never rewritten; a Latin-1 file stays Latin-1. Exit status: 0 done (or, with ``--check``, already formatted), 1 syntax
errors or (``--check``) a file that would change, 2 usage error.
"""

from __future__ import annotations

import argparse
import sys

from stvm.cli import EXIT_OK, EXIT_USAGE, EXIT_USER_ERROR


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "fmt", help="print ST sources in canonical form",
        description="Format IEC 61131-3 ST/SFC files: upper-case keywords, 4-space indents.")
    p.add_argument("paths", nargs="+", metavar="FILE", help="sources to format")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true",
                      help="print nothing; exit 1 if a file is not in canonical form")
    mode.add_argument("--write", "-w", action="store_true",
                      help="rewrite the files in place")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from stvm.diagnostics.render import render_text, text_lines
    from stvm.syntax.parser import read_source
    from stvm.syntax.printer import format_source

    status = EXIT_OK
    for path in args.paths:
        text, diags_read = read_source(path)
        diags = diags_read
        for d in diags:
            print(f"{d.span.file}: {d.severity.value}[{d.code.code}]: {d.message}",
                  file=sys.stderr)
        if text is None:
            return EXIT_USAGE
        try:
            formatted, diags = format_source(text, path)
        except RecursionError:
            print(f"{path}: error: an expression is nested too deeply to format",
                  file=sys.stderr)
            status = EXIT_USER_ERROR
            continue
        if formatted is None:
            for d in diags:
                print(render_text(d, text_lines(text)), file=sys.stderr)
            status = EXIT_USER_ERROR
            continue
        if args.check:
            if formatted != text:
                print(f"{path}: not in canonical form (run: stvm fmt --write {path})",
                      file=sys.stderr)
                status = EXIT_USER_ERROR
        elif args.write:
            if formatted != text:
                latin1 = any(d.code.code == "S0009" for d in diags_read)
                Path(path).write_bytes(_encode(formatted, latin1))
        else:
            sys.stdout.write(formatted)
    return status



def _encode(text: str, latin1: bool) -> bytes:
    """A file that was read as Latin-1 (S0009) is written back in Latin-1: PLC editors that
    wrote it that way must still read it. Text that Latin-1 cannot hold goes out as UTF-8."""
    if latin1:
        try:
            return text.encode("latin-1")
        except UnicodeEncodeError:
            pass
    return text.encode("utf-8")
