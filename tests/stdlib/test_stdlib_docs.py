"""docs/stdlib.md names every function block and every non-conversion function of the table."""

from __future__ import annotations

import re
from pathlib import Path

from stvm.stdlib import signatures

DOC = Path(__file__).resolve().parents[2] / "docs" / "stdlib.md"


def test_docs_when_read_then_every_function_and_fb_is_named() -> None:
    words = set(re.findall(r"[A-Z][A-Z0-9_]*", DOC.read_text(encoding="utf-8")))
    missing = [n for n, f in signatures.FUNCTIONS.items()
               if f.family != "conversion" and n not in words]
    missing += [n for n in signatures.FUNCTION_BLOCKS if n not in words
                and not re.fullmatch(r"(CTU|CTD|CTUD)_\w+|(TON|TOF|TP)_TIME", n)]
    assert not missing, missing


def test_docs_when_counting_conversions_then_matches_table() -> None:
    text = DOC.read_text(encoding="utf-8")
    assert f"({len(signatures.conversion_functions())} names)" in text
