"""Tasks and the virtual clock: which program instances run at which tick.

IEC 61131-3 tasks are periodic (``INTERVAL := T#150ms``) or event-driven (``SINGLE := trigger``:
run once on each rising edge of a BOOL). The clock ticks at the greatest common divisor of all
intervals, so every periodic task is due exactly at multiples of its interval; a SINGLE task's
trigger is sampled at every tick. Tasks due at the same tick run in priority order (0 is the
highest, as in the standard), ties in declaration order; within a task, program instances run in
the order they were declared.

Sources without a CONFIGURATION get one periodic task, ``DEFAULT``, running every PROGRAM in
declaration order (DESIGN.md: "a file without a configuration runs its single PROGRAM").
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

DEFAULT_CYCLE_NS = 10_000_000  # T#10ms when the sources have no CONFIGURATION


@dataclass(slots=True)
class Task:
    name: str
    interval_ns: int | None  # None: an event (SINGLE) task
    priority: int
    order: int
    programs: list[tuple[str, Any]] = field(default_factory=list)  # (instance name, instance)
    single: Callable[[], bool] | None = None
    last_trigger: bool = False

    def due(self, now_ns: int) -> bool:
        if self.interval_ns is not None:
            return now_ns % self.interval_ns == 0
        if self.single is None:
            return False
        value = bool(self.single())
        fire = value and not self.last_trigger
        self.last_trigger = value
        return fire


def tick_of(tasks: list[Task], fallback_ns: int) -> int:
    """The virtual clock's tick: the gcd of every periodic interval (``fallback_ns`` if none)."""
    intervals = [t.interval_ns for t in tasks if t.interval_ns]
    if not intervals:
        return fallback_ns
    return math.gcd(*intervals)


def run_order(tasks: list[Task]) -> list[Task]:
    return sorted(tasks, key=lambda t: (t.priority, t.order))
