"""Every standard function family called through the engine (ST in, values after one scan out),
plus the standard FBs beyond TON/CTU over a step table, and strings stored into shorter ones."""

from __future__ import annotations

import math

import numpy as np
from helpers import run_st, start_st


def _values(src: str, names: str, scans: int = 1) -> dict[str, object]:
    plc = run_st(src, scans)
    return {k: plc[f"Main.{k}"] for k in names.split()}


def test_numeric_family_when_called_then_float32_or_lreal_results():
    src = """PROGRAM Main
VAR a, c, d, f, g, i, k, l, p : REAL; b, e, h, j, o, q : LREAL; m : INT; END_VAR
a := ABS(-2.5); m := ABS(-7); b := SQRT(LREAL#16.0); c := LN(1.0); d := LOG(100.0);
e := EXP(LREAL#0.0); f := SIN(0.0); g := COS(0.0); h := TAN(LREAL#0.0);
i := ASIN(1.0); j := ACOS(LREAL#1.0); k := ATAN(1.0); l := EXPT(2.0, 10);
o := ATAN2(LREAL#1.0, LREAL#1.0); p := REAL#2.0 ** REAL#3.0; q := EXPT(LREAL#2.0, LREAL#0.5);
END_PROGRAM
"""
    v = _values(src, "a m b c d e f g h i j k l o p q")
    f32 = lambda x: float(np.float32(x))  # noqa: E731
    assert v == {"a": 2.5, "m": 7, "b": 4.0, "c": 0.0, "d": 2.0, "e": 1.0, "f": 0.0, "g": 1.0,
                 "h": 0.0, "i": f32(math.pi / 2), "j": 0.0, "k": f32(math.pi / 4), "l": 1024.0,
                 "o": math.pi / 4, "p": 8.0, "q": math.sqrt(2.0)}


def test_arithmetic_family_when_called_as_functions_then_like_operators():
    src = """PROGRAM Main
VAR a1, a3, a4, a6 : INT; a2 : DINT; a5 : REAL; a7 : TIME; k : INT := 7; END_VAR
a1 := ADD(1, 2, 3, k); a2 := MUL(DINT#2, 3, 4); a3 := SUB(10, k); a4 := DIV(-7, 2);
a5 := DIV(1.0, 4.0); a6 := MOVE(k); a7 := ADD(T#1s, T#2s);
END_PROGRAM
"""
    assert _values(src, "a1 a2 a3 a4 a5 a6 a7") == {
        "a1": 13, "a2": 24, "a3": 3, "a4": -3, "a5": 0.25, "a6": 7, "a7": 3_000_000_000}


def test_bit_family_when_shifting_rotating_and_masking_then_width_respected():
    src = """PROGRAM Main
VAR w : WORD := 16#00F0; b1, b2, b5, b6, b7 : WORD; b3, b4 : BYTE; b8 : BOOL; b9 : DWORD; END_VAR
b1 := SHL(w, 4); b2 := SHR(w, 4); b3 := ROL(BYTE#16#81, 1); b4 := ROR(BYTE#16#81, 1);
b5 := w AND 16#0FF0; b6 := w OR 16#000F; b7 := w XOR 16#FFFF; b8 := NOT FALSE;
b9 := NOT DWORD#0;
END_PROGRAM
"""
    assert _values(src, "b1 b2 b3 b4 b5 b6 b7 b8 b9") == {
        "b1": 0x0F00, "b2": 0x000F, "b3": 0x03, "b4": 0xC0, "b5": 0x00F0, "b6": 0x00FF,
        "b7": 0xFF0F, "b8": True, "b9": 0xFFFFFFFF}


