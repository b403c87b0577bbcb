"""Bad input of every kind gives diagnostics, never an exception (hypothesis-driven).

Three sources of input: valid programs with random edits, random token streams, random bytes.
For each: ``parse`` returns, no diagnostic is an internal error (S9001), every diagnostic
points into the file, and rendering it works.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stvm.diagnostics.render import render_json, render_text
from stvm.source import decode_source
from stvm.syntax import parse

SEED_PROGRAM = """\
TYPE Color : (Red, Green := 2); P : STRUCT x : REAL; END_STRUCT; END_TYPE
FUNCTION_BLOCK Fb
VAR_INPUT en : BOOL R_EDGE; END_VAR
VAR_OUTPUT q AT %QX0.1 : BOOL; n : INT := 16#FF; END_VAR
VAR t : TON; a : ARRAY[1..3] OF INT := [3(0)]; s : STRING[8] := 'a$'b'; END_VAR
    (* comment (* nested *) *) // line
    q := en AND NOT q OR n > 3 * (n - 1) ** 2;
    t(IN := en, PT := T#1s500ms, Q => q);
    IF q THEN n := n + 1; ELSIF en THEN n := 0; ELSE ; END_IF;
    CASE n OF 1, 2..3: q := TRUE; Red: EXIT; ELSE RETURN; END_CASE;
    FOR n := 1 TO 3 BY 1 DO a[n] := LIMIT(0, n, 9); END_FOR;
    WHILE n < 10 DO n := n + 1; END_WHILE;
    REPEAT n := n - 1; UNTIL n <= 0 END_REPEAT;
INITIAL_STEP S0: A1(N); A2(L, T#2s); END_STEP
STEP S1: END_STEP
TRANSITION (PRIORITY := 1) FROM S0 TO S1 := en; END_TRANSITION
ACTION A1: q := TRUE; END_ACTION
END_FUNCTION_BLOCK
CONFIGURATION C
  RESOURCE R ON PLC
    TASK T (INTERVAL := T#150ms, PRIORITY := 1);
    PROGRAM I WITH T : Main;
  END_RESOURCE
END_CONFIGURATION
"""

VOCABULARY = [
    "PROGRAM", "END_PROGRAM", "FUNCTION", "FUNCTION_BLOCK", "END_FUNCTION_BLOCK", "VAR",
    "VAR_INPUT", "END_VAR", "TYPE", "END_TYPE", "STRUCT", "END_STRUCT", "ARRAY", "OF", "IF",
    "THEN", "ELSIF", "ELSE", "END_IF", "CASE", "END_CASE", "FOR", "TO", "BY", "DO", "END_FOR",
    "WHILE", "END_WHILE", "REPEAT", "UNTIL", "END_REPEAT", "EXIT", "RETURN", "STEP",
    "INITIAL_STEP", "END_STEP", "TRANSITION", "FROM", "END_TRANSITION", "ACTION", "END_ACTION",
    "CONFIGURATION", "RESOURCE", "TASK", "WITH", "ON", "AT", "NOT", "AND", "OR", "MOD",
    "x", "y", "S", "N", "PRIORITY", "INT", "BOOL", "STRING", ":=", ":", ";", ",", ".", "..",
    "(", ")", "[", "]", "=>", "=", "<>", "<", ">=", "+", "-", "*", "/", "**", "^", "&", "#",
    "5", "16#FF", "16#FG", "2#102", "1.5E3", "1e999", "INT#-5", "T#1s", "T#5", "TIME#1x",
    "D#2012-13-01", "TOD#25:00:00", "DT#2012-01-01-00:00:00", "'str'", "'open", '"w$"x"',
    "'bad$Q'", "%MW10", "%IX0.3", "%Q", "(*", "*)", "//", "/*", "*/", "{", "}", "\x00", "§",
    "\n", "\t",
]


def _check(text: str) -> None:
    result = parse(text, "fuzz.st")
    lines = text.split("\n")
    for d in result.diagnostics:
        assert d.code.code != "S9001", d.message
        assert 1 <= d.span.line <= len(lines) + 1, d
        render_text(d, lambda _f, n: lines[n - 1] if 0 < n <= len(lines) else "")
    render_json(result.diagnostics)


edits = st.lists(st.tuples(st.sampled_from(["delete", "insert", "duplicate", "swap", "cut"]),
                           st.integers(0, len(SEED_PROGRAM)), st.integers(1, 40),
                           st.sampled_from(VOCABULARY)), min_size=1, max_size=4)


def _mutate(text: str, plan: list) -> str:
    for op, pos, size, token in plan:
        pos %= max(1, len(text))
        if op == "delete":
            text = text[:pos] + text[pos + size:]
        elif op == "insert":
            text = text[:pos] + f" {token} " + text[pos:]
        elif op == "duplicate":
            text = text[:pos] + text[pos:pos + size] + text[pos:]
        elif op == "swap":
            text = text[:pos] + token + text[pos + len(token):]
        else:
            text = text[:pos]
    return text


def _fast(n: int) -> settings:
    return settings(max_examples=n, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@_fast(1500)
@given(edits)
def test_parse_when_valid_program_is_mutated_then_only_diagnostics(plan):
    _check(_mutate(SEED_PROGRAM, plan))


@_fast(1500)
@given(st.lists(st.sampled_from(VOCABULARY), max_size=60),
       st.lists(st.sampled_from([" ", "\n", ""]), min_size=1, max_size=3))
def test_parse_when_random_token_stream_then_only_diagnostics(tokens, seps):
    _check("".join(t + seps[i % len(seps)] for i, t in enumerate(tokens)))


@_fast(400)
@given(st.binary(max_size=300))
def test_parse_when_random_bytes_then_only_diagnostics(data):
    text, _warning = decode_source(data)
    _check(text)


def test_parse_when_long_binary_garbage_then_stops_after_a_bounded_number_of_errors():
    text = "".join(chr(c) for c in range(256)) * 40
    result = parse(text)
    assert len(result.diagnostics) <= 26
