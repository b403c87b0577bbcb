"""What ``stvm check`` does, as a library: files and directories in, diagnostics out.

The stages run in order and stop early, as jlox's ``run()`` does: collect the files (S6xxx),
parse each one (S0xxx; every file is parsed even when an earlier one has errors, so one run
reports them all), then, only when no file has a syntax error, semantic analysis of all the
units together (S2xxx, S4xxx, S5xxx with ``strict``), since names cross files.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from stvm.diagnostics import Diagnostic, has_errors
from stvm.diagnostics.codes import (
    FILE_NO_SOURCES,
    FILE_NOT_FOUND,
    FILE_UNREADABLE,
    INTERNAL_ERROR,
)
from stvm.source import Span

#: Codes that mean the command was used wrongly (exit status 2), not that the ST is wrong.
USAGE_CODES = frozenset({FILE_NOT_FOUND.code, FILE_UNREADABLE.code, FILE_NO_SOURCES.code})


@dataclass(slots=True)
class CheckReport:
    """The diagnostics of one check, and the texts read (for showing source lines)."""

    diagnostics: list[Diagnostic]
    sources: dict[str, str] = field(default_factory=dict)
    files: list[str] = field(default_factory=list)

    def line_of(self, path: str, line: int) -> str:
        lines = self.sources.get(path, "").split("\n")
        return lines[line - 1] if 0 < line <= len(lines) else ""

    @property
    def usage_error(self) -> bool:
        return any(d.code.code in USAGE_CODES for d in self.diagnostics)


def collect_files(paths: Iterable[str | os.PathLike[str]]) -> tuple[list[str], list[Diagnostic]]:
    """Expand directories to the ``.st`` files below them (sorted); report missing paths."""
    files: list[str] = []
    diags: list[Diagnostic] = []
    for p in paths:
        path = Path(p)
        where = Span(str(path), 0, 0, 0, 0)
        if path.is_dir():
            found = sorted(str(f) for f in path.rglob("*") if f.suffix.lower() == ".st"
                           and f.is_file())
            if not found:
                diags.append(Diagnostic(FILE_NO_SOURCES, where,
                                        f"no .st files in directory {path}"))
            files.extend(found)
        elif path.exists():
            files.append(str(path))
        else:
            diags.append(Diagnostic(FILE_NOT_FOUND, where, f"no such file or directory: {path}"))
    unique = list(dict.fromkeys(os.path.normpath(f) for f in files))  # a file named twice: once
    return unique, diags


def check(paths: Iterable[str | os.PathLike[str]], strict: bool = False,
          profile: str = "twido", *, syntax_only: bool = False) -> CheckReport:
    """Check the sources; ``syntax_only`` stops after parsing (``stvm check --syntax-only``)."""
    from stvm.syntax.parser import parse, read_source

    files, diags = collect_files(paths)
    report = CheckReport(diags, files=files)
    units = []
    for path in files:
        text, file_diags = read_source(path)
        diags.extend(file_diags)
        if text is None:
            continue
        report.sources[path] = text
        result = parse(text, path)
        diags.extend(result.diagnostics)
        if result.unit is not None:
            units.append(result.unit)
    if syntax_only or has_errors(diags):
        return report
    diags.extend(_analyze(units, strict, profile))
    return report


def _analyze(units: list, strict: bool, profile: str) -> list[Diagnostic]:
    """The semantic stage (docs/contracts.md "semantics"), imported only when it runs.

    A failure inside it is stvm's bug, not the user's: it becomes one S9001 diagnostic (exit
    status 1 with a message to report) rather than a traceback.
    """
    from stvm.semantics import AnalysisOptions, analyze

    try:
        return list(analyze(units, AnalysisOptions(profile=profile, strict=strict)).diagnostics)
    except RecursionError:
        message = "the program is nested too deeply for the checker"
    except Exception as exc:  # noqa: BLE001 - see the docstring
        message = f"internal error in semantic analysis: {type(exc).__name__}: {exc}"
    first = units[0].span if units else Span("<sources>", 0, 0, 0, 0)
    return [Diagnostic(INTERNAL_ERROR, Span(first.file, 1, 1, 1, 1), message,
                       "please report this with the source that caused it")]


def check_paths(paths: Iterable[str | os.PathLike[str]], strict: bool = False,
                profile: str = "twido") -> list[Diagnostic]:
    """Every diagnostic for ``paths``, in file order, then by position."""
    return check(paths, strict, profile).diagnostics
