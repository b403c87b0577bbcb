"""The standard function blocks: timers, counters, edge detectors, bistables (IEC Tables 43-46).

The contract with generated code (docs/contracts.md "runtime"): ``cls()`` builds an instance in
its IEC initial state; the inputs and outputs are attributes with the IEC names; codegen assigns
the inputs of a call, then calls ``execute(now_ns)`` with the scan's virtual timestamp (int ns, the
same value for every FB of one scan), then reads the outputs. Every FB takes ``now_ns``; only the
timers use it, so a run is repeatable bit for bit and never reads the wall clock.

Timers (TIME and LTIME are both ns, so one class serves TON, TON_TIME and TON_LTIME):

- TON: while IN, ``ET = min(now - t_rise, PT)`` and ``Q = ET >= PT``: Q rises at the first call
  whose timestamp is at least PT after the call that saw IN rise. IN FALSE: Q FALSE, ET 0.
- TOF: IN TRUE: Q TRUE, ET 0. After IN falls, ``ET = min(now - t_fall, PT)``; Q falls when
  ET reaches PT; ET then holds PT until IN rises again.
- TP: a rising IN while no pulse runs starts a pulse of length PT (Q TRUE, ET counting); rising
  edges during the pulse are ignored; when the pulse ends, ET holds PT while IN stays TRUE and
  returns to 0 once IN is FALSE (already at the call that ends the pulse if IN is FALSE then).
- A PT <= 0 behaves as T#0s: TON's Q follows IN at once, TOF's Q falls at the falling edge, TP
  gives no pulse.

Counters count on the rising edge of CU/CD (R_EDGE inputs, edge memory FALSE at start, updated on
every call), saturate at the limits of their CV type (PVmax/PVmin of the standard: CTU stops at
32767 for INT, CTD at -32768, or 0 for the unsigned types), and set ``Q := CV >= PV`` (CTU),
``Q := CV <= 0`` (CTD), ``QU``/``QD`` both (CTUD). R has priority over LD in CTUD; CU and CD
rising together do nothing.

Edge detectors follow the standard's bodies literally, with M initially FALSE:
``R_TRIG: Q := CLK AND NOT M; M := CLK`` and ``F_TRIG: Q := NOT CLK AND NOT M; M := NOT CLK``.
So an F_TRIG whose CLK is FALSE at its first call gives Q = TRUE for that call (the standard's
behaviour, which matiec keeps; a program that must not see it initialises with one call).
SR is set dominant (``Q1 := S1 OR (NOT R AND Q1)``), RS reset dominant
(``Q1 := NOT R1 AND (S OR Q1)``).
"""

from __future__ import annotations

from typing import ClassVar

from stvm.stdlib.values import int_range


# ---------------------------------------------------------------------------- timers
class _Timer:
    """The interface and state the three IEC timers share."""

    __slots__ = ("IN", "PT", "Q", "ET", "_running", "_start")
    IEC_INPUTS: ClassVar = ("IN", "PT")
    IEC_OUTPUTS: ClassVar = ("Q", "ET")

    def __init__(self) -> None:
        self.IN = False
        self.PT = 0
        self.Q = False
        self.ET = 0
        self._running = False
        self._start = 0


class TON(_Timer):
    """On-delay timer."""

    __slots__ = ()

    def execute(self, now_ns: int) -> None:
        if self.IN:
            if not self._running:
                self._running = True
                self._start = now_ns
            pt = self.PT if self.PT > 0 else 0
            et = now_ns - self._start
            if et >= pt:
                self.ET = pt
                self.Q = True
            else:
                self.ET = et
                self.Q = False
        else:
            self._running = False
            self.Q = False
            self.ET = 0


class TOF(_Timer):
    """Off-delay timer."""

    __slots__ = ()

    def execute(self, now_ns: int) -> None:
        if self.IN:
            self.Q = True
            self.ET = 0
            self._running = False
        elif self.Q:
            if not self._running:
                self._running = True
                self._start = now_ns
            pt = self.PT if self.PT > 0 else 0
            et = now_ns - self._start
            if et >= pt:
                self.ET = pt
                self.Q = False
                self._running = False
            else:
                self.ET = et


class TP(_Timer):
    """Pulse timer."""

    __slots__ = ("_prev",)

    def __init__(self) -> None:
        super().__init__()
        self._prev = False

    def execute(self, now_ns: int) -> None:
        if not self._running and self.IN and not self._prev:
            self._running = True
            self._start = now_ns
        if self._running:
            pt = self.PT if self.PT > 0 else 0
            et = now_ns - self._start
            if et >= pt:
                self.ET = pt
                self.Q = False
                self._running = False
            else:
                self.ET = et
                self.Q = True
        if not self._running and not self.IN:
            self.ET = 0
        self._prev = self.IN


# -------------------------------------------------------------------------- counters
class _CTU:
    __slots__ = ("CU", "R", "PV", "Q", "CV", "_m")
    IEC_INPUTS: ClassVar = ("CU", "R", "PV")
    IEC_OUTPUTS: ClassVar = ("Q", "CV")
    CV_MAX: ClassVar[int] = 32767

    def __init__(self) -> None:
        self.CU = False
        self.R = False
        self.PV = 0
        self.Q = False
        self.CV = 0
        self._m = False

    def execute(self, now_ns: int) -> None:
        cu = self.CU
        rising = cu and not self._m
        self._m = cu
        if self.R:
            self.CV = 0
        elif rising and self.CV < self.CV_MAX:
            self.CV += 1
        self.Q = self.CV >= self.PV


