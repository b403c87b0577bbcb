"""What the parser builds for each construct: literal values, addresses, names, SFC, config."""

from __future__ import annotations

from pathlib import Path

import pytest

from stvm.syntax import nodes as n
from stvm.syntax import parse, parse_file

FIXTURES = Path(__file__).parent / "fixtures"


def _expr(text: str) -> n.Node:
    result = parse(f"PROGRAM P\nx := {text};\nEND_PROGRAM\n")
    assert not [d for d in result.diagnostics if d.is_error], [d.message for d in result.diagnostics]
    return result.unit.elements[0].body[0].value


def _ok(text: str) -> n.CompilationUnit:
    result = parse(text)
    assert not [d for d in result.diagnostics if d.is_error], [d.message for d in result.diagnostics]
    return result.unit


def test_parse_file_when_all_constructs_fixture_then_no_diagnostics_and_no_lark_types():
    result = parse_file(FIXTURES / "all_constructs.st")
    assert result.diagnostics == []
    for node in n.walk(result.unit):
        assert type(node).__module__ == "stvm.syntax.nodes"
        assert node.span.file.endswith("all_constructs.st") and node.span.line > 0


@pytest.mark.parametrize(("text", "expected"), [
    ("5", n.IntLiteral(5)),
    ("1_000", n.IntLiteral(1000)),
    ("16#FF", n.IntLiteral(255, None, 16)),
    ("16#ff_ff", n.IntLiteral(65535, None, 16)),
    ("2#1010", n.IntLiteral(10, None, 2)),
    ("8#17", n.IntLiteral(15, None, 8)),
    ("INT#5", n.IntLiteral(5, "INT")),
    ("int#-5", n.IntLiteral(-5, "INT")),
    ("DINT#16#FF", n.IntLiteral(255, "DINT", 16)),
    ("1.5", n.RealLiteral(1.5)),
    ("1.0E-3", n.RealLiteral(0.001)),
    ("6.02e+23", n.RealLiteral(6.02e23)),
    ("REAL#2.5", n.RealLiteral(2.5, "REAL")),
    ("LREAL#-1", n.RealLiteral(-1.0, "LREAL")),
    ("TRUE", n.BoolLiteral(True)),
    ("false", n.BoolLiteral(False)),
    ("BOOL#1", n.BoolLiteral(True, "BOOL")),
    ("BOOL#FALSE", n.BoolLiteral(False, "BOOL")),
    ("'a$'b$$c$N$t$0A'", n.StringLiteral("a'b$c\n\t\n")),
    ('"w$"x$0041"', n.StringLiteral('w"xA', True)),
    ("'say \"hi\"'", n.StringLiteral('say "hi"')),
    ("STRING#'s'", n.StringLiteral("s", False, "STRING")),
    ("T#1h2m3s4ms", n.DurationLiteral(((3600 + 120 + 3) * 1000 + 4) * 10**6)),
    ("t#1.5s", n.DurationLiteral(1_500_000_000)),
    ("TIME#-250ms", n.DurationLiteral(-250_000_000)),
    ("T#1d_2h", n.DurationLiteral((86_400 + 7_200) * 10**9)),
    ("LTIME#1us", n.DurationLiteral(1000, "LTIME")),
    ("LT#5ns", n.DurationLiteral(5, "LTIME")),
    ("D#2012-06-01", n.DateLiteral(2012, 6, 1)),
    ("DATE#2012-06-01", n.DateLiteral(2012, 6, 1)),
    ("LDATE#2012-06-01", n.DateLiteral(2012, 6, 1, "LDATE")),
    ("TOD#12:30:15.5", n.TimeOfDayLiteral((12 * 3600 + 30 * 60 + 15) * 10**9 + 500_000_000)),
    ("TIME_OF_DAY#08:00", n.TimeOfDayLiteral(8 * 3600 * 10**9)),
    ("DT#2012-06-01-12:30:00", n.DateTimeLiteral(2012, 6, 1, (12 * 3600 + 1800) * 10**9)),
    ("DATE_AND_TIME#2012-06-01-00:00:01.25", n.DateTimeLiteral(2012, 6, 1, 1_250_000_000)),
    ("Color#Red", n.EnumLiteral("Color", "Red")),
])
def test_parse_when_literal_then_value_and_form_are_kept(text, expected):
    assert _expr(text) == expected


