"""The SFC engine: one :class:`ChartRuntime` per chart instance, advanced by ``scan(now_ns)``.

Order of one scan (DESIGN.md section 7, the order matiec and Beremiz generate):

1. **Reset requests.** ``SFCInit`` TRUE holds the chart in its initial situation (all steps off,
   every action's stored flags and timers cleared, BOOL actions written FALSE, the initial step
   active but not executed) and the scan ends there. ``SFCReset`` TRUE, or :meth:`reset` from
   Python, does the same and then carries on as the chart's first scan.
2. **Transitions** are tested against the step states at the *start* of the scan. A transition
   is enabled when all its source steps are active; its condition is evaluated only then.
   Transitions are tried in priority order (explicit PRIORITY, smaller first, then source order);
   a transition whose source step was already claimed by an earlier clearable transition counts
   as FALSE, so a selective divergence clears only its highest-priority branch.
3. **Clearing** is simultaneous: the sources of every clearable transition are deactivated, then
   all their targets are activated (``step.T`` restarts at 0). Each step is thus passed by at
   most one transition per scan, and each branch moves at most one step per scan. A step that is
   both left and re-entered in the same scan stays active and counts as activated again.
4. **Action control** runs with the *new* step states (:mod:`.control`), so a newly active
   step's N action runs in the very scan that activated it; then action bodies run and BOOL
   actions are written, in the order the actions are declared.

The first scan after a cold start or a reset is the initial step's activation scan: step 2 and
3 are skipped, so the initial step's actions run once (its P action fires) before any of its
transitions is tested, as for every other step.

CODESYS orders a cycle the other way round (actions of the current steps first, then the
transition check), so there a new step's actions run one scan later, and an action body is
called one extra time, with its Q FALSE, in the scan after it becomes inactive. stvm makes no
such final call; write outputs through BOOL actions (or an N/P0 pair) so they follow the steps.
"""

from __future__ import annotations

from collections.abc import Iterable

from stvm.runtime.sfc.control import ActionInputs, ActionState, StepView, update
from stvm.runtime.sfc.model import ChartDef, ResolvedChart


