"""A one-line progress bar on stderr; silent when stderr is not a terminal (CI logs, pipes)."""

from __future__ import annotations

import sys
from typing import TextIO


class Progress:
    """``update(fraction, text)`` redraws at most once per percent; ``close()`` ends the line."""

    def __init__(self, stream: TextIO | None = None, width: int = 30,
                 enabled: bool | None = None) -> None:
        self.stream = stream or sys.stderr
        self.width = width
        isatty = getattr(self.stream, "isatty", None)
        self.enabled = bool(isatty and isatty()) if enabled is None else enabled
        self._last = -1

    def update(self, fraction: float, text: str = "") -> None:
        if not self.enabled:
            return
        pct = int(max(0.0, min(1.0, fraction)) * 100)
        if pct == self._last:
            return
        self._last = pct
        filled = pct * self.width // 100
        bar = "#" * filled + "-" * (self.width - filled)
        self.stream.write(f"\r[{bar}] {pct:3d}% {text}")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled and self._last >= 0:
            self.stream.write("\n")
            self.stream.flush()
