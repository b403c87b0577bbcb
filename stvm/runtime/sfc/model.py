"""The data a chart is made of: steps, transitions, actions and their associations.

A :class:`ChartDef` is plain data plus callables, so the same engine runs a chart compiled from
textual SFC (``stvm.codegen.sfc`` builds one per POU) and a chart written by hand in Python (the
tests do that). Names are given as strings and compared case-insensitively, as IEC names are;
:meth:`ChartDef.resolve` turns them into indices once, when a :class:`ChartRuntime` is built, so
the per-scan loop works on lists of integers.

A definition that breaks the chart's structural rules (no or two initial steps, a transition to
an unknown step, a timed qualifier without its time) raises :class:`ChartError`; for ST sources
``stvm.semantics`` reports the same problems as diagnostics before a chart is ever built.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

#: Every action qualifier of IEC 61131-3 (3rd ed. Table 56), in the standard's order.
QUALIFIERS: tuple[str, ...] = ("N", "R", "S", "L", "D", "P", "SD", "DS", "SL", "P1", "P0")
#: Qualifiers that need a time argument (``A(L, T#2s)``).
TIMED_QUALIFIERS: frozenset[str] = frozenset({"L", "D", "SD", "DS", "SL"})

Duration = int | Callable[[], int]
"""A qualifier's time in integer nanoseconds, or a callable read each scan (``A(L, t_var)``)."""


class ChartError(ValueError):
    """A chart definition that the engine cannot run (a programming error, not a PLC fault)."""


@dataclass(frozen=True, slots=True)
class StepDef:
    name: str
    initial: bool = False


@dataclass(frozen=True, slots=True)
class TransitionDef:
    """``TRANSITION [name] [(PRIORITY := p)] FROM sources TO targets := condition``.

    ``condition`` is called only when the transition is enabled (all sources active at the start
    of the scan) and not pre-empted by a higher-priority sibling, so a condition with side
    effects (a transition body assigning its name) runs exactly when the standard evaluates it.
    ``priority``: None means "no PRIORITY written" (see :mod:`.engine` for the order).
    """

    sources: tuple[str, ...]
    targets: tuple[str, ...]
    condition: Callable[[], bool]
    priority: int | None = None
    name: str | None = None


@dataclass(frozen=True, slots=True)
class ActionDef:
    """An action: an ST body (``body``, called in every scan its action control output Q is
    TRUE) or a BOOL variable (``setter``, called with Q in every scan). Both may be given."""

    name: str
    body: Callable[[], None] | None = None
    setter: Callable[[bool], None] | None = None


@dataclass(frozen=True, slots=True)
class Association:
    """``step: action(qualifier[, duration][, indicator])``; qualifier None in the source means N.

    ``indicators`` names the association's indicator variables (IEC 61131-3 action block, third
    field): BOOLs that the *action* sets to signal completion, a time-out or an error. They are
    annotations: the engine never writes or reads them, and evolution does not depend on them;
    it keeps the names so that tools can list them (:attr:`ChartRuntime.indicators`).
    """

    step: str
    action: str
    qualifier: str = "N"
    duration: Duration | None = None
    indicators: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class ChartDef:
    """A whole chart. ``init_flag``/``reset_flag`` read the POU's ``SFCInit``/``SFCReset`` BOOLs
    (the CODESYS convention, see docs/sfc.md) at the start of every scan, when present.

    ``final_scan``: call an action's body once more, with its Q FALSE (and A TRUE), in the scan
    in which Q falls, as IEC 61131-3 3rd ed. and CODESYS do. Off by default: matiec makes no
    final call, and neither does stvm unless asked.
    """

    name: str
    steps: tuple[StepDef, ...]
    transitions: tuple[TransitionDef, ...] = ()
    actions: tuple[ActionDef, ...] = ()
    associations: tuple[Association, ...] = ()
    init_flag: Callable[[], bool] | None = None
    reset_flag: Callable[[], bool] | None = None
    final_scan: bool = False

    def resolve(self) -> ResolvedChart:
        """Check the structure and map every name to its index."""
        return _resolve(self)


