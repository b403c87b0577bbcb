"""The printer's law: parsing the printed text gives back the same AST (spans aside)."""

from pathlib import Path

import pytest
import syntax_strategies as gen
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stvm.syntax import format_source, parse, print_unit

FIXTURES = Path(__file__).parent / "fixtures"
_SETTINGS = settings(max_examples=200, deadline=None,
                     suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


def _roundtrip(unit):
    text = print_unit(unit)
    result = parse(text)
    assert not [d for d in result.diagnostics if d.is_error], (text, [d.message for d in result.diagnostics])
    assert result.unit == unit, text


@_SETTINGS
@given(gen.units)
def test_print_unit_when_any_parser_shaped_unit_then_parse_gives_it_back(unit):
    _roundtrip(unit)


@settings(max_examples=300, deadline=None)
@given(gen.expressions(4))
def test_print_unit_when_any_expression_then_precedence_survives(e):
    from stvm.syntax import nodes as n

    unit = n.CompilationUnit((n.Program(n.Ident("P"), (), (n.Assign(n.Name("x"), e),)),))
    _roundtrip(unit)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(gen.statements(2))
def test_print_unit_when_any_statement_then_parse_gives_it_back(stmt):
    from stvm.syntax import nodes as n

    _roundtrip(n.CompilationUnit((n.Program(n.Ident("P"), (), (stmt,)),)))


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(gen.var_blocks, gen.type_blocks)
def test_print_unit_when_any_declarations_then_parse_gives_them_back(block, types):
    from stvm.syntax import nodes as n

    _roundtrip(n.CompilationUnit((types, n.FunctionBlock(n.Ident("F"), (block,), ()))))


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(gen.sfc_elements, gen.configurations)
def test_print_unit_when_any_sfc_and_configuration_then_parse_gives_them_back(element, config):
    from stvm.syntax import nodes as n

    _roundtrip(n.CompilationUnit((n.Program(n.Ident("P"), (), (), n.Sfc((element,))), config)))


def test_format_source_when_already_formatted_then_unchanged():
    text = (FIXTURES / "all_constructs.st").read_text()
    once, _ = format_source(text)
    twice, _ = format_source(once)
    assert once == twice


def test_format_source_when_all_constructs_then_same_ast_as_source():
    text = (FIXTURES / "all_constructs.st").read_text()
    formatted, _ = format_source(text)
    assert parse(formatted).unit == parse(text).unit


def test_format_source_when_comments_then_every_comment_is_kept_in_order():
    text = (FIXTURES / "all_constructs.st").read_text()
    comments = [c.text for c in parse(text).comments]
    formatted, _ = format_source(text)
    assert [c.text for c in parse(formatted).comments] == comments


def test_format_source_when_trailing_line_comment_then_stays_on_its_statement():
    text = "PROGRAM P\nVAR x : INT; // counter\nEND_VAR\nx := x + 1; // step\nEND_PROGRAM\n"
    formatted, _ = format_source(text)
    assert "\n    x : INT; // counter\n" in formatted
    assert "    x := x + 1; // step\n" in formatted


def test_format_source_when_comment_before_statement_then_printed_above_it_indented():
    text = "PROGRAM P\n(* first *)\nx := 1;\nIF x THEN\n// inside\ny := 2;\nEND_IF;\nEND_PROGRAM\n"
    formatted, _ = format_source(text)
    assert "    (* first *)\n    x := 1;" in formatted
    assert "        // inside\n        y := 2;" in formatted


def test_format_source_when_syntax_error_then_no_text_and_diagnostics():
    formatted, diags = format_source("PROGRAM P x := ; END_PROGRAM")
    assert formatted is None
    assert [d.code.code for d in diags] == ["S0001"]


_CORPUS = sorted(FIXTURES.glob("*.st")) + sorted(
    (Path(__file__).resolve().parents[2] / "st_src").glob("*.st"))


@pytest.mark.parametrize("path", _CORPUS, ids=lambda p: p.name)
def test_format_source_when_real_sources_then_idempotent_same_ast_and_comments(path):
    text = path.read_text()
    original = parse(text)
    once, _ = format_source(text)
    again = parse(once)
    assert again.unit == original.unit
    assert [c.text.rstrip() for c in again.comments] == [c.text.rstrip() for c in original.comments]
    assert format_source(once)[0] == once


def test_format_source_when_blank_lines_between_statements_then_one_is_kept():
    text = "PROGRAM P\nx := 1;\n\n\n\ny := 2;\nz := 3;\nEND_PROGRAM\n"
    formatted, _ = format_source(text)
    assert formatted == "PROGRAM P\n    x := 1;\n\n    y := 2;\n    z := 3;\nEND_PROGRAM\n"


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(gen.units, st.lists(st.tuples(st.integers(0, 10_000), st.booleans()), max_size=6))
def test_format_source_when_comments_anywhere_between_lines_then_kept_in_order_and_stable(
        unit, inserts):
    lines = print_unit(unit).split("\n")
    for number, (at, line_comment) in enumerate(inserts):
        comment = f"// c{number}" if line_comment else f"(* c{number} *)"
        lines.insert(at % (len(lines) + 1), comment)
    text = "\n".join(lines)
    source = parse(text)
    once, diags = format_source(text)
    assert once is not None, [d.message for d in diags]
    again = parse(once)
    assert again.unit == source.unit
    assert [c.text for c in again.comments] == [c.text for c in source.comments]
    assert format_source(once)[0] == once
