"""S5004 (--strict): arithmetic on bit strings (WORD, BYTE...), an extension of stvm.

## Passes
    w := w AND 16#00FF;
## Fails
    w := w + 1;          (* w : WORD *)
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics import types as t
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n

_ARITH = {"+", "-", "*", "/", "MOD"}


def check(ctx: RuleContext) -> None:
    types = ctx.program.expr_type
    for node in ctx.all_nodes:
        if isinstance(node, n.Binary) and node.op in _ARITH:
            typ = types.get(id(node))
            if isinstance(typ, t.Elementary) and typ.kind == "bits":
                ctx.report(codes.PORT_BITSTRING_ARITHMETIC, node.span,
                           f"arithmetic '{node.op}' on {typ}",
                           hint=f"convert first: {typ}_TO_UINT(...), or use a number type")
