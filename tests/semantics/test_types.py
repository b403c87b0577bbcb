"""Laws of the IEC implicit-conversion table in stvm.semantics.types."""

from hypothesis import given
from hypothesis import strategies as st

from stvm.semantics import types as t

ELEM = st.sampled_from(sorted(t.ELEMENTARY.values(), key=lambda e: e.name))


def test_can_widen_when_int_to_dint_then_allowed_and_reverse_refused():
    assert t.can_widen(t.INT, t.DINT)
    assert not t.can_widen(t.DINT, t.INT)


def test_can_widen_when_dint_to_real_then_refused_because_precision_is_lost():
    assert not t.can_widen(t.DINT, t.REAL)
    assert t.can_widen(t.DINT, t.LREAL)
    assert t.can_widen(t.INT, t.REAL)


def test_can_widen_when_bitstring_and_integer_then_never_implicit():
    assert not t.can_widen(t.WORD, t.INT)
    assert not t.can_widen(t.INT, t.WORD)
    assert t.can_widen(t.BYTE, t.DWORD)


def test_common_type_when_int_and_uint_then_dint():
    assert t.common_type(t.INT, t.UINT) == t.DINT
    assert t.common_type(t.REAL, t.DINT) == t.LREAL
    assert t.common_type(t.BOOL, t.INT) is None


def test_elementary_when_alias_spelling_then_canonical_type():
    assert t.elementary("time_of_day") == t.TOD
    assert t.elementary("Int") == t.INT
    assert t.elementary("FOO") is None


@given(ELEM, ELEM, ELEM)
def test_can_widen_is_transitive(a, b, c):
    if t.can_widen(a, b) and t.can_widen(b, c):
        assert t.can_widen(a, c)


@given(ELEM, ELEM)
def test_can_widen_is_antisymmetric(a, b):
    if t.can_widen(a, b) and t.can_widen(b, a):
        assert a == b


@given(ELEM, ELEM)
def test_common_type_is_symmetric_and_an_upper_bound(a, b):
    c = t.common_type(a, b)
    assert c == t.common_type(b, a)
    if c is not None:
        assert t.can_widen(a, c) and t.can_widen(b, c)


@given(ELEM)
def test_widening_keeps_every_integer_value(a):
    for name in t.WIDENS_TO[a.name]:
        b = t.ELEMENTARY[name]
        if a.range and b.range and b.is_integer:
            assert b.range[0] <= a.range[0] and a.range[1] <= b.range[1]


@given(st.integers(-(2**40), 2**40))
def test_literal_fits_when_integer_literal_then_matches_range(v):
    lit = t.LiteralT("INT", v)
    assert t.literal_fits(lit, t.INT) == (-32768 <= v <= 32767)
    assert t.literal_fits(lit, t.REAL)
    assert not t.literal_fits(t.LiteralT("REAL", 1.5), t.INT)