@pytest.mark.parametrize(("text", "area", "size", "indices"), [
    ("%M57", "M", "", (57,)), ("%MW0", "M", "W", (0,)), ("%MF130", "M", "F", (130,)),
    ("%MD10", "M", "D", (10,)), ("%KF60", "K", "F", (60,)), ("%KW3", "K", "W", (3,)),
    ("%I0.3", "I", "", (0, 3)), ("%Q0.10", "Q", "", (0, 10)), ("%IW0.1.2", "I", "W", (0, 1, 2)),
    ("%QW0.1.0", "Q", "W", (0, 1, 0)), ("%S19", "S", "", (19,)), ("%SW0", "S", "W", (0,)),
    ("%MX57", "M", "X", (57,)), ("%MD130", "M", "D", (130,)), ("%IX0.3", "I", "X", (0, 3)),
    ("%QX0.10", "Q", "X", (0, 10)), ("%IW1.2", "I", "W", (1, 2)), ("%QW1.0", "Q", "W", (1, 0)),
    ("%MB3", "M", "B", (3,)), ("%ML4", "M", "L", (4,)), ("%mw7", "M", "W", (7,)),
])
def test_parse_when_address_then_location_has_area_size_and_indices(text, area, size, indices):
    loc = _expr(text)
    assert loc == n.Location(text.upper(), area, size, indices)
    unit = _ok(f"PROGRAM P VAR v AT {text} : INT; END_VAR END_PROGRAM")
    assert unit.elements[0].var_blocks[0].decls[0].location == loc


def test_parse_when_mixed_precedence_then_iec_binding():
    e = _expr("NOT a AND b OR c XOR d = e + f * g ** h ** i")
    pow_ = n.Binary("**", n.Name("g"), n.Binary("**", n.Name("h"), n.Name("i")))
    rhs = n.Binary("=", n.Name("d"), n.Binary("+", n.Name("e"), n.Binary("*", n.Name("f"), pow_)))
    left = n.Binary("AND", n.Unary("NOT", n.Name("a")), n.Name("b"))
    assert e == n.Binary("OR", left, n.Binary("XOR", n.Name("c"), rhs))


def test_parse_when_left_associative_operators_then_grouped_left():
    assert _expr("a - b - c") == n.Binary("-", n.Binary("-", n.Name("a"), n.Name("b")), n.Name("c"))
    assert _expr("a & b") == n.Binary("AND", n.Name("a"), n.Name("b"))
    assert _expr("-2 ** 2") == n.Binary("**", n.Unary("-", n.IntLiteral(2)), n.IntLiteral(2))


def test_parse_when_keywords_in_any_case_then_same_tree():
    upper = _ok("PROGRAM P VAR x : INT; END_VAR IF x > 1 THEN x := 0; END_IF; END_PROGRAM")
    lower = _ok("program P var x : INT; end_var if x > 1 then x := 0; end_if; end_program")
    assert upper == lower


def test_parse_when_soft_keywords_used_as_names_then_accepted():
    unit = _ok("PROGRAM P\nVAR S, R, N, D, L, P, PRIORITY, INTERVAL, SINGLE : INT; END_VAR\n"
               "S := R + N; PRIORITY := INTERVAL;\nEND_PROGRAM\n"
               "CONFIGURATION C TASK T (INTERVAL := T#10ms, PRIORITY := 2); END_CONFIGURATION")
    names = [i.name for i in unit.elements[0].var_blocks[0].decls[0].names]
    assert names == ["S", "R", "N", "D", "L", "P", "PRIORITY", "INTERVAL", "SINGLE"]
    task = unit.elements[1].resources[0].tasks[0]
    assert task.interval == n.DurationLiteral(10_000_000) and task.priority == n.IntLiteral(2)


