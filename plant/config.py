"""Typed configuration of the manipulator plant: every parameter in one place.

All values are SI (m, rad, kg, Pa, m^3/s, s) except where the field name says otherwise
(``*_deg`` in degrees, ``*_v`` in volts, ``*_rpm``). Defaults and their sources are listed in
docs/plant.md; the short version is: geometry from the seed's PLC constants (%KF233/240/244),
joint stops from the seed's Table 2.2, potentiometer lines from the seed's chapter 5, and the
hydraulic data are the assumed lab-trainer values of reference/plant.md §3.7 (tagged [A] there:
they need calibrating against a real arm).

``PlantConfig.from_toml(path)`` / ``PlantConfig.from_dict(d)`` build a configuration from nested
tables whose names are the dataclass field names; unknown keys are an error, missing keys keep
their defaults. ``[[joints]]`` is an array of exactly three tables (base, shoulder, elbow).
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

LPM = 1.0e-3 / 60.0  # one litre per minute in m^3/s
BAR = 1.0e5


@dataclass(frozen=True)
class GeometryConfig:
    """DH lengths (reference/plant.md §1.1) and the gripper offset the seed's PLC applies."""

    d1: float = 0.27235
    a2: float = 0.2604
    a3: float = 0.25
    gripper_length: float = 0.165  # G_L = 16.5 cm (%KF90)
    hmi_y_offset: float = 0.093  # Y1 := Y0 + 9.3 cm (PLC section 1)


@dataclass(frozen=True)
class JointConfig:
    """One joint: stops, vane actuator, friction, potentiometer line and coil binding.

    ``pot_slope_deg_per_v``/``pot_offset_deg`` are the seed's chapter-5 line
    theta_deg = slope * v + offset; the plant inverts it to produce the wiper voltage.
    ``ccw_sign`` says which way the CCW coil turns the joint (+1: angle increases). The seed's
    state graph takes the CCW branch when desired >= actual, so CCW increases the angle for
    joints 1 and 2; joint 3 works on |theta3| and theta3 < 0, so its CCW coil (increasing |theta3|)
    decreases theta3 (reference/plant.md §2.7, inferred [I]).
    """

    name: str
    q_min_deg: float
    q_max_deg: float
    displacement: float  # D, m^3/rad
    chamber_volume: float  # V0 per chamber incl. hose, m^3
    cross_leakage: float  # C_il, m^3/(s Pa)
    eta_m: float  # mechanical efficiency
    viscous: float  # b, N m s/rad
    coulomb: float  # T_c, N m
    pot_slope_deg_per_v: float
    pot_offset_deg: float
    ccw_coil: str
    cw_coil: str
    ccw_sign: int
    adc_channel: str
    q0_deg: float  # initial angle used by reset()

    @property
    def q_min(self) -> float:
        return math.radians(self.q_min_deg)

    @property
    def q_max(self) -> float:
        return math.radians(self.q_max_deg)


def _default_joints() -> tuple[JointConfig, JointConfig, JointConfig]:
    return (
        JointConfig("base", -67.0, 113.0, 3.0e-5, 40e-6, 1e-13, 0.95, 2.0, 1.5,
                    -36.28, 214.0, "%QX0.11", "%QX0.12", +1, "%IW1.0", 20.0),
        JointConfig("shoulder", -45.0, 45.0, 4.0e-5, 40e-6, 1e-13, 0.95, 3.0, 2.5,
                    11.94, -42.37, "%QX0.6", "%QX0.7", +1, "%IW1.1", 10.0),
        JointConfig("elbow", -135.0, -45.0, 2.0e-5, 30e-6, 1e-13, 0.95, 1.5, 1.0,
                    -11.71, -21.9, "%QX0.9", "%QX0.8", -1, "%IW1.2", -90.0),
    )


