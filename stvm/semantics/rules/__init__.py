"""Read-only checks over the resolved program, one per module (``rule_<what>.py``).

Each module exports ``check(ctx: RuleContext) -> None`` and opens with a passing and a failing
ST snippet. ``stvm.semantics.analyze`` lists them explicitly and in order.
"""
