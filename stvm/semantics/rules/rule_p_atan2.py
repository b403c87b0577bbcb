"""S5005 (--strict): ATAN2 is not in IEC 61131-3 edition 2 (matiec): write it in ST.

## Passes
    a := MyAtan2(y, x);      (* a FUNCTION of the project built on ATAN *)
## Fails
    a := ATAN2(y, x);
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics.model import StdFunction
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n


def check(ctx: RuleContext) -> None:
    for node in ctx.all_nodes:
        if isinstance(node, n.Call) and node.callee.upper() == "ATAN2":
            info = ctx.program.call.get(id(node))
            if info is None or isinstance(info.target, StdFunction):
                ctx.report(codes.PORT_ATAN2, node.span, "ATAN2 is not a portable function",
                           hint="write an ATAN2 FUNCTION in ST with ATAN and the quadrants")
