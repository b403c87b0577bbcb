"""Output bindings ``out => target`` whose target is wider than the output: the stored value
is converted to the target's type (semantics records ``coerce[id(target)]``), as an
assignment ``target := out`` would be."""

from __future__ import annotations

from helpers import run_st

_FB = """
FUNCTION_BLOCK Src
VAR_OUTPUT i : INT; d : DINT; END_VAR
i := -3;
d := 16777217;
END_FUNCTION_BLOCK
PROGRAM Main
VAR s : Src; c : CTU; b : BOOL;
    r : REAL; lr : LREAL; di : DINT; big : LREAL; cr : REAL; clr : LREAL; END_VAR
b := TRUE;
s(i => r, d => big);
s(i => lr);
s(i => di);
c(CU := b, PV := 5, CV => cr);
c(CU := b, PV := 5, CV => clr);
END_PROGRAM
"""


def _typed(plc, *names):  # noqa: ANN001, ANN202
    return [(plc[f"Main.{x}"], type(plc[f"Main.{x}"])) for x in names]


def test_fb_output_when_target_is_wider_then_value_is_converted_to_target_type():
    plc = run_st(_FB)
    # INT -3 into REAL/LREAL is a float; DINT into LREAL a float too; INT into DINT an int
    assert _typed(plc, "r", "lr", "di", "big") == [(-3.0, float), (-3.0, float), (-3, int),
                                                   (16777217.0, float)]


def test_std_fb_output_when_int_cv_bound_to_real_then_float_is_stored():
    plc = run_st(_FB)
    assert _typed(plc, "cr", "clr") == [(1.0, float), (1.0, float)]


_FUNCTION = """
FUNCTION Split : BOOL
VAR_INPUT x : INT; END_VAR
VAR_OUTPUT half : INT; whole : DINT; END_VAR
half := x / 2;
whole := 16777217;
Split := TRUE;
END_FUNCTION
PROGRAM Main
VAR ok : BOOL; r : REAL; lr : LREAL; di : DINT; big : LREAL; END_VAR
ok := Split(x := 7, half => r, whole => big);
ok := Split(x := -7, half => lr) AND ok;
Split(x := 9, half => di);
END_PROGRAM
"""


def test_function_output_when_target_is_wider_then_value_is_converted_to_target_type():
    plc = run_st(_FUNCTION)
    assert _typed(plc, "r", "lr", "di", "big") == [(3.0, float), (-3.0, float), (4, int),
                                                   (16777217.0, float)]
    assert plc["Main.ok"] is True