def test_selection_and_comparison_families_when_called_then_iec_results():
    src = """PROGRAM Main
VAR s1, s2, s3, s4, s6 : INT; s5 : REAL; s7 : TIME; k : INT := 7;
    c1, c2, c3, c4, c5, c6, c7 : BOOL; END_VAR
s1 := SEL(TRUE, 1, 2); s2 := MUX(2, 10, 20, 30, 40); s3 := LIMIT(0, 150, 100);
s4 := MAX(3, k, 5); s5 := MIN(2.5, -1.0, 3.0); s6 := MAX(-1, -3); s7 := LIMIT(T#1s, T#5s, T#2s);
c1 := GT(3, 2, 1); c2 := GT(3, 3, 1); c3 := GE(3, 3, 1); c4 := EQ(k, 7, 7); c5 := LE(1, 2, 2);
c6 := LT('abc', 'abd'); c7 := NE(1.0, 1.0);
END_PROGRAM
"""
    assert _values(src, "s1 s2 s3 s4 s5 s6 s7 c1 c2 c3 c4 c5 c6 c7") == {
        "s1": 2, "s2": 30, "s3": 100, "s4": 7, "s5": -1.0, "s6": -1, "s7": 2_000_000_000,
        "c1": True, "c2": False, "c3": True, "c4": True, "c5": True, "c6": True, "c7": False}


def test_string_family_when_left_mid_find_and_friends_then_positions_are_one_based():
    src = """PROGRAM Main
VAR s2 : STRING := 'Hello, World'; l : STRING[8]; r, m, ins, del, rep : STRING;
    f, f0, n, wl : INT; c : STRING[4]; w : WSTRING := "wide"; cmp : BOOL; END_VAR
l := LEFT(s2, 5); r := RIGHT(s2, 5); m := MID(s2, 5, 8); f := FIND(s2, 'World');
f0 := FIND(s2, 'xyz'); n := LEN(s2); ins := INSERT('abef', 'cd', 2); del := DELETE(s2, 7, 6);
rep := REPLACE(s2, 'There', 5, 8); c := CONCAT('ab', 'cd', 'ef'); wl := LEN(w);
cmp := s2 > 'Hello';
END_PROGRAM
"""
    assert _values(src, "l r m f f0 n ins del rep c wl cmp") == {
        "l": "Hello", "r": "World", "m": "World", "f": 8, "f0": 0, "n": 12, "ins": "abcdef",
        "del": "Hello", "rep": "Hello, There", "c": "abcd", "wl": 4, "cmp": True}


_STRINGS = """
TYPE Rec : STRUCT name : STRING[3]; END_STRUCT; END_TYPE
FUNCTION_BLOCK Fb
VAR_INPUT s : STRING[4]; END_VAR
VAR_OUTPUT o : STRING[10]; END_VAR
o := CONCAT(s, s, s);
END_FUNCTION_BLOCK
FUNCTION Fn : STRING[2]
VAR_INPUT a : STRING; END_VAR
Fn := a;
END_FUNCTION
PROGRAM Main
VAR fb : Fb; short : STRING[6]; rec : Rec; arr : ARRAY[1..2] OF STRING[2]; fr : STRING;
    g : STRING[3]; s : STRING[5]; END_VAR
s := 'abcdefgh';
fb(s := 'abcdefg', o => short);
rec.name := 'abcdef';
arr[1] := 'xyz';
fr := Fn('hello');
g := fb.o;
END_PROGRAM
"""


def test_strings_when_stored_into_shorter_declared_length_then_truncated_everywhere():
    plc = run_st(_STRINGS)
    got = {p: plc[f"Main.{p}"] for p in ("s", "fb.s", "fb.o", "short", "rec.name", "arr[1]",
                                         "fr", "g")}
    assert got == {"s": "abcde", "fb.s": "abcd", "fb.o": "abcdabcdab", "short": "abcdab",
                   "rec.name": "abc", "arr[1]": "xy", "fr": "he", "g": "abc"}


