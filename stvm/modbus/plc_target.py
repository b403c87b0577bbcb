"""Plugging the real PLC (``stvm.runtime.plc.Plc``) and a plant into the scan host.

:class:`PlantHook` is the Plc's I/O hook for a ``plant`` model: before the tasks it latches the
plant's potentiometer counts (and discrete inputs) into %IW/%I; after them it hands the %Q/%QW
image to the plant and lets it integrate over the tick. :class:`PlcTarget` is the
:class:`~stvm.modbus.host.ScanTarget` over a Plc: one host scan is one Plc tick.
"""

from __future__ import annotations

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
    """One scan of the host = one tick of the Plc (which raises PlcFault when it faults)."""

    def __init__(self, plc: Any) -> None:
        self.plc = plc
        self.memory = plc.memory

    @property
    def period_s(self) -> float:
        return float(self.plc.tick_ns) / 1e9

    def scan(self) -> None:
        self.plc.scan(1)
