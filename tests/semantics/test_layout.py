"""STYLE habit 1: modules stay under about 600 lines (split by construct when they grow)."""

from __future__ import annotations

from pathlib import Path

import stvm.semantics

ROOT = Path(stvm.semantics.__file__).parent


def test_semantics_modules_when_counted_then_under_600_lines() -> None:
    sizes = {p.relative_to(ROOT).as_posix(): len(p.read_text().splitlines())
             for p in ROOT.rglob("*.py")}
    assert {name: size for name, size in sizes.items() if size > 600} == {}
