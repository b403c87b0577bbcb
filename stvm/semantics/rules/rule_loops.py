"""S4016: EXIT or CONTINUE outside a FOR, WHILE or REPEAT loop.

## Passes
    WHILE TRUE DO IF done THEN EXIT; END_IF; END_WHILE;
## Fails
    IF done THEN EXIT; END_IF;       (* not inside a loop *)
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.semantics.rules.context import RuleContext
from stvm.syntax import nodes as n


def _walk(ctx: RuleContext, body: tuple[n.Stmt, ...], depth: int) -> None:
    for s in body:
        if isinstance(s, (n.Exit, n.Continue)) and depth == 0:
            word = "EXIT" if isinstance(s, n.Exit) else "CONTINUE"
            ctx.report(codes.JUMP_OUTSIDE_LOOP, s.span, f"{word} outside a loop",
                       hint="use RETURN to leave the POU, or IF to skip statements")
        elif isinstance(s, n.If):
            _walk(ctx, s.then_body, depth)
            for b in s.elsifs:
                _walk(ctx, b.body, depth)
            _walk(ctx, s.else_body or (), depth)
        elif isinstance(s, n.Case):
            for br in s.branches:
                _walk(ctx, br.body, depth)
            _walk(ctx, s.else_body or (), depth)
        elif isinstance(s, (n.For, n.While, n.Repeat)):
            _walk(ctx, s.body, depth + 1)


def check(ctx: RuleContext) -> None:
    for pou in ctx.pous():
        _walk(ctx, pou.node.body, 0)
        if pou.sfc is not None:
            for action in pou.sfc.node.actions:
                _walk(ctx, action.body, 0)
            for tr in pou.sfc.node.transitions:
                _walk(ctx, tr.body, 0)
