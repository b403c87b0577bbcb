"""Kinematics of the seed's 3-joint elbow manipulator (metres and radians throughout).

Everything here follows the *corrected* formulas of reference/plant.md §1, not the seed's
equations (its T-matrices, Jacobian, determinant sign and trajectory formulas have errors, listed
in §1.8). DH table (§1.1): link 1 (a=0, alpha=+pi/2, d=d1), link 2 (a=a2), link 3 (a=a3).

* ``fk(q)``: wrist-centre position o3 (§1.2).
* ``ik(p, elbow)`` / ``ik_all(p)``: closed-form inverse (§1.3) with the front and back (theta1+pi)
  solutions, both elbows; unreachable targets give ``IKResult(reachable=False, reason=...)``.
  With these frames elbow-up is theta3 < 0 (sigma = -1), which is every range the seed quotes.
* ``jacobian(q)``: the 6x3 geometric Jacobian (J_v over J_omega, §1.5), ``jacobian_det`` the
  closed form ``det J_v = -a2*a3*s3*(a2c2 + a3c23)`` (the seed's eq. 3.21 has the wrong sign).
* ``cubic_trajectory`` / ``lspb_trajectory``: the seed's chapter-4 profiles, corrected (§1.7).
* ``tool_to_wrist`` / ``wrist_to_tool``: the radial gripper offset G_L = 16.5 cm, plus
  ``plc_wrist_centre_cm`` which reproduces the seed's PLC arithmetic literally (cm, §1.3/§2.3).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from plant.config import GeometryConfig, JointConfig, PlantConfig

GRIPPER_OFFSET_M = 0.165
HMI_Y_OFFSET_M = 0.093
_GEOM = GeometryConfig()
_TWO_PI = 2.0 * math.pi

Limits = Sequence[tuple[float, float]]


def default_limits() -> list[tuple[float, float]]:
    """Joint stops of the default configuration (seed Table 2.2), radians."""
    return [(j.q_min, j.q_max) for j in PlantConfig().joints]


def limits_from_joints(joints: Sequence[JointConfig]) -> list[tuple[float, float]]:
    return [(j.q_min, j.q_max) for j in joints]


def fk(q: Sequence[float], geom: GeometryConfig = _GEOM) -> np.ndarray:
    """Wrist-centre position (x, y, z) in metres for joint angles q (rad)."""
    q1, q2, q3 = float(q[0]), float(q[1]), float(q[2])
    rho = geom.a2 * math.cos(q2) + geom.a3 * math.cos(q2 + q3)
    return np.array([
        math.cos(q1) * rho,
        math.sin(q1) * rho,
        geom.d1 + geom.a2 * math.sin(q2) + geom.a3 * math.sin(q2 + q3),
    ])


def fk_transform(q: Sequence[float], geom: GeometryConfig = _GEOM) -> np.ndarray:
    """Homogeneous T_3^0 (4x4), the corrected matrix of reference/plant.md §1.2."""
    q1, q2, q3 = float(q[0]), float(q[1]), float(q[2])
    c1, s1 = math.cos(q1), math.sin(q1)
    c23, s23 = math.cos(q2 + q3), math.sin(q2 + q3)
    p = fk(q, geom)
    return np.array([
        [c1 * c23, -c1 * s23, s1, p[0]],
        [s1 * c23, -s1 * s23, -c1, p[1]],
        [s23, c23, 0.0, p[2]],
        [0.0, 0.0, 0.0, 1.0],
    ])


@dataclass(frozen=True)
class IKResult:
    """Outcome of an inverse-kinematics query.

    ``q`` is the joint vector (rad) when ``reachable``; otherwise ``None`` and ``reason`` says why:
    ``"outside workspace"`` (|D| > 1: beyond the annulus |a2-a3| <= |o3 - o1| <= a2+a3) or
    ``"outside joint limits"`` (geometric solutions exist, none inside the stops).
    ``branch`` is ``"front"`` or ``"back"``, ``elbow`` is ``"up"`` (theta3 <= 0) or ``"down"``.
    """

    reachable: bool
    reason: str
    q: np.ndarray | None = None
    elbow: str = ""
    branch: str = ""
    within_limits: bool = False


def _wrap(a: float) -> float:
    """Wrap to (-pi, pi]."""
    a = math.fmod(a + math.pi, _TWO_PI)
    if a <= 0.0:
        a += _TWO_PI
    return a - math.pi


def _fit(a: float, lo: float, hi: float, tol: float) -> float | None:
    """The representative a + 2*pi*k inside [lo - tol, hi + tol], if any."""
    for k in (0, -1, 1, -2, 2):
        b = a + k * _TWO_PI
        if lo - tol <= b <= hi + tol:
            return b
    return None


def _solutions(p: Sequence[float], geom: GeometryConfig,
               q1_ref: float) -> tuple[float, list[tuple[str, float, float, float]]]:
    xc, yc, zc = float(p[0]), float(p[1]), float(p[2])
    r = math.hypot(xc, yc)
    s = zc - geom.d1
    a2, a3 = geom.a2, geom.a3
    d = (r * r + s * s - a2 * a2 - a3 * a3) / (2.0 * a2 * a3)
    if abs(d) > 1.0:
        return d, []
    # r == 0: the wrist centre is on the base axis and theta1 is free; keep the reference angle.
    q1 = math.atan2(yc, xc) if r > 0.0 else q1_ref
    out = []
    for sigma in (-1.0, 1.0):
        q3 = math.atan2(sigma * math.sqrt(max(0.0, 1.0 - d * d)), d)
        k = math.atan2(a3 * math.sin(q3), a2 + a3 * math.cos(q3))
        out.append(("front", q1, _wrap(math.atan2(s, r) - k), q3))
        # The back solution turns the base half a revolution and reaches over with r' = -r.
        out.append(("back", _wrap(q1 + math.pi), _wrap(math.atan2(s, -r) + k), -q3))
    return d, out


def ik_all(p: Sequence[float], geom: GeometryConfig = _GEOM, limits: Limits | None = None,
           q1_ref: float = 0.0, tol: float = 1e-9) -> list[IKResult]:
    """Every geometric solution for wrist-centre p (m), each flagged ``within_limits``.

    The order is (up, front), (up, back), (down, front), (down, back). Empty when unreachable.
    """
    lim = default_limits() if limits is None else list(limits)
    _, sols = _solutions(p, geom, q1_ref)
    results = []
    for branch, q1, q2, q3 in sols:
        # The back solution of elbow-up has theta3 > 0; name the elbow by the sign of theta3.
        name = "up" if q3 <= 0.0 else "down"
        fitted = [_fit(a, lo, hi, tol) for a, (lo, hi) in zip((q1, q2, q3), lim, strict=True)]
        inside = all(f is not None for f in fitted)
        q = np.array([f if f is not None else a
                      for f, a in zip(fitted, (q1, q2, q3), strict=True)])
        results.append(IKResult(True, "", q, name, branch, inside))
    return results


def ik(p: Sequence[float], elbow: str = "up", geom: GeometryConfig = _GEOM,
       limits: Limits | None = None, q_ref: Sequence[float] | None = None,
       tol: float = 1e-9) -> IKResult:
    """Joint angles (rad) placing the wrist centre at p (m) with the requested elbow.

    Among the solutions with that elbow inside the joint limits, the one nearest ``q_ref``
    (default: the front solution first) is returned. ``elbow`` is ``"up"``, ``"down"`` or
    ``"any"``.
    """
    if elbow not in ("up", "down", "any"):
        raise ValueError("elbow must be 'up', 'down' or 'any'")
    q1_ref = float(q_ref[0]) if q_ref is not None else 0.0
    cands = ik_all(p, geom, limits, q1_ref, tol)
    if not cands:
        return IKResult(False, "outside workspace")
    ok = [c for c in cands if c.within_limits and (elbow == "any" or c.elbow == elbow)]
    if not ok:
        return IKResult(False, "outside joint limits")
    if q_ref is not None:
        ref = np.asarray(q_ref, dtype=float)
        ok.sort(key=lambda c: float(np.sum((c.q - ref) ** 2)))
    best = ok[0]
    return IKResult(True, "ok", best.q, best.elbow, best.branch, True)


def jacobian(q: Sequence[float], geom: GeometryConfig = _GEOM) -> np.ndarray:
    """Geometric Jacobian (6x3) of the wrist centre: rows vx, vy, vz, wx, wy, wz (§1.5)."""
    q1, q2, q3 = float(q[0]), float(q[1]), float(q[2])
    c1, s1 = math.cos(q1), math.sin(q1)
    a2, a3 = geom.a2, geom.a3
    c2, s2 = math.cos(q2), math.sin(q2)
    c23, s23 = math.cos(q2 + q3), math.sin(q2 + q3)
    rho = a2 * c2 + a3 * c23
    h = a2 * s2 + a3 * s23
    return np.array([
        [-s1 * rho, -c1 * h, -a3 * c1 * s23],
        [c1 * rho, -s1 * h, -a3 * s1 * s23],
        [0.0, rho, a3 * c23],
        [0.0, s1, s1],
        [0.0, -c1, -c1],
        [1.0, 0.0, 0.0],
    ])


def jacobian_det(q: Sequence[float], geom: GeometryConfig = _GEOM) -> float:
    """det J_v = -a2*a3*sin(q3)*(a2 cos q2 + a3 cos(q2+q3))."""
    q2, q3 = float(q[1]), float(q[2])
    return -geom.a2 * geom.a3 * math.sin(q3) * (geom.a2 * math.cos(q2)
                                                 + geom.a3 * math.cos(q2 + q3))


def singularity_kind(q: Sequence[float], geom: GeometryConfig = _GEOM,
                     tol: float = 1e-9) -> str:
    """``"elbow"`` (arm stretched or folded, s3 = 0), ``"base-axis"`` (wrist centre on z0),
    ``"elbow+base-axis"`` or ``""`` when regular."""
    q2, q3 = float(q[1]), float(q[2])
    kinds = []
    if abs(math.sin(q3)) < tol:
        kinds.append("elbow")
    if abs(geom.a2 * math.cos(q2) + geom.a3 * math.cos(q2 + q3)) < tol:
        kinds.append("base-axis")
    return "+".join(kinds)


def is_singular(q: Sequence[float], geom: GeometryConfig = _GEOM, tol: float = 1e-9) -> bool:
    return singularity_kind(q, geom, tol) != ""


def joint_velocity(q: Sequence[float], v: Sequence[float],
                   geom: GeometryConfig = _GEOM) -> np.ndarray:
    """q_dot = J_v^-1 v for a wrist-centre velocity v (m/s); raises near a singularity."""
    if is_singular(q, geom, 1e-6):
        raise ValueError(f"singular configuration ({singularity_kind(q, geom, 1e-6)})")
    return np.linalg.solve(jacobian(q, geom)[:3], np.asarray(v, dtype=float))


# --- trajectories (reference/plant.md §1.7) -----------------------------------------------------

def cubic_trajectory(q0: float | Sequence[float], qf: float | Sequence[float], tf: float,
                     t: float | Sequence[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic point-to-point profile with zero end velocities: (q, qdot, qddot) at times t.

    q = q0 + 3*Delta*(t/tf)^2 - 2*Delta*(t/tf)^3, written as a blend (1-h)*q0 + h*qf so that
    q(0) = q0 and q(tf) = qf hold exactly in floating point. Times outside [0, tf] are held at
    the ends. Shapes broadcast: scalar or per-joint q0/qf against a time vector gives (T, n).
    """
    if tf <= 0.0:
        raise ValueError("tf must be positive")
    q0a, qfa = np.asarray(q0, dtype=float), np.asarray(qf, dtype=float)
    tau = np.clip(np.asarray(t, dtype=float), 0.0, tf) / tf
    tau = tau[..., None] if q0a.ndim else tau
    h = tau * tau * (3.0 - 2.0 * tau)
    delta = qfa - q0a
    q = (1.0 - h) * q0a + h * qfa
    qd = delta * 6.0 * tau * (1.0 - tau) / tf
    qdd = delta * (6.0 - 12.0 * tau) / (tf * tf)
    return q, qd, qdd


