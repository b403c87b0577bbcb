"""Standard function calls: overloads, generic binding and folding, from the library's table."""

from __future__ import annotations

import pytest
from semantics_helpers import check_source

from stvm.semantics import types as t
from stvm.semantics.model import StdFunction

DECLS = """VAR_INPUT
  i : INT; d : DINT; r : REAL; l : LREAL; tm : TIME; td : TOD; w : WORD; b : BOOL;
END_VAR"""


def _typed(expr: str, result: str):  # noqa: ANN202
    src = f"PROGRAM P\n{DECLS}\nVAR_OUTPUT res : {result}; END_VAR\nres := {expr};\nEND_PROGRAM"
    return check_source(src)


@pytest.mark.parametrize(("expr", "result"), [
    ("ADD(tm, T#1s)", "TIME"),
    ("ADD(td, tm)", "TOD"),
    ("ADD(i, d, 3)", "DINT"),
    ("TRUNC(r)", "DINT"),
    ("TRUNC(l)", "LINT"),
    ("LIMIT(0, i, 100)", "INT"),
    ("MUX(i, r, 2.0, l)", "LREAL"),
    ("SHL(w, 2)", "WORD"),
    ("MAX(i, d)", "DINT"),
    ("INT_TO_REAL(i)", "REAL"),
    ("SEL(b, i, d)", "DINT"),
])
def test_std_call_when_arguments_fit_then_result_type_follows_signature(expr, result) -> None:
    analysis = _typed(expr, result)
    assert analysis.program is not None, [d.message for d in analysis.diagnostics]
    prog = analysis.program
    value = prog.pous["P"].node.body[0].value
    assert prog.expr_type[id(value)] == t.ELEMENTARY[result]
    info = prog.call[id(value)]
    assert isinstance(info.target, StdFunction)
    assert info.overload.returns == t.ELEMENTARY[result]


def test_std_call_when_conversion_of_constant_then_folded_with_rounding() -> None:
    prog = _typed("REAL_TO_INT(2.5) + REAL_TO_INT(3.5)", "INT").program
    value = prog.pous["P"].node.body[0].value
    assert prog.constant[id(value.left)] == 2 and prog.constant[id(value.right)] == 4


def test_std_call_when_family_mismatch_then_type_mismatch_reported() -> None:
    analysis = _typed("SQRT(i)", "REAL")
    assert {d.code.code for d in analysis.diagnostics} == {"S2004"}


def test_std_call_when_misspelt_then_hint_suggests_the_name() -> None:
    analysis = _typed("LIMT(0, i, 10)", "INT")
    (diag,) = analysis.diagnostics
    assert diag.code.code == "S4018" and diag.hint == "did you mean 'LIMIT'?"


def test_undeclared_when_close_name_exists_then_hint_names_it() -> None:
    src = "PROGRAM P\nVAR_OUTPUT Z_ACT1 : BOOL; END_VAR\nZ_ACT1 := Z_ACTI;\nEND_PROGRAM"
    (diag,) = check_source(src).diagnostics
    assert diag.code.code == "S4001" and diag.hint == "did you mean 'Z_ACT1'?"
    assert (diag.span.line, diag.span.col) == (3, 11)
