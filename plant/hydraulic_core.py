"""Right-hand side and Jacobian of the ``hydraulic`` level (reference/plant.md §3.1-§3.4, §3.8).

State (15 entries, the integrator's x): p_s, p_g, p_r, (p_A, p_B) for joints 1-3 (Pa, gauge),
q1..q3 (rad), qd1..qd3 (rad/s). The valve openings (main valve x_mv, FCV y, DCV spools s_i) are
driven by commands only, so they are advanced exactly outside the stiff solve and enter here as
inputs ``v = (x_mv, y, s1, s2, s3)``.

Circuit (§3.1, meter-out default): pump -> node s (relief and unloading path to tank) -> main valve
-> gallery g -> per joint 4/3 closed-centre DCV -> chambers A/B of the vane actuator -> return
node r -> compensated FCV -> tank. Meter-in puts the FCV between s and g (in series with the main
valve's P->G path) and a fixed return-line orifice after r.

The code is written once for floats (``xp = MATH``) and for arrays of a batch (``xp = NUMPY``);
``free`` holds 1.0 for a free joint and 0.0 for one locked at a hard stop (§3.4: locks are modes
inside the equations, so a locked vane sweeps no volume and its chamber pressure rises to relief).

The Jacobian is analytic and approximate, as §3.8 allows: the orifice-conductance Laplacian of
the pressure nodes, the +-D coupling between chamber pressures and joint speeds, the actuator
torque and friction slopes through M^-1; the derivatives of beta_eff, of the chamber volumes and
of gravity and Coriolis terms are left out.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from plant.config import PlantConfig
from plant.hydraulics import (
    Oil,
    fcv_flow,
    fcv_slope,
    orifice,
    orifice_k,
    orifice_slope,
    relief_flow,
    relief_slope,
)
from plant.mechanics import ArmParams, accelerations

N_STATE = 15
PS, PG, PR = 0, 1, 2
PA = (3, 5, 7)
PB = (4, 6, 8)
Q = (9, 10, 11)
QD = (12, 13, 14)


class HydraulicCore:
    """Parameters and the model equations; stateless apart from configuration."""

    def __init__(self, cfg: PlantConfig, xp: Any) -> None:
        self.xp = xp
        c, oil = cfg.circuit, cfg.oil
        self.oil = Oil(oil.bulk_modulus, oil.air_fraction, oil.polytropic, oil.p_atm)
        self.arm = ArmParams.from_config(cfg)
        self.ptr2 = c.p_transition ** 2
        self.q_th = c.pump_flow_theoretical
        self.c_lp = c.pump_leakage
        self.rv = (c.relief_q_nom, c.relief_crack, c.relief_override, c.relief_width)
        self.k_mv = orifice_k(c.cd, c.main_valve_area, oil.rho)
        self.g_mv = c.main_valve_leakage
        self.meter_in = c.fcv_location == "meter_in"
        self.k_f = c.fcv_max_flow / orifice(1.0, c.fcv_compensation, self.ptr2)
        self.dp_c = c.fcv_compensation
        self.w_c = c.fcv_smin_width
        self.g_f = c.fcv_leakage
        self.k_ret = orifice_k(c.cd, c.return_line_area, oil.rho)
        self.k_d = orifice_k(c.cd, c.dcv_area, oil.rho)
        self.g_l = c.dcv_leakage
        self.vol_s, self.vol_g, self.vol_r = c.volume_pump, c.volume_gallery, c.volume_return
        js = cfg.joints
        self.D = tuple(j.displacement for j in js)
        self.V0 = tuple(j.chamber_volume for j in js)
        self.c_il = tuple(j.cross_leakage for j in js)
        self.eta_d = tuple(j.eta_m * j.displacement for j in js)
        self.b = tuple(j.viscous for j in js)
        self.tc = tuple(j.coulomb for j in js)
        self.ws = cfg.arm.friction_speed
        self.lo = tuple(j.q_min for j in js)
        self.hi = tuple(j.q_max for j in js)

    def volumes(self, q: tuple[Any, Any, Any]) -> list[Any]:
        """Node volumes (m^3) in state order for the pressure entries."""
        out = [self.vol_s, self.vol_g, self.vol_r]
        for i in range(3):
            out.append(self.V0[i] + self.D[i] * (q[i] - self.lo[i]))
            out.append(self.V0[i] + self.D[i] * (self.hi[i] - q[i]))
        return out

    def rhs(self, x: list[Any], v: tuple[Any, ...], free: tuple[Any, Any, Any],
            ) -> tuple[list[Any], tuple[Any, ...], tuple[Any, Any, Any]]:
        """(dx/dt, boundary flows (Q_p, Q_rv, Q_unl, Q_tank), net joint torques)."""
        xp = self.xp
        ptr2 = self.ptr2
        beta = self.oil.beta
        p_s, p_g, p_r = x[0], x[1], x[2]
        x_mv, y = v[0], v[1]
        q_p = self.q_th - self.c_lp * p_s
        q_rv = relief_flow(p_s, *self.rv, xp=xp)
        q_unl = orifice(self.k_mv * (1.0 - x_mv), p_s, ptr2, xp) + self.g_mv * p_s
        if self.meter_in:
            q_sg = (fcv_flow(self.k_f * y * x_mv, p_s - p_g, self.dp_c, self.w_c, ptr2, xp)
                    + self.g_mv * (p_s - p_g))
            q_rt = orifice(self.k_ret, p_r, ptr2, xp)
        else:
            q_sg = orifice(self.k_mv * x_mv, p_s - p_g, ptr2, xp) + self.g_mv * (p_s - p_g)
            q_rt = fcv_flow(self.k_f * y, p_r, self.dp_c, self.w_c, ptr2, xp) + self.g_f * p_r
        f = [0.0] * N_STATE
        # storage coefficients V/beta of the nine nodes, kept for the oil-balance bookkeeping
        st = [0.0] * 9
        into_g = q_sg
        into_r = -q_rt
        taus = []
        g_l, k_d = self.g_l, self.k_d
        for i in range(3):
            p_a, p_b = x[PA[i]], x[PB[i]]
            s = v[2 + i]
            kp = k_d * xp.maximum(s, 0.0)
            kn = k_d * xp.maximum(-s, 0.0)
            q_pa = orifice(kp, p_g - p_a, ptr2, xp) + g_l * (p_g - p_a)
            q_br = orifice(kp, p_b - p_r, ptr2, xp) + g_l * (p_b - p_r)
            q_pb = orifice(kn, p_g - p_b, ptr2, xp) + g_l * (p_g - p_b)
            q_ar = orifice(kn, p_a - p_r, ptr2, xp) + g_l * (p_a - p_r)
            q_ab = self.c_il[i] * (p_a - p_b)
            qd = x[QD[i]]
            d = self.D[i]
            q_i = x[Q[i]]
            v_a = self.V0[i] + d * (q_i - self.lo[i])
            v_b = self.V0[i] + d * (self.hi[i] - q_i)
            sweep = d * qd
            sa = v_a / beta(p_a, xp)
            sb = v_b / beta(p_b, xp)
            st[PA[i]] = sa
            st[PB[i]] = sb
            f[PA[i]] = (q_pa - q_ar - sweep - q_ab) / sa
            f[PB[i]] = (q_pb - q_br + sweep + q_ab) / sb
            into_g = into_g - q_pa - q_pb
            into_r = into_r + q_ar + q_br
            taus.append(self.eta_d[i] * (p_a - p_b) - self.b[i] * qd
                        - self.tc[i] * xp.tanh(qd / self.ws))
            f[Q[i]] = qd * free[i]
        st[PS] = self.vol_s / beta(p_s, xp)
        st[PG] = self.vol_g / beta(p_g, xp)
        st[PR] = self.vol_r / beta(p_r, xp)
        f[PS] = (q_p - q_rv - q_unl - q_sg) / st[PS]
        f[PG] = into_g / st[PG]
        f[PR] = into_r / st[PR]
        self.storage = st
        tau = (taus[0], taus[1], taus[2])
        self.set_accelerations(f, x, tau, free)
        return f, (q_p, q_rv, q_unl, q_rt), tau

    def set_accelerations(self, f: list[Any], x: list[Any], tau: tuple[Any, Any, Any],
                          free: tuple[Any, Any, Any]) -> None:
        a = accelerations(self.arm, x[10], x[11], x[12], x[13], x[14], tau[0], tau[1], tau[2],
                          free[0], free[1], free[2], self.xp)
        f[12], f[13], f[14] = a
        f[9], f[10], f[11] = x[12] * free[0], x[13] * free[1], x[14] * free[2]

    def jacobian(self, add: Callable[[int, int, Any], None], x: list[Any], v: tuple[Any, ...],
                 free: tuple[Any, Any, Any]) -> None:
        """Accumulate the approximate d(dx/dt)/dx: ``add(i, j, value)`` adds to entry (i, j).

        The callback keeps this code shared: a nested list for one instance (numpy element
        access is slow on tiny arrays), ``J[:, i, j] += value`` for a batch.
        """
        xp = self.xp
        ptr2 = self.ptr2
        beta = self.oil.beta
        p_s, p_g, p_r = x[0], x[1], x[2]
        x_mv, y = v[0], v[1]
        vols = self.volumes((x[9], x[10], x[11]))
        cc = [beta(x[k], xp) / vols[k] for k in range(9)]

        def link(a: int, b: int, g: Any) -> None:
            ga = cc[a] * g
            gb = cc[b] * g
            add(a, a, -ga)
            add(a, b, ga)
            add(b, a, gb)
            add(b, b, -gb)

        g_s = (self.c_lp + relief_slope(p_s, *self.rv, xp=xp)
               + orifice_slope(self.k_mv * (1.0 - x_mv), p_s, ptr2, xp) + self.g_mv)
        add(PS, PS, -cc[PS] * g_s)
        if self.meter_in:
            link(PS, PG, fcv_slope(self.k_f * y * x_mv, p_s - p_g, self.dp_c, self.w_c, ptr2, xp)
                 + self.g_mv)
            add(PR, PR, -cc[PR] * orifice_slope(self.k_ret, p_r, ptr2, xp))
        else:
            link(PS, PG, orifice_slope(self.k_mv * x_mv, p_s - p_g, ptr2, xp) + self.g_mv)
            add(PR, PR, -cc[PR] * (fcv_slope(self.k_f * y, p_r, self.dp_c, self.w_c, ptr2, xp)
                                   + self.g_f))
        g_l, k_d = self.g_l, self.k_d
        for i in range(3):
            a, b = PA[i], PB[i]
            p_a, p_b = x[a], x[b]
            s = v[2 + i]
            kp = k_d * xp.maximum(s, 0.0)
            kn = k_d * xp.maximum(-s, 0.0)
            link(PG, a, orifice_slope(kp, p_g - p_a, ptr2, xp) + g_l)
            link(b, PR, orifice_slope(kp, p_b - p_r, ptr2, xp) + g_l)
            link(PG, b, orifice_slope(kn, p_g - p_b, ptr2, xp) + g_l)
            link(a, PR, orifice_slope(kn, p_a - p_r, ptr2, xp) + g_l)
            link(a, b, self.c_il[i])
            add(a, QD[i], -cc[a] * self.D[i] * free[i])
            add(b, QD[i], cc[b] * self.D[i] * free[i])
            add(Q[i], QD[i], free[i])
        # torque and friction slopes through the (masked) inverse mass matrix
        p = self.arm
        q2, q3 = x[10], x[11]
        c2, c3, c23 = xp.cos(q2), xp.cos(q3), xp.cos(q2 + q3)
        u = p.a2 * c2 + p.lc3 * c23
        m11 = p.i1 + p.k2 * c2 * c2 + p.i3 * c23 * c23 + p.m3 * u * u
        m22 = p.i2 + p.i3 + p.m2 * p.lc2 ** 2 + p.m3 * (p.a2 ** 2 + p.lc3 ** 2
                                                         + 2.0 * p.a2 * p.lc3 * c3)
        m23 = p.i3 + p.m3 * (p.lc3 ** 2 + p.a2 * p.lc3 * c3)
        m33 = p.i3 + p.m3 * p.lc3 ** 2
        f1, f2, f3 = free
        b23 = m23 * f2 * f3
        a22 = m22 * f2 + (1.0 - f2)
        a33 = m33 * f3 + (1.0 - f3)
        det = a22 * a33 - b23 * b23
        inv = ((f1 / m11, 0.0, 0.0),
               (0.0, a33 * f2 / det, -b23 * f3 / det),
               (0.0, -b23 * f2 / det, a22 * f3 / det))
        slopes = []
        for i in range(3):
            t = xp.tanh(x[QD[i]] / self.ws)
            slopes.append(self.b[i] + self.tc[i] * (1.0 - t * t) / self.ws)
        for r in range(3):
            for k in range(3):
                m = inv[r][k]
                if isinstance(m, float) and m == 0.0:
                    continue
                add(QD[r], PA[k], m * self.eta_d[k])
                add(QD[r], PB[k], -m * self.eta_d[k])
                add(QD[r], QD[k], -m * slopes[k])


def hold_pressures(core: HydraulicCore, q: list[float], base: float) -> list[float]:
    """Chamber pressures balancing gravity at q around ``base`` Pa (initial condition)."""
    arm = core.arm
    c23 = math.cos(q[1] + q[2])
    loads = (0.0, arm.grav2 * math.cos(q[1]) + arm.grav3 * c23, arm.grav3 * c23)
    out = []
    for i in range(3):
        dp = loads[i] / core.eta_d[i]
        out += [base + 0.5 * dp, base - 0.5 * dp]
    return out
