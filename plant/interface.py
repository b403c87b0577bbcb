"""The plant interface both fidelity levels share: PLC I/O binding, gripper, sensors, clock.

A PLC scan drives a plant as: ``set_outputs(digital, analog)`` with the %Q image it published,
``step(dt)`` for one scan period, then ``analog_inputs()`` for the %IW counts it will latch.
The binding of point names to devices is data (``PlantConfig.joints[i].ccw_coil/cw_coil``,
``PlantConfig.io``), so a different wiring is a configuration change.

Decoding (reference/plant.md §2.4, §3.3): per joint the CCW coil alone shifts the spool to
``+ccw_sign``, the CW coil alone to ``-ccw_sign``; both coils is invalid and holds the centre
(counted in ``invalid_coil_events``). The main (unloading) valve is energised by its coil; the
analog output is counts * 10/4096 V, clipped to 0..10 V. Points missing from a call keep their
previous value; points the plant does not know are ignored.

Time is an integer nanosecond counter, so repeated ``step(0.15)`` never accumulates float error.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Protocol, runtime_checkable

import numpy as np

from plant.config import PlantConfig
from plant.sensors import PotentiometerBank


@runtime_checkable
class Plant(Protocol):
    """What the closed loop uses. Angles in rad, pressures in Pa (gauge), flows in m^3/s."""

    config: PlantConfig

    def set_outputs(self, digital: Mapping[str, bool], analog: Mapping[str, int]) -> None: ...
    def step(self, dt: float) -> None: ...
    def analog_inputs(self) -> dict[str, int]: ...
    def digital_inputs(self) -> dict[str, bool]: ...
    def reset(self, q0: np.ndarray | None = None) -> None: ...
    def snapshot(self) -> dict[str, float]: ...

    @property
    def q(self) -> np.ndarray: ...
    @property
    def qdot(self) -> np.ndarray: ...
    @property
    def pressures(self) -> dict[str, float]: ...
    @property
    def flows(self) -> dict[str, float]: ...
    @property
    def time(self) -> float: ...
    @property
    def gripper_closed(self) -> bool: ...


PRESSURE_KEYS = ("p_s", "p_g", "p_r", "p_A1", "p_B1", "p_A2", "p_B2", "p_A3", "p_B3")


class PlantBase:
    """I/O decoding, gripper and potentiometers; subclasses implement ``_advance``."""

    level = ""

    def __init__(self, config: PlantConfig | None = None, seed: int = 0) -> None:
        self.config = cfg = config or PlantConfig()
        self.seed = seed
        self._coils = [(j.ccw_coil, j.cw_coil, j.ccw_sign) for j in cfg.joints]
        self._digital: dict[str, bool] = {}
        self._digital_in: dict[str, bool] | None = None
        self._dirs = [0, 0, 0]
        self._main = False
        self._analog: dict[str, int] = {}
        self._volts_per_count = cfg.io.analog_out_full_scale_v / cfg.io.analog_out_counts
        self._volts_full = cfg.io.analog_out_full_scale_v
        self._fcv_point = cfg.io.fcv_command
        self._counts_in: object = None
        g = cfg.gripper
        self._grip_ns = (round(g.open_time * 1e9), round(g.close_time * 1e9))
        self.sensors = PotentiometerBank(cfg, seed)
        self.invalid_coil_events = 0
        self.t_ns = 0
        self._grip_cmd = False
        self._grip_since = 0
        self._grip_state = False

    # --- command decoding -------------------------------------------------------------------
    def set_outputs(self, digital: Mapping[str, bool],
                    analog: Mapping[str, int] | None = None) -> None:
        """Latch the PLC's published outputs; they act after each valve's dead time."""
        changed = False
        if digital != self._digital_in:
            self._digital_in = dict(digital)
            self._digital.update(digital)
            self._decode_digital()
            changed = True
        if analog:
            self._analog.update(analog)
        counts = self._analog.get(self._fcv_point, 0)
        if changed or counts != self._counts_in:
            # unchanged commands are no-ops for the dead-time FIFOs, so skipping them is exact
            self._counts_in = counts
            volts = min(max(int(counts) * self._volts_per_count, 0.0), self._volts_full)
            self._command(self._dirs, self._main, volts)

    def _decode_digital(self) -> None:
        d = self._digital
        dirs = []
        for ccw, cw, sign in self._coils:
            a, b = bool(d.get(ccw, False)), bool(d.get(cw, False))
            if a and b:
                self.invalid_coil_events += 1
                dirs.append(0)
            else:
                dirs.append(sign if a else (-sign if b else 0))
        self._dirs = dirs
        self._main = bool(d.get(self.config.io.main_valve, False))
        grip = bool(d.get(self.config.io.gripper, False))
        if grip != self._grip_cmd:
            self._grip_cmd = grip
            self._grip_since = self.t_ns

    def _command(self, dirs: list[int], main: bool, volts: float) -> None:
        raise NotImplementedError

    def _update_gripper(self) -> None:
        if self._grip_state != self._grip_cmd and (
                self.t_ns - self._grip_since >= self._grip_ns[self._grip_cmd]):
            self._grip_state = self._grip_cmd

    # --- clock ------------------------------------------------------------------------------
    def step(self, dt: float) -> None:
        """Advance by dt seconds (one scan); fixed internal steps, deterministic."""
        dt_ns = round(dt * 1e9)
        if dt_ns <= 0:
            raise ValueError("dt must be positive")
        self._advance(dt_ns)
        if self._grip_state != self._grip_cmd:
            self._update_gripper()

    def _advance(self, dt_ns: int) -> None:
        raise NotImplementedError

    @property
    def time(self) -> float:
        return self.t_ns * 1e-9

    @property
    def gripper_closed(self) -> bool:
        return self._grip_state

    # --- sensors ----------------------------------------------------------------------------
    def analog_inputs(self) -> dict[str, int]:
        """Potentiometer counts (12-bit) the PLC latches; one noise draw per call and channel."""
        return self.sensors.read(self._q_list())

    def digital_inputs(self) -> dict[str, bool]:
        """The seed's arm has no discrete sensors (no limit switches in the I/O map, §2.4)."""
        return {}

    def _q_list(self) -> list[float]:
        raise NotImplementedError

    def _reset_io(self) -> None:
        self._digital.clear()
        self._digital_in = None
        self._dirs = [0, 0, 0]
        self._main = False
        self._analog.clear()
        self._counts_in = None
        self.t_ns = 0
        self._grip_cmd = self._grip_state = False
        self._grip_since = 0
        self.invalid_coil_events = 0
        self.sensors.reset()

    def initial_q(self, q0: np.ndarray | None) -> list[float]:
        if q0 is None:
            return [j.q0_deg * np.pi / 180.0 for j in self.config.joints]
        q = [float(v) for v in q0]
        for v, j in zip(q, self.config.joints, strict=True):
            if not j.q_min - 1e-12 <= v <= j.q_max + 1e-12:
                raise ValueError(f"q0 for joint {j.name} outside its stops")
        return q

    def snapshot(self) -> dict[str, float]:
        """Flat dict for traces: time, q1..3 (rad), qd1..3, pressures (Pa), flows (m^3/s)."""
        out = {"t": self.time}
        for i, (a, b) in enumerate(zip(self.q, self.qdot, strict=True), start=1):
            out[f"q{i}"] = float(a)
            out[f"qd{i}"] = float(b)
        out.update(self.pressures)
        out.update({f"Q_{k}": v for k, v in self.flows.items()})
        out["gripper_closed"] = float(self._grip_state)
        return out