class _CTD:
    __slots__ = ("CD", "LD", "PV", "Q", "CV", "_m")
    IEC_INPUTS: ClassVar = ("CD", "LD", "PV")
    IEC_OUTPUTS: ClassVar = ("Q", "CV")
    CV_MIN: ClassVar[int] = -32768

    def __init__(self) -> None:
        self.CD = False
        self.LD = False
        self.PV = 0
        self.Q = False
        self.CV = 0
        self._m = False

    def execute(self, now_ns: int) -> None:
        cd = self.CD
        rising = cd and not self._m
        self._m = cd
        if self.LD:
            self.CV = self.PV
        elif rising and self.CV > self.CV_MIN:
            self.CV -= 1
        self.Q = self.CV <= 0


class _CTUD:
    __slots__ = ("CU", "CD", "R", "LD", "PV", "QU", "QD", "CV", "_mu", "_md")
    IEC_INPUTS: ClassVar = ("CU", "CD", "R", "LD", "PV")
    IEC_OUTPUTS: ClassVar = ("QU", "QD", "CV")
    CV_MIN: ClassVar[int] = -32768
    CV_MAX: ClassVar[int] = 32767

    def __init__(self) -> None:
        self.CU = False
        self.CD = False
        self.R = False
        self.LD = False
        self.PV = 0
        self.QU = False
        self.QD = False
        self.CV = 0
        self._mu = False
        self._md = False

    def execute(self, now_ns: int) -> None:
        cu, cd = self.CU, self.CD
        up = cu and not self._mu
        down = cd and not self._md
        self._mu, self._md = cu, cd
        if self.R:
            self.CV = 0
        elif self.LD:
            self.CV = self.PV
        elif not (up and down):
            if up and self.CV < self.CV_MAX:
                self.CV += 1
            elif down and self.CV > self.CV_MIN:
                self.CV -= 1
        self.QU = self.CV >= self.PV
        self.QD = self.CV <= 0


def _counter(base: type, type_name: str) -> type:
    lo, hi = int_range(type_name)
    name = base.__name__.lstrip("_") + "_" + type_name
    attrs: dict[str, object] = {"__slots__": (), "CV_MIN": lo, "CV_MAX": hi,
                                "__doc__": f"{base.__name__.lstrip('_')} counting in {type_name}",
                                "__module__": __name__, "__qualname__": name}
    return type(name, (base,), attrs)


CTU_INT = _counter(_CTU, "INT")
CTU_DINT = _counter(_CTU, "DINT")
CTU_LINT = _counter(_CTU, "LINT")
CTU_UDINT = _counter(_CTU, "UDINT")
CTU_ULINT = _counter(_CTU, "ULINT")
CTD_INT = _counter(_CTD, "INT")
CTD_DINT = _counter(_CTD, "DINT")
CTD_LINT = _counter(_CTD, "LINT")
CTD_UDINT = _counter(_CTD, "UDINT")
CTD_ULINT = _counter(_CTD, "ULINT")
CTUD_INT = _counter(_CTUD, "INT")
CTUD_DINT = _counter(_CTUD, "DINT")
CTUD_LINT = _counter(_CTUD, "LINT")
CTUD_UDINT = _counter(_CTUD, "UDINT")
CTUD_ULINT = _counter(_CTUD, "ULINT")
CTU = CTU_INT
CTD = CTD_INT
CTUD = CTUD_INT


# ------------------------------------------------------------- edges and bistables
class R_TRIG:  # noqa: N801 - IEC name
    """Rising edge detector."""

    __slots__ = ("CLK", "Q", "_m")
    IEC_INPUTS: ClassVar = ("CLK",)
    IEC_OUTPUTS: ClassVar = ("Q",)

    def __init__(self) -> None:
        self.CLK = False
        self.Q = False
        self._m = False

    def execute(self, now_ns: int) -> None:
        clk = self.CLK
        self.Q = clk and not self._m
        self._m = clk


class F_TRIG:  # noqa: N801 - IEC name
    """Falling edge detector (Q TRUE at a first call with CLK FALSE, as the standard's body)."""

    __slots__ = ("CLK", "Q", "_m")
    IEC_INPUTS: ClassVar = ("CLK",)
    IEC_OUTPUTS: ClassVar = ("Q",)

    def __init__(self) -> None:
        self.CLK = False
        self.Q = False
        self._m = False

    def execute(self, now_ns: int) -> None:
        nclk = not self.CLK
        self.Q = nclk and not self._m
        self._m = nclk


class SR:
    """Set-dominant bistable."""

    __slots__ = ("S1", "R", "Q1")
    IEC_INPUTS: ClassVar = ("S1", "R")
    IEC_OUTPUTS: ClassVar = ("Q1",)

    def __init__(self) -> None:
        self.S1 = False
        self.R = False
        self.Q1 = False

    def execute(self, now_ns: int) -> None:
        self.Q1 = bool(self.S1 or (not self.R and self.Q1))


class RS:
    """Reset-dominant bistable."""

    __slots__ = ("S", "R1", "Q1")
    IEC_INPUTS: ClassVar = ("S", "R1")
    IEC_OUTPUTS: ClassVar = ("Q1",)

    def __init__(self) -> None:
        self.S = False
        self.R1 = False
        self.Q1 = False

    def execute(self, now_ns: int) -> None:
        self.Q1 = bool(not self.R1 and (self.S or self.Q1))
