"""The SFC engine: one :class:`ChartRuntime` per chart instance, advanced by ``scan(now_ns)``.

Order of one scan (DESIGN.md section 7, the order matiec and Beremiz generate):

1. **Reset requests.** ``SFCInit`` TRUE holds the chart in its initial situation (all steps off,
   every action's stored flags and timers cleared, BOOL actions written FALSE, the initial step
   active but not executed) and the scan ends there. ``SFCReset`` TRUE does the same reset and
   then treats it as a jump to the initial step: this scan is the initial step's activation scan
   (steps 2 and 3 are skipped, its P actions run), so the chart stays there while the flag is
   TRUE.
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

**The first scan** after a cold start, after :meth:`reset` from Python, or after ``SFCInit``
falls, starts from the initial situation, as in matiec (whose init code sets the initial step's
X before the first execution, with ``prev_state`` 0, and whose body copies X into ``prev_state``
before testing transitions): the initial step is active at the start of the scan, so its
transitions are tested in that scan; it is not *activated* then (its P actions do not run, its
``T`` counts from 0 in that scan), and its P0 actions run if it clears.

Cost: a scan tests only the transitions leaving active steps (a per-step list, in evaluation
order, built once) and evaluates only the actions that can be active: those associated with an
active step, the P0 actions of the steps just left, and the actions holding a stored flag or
whose Q or A was TRUE after the last scan. Every BOOL action is still written in every scan
(its variable is the action's Q, as matiec writes it), in declaration order, interleaved with the
bodies as before.

CODESYS orders a cycle the other way round (actions of the current steps first, then the
transition check), so there a new step's actions run one scan later, and an action body is
called one extra time, with its Q FALSE, in the scan after it becomes inactive. stvm makes no
such final call; write outputs through BOOL actions (or an N/P0 pair) so they follow the steps.
"""

from __future__ import annotations

from collections.abc import Iterable

from stvm.runtime.sfc.control import ActionState, Assoc, evaluate
from stvm.runtime.sfc.model import ChartDef, ResolvedChart, ResolvedTransition


