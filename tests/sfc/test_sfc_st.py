"""SFC written in ST, compiled and run by the whole toolchain: flags, qualifiers, priorities,
and the portable reset pattern (an FB whose SFCReset input the caller wires to STOP)."""

from __future__ import annotations

import stvm.project

MS = 1_000_000


def start(src: str):
    return stvm.project.load_source(src, "test.st").start(cycle="T#100ms")


FLAGS = """
PROGRAM Main
VAR go : BOOL; seen_x : BOOL; seen_t, kept_t : TIME; n_entry, n_body : INT; lamp : BOOL; END_VAR
INITIAL_STEP Idle: END_STEP
STEP Work: Entry(P); Body(N); lamp(D, T#200ms); END_STEP
STEP Done: END_STEP
TRANSITION FROM Idle TO Work := go; END_TRANSITION
TRANSITION FROM Work TO Done := Work.T >= T#500ms; END_TRANSITION
TRANSITION FROM Done TO Idle := NOT go; END_TRANSITION
ACTION Entry: n_entry := n_entry + 1; END_ACTION
ACTION Body: n_body := n_body + 1; seen_x := Work.X; seen_t := Work.T; END_ACTION
END_PROGRAM
"""


def test_st_chart_when_step_runs_then_x_t_p_n_and_d_behave_scan_by_scan() -> None:
    plc = start(FLAGS)
    plc.scan()
    plc["Main.go"] = True
    rows = []
    for _ in range(8):
        plc.scan()
        rows.append((plc.sfc("Main").active_steps[0], plc["Main.seen_t"] // MS,
                     plc["Main.n_entry"], plc["Main.n_body"], plc["Main.lamp"]))
    assert rows == [
        ("Work", 0, 1, 1, False),    # activated: P and N run in the clearing scan, T = 0
        ("Work", 100, 1, 2, False),
        ("Work", 200, 1, 3, True),   # D(T#200ms) from T >= 200 ms
        ("Work", 300, 1, 4, True),
        ("Work", 400, 1, 5, True),
        ("Done", 400, 1, 5, False),  # T >= 500 ms cleared; Body no longer runs
        ("Done", 400, 1, 5, False),
        ("Done", 400, 1, 5, False),
    ]
    assert plc["Main.seen_x"] is True


DIVERGE = """
PROGRAM Main
VAR a, b : BOOL; END_VAR
INITIAL_STEP S0: END_STEP
STEP L: END_STEP
STEP R: END_STEP
STEP P1: END_STEP
STEP P2: END_STEP
STEP J: END_STEP
TRANSITION FROM S0 TO L := a; END_TRANSITION
TRANSITION (PRIORITY := 1) FROM S0 TO R := b; END_TRANSITION
TRANSITION FROM L TO (P1, P2) := TRUE; END_TRANSITION
TRANSITION FROM R TO (P1, P2) := TRUE; END_TRANSITION
TRANSITION FROM (P1, P2) TO J := TRUE; END_TRANSITION
TRANSITION FROM J TO S0 := FALSE; END_TRANSITION
END_PROGRAM
"""


def test_st_chart_when_priority_written_then_it_beats_left_to_right() -> None:
    plc = start(DIVERGE)
    plc["Main.a"] = True
    plc["Main.b"] = True
    seen = []
    for _ in range(4):
        plc.scan()
        seen.append(plc.sfc("Main").active_steps)
    assert seen == [("R",), ("P1", "P2"), ("J",), ("J",)]


def test_st_chart_when_no_priority_then_leftmost_true_branch_clears() -> None:
    plc = start(DIVERGE.replace("(PRIORITY := 1) ", ""))
    plc["Main.a"] = True
    plc["Main.b"] = True
    plc.scan()
    assert plc.sfc("Main").active_steps == ("L",)


PORTABLE_RESET = """
FUNCTION_BLOCK Seq
VAR_INPUT SFCReset : BOOL; go : BOOL; END_VAR
VAR_OUTPUT valve, stored : BOOL; END_VAR
INITIAL_STEP Idle: END_STEP
STEP Move: valve(N); stored(S); END_STEP
TRANSITION FROM Idle TO Move := go; END_TRANSITION
END_FUNCTION_BLOCK

PROGRAM Main
VAR stop, go, valve, stored : BOOL; seq : Seq; END_VAR
seq(SFCReset := stop, go := go);
valve := seq.valve;
stored := seq.stored;
END_PROGRAM
"""


def test_st_chart_when_caller_wires_stop_to_sfcreset_then_reset_in_same_scan() -> None:
    plc = start(PORTABLE_RESET)
    plc["Main.go"] = True
    plc.scan(2)
    assert (plc["Main.valve"], plc["Main.stored"]) == (True, True)
    plc["Main.stop"] = True
    plc.scan()
    assert (plc["Main.valve"], plc["Main.stored"]) == (False, False)
    plc.scan(2)
    assert (plc["Main.valve"], plc["Main.stored"]) == (False, False)
    plc["Main.stop"] = False
    plc.scan()
    assert (plc["Main.valve"], plc["Main.stored"]) == (True, True)


INIT = """
PROGRAM Main
VAR SFCInit : BOOL; n : INT; END_VAR
INITIAL_STEP Idle: Count(N); END_STEP
ACTION Count: n := n + 1; END_ACTION
END_PROGRAM
"""


def test_st_chart_when_sfcinit_held_then_initial_step_active_but_not_executed() -> None:
    plc = start(INIT)
    plc["Main.SFCInit"] = True
    plc.scan(3)
    assert plc.sfc("Main").active_steps == ("Idle",) and plc["Main.n"] == 0
    plc["Main.SFCInit"] = False
    plc.scan(2)
    assert plc["Main.n"] == 2
