"""Level ``flow``: a fast plant without stiff states (reference/plant.md §3.9).

Model choices:
* The pressure-compensated flow valve sets the total actuator flow Q = Q_max*y (y the lagged
  opening after the dead band), capped by what the pump delivers at the relief setting. Each
  open, unblocked, unstalled joint takes a share proportional to sqrt(p_avail - p_need,i), the
  flow law of its DCV paths, and turns at sign*share/D_i (meter-out: independent of load).
* Valve dead times (relay + valve) are FIFOs; the FCV's first-order lag is integrated exactly
  (y is exponential between command activations, so the swept volume has a closed form). DCV and
  main-valve spools act as switches after their dead time: their lag opens the spool past the
  point where the FCV governs the flow within about a millisecond in the hydraulic model.
* A joint is stalled when the pressure its load needs, (s*g_i + T_c)/(eta*D_i), exceeds what is
  left after the compensator (p_cr - dp_c). Meter-in only: a gravity-assisted joint runs away at
  the outlet-orifice limit Cd*A_d*sqrt(2|g_i|/(D_i*rho))/D_i (§3.9).
* Hard stops are part of the motion law: the exact time a joint reaches its stop splits the
  interval, after which that joint takes no flow (so none is invented) and the others share it.
* With its DCV closed (or the main valve off) a loaded joint drifts by leakage at
  -g/(eta*D^2/(G_l + C_il) + b + T_c/omega_s), the steady state of the chamber equations.
* Pressures are algebraic estimates: p_s from the relief line p_cr + dp_ov*Q_rv/Q_nom (or the
  unloading drop when the main valve is off); chambers are shown as the load pressure over p_r.
* Gravity and loads are evaluated at the start of each interval (intervals are <= one scan).
"""

from __future__ import annotations

import math

import numpy as np

from plant.config import PlantConfig
from plant.hydraulics import DelayLine, fcv_opening, orifice_k
from plant.interface import PlantBase
from plant.mechanics import ArmParams


def swept_volume(y0: float, ys: float, tau: float, t: float, qmax: float,
                 qcap: float) -> float:
    """Integral over [0, t] of min(qmax*y(u), qcap), y(u) = ys + (y0 - ys)*exp(-u/tau)."""
    if tau <= 0.0:
        return min(qmax * ys, qcap) * t
    ysat = qcap / qmax
    if ysat >= y0 and ysat >= ys:
        return qmax * (ys * t + (y0 - ys) * tau * (1.0 - math.exp(-t / tau)))
    if ysat <= y0 and ysat <= ys:
        return qcap * t
    tc = -tau * math.log((ysat - ys) / (y0 - ys))
    if y0 > ys:  # starts saturated, falls below at tc
        if t <= tc:
            return qcap * t
        r = t - tc
        return qcap * tc + qmax * (ys * r + (ysat - ys) * tau * (1.0 - math.exp(-r / tau)))
    if t <= tc:  # rises into saturation at tc
        return qmax * (ys * t + (y0 - ys) * tau * (1.0 - math.exp(-t / tau)))
    return (qmax * (ys * tc + (y0 - ys) * tau * (1.0 - math.exp(-tc / tau)))
            + qcap * (t - tc))


def time_for_volume(target: float, y0: float, ys: float, tau: float, t_max: float,
                    qmax: float, qcap: float) -> float:
    """Smallest t in [0, t_max] with swept_volume(t) >= target (bisection; monotone)."""
    lo, hi = 0.0, t_max
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if swept_volume(y0, ys, tau, mid, qmax, qcap) >= target:
            hi = mid
        else:
            lo = mid
    return hi


