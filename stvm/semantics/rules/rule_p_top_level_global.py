"""S5009 (--strict): VAR_GLOBAL outside a CONFIGURATION (a CODESYS-style global list).

## Passes
    CONFIGURATION C VAR_GLOBAL g : INT; END_VAR ... END_CONFIGURATION
## Fails
    VAR_GLOBAL g : INT; END_VAR       (* at the top level of a file *)
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics.rules.context import RuleContext


def check(ctx: RuleContext) -> None:
    for block in ctx.tables.top_global_blocks:
        ctx.report(codes.PORT_TOP_LEVEL_GLOBAL, block.span,
                   f"{block.kind} outside a CONFIGURATION is not portable",
                   hint="move it into the CONFIGURATION and use VAR_EXTERNAL in the POUs")
