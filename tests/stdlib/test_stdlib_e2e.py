"""The library through the whole pipeline: ST source in, values after N scans out.

These go through ``stvm.load_source`` (semantics binds the overload, codegen binds
``stvm.stdlib.impl``/``block_class``), so they check the contract between the stages, not only
the Python functions. Inputs come from variables so that no call is folded at compile time.
"""

from __future__ import annotations

from typing import Any

import pytest

import stvm

MS = 1_000_000


def run(decls: str, body: str, scans: int = 1) -> Any:
    src = f"PROGRAM Main\nVAR\n{decls}\nEND_VAR\n{body}\nEND_PROGRAM\n"
    plc = stvm.load_source(src, "e2e.st").start()
    plc.scan(scans)
    return plc


@pytest.mark.parametrize(("decls", "body", "var", "expected"), [
    ("a : REAL := 0.1; b : REAL := 0.2; c : REAL := 0.3; r : REAL;",
     "r := ADD(a, b, c);", "r", 0.6000000238418579),
    ("x : REAL := 2.5; k : INT;", "k := REAL_TO_INT(x);", "k", 2),
    ("x : REAL := -1.6; k : DINT;", "k := TRUNC(x);", "k", -1),
    ("t : TIME := T#1.5s; k : DINT;", "k := TIME_TO_DINT(t);", "k", 1500),
    ("t : TIME := T#1h2m; s : STRING;", "s := TIME_TO_STRING(t);", "s", "T#1h2m"),
    ("a : STRING := 'AB'; s : STRING;", "s := CONCAT(a, 'CD', 'E');", "s", "ABCDE"),
    ("a : STRING := 'ABCDEF'; s : STRING[3];", "s := CONCAT(a, a);", "s", "ABC"),
    ("a : STRING := 'ASTR'; s : STRING;", "s := MID(a, 2, 2);", "s", "ST"),
    ("a : STRING := 'ABCBC'; k : INT;", "k := FIND(a, 'BC');", "k", 2),
    ("w : WORD := 16#8001;", "w := ROL(w, 1);", "w", 3),
    ("x : REAL := 2.0; r : REAL;", "r := SQRT(x);", "r", 1.4142135381698608),
    ("x : REAL := 2.0; r : REAL;", "r := EXPT(x, 10);", "r", 1024.0),
    ("d : DATE := D#2012-06-01; t : TOD := TOD#12:30:00; r : DT;",
     "r := CONCAT_DATE_TOD(d, t);", "r", 1_338_553_800 * 10**9),
    ("a : INT := 3; b : INT := 2; c : INT := 1; g : BOOL;", "g := GT(a, b, c);", "g", True),
])
def test_standard_function_when_called_from_st_then_iec_value(decls: str, body: str, var: str,
                                                              expected: Any) -> None:
    assert run(decls, body)[f"Main.{var}"] == expected


def test_ton_when_driven_from_st_then_q_at_pt() -> None:
    src = ("PROGRAM Main\nVAR\n t : TON; go : BOOL; q : BOOL; et : TIME;\nEND_VAR\n"
           "t(IN := go, PT := T#300ms, Q => q, ET => et);\nEND_PROGRAM\n")
    plc = stvm.load_source(src, "e2e.st").start()
    plc["Main.go"] = True
    plc.scan(1)
    assert plc["Main.q"] is False
    plc.run_for(1000 * MS)
    assert plc["Main.q"] is True and plc["Main.et"] == 300 * MS
    plc["Main.go"] = False
    plc.scan(1)
    assert plc["Main.q"] is False and plc["Main.et"] == 0


def test_ctu_when_driven_from_st_then_counts_rising_edges() -> None:
    src = ("PROGRAM Main\nVAR\n c : CTU; pulse : BOOL; n : INT; done : BOOL;\nEND_VAR\n"
           "pulse := NOT pulse;\nc(CU := pulse, PV := 3, Q => done, CV => n);\nEND_PROGRAM\n")
    plc = stvm.load_source(src, "e2e.st").start()
    plc.scan(6)  # pulse is TRUE on scans 1, 3, 5
    assert plc["Main.n"] == 3 and plc["Main.done"] is True


@pytest.mark.parametrize(("body", "code"), [
    ("x := MUX(k, a, a, a);", "F1005"),
    ("x := DIV(a, z);", "F1001"),
    ("x := a MOD z;", "F1001"),  # the operator; codegen inlines values.mod_int
])
def test_function_error_when_raised_in_st_then_plc_fault_with_location(body: str,
                                                                       code: str) -> None:
    from stvm.runtime.faults import PlcFault

    src = ("PROGRAM Main\nVAR\n k : INT := 5; a : INT := 1; z : INT; x : INT;\nEND_VAR\n"
           f"{body}\nEND_PROGRAM\n")
    plc = stvm.load_source(src, "e2e.st").start()
    with pytest.raises(PlcFault) as e:
        plc.scan(1)
    assert e.value.fault.code == code and e.value.fault.line == 5
