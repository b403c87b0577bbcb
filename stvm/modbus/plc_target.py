"""Plugging the real PLC (``stvm.runtime.plc.Plc``) and a plant into the scan host.

:class:`PlantHook` is the Plc's I/O hook for a ``plant`` model: before the tasks it latches the
plant's potentiometer counts (and discrete inputs) into %IW/%I; after them it hands the %Q/%QW
image to the plant and lets it integrate over the tick. :class:`PlcTarget` is the
:class:`~stvm.modbus.host.ScanTarget` over a Plc: one host scan is one Plc tick; in STOP and
FAULT an idle tick runs the same hooks around no program, with the outputs in their safe state
(the Plc's public API only: ``scan``, ``stop``, ``run``, ``warm_restart``, ``cold_restart``,
``memory``, ``tick_ns``).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any


class PlantHook:
    """Plc I/O hook: plant inputs -> %I/%IW, %Q/%QW -> plant, plant.step(tick)."""

    def __init__(self, plant: Any) -> None:
        self.plant = plant

    def on_inputs(self, plc: Any) -> None:
        values: dict[str, Any] = dict(self.plant.analog_inputs())
        values.update(self.plant.digital_inputs())
        plc.memory.latch_inputs(values)

    def on_outputs(self, plc: Any, dt_ns: int) -> None:
        out = plc.memory.outputs()
        digital = {k: v for k, v in out.items() if isinstance(v, bool)}
        analog = {k: v for k, v in out.items() if not isinstance(v, bool)}
        self.plant.set_outputs(digital, analog)
        self.plant.step(dt_ns / 1e9)


class PlcTarget:
    """One scan of the host = one tick of the Plc (which raises PlcFault when it faults).

    ``hooks`` are I/O hooks (e.g. a :class:`PlantHook`) registered with the Plc here; the
    target keeps them so that an idle tick (STOP, FAULT) can run them without the program.
    A hook added to the Plc directly with ``plc.add_io`` runs in scans only.
    """

    def __init__(self, plc: Any, hooks: Iterable[Any] = ()) -> None:
        self.plc = plc
        self.memory = plc.memory
        self.hooks = list(hooks)
        for hook in self.hooks:
            plc.add_io(hook)

    @property
    def period_s(self) -> float:
        return float(self.plc.tick_ns) / 1e9

    def scan(self) -> None:
        self.plc.scan(1)

    def scan_stats(self) -> tuple[int, int, int]:
        """The Plc's own figures: last and max execution time of the tasks (ns, %SW30/%SW31)
        and its overrun count (executions longer than the task period, the %S19 count)."""
        st = self.plc.stats
        return st.last_ns, st.max_ns, st.overruns

    def idle(self) -> None:
        """STOP or FAULT: outputs off, inputs latched, the plant integrated over one tick."""
        plc = self.plc
        self.memory.clear_outputs()
        for hook in self.hooks:
            hook.on_inputs(plc)
        for hook in self.hooks:
            hook.on_outputs(plc, plc.tick_ns)

    def stop(self) -> None:
        self.plc.stop()  # RUN -> STOP, outputs cleared

    def run(self) -> None:
        self.plc.run()  # STOP -> RUN, %S13 set for the first scan

    def restart(self, cold: bool) -> None:
        """Cold: every variable and memory word to its initial value. Warm: RETAIN variables and
        %M/%MW kept. Either clears a fault and ends in RUN (the Plc's own restarts)."""
        if cold:
            self.plc.cold_restart()
        else:
            self.plc.warm_restart()
