"""Syntax errors: the right code on the right line, messages in ST words, several per file.

Each fixture in fixtures/errors/ is named after the code it shows and marks every line that
must get an error with ``(* E: CODE *)``: the test compares the marks with what the parser
reports (as jlox's and mypy's test files carry their expected errors).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from stvm.syntax import parse, parse_file

ERRORS = Path(__file__).parent / "fixtures" / "errors"
_MARK = re.compile(r"\(\* E: (S\d{4}) \*\)")


def _marks(path: Path) -> set[tuple[str, int]]:
    out = set()
    for number, line in enumerate(path.read_text().split("\n"), start=1):
        for m in _MARK.finditer(line):
            out.add((m.group(1), number))
    return out


@pytest.mark.parametrize("fixture", sorted(ERRORS.glob("*.st")), ids=lambda p: p.stem)
def test_parse_when_error_fixture_then_reports_exactly_the_marked_lines(fixture):
    result = parse_file(fixture)
    got = {(d.code.code, d.span.line) for d in result.diagnostics if d.is_error}
    assert got == _marks(fixture), [f"{d.span}: {d.code}: {d.message}" for d in result.diagnostics]


def _messages(text: str) -> list[str]:
    return [f"{d.code.code} {d.span.line}:{d.span.col} {d.message}" for d in parse(text).diagnostics]


def test_parse_when_semicolon_missing_after_end_if_then_says_so_after_end_if():
    msgs = _messages("PROGRAM P\nIF a THEN b := 1; END_IF\nc := 2;\nEND_PROGRAM")
    assert msgs == ["S0007 2:25 expected ';' after END_IF"]


def test_parse_when_then_missing_then_lists_then_and_continues():
    msgs = _messages("PROGRAM P\nIF a > 3\nb := 1;\nEND_IF;\nEND_PROGRAM")
    assert msgs == ["S0001 2:9 expected THEN or an operator after '3', found name 'b'"]


def test_parse_when_keyword_used_as_name_then_hint_says_reserved():
    result = parse("PROGRAM P\nVAR by : INT; END_VAR\nEND_PROGRAM")
    (d,) = result.diagnostics
    assert d.message == "expected END_VAR or a name after VAR, found BY" or "found BY" in d.message
    assert d.hint == "BY is a reserved word and cannot be used as a name"


def test_parse_when_file_ends_inside_pou_then_expected_end_keyword():
    (msg,) = _messages("FUNCTION_BLOCK F\nVAR x : INT; END_VAR\nx := 1;\n")
    assert msg.startswith("S0003 3:8 the file ends too early: expected END_FUNCTION_BLOCK")


def test_parse_when_type_missing_then_expected_a_type():
    (msg,) = _messages("PROGRAM P VAR x : ; END_VAR END_PROGRAM")
    assert msg == "S0001 1:19 expected a type after ':', found ';'"


def test_parse_when_unterminated_comment_then_one_error_at_its_start():
    assert _messages("PROGRAM P\n  (* open\nEND_PROGRAM\n") == [
        "S0004 2:3 this comment is never closed: '(*' needs a matching '*)'"]


def test_parse_when_comments_and_pragmas_then_line_numbers_unchanged():
    text = "(* one\n two *)\n{pragma}\n// three\nPROGRAM P\n/* four\n*/ x := ;\nEND_PROGRAM\n"
    assert _messages(text) == ["S0001 7:9 expected an expression after ':=', found ';'"]


@pytest.mark.parametrize("text", ["", "   \n\n", "(* only a comment *)"])
def test_parse_when_no_declarations_then_empty_file_warning(text):
    result = parse(text)
    assert [d.code.code for d in result.diagnostics] == ["S0010"]
    assert result.unit is not None and result.unit.elements == ()


def test_parse_file_when_latin1_bytes_then_encoding_warning_and_text_decoded(tmp_path):
    path = tmp_path / "latin.st"
    path.write_bytes("PROGRAM P\nVAR s : STRING := 'Temp\xe9rature'; END_VAR\nEND_PROGRAM\n"
                     .encode("latin-1"))
    result = parse_file(path)
    assert [d.code.code for d in result.diagnostics] == ["S0009"]
    decl = result.unit.elements[0].var_blocks[0].decls[0]
    assert decl.init.value == "Temp\xe9rature"


def test_parse_file_when_missing_then_file_not_found_diagnostic(tmp_path):
    result = parse_file(tmp_path / "nope.st")
    assert result.unit is None
    assert [d.code.code for d in result.diagnostics] == ["S6001"]


def test_parse_when_nul_bytes_then_unexpected_character_with_code_point():
    (msg,) = _messages("PROGRAM P\n\x00\nEND_PROGRAM")
    assert msg == "S0002 2:1 unexpected character U+0000"


def test_parse_when_constructs_left_open_then_one_error_naming_each_missing_end():
    text = ("PROGRAM P\nVAR x : INT; END_VAR\n    IF x > 0 THEN\n        WHILE x > 0 DO\n"
            "            x := x - 1;\nEND_PROGRAM\n")
    (d,) = parse(text).diagnostics
    assert (d.code.code, d.span.line, d.message) == (
        "S0001", 6, "END_WHILE and END_IF are missing before END_PROGRAM")
    assert [(lb.span.line, lb.message) for lb in d.labels] == [
        (4, "this WHILE (line 4) is not closed"), (3, "this IF (line 3) is not closed")]


def test_parse_when_quote_inside_string_then_hint_shows_the_escape():
    (d,) = parse("PROGRAM P\n  s := 'it's done';\nEND_PROGRAM").diagnostics
    assert d.code.code == "S0005" and d.hint == "a quote inside a string is written $', as in 'it$'s'"
