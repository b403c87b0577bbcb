"""The closed-loop trace: one row per PLC scan, columns as numpy arrays, CSV export.

Columns (units in the name where they have one):
``t_s``; true joint angles ``q1_deg..q3_deg`` (plant); the PLC's readings ``plc1_deg..plc3_deg``
(Z_ACT1..3, joint 3 as |theta3|) and integer words ``act1..act3`` / setpoints ``dis1..dis3``;
the REAL setpoints ``sp1_deg..sp3_deg`` (Z_DIS1..3); one column per bound discrete output named
after its PLC address; ``ao_counts`` (the proportional valve word); ``step`` (active state of the
graph, -1 for none); ``phase``, ``status``, ``fault`` (HMI words); ``gripper`` (plant: closed);
``tool_x_cm``, ``tool_y_cm``, ``tool_z_cm`` (true tool point, HMI frame).
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import numpy as np


class Trace:
    """Append-only rows; ``columns`` fixed at construction."""

    def __init__(self, columns: Sequence[str]) -> None:
        self.columns = tuple(columns)
        self._rows: list[tuple[float, ...]] = []
        self._arrays: dict[str, np.ndarray] | None = None

    def append(self, row: Sequence[float]) -> None:
        self._rows.append(tuple(row))
        self._arrays = None

    def __len__(self) -> int:
        return len(self._rows)

    def __getitem__(self, column: str) -> np.ndarray:
        if self._arrays is None:
            data = np.array(self._rows, dtype=float).reshape(len(self._rows), len(self.columns))
            self._arrays = {c: data[:, i] for i, c in enumerate(self.columns)}
        return self._arrays[column]

    def rows(self) -> list[tuple[float, ...]]:
        return list(self._rows)

    def write_csv(self, path: str | Path) -> None:
        """Comma-separated, one header line; integers written without a decimal point."""
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(self.columns)
            for row in self._rows:
                w.writerow([int(v) if float(v).is_integer() and abs(v) < 1e15 else repr(float(v))
                            for v in row])
