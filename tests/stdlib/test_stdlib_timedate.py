"""CONCAT_*/SPLIT_*/DAY_OF_WEEK and their round trips."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from stvm.stdlib import impl
from stvm.stdlib import values as v
from stvm.stdlib.errors import RANGE, IecRuntimeError


def test_concat_and_split_when_seed_date_then_parts_round_trip() -> None:
    dt = impl("CONCAT_DT", ())(2012, 6, 1, 12, 30, 15, 500)
    assert impl("SPLIT_DT", ())(dt) == (2012, 6, 1, 12, 30, 15, 500)
    d = impl("CONCAT_DATE", ())(2012, 6, 1)
    assert d == v.date_value(2012, 6, 1) and impl("SPLIT_DATE", ())(d) == (2012, 6, 1)
    tod = impl("CONCAT_TOD", ())(23, 59, 59, 999)
    assert impl("SPLIT_TOD", ())(tod) == (23, 59, 59, 999)
    assert impl("CONCAT_DATE_TOD", ())(d, tod) == d + tod


def test_day_of_week_when_known_dates_then_sunday_is_zero() -> None:
    dow = impl("DAY_OF_WEEK", ())
    assert dow(v.date_value(1970, 1, 1)) == 4  # Thursday
    assert dow(v.date_value(2012, 6, 3)) == 0  # Sunday
    assert dow(v.date_value(1969, 12, 31)) == 3


def test_concat_when_parts_invalid_then_range_fault() -> None:
    for call in (lambda: impl("CONCAT_DATE", ())(2012, 13, 1),
                 lambda: impl("CONCAT_DATE", ())(2012, 2, 30),
                 lambda: impl("CONCAT_TOD", ())(24, 0, 0, 0),
                 lambda: impl("CONCAT_DT", ())(2012, 1, 1, 0, 60, 0, 0)):
        with pytest.raises(IecRuntimeError) as e:
            call()
        assert e.value.kind == RANGE


@given(st.datetimes(), st.integers(0, 999))
def test_concat_dt_when_any_valid_parts_then_split_restores(d, ms: int) -> None:  # noqa: ANN001
    if not 1678 <= d.year <= 2261:
        return
    parts = (d.year, d.month, d.day, d.hour, d.minute, d.second, ms)
    assert impl("SPLIT_DT", ())(impl("CONCAT_DT", ())(*parts)) == parts
