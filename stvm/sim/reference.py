"""Python transcriptions of the controller's arithmetic, used as test oracles for ``st_src/``.

Each function restates in Python what one ST POU computes, from the same sources (the Twido
PID law of reference/twido.md section 2, the seed's calibration lines of reference/plant.md
section 2.2, the corrected inverse kinematics of section 1.3), so a test can feed the ST and the
transcription the same inputs and demand the same outputs. REAL stores are rounded to binary32
(``stvm.stdlib.values.to_real``) where the ST stores a REAL, so the comparison can be exact on
the INT outputs.

Units: centimetres and degrees, as in ``st_src/`` (the HMI frame is the base frame shifted by
Y_OFFSET_CM along y).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from stvm.stdlib.values import round_to_int, to_real

# --- calibration (st_src/calibration.st) ----------------------------------------------------
VOLTS_PER_COUNT = 0.0024414  # %KF60
PLC_LINES: tuple[tuple[float, float, bool], ...] = (
    (-36.28, 214.0, False),   # joint 1, chapter 5
    (11.94, -42.37, False),   # joint 2, chapter 5
    (-10.564, -30.77, True),  # joint 3, the listing's line, |.|
)


def plc_angle(joint: int, counts: int) -> float:
    """The REAL angle (degrees) the PLC computes from a raw count; joint 3 gives |theta3|."""
    slope, offset, absolute = PLC_LINES[joint]
    volts = to_real(to_real(float(counts)) * to_real(VOLTS_PER_COUNT))
    deg = to_real(to_real(to_real(slope) * volts) + to_real(offset))
    return abs(deg) if absolute else deg


def plc_angle_int(joint: int, counts: int) -> int:
    """The integer degrees the PID and the state graph compare (REAL_TO_INT, ties to even)."""
    return round_to_int(plc_angle(joint, counts))


# --- the Twido PID (st_src/pid.st) ----------------------------------------------------------
@dataclass
class TwidoPidRef:
    """One PID instance: TwidoSuite units (Kp x0.01, Ti and Td in 0.1 s, Ts in 0.01 s)."""

    kp: int = 5000
    ti: int = 12000
    td: int = 0
    ts: int = 2
    out_min: int = 1023
    out_max: int = 1440
    u: float = 0.0
    e1: float = 0.0
    e2: float = 0.0

    def reset(self) -> None:
        self.u = to_real(float(self.out_min))
        self.e1 = self.e2 = 0.0

    def step(self, enable: bool, direct: bool, sp: int, pv: int) -> int:
        """One execution; returns OUT. Disabled: reset, OUT = 0."""
        lo, hi = to_real(float(self.out_min)), to_real(float(self.out_max))
        if not enable:
            self.reset()
            return 0
        e0 = to_real(float(pv) - float(sp)) if direct else to_real(float(sp) - float(pv))
        kp = to_real(self.kp * 0.01)
        dterm = to_real(self.td * 10.0 / self.ts) if self.ts > 0 else 0.0
        if self.ti != 0:
            u = to_real(self.u + kp * ((e0 - self.e1) + self.ts / (10.0 * self.ti) * e0
                                       + dterm * (e0 - 2.0 * self.e1 + self.e2)))
        else:
            u = to_real(kp * (e0 + dterm * (e0 - self.e1)) + 5000.0)
        self.u = lo if u < lo else (hi if u > hi else u)
        self.e2, self.e1 = self.e1, e0
        return round_to_int(self.u)


# --- inverse kinematics (st_src/kinematics.st) ----------------------------------------------
D1_CM, A2_CM, A3_CM = 27.235, 26.04, 25.0
GRIPPER_CM = 16.5
Y_OFFSET_CM = 9.3
#: The joint windows a target must fall in: the seed's Table 2.2 stops less 3, 3 and 5 degrees.
IK_LIMITS_DEG: tuple[tuple[float, float], ...] = ((-64.0, 110.0), (-42.0, 42.0), (-130.0, -50.0))

IK_OK, IK_OUTSIDE_WORKSPACE, IK_OUTSIDE_LIMITS = 0, 1, 2


@dataclass(frozen=True)
class IkRef:
    status: int
    theta: tuple[float, float, float]


def ik_reference(x: float, y: float, z: float) -> IkRef:
    """Front, elbow-up solution for a tool point in the HMI frame (cm); float64 throughout."""
    xb, yb = x, y + Y_OFFSET_CM
    rt = math.hypot(xb, yb)
    if rt <= GRIPPER_CM:
        return IkRef(IK_OUTSIDE_WORKSPACE, (0.0, 0.0, 0.0))
    xc, yc = xb - GRIPPER_CM * xb / rt, yb - GRIPPER_CM * yb / rt
    r, s = math.hypot(xc, yc), z - D1_CM
    d = (r * r + s * s - A2_CM ** 2 - A3_CM ** 2) / (2.0 * A2_CM * A3_CM)
    if abs(d) > 1.0:
        return IkRef(IK_OUTSIDE_WORKSPACE, (0.0, 0.0, 0.0))
    s3 = -math.sqrt(1.0 - d * d)
    t1 = math.degrees(math.atan2(yc, xc))
    t3 = math.degrees(math.atan2(s3, d))
    t2 = math.degrees(math.atan2(s, r) - math.atan2(A3_CM * s3, A2_CM + A3_CM * d))
    theta = (t1, t2, t3)
    inside = all(lo <= t <= hi for t, (lo, hi) in zip(theta, IK_LIMITS_DEG, strict=True))
    return IkRef(IK_OK if inside else IK_OUTSIDE_LIMITS, theta)


def hmi_to_base_m(p_cm: tuple[float, float, float]) -> tuple[float, float, float]:
    """A tool point in the HMI frame (cm) as a base-frame point in metres (plant's units)."""
    return (p_cm[0] / 100.0, (p_cm[1] + Y_OFFSET_CM) / 100.0, p_cm[2] / 100.0)


def base_m_to_hmi(p_m: tuple[float, float, float]) -> tuple[float, float, float]:
    return (p_m[0] * 100.0, p_m[1] * 100.0 - Y_OFFSET_CM, p_m[2] * 100.0)