@dataclass(frozen=True)
class ArmConfig:
    """Rigid-body data (reference/plant.md §1.10, §3.7). ``None`` inertias mean m*a^2/12."""

    m2: float = 3.0
    lc2: float = 0.13
    m3: float = 2.5  # link 3 + wrist + gripper
    lc3: float = 0.16
    i1: float = 0.05
    i2: float | None = None
    i3: float | None = None
    gravity: float = 9.81
    friction_speed: float = 0.02  # omega_s of the tanh Coulomb model, rad/s


@dataclass(frozen=True)
class OilConfig:
    rho: float = 870.0
    bulk_modulus: float = 0.8e9  # E_l, liquid + hoses
    air_fraction: float = 0.005  # alpha
    polytropic: float = 1.4  # n
    p_atm: float = 1.01325e5


@dataclass(frozen=True)
class CircuitConfig:
    """Pump, relief, main valve, FCV, DCVs and node volumes (reference/plant.md §3.1, §3.3, §3.7)."""

    cd: float = 0.61
    p_transition: float = 0.2 * BAR  # orifice regularisation p_tr
    pump_displacement: float = 2.0e-6  # m^3/rev
    pump_speed_rpm: float = 1450.0
    pump_leakage: float = 7.7e-13  # C_lp, m^3/(s Pa)
    relief_crack: float = 50.0 * BAR
    relief_override: float = 5.0 * BAR  # extra pressure at nominal flow
    relief_nominal_flow: float | None = None  # None: theoretical pump flow
    relief_width: float = 0.5 * BAR  # softplus width w
    main_valve_area: float = 3.0e-6  # open area of both main-valve paths, m^2
    main_valve_leakage: float = 1e-13  # laminar leakage of a closed main-valve path
    fcv_location: str = "meter_out"  # or "meter_in"
    fcv_max_flow: float = 4.0 * LPM  # at 10 V
    fcv_compensation: float = 8.0 * BAR  # dp_c
    fcv_deadband_v: float = 2.4  # u0
    fcv_full_v: float = 10.0
    fcv_smin_width: float = 0.2 * BAR
    fcv_leakage: float = 1e-14  # closed FCV, m^3/(s Pa)
    return_line_area: float = 20e-6  # meter-in only: return filter/line orifice, m^2
    dcv_area: float = 4.0e-6  # A_d per path when fully shifted
    dcv_leakage: float = 2e-13  # G_l, closed-centre leakage per path
    volume_pump: float = 150e-6
    volume_gallery: float = 50e-6
    volume_return: float = 50e-6

    @property
    def pump_flow_theoretical(self) -> float:
        return self.pump_displacement * self.pump_speed_rpm / 60.0

    @property
    def relief_q_nom(self) -> float:
        q = self.relief_nominal_flow
        return self.pump_flow_theoretical if q is None else q


@dataclass(frozen=True)
class ValveTiming:
    """Dead time and first-order lag of one valve, s (reference/plant.md §3.6)."""

    dead_time: float
    lag: float


@dataclass(frozen=True)
class ActuationConfig:
    """Valve dynamics. Solenoid valves also get the relay operate time added to their dead time."""

    relay_delay: float = 0.010
    dcv: ValveTiming = field(default_factory=lambda: ValveTiming(0.020, 0.015))
    main: ValveTiming = field(default_factory=lambda: ValveTiming(0.020, 0.020))
    fcv: ValveTiming = field(default_factory=lambda: ValveTiming(0.010, 0.050))


@dataclass(frozen=True)
class SensorConfig:
    """Potentiometer chain: wiper voltage -> noise -> clip -> 12-bit ADC (reference/plant.md §3.5)."""

    noise_v: float = 0.003  # sigma per read
    adc_bits: int = 12
    full_scale_v: float = 10.0
    gain_error: tuple[float, float, float] = (0.0, 0.0, 0.0)  # relative, per channel
    offset_error_v: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class IOConfig:
    """Binding of PLC points to plant devices (the coils per joint live in JointConfig)."""

    main_valve: str = "%QX0.10"
    fcv_command: str = "%QW1.0"
    gripper: str = "%QX0.13"
    analog_out_counts: int = 4096  # counts for full_scale_v (0..4095 for 0..10 V)
    analog_out_full_scale_v: float = 10.0


