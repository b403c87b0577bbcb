"""Forced variables held against the program: POU variants whose stores to them are dropped.

TwidoSuite's animation table forces a variable: the PLC holds the forced value, and what the
program writes to it is ignored, so every statement of the scan reads the forced value. stvm
gets that without a check in unforced code. When ``plc.force`` names an own variable of a
PROGRAM or FUNCTION_BLOCK instance, the engine asks this module for a *variant* of the instance's
class: a subclass with no slots of its own (so ``inst.__class__`` can be switched to it and
back) whose ``_body`` is generated again with the forced variables in ``Ctx.held``. There, an
assignment to a held variable still evaluates its value (a division by zero still faults, a
function call still runs) but stores nothing; an ``=>`` output into it is dropped; a FOR loop
over it counts in a temporary. Only the forced instance runs the variant; releasing the last
forced variable switches it back to the original class.

What a variant does not cover (the engine re-applies the forced value before and after the
tasks there, so those writes are visible only to the rest of the same scan): SFC action bodies
and BOOL actions of the instance's chart (the chart holds bound methods of the original class),
writes from outside the instance (a caller's FB input assignment, VAR_EXTERNAL writes to a
forced global, a located address written through another variable or directly), and members of
standard FBs (``Main.t.Q``), which the library writes.
"""

from __future__ import annotations

from typing import Any

from stvm.codegen import _all_addresses, _compile, _located_cacheable, _referenced
from stvm.codegen import pou as pg
from stvm.codegen.context import Ctx
from stvm.codegen.linemap import Emitter
from stvm.semantics import model as m


def variant_unit(prog: m.CheckedProgram, pou: m.PouInfo, held: frozenset[str],
                 bindings: dict[str, Any], *, loop_guard: bool = False) -> Any:
    """A GeneratedUnit defining ``_V = class <base>_held(_base)`` with the held ``_body``.

    Execute it in the PLC's namespace with ``_base`` bound to the original class."""
    em = Emitter(f"<stvm:{pou.name} (forced {', '.join(sorted(held))})>", pou.name)
    ctx = Ctx(prog, pou, em, bindings, _referenced(prog, pou))
    ctx.located_ok = _located_cacheable(prog, pou, _all_addresses(prog))
    ctx.loop_guard = loop_guard
    ctx.held = held
    em.line("class _V(_base):", pou.node.span)
    em.indent += 1
    em.line("__slots__ = ()")
    pg.emit_body_method(ctx, pou)
    em.indent -= 1
    return _compile(pou.name, em)
