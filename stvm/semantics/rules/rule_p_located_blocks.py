"""S5001, S5002 (--strict): located variables in their own VAR blocks, none in an FB.

## Passes
    VAR start AT %MX57 : BOOL; END_VAR
    VAR count : INT; END_VAR
## Fails
    VAR start AT %MX57 : BOOL; count : INT; END_VAR     (* mixed: S5001 *)
    FUNCTION_BLOCK F VAR out AT %QX0.0 : BOOL; END_VAR END_FUNCTION_BLOCK   (* S5002 *)
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n


def _blocks(ctx: RuleContext):  # noqa: ANN202 - an iterator of (owner kind, block)
    for unit in ctx.program.units:
        for el in unit.elements:
            if isinstance(el, n.VarBlock):
                yield "global", el
            elif isinstance(el, (n.Function, n.FunctionBlock, n.Program)):
                for b in el.var_blocks:
                    yield type(el).__name__, b
            elif isinstance(el, n.Configuration):
                for b in el.var_blocks:
                    yield "configuration", b
                for r in el.resources:
                    for b in r.var_blocks:
                        yield "configuration", b


def check(ctx: RuleContext) -> None:
    for owner, block in _blocks(ctx):
        located = [d for d in block.decls if d.location is not None]
        if not located:
            continue
        if owner == "FunctionBlock":
            for d in located:
                ctx.report(codes.PORT_LOCATED_IN_FB, d.location.span,
                           "a FUNCTION_BLOCK may not hold located variables",
                           hint="declare it in the PROGRAM or configuration and pass it in")
        if len(located) != len(block.decls):
            ctx.report(codes.PORT_LOCATED_MIXED, located[0].span,
                       "located and unlocated variables share one VAR block",
                       hint="move the located variables to a VAR block of their own")
