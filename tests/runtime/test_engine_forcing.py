"""Forcing as TwidoSuite does it: a forced own variable is held against the program, so every
statement of the scan reads the forced value; only the forced instance pays for it."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parents[1] / "codegen"))
from helpers import program, start_st  # noqa: E402

import stvm  # noqa: E402

_COUNT = program("k := k + 1; seen := k; t(IN := TRUE, PT := T#0ms, Q => q); qseen := q;"
                 "FOR i := 1 TO 3 DO s := s + i; END_FOR; after := i;",
                 "k : INT; seen : INT; t : TON; q : BOOL; qseen : BOOL; i : INT; s : INT;"
                 "after : INT;")


def test_force_when_program_writes_the_variable_then_later_statements_read_forced_value():
    plc = start_st(_COUNT)
    plc.force("Main.k", 7)
    plc.force("Main.q", False)
    plc.scan(2)
    assert (plc["Main.k"], plc["Main.seen"]) == (7, 7)
    assert (plc["Main.q"], plc["Main.qseen"]) == (False, False)
    plc.release()
    plc.scan()
    assert (plc["Main.k"], plc["Main.seen"], plc["Main.qseen"]) == (8, 8, True)
    assert type(plc.instances["MAIN"]).__name__ == "P_MAIN"


def test_force_when_for_variable_held_then_loop_counts_but_body_reads_forced_value():
    plc = start_st(_COUNT)
    plc.force("Main.i", 100)
    plc.scan()
    assert (plc["Main.s"], plc["Main.after"], plc["Main.i"]) == (300, 100, 100)
    plc.release("Main.i")
    plc.scan()
    assert (plc["Main.s"], plc["Main.after"]) == (306, 4)


def test_force_when_value_expression_faults_then_fault_still_raised_at_its_column():
    src = program("d := d - 1;\nk := 10 / d;", "k : INT; d : INT := 1;")
    plc = start_st(src)
    plc.force("Main.k", 5)
    with pytest.raises(stvm.PlcFault) as info:
        plc.scan()
    f = info.value.fault
    assert (f.code, f.pou, f.line, f.column) == ("F1001", "Main", 6, 6)


_TWO = """
FUNCTION_BLOCK Acc
VAR_OUTPUT total : INT; copy : INT; END_VAR
total := total + 1;
copy := total;
END_FUNCTION_BLOCK
CONFIGURATION C
RESOURCE R ON PLC
TASK t (INTERVAL := T#10ms, PRIORITY := 1);
PROGRAM pa WITH t : Count;
PROGRAM pb WITH t : Count;
END_RESOURCE
END_CONFIGURATION
PROGRAM Count
VAR n : INT; a1 : Acc; a2 : Acc; END_VAR
n := n + 1;
a1(); a2();
END_PROGRAM
"""


def test_force_when_one_instance_of_a_type_forced_then_other_instances_run_unchanged():
    plc = start_st(_TWO)
    plc.force("pa.n", 50)
    plc.force("pa.a1.total", 9)
    plc.scan(3)
    assert (plc["pa.n"], plc["pb.n"]) == (50, 3)
    assert (plc["pa.a1.total"], plc["pa.a1.copy"]) == (9, 9)
    assert (plc["pa.a2.total"], plc["pb.a1.total"]) == (3, 3)
    plc.cold_restart()  # forcing outlives a restart, held on the new instances
    plc.scan(2)
    assert (plc["pa.n"], plc["pb.n"], plc["pa.a1.copy"]) == (50, 2, 9)
    plc.release()
    plc.scan()
    assert (plc["pa.n"], plc["pa.a1.total"]) == (51, 10)