@dataclass(frozen=True)
class GripperConfig:
    close_time: float = 0.5
    open_time: float = 0.3


@dataclass(frozen=True)
class NumericsConfig:
    """Integration settings. ``hydraulic_step`` is the fixed sub-step (reference/plant.md §3.8)."""

    hydraulic_step: float = 1.0e-3
    jacobian_every: int = 10  # refresh at least every N sub-steps
    jacobian_valve_change: float = 0.02  # and whenever a valve opening moved this much
    max_pressure_step: float = 20.0 * BAR  # larger |dp| in one sub-step: redo as two half steps


@dataclass(frozen=True)
class PlantConfig:
    geometry: GeometryConfig = field(default_factory=GeometryConfig)
    joints: tuple[JointConfig, JointConfig, JointConfig] = field(default_factory=_default_joints)
    arm: ArmConfig = field(default_factory=ArmConfig)
    oil: OilConfig = field(default_factory=OilConfig)
    circuit: CircuitConfig = field(default_factory=CircuitConfig)
    actuation: ActuationConfig = field(default_factory=ActuationConfig)
    sensors: SensorConfig = field(default_factory=SensorConfig)
    io: IOConfig = field(default_factory=IOConfig)
    gripper: GripperConfig = field(default_factory=GripperConfig)
    numerics: NumericsConfig = field(default_factory=NumericsConfig)

    def __post_init__(self) -> None:
        if len(self.joints) != 3:
            raise ValueError("PlantConfig.joints needs exactly three joints")
        if self.circuit.fcv_location not in ("meter_out", "meter_in"):
            raise ValueError("circuit.fcv_location must be 'meter_out' or 'meter_in'")
        for j in self.joints:
            if not j.q_min_deg < j.q_max_deg:
                raise ValueError(f"joint {j.name}: q_min_deg must be below q_max_deg")
            if j.ccw_sign not in (-1, 1):
                raise ValueError(f"joint {j.name}: ccw_sign must be +1 or -1")

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> PlantConfig:
        """Build from nested dicts; joints may be partial tables merged over the defaults."""
        data = dict(data)
        joints = data.pop("joints", None)
        cfg = _build(cls, data, cls())
        if joints is not None:
            if len(joints) != 3:
                raise ValueError("[[joints]] needs exactly three tables")
            merged = tuple(_build(JointConfig, j, d) for j, d in zip(joints, cfg.joints, strict=True))
            cfg = dataclasses.replace(cfg, joints=merged)
        return cfg

    @classmethod
    def from_toml(cls, path: str | Path) -> PlantConfig:
        with open(path, "rb") as fh:
            return cls.from_dict(tomllib.load(fh))

    def with_changes(self, **groups: Any) -> PlantConfig:
        """Copy with sub-group fields replaced, e.g. ``with_changes(circuit={"dcv_leakage": 0.0})``.

        ``joints`` takes a list of three dicts (use ``{}`` for a joint left unchanged).
        """
        changes: dict[str, Any] = {}
        for name, values in groups.items():
            if name == "joints":
                changes[name] = tuple(dataclasses.replace(j, **d)
                                      for j, d in zip(self.joints, values, strict=True))
            else:
                changes[name] = dataclasses.replace(getattr(self, name), **values)
        return dataclasses.replace(self, **changes)


def _build(cls: type, data: dict[str, Any], default: Any) -> Any:
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = set(data) - names
    if unknown:
        raise ValueError(f"unknown {cls.__name__} keys: {sorted(unknown)}")
    kwargs: dict[str, Any] = {}
    for name, value in data.items():
        hint = hints[name]
        sub = getattr(default, name)
        if dataclasses.is_dataclass(sub) and isinstance(value, dict):
            kwargs[name] = _build(type(sub), value, sub)
        elif isinstance(value, list) and name != "joints":
            kwargs[name] = tuple(value)
        elif hint is float and isinstance(value, int):
            kwargs[name] = float(value)
        else:
            kwargs[name] = value
    return dataclasses.replace(default, **kwargs)
