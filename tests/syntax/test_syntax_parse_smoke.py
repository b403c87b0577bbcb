"""First behaviour checks of the front end: a mixed program parses and prints back to itself."""

from pathlib import Path

from stvm.syntax import nodes, parse, parse_file, print_unit

FIXTURES = Path(__file__).parent / "fixtures"


def test_parse_file_when_sample_program_then_no_diagnostics():
    result = parse_file(FIXTURES / "sample.st")
    assert result.diagnostics == []
    assert isinstance(result.unit, nodes.CompilationUnit)
    assert len(result.unit.elements) == 4


def test_print_unit_when_sample_program_then_parses_back_equal():
    unit = parse_file(FIXTURES / "sample.st").unit
    again = parse(print_unit(unit))
    assert again.diagnostics == []
    assert again.unit == unit


def test_parse_when_assignment_then_spans_point_at_source():
    unit = parse("PROGRAM P\n  x := y + 1;\nEND_PROGRAM\n", "a.st").unit
    stmt = unit.elements[0].body[0]
    assert (stmt.span.file, stmt.span.line, stmt.span.col) == ("a.st", 2, 3)
    assert (stmt.value.right.span.line, stmt.value.right.span.col) == (2, 12)
