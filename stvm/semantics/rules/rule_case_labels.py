"""S4014: CASE labels that repeat or overlap (the type and constness of labels are checked
while typing, S4013 and S2006).

## Passes
    CASE state OF 0: a(); 1..3: b(); 4, 5: c(); END_CASE;
## Fails
    CASE state OF 0..3: a(); 3: b(); END_CASE;     (* 3 is in both *)
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.diagnostics.diagnostic import Label
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n


def _bounds(ctx: RuleContext, label: n.CaseLabel) -> tuple[int, int] | None:
    const = ctx.program.constant
    if isinstance(label, n.Range):
        lo, hi = const.get(id(label.low)), const.get(id(label.high))
    else:
        lo = hi = const.get(id(label))
    if not isinstance(lo, int) or not isinstance(hi, int):
        return None
    return lo, hi


def check(ctx: RuleContext) -> None:
    for nodes in ctx.pou_nodes.values():
        for node in nodes:
            if not isinstance(node, n.Case):
                continue
            seen: list[tuple[int, int, n.Node]] = []
            for branch in node.branches:
                for label in branch.labels:
                    b = _bounds(ctx, label)
                    if b is None:
                        continue
                    lo, hi = b
                    if lo > hi:
                        ctx.report(codes.INVALID_BOUNDS, label.span,
                                   f"CASE range {lo}..{hi} is empty", hint=f"write {hi}..{lo}")
                        continue
                    for plo, phi, prev in seen:
                        if lo <= phi and plo <= hi:
                            what = (f"value {max(lo, plo)}" if min(hi, phi) == max(lo, plo)
                                    else f"values {max(lo, plo)}..{min(hi, phi)}")
                            ctx.report(codes.CASE_LABEL_OVERLAP, label.span,
                                       f"CASE label repeats {what}",
                                       labels=(Label(prev.span, "already covered here"),))
                            break
                    seen.append((lo, hi, label))
