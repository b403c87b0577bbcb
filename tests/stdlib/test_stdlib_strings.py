"""String functions with the standard's 1-based positions, and the documented clamping."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from stvm.stdlib import impl

S = ["STRING"]


def test_string_functions_when_standard_examples_then_standard_results() -> None:
    assert impl("LEN", S)("ASTRING") == 7
    assert impl("LEFT", S + ["INT"])("ASTR", 3) == "AST"
    assert impl("RIGHT", S + ["INT"])("ASTR", 3) == "STR"
    assert impl("MID", S + ["INT", "INT"])("ASTR", 2, 2) == "ST"
    assert impl("CONCAT", S * 3)("AB", "CD", "E") == "ABCDE"
    assert impl("INSERT", S * 2 + ["INT"])("ABC", "XY", 2) == "ABXYC"
    assert impl("DELETE", S + ["INT", "INT"])("ABXYC", 2, 3) == "ABC"
    assert impl("REPLACE", S * 2 + ["INT", "INT"])("ABCDE", "X", 2, 3) == "ABXE"
    assert impl("FIND", S * 2)("ABCBC", "BC") == 2
    assert impl("FIND", S * 2)("ABC", "X") == 0


def test_string_functions_when_arguments_out_of_range_then_clamped() -> None:
    assert impl("LEFT", S + ["INT"])("ABC", 10) == "ABC"
    assert impl("LEFT", S + ["INT"])("ABC", -1) == ""
    assert impl("RIGHT", S + ["INT"])("ABC", 0) == ""
    assert impl("MID", S + ["INT", "INT"])("ABC", 2, 0) == ""
    assert impl("MID", S + ["INT", "INT"])("ABC", 5, 3) == "C"
    assert impl("INSERT", S * 2 + ["INT"])("ABC", "X", 0) == "XABC"
    assert impl("INSERT", S * 2 + ["INT"])("ABC", "X", 99) == "ABCX"
    assert impl("DELETE", S + ["INT", "INT"])("ABC", 1, 9) == "ABC"
    assert impl("REPLACE", S * 2 + ["INT", "INT"])("ABC", "X", 0, 9) == "ABCX"
    assert impl("FIND", S * 2)("ABC", "") == 0


def test_wstring_when_same_functions_then_same_results() -> None:
    assert impl("CONCAT", ["WSTRING"] * 2)("€", "x") == "€x"
    assert impl("LEN", ["WSTRING"])("€€") == 2


@given(st.text(max_size=20), st.text(max_size=5), st.integers(0, 25))
def test_insert_then_delete_when_valid_position_then_identity(s: str, t: str, p: int) -> None:
    p = min(p, len(s))
    inserted = impl("INSERT", S * 2 + ["INT"])(s, t, p)
    assert impl("DELETE", S + ["INT", "INT"])(inserted, len(t), p + 1) == s if t else True
    assert impl("LEN", S)(inserted) == len(s) + len(t)


@given(st.text(max_size=20), st.integers(0, 25))
def test_left_right_when_split_then_concat_restores(s: str, n: int) -> None:
    n = min(n, len(s))
    left = impl("LEFT", S + ["INT"])(s, n)
    right = impl("RIGHT", S + ["INT"])(s, len(s) - n)
    assert impl("CONCAT", S * 2)(left, right) == s
