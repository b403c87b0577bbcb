"""S5010 (--strict): edition-3 features matiec lacks: REF_TO and ``^``, CONTINUE,
AND_THEN / OR_ELSE, the long date and time types (LTIME, LDATE, LTOD, LDT).

## Passes
    IF a AND b THEN ... END_IF;
## Fails
    IF a AND_THEN b THEN ... END_IF;
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n

_LONG = {"LTIME", "LDATE", "LTOD", "LDT", "LTIME_OF_DAY", "LDATE_AND_TIME"}


def check(ctx: RuleContext) -> None:
    for node in ctx.all_nodes:
        what = None
        if isinstance(node, n.RefType):
            what = "REF_TO"
        elif isinstance(node, n.Deref):
            what = "dereference '^'"
        elif isinstance(node, n.Continue):
            what = "CONTINUE"
        elif isinstance(node, n.Binary) and node.op in ("AND_THEN", "OR_ELSE"):
            what = node.op
        elif isinstance(node, n.NamedType) and node.name.upper() in _LONG:
            what = node.name.upper()
        elif isinstance(node, (n.DurationLiteral, n.DateLiteral, n.TimeOfDayLiteral,
                               n.DateTimeLiteral)) and node.type_name.upper() in _LONG:
            what = node.type_name.upper()
        if what is not None:
            ctx.report(codes.PORT_EDITION3_FEATURE, node.span,
                       f"{what} is an edition-3 feature that matiec does not accept")
