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
import struct
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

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
        self._last_outputs: tuple[int, ...] | None = None
        plc.add_io(self)

    def on_inputs(self, plc: Any) -> None:
        t0 = time.perf_counter()
        self.ports.latch(self.plant.analog_inputs(), self.plant.digital_inputs())
        self.plant_seconds += time.perf_counter() - t0

    def on_outputs(self, plc: Any, dt_ns: int) -> None:
        t0 = time.perf_counter()
        image = self.ports.output_image()
        if image != self._last_outputs:
            # the plant treats a repeated command as a no-op, so skipping it is exact
            self._last_outputs = image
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
    of PICK_X .. REST_Z in st_src/config.st, 0 where none is declared). The engine writes
    them into the fields at a cold start; this reads them from the checked program, for tests
    and reports."""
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


def write_points(memory: Any, pick: Point | None = None, place: Point | None = None,
                 rest: Point | None = None) -> None:
    """Write the given points into the HMI fields, as the HMI would; a point not given keeps
    what the field holds (at a cold start, the initial value st_src/config.st declares)."""
    for key, p in (("pick", pick), ("place", place), ("rest", rest)):
        if p is not None:
            _write_point(memory, HMI[key], p)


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
    write_points(mem, setup.pick, setup.place, setup.rest)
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
    cycles_word = word_reader(mem, HMI["cycles"] if setup.command == "start" else HMI["status"])
    cycles0 = cycles_word()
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
        if done_at is None and setup.command != "none" and (
                cycles_word() > cycles0 if setup.command == "start" else cycles_word() == 2):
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


def word_reader(mem: Any, address: str) -> Callable[[], int]:
    """A reader of one signed 16-bit word resolved once (no address parsing per scan)."""
    a = mem.profile.parse(address)
    if a.width != 16:
        raise ValueError(f"{address} is not a 16-bit word")
    store, offset = mem.store(a.store), a.offset
    return lambda: ((store[offset] ^ 0x8000) - 0x8000)


def _float32_pair(store: Any, offset: int) -> Callable[[], float]:
    unpack, pack = struct.Struct("<f").unpack, struct.Struct("<HH").pack
    return lambda: unpack(pack(store[offset], store[offset + 1]))[0]


class _Recorder:
    """One trace row per scan, read straight from the image's stores (addresses resolved once).

    The tool point is the plant's forward kinematics (``plant.kinematics.tool_position``: the
    wrist centre plus the radial gripper) written out with ``math``, because a per-row numpy
    call would cost more than the scan it records.
    """

    def __init__(self, mem: Any, plant: Any, binding: IoBinding) -> None:
        parse = mem.profile.parse

        def reader(text: str) -> Callable[[], float]:
            a = parse(text)
            store, offset = mem.store(a.store), a.offset
            if a.kind == "real":
                return _float32_pair(store, offset)
            if a.width == 1:
                return lambda: 1.0 if store[offset] else 0.0
            if a.width == 16:
                return lambda: float((store[offset] ^ 0x8000) - 0x8000)
            return lambda: float(mem.read(a))

        self.plant = plant
        self.readers = [reader(a) for a in (*HMI["plc_deg"], *HMI["act"], *HMI["dis"],
                                            *HMI["sp_deg"])]
        self.readers += [reader(a) for a, _ in binding.digital_outputs]
        self.ao = reader(binding.analog_outputs[0][0]) if binding.analog_outputs else None
        s0, s1 = parse(HMI["states0"]), parse(HMI["states1"])
        self.s0, self.s1 = (mem.store(s0.store), s0.offset), (mem.store(s1.store), s1.offset)
        self.hmi = [reader(HMI[k]) for k in ("phase", "status", "fault")]
        g = plant.config.geometry
        self.geom = (g.d1, g.a2, g.a3, g.gripper_length)

    def row(self, t: float) -> list[float]:
        q1, q2, q3 = (float(v) for v in self.plant.q)
        d1, a2, a3, grip = self.geom
        reach = a2 * math.cos(q2) + a3 * math.cos(q2 + q3) + grip
        out = [t, math.degrees(q1), math.degrees(q2), math.degrees(q3)]
        out += [r() for r in self.readers]
        out.append(self.ao() if self.ao is not None else 0.0)
        (st0, o0), (st1, o1) = self.s0, self.s1
        out.append(float(active_step(st0[o0], st1[o1])))
        out += [r() for r in self.hmi]
        out.append(1.0 if self.plant.gripper_closed else 0.0)
        out += [math.cos(q1) * reach * 100.0, math.sin(q1) * reach * 100.0 - Y_OFFSET_CM,
                (d1 + a2 * math.sin(q2) + a3 * math.sin(q2 + q3)) * 100.0]
        return out