def lspb_blend_time(delta: float, tf: float, accel: float) -> float:
    """t_b, the root of a*t_b^2 - a*tf*t_b + Delta = 0 with a and Delta of the same sign."""
    a = abs(accel)
    dist = abs(delta)
    if dist == 0.0:
        return 0.0
    if not a > 0.0 or a < 4.0 * dist / (tf * tf):
        raise ValueError("LSPB blend acceleration too small: need |a| >= 4|Delta|/tf^2")
    return tf / 2.0 - math.sqrt(max(0.0, a * a * tf * tf - 4.0 * a * dist)) / (2.0 * a)


def _lspb_scalar(q0: float, qf: float, tf: float, t: np.ndarray, accel: float | None,
                 velocity: float | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    delta = qf - q0
    if delta == 0.0:
        z = np.zeros_like(t)
        return z + q0, z, z
    sgn = 1.0 if delta > 0.0 else -1.0
    if velocity is not None:
        v = abs(velocity)
        if not (abs(delta) / v < tf <= 2.0 * abs(delta) / v):
            raise ValueError("LSPB velocity must satisfy |Delta|/V < tf <= 2|Delta|/V")
        tb = (v * tf - abs(delta)) / v
        a = v / tb
    else:
        a = abs(accel) if accel is not None else 6.0 * abs(delta) / (tf * tf)
        tb = lspb_blend_time(delta, tf, a)
    a *= sgn
    q = np.empty_like(t)
    qd = np.empty_like(t)
    qdd = np.empty_like(t)
    s1 = t <= tb
    s3 = t > tf - tb
    s2 = ~(s1 | s3)
    q[s1] = q0 + 0.5 * a * t[s1] ** 2
    qd[s1] = a * t[s1]
    qdd[s1] = a
    q[s2] = q0 + a * tb * (t[s2] - tb / 2.0)
    qd[s2] = a * tb
    qdd[s2] = 0.0
    rem = tf - t[s3]
    q[s3] = qf - 0.5 * a * rem ** 2
    qd[s3] = a * rem
    qdd[s3] = -a
    return q, qd, qdd


def lspb_trajectory(q0: float | Sequence[float], qf: float | Sequence[float], tf: float,
                    t: float | Sequence[float], accel: float | Sequence[float] | None = None,
                    velocity: float | Sequence[float] | None = None,
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Linear segment with parabolic blends (trapezoidal velocity): (q, qdot, qddot) at t.

    Give the blend acceleration ``accel`` (|a| >= 4|Delta|/tf^2) or the cruise ``velocity``
    (|Delta|/V < tf <= 2|Delta|/V); with neither, |a| = 6|Delta|/tf^2 (t_b ~ tf/5). Ends are
    exact: q(0) = q0, q(tf) = qf, zero velocity at both. Per-joint inputs give shape (T, n).
    """
    if tf <= 0.0:
        raise ValueError("tf must be positive")
    q0a, qfa = np.atleast_1d(np.asarray(q0, dtype=float)), np.atleast_1d(np.asarray(qf, dtype=float))
    tt = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, tf)
    n = q0a.size
    acc = np.broadcast_to(np.asarray(accel if accel is not None else np.nan, float), (n,))
    vel = np.broadcast_to(np.asarray(velocity if velocity is not None else np.nan, float), (n,))
    cols = [_lspb_scalar(float(q0a[i]), float(qfa[i]), tf, tt,
                         None if math.isnan(acc[i]) else float(acc[i]),
                         None if math.isnan(vel[i]) else float(vel[i])) for i in range(n)]
    out = tuple(np.stack([c[k] for c in cols], axis=-1) for k in range(3))
    scalar_q = np.ndim(q0) == 0
    scalar_t = np.ndim(t) == 0
    if scalar_q:
        out = tuple(o[..., 0] for o in out)
    if scalar_t:
        out = tuple(o[0] for o in out)
    return out  # type: ignore[return-value]


# --- gripper offset (reference/plant.md §1.3 "Wrist-centre from the tool point") ---------------

def tool_to_wrist(p_tool: Sequence[float], gripper_length: float = GRIPPER_OFFSET_M) -> np.ndarray:
    """Wrist centre for a horizontal gripper pointing radially: o_c = p - G_L*(cos t1, sin t1, 0).

    theta1 is the azimuth of the tool point (metres in, metres out).
    """
    x, y, z = (float(v) for v in p_tool)
    t1 = math.atan2(y, x)
    return np.array([x - gripper_length * math.cos(t1), y - gripper_length * math.sin(t1), z])


def wrist_to_tool(o_c: Sequence[float], q1: float,
                  gripper_length: float = GRIPPER_OFFSET_M) -> np.ndarray:
    """Tool point of the radial gripper for wrist centre o_c and base angle q1 (rad)."""
    x, y, z = (float(v) for v in o_c)
    return np.array([x + gripper_length * math.cos(q1), y + gripper_length * math.sin(q1), z])


def tool_position(q: Sequence[float], geom: GeometryConfig = _GEOM) -> np.ndarray:
    """Tool point for joint angles q (wrist centre plus the radial gripper offset)."""
    return wrist_to_tool(fk(q, geom), float(q[0]), geom.gripper_length)


def plc_wrist_centre_cm(x0_cm: float, y0_cm: float, z0_cm: float, angle_rad: float,
                        gripper_cm: float = 16.5, y_offset_cm: float = 9.3,
                        ) -> tuple[float, float, float]:
    """The seed PLC's section-1 arithmetic, literally (centimetres, as the PLC computes).

    ``Y1 := Y0 + 9.3; XC := X1 + G_L*COS(a); YC := Y1 - G_L*SIN(a); ZC := Z0``. The listing never
    assigns X1, taken here as X0. This matches ``tool_to_wrist`` only when a = pi - theta1 (or it is
    a sign bug; the listing does not say what %MF2008 holds). Kept for PLC-faithful comparisons.
    """
    y1 = y0_cm + y_offset_cm
    return (x0_cm + gripper_cm * math.cos(angle_rad), y1 - gripper_cm * math.sin(angle_rad),
            z0_cm)