class FlowPlant(PlantBase):
    """Single-instance ``flow`` level (plain float arithmetic; numpy only at the interface)."""

    level = "flow"

    def __init__(self, config: PlantConfig | None = None, seed: int = 0) -> None:
        super().__init__(config, seed)
        cfg = self.config
        c, a, oil = cfg.circuit, cfg.actuation, cfg.oil
        self._arm = ArmParams.from_config(cfg)
        js = cfg.joints
        self._D = [j.displacement for j in js]
        self._eta = [j.eta_m for j in js]
        self._tc = [j.coulomb for j in js]
        self._lo = [j.q_min for j in js]
        self._hi = [j.q_max for j in js]
        ws = cfg.arm.friction_speed
        self._gleak = [c.dcv_leakage + j.cross_leakage for j in js]
        self._drift_den = [
            (j.eta_m * j.displacement ** 2 / g if g > 0.0 else math.inf) + j.viscous
            + j.coulomb / ws for j, g in zip(js, self._gleak, strict=True)]
        self._q_th = c.pump_flow_theoretical
        self._c_lp = c.pump_leakage
        self._p_cr = c.relief_crack
        self._ov = c.relief_override / c.relief_q_nom  # Pa per m^3/s over the relief
        self._p_avail = c.relief_crack - c.fcv_compensation
        self._qmax = c.fcv_max_flow
        self._u0, self._ufull = c.fcv_deadband_v, c.fcv_full_v
        self._tau = a.fcv.lag
        self._meter_in = c.fcv_location == "meter_in"
        k_run = orifice_k(c.cd, c.dcv_area, oil.rho)
        self._run_k = [k_run * math.sqrt(1.0 / d) / d for d in self._D]  # * sqrt(|g|)
        k_mv = orifice_k(c.cd, c.main_valve_area, oil.rho)
        p_unl = 0.0
        for _ in range(5):
            p_unl = ((self._q_th - self._c_lp * p_unl) / k_mv) ** 2
        self._p_unl = p_unl
        self._g_lcl = c.dcv_leakage
        self._dcv_delay = a.relay_delay + a.dcv.dead_time
        self._main_delay = a.relay_delay + a.main.dead_time
        self._fcv_delay = a.fcv.dead_time
        self.reset()

    # --- interface --------------------------------------------------------------------------
    def reset(self, q0: np.ndarray | None = None) -> None:
        self._reset_io()
        self._q = self.initial_q(q0)
        self._qd = [0.0, 0.0, 0.0]
        self._y = 0.0
        self._dirs_lines = [DelayLine(self._dcv_delay, 0) for _ in range(3)]
        self._main_line = DelayLine(self._main_delay, False)
        self._fcv_line = DelayLine(self._fcv_delay, 0.0)
        self._all_lines = (*self._dirs_lines, self._main_line, self._fcv_line)
        self._p_s = self._p_unl
        self._q_tot = 0.0
        # last interval's mean (pump, relief, unloading, actuators, leakage) flows and the
        # integrated volumes of the same, m^3 (kept as plain floats: this is the hot path)
        self._rates = (0.0, 0.0, 0.0, 0.0, 0.0)
        self._vols = [0.0, 0.0, 0.0, 0.0, 0.0]

    def _command(self, dirs: list[int], main: bool, volts: float) -> None:
        t = self.t_ns
        for line, d in zip(self._dirs_lines, dirs, strict=True):
            line.write(t, d)
        self._main_line.write(t, main)
        self._fcv_line.write(t, fcv_opening(volts, self._u0, self._ufull))

    @property
    def q(self) -> np.ndarray:
        return np.array(self._q)

    @property
    def qdot(self) -> np.ndarray:
        return np.array(self._qd)

    def _q_list(self) -> list[float]:
        return self._q

    @property
    def fcv_opening(self) -> float:
        return self._y

    @property
    def pressures(self) -> dict[str, float]:
        main = self._main_line.value
        p_s = self._p_s
        p_r = min(self._p_avail, self._p_cr) if self._q_tot > 0.0 else 0.0
        g2, g3 = self._loads()
        out = {"p_s": p_s, "p_g": p_s if main else 0.0, "p_r": p_r}
        for i, g in enumerate((0.0, g2, g3)):
            dp = g / (self._eta[i] * self._D[i])
            out[f"p_A{i + 1}"] = p_r + max(dp, 0.0)
            out[f"p_B{i + 1}"] = p_r + max(-dp, 0.0)
        return out

    @property
    def volumes(self) -> dict[str, float]:
        """Integrated volumes, m^3. Balance: pump = relief + unloading + tank + storage."""
        pump, relief, unl, act, leak = self._vols
        return {"pump": pump, "relief": relief, "unloading": unl, "actuators": act,
                "leakage": leak, "tank": act + leak, "storage": 0.0}

    @property
    def flows(self) -> dict[str, float]:
        """Mean flows (m^3/s) over the last interval integrated; joint_i = D_i*qd_i."""
        pump, relief, unl, act, leak = self._rates
        out = {"pump": pump, "relief": relief, "unloading": unl, "actuators": act, "fcv": act,
               "leakage": leak, "tank": act + leak}
        for i in range(3):
            out[f"joint{i + 1}"] = self._D[i] * self._qd[i]
        return out

    # --- integration ------------------------------------------------------------------------
    def _loads(self) -> tuple[float, float]:
        q = self._q
        c23 = math.cos(q[1] + q[2])
        p = self._arm
        return p.grav2 * math.cos(q[1]) + p.grav3 * c23, p.grav3 * c23

    def _advance(self, dt_ns: int) -> None:
        t = self.t_ns
        t_end = t + dt_ns
        lines = self._dirs_lines
        main_line, fcv_line = self._main_line, self._fcv_line
        every = self._all_lines
        while t < t_end:
            nxt = t_end
            for ln in every:
                if ln._queue:
                    ln.advance(t)
                    if ln._queue:
                        e = ln._queue[0][0]
                        if e < nxt:
                            nxt = e
            self._interval((nxt - t) * 1e-9, [lines[0].value, lines[1].value, lines[2].value],
                           main_line.value, fcv_line.value)
            t = nxt
        self.t_ns = t_end

    def _interval(self, T: float, dirs: list[int], main: bool, ys: float) -> None:
        q, D, lo, hi = self._q, self._D, self._lo, self._hi
        g2, g3 = self._loads()
        loads = (0.0, g2, g3)
        vol = self._vols
        qd = [0.0, 0.0, 0.0]
        while T > 0.0:
            flowing: list[int] = []
            weights: list[float] = []
            g_leak = 0.0
            for i in range(3):
                s = dirs[i] if main else 0
                if s == 0:
                    g_leak += self._g_lcl
                    continue
                if (s > 0 and q[i] >= hi[i]) or (s < 0 and q[i] <= lo[i]):
                    g_leak += self._gleak[i]
                    continue
                need = (s * loads[i] + self._tc[i]) / (self._eta[i] * D[i])
                if need >= self._p_avail:
                    g_leak += self._gleak[i]
                    continue
                flowing.append(i)
                weights.append(math.sqrt(self._p_avail - need))
            y0 = self._y
            tau = self._tau
            seg = T
            vflow = 0.0
            if main:
                ov = self._ov
                qcap = self._q_th - (self._c_lp + g_leak) * self._p_cr
                if flowing:
                    wsum = sum(weights)
                    shares = [w / wsum for w in weights]
                    vflow = swept_volume(y0, ys, tau, seg, self._qmax, qcap)
                    # earliest stop reached inside the interval, if any
                    for i, sh in zip(flowing, shares, strict=True):
                        s = dirs[i]
                        dist = (hi[i] - q[i]) if s > 0 else (q[i] - lo[i])
                        if vflow * sh / D[i] > dist:
                            t_hit = time_for_volume(dist * D[i] / sh, y0, ys, tau, seg,
                                                    self._qmax, qcap)
                            if t_hit < seg:
                                seg = t_hit
                    if seg < T:
                        vflow = swept_volume(y0, ys, tau, seg, self._qmax, qcap)
                    for i, sh in zip(flowing, shares, strict=True):
                        s = dirs[i]
                        dq = sh * vflow / D[i]
                        if self._meter_in and s * loads[i] < 0.0:
                            dq = max(dq, self._run_k[i] * math.sqrt(abs(loads[i])) * seg)
                        nq = q[i] + s * dq
                        nq = hi[i] if nq > hi[i] else (lo[i] if nq < lo[i] else nq)
                        qd[i] = (nq - q[i]) / seg
                        q[i] = nq
                den = 1.0 + ov * (self._c_lp + g_leak)
                ps_int = (self._p_cr * seg + ov * (self._q_th * seg - vflow)) / den
                v_pump = self._q_th * seg - self._c_lp * ps_int
                v_leak = g_leak * ps_int
                v_rv = v_pump - vflow - v_leak
                vol[0] += v_pump
                vol[1] += v_rv
                vol[3] += vflow
                vol[4] += v_leak
                self._p_s = ps_int / seg
                self._rates = (v_pump / seg, v_rv / seg, 0.0, vflow / seg, v_leak / seg)
            else:
                v_pump = (self._q_th - self._c_lp * self._p_unl) * seg
                vol[0] += v_pump
                vol[2] += v_pump
                self._p_s = self._p_unl
                self._rates = (v_pump / seg, 0.0, v_pump / seg, 0.0, 0.0)
            self._q_tot = vflow / seg
            for i in range(3):
                if i in flowing or loads[i] == 0.0:
                    continue
                if main and dirs[i] != 0:
                    continue  # stalled or at its stop: held
                w = -loads[i] / self._drift_den[i]
                nq = q[i] + w * seg
                nq = hi[i] if nq > hi[i] else (lo[i] if nq < lo[i] else nq)
                qd[i] = (nq - q[i]) / seg
                q[i] = nq
            self._y = ys + (y0 - ys) * math.exp(-seg / tau) if tau > 0.0 else ys
            T -= seg
            if T < 1e-12:
                break
        self._qd = qd
