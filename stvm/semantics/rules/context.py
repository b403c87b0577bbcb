"""What every rule receives: the program, the options, the diagnostics list, and the POU bodies
already flattened into node lists (walked once, shared by all rules)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from stvm.diagnostics.diagnostic import Diagnostic, Label
from stvm.semantics.model import AnalysisOptions, CheckedProgram, PouInfo
from stvm.semantics.symbols import Tables
from stvm.syntax import nodes as n


@dataclass(eq=False, slots=True)
class RuleContext:
    program: CheckedProgram
    tables: Tables
    options: AnalysisOptions
    diags: list[Diagnostic]
    #: every node under each POU (declarations and bodies), parents before children
    pou_nodes: dict[str, list[n.Node]] = field(default_factory=dict)
    #: every node of every unit
    all_nodes: list[n.Node] = field(default_factory=list)

    def report(self, code: Any, span: Any, message: str, hint: str | None = None,
               labels: tuple[Label, ...] = ()) -> None:
        self.diags.append(Diagnostic(code, span, message, hint=hint, labels=labels))

    def pous(self) -> list[PouInfo]:
        return list(self.program.pous.values())


_FIELDS: dict[type, tuple[str, ...]] = {}
#: field values that are never nodes: skipped without an isinstance test
_LEAF_TYPES = frozenset({str, int, float, bool, type(None)})


def fast_walk(node: n.Node, out: list[n.Node]) -> list[n.Node]:
    """Append ``node`` and every node below it to ``out``, parents before children (the order
    of ``nodes.walk``), with the field names of each node class looked up once (in reverse,
    so children are pushed straight onto the stack)."""
    stack = [node]
    pop = stack.pop
    push = stack.append
    append = out.append
    fields_of = _FIELDS
    leaf = _LEAF_TYPES
    node_cls = n.Node
    while stack:
        cur = pop()
        append(cur)
        cls = type(cur)
        names = fields_of.get(cls)
        if names is None:
            names = fields_of[cls] = tuple(reversed(
                [f.name for f in dataclasses.fields(cur) if f.name != "span"]))
        for name in names:
            value = getattr(cur, name)
            vt = type(value)
            if vt in leaf:
                continue
            if vt is tuple:
                for v in reversed(value):
                    if type(v) not in leaf and isinstance(v, node_cls):
                        push(v)
            elif isinstance(value, node_cls):
                push(value)
    return out


def build_context(program: CheckedProgram, tables: Tables, options: AnalysisOptions,
                  diags: list[Diagnostic]) -> RuleContext:
    ctx = RuleContext(program, tables, options, diags)
    pou_ids = {id(p.node): p.key for p in program.pous.values()}
    for unit in program.units:
        ctx.all_nodes.append(unit)
        for el in unit.elements:
            nodes = fast_walk(el, [])
            key = pou_ids.get(id(el))
            if key is not None and key not in ctx.pou_nodes:
                ctx.pou_nodes[key] = nodes
            ctx.all_nodes.extend(nodes)
    return ctx
