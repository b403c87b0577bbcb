"""The closed loop: a loaded controller and a plant, coupled scan by scan.

Order of one scan (DESIGN.md section 6): the plant's sensor values are latched into the PLC's
input image, the PLC runs one scan of its task, the outputs it published drive the plant, and
the plant integrates over one task period. Time is the PLC's virtual clock; nothing here reads
the wall clock except the optional timing of the two halves (for the benchmark), which never
feeds back into the simulation, so a run with the same seed gives an identical trace.

The HMI fields are written the way the Magelis would write them, through the memory image
(``%MF140..156`` pick, place and rest points, then ``%M57`` START), so the controller sees the
same requests as on the machine.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from plant import kinematics
from plant.config import PlantConfig
from plant.manipulator import make_plant
from stvm.sim.binding import IoBinding, Ports
from stvm.sim.reference import Y_OFFSET_CM
from stvm.sim.trace import Trace

Point = tuple[float, float, float]

#: HMI addresses (Twido spellings, as the memory image reads them), see docs/controller.md.
HMI = {
    "pick": ("%MF140", "%MF142", "%MF144"),
    "place": ("%MF146", "%MF148", "%MF150"),
    "rest": ("%MF152", "%MF154", "%MF156"),
    "target": ("%MF130", "%MF132", "%MF134"),
    "start": "%M57", "move": "%M58", "stop": "%M59",
    "states0": "%MW0", "states1": "%MW1",
    "status": "%MW60", "fault": "%MW61", "phase": "%MW62", "cycles": "%MW63",
    "act": ("%MW20", "%MW90", "%MW39"), "dis": ("%MW22", "%MW30", "%MW702"),
    "plc_deg": ("%MF202", "%MF302", "%MF402"), "sp_deg": ("%MF200", "%MF306", "%MF407"),
}

#: The HMI point fields and the names of the globals st_src/config.st declares at them.
POINT_GLOBALS: dict[str, tuple[str, str, str]] = {
    "pick": ("PICK_X", "PICK_Y", "PICK_Z"), "place": ("PLACE_X", "PLACE_Y", "PLACE_Z"),
    "rest": ("REST_X", "REST_Y", "REST_Z")}

PHASE_NAMES = {0: "idle", 1: "check", 2: "to pick", 3: "close gripper", 4: "to place",
               5: "open gripper", 6: "to rest", 7: "done", 8: "single move"}


def default_sources() -> list[str]:
    """``st_src/`` of the working directory if there is one, else the repository's own."""
    local = Path("st_src")
    if local.is_dir():
        return [str(local)]
    return [str(Path(__file__).resolve().parents[2] / "st_src")]


@dataclass
class SimSetup:
    """What to run. Points are tool positions in the HMI frame, cm; None keeps the ST default."""

    sources: Sequence[str] = field(default_factory=default_sources)
    level: str = "flow"
    pick: Point | None = None
    place: Point | None = None
    rest: Point | None = None
    until_s: float = 60.0
    seed: int = 0
    plant_config: PlantConfig | None = None
    binding: IoBinding | None = None
    command: str = "start"  # "start": a pick-and-place cycle, "move": X0/Y0/Z0, "none"
    target: Point | None = None  # for command "move"
    stop_when_done: bool = True  # end the run once the cycle has completed and settled
    settle_s: float = 1.0
    trace: bool = True


@dataclass
class SimResult:
    setup: SimSetup
    trace: Trace
    scans: int
    sim_time_s: float
    completed: bool
    final_status: int
    final_fault: int
    points: dict[str, Point]
    plc_seconds: float
    plant_seconds: float
    wall_seconds: float
    plant: Any = None
    plc: Any = None