class ChartRuntime:
    """The state of one chart instance.

    Readable from Python (``plc.sfc("Main")`` returns this object) and from generated code:
    ``active_steps``, :meth:`x` / :meth:`t` by step index (``step.X`` / ``step.T``), :meth:`is_active`
    and :meth:`elapsed` by name, :meth:`action_q`, ``fired`` (transitions cleared in the last
    scan) and ``scans``.
    """

    def __init__(self, chart: ChartDef | ResolvedChart) -> None:
        resolved = chart if isinstance(chart, ResolvedChart) else chart.resolve()
        self.chart = resolved
        self.definition = resolved.definition
        self.name = resolved.definition.name
        self.step_names: tuple[str, ...] = tuple(s.name for s in resolved.definition.steps)
        self.action_names: tuple[str, ...] = tuple(a.name for a in resolved.definition.actions)
        n = len(self.step_names)
        self.active: list[bool] = [False] * n
        self._since: list[int] = [0] * n  # activation time of each step
        self._frozen: list[int] = [0] * n  # step.T kept after deactivation
        self._actions = [ActionState() for _ in resolved.definition.actions]
        self._by_action: list[list[tuple[int, str, object]]] = [[] for _ in self._actions]
        for a in resolved.associations:
            self._by_action[a.action].append((a.step, a.qualifier, a.duration))
        self.now = 0
        self.scans = 0
        self.fired: tuple[int, ...] = ()
        self._initialising = True
        self.active[resolved.initial] = True

    # ------------------------------------------------------------------ reading
    @property
    def active_steps(self) -> tuple[str, ...]:
        """The active steps' names as declared, in declaration order."""
        return tuple(name for name, on in zip(self.step_names, self.active, strict=True) if on)

    @property
    def fired_names(self) -> tuple[str, ...]:
        """The transitions cleared in the last scan (their name, or ``#i`` for unnamed ones)."""
        defs = self.definition.transitions
        return tuple(defs[i].name or f"#{i}" for i in self.fired)

    def index(self, step: str) -> int:
        return self.chart.step_index[step.upper()]

    def x(self, step: int) -> bool:
        """``step.X`` of the step with this index."""
        return self.active[step]

    def t(self, step: int) -> int:
        """``step.T`` in ns: time since activation while active, the last value once inactive."""
        if self.active[step]:
            return self.now - self._since[step]
        return self._frozen[step]

    def is_active(self, step: str) -> bool:
        return self.active[self.index(step)]

    def elapsed(self, step: str) -> int:
        return self.t(self.index(step))

    def action_q(self, action: str) -> bool:
        """The action control output Q of the last scan."""
        return self._actions[self.chart.action_index[action.upper()]].q

    # ------------------------------------------------------------------ control
    def reset(self) -> None:
        """Return to the initial situation; the next scan is the initial step's activation
        scan (what ``SFCReset`` does from ST, and what a cold start does)."""
        self._to_initial_situation()

    def scan(self, now: int) -> None:
        """Advance the chart by one scan at time ``now`` (ns on the PLC's scan clock)."""
        self.now = now
        self.scans += 1
        d = self.definition
        if d.init_flag is not None and d.init_flag():
            self._to_initial_situation()
            self.fired = ()
            return
        if d.reset_flag is not None and d.reset_flag():
            self._to_initial_situation()
        before = list(self.active)
        reentered: set[int] = set()
        if self._initialising:
            self._initialising = False
            initial = self.chart.initial
            self._since[initial] = now
            before[initial] = False  # so that it counts as activated in this scan
            self.fired = ()
        else:
            self.fired = self._clear(now, reentered)
        self._control(before, reentered, now)

    # ------------------------------------------------------------------ internals
    def _to_initial_situation(self) -> None:
        for i, on in enumerate(self.active):
            if on:
                self._frozen[i] = self.now - self._since[i]
            self.active[i] = False
        self.active[self.chart.initial] = True
        self._since[self.chart.initial] = self.now
        self._initialising = True
        for state, action in zip(self._actions, self.definition.actions, strict=True):
            state.clear()
            if action.setter is not None:
                action.setter(False)

    def _clear(self, now: int, reentered: set[int]) -> tuple[int, ...]:
        active = self.active
        claimed: set[int] = set()
        firing = []
        for tr in self.chart.order:
            if not all(active[s] for s in tr.sources):
                continue
            if claimed.intersection(tr.sources):
                continue  # a higher-priority sibling already clears this step
            if tr.condition():
                claimed.update(tr.sources)
                firing.append(tr)
        if not firing:
            return ()
        for tr in firing:
            for s in tr.sources:
                active[s] = False
                self._frozen[s] = now - self._since[s]
        for tr in firing:
            for s in tr.targets:
                if s in claimed or active[s]:
                    reentered.add(s)
                active[s] = True
                self._since[s] = now
        return tuple(sorted(tr.index for tr in firing))

    def _control(self, before: list[bool], reentered: set[int], now: int) -> None:
        views = [StepView(on, on and (not was or i in reentered), was and not on, self.t(i))
                 for i, (on, was) in enumerate(zip(self.active, before, strict=True))]
        for state, action, assocs in zip(self._actions, self.definition.actions, self._by_action,
                                         strict=True):
            inputs = ActionInputs()
            for step, qualifier, duration in assocs:
                inputs.add(qualifier, duration, views[step])  # type: ignore[arg-type]
            q = update(state, inputs, now)
            if action.body is not None and q:
                action.body()
            if action.setter is not None:
                action.setter(q)


def run_table(chart: ChartRuntime, times: Iterable[int]) -> list[tuple[str, ...]]:
    """Scan at each time and return the active steps after each scan (a trace for tests and
    for ``stvm chart --trace``)."""
    rows = []
    for now in times:
        chart.scan(now)
        rows.append(chart.active_steps)
    return rows
