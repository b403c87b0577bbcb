"""Which steps were active at a given scan, read from a trace file of a run.

Two CSV shapes are understood, so a trace from ``stvm.runtime.sfc`` and a variable trace from
another tool both work:

- a column ``active`` holding the active step names separated by spaces (what
  :func:`write_trace` writes: ``scan,time_ns,active``);
- one column per step flag, named ``STEP.X`` or with any prefix (``Main.STATE3.X``), holding
  ``1``/``0`` or ``TRUE``/``FALSE``.

The row is chosen by the ``scan`` column when there is one, else by 1-based row number; by
default the last row.
"""

from __future__ import annotations

import csv
from collections.abc import Iterable
from pathlib import Path

TRUE_TEXTS = frozenset({"1", "TRUE", "T", "YES", "ON"})


class TraceError(ValueError):
    pass


def write_trace(path: str | Path, rows: Iterable[tuple[int, int, Iterable[str]]]) -> None:
    """Write ``(scan, time_ns, active step names)`` rows."""
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["scan", "time_ns", "active"])
        for scan, time_ns, active in rows:
            w.writerow([scan, time_ns, " ".join(active)])


def active_at(path: str | Path, steps: Iterable[str], scan: int | None = None,
              pou: str | None = None) -> set[str]:
    """The active steps (upper case) at ``scan`` among ``steps``."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise TraceError(f"{path}: the trace has no rows")
    header = {h.strip().upper(): h for h in rows[0]}
    if scan is None:
        row = rows[-1]
    elif "SCAN" in header:
        row = next((r for r in rows if r[header["SCAN"]].strip() == str(scan)), None)
        if row is None:
            raise TraceError(f"{path}: no row for scan {scan}")
    elif 1 <= scan <= len(rows):
        row = rows[scan - 1]
    else:
        raise TraceError(f"{path}: scan {scan} is outside rows 1..{len(rows)}")
    wanted = {s.upper() for s in steps}
    if "ACTIVE" in header:
        return {s.upper() for s in row[header["ACTIVE"]].split()} & wanted
    found = set()
    prefix = (pou.upper() + ".") if pou else ""
    for up, original in header.items():
        if not up.endswith(".X"):
            continue
        name = up[:-2].rsplit(".", 1)[-1]
        if name in wanted and (not prefix or up.startswith(prefix) or up.count(".") == 1):
            if row[original].strip().upper() in TRUE_TEXTS:
                found.add(name)
    if not found and not any(h.endswith(".X") for h in header):
        raise TraceError(f"{path}: no 'active' column and no STEP.X columns")
    return found
