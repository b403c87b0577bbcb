"""Every syntax (S0xxx) and file (S6xxx) code has its page, with when/failing/fixed parts."""

from pathlib import Path

import pytest

from stvm.diagnostics import ALL_CODES

DOCS = Path(__file__).resolve().parents[2] / "docs" / "diagnostics"
MINE = sorted(c for c in ALL_CODES if c.startswith(("S0", "S6")))


@pytest.mark.parametrize("code", MINE)
def test_docs_page_when_syntax_or_file_code_then_page_with_examples(code):
    page = (DOCS / f"{code}.md").read_text()
    assert page.startswith(f"# {code} {ALL_CODES[code].name}\n")
    assert ("Failing ST:" in page and "Fixed ST:" in page) or (
        "Failing command:" in page and "Fixed command:" in page)