class ClosedLoop:
    """The plant side of the scan, as the engine's I/O hook (``Plc.add_io``).

    ``on_inputs`` latches the plant's sensors into the input image before the tasks run;
    ``on_outputs`` hands the published outputs to the plant and integrates it over the tick.
    ``step()`` runs one PLC scan; the time spent in the hook is the plant's share.
    """

    def __init__(self, plc: Any, plant: Any, binding: IoBinding) -> None:
        self.plc = plc
        self.plant = plant
        self.memory = plc.memory
        self.ports = Ports(binding, self.memory)
        self.dt = plc.tick_ns * 1e-9
        self.plc_seconds = 0.0
        self.plant_seconds = 0.0
        plc.add_io(self)

    def on_inputs(self, plc: Any) -> None:
        t0 = time.perf_counter()
        self.ports.latch(self.plant.analog_inputs(), self.plant.digital_inputs())
        self.plant_seconds += time.perf_counter() - t0

    def on_outputs(self, plc: Any, dt_ns: int) -> None:
        t0 = time.perf_counter()
        self.plant.set_outputs(self.ports.digital(), self.ports.analog())
        self.plant.step(dt_ns * 1e-9)
        self.plant_seconds += time.perf_counter() - t0

    def step(self) -> None:
        before = self.plant_seconds
        t0 = time.perf_counter()
        self.plc.scan()
        self.plc_seconds += time.perf_counter() - t0 - (self.plant_seconds - before)


def active_step(states0: int, states1: int) -> int:
    """The index of the lowest set state bit (STATE0..21), -1 when no state is active."""
    if states0:
        return (states0 & -states0).bit_length() - 1
    if states1:
        return 15 + (states1 & -states1).bit_length()
    return -1


def _columns(binding: IoBinding) -> list[str]:
    cols = ["t_s", "q1_deg", "q2_deg", "q3_deg", "plc1_deg", "plc2_deg", "plc3_deg",
            "act1", "act2", "act3", "dis1", "dis2", "dis3", "sp1_deg", "sp2_deg", "sp3_deg"]
    cols += [plc for plc, _ in binding.digital_outputs]
    cols += ["ao_counts", "step", "phase", "status", "fault", "gripper",
             "tool_x_cm", "tool_y_cm", "tool_z_cm"]
    return cols


def declared_points(project: Any) -> dict[str, Point]:
    """The pick, place and rest points as the sources declare them (the ``:=`` initial values
    of PICK_X .. REST_Z in st_src/config.st, 0 where none is declared): the single source of
    the cycle's defaults."""
    globals_ = project.program.globals
    out: dict[str, Point] = {}
    for key, names in POINT_GLOBALS.items():
        vals = []
        for name in names:
            sym = globals_.get(name)
            init = getattr(sym, "initial", None)
            vals.append(float(init) if isinstance(init, (int, float)) else 0.0)
        out[key] = (vals[0], vals[1], vals[2])
    return out


def write_points(memory: Any, defaults: dict[str, Point], pick: Point | None = None,
                 place: Point | None = None, rest: Point | None = None) -> None:
    """Write the cycle's points into the HMI fields, ``defaults`` for those not given.

    Workaround: the engine does not yet apply the initial values of located variables (the
    fields start at 0), so the declared values are written as the HMI would write them. """
    for key, p in (("pick", pick), ("place", place), ("rest", rest)):
        _write_point(memory, HMI[key], defaults[key] if p is None else p)


def _write_point(memory: Any, addrs: Sequence[str], p: Point) -> None:
    for a, v in zip(addrs, p, strict=True):
        memory[a] = float(v)


def _read_point(memory: Any, addrs: Sequence[str]) -> Point:
    x, y, z = (float(memory[a]) for a in addrs)
    return (x, y, z)


def load_controller(sources: Sequence[str]) -> Any:
    from stvm.project import load

    return load(list(sources))