def test_time_family_when_date_tod_dt_arithmetic_then_calendar_exact():
    src = """PROGRAM Main
VAR d1 : DATE := D#2024-02-28; d2, cd : DATE; tod1 : TOD := TOD#23:30:00; tod2, tod3, ct : TOD;
    dt1 : DT := DT#2024-02-28-23:00:00; dt2, dt3, cdt : DT; t1, t2, t3, t4, t5, t6, t7, sdt : TIME;
    dow, dow2, yy, mo, dd, hh, mi, ss, ms : INT; lt : LTIME; END_VAR
tod2 := ADD_TOD_TIME(tod1, T#45m); tod3 := tod1 + T#15m;
t1 := SUB_TOD_TOD(TOD#12:00:00, TOD#11:15:30.5);
dt2 := ADD_DT_TIME(dt1, T#2h); dt3 := SUB_DT_TIME(dt1, T#1d); t2 := SUB_DT_DT(dt2, dt1);
t3 := SUB_DATE_DATE(D#2024-03-01, d1); t4 := MUL_TIME(T#1s500ms, 3); t5 := DIV_TIME(T#10s, 4);
t6 := ADD_TIME(T#1s, T#250ms) - T#1ms; t7 := SUB_TIME(T#1s, T#2s);
dow := DAY_OF_WEEK(d1); dow2 := DAY_OF_WEEK(DT_TO_DATE(ADD_DT_TIME(dt1, T#2d)));
SPLIT_DATE(IN := D#2024-02-29, YEAR => yy, MONTH => mo, DAY => dd);
SPLIT_TOD(IN := TOD#13:14:15.678, HOUR => hh, MINUTE => mi, SECOND => ss, MILLISECOND => ms);
cd := CONCAT_DATE(2023, 12, 31); ct := CONCAT_TOD(1, 2, 3, 4); cdt := CONCAT_DATE_TOD(cd, ct);
sdt := cdt - DT#2023-12-31-00:00:00; lt := LTIME#1s + LTIME#1ns; d2 := DT_TO_DATE(dt2);
END_PROGRAM
"""
    s, h, day = 1_000_000_000, 3600 * 1_000_000_000, 86400 * 1_000_000_000
    feb28 = 19781 * day  # days from 1970-01-01 to 2024-02-28
    assert _values(src, "tod2 tod3 t1 dt2 dt3 t2 t3 t4 t5 t6 t7 dow dow2 yy mo dd hh mi ss ms "
                        "cd ct sdt lt d2") == {
        "tod2": 15 * 60 * s, "tod3": 23 * h + 45 * 60 * s, "t1": 2669_500_000_000,
        "dt2": feb28 + day + h, "dt3": feb28 - h, "t2": 2 * h, "t3": 2 * day,
        "t4": 4_500_000_000, "t5": 2_500_000_000, "t6": 1_249_000_000, "t7": -s,
        "dow": 3, "dow2": 5, "yy": 2024, "mo": 2, "dd": 29, "hh": 13, "mi": 14, "ss": 15,
        "ms": 678, "cd": feb28 - 59 * day, "ct": 3723_004_000_000, "sdt": 3723_004_000_000,
        "lt": s + 1, "d2": feb28 + day}


