"""What a chart picture shows, taken from the AST: steps, transitions and their texts.

The picture is drawn from the parsed ``Sfc`` node, not from semantics, so that ``stvm chart``
can draw a chart that does not type-check yet (a user fixing a chart wants to see it). Texts are
printed by the canonical ST printer, so a condition reads as ``stvm fmt`` would write it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from stvm.syntax import nodes as n
from stvm.syntax.printer import Printer, expr

#: Longest condition text drawn beside a transition; longer ones end in an ellipsis.
MAX_LABEL = 48


@dataclass(frozen=True, slots=True)
class StepNode:
    name: str
    initial: bool
    actions: tuple[str, ...]  # "N Valve", "L T#2s Pump", "S Fill | Full", in source order


@dataclass(frozen=True, slots=True)
class TransitionNode:
    index: int  # source order among the chart's transitions
    name: str | None
    sources: tuple[str, ...]  # step names as written in the STEP declarations
    targets: tuple[str, ...]
    condition: str
    priority: str | None

    @property
    def label(self) -> str:
        head = f"{self.name}: " if self.name else ""
        prio = f"[{self.priority}] " if self.priority is not None else ""
        return prio + head + self.condition


@dataclass(frozen=True, slots=True)
class ChartGraph:
    """``steps`` in declaration order; ``undeclared`` names steps used by transitions but never
    declared (drawn dashed, so the picture shows the mistake semantics reports)."""

    pou: str
    steps: tuple[StepNode, ...]
    transitions: tuple[TransitionNode, ...]
    undeclared: tuple[str, ...] = field(default=())

    def step(self, name: str) -> StepNode | None:
        up = name.upper()
        return next((s for s in self.steps if s.name.upper() == up), None)


def shorten(text: str, limit: int = MAX_LABEL) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "\u2026"


def _assoc_text(a: n.ActionAssoc) -> str:
    """The action block's fields in one line: qualifier (and time), action name, and the
    indicator variables after a bar, as the block's third field (``N Fill | Full``)."""
    parts = [a.qualifier or "N"]
    if a.duration is not None:
        parts.append(expr(a.duration))
    text = " ".join(parts + [a.action])
    return text + " | " + ", ".join(a.indicators) if a.indicators else text


def _condition_text(t: n.Transition) -> str:
    if t.condition is not None:
        return shorten(expr(t.condition))
    printer = Printer()
    printer.stmts(0, t.body)
    return shorten(" ".join(line.strip() for line in printer.lines))


def graph_of(pou: str, sfc: n.Sfc) -> ChartGraph:
    """The picture's content for one POU's chart."""
    steps = tuple(StepNode(s.name.name, s.initial, tuple(_assoc_text(a) for a in s.actions))
                  for s in sfc.steps)
    declared = {s.name.upper(): s.name for s in steps}
    undeclared: dict[str, str] = {}

    def spell(ident: n.Ident) -> str:
        up = ident.name.upper()
        if up not in declared:
            undeclared.setdefault(up, ident.name)
            return undeclared[up]
        return declared[up]

    transitions = tuple(
        TransitionNode(i, t.name.name if t.name else None, tuple(spell(s) for s in t.from_steps),
                       tuple(spell(s) for s in t.to_steps), _condition_text(t),
                       expr(t.priority) if t.priority is not None else None)
        for i, t in enumerate(sfc.transitions))
    return ChartGraph(pou, steps, transitions, tuple(undeclared.values()))


def charts_in(unit: n.CompilationUnit) -> dict[str, tuple[str, n.Sfc]]:
    """POUs with a chart, by upper-case name: (name as written, Sfc node)."""
    found = {}
    for element in unit.elements:
        sfc = getattr(element, "sfc", None)
        if isinstance(element, (n.Program, n.FunctionBlock)) and sfc is not None:
            found[element.name.name.upper()] = (element.name.name, sfc)
    return found
