"""S4002: a local variable that is declared and never used (a warning).

## Passes
    PROGRAM P VAR x : INT; END_VAR x := 1; END_PROGRAM
## Fails
    PROGRAM P VAR x, y : INT; END_VAR x := 1; END_PROGRAM      (* y is never used *)

Only VAR and VAR_TEMP of POUs count: inputs, outputs and in-outs are the interface, located
variables map I/O, and an FB instance may exist for its side effects only when it is called
(a call is a use).
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics import types as t
from stvm.semantics.model import ActionSymbol, VarSymbol
from stvm.semantics.rules.context import RuleContext


def check(ctx: RuleContext) -> None:
    used: set[int] = set(ctx.tables.used)
    for sym in ctx.program.symbol.values():
        if isinstance(sym, VarSymbol):
            used.add(id(sym))
    for pou in ctx.pous():
        if pou.sfc is not None:
            for a in pou.sfc.actions.values():
                if isinstance(a, ActionSymbol) and a.variable is not None:
                    used.add(id(a.variable))
        for sym in pou.variables.values():
            if sym.section not in ("VAR", "VAR_TEMP") or sym.location_node is not None:
                continue
            if isinstance(sym.type, t.ErrorT):
                continue  # its declaration already has an error
            if id(sym) not in used and sym.ident is not None:
                ctx.report(codes.UNUSED_VARIABLE, sym.ident.span,
                           f"variable '{sym.name}' of {pou.name} is never used",
                           hint="remove it, or use it")
