"""Bit-string functions, selection (SEL/MAX/MIN/LIMIT/MUX) and the extensible comparisons."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from stvm.stdlib import impl
from stvm.stdlib.errors import RANGE, IecRuntimeError

WIDTHS = {"BYTE": 8, "WORD": 16, "DWORD": 32, "LWORD": 64}


@st.composite
def bit_value(draw: st.DrawFn) -> tuple[str, int]:
    t = draw(st.sampled_from(sorted(WIDTHS)))
    return t, draw(st.integers(0, (1 << WIDTHS[t]) - 1))


@given(bit_value(), st.integers(-100, 100))
def test_rol_ror_when_same_count_then_identity(case: tuple[str, int], n: int) -> None:
    t, x = case
    assert impl("ROR", [t, "INT"])(impl("ROL", [t, "INT"])(x, n), n) == x


@given(bit_value(), st.integers(0, 70))
def test_shl_when_count_then_masked_python_shift(case: tuple[str, int], n: int) -> None:
    t, x = case
    mask = (1 << WIDTHS[t]) - 1
    assert impl("SHL", [t, "USINT"])(x, n) == (x << n) & mask
    assert impl("SHR", [t, "USINT"])(x, n) == x >> n


@given(bit_value())
def test_not_when_applied_twice_then_identity_and_complement(case: tuple[str, int]) -> None:
    t, x = case
    nt = impl("NOT", [t])
    assert nt(nt(x)) == x and nt(x) + x == (1 << WIDTHS[t]) - 1


def test_logic_when_extensible_then_all_inputs_combine() -> None:
    assert impl("AND", ["WORD"] * 3)(0xFF0F, 0x0FFF, 0xF0FF) == 0x000F
    assert impl("OR", ["BYTE"] * 2)(0x0F, 0xF0) == 0xFF
    assert impl("XOR", ["BYTE"] * 3)(0xFF, 0x0F, 0x01) == 0xF1
    assert impl("AND", ["BOOL", "BOOL"])(True, False) is False
    assert impl("OR", ["BOOL"] * 3)(False, False, True) is True
    assert impl("NOT", ["BOOL"])(True) is False


def test_bool_shift_when_one_bit_then_bool() -> None:
    assert impl("SHL", ["BOOL", "INT"])(True, 1) is False
    assert impl("ROL", ["BOOL", "INT"])(True, 3) is True


def test_sel_max_min_limit_when_called_then_iec_results() -> None:
    assert impl("SEL", ["BOOL", "INT", "INT"])(False, 1, 2) == 1
    assert impl("SEL", ["BOOL", "INT", "INT"])(True, 1, 2) == 2
    assert impl("MAX", ["INT"] * 4)(3, 9, -1, 4) == 9
    assert impl("MIN", ["REAL"] * 3)(3.0, -9.5, 4.0) == -9.5
    assert impl("MAX", ["STRING"] * 2)("AB", "B") == "B"
    limit = impl("LIMIT", ["INT"] * 3)
    assert (limit(0, 5, 10), limit(0, -5, 10), limit(0, 50, 10)) == (5, 0, 10)
    assert limit(10, 5, 0) == 0  # MN > MX: MIN(MAX(IN, MN), MX) is MX


@given(st.integers(-1000, 1000), st.integers(-1000, 1000), st.integers(-1000, 1000))
def test_limit_when_any_then_min_of_max(mn: int, x: int, mx: int) -> None:
    assert impl("LIMIT", ["DINT"] * 3)(mn, x, mx) == min(max(x, mn), mx)


def test_mux_when_selector_out_of_range_then_range_fault() -> None:
    mux = impl("MUX", ["INT", "REAL", "REAL", "REAL"])
    assert [mux(k, 1.0, 2.0, 3.0) for k in range(3)] == [1.0, 2.0, 3.0]
    for k in (-1, 3):
        with pytest.raises(IecRuntimeError) as e:
            mux(k, 1.0, 2.0, 3.0)
        assert e.value.kind == RANGE


@given(st.lists(st.integers(-5, 5), min_size=2, max_size=6))
def test_comparisons_when_extensible_then_pairwise_chain(xs: list[int]) -> None:
    pairs = list(zip(xs, xs[1:], strict=False))
    n = len(xs)
    assert impl("GT", ["INT"] * n)(*xs) == all(a > b for a, b in pairs)
    assert impl("GE", ["INT"] * n)(*xs) == all(a >= b for a, b in pairs)
    assert impl("EQ", ["INT"] * n)(*xs) == all(a == b for a, b in pairs)
    assert impl("LE", ["INT"] * n)(*xs) == all(a <= b for a, b in pairs)
    assert impl("LT", ["INT"] * n)(*xs) == all(a < b for a, b in pairs)


def test_ne_when_more_than_two_inputs_then_no_implementation() -> None:
    assert impl("NE", ["INT", "INT"])(1, 2) is True
    with pytest.raises(KeyError):
        impl("NE", ["INT"] * 3)


def test_comparisons_when_other_types_then_natural_order() -> None:
    assert impl("LT", ["STRING"] * 2)("ABC", "ABD")
    assert impl("GT", ["BOOL"] * 2)(True, False)
    assert impl("LT", ["TIME"] * 3)(0, 1, 2)
    nan = float("nan")
    assert impl("EQ", ["REAL"] * 2)(nan, nan) is False
