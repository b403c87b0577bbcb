"""Durations given from Python or the command line: ``"T#5s"``, ``"T#1m30s"``, ``"150ms"``,
or an int (nanoseconds). The runtime's unit for TIME is the nanosecond (see stvm.stdlib.values).
"""

from __future__ import annotations

import re

_UNITS = {"d": 86_400_000_000_000, "h": 3_600_000_000_000, "m": 60_000_000_000,
          "s": 1_000_000_000, "ms": 1_000_000, "us": 1_000, "ns": 1}
_PART = re.compile(r"(\d+(?:\.\d+)?)(ms|us|ns|d|h|m|s)")


def parse_duration(value: str | int) -> int:
    """Nanoseconds of an IEC duration literal (prefix optional); ValueError if malformed."""
    if isinstance(value, int):
        return value
    text = value.strip().replace("_", "").lower()
    for prefix in ("ltime#", "time#", "lt#", "t#"):
        if text.startswith(prefix):
            text = text[len(prefix):]
            break
    sign = 1
    if text.startswith("-"):
        sign, text = -1, text[1:]
    pos, total = 0, 0
    for mt in _PART.finditer(text):
        if mt.start() != pos:
            break
        total += round(float(mt.group(1)) * _UNITS[mt.group(2)])
        pos = mt.end()
    if pos != len(text) or not text:
        raise ValueError(f"'{value}' is not a duration (write e.g. T#5s, T#1m30s, 150ms)")
    return sign * total


def format_duration(ns: int) -> str:
    """``T#1m30s``-style text for a nanosecond count."""
    if ns == 0:
        return "T#0s"
    sign = "-" if ns < 0 else ""
    ns = abs(ns)
    parts = []
    for unit in ("d", "h", "m", "s", "ms", "us", "ns"):
        q, ns = divmod(ns, _UNITS[unit])
        if q:
            parts.append(f"{q}{unit}")
    return f"T#{sign}{''.join(parts)}"
