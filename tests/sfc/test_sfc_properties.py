"""Property: on any well-formed chart, the active steps always fit the chart's structure.

Charts are generated from a block grammar (step, sequence, selective branch, parallel branch,
loop), each block with one entry and one exit step, closed into a cycle. Conditions are drawn
at random every time they are evaluated. After every scan the marking of each block must be
"empty" or "valid":

- a step is valid when active;
- a sequence or selective block is valid when exactly one of its parts is valid and the others
  are empty (so no step of a selective branch is ever active beside a sibling branch);
- a parallel block is valid when its divergence step alone, its convergence step alone, or all
  its branches (and neither of the two) are valid;
- and every transition that cleared had all its source steps active at the start of the scan
  (a convergence fires only when all its inputs are active).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stvm.runtime.sfc import ChartDef, ChartRuntime, StepDef, TransitionDef


@dataclass
class Block:
    kind: str  # "step", "seq", "sel", "par", "loop"
    parts: list = field(default_factory=list)  # child blocks (branches for sel/par)
    step: int = -1  # for "step"
    entry: int = -1
    exit: int = -1
    div: int = -1  # divergence and convergence steps of sel/par
    conv: int = -1


def _compound(children: st.SearchStrategy) -> st.SearchStrategy:
    branches = st.lists(children, min_size=2, max_size=3)
    return st.one_of(st.tuples(st.just("seq"), branches), st.tuples(st.just("sel"), branches),
                     st.tuples(st.just("par"), branches), st.tuples(st.just("loop"), children))


# bounded in size so that examples stay small and fast even on a loaded CI machine
blocks = st.recursive(st.just(("step",)), _compound, max_leaves=10)


class Builder:
    def __init__(self, rng: random.Random, priorities: bool) -> None:
        self.rng = rng
        self.priorities = priorities
        self.steps: list[str] = []
        self.transitions: list[tuple[tuple[int, ...], tuple[int, ...], int | None]] = []

    def step(self) -> int:
        self.steps.append(f"S{len(self.steps)}")
        return len(self.steps) - 1

    def link(self, sources, targets) -> None:
        prio = self.rng.randrange(3) if self.priorities and self.rng.random() < 0.5 else None
        self.transitions.append((tuple(sources), tuple(targets), prio))

    def build(self, spec) -> Block:
        kind = spec[0]
        if kind == "step":
            s = self.step()
            return Block("step", step=s, entry=s, exit=s)
        if kind == "seq":
            parts = [self.build(p) for p in spec[1]]
            for a, b in zip(parts, parts[1:], strict=False):
                self.link([a.exit], [b.entry])
            return Block("seq", parts, entry=parts[0].entry, exit=parts[-1].exit)
        if kind == "loop":
            body = self.build(spec[1])
            self.link([body.exit], [body.entry])
            return Block("loop", [body], entry=body.entry, exit=body.exit)
        div = self.step()
        branches = [self.build(p) for p in spec[1]]
        conv = self.step()
        if kind == "sel":
            for b in branches:
                self.link([div], [b.entry])
                self.link([b.exit], [conv])
        else:
            self.link([div], [b.entry for b in branches])
            self.link([b.exit for b in branches], [conv])
        return Block(kind, branches, entry=div, exit=conv, div=div, conv=conv)


def marking(block: Block, active: list[bool]) -> str:
    """"empty", "valid" or "invalid"."""
    if block.kind == "step":
        return "valid" if active[block.step] else "empty"
    if block.kind == "loop":
        return marking(block.parts[0], active)
    if block.kind == "seq":
        return exactly_one([marking(p, active) for p in block.parts])
    ends = [marking_of_step(block.div, active), marking_of_step(block.conv, active)]
    inner = [marking(p, active) for p in block.parts]
    if block.kind == "sel":
        return exactly_one(ends + inner)
    if "invalid" in inner:
        return "invalid"
    if all(m == "valid" for m in inner):
        return "valid" if ends == ["empty", "empty"] else "invalid"
    if all(m == "empty" for m in inner):
        return exactly_one(ends) if "valid" in ends else "empty"
    return "invalid"


def marking_of_step(step: int, active: list[bool]) -> str:
    return "valid" if active[step] else "empty"


def exactly_one(states: list[str]) -> str:
    if "invalid" in states:
        return "invalid"
    valid = states.count("valid")
    return "valid" if valid == 1 else "empty" if valid == 0 else "invalid"


@settings(max_examples=100, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(spec=st.tuples(st.just("seq"), st.lists(blocks, min_size=1, max_size=4)),
       seed=st.integers(0, 2**32 - 1), bias=st.floats(0.1, 0.9), priorities=st.booleans())
def test_chart_when_random_well_formed_then_active_steps_fit_structure(
        spec, seed: int, bias: float, priorities: bool) -> None:
    rng = random.Random(seed)
    b = Builder(rng, priorities)
    top = b.build(spec)
    b.link([top.exit], [top.entry])  # close the cycle
    initial = top.entry
    transitions = tuple(
        TransitionDef(tuple(b.steps[s] for s in src), tuple(b.steps[s] for s in dst),
                      lambda: rng.random() < bias, prio)
        for src, dst, prio in b.transitions)
    chart = ChartRuntime(ChartDef("random", tuple(StepDef(n, i == initial)
                                                 for i, n in enumerate(b.steps)), transitions))
    sources = [src for src, _dst, _p in b.transitions]
    for k in range(60):
        before = list(chart.active)
        chart.scan(k * 10)
        assert marking(top, chart.active) == "valid", (k, chart.active_steps)
        for i in chart.fired:
            assert all(before[s] for s in sources[i]), f"transition {i} fired without its sources"
        moved = {s for i in chart.fired for s in sources[i]}
        assert len(moved) == sum(len(sources[i]) for i in chart.fired), "a step cleared twice"
