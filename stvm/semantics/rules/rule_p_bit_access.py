"""S5006 (--strict): bit access ``w.3``.

## Passes
    b := (w AND 16#0008) <> 0;
## Fails
    b := w.3;
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n


def check(ctx: RuleContext) -> None:
    for node in ctx.all_nodes:
        bit = node.bit if isinstance(node, n.BitAccess) else (
            int(node.member) if isinstance(node, n.Member) and node.member.isdigit() else None)
        if bit is not None:
            ctx.report(codes.PORT_BIT_ACCESS, node.span, f"bit access .{bit} is not portable",
                       hint=f"use (x AND SHL(1, {bit})) <> 0 to read, AND/OR masks to write")
