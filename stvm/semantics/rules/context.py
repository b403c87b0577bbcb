"""What every rule receives: the program, the options, the diagnostics list, and the POU bodies
already flattened into node lists (walked once, shared by all rules)."""

from __future__ import annotations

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


def build_context(program: CheckedProgram, tables: Tables, options: AnalysisOptions,
                  diags: list[Diagnostic]) -> RuleContext:
    ctx = RuleContext(program, tables, options, diags)
    for unit in program.units:
        ctx.all_nodes.extend(n.walk(unit))
    for pou in program.pous.values():
        ctx.pou_nodes[pou.key] = list(n.walk(pou.node))
    return ctx
