"""S4017: a FUNCTION with a result type whose body never assigns its name (a warning: it
returns the type's default value).

## Passes
    FUNCTION Twice : INT VAR_INPUT x : INT; END_VAR Twice := 2 * x; END_FUNCTION
## Fails
    FUNCTION Twice : INT VAR_INPUT x : INT; END_VAR x := 2 * x; END_FUNCTION
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n


def check(ctx: RuleContext) -> None:
    for pou in ctx.pous():
        if pou.kind != "FUNCTION" or pou.result is None:
            continue
        result = pou.result
        assigned = False
        for node in ctx.pou_nodes[pou.key]:
            if isinstance(node, n.Assign) and ctx.program.symbol.get(
                    id(_root(node.target))) is result:
                assigned = True
                break
            if isinstance(node, n.OutputArg) and ctx.program.symbol.get(
                    id(_root(node.target))) is result:
                assigned = True
                break
        if not assigned:
            ctx.report(codes.RESULT_NOT_ASSIGNED, pou.node.name.span,
                       f"function {pou.name} never assigns its result",
                       hint=f"assign it: {pou.name} := ...;")


def _root(e: n.Expr) -> n.Expr:
    while isinstance(e, (n.Index, n.Member, n.BitAccess)):
        e = e.base
    return e
