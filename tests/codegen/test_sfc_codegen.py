"""The code generator's side of SFC: how a POU's own statements, its chart and its transition
bodies share variables (source in, steps and values after N scans out)."""

from __future__ import annotations

from helpers import start_st

_RESET_IN_BODY = """
PROGRAM Main
VAR stop : BOOL; go : BOOL; SFCReset : BOOL; lamp : BOOL; END_VAR
SFCReset := stop;
INITIAL_STEP Idle: END_STEP
STEP Work: lamp(N); END_STEP
TRANSITION FROM Idle TO Work := go; END_TRANSITION
TRANSITION FROM Work TO Idle := FALSE; END_TRANSITION
END_PROGRAM
"""


def test_sfc_reset_when_assigned_by_the_pous_own_statements_then_chart_resets_same_scan():
    plc = start_st(_RESET_IN_BODY)
    plc["Main.go"] = True
    plc.scan(2)
    assert plc.sfc("Main").active_steps == ("Work",) and plc["Main.lamp"] is True
    plc["Main.go"] = False
    plc["Main.stop"] = True
    plc.scan()
    assert plc.sfc("Main").active_steps == ("Idle",)
    assert plc["Main.lamp"] is False


_SHARED = """
PROGRAM Main
VAR v : INT; n : INT; go : BOOL; END_VAR
v := 1;
INITIAL_STEP Idle: END_STEP
STEP Work: Act(N); END_STEP
TRANSITION FROM Idle TO Work := go; END_TRANSITION
TRANSITION FROM Work TO Idle := NOT go; END_TRANSITION
ACTION Act: v := v + 10; n := n + 1; END_ACTION
END_PROGRAM
"""


def test_sfc_variable_when_set_by_statements_and_action_then_action_sees_and_keeps_its_value():
    plc = start_st(_SHARED)
    plc.scan()
    assert plc["Main.v"] == 1
    plc["Main.go"] = True
    plc.scan()
    assert plc.sfc("Main").active_steps == ("Work",)
    assert (plc["Main.v"], plc["Main.n"]) == (11, 1)  # the action ran after v := 1
    plc.scan()
    assert (plc["Main.v"], plc["Main.n"]) == (11, 2)
    plc["Main.go"] = False
    plc.scan()
    assert plc["Main.v"] == 1


_TRANSITION_BODY = """
PROGRAM Main
VAR x : INT; hits : INT; END_VAR
x := x + 1;
INITIAL_STEP A: END_STEP
STEP B: Count(N); END_STEP
TRANSITION T1 FROM A TO B :
  IF x > 3 THEN T1 := TRUE; ELSE T1 := FALSE; END_IF;
END_TRANSITION
TRANSITION T2 FROM B TO A : T2 := hits >= 2; END_TRANSITION
ACTION Count: hits := hits + 1; END_ACTION
END_PROGRAM
"""


def test_sfc_transition_when_written_as_statement_body_then_its_name_is_the_result():
    plc = start_st(_TRANSITION_BODY)
    steps = []
    for _ in range(7):
        plc.scan()
        steps.append(plc.sfc("Main").active_steps[0])
    # scan 1 activates A; T1 is true from x = 4 (scan 4); B runs Count twice, then T2 clears
    assert steps == ["A", "A", "A", "B", "B", "A", "B"]
    assert plc["Main.hits"] == 3
