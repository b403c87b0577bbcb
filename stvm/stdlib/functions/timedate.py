"""CONCAT_DATE_TOD, CONCAT_DATE/TOD/DT, SPLIT_DATE/TOD/DT, DAY_OF_WEEK (IEC 3rd ed. Table 31).

SPLIT_* have no result, only VAR_OUTPUTs: their implementation returns the outputs as a tuple
in declaration order (YEAR, MONTH, DAY, HOUR, MINUTE, SECOND, MILLISECOND). CONCAT_* fault
(``range``) on parts that name no date or time of day (month 13, hour 24, second 60).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from stvm.stdlib import values as v
from stvm.stdlib.errors import RANGE, IecRuntimeError


def concat_date(year: int, month: int, day: int) -> int:
    try:
        return v.date_value(year, month, day)
    except (ValueError, OverflowError):
        raise IecRuntimeError(RANGE, f"{year}-{month}-{day} is not a date") from None


def concat_tod(hour: int, minute: int, second: int, millisecond: int) -> int:
    if not (0 <= hour < 24 and 0 <= minute < 60 and 0 <= second < 60 and 0 <= millisecond < 1000):
        raise IecRuntimeError(
            RANGE, f"{hour}:{minute}:{second}.{millisecond} is not a time of day")
    return v.tod_value(hour, minute, second, millisecond * v.NS_PER_MS)


def concat_dt(year: int, month: int, day: int, hour: int, minute: int, second: int,
              millisecond: int) -> int:
    return v.wrap_time(concat_date(year, month, day)
                       + concat_tod(hour, minute, second, millisecond))


def concat_date_tod(date: int, tod: int) -> int:
    return v.wrap_time(date - date % v.NS_PER_DAY + tod % v.NS_PER_DAY)


def _date_parts(ns: int) -> tuple[int, int, int]:
    try:
        return v.date_parts(ns)
    except (ValueError, OverflowError):
        raise IecRuntimeError(RANGE, f"{ns} ns is outside the calendar") from None


def split_date(date: int) -> tuple[int, int, int]:
    return _date_parts(date)


def split_tod(tod: int) -> tuple[int, int, int, int]:
    return v.tod_parts(tod)


def split_dt(dt: int) -> tuple[int, int, int, int, int, int, int]:
    return _date_parts(dt) + v.tod_parts(dt % v.NS_PER_DAY)


def day_of_week(date: int) -> int:
    """0 = Sunday .. 6 = Saturday; 1970-01-01 was a Thursday."""
    return (date // v.NS_PER_DAY + 4) % 7


_TABLE: dict[str, Callable[..., Any]] = {
    "CONCAT_DATE_TOD": concat_date_tod, "CONCAT_DATE_LTOD": concat_date_tod,
    "CONCAT_DATE": concat_date, "CONCAT_TOD": concat_tod, "CONCAT_LTOD": concat_tod,
    "CONCAT_DT": concat_dt, "CONCAT_LDT": concat_dt,
    "SPLIT_DATE": split_date, "SPLIT_TOD": split_tod, "SPLIT_LTOD": split_tod,
    "SPLIT_DT": split_dt, "SPLIT_LDT": split_dt, "DAY_OF_WEEK": day_of_week,
}


def build(name: str, arg_types: Sequence[str]) -> Callable[..., Any]:
    """The implementation of a date/time function; ADD_TIME and friends are in arithmetic."""
    return _TABLE[name]
