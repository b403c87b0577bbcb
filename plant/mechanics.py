"""Rigid-body mechanics of the arm and the joint friction (reference/plant.md §1.10, §3.4).

The closed-form M(q), h(q, qdot) and g(q) of §1.10 (checked there against roboticstoolbox).
Joint 1 is decoupled in M, so accelerations need only a scalar division and a 2x2 solve for
joints 2-3; a locked joint (held at a hard stop) drops out and the other joint of the pair uses
its diagonal term. The functions are written with plain arithmetic and the math-like namespace
``xp`` (``math`` for one instance, ``numpy`` for a batch) so one source serves both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from plant.config import PlantConfig


@dataclass(frozen=True)
class ArmParams:
    """Derived constants of the dynamic model (SI)."""

    a2: float
    i1: float
    i2: float
    i3: float
    m2: float
    m3: float
    lc2: float
    lc3: float
    g: float
    # precombined terms
    k2: float  # I2 + m2*lc2^2
    grav2: float  # g*(m2*lc2 + m3*a2)
    grav3: float  # g*m3*lc3

    @classmethod
    def from_config(cls, cfg: PlantConfig) -> ArmParams:
        a = cfg.arm
        a2, a3 = cfg.geometry.a2, cfg.geometry.a3
        i2 = a.m2 * a2 * a2 / 12.0 if a.i2 is None else a.i2
        i3 = a.m3 * a3 * a3 / 12.0 if a.i3 is None else a.i3
        return cls(a2, a.i1, i2, i3, a.m2, a.m3, a.lc2, a.lc3, a.gravity,
                   i2 + a.m2 * a.lc2 ** 2, a.gravity * (a.m2 * a.lc2 + a.m3 * a2),
                   a.gravity * a.m3 * a.lc3)


def gravity_torque(p: ArmParams, q2: Any, q3: Any, xp: Any = math) -> tuple[Any, Any]:
    """Gravity load g2, g3 (N m); g1 = 0 because the base axis is vertical."""
    c23 = xp.cos(q2 + q3)
    return p.grav2 * xp.cos(q2) + p.grav3 * c23, p.grav3 * c23


def accelerations(p: ArmParams, q2: Any, q3: Any, qd1: Any, qd2: Any, qd3: Any,
                  tau1: Any, tau2: Any, tau3: Any, free1: Any, free2: Any, free3: Any,
                  xp: Any = math) -> tuple[Any, Any, Any]:
    """Joint accelerations from M qdd = tau - h - g, with locked joints held (qdd = 0).

    ``tau`` is the net non-inertial torque from actuators and friction; ``free_i`` is 1.0 for a
    free joint and 0.0 for one locked at a stop (the constraint torque is then implicit).
    """
    c2, s2 = xp.cos(q2), xp.sin(q2)
    c3, s3 = xp.cos(q3), xp.sin(q3)
    c23, s23 = xp.cos(q2 + q3), xp.sin(q2 + q3)
    m3, a2, lc3 = p.m3, p.a2, p.lc3
    u = a2 * c2 + lc3 * c23
    m11 = p.i1 + p.k2 * c2 * c2 + p.i3 * c23 * c23 + m3 * u * u
    m22 = p.i2 + p.i3 + p.m2 * p.lc2 ** 2 + m3 * (a2 * a2 + lc3 * lc3 + 2.0 * a2 * lc3 * c3)
    m23 = p.i3 + m3 * (lc3 * lc3 + a2 * lc3 * c3)
    m33 = p.i3 + m3 * lc3 * lc3
    dm11_2 = (-2.0 * p.k2 * c2 * s2 - 2.0 * p.i3 * c23 * s23
              - 2.0 * m3 * u * (a2 * s2 + lc3 * s23))
    dm11_3 = -2.0 * p.i3 * c23 * s23 - 2.0 * m3 * u * lc3 * s23
    dm22_3 = -2.0 * m3 * a2 * lc3 * s3
    dm23_3 = -m3 * a2 * lc3 * s3
    h1 = qd1 * (dm11_2 * qd2 + dm11_3 * qd3)
    h2 = dm22_3 * qd2 * qd3 + dm23_3 * qd3 * qd3 - 0.5 * dm11_2 * qd1 * qd1
    h3 = -0.5 * dm11_3 * qd1 * qd1 - 0.5 * dm22_3 * qd2 * qd2
    g3 = p.grav3 * c23
    g2 = p.grav2 * c2 + g3
    r1 = tau1 - h1
    r2 = tau2 - h2 - g2
    r3 = tau3 - h3 - g3
    qdd1 = free1 * r1 / m11
    # 2x2 block with locks: a locked joint's row and column are replaced by identity.
    b23 = m23 * free2 * free3
    a22 = m22 * free2 + (1.0 - free2)
    a33 = m33 * free3 + (1.0 - free3)
    r2f = r2 * free2
    r3f = r3 * free3
    det = a22 * a33 - b23 * b23
    qdd2 = (a33 * r2f - b23 * r3f) / det
    qdd3 = (a22 * r3f - b23 * r2f) / det
    return qdd1, qdd2, qdd3


def friction(b: float, tc: float, ws: float, qd: Any, xp: Any = math) -> Any:
    """Viscous plus smoothed Coulomb friction torque b*qd + Tc*tanh(qd/ws) (N m)."""
    return b * qd + tc * xp.tanh(qd / ws)


def friction_slope(b: float, tc: float, ws: float, qd: Any, xp: Any = math) -> Any:
    """d(friction)/d(qd), used in the integrator's Jacobian."""
    t = xp.tanh(qd / ws)
    return b + tc * (1.0 - t * t) / ws


def inertia_diag(p: ArmParams, q2: float, q3: float) -> tuple[float, float, float]:
    """Diagonal of M(q), for diagnostics and the flow model's stall check."""
    c2, c3, c23 = math.cos(q2), math.cos(q3), math.cos(q2 + q3)
    u = p.a2 * c2 + p.lc3 * c23
    m11 = p.i1 + p.k2 * c2 * c2 + p.i3 * c23 * c23 + p.m3 * u * u
    m22 = p.i2 + p.i3 + p.m2 * p.lc2 ** 2 + p.m3 * (p.a2 ** 2 + p.lc3 ** 2
                                                     + 2.0 * p.a2 * p.lc3 * c3)
    return m11, m22, p.i3 + p.m3 * p.lc3 ** 2
