"""S5003 (--strict): implicit widening, which matiec rejects.

## Passes
    d := INT_TO_DINT(i);
## Fails
    d := i;          (* i : INT, d : DINT *)
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics import types as t
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n


def check(ctx: RuleContext) -> None:
    coerce = ctx.program.coerce
    types = ctx.program.expr_type
    for node in ctx.all_nodes:
        target = coerce.get(id(node))
        if target is None:
            continue
        src = t.base_of(types.get(id(node), t.ERROR))
        if isinstance(src, t.Elementary) and src != target and id(node) not in \
                ctx.program.constant:
            conv = t.conversion_name(src, target)
            span = node.span if isinstance(node, n.Node) else None
            ctx.report(codes.PORT_IMPLICIT_WIDENING, span,
                       f"{src} is widened implicitly to {target}",
                       hint=f"write {conv}(...)" if conv else None)
