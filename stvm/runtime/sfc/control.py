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
"""

from __future__ import annotations

from dataclasses import dataclass

from stvm.runtime.sfc.model import Duration


def duration_ns(value: Duration | None) -> int:
    if value is None:
        return 0
    t = value() if callable(value) else value
    return int(t)


@dataclass(slots=True)
class ActionState:
    """The memory of one action's control block between scans."""

    q: bool = False
    s_ff: bool = False
    sd_ff: bool = False
    sd_since: int = 0
    sd_time: int = 0
    ds_ff: bool = False
    sl_ff: bool = False
    sl_since: int = 0
    sl_time: int = 0

    def clear(self) -> None:
        self.q = self.s_ff = self.sd_ff = self.ds_ff = self.sl_ff = False
        self.sd_since = self.sd_time = self.sl_since = self.sl_time = 0


@dataclass(slots=True)
class StepView:
    """What action control needs to know of one step in the current scan."""

    active: bool
    activated: bool  # became active in this scan (including re-entry by a loop transition)
    deactivated: bool  # was active at the start of the scan and is not any more
    elapsed: int  # step.T in ns


class ActionInputs:
    """The qualifier inputs of one action in one scan, gathered over its associations."""

    __slots__ = ("plain", "reset", "set", "sd", "ds", "sl")

    def __init__(self) -> None:
        self.plain = False  # N, L, D, P, P1, P0: the unstored part of Q
        self.reset = False
        self.set = False
        self.sd: int | None = None  # the delay of an SD association whose step is active
        self.ds = False  # a DS association whose step has been active for its delay
        self.sl: int | None = None

    def add(self, qualifier: str, duration: Duration | None, step: StepView) -> None:
        """Fold one association into the inputs."""
        if qualifier == "P0":
            self.plain |= step.deactivated
            return
        if not step.active:
            return
        if qualifier == "N":
            self.plain = True
        elif qualifier in ("P", "P1"):
            self.plain |= step.activated
        elif qualifier == "L":
            self.plain |= step.elapsed < duration_ns(duration)
        elif qualifier == "D":
            self.plain |= step.elapsed >= duration_ns(duration)
        elif qualifier == "R":
            self.reset = True
        elif qualifier == "S":
            self.set = True
        elif qualifier == "SD":
            if self.sd is None:
                self.sd = duration_ns(duration)
        elif qualifier == "DS":
            self.ds |= step.elapsed >= duration_ns(duration)
        elif qualifier == "SL":
            if self.sl is None:
                self.sl = duration_ns(duration)
        else:  # pragma: no cover - ChartDef.resolve rejects unknown qualifiers
            raise AssertionError(qualifier)


def update(state: ActionState, inputs: ActionInputs, now: int) -> bool:
    """Advance one action's flip-flops and timers to ``now`` and return its new Q."""
    if inputs.set:
        state.s_ff = True
    if inputs.sd is not None and not state.sd_ff:
        state.sd_ff, state.sd_since, state.sd_time = True, now, inputs.sd
    if inputs.ds:
        state.ds_ff = True
    if inputs.sl is not None and not state.sl_ff:
        state.sl_ff, state.sl_since, state.sl_time = True, now, inputs.sl
    if inputs.reset:  # reset-dominant: whatever was set above in this scan is cleared too
        state.s_ff = state.sd_ff = state.ds_ff = state.sl_ff = False
    sd_act = state.sd_ff and now - state.sd_since >= state.sd_time
    sl_act = state.sl_ff and now - state.sl_since < state.sl_time
    state.q = inputs.plain or state.s_ff or sd_act or state.ds_ff or sl_act
    return state.q
