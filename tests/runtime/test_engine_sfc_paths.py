"""Steps by access path (``Main.S.X`` / ``Main.S.T``) and charts of FB instances."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parents[1] / "codegen"))
from helpers import start_st  # noqa: E402

from stvm.runtime.access import PathError  # noqa: E402

_CHART = """
FUNCTION_BLOCK Graph
VAR_INPUT go : BOOL; END_VAR
INITIAL_STEP Wait: END_STEP
STEP Move: END_STEP
TRANSITION FROM Wait TO Move := go; END_TRANSITION
TRANSITION FROM Move TO Wait := Move.T >= T#20ms; END_TRANSITION
END_FUNCTION_BLOCK

PROGRAM Main
VAR go : BOOL; graph : Graph; cells : ARRAY[1..2] OF Graph; END_VAR
graph(go := go);
cells[2](go := TRUE);
INITIAL_STEP STATE0: END_STEP
STEP STATE3: END_STEP
TRANSITION FROM STATE0 TO STATE3 := go; END_TRANSITION
TRANSITION FROM STATE3 TO STATE0 := NOT go; END_TRANSITION
END_PROGRAM
"""


def test_step_path_when_step_active_then_x_true_and_t_counts_virtual_time():
    plc = start_st(_CHART)
    plc.scan()
    assert plc["Main.STATE3.X"] is False and plc["Main.state0.x"] is True
    plc["Main.go"] = True
    plc.scan(4)
    assert plc["Main.STATE3.X"] is True and plc["Main.STATE3"] is True
    assert plc["Main.STATE3.T"] == 30_000_000  # activated 3 ticks of 10 ms ago
    plc["Main.go"] = False
    plc.scan()
    assert plc["Main.STATE3.X"] is False and plc["Main.STATE3.T"] == 40_000_000  # kept


def test_step_path_when_chart_in_fb_instance_then_reachable_by_path_and_sfc():
    plc = start_st(_CHART)
    plc["Main.go"] = True
    plc.scan(2)
    assert plc["Main.graph.Move.X"] is True
    assert plc.sfc("Main.graph").active_steps == ("Move",)
    assert plc.sfc("Main.cells[2]").active_steps == ("Move",)
    assert plc.sfc("Main.cells[1]").active_steps == ("Wait",)


def test_step_path_when_traced_then_one_sample_per_scan():
    plc = start_st(_CHART)
    tr = plc.trace(["Main.STATE3.X", "Main.STATE3.T"])
    plc.scan()
    plc["Main.go"] = True
    plc.scan(2)
    assert tr["Main.STATE3.X"].tolist() == [False, True, True]
    assert tr["Main.STATE3.T"].tolist() == [0, 0, 10_000_000]


def test_step_path_when_written_or_bad_flag_then_path_error():
    plc = start_st(_CHART)
    with pytest.raises(PathError, match="read-only"):
        plc["Main.STATE3.X"] = True
    with pytest.raises(PathError, match=".X and .T"):
        plc["Main.STATE3.Q"]
    with pytest.raises(PathError):
        plc.sfc("Main.go")


_ACTIONS = """
FUNCTION_BLOCK Cell
VAR_INPUT go : BOOL; END_VAR
VAR busy : BOOL; END_VAR
INITIAL_STEP Idle: END_STEP
STEP Work: Run(N, busy); END_STEP
TRANSITION FROM Idle TO Work := go; END_TRANSITION
TRANSITION FROM Work TO Idle := NOT go; END_TRANSITION
ACTION Run: busy := TRUE; END_ACTION
END_FUNCTION_BLOCK

PROGRAM Main
VAR n : INT; done : BOOL; lamp : BOOL; cell : Cell; END_VAR
n := n + 1;
cell(go := n >= 3);
INITIAL_STEP S0: END_STEP
STEP S1: Blink(N, done); lamp(N); END_STEP
TRANSITION FROM S0 TO S1 := n >= 2; END_TRANSITION
TRANSITION FROM S1 TO S0 := n >= 4; END_TRANSITION
ACTION Blink: done := TRUE; END_ACTION
END_PROGRAM
"""


def test_action_path_when_step_active_then_q_true_and_a_true_in_the_scan_q_falls():
    plc = start_st(_ACTIONS)
    rows = []
    for _ in range(4):
        plc.scan()
        rows.append((plc["Main.Blink.Q"], plc["Main.Blink.A"], plc["Main.lamp.Q"],
                     plc["Main.lamp"]))
    assert rows == [(False, False, False, False), (True, True, True, True),
                    (True, True, True, True), (False, True, False, False)]


def test_action_path_when_chart_in_fb_instance_then_flags_by_path_and_traced():
    plc = start_st(_ACTIONS)
    tr = plc.trace(["Main.cell.Run.Q", "Main.cell.busy"])
    plc.scan(4)
    assert tr["Main.cell.Run.Q"].tolist() == [False, False, True, True]
    assert tr["Main.cell.busy"].tolist() == [False, False, True, True]


def test_action_path_when_written_or_without_flag_then_path_error():
    plc = start_st(_ACTIONS)
    with pytest.raises(PathError, match="read-only"):
        plc["Main.Blink.Q"] = True
    for bad in ("Main.Blink", "Main.Blink.X", "Main.Blink.Q.Z"):
        with pytest.raises(PathError):
            plc[bad]


def test_indicators_when_association_names_one_then_chart_lists_it_and_action_sets_it():
    plc = start_st(_ACTIONS)
    assert plc.sfc("Main").indicators == (("S1", "Blink", "done"),)
    assert plc.sfc("Main.cell").indicators == (("Work", "Run", "busy"),)
    plc.scan(2)
    assert plc["Main.done"] is True