def run(setup: SimSetup, project: Any = None,
        progress: Callable[[float, str], None] | None = None) -> SimResult:
    """Run the controller against the plant until the cycle completes or ``until_s``."""
    wall0 = time.perf_counter()
    project = project if project is not None else load_controller(setup.sources)
    plc = project.start()
    plant = make_plant(setup.level, setup.plant_config, setup.seed)
    binding = setup.binding or IoBinding.from_plant(plant.config)
    loop = ClosedLoop(plc, plant, binding)
    mem = loop.memory
    # the first scan activates the initial steps only (no transition is tested), and the
    # controller clears HMI requests at the end of every scan: issue commands after it
    loop.step()
    write_points(mem, declared_points(project), setup.pick, setup.place, setup.rest)
    if setup.command == "move":
        if setup.target is None:
            raise ValueError("command 'move' needs a target")
        _write_point(mem, HMI["target"], setup.target)
        mem[HMI["move"]] = True
    elif setup.command == "start":
        mem[HMI["start"]] = True
    points = {k: _read_point(mem, HMI[k]) for k in ("pick", "place", "rest")}
    if setup.command == "move" and setup.target is not None:
        points["target"] = setup.target

    trace = Trace(_columns(binding))
    recorder = _Recorder(mem, plant, binding) if setup.trace else None
    n_max = int(math.ceil(setup.until_s / loop.dt - 1e-9))
    cycles0 = int(mem[HMI["cycles"]])
    done_at: int | None = None
    settle_scans = int(round(setup.settle_s / loop.dt))
    scans = 1
    for k in range(1, n_max):
        loop.step()
        scans = k + 1
        if recorder is not None:
            trace.append(recorder.row(plc.now_ns * 1e-9))
        if progress is not None and k % 20 == 0:
            progress(scans / n_max, f"t={scans * loop.dt:6.1f} s")
        if done_at is None and _finished(mem, setup, cycles0):
            done_at = scans
        if setup.stop_when_done and done_at is not None and scans - done_at >= settle_scans:
            break
    if progress is not None:
        progress(1.0, f"t={scans * loop.dt:6.1f} s")
    return SimResult(
        setup=setup, trace=trace, scans=scans, sim_time_s=scans * loop.dt,
        completed=done_at is not None, final_status=int(mem[HMI["status"]]),
        final_fault=int(mem[HMI["fault"]]), points=points,
        plc_seconds=loop.plc_seconds, plant_seconds=loop.plant_seconds,
        wall_seconds=time.perf_counter() - wall0, plant=plant, plc=plc)


def _finished(mem: Any, setup: SimSetup, cycles0: int) -> bool:
    if setup.command == "start":
        return int(mem[HMI["cycles"]]) > cycles0
    if setup.command == "move":
        return int(mem[HMI["status"]]) == 2
    return False


class _Recorder:
    """Reads one trace row per scan through resolved addresses."""

    def __init__(self, mem: Any, plant: Any, binding: IoBinding) -> None:
        parse = mem.profile.parse
        self.mem = mem
        self.plant = plant
        self.words = [parse(a) for a in ("%MF202", "%MF302", "%MF402", *HMI["act"],
                                         *HMI["dis"], "%MF200", "%MF306", "%MF407")]
        self.douts = [parse(a) for a, _ in binding.digital_outputs]
        self.ao = parse(binding.analog_outputs[0][0]) if binding.analog_outputs else None
        self.s0, self.s1 = parse(HMI["states0"]), parse(HMI["states1"])
        self.hmi = [parse(HMI[k]) for k in ("phase", "status", "fault")]
        self.geom = plant.config.geometry

    def row(self, t: float) -> list[float]:
        mem, plant = self.mem, self.plant
        read = mem.read
        q = plant.q
        tool = kinematics.tool_position(q, self.geom)
        out = [t, math.degrees(q[0]), math.degrees(q[1]), math.degrees(q[2])]
        out += [float(read(a)) for a in self.words]
        out += [1.0 if read(a) else 0.0 for a in self.douts]
        out.append(float(read(self.ao)) if self.ao is not None else 0.0)
        out.append(float(active_step(int(read(self.s0, "unsigned")),
                                     int(read(self.s1, "unsigned")))))
        out += [float(read(a)) for a in self.hmi]
        out.append(1.0 if plant.gripper_closed else 0.0)
        out += [tool[0] * 100.0, tool[1] * 100.0 - Y_OFFSET_CM, tool[2] * 100.0]
        return out
