"""The Plc: faults, safe outputs, forcing, traces, tasks, timers, retain, SFC."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parents[1] / "codegen"))
from helpers import Expect, Run, Write, drive, program, run_st, start_st  # noqa: E402

import stvm  # noqa: E402

_FAULTY = """PROGRAM Main
VAR
  valve AT %QX0.3 : BOOL;
  n : INT := 3; d : INT := 3; q : INT;
END_VAR
valve := TRUE;
d := d - 1;
q := (n + 1) / d;
END_PROGRAM
"""


def test_fault_when_division_by_zero_then_record_has_pou_line_column():
    plc = start_st(_FAULTY)
    plc.scan(2)
    assert plc["%QX0.3"] is True
    with pytest.raises(stvm.PlcFault) as info:
        plc.scan()
    f = info.value.fault
    assert (f.code, f.pou, f.line, f.column) == ("F1001", "Main", 8, 7)  # the division starts at "n"
    assert plc.state == "FAULT"
    assert plc["%QX0.3"] is False  # outputs in their safe state


def test_fault_when_scanning_again_then_stays_faulted_until_restart():
    plc = start_st(_FAULTY)
    with pytest.raises(stvm.PlcFault):
        plc.scan(3)
    with pytest.raises(stvm.PlcFault):
        plc.scan()
    plc.cold_restart()
    plc.scan()
    assert plc.state == "RUN" and plc["Main.d"] == 2


def test_fault_when_index_out_of_range_then_f1002_at_index_column():
    src = "PROGRAM Main\nVAR a : ARRAY[1..3] OF INT; i : INT; END_VAR\ni := i + 1;\na[i] := 1;\nEND_PROGRAM\n"
    plc = start_st(src)
    plc.scan(3)
    with pytest.raises(stvm.PlcFault) as info:
        plc.scan()
    assert (info.value.fault.code, info.value.fault.line, info.value.fault.column) == ("F1002", 4, 3)


def test_fault_when_null_reference_then_f1004():
    src = program("x := r^;", "r : REF_TO INT; x : INT;")
    with pytest.raises(stvm.PlcFault) as info:
        run_st(src)
    assert info.value.fault.code == "F1004"


def test_ton_when_clock_passes_pt_then_q_exactly_then():
    src = program("t(IN := go, PT := T#50ms); q := t.Q; et := t.ET;",
                  "t : TON; go : BOOL; q : BOOL; et : TIME;")
    plc = start_st(src)  # default task: 10 ms
    drive(plc, [Write("Main.go", True), Run(40), Expect("Main.q", False),
                Expect("Main.et", 30_000_000), Run(10), Expect("Main.q", False),
                Run(10), Expect("Main.q", True), Expect("Main.et", 50_000_000),
                Write("Main.go", False), Run(10), Expect("Main.q", False)])


def test_force_when_held_then_program_writes_do_not_stick_until_released():
    src = program("k := k + 1; out := k > 100;", "k : INT; out : BOOL;").replace(
        "out : BOOL;", "").replace("END_VAR", "END_VAR\nVAR out AT %QX0.1 : BOOL; END_VAR", 1)
    plc = start_st(src)
    plc.force("%QX0.1", True)
    plc.force("Main.k", 7)
    plc.scan(3)
    assert plc["%QX0.1"] is True and plc["Main.k"] == 7
    plc.release()
    plc.scan()
    assert plc["%QX0.1"] is False and plc["Main.k"] == 8


def test_trace_when_run_twice_then_identical_arrays():
    src = program("x := x * 1.01 + 0.5; t(IN := x > 20.0, PT := T#30ms); q := t.Q;",
                  "x : REAL; t : TON; q : BOOL;")

    def once():
        plc = start_st(src)
        tr = plc.trace(["Main.x", "Main.q"])
        plc.run_for("T#2s")
        return tr.arrays()

    a, b = once(), once()
    assert len(a["Main.x"]) == 200 and a["Main.x"].dtype.name == "float32"
    for k in a:
        assert (a[k] == b[k]).all()


def test_tasks_when_two_intervals_then_tick_is_gcd_and_each_runs_on_its_period():
    src = """
CONFIGURATION C
RESOURCE R ON PLC
TASK fast (INTERVAL := T#20ms, PRIORITY := 1);
TASK slow (INTERVAL := T#50ms, PRIORITY := 2);
PROGRAM pf WITH fast : Count;
PROGRAM ps WITH slow : Count;
END_RESOURCE
END_CONFIGURATION
PROGRAM Count
VAR n : INT; END_VAR
n := n + 1;
END_PROGRAM
"""
    plc = start_st(src)
    assert plc.tick_ns == 10_000_000
    plc.run_for("T#1s")
    assert (plc["pf.n"], plc["ps.n"]) == (50, 20)


def test_retain_when_warm_restart_then_retained_survive_and_others_reset(tmp_path):
    src = "PROGRAM Main\nVAR RETAIN r : INT; END_VAR\nVAR n : INT; END_VAR\nr := r + 1; n := n + 1;\nEND_PROGRAM\n"
    plc = start_st(src)
    plc.scan(5)
    plc.warm_restart()
    assert (plc["Main.r"], plc["Main.n"]) == (5, 0)
    path = tmp_path / "retain.json"
    plc.save_retain(path)
    plc2 = stvm.load_source(src).start(retain=path)
    plc2.scan()
    assert plc2["Main.r"] == 6
    assert [p.name for p in tmp_path.iterdir()] == ["retain.json"]  # no temp file left


def test_api_when_writing_out_of_range_then_value_error():
    plc = start_st(program("x := x;", "x : INT;"))
    with pytest.raises(ValueError):
        plc["Main.x"] = 40000
    plc["Main.x"] = -5
    assert plc["Main.x"] == -5


def test_io_hook_when_bound_then_inputs_latched_and_outputs_published():
    src = "PROGRAM Main\nVAR b AT %IX0.0 : BOOL; q AT %QX0.0 : BOOL; END_VAR\nq := NOT b;\nEND_PROGRAM\n"
    seen = []

    class Bench:
        def on_inputs(self, plc):
            plc.memory["%IX0.0"] = len(seen) % 2 == 1

        def on_outputs(self, plc, dt_ns):
            seen.append((plc["%QX0.0"], dt_ns))

    plc = start_st(src)
    plc.add_io(Bench())
    plc.scan(3)
    assert seen == [(True, 10_000_000), (False, 10_000_000), (True, 10_000_000)]


def test_sfc_when_transition_true_then_step_advances_and_action_runs():
    src = """
PROGRAM Main
VAR go : BOOL; n : INT; lamp : BOOL; END_VAR
INITIAL_STEP Idle: END_STEP
STEP Work: Count(N); lamp(N); END_STEP
TRANSITION FROM Idle TO Work := go; END_TRANSITION
TRANSITION FROM Work TO Idle := n >= 3; END_TRANSITION
ACTION Count: n := n + 1; END_ACTION
END_PROGRAM
"""
    plc = start_st(src)
    plc.scan()
    assert plc.sfc("Main").active_steps == ("Idle",)
    plc["Main.go"] = True
    plc.scan()
    assert plc.sfc("Main").active_steps == ("Work",) and plc["Main.lamp"] is True
    plc["Main.go"] = False
    plc.scan(3)
    assert plc.sfc("Main").active_steps == ("Idle",) and plc["Main.n"] == 3