@dataclass(frozen=True, slots=True)
class ResolvedTransition:
    index: int  # position in ChartDef.transitions (source order)
    sources: tuple[int, ...]
    targets: tuple[int, ...]
    condition: Callable[[], bool]
    priority: int | None
    name: str | None


@dataclass(frozen=True, slots=True)
class ResolvedAssociation:
    step: int
    action: int
    qualifier: str
    duration: Duration | None
    indicators: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class ResolvedChart:
    """Indices instead of names; ``order`` is the transitions in evaluation order."""

    definition: ChartDef
    step_index: dict[str, int]
    action_index: dict[str, int]
    initial: int
    transitions: tuple[ResolvedTransition, ...]
    order: tuple[ResolvedTransition, ...]
    associations: tuple[ResolvedAssociation, ...]


def evaluation_order(transitions: tuple[ResolvedTransition, ...]) -> tuple[ResolvedTransition, ...]:
    """Transitions with a PRIORITY first, smaller number first; then those without, all ties
    (and all unprioritised ones) in source order, which is the standard's left-to-right rule
    for a textual chart."""
    return tuple(sorted(
        transitions,
        key=lambda t: (0, t.priority, t.index) if t.priority is not None else (1, 0, t.index)))


def _index(names: list[str], what: str) -> dict[str, int]:
    table: dict[str, int] = {}
    for i, name in enumerate(names):
        key = name.upper()
        if key in table:
            raise ChartError(f"{what} {name!r} is defined twice")
        table[key] = i
    return table


def _lookup(table: dict[str, int], name: str, what: str, where: str) -> int:
    try:
        return table[name.upper()]
    except KeyError:
        raise ChartError(f"{where} refers to unknown {what} {name!r}") from None


def _resolve(chart: ChartDef) -> ResolvedChart:
    if not chart.steps:
        raise ChartError(f"chart {chart.name!r} has no steps")
    steps = _index([s.name for s in chart.steps], "step")
    actions = _index([a.name for a in chart.actions], "action")
    initial = [i for i, s in enumerate(chart.steps) if s.initial]
    if len(initial) != 1:
        raise ChartError(f"chart {chart.name!r} needs exactly one initial step, has {len(initial)}")
    transitions = []
    for i, t in enumerate(chart.transitions):
        where = f"transition {t.name or i}"
        if not t.sources or not t.targets:
            raise ChartError(f"{where} needs at least one source and one target step")
        sources = tuple(_lookup(steps, s, "step", where) for s in t.sources)
        targets = tuple(_lookup(steps, s, "step", where) for s in t.targets)
        if len(set(sources)) != len(sources) or len(set(targets)) != len(targets):
            raise ChartError(f"{where} names a step twice")
        transitions.append(ResolvedTransition(i, sources, targets, t.condition, t.priority, t.name))
    associations = []
    for a in chart.associations:
        where = f"association {a.step}: {a.action}({a.qualifier})"
        if a.qualifier not in QUALIFIERS:
            raise ChartError(f"{where}: unknown qualifier {a.qualifier!r}")
        if (a.qualifier in TIMED_QUALIFIERS) != (a.duration is not None):
            need = "needs" if a.qualifier in TIMED_QUALIFIERS else "takes no"
            raise ChartError(f"{where}: qualifier {a.qualifier} {need} time argument")
        associations.append(ResolvedAssociation(
            _lookup(steps, a.step, "step", where), _lookup(actions, a.action, "action", where),
            a.qualifier, a.duration, tuple(a.indicators)))
    resolved = tuple(transitions)
    return ResolvedChart(chart, steps, actions, initial[0], resolved,
                         evaluation_order(resolved), tuple(associations))