def test_conversion_family_when_rounding_narrowing_bcd_and_strings_then_library_rules():
    src = """PROGRAM Main
VAR a, d, e, i, u : INT; b, m, o, v : DINT; c, r : REAL; f : USINT; g : BYTE; h, s : STRING;
    j : LREAL; k : BOOL; l, w : WORD; n : TIME; p : SINT; q : UINT; t : LINT; END_VAR
a := REAL_TO_INT(2.5); d := REAL_TO_INT(3.5); e := REAL_TO_INT(-2.5);
b := INT_TO_DINT(-5); c := DINT_TO_REAL(16777217); f := BYTE_BCD_TO_USINT(16#42);
g := USINT_TO_BCD_BYTE(37); h := INT_TO_STRING(-42); i := STRING_TO_INT('123');
j := REAL_TO_LREAL(0.1); k := INT_TO_BOOL(5); l := INT_TO_WORD(-1); m := TIME_TO_DINT(T#1s);
n := DINT_TO_TIME(250); o := TRUNC(-2.7); p := INT_TO_SINT(200); q := INT_TO_UINT(-1);
r := LREAL_TO_REAL(1.0E40); s := REAL_TO_STRING(1.5); t := TO_LINT(INT#-3); u := TRUNC_INT(9.9);
v := WORD_TO_DINT(16#FFFF); w := BOOL_TO_WORD(TRUE);
END_PROGRAM
"""
    assert _values(src, "a d e b c f g h i j k l m n o p q r s t u v w") == {
        "a": 2, "d": 4, "e": -2, "b": -5, "c": 16777216.0, "f": 42, "g": 0x37, "h": "-42",
        "i": 123, "j": float(np.float32(0.1)), "k": True, "l": 65535, "m": 1000,
        "n": 250_000_000, "o": -2, "p": -56, "q": 65535, "r": math.inf, "s": "1.5", "t": -3,
        "u": 9, "v": 65535, "w": 1}


_FBS = """PROGRAM Main
VAR go, s1, r1, ld : BOOL; tof : TOF; tp : TP; ctd : CTD; ctud : CTUD; rt : R_TRIG; ft : F_TRIG;
    sr : SR; rs : RS; qtof, qtp, qctd, qu, qd, rq, fq, srq, rsq : BOOL; cvd, cvud : INT; END_VAR
tof(IN := go, PT := T#30ms, Q => qtof);
tp(IN := go, PT := T#20ms, Q => qtp);
ctd(CD := go, LD := ld, PV := 3, Q => qctd, CV => cvd);
ctud(CU := go, CD := NOT go, R := FALSE, LD := ld, PV := 2, QU => qu, QD => qd, CV => cvud);
rt(CLK := go, Q => rq);
ft(CLK := go, Q => fq);
sr(S1 := s1, R := r1, Q1 => srq);
rs(S := s1, R1 := r1, Q1 => rsq);
END_PROGRAM
"""


def test_standard_fbs_when_driven_scan_by_scan_then_iec_timing_and_counting():
    plc = start_st(_FBS)  # 10 ms per scan
    inputs = ["0001", "1000", "1000", "0110", "0000", "1000", "0000", "0000", "0000", "0000"]
    outs = "qtof qtp qctd cvd qu qd cvud rq fq srq rsq".split()
    rows = []
    for bits in inputs:
        for name, bit in zip(("go", "s1", "r1", "ld"), bits, strict=True):
            plc[f"Main.{name}"] = bit == "1"
        plc.scan()
        rows.append(tuple(int(plc[f"Main.{o}"]) for o in outs))
    assert rows == [
        (0, 0, 0, 3, 1, 0, 2, 0, 1, 0, 0),  # LD loads CTD and CTUD; F_TRIG's first-scan quirk
        (1, 1, 0, 2, 1, 0, 3, 1, 0, 0, 0),  # go: TOF on, TP pulse, CTD down, CTUD up, R_TRIG
        (1, 1, 0, 2, 1, 0, 3, 0, 0, 0, 0),
        (1, 0, 0, 2, 1, 0, 2, 0, 1, 1, 0),  # TP ends at 20 ms; F_TRIG; SR set-, RS reset-dominant
        (1, 0, 0, 2, 1, 0, 2, 0, 0, 1, 0),  # TOF holds 30 ms after IN fell
        (1, 1, 0, 1, 1, 0, 3, 1, 0, 1, 0),
        (1, 1, 0, 1, 1, 0, 2, 0, 1, 1, 0),
        (1, 0, 0, 1, 1, 0, 2, 0, 0, 1, 0),
        (1, 0, 0, 1, 1, 0, 2, 0, 0, 1, 0),
        (0, 0, 0, 1, 1, 0, 2, 0, 0, 1, 0),  # TOF off 30 ms after the fall at 60 ms
    ]
