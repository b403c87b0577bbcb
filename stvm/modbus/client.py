"""The HMI client: what the seed's Magelis did, as a Python class over Modbus TCP.

It reads and writes only through the Twido map (holding registers = %MW, coils = %M), so it
would drive a real Twido running this program as well. The fields are the controller's
(st_src/config.st, docs/controller.md): targets at %MF130.. (single move) and %MF140..%MF151
(pick and place), requests START %M57, MOVE_CMD %M58, STOP %M59 (the PLC clears them), and the
status words %MW0/%MW1 (step flags), %MW60..%MW63 (status, fault, phase, cycles), the joint
angles %MF202/%MF302/%MF402 (measured) and %MF200/%MF306/%MF407 (desired), the PID outputs.

Valve outputs are %Q points, which the Twido map cannot read; :meth:`HmiClient.status` derives
them from the active step (each move step drives the main valve and one direction coil, as the
state graph says), and labels them so. The scan host's status block (PLC state, scan times,
fault record) is read when the slave is stvm; on a real Twido those registers are plain %MW.
``plc_run``/``plc_stop``/``plc_restart`` write its control word (stvm only).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from stvm.modbus.register_map import (
    CMD_COLD_RESTART,
    CMD_RUN,
    CMD_STOP,
    CMD_WARM_RESTART,
    COMMANDS,
    RESULT_NAMES,
    StatusBlock,
    status_registers_for,
)
from stvm.runtime.memory import real_to_words, words_to_real


@dataclass(frozen=True, slots=True)
class HmiMap:
    """The controller's HMI fields as %MW / %M indices (data, so a different program can
    bring its own)."""

    target: int = 130          # X0, Y0, Z0: %MF130, %MF132, %MF134
    pick: int = 140            # PICK_X..Z %MF140.., PLACE_X..Z %MF146..
    place: int = 146
    rest: int = 152            # REST_X..Z %MF152..
    start: int = 57            # %M57 START: one pick-and-place cycle
    move: int = 58             # %M58 MOVE_CMD: one move to X0/Y0/Z0
    stop: int = 59             # %M59 STOP
    states: int = 0            # %MW0 (STATE0..15), %MW1 (STATE16..21)
    status: int = 60           # %MW60 STATUS, %MW61 FAULT_CODE, %MW62 PHASE, %MW63 CYCLES
    actual: tuple[int, int, int] = (202, 302, 402)    # Z_ACT1..3 (%MF, degrees)
    desired: tuple[int, int, int] = (200, 306, 407)   # Z_DIS1..3 (%MF, degrees)
    pid_out: tuple[int, int, int] = (88, 76, 193)     # PID 0..2 outputs (%MW, AO counts)
    #: step -> the outputs it drives (st_src/state_graph.st), for the derived valve view
    step_valves: dict[int, tuple[str, ...]] = field(default_factory=lambda: {
        5: ("MAIN", "J1_CCW"), 6: ("MAIN", "J1_CW"), 12: ("MAIN", "J2_CCW"),
        13: ("MAIN", "J2_CW"), 19: ("MAIN", "J3_CCW"), 20: ("MAIN", "J3_CW")})


PHASES = {0: "idle", 1: "check", 2: "to pick", 3: "close gripper", 4: "to place",
          5: "open gripper", 6: "to rest", 7: "done", 8: "single move"}


@dataclass(frozen=True, slots=True)
class HmiStatus:
    """One reading of the HMI fields (and the stvm status block)."""

    plc: dict[str, Any]
    steps: tuple[int, ...]
    status: int
    fault_code: int
    phase: int
    cycles: int
    actual_deg: tuple[float, float, float]
    desired_deg: tuple[float, float, float]
    pid_out: tuple[int, int, int]
    valves: tuple[str, ...]  # derived from the active steps

    @property
    def phase_name(self) -> str:
        return PHASES.get(self.phase, f"phase {self.phase}")

    def render(self) -> str:
        plc = self.plc
        lines = [
            f"PLC {plc.get('state', '?')}  scans {plc.get('scan_count', 0)}  last "
            f"{plc.get('last_scan_us', 0)} us  max {plc.get('max_scan_us', 0)} us  "
            f"overruns {plc.get('overruns', 0)}  skipped {plc.get('skipped', 0)}  idle ticks "
            f"{plc.get('idle_ticks', 0)}",
            f"step {','.join(f'STATE{s}' for s in self.steps) or '-'}  phase {self.phase_name}"
            f"  status {self.status}  fault {self.fault_code}  cycles {self.cycles}",
            "joint      actual   desired  PID out",
        ]
        for j in range(3):
            lines.append(f"  J{j + 1}   {self.actual_deg[j]:8.2f}  {self.desired_deg[j]:8.2f}"
                         f"  {self.pid_out[j]:7d}")
        lines.append(f"valves (from the step): {' '.join(self.valves) or 'all off'}")
        if plc.get("state") == "FAULT":
            lines.append(f"PLC fault F{plc.get('fault_code')} in {plc.get('fault_pou')} "
                         f"line {plc.get('fault_line')} col {plc.get('fault_column')}")
        return "\n".join(lines)


class HmiError(RuntimeError):
    """The slave refused a request or did not answer."""


class HmiClient:
    """A Modbus TCP master speaking the Twido map. Use as a context manager."""

    def __init__(self, host: str = "127.0.0.1", port: int = 5020, *, unit: int = 1,
                 timeout: float = 2.0, hmi_map: HmiMap | None = None,
                 status_block: StatusBlock | None = None) -> None:
        from pymodbus.client import ModbusTcpClient

        self.map = hmi_map or HmiMap()
        self.status_block = status_block or StatusBlock()
        self.unit = unit
        self._client = ModbusTcpClient(host, port=port, timeout=timeout, retries=1)

    def connect(self) -> HmiClient:
        if not self._client.connect():
            raise HmiError(f"cannot connect to {self._client.comm_params.host}:"
                           f"{self._client.comm_params.port}")
        return self

    def close(self) -> None:
        self._client.close()

    def __enter__(self) -> HmiClient:
        return self.connect()

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- primitives over the Twido map -------------------------------------------------------
    def _check(self, reply: Any, what: str) -> Any:
        if reply.isError():
            raise HmiError(f"{what}: the slave answered {reply}")
        return reply

    def read_words(self, start: int, count: int) -> list[int]:
        out: list[int] = []
        while count > 0:
            n = min(count, 125)
            r = self._check(self._client.read_holding_registers(start, count=n,
                                                                device_id=self.unit),
                            f"read %MW{start}")
            out += r.registers
            start, count = start + n, count - n
        return out

    def write_words(self, start: int, values: Sequence[int]) -> None:
        self._check(self._client.write_registers(start, list(values), device_id=self.unit),
                    f"write %MW{start}")

    def read_reals(self, start: int, count: int) -> list[float]:
        w = self.read_words(start, 2 * count)
        return [words_to_real(w[2 * k], w[2 * k + 1]) for k in range(count)]

    def write_reals(self, start: int, values: Sequence[float]) -> None:
        """One FC16 for all values: they land in the same scan, never torn."""
        words: list[int] = []
        for v in values:
            words.extend(real_to_words(float(v)))
        self.write_words(start, words)

    def write_bit(self, index: int, value: bool) -> None:
        self._check(self._client.write_coil(index, value, device_id=self.unit),
                    f"write %M{index}")

    def read_bits(self, start: int, count: int) -> list[bool]:
        r = self._check(self._client.read_coils(start, count=count, device_id=self.unit),
                        f"read %M{start}")
        return list(r.bits[:count])

    # --- the HMI's commands ------------------------------------------------------------------
    def goto(self, x: float, y: float, z: float) -> None:
        """Single move to (x, y, z) cm: write X0/Y0/Z0, then request MOVE_CMD."""
        self.write_reals(self.map.target, (x, y, z))
        self.write_bit(self.map.move, True)

    def pick_place(self, pick: Sequence[float], place: Sequence[float],
                   rest: Sequence[float] | None = None) -> None:
        """Set the pick and place points (and the rest point), in one write, and start one
        cycle. The points are contiguous in the map, so one FC16 carries them all."""
        points = [pick, place] + ([] if rest is None else [rest])
        if any(len(p) != 3 for p in points):
            raise ValueError("pick, place and rest are (x, y, z) each")
        if rest is not None and self.map.rest != self.map.place + 6:
            self.write_reals(self.map.rest, rest)
            points.pop()
        self.write_reals(self.map.pick, [v for p in points for v in p])
        self.start()

    def start(self) -> None:
        self.write_bit(self.map.start, True)

    def stop(self) -> None:
        self.write_bit(self.map.stop, True)

    # --- the soft PLC itself (stvm's status block; on a real Twido these are plain %MW) ------
    def plc_status(self) -> dict[str, Any]:
        sb = self.status_block
        return status_registers_for([0] * sb.base + self.read_words(sb.base, sb.SIZE), sb)

    def plc_command(self, code: int) -> tuple[str, dict[str, Any]]:
        """Write a PLC command to the control word; the slave executes it before it replies.
        Returns the result ("done", "refused", "failed") and the status block after it."""
        if code not in COMMANDS:
            raise ValueError(f"unknown PLC command {code}")
        before = self.plc_status()["command_count"]
        self._check(self._client.write_register(self.status_block.command_register, code,
                                                device_id=self.unit),
                    f"PLC {COMMANDS[code]} (%MW{self.status_block.command_register})")
        after = self.plc_status()
        if after["command_count"] == before or after["command_last"] != code:
            raise HmiError(f"PLC {COMMANDS[code]}: the slave did not execute it "
                           "(not an stvm PLC, or another master sent a command too)")
        return RESULT_NAMES.get(after["command_result"], "?"), after

    def plc_run(self) -> tuple[str, dict[str, Any]]:
        return self.plc_command(CMD_RUN)

    def plc_stop(self) -> tuple[str, dict[str, Any]]:
        return self.plc_command(CMD_STOP)

    def plc_restart(self, cold: bool = False) -> tuple[str, dict[str, Any]]:
        return self.plc_command(CMD_COLD_RESTART if cold else CMD_WARM_RESTART)

    def status(self) -> HmiStatus:
        m = self.map
        low = self.read_words(0, max(m.status + 4, m.states + 2))
        bits = low[m.states] | (low[m.states + 1] << 16)
        steps = tuple(k for k in range(22) if bits >> k & 1)
        plc = self.plc_status()
        valves: list[str] = []
        for s in steps:
            for v in m.step_valves.get(s, ()):
                if v not in valves:
                    valves.append(v)
        return HmiStatus(
            plc=plc, steps=steps, status=_s16(low[m.status]), fault_code=_s16(low[m.status + 1]),
            phase=_s16(low[m.status + 2]), cycles=_s16(low[m.status + 3]),
            actual_deg=tuple(self.read_reals(a, 1)[0] for a in m.actual),  # type: ignore[arg-type]
            desired_deg=tuple(self.read_reals(a, 1)[0] for a in m.desired),  # type: ignore[arg-type]
            pid_out=tuple(_s16(self.read_words(a, 1)[0]) for a in m.pid_out),  # type: ignore[arg-type]
            valves=tuple(valves))

    def wait_for(self, predicate: Callable[[HmiStatus], bool], timeout: float,
                 poll: float = 0.1) -> HmiStatus:
        """Poll ``status()`` until ``predicate`` holds; HmiError after ``timeout`` seconds."""
        deadline = time.monotonic() + timeout
        while True:
            st = self.status()
            if predicate(st):
                return st
            if time.monotonic() > deadline:
                raise HmiError(f"timed out after {timeout} s; last status:\n{st.render()}")
            time.sleep(poll)


def _s16(v: int) -> int:
    return v - 0x10000 if v & 0x8000 else v
