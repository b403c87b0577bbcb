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


_ACTION_FLAGS = """
PROGRAM Main
VAR n : INT; seen : INT; wasA : BOOL; END_VAR
n := n + 1;
IF Blink.Q THEN seen := seen + 1; END_IF;
wasA := Blink.A;
INITIAL_STEP S0: END_STEP
STEP S1: Blink(N); END_STEP
TRANSITION FROM S0 TO S1 := n >= 2; END_TRANSITION
TRANSITION FROM S1 TO S0 := n >= 4; END_TRANSITION
ACTION Blink: ; END_ACTION
END_PROGRAM
"""


def test_action_flags_when_read_by_the_pous_statements_then_they_are_the_last_scans_values():
    # The POU's ST statements run before chart.scan (docs/sfc.md, "One scan"), so `Blink.Q`
    # and `Blink.A` read there are the flags left by the previous scan's action control, the
    # same values plc["Main.Blink.Q"] / .A showed after that scan. Pinned per scan: n, seen
    # (counts statements that saw Q), wasA, and the flags after the scan. Scan 2 enters S1
    # (Q rises, but the statements already ran: seen stays 0); scan 4 leaves it (Q falls, A
    # stays for the final scan); scan 5 re-enters S1 and its statements see Q FALSE, A TRUE.
    plc = start_st(_ACTION_FLAGS)
    rows = []
    for _ in range(6):
        plc.scan()
        rows.append((plc["Main.n"], plc["Main.seen"], plc["Main.wasA"],
                     plc["Main.Blink.Q"], plc["Main.Blink.A"]))
    assert rows == [(1, 0, False, False, False),
                    (2, 0, False, True, True),
                    (3, 1, True, True, True),
                    (4, 2, True, False, True),
                    (5, 2, True, True, True),
                    (6, 3, True, False, True)]


_ACTION_FLAGS_IN_CHART = """
FUNCTION_BLOCK Graph
VAR_INPUT go : BOOL; END_VAR
VAR_OUTPUT inBody : BOOL; sawOther : BOOL; END_VAR
INITIAL_STEP Idle: Other(N); END_STEP
STEP Work: Act(N); END_STEP
TRANSITION FROM Idle TO Work := go; END_TRANSITION
TRANSITION FROM Work TO Idle := Act.Q AND NOT go; END_TRANSITION
ACTION Act: inBody := Act.Q; sawOther := Other.A; END_ACTION
ACTION Other: ; END_ACTION
END_FUNCTION_BLOCK
PROGRAM Main
VAR g : Graph; go : BOOL; END_VAR
g(go := go);
END_PROGRAM
"""


def test_action_flags_when_read_in_an_fb_chart_then_body_and_transition_see_them():
    # Act is declared before Other: in Act's body Act.Q is this scan's (TRUE: a body runs only
    # while Q), Other.A the last scan's (TRUE in the scan Work is entered: Other was active).
    plc = start_st(_ACTION_FLAGS_IN_CHART)
    plc.scan()
    plc["Main.go"] = True
    plc.scan()
    assert plc.sfc("Main.g").active_steps == ("Work",)
    assert (plc["Main.g.inBody"], plc["Main.g.sawOther"]) == (True, True)
    plc.scan()
    assert plc["Main.g.sawOther"] is True  # Other's final scan was the last scan
    plc.scan()
    assert plc["Main.g.sawOther"] is False
    plc["Main.go"] = False
    plc.scan()
    assert plc.sfc("Main.g").active_steps == ("Idle",)