def test_parse_when_calls_then_formal_positional_and_outputs():
    unit = _ok("PROGRAM P T1(IN := a, PT := T#1s, Q => q, NOT ET => e); x := F(1, y := 2); END_PROGRAM")
    call, assign = unit.elements[0].body
    assert call.args == (n.NamedArg("IN", n.Name("a")), n.NamedArg("PT", n.DurationLiteral(10**9)),
                         n.OutputArg("Q", n.Name("q")), n.OutputArg("ET", n.Name("e"), True))
    assert assign.value == n.Call("F", (n.PositionalArg(n.IntLiteral(1)),
                                        n.NamedArg("y", n.IntLiteral(2))))


def test_parse_when_operator_keywords_called_as_functions_then_calls():
    pos = (n.PositionalArg(n.Name("a")), n.PositionalArg(n.Name("b")))
    assert _expr("MOD(a, b)") == n.Call("MOD", pos)
    assert _expr("and(a, b) OR XOR(a, b)") == n.Binary("OR", n.Call("and", pos), n.Call("XOR", pos))
    assert _expr("a MOD OR(a, b)") == n.Binary("MOD", n.Name("a"), n.Call("OR", pos))


def test_parse_when_access_paths_then_member_index_deref_and_bit():
    assert _expr("a[i, 2].b^.c.3") == n.BitAccess(n.Member(n.Deref(n.Member(
        n.Index(n.Name("a"), (n.Name("i"), n.IntLiteral(2))), "b")), "c"), 3)


def test_parse_when_case_labels_then_values_ranges_and_names():
    unit = _ok("PROGRAM P CASE x OF 1, 2..5: ; -3: ; Idle, Run: ; Mode#Stop: ; ELSE ; END_CASE; END_PROGRAM")
    case = unit.elements[0].body[0]
    labels = [b.labels for b in case.branches]
    assert labels == [(n.IntLiteral(1), n.Range(n.IntLiteral(2), n.IntLiteral(5))),
                      (n.Unary("-", n.IntLiteral(3)),), (n.Name("Idle"), n.Name("Run")),
                      (n.EnumLiteral("Mode", "Stop"),)]
    assert case.else_body == (n.Empty(),)


def test_parse_when_sfc_then_steps_transitions_actions_and_qualifiers():
    unit = _ok("""PROGRAM P
INITIAL_STEP S0: A(N); B(L, T#2s); C(S, Ind); D(); END_STEP
STEP S1: END_STEP
TRANSITION T1 (PRIORITY := 3) FROM S0 TO (S1, S2) := go; END_TRANSITION
TRANSITION FROM (S1, S2) TO S0 : T := TRUE; END_TRANSITION
ACTION A: x := 1; END_ACTION
END_PROGRAM""")
    sfc = unit.elements[0].sfc
    s0 = sfc.steps[0]
    assert s0.initial and s0.actions == (
        n.ActionAssoc("A", "N"), n.ActionAssoc("B", "L", n.DurationLiteral(2 * 10**9)),
        n.ActionAssoc("C", "S", None, ("Ind",)), n.ActionAssoc("D"))
    t1, t2 = sfc.transitions
    assert (t1.name, t1.priority, t1.from_steps, t1.to_steps, t1.condition) == (
        n.Ident("T1"), n.IntLiteral(3), (n.Ident("S0"),), (n.Ident("S1"), n.Ident("S2")), n.Name("go"))
    assert t2.condition is None and t2.body == (n.Assign(n.Name("T"), n.BoolLiteral(True)),)
    assert sfc.actions[0].name == n.Ident("A")


@pytest.mark.parametrize("qualifier", n.ACTION_QUALIFIERS)
def test_parse_when_every_action_qualifier_then_stored_upper_case(qualifier):
    arg = f"{qualifier.lower()}, T#1s" if qualifier in n.TIMED_QUALIFIERS else qualifier.lower()
    unit = _ok(f"PROGRAM P STEP S: A({arg}); END_STEP END_PROGRAM")
    assert unit.elements[0].sfc.steps[0].actions[0].qualifier == qualifier


