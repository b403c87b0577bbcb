"""Action control: from the step states of one scan to each action's output Q.

This is the standard's ACTION_CONTROL block (IEC 61131-3 3rd ed. 6.7.4, Figure 20) written out
per action, with one set of flip-flops per action and one timer per association:

=========  ===========================================================================
N          Q while the step is active
S / R      S sets the stored flag; R clears every stored flag (S, SD, DS, SL) of the action
L  (t)     Q while the step is active and its time ``step.T < t``
D  (t)     Q while the step is active and ``step.T >= t``
P, P1      Q for the one scan in which the step is activated (once per activation)
P0         Q for the one scan in which the step is deactivated
SD (t)     stored on activation, then delayed: Q from t after it was stored until R
DS (t)     delayed, then stored: stored only if the step stays active for t; Q until R
SL (t)     stored and limited: Q for t after it was stored; stays stored (no Q) until R
=========  ===========================================================================

``Q = N or L or D or P or P1 or P0 or S_FF or SD_ACT or DS_FF or SL_ACT``: an action is active
while any association keeps it so. R is reset-dominant over the stored flags (an S and an R in
the same scan leave the action reset) and leaves the unstored qualifiers alone, as in the
standard's block, where R feeds only the flip-flops' R1 inputs.

Times are integer nanoseconds on the scan clock. Delays compare with ``>=`` and limits with
``<``, so ``D(T#1s)`` on a 150 ms scan starts in the first scan with ``step.T >= 1 s`` (1.05 s).

An action none of whose associated steps is active or just deactivated, and that holds nothing
stored, has every input FALSE: its Q is FALSE and its state does not change. The engine relies
on that to run :func:`evaluate` only for the actions that can be active (see :mod:`.engine`).
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass

from stvm.runtime.sfc.model import Duration

#: One association as the engine keeps it: (step index, qualifier, duration or None).
Assoc = tuple[int, str, "Duration | None"]


def duration_ns(value: Duration | None) -> int:
    if value is None:
        return 0
    t = value() if callable(value) else value
    return int(t)


@dataclass(slots=True)
class ActionState:
    """The memory of one action's control block between scans; ``q`` and ``a`` are the
    action's ``.Q`` and ``.A`` flags after the last scan."""

    q: bool = False
    a: bool = False
    s_ff: bool = False
    sd_ff: bool = False
    sd_since: int = 0
    sd_time: int = 0
    ds_ff: bool = False
    sl_ff: bool = False
    sl_since: int = 0
    sl_time: int = 0

    def clear(self) -> None:
        self.q = self.a = self.s_ff = self.sd_ff = self.ds_ff = self.sl_ff = False
        self.sd_since = self.sd_time = self.sl_since = self.sl_time = 0

    @property
    def stored(self) -> bool:
        return self.s_ff or self.sd_ff or self.ds_ff or self.sl_ff


def evaluate(state: ActionState, assocs: Sequence[Assoc], active: Sequence[bool],
             activated: Collection[int], deactivated: Collection[int],
             elapsed: Callable[[int], int], now: int) -> bool:
    """Fold the action's associations into its qualifier inputs, advance its flip-flops and
    timers to ``now``, and return (and store in ``state.q``) its new Q.

    ``active``: every step's state after this scan's clearing; ``activated``: the steps that
    became active in this scan (re-entry included); ``deactivated``: the steps active at the
    start of the scan and not any more; ``elapsed(i)``: ``step.T`` of step ``i``.
    """
    plain = reset = set_ = ds = False
    sd: int | None = None  # the delay of the first SD association whose step is active
    sl: int | None = None
    for step, qualifier, duration in assocs:
        if qualifier == "P0":
            plain |= step in deactivated
            continue
        if not active[step]:
            continue
        if qualifier == "N":
            plain = True
        elif qualifier == "P" or qualifier == "P1":
            plain |= step in activated
        elif qualifier == "L":
            plain |= elapsed(step) < duration_ns(duration)
        elif qualifier == "D":
            plain |= elapsed(step) >= duration_ns(duration)
        elif qualifier == "R":
            reset = True
        elif qualifier == "S":
            set_ = True
        elif qualifier == "SD":
            if sd is None:
                sd = duration_ns(duration)
        elif qualifier == "DS":
            ds |= elapsed(step) >= duration_ns(duration)
        elif qualifier == "SL":
            if sl is None:
                sl = duration_ns(duration)
        else:  # pragma: no cover - ChartDef.resolve rejects unknown qualifiers
            raise AssertionError(qualifier)
    if set_:
        state.s_ff = True
    if sd is not None and not state.sd_ff:
        state.sd_ff, state.sd_since, state.sd_time = True, now, sd
    if ds:
        state.ds_ff = True
    if sl is not None and not state.sl_ff:
        state.sl_ff, state.sl_since, state.sl_time = True, now, sl
    if reset:  # reset-dominant: whatever was set above in this scan is cleared too
        state.s_ff = state.sd_ff = state.ds_ff = state.sl_ff = False
    sd_act = state.sd_ff and now - state.sd_since >= state.sd_time
    sl_act = state.sl_ff and now - state.sl_since < state.sl_time
    q = plain or state.s_ff or sd_act or state.ds_ff or sl_act
    state.a = q or state.q  # .A: active, or the scan in which Q falls (the final scan)
    state.q = q
    return q
