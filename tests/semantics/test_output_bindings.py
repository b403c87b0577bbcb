"""Output bindings ``name => target``: types checked, widening recorded in ``coerce``."""

from __future__ import annotations

from semantics_helpers import check_source

from stvm.semantics import types as t

SRC = """FUNCTION_BLOCK Fb1
VAR_OUTPUT n : INT; END_VAR
n := 3;
END_FUNCTION_BLOCK
PROGRAM P
VAR_INPUT go : BOOL; tod1 : TOD; END_VAR
VAR_OUTPUT i : INT; d : DINT; r : REAL; h : SINT; m : UDINT; END_VAR
VAR f : Fb1; c : CTU; END_VAR
f(n => d);
c(CU := go, PV := 3, CV => r);
c(CU := go, PV := 3, CV => i);
SPLIT_TOD(IN := tod1, HOUR => h, MINUTE => m, SECOND => i, MILLISECOND => d);
END_PROGRAM"""


def _program():  # noqa: ANN202
    analysis = check_source(SRC)
    assert [d.message for d in analysis.diagnostics if d.is_error] == []
    prog = analysis.program
    return prog, prog.pous["P"].node.body


def test_output_when_target_is_wider_then_coerce_records_target_type() -> None:
    prog, body = _program()
    assert prog.coerce[id(prog.call[id(body[0])].outputs["n"])] == t.DINT
    assert prog.coerce[id(prog.call[id(body[1])].outputs["CV"])] == t.REAL


def test_output_when_target_has_output_type_then_no_coerce() -> None:
    prog, body = _program()
    assert id(prog.call[id(body[2])].outputs["CV"]) not in prog.coerce


def test_generic_output_when_bound_then_target_chooses_the_type() -> None:
    prog, body = _program()
    info = prog.call[id(body[3])]
    params = dict(info.overload.params)
    assert (params["HOUR"], params["MINUTE"], params["SECOND"], params["MILLISECOND"]) == (
        t.SINT, t.UDINT, t.INT, t.DINT)
    assert not any(id(x) in prog.coerce for x in info.outputs.values())
