"""What a run achieved, from its trace: phase durations, arrival errors, valve switching.

Arrival errors are measured on the true plant state in the last scan of each move phase
("to pick", "to place", "to rest", "single move"): joint errors against the reference inverse
kinematics of the phase's point (degrees, float64, ``stvm.sim.reference``), the PLC's integer
errors (setpoint word minus measure word), and the distance from the true tool point to the
point (cm). The valve switching count is the number of rising edges of each discrete output.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stvm.sim.loop import PHASE_NAMES, SimResult
from stvm.sim.reference import ik_reference

_MOVE_PHASE_POINT = {2: "pick", 4: "place", 6: "rest", 8: "target"}


@dataclass(frozen=True)
class PhaseSpan:
    phase: int
    name: str
    start_s: float
    end_s: float

    @property
    def duration_s(self) -> float:
        return self.end_s - self.start_s


@dataclass(frozen=True)
class Arrival:
    name: str
    point: tuple[float, float, float]
    time_s: float
    joint_error_deg: tuple[float, float, float]
    plc_error: tuple[int, int, int]
    tool_error_cm: float


@dataclass(frozen=True)
class Summary:
    completed: bool
    sim_time_s: float
    scans: int
    status: int
    fault: int
    phases: tuple[PhaseSpan, ...]
    arrivals: tuple[Arrival, ...]
    valve_switches: dict[str, int]
    gripper_closed_through_transfer: bool
    wall_seconds: float
    plc_seconds: float
    plant_seconds: float

    @property
    def valve_switches_total(self) -> int:
        return sum(self.valve_switches.values())

    @property
    def realtime_factor(self) -> float:
        return self.sim_time_s / self.wall_seconds if self.wall_seconds > 0 else math.inf


def phase_spans(t: np.ndarray, phase: np.ndarray, dt: float) -> list[PhaseSpan]:
    """Contiguous runs of the PHASE word; a run covers its scans (end = last scan + dt)."""
    spans: list[PhaseSpan] = []
    if len(t) == 0:
        return spans
    start = 0
    for i in range(1, len(phase) + 1):
        if i == len(phase) or phase[i] != phase[start]:
            p = int(phase[start])
            spans.append(PhaseSpan(p, PHASE_NAMES.get(p, str(p)), float(t[start] - dt),
                                   float(t[i - 1])))
            start = i
    return spans


def summarize(result: SimResult) -> Summary:
    tr = result.trace
    t = tr["t_s"]
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.15
    spans = phase_spans(t, tr["phase"], dt)
    arrivals = []
    for span in spans:
        key = _MOVE_PHASE_POINT.get(span.phase)
        if key is None or key not in result.points:
            continue
        i = int(np.searchsorted(t, span.end_s - 1e-9))
        p = result.points[key]
        ref = ik_reference(*p)
        q = (tr["q1_deg"][i], tr["q2_deg"][i], tr["q3_deg"][i])
        jerr = tuple(float(a - b) for a, b in zip(q, ref.theta, strict=True))
        perr = tuple(int(tr[f"dis{j}"][i] - tr[f"act{j}"][i]) for j in (1, 2, 3))
        tool = np.array([tr["tool_x_cm"][i], tr["tool_y_cm"][i], tr["tool_z_cm"][i]])
        terr = float(np.linalg.norm(tool - np.array(p)))
        arrivals.append(Arrival(key, p, float(t[i]), jerr, perr, terr))  # type: ignore[arg-type]
    switches = {}
    for col in tr.columns:
        if col.startswith("%Q") and not col.startswith("%QW"):
            v = tr[col]
            switches[col] = int(np.sum((v[1:] > 0.5) & (v[:-1] < 0.5)) + (v[0] > 0.5 if len(v) else 0))
    transfer = tr["phase"] == 4
    held = bool(np.any(transfer)) and bool(np.all(tr["gripper"][transfer] > 0.5))
    return Summary(result.completed, result.sim_time_s, result.scans, result.final_status,
                   result.final_fault, tuple(spans), tuple(arrivals), switches, held,
                   result.wall_seconds, result.plc_seconds, result.plant_seconds)


def format_summary(s: Summary) -> str:
    lines = [f"cycle {'completed' if s.completed else 'NOT completed'} in {s.sim_time_s:.2f} s "
             f"simulated ({s.scans} scans); status {s.status}, fault {s.fault}"]
    lines.append("phases:")
    for p in s.phases:
        lines.append(f"  {p.name:<14} {p.start_s:7.2f} .. {p.end_s:7.2f} s  ({p.duration_s:6.2f} s)")
    for a in s.arrivals:
        je = ", ".join(f"{e:+.2f}" for e in a.joint_error_deg)
        pe = ", ".join(f"{e:+d}" for e in a.plc_error)
        lines.append(f"arrival at {a.name:<6} t={a.time_s:7.2f} s  joint errors [{je}] deg, "
                     f"PLC errors [{pe}], tool error {a.tool_error_cm:.2f} cm")
    sw = ", ".join(f"{k} {v}" for k, v in s.valve_switches.items())
    lines.append(f"valve switching: {s.valve_switches_total} openings ({sw})")
    lines.append(f"gripper held the part from pick to place: "
                 f"{'yes' if s.gripper_closed_through_transfer else 'no'}")
    if s.wall_seconds > 0:
        lines.append(f"wall time {s.wall_seconds:.2f} s ({s.realtime_factor:.0f}x real time; "
                     f"PLC {s.plc_seconds:.2f} s, plant {s.plant_seconds:.2f} s)")
    return "\n".join(lines)
