"""Helpers for the SFC tests: charts written as short Python, driven by named input flags."""

from __future__ import annotations

from stvm.runtime.sfc import ActionDef, Association, ChartDef, ChartRuntime, StepDef, TransitionDef

MS = 1_000_000  # ns per ms
SCAN = 150 * MS  # the seed's task period


class Inputs(dict):
    """Named BOOL inputs a test flips between scans; ``cond("a & b")`` reads them."""

    def cond(self, *names: str):
        def read() -> bool:
            return all(self.get(n, False) for n in names)
        return read


class Outputs(dict):
    """BOOL action variables and counters of action body executions."""

    def setter(self, name: str):
        def write(value: bool) -> None:
            self[name] = value
        return write

    def counter(self, name: str):
        def body() -> None:
            self[name] = self.get(name, 0) + 1
        return body


def chart(steps: str, transitions, actions=(), associations=(), **flags) -> ChartRuntime:
    """``steps``: space-separated names, the first is the initial step."""
    names = steps.split()
    return ChartRuntime(ChartDef(
        "test", tuple(StepDef(n, i == 0) for i, n in enumerate(names)),
        tuple(transitions), tuple(actions), tuple(associations), **flags))


def tr(sources: str, targets: str, condition, priority=None, name=None) -> TransitionDef:
    return TransitionDef(tuple(sources.split()), tuple(targets.split()), condition, priority, name)


def bool_action(name: str, out: Outputs) -> ActionDef:
    return ActionDef(name, setter=out.setter(name))


def body_action(name: str, out: Outputs) -> ActionDef:
    return ActionDef(name, body=out.counter(name))


def assoc(step: str, action: str, qualifier: str = "N", duration=None) -> Association:
    return Association(step, action, qualifier, duration)


def scans(c: ChartRuntime, n: int, start: int = 0, period: int = SCAN) -> list[int]:
    """Run n scans; return the times used."""
    times = [start + k * period for k in range(n)]
    for t in times:
        c.scan(t)
    return times