class ChartRuntime:
    """The state of one chart instance.

    Readable from Python (``plc.sfc("Main")`` returns this object) and from generated code:
    ``active_steps``, :meth:`x` / :meth:`t` by step index (``step.X`` / ``step.T``), :meth:`q` /
    :meth:`a` by action index (``action.Q`` / ``action.A``), :meth:`is_active` and :meth:`elapsed`
    by step name, :meth:`action_q` / :meth:`action_a` by action name, ``indicators``, ``fired``
    (transitions cleared in the last scan) and ``scans``.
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
        by_action: list[list[Assoc]] = [[] for _ in self._actions]
        of_step: list[set[int]] = [set() for _ in range(n)]  # actions a step can make active
        p0_of_step: list[set[int]] = [set() for _ in range(n)]  # ... once it is deactivated
        for a in resolved.associations:
            by_action[a.action].append((a.step, a.qualifier, a.duration))
            (p0_of_step if a.qualifier == "P0" else of_step)[a.step].add(a.action)
        self._of_step = tuple(frozenset(s) for s in of_step)
        self._p0_of_step = tuple(frozenset(s) for s in p0_of_step)
        # one row per action, in declaration order: what a scan needs to control and run it
        self._rows = tuple(
            (i, tuple(by_action[i]), state, action.body, action.setter)
            for i, (state, action) in enumerate(zip(self._actions, resolved.definition.actions,
                                                    strict=True)))
        # the transitions leaving each step, in evaluation order (positions in chart.order)
        self._order: tuple[ResolvedTransition, ...] = resolved.order
        out: list[list[int]] = [[] for _ in range(n)]
        for pos, tr in enumerate(resolved.order):
            for s in tr.sources:
                out[s].append(pos)
        self._out = tuple(tuple(o) for o in out)
        self._on_steps: set[int] = set()  # the active steps, as indices
        self._stored: set[int] = set()  # actions holding a stored flag (S, SD, DS, SL)
        self._lit: set[int] = set()  # actions whose Q or A was TRUE after the last scan
        self.now = 0
        self.scans = 0
        self.fired: tuple[int, ...] = ()
        self._fresh = True  # the initial situation, not executed yet
        self._set_step(resolved.initial, True)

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

    def action_index(self, action: str) -> int:
        return self.chart.action_index[action.upper()]

    def q(self, action: int) -> bool:
        """``action.Q`` of the action with this index (position in ``ChartDef.actions``): its
        action control output after the last scan (the action is active)."""
        return self._actions[action].q

    def a(self, action: int) -> bool:
        """``action.A`` of the action with this index: Q, or the scan in which Q fell (the
        standard's final scan, in which its body is called once more if ``final_scan``)."""
        return self._actions[action].a

    def action_q(self, action: str) -> bool:
        """``action.Q`` by name (case-insensitive) after the last scan."""
        return self._actions[self.action_index(action)].q

    def action_a(self, action: str) -> bool:
        """``action.A`` by name (case-insensitive) after the last scan."""
        return self._actions[self.action_index(action)].a

    @property
    def indicators(self) -> tuple[tuple[str, str, str], ...]:
        """``(step, action, indicator variable)`` for every indicator of every association, in
        association order (names as given in the ChartDef). The action writes the variable;
        the engine only lists it."""
        return tuple((a.step, a.action, ind) for a in self.definition.associations
                     for ind in a.indicators)

    # ------------------------------------------------------------------ control
    def reset(self) -> None:
        """Return to the initial situation, as at a cold start: the initial step alone is
        active, every action is cleared, and the next scan tests the initial step's
        transitions (``SFCReset`` from ST differs: see :meth:`scan`)."""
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
        initial = self.chart.initial
        if d.reset_flag is not None and d.reset_flag():
            # a reset is a jump to the initial step: its activation scan, nothing tested
            self._to_initial_situation()
            self._fresh = False
            self._since[initial] = now
            self.fired = ()
            self._control((initial,), (), now)
            return
        if self._fresh:  # the initial situation: active since before this scan, T from now
            self._fresh = False
            self._since[initial] = now
        activated, deactivated = self._clear(now)
        self._control(activated, deactivated, now)

    # ------------------------------------------------------------------ internals
    def _set_step(self, step: int, on: bool) -> None:
        self.active[step] = on
        if on:
            self._on_steps.add(step)
        else:
            self._on_steps.discard(step)

    def _to_initial_situation(self) -> None:
        for i in self._on_steps:
            self._frozen[i] = self.now - self._since[i]
            self.active[i] = False
        self._on_steps.clear()
        self._set_step(self.chart.initial, True)
        self._since[self.chart.initial] = self.now
        self._fresh = True
        self._stored.clear()
        self._lit.clear()
        for state, action in zip(self._actions, self.definition.actions, strict=True):
            state.clear()
            if action.setter is not None:
                action.setter(False)

    def _clear(self, now: int) -> tuple[Iterable[int], Iterable[int]]:
        """Test the transitions of the active steps and clear the clearable ones; return the
        steps activated (re-entry included) and the steps deactivated in this scan."""
        active = self.active
        on = self._on_steps
        out = self._out
        if len(on) == 1:
            for s in on:
                candidates: Iterable[int] = out[s]
        else:
            merged: set[int] = set()
            for s in on:
                merged.update(out[s])
            candidates = sorted(merged)
        order = self._order
        claimed: set[int] = set()
        firing: list[ResolvedTransition] = []
        for pos in candidates:
            tr = order[pos]
            sources = tr.sources
            if len(sources) == 1:
                if sources[0] in claimed:
                    continue  # a higher-priority sibling already clears this step
            else:
                if not all(active[s] for s in sources):
                    continue
                if claimed.intersection(sources):
                    continue
            if tr.condition():
                claimed.update(sources)
                firing.append(tr)
        if not firing:
            self.fired = ()
            return (), ()
        since, frozen = self._since, self._frozen
        for s in claimed:
            active[s] = False
            frozen[s] = now - since[s]
        on.difference_update(claimed)
        targets: set[int] = set()
        for tr in firing:
            targets.update(tr.targets)
        for s in targets:
            active[s] = True
            since[s] = now
        on.update(targets)
        self.fired = tuple(sorted(tr.index for tr in firing))
        return targets, claimed - targets

    def _control(self, activated: Iterable[int], deactivated: Iterable[int], now: int) -> None:
        """Action control with the new step states; each action's body runs (while Q) and its
        BOOL variable is written (every scan), in the actions' declaration order. Only the
        actions that can be active are evaluated: those of the active steps, the P0 actions of
        the steps just deactivated, the stored ones and those whose Q or A was TRUE; any other
        action's Q is FALSE without evaluation (see :mod:`.control`)."""
        of_step = self._of_step
        live = set(self._stored)
        live |= self._lit
        for s in self._on_steps:
            live |= of_step[s]
        p0 = self._p0_of_step
        for s in deactivated:
            live |= p0[s]
        stored, lit = self._stored, self._lit
        active, t = self.active, self.t
        final = self.definition.final_scan
        if not isinstance(activated, (set, frozenset)):
            activated = frozenset(activated)
        if not isinstance(deactivated, (set, frozenset)):
            deactivated = frozenset(deactivated)
        for i, assocs, state, body, setter in self._rows:
            if i in live:
                q = evaluate(state, assocs, active, activated, deactivated, t, now)
                self._track(i, state, stored, lit)
                if body is not None and (q or final and state.a):
                    body()
            else:
                q = False
            if setter is not None:
                setter(q)

    @staticmethod
    def _track(i: int, state: ActionState, stored: set[int], lit: set[int]) -> None:
        if state.s_ff or state.sd_ff or state.ds_ff or state.sl_ff:
            stored.add(i)
        else:
            stored.discard(i)
        if state.q or state.a:
            lit.add(i)
        else:
            lit.discard(i)


def run_table(chart: ChartRuntime, times: Iterable[int]) -> list[tuple[str, ...]]:
    """Scan at each time and return the active steps after each scan (a trace for tests and
    for ``stvm chart --trace``)."""
    rows = []
    for now in times:
        chart.scan(now)
        rows.append(chart.active_steps)
    return rows
