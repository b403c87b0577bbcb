"""S5008 (--strict): a variable with the name of a POU (matiec rejects it).

## Passes
    VAR pid1 : PID; END_VAR
## Fails
    VAR pid : PID; END_VAR       (* FUNCTION_BLOCK PID exists *)
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics.rules.context import RuleContext


def check(ctx: RuleContext) -> None:
    pous = ctx.program.pous
    for sym in ctx.tables.by_ident.values():
        pou = pous.get(sym.key)
        if pou is not None and sym.ident is not None:
            ctx.report(codes.PORT_NAMED_LIKE_POU, sym.ident.span,
                       f"variable '{sym.name}' has the name of {pou.kind} {pou.name}",
                       hint="rename the variable")
