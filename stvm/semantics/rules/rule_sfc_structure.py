"""S4023, S4025: a chart has exactly one initial step, and every step can be reached.

A transition with an unknown source step (S4022) still counts: the steps it leads to are
taken as reachable, so one misspelt name is reported once.

## Passes
    INITIAL_STEP Idle: END_STEP  STEP Run: END_STEP
    TRANSITION FROM Idle TO Run := go; END_TRANSITION
    TRANSITION FROM Run TO Idle := stop; END_TRANSITION
## Fails
    STEP Idle: END_STEP         (* no INITIAL_STEP: S4023 *)
    STEP Lost: END_STEP         (* no transition leads to it: S4025 warning *)
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.diagnostics.diagnostic import Label
from stvm.semantics.rules.context import RuleContext


def check(ctx: RuleContext) -> None:
    for pou in ctx.pous():
        info = pou.sfc
        if info is None:
            continue
        initials = [s for s in info.steps.values() if s.initial]
        if not initials:
            ctx.report(codes.SFC_INITIAL_STEP, info.node.span if info.node.span.line else
                       pou.node.name.span, f"the chart of {pou.name} has no INITIAL_STEP",
                       hint="mark the step the chart starts in as INITIAL_STEP")
            continue
        for extra in initials[1:]:
            ctx.report(codes.SFC_INITIAL_STEP, extra.node.name.span,
                       f"the chart of {pou.name} has more than one INITIAL_STEP",
                       labels=(Label(initials[0].node.name.span, "first initial step"),))
        succ: dict[int, list] = {}
        reached = {id(initials[0])}
        todo = [initials[0]]
        for tr in info.transitions:
            for src in tr.sources:
                succ.setdefault(id(src), []).extend(tr.targets)
            if len(tr.sources) < len(tr.node.from_steps):
                # a source step is unknown (S4022 said so): what the transition leads to is
                # not reported again as unreachable
                for nxt in tr.targets:
                    if id(nxt) not in reached:
                        reached.add(id(nxt))
                        todo.append(nxt)
        while todo:
            s = todo.pop()
            for nxt in succ.get(id(s), ()):
                if id(nxt) not in reached:
                    reached.add(id(nxt))
                    todo.append(nxt)
        for s in info.steps.values():
            if id(s) not in reached and not s.initial:
                ctx.report(codes.SFC_UNREACHABLE_STEP, s.node.name.span,
                           f"step '{s.name}' cannot be reached from initial step"
                           f" '{initials[0].name}'",
                           hint="add a transition to it, or remove it")
