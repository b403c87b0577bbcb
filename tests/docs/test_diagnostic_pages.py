"""Every diagnostic and fault code has its page in docs/diagnostics, and every page a code."""

from pathlib import Path

import stvm.codegen  # noqa: F401 - importing the stages registers nothing: codes live in one module
from stvm.diagnostics.codes import ALL_CODES

PAGES = Path(__file__).resolve().parents[2] / "docs" / "diagnostics"


def test_docs_when_listing_pages_then_they_match_the_code_registry() -> None:
    pages = {p.stem for p in PAGES.glob("*.md")}
    live = {code for code, entry in ALL_CODES.items() if not entry.removed}
    assert sorted(live - pages) == [], "codes without a page"
    assert sorted(pages - set(ALL_CODES)) == [], "pages without a code"


def test_docs_when_reading_a_page_then_it_opens_with_its_code_and_name() -> None:
    for code, entry in ALL_CODES.items():
        page = PAGES / f"{code}.md"
        if not page.exists():
            continue
        first = page.read_text(encoding="utf-8").splitlines()[0]
        assert first == f"# {code} {entry.name}", f"{page.name}: first line {first!r}"


def test_render_when_source_line_has_control_characters_then_they_are_replaced() -> None:
    from stvm.diagnostics.codes import SYNTAX_UNEXPECTED_CHARACTER
    from stvm.diagnostics.diagnostic import Diagnostic
    from stvm.diagnostics.render import render_text
    from stvm.source import Span

    diag = Diagnostic(SYNTAX_UNEXPECTED_CHARACTER, Span("f.st", 1, 3, 1, 4), "bad character")
    text = render_text(diag, lambda _file, _line: "a\x1b[2Jb\x07c")
    assert "\x1b" not in text and "\x07" not in text
    source, caret = text.splitlines()[1:3]
    assert source.index("[") == caret.index("^")  # the caret still sits under column 3
