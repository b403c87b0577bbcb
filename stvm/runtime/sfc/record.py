"""Recording which steps are active after every scan, for ``stvm chart --trace``.

A :class:`StepRecorder` is a PLC I/O hook (``plc.add_io``): its ``on_outputs`` runs after the
tasks of every scan, so each row is the situation a scan left behind. ``to_csv`` writes the
``scan,time_ns,active`` format that :func:`stvm.chart.active_at` reads.
"""

from __future__ import annotations

import os
from typing import Any


class StepRecorder:
    def __init__(self, plc: Any, instance: str) -> None:
        self.instance = instance
        self.chart = plc.sfc(instance)
        self.rows: list[tuple[int, int, tuple[str, ...]]] = []

    def on_inputs(self, plc: Any) -> None:
        return None

    def on_outputs(self, plc: Any, dt_ns: int) -> None:
        self.rows.append((len(self.rows) + 1, self.chart.now, self.chart.active_steps))

    def to_csv(self, path: str | os.PathLike[str]) -> None:
        from stvm.chart.trace import write_trace

        write_trace(path, self.rows)