def test_parse_when_timed_qualifier_without_time_then_error():
    result = parse("PROGRAM P STEP S: A(L); END_STEP END_PROGRAM")
    assert [d.code.code for d in result.diagnostics] == ["S0001"]
    assert "needs a time" in result.diagnostics[0].message


def test_parse_when_configuration_without_resource_then_one_anonymous_resource():
    unit = _ok("CONFIGURATION C VAR_GLOBAL g : INT; END_VAR TASK T(INTERVAL := T#150ms);"
               " PROGRAM RETAIN I WITH T : Main(a := 1, b => c); END_CONFIGURATION")
    config = unit.elements[0]
    (res,) = config.resources
    assert res.name is None and res.processor is None and len(config.var_blocks) == 1
    assert res.programs == (n.ProgramConfig(n.Ident("I"), "Main", "T", "RETAIN", (
        n.NamedArg("a", n.IntLiteral(1)), n.OutputArg("b", n.Name("c")))),)


def test_parse_when_declarations_then_qualifiers_edges_and_initialisers():
    unit = _ok("FUNCTION_BLOCK F VAR_INPUT RETAIN a, b : BOOL R_EDGE; END_VAR "
               "VAR CONSTANT m : ARRAY[1..2, 0..1] OF INT := [2(1), 2()]; END_VAR "
               "VAR p : Point := (x := 1, y := [1, 2]); AT %IX0.0 : BOOL; END_VAR END_FUNCTION_BLOCK")
    inputs, consts, plain = unit.elements[0].var_blocks
    assert (inputs.kind, inputs.qualifiers, inputs.decls[0].edge) == ("VAR_INPUT", ("RETAIN",), "R_EDGE")
    m = consts.decls[0]
    assert m.type == n.ArrayType((n.Range(n.IntLiteral(1), n.IntLiteral(2)),
                                  n.Range(n.IntLiteral(0), n.IntLiteral(1))), n.NamedType("INT"))
    assert m.init == n.ArrayInit((n.ArrayInitItem(n.IntLiteral(1), n.IntLiteral(2)),
                                  n.ArrayInitItem(None, n.IntLiteral(2))))
    p, anon = plain.decls
    assert p.init == n.StructInit((n.FieldInit("x", n.IntLiteral(1)), n.FieldInit("y", n.ArrayInit(
        (n.ArrayInitItem(n.IntLiteral(1)), n.ArrayInitItem(n.IntLiteral(2)))))))
    assert anon.names == () and anon.location.text == "%IX0.0"


def test_parse_when_types_then_enum_subrange_struct_ref_and_string():
    unit = _ok("TYPE A : (X, Y := 2); B : INT (P := 1); C : INT(0..9) := 5; D : REF_TO INT; "
               "E : STRING[20]; F : WSTRING(8); G : STRUCT f : REAL; END_STRUCT; END_TYPE")
    specs = [d.spec for d in unit.elements[0].decls]
    assert specs[0] == n.EnumType((n.EnumMember(n.Ident("X")), n.EnumMember(n.Ident("Y"), n.IntLiteral(2))))
    assert specs[1] == n.EnumType((n.EnumMember(n.Ident("P"), n.IntLiteral(1)),), "INT")
    assert specs[2] == n.SubrangeType("INT", n.Range(n.IntLiteral(0), n.IntLiteral(9)))
    assert specs[3] == n.RefType(n.NamedType("INT"))
    assert specs[4:6] == [n.StringType(False, n.IntLiteral(20)), n.StringType(True, n.IntLiteral(8))]
    assert isinstance(specs[6], n.StructType) and specs[6].fields[0].names == (n.Ident("f"),)


def test_parse_when_statement_spans_then_from_first_to_last_keyword():
    text = "PROGRAM P\n  IF a THEN\n    b := 1;\n  END_IF;\nEND_PROGRAM\n"
    stmt = _ok(text).elements[0].body[0]
    assert (stmt.span.line, stmt.span.col, stmt.span.end_line, stmt.span.end_col) == (2, 3, 4, 9)
    assert text[stmt.span.start:stmt.span.end] == "IF a THEN\n    b := 1;\n  END_IF"
