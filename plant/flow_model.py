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
* A new FCV target that becomes active inside an interval does not split it: y is piecewise
  exponential with a known switch time, so the swept volume over the interval is the sum of the
  closed forms of the pieces (``schedule_volume``). Only DCV and main-valve activations and hard
  stops, which change which joints take flow, end an interval.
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
from collections import deque

import numpy as np

from plant.config import PlantConfig
from plant.hydraulics import orifice_k
from plant.interface import PlantBase
from plant.mechanics import ArmParams

_exp = math.exp


def swept_volume(y0: float, ys: float, tau: float, t: float, qmax: float,
                 qcap: float) -> float:
    """Integral over [0, t] of min(qmax*y(u), qcap), y(u) = ys + (y0 - ys)*exp(-u/tau)."""
    if tau <= 0.0:
        return min(qmax * ys, qcap) * t
    ysat = qcap / qmax
    if ysat >= y0 and ysat >= ys:
        if y0 == ys:
            return qmax * ys * t
        return qmax * (ys * t + (y0 - ys) * tau * (1.0 - _exp(-t / tau)))
    if ysat <= y0 and ysat <= ys:
        return qcap * t
    tc = -tau * math.log((ysat - ys) / (y0 - ys))
    if y0 > ys:  # starts saturated, falls below at tc
        if t <= tc:
            return qcap * t
        r = t - tc
        return qcap * tc + qmax * (ys * r + (ysat - ys) * tau * (1.0 - _exp(-r / tau)))
    if t <= tc:  # rises into saturation at tc
        return qmax * (ys * t + (y0 - ys) * tau * (1.0 - _exp(-t / tau)))
    return (qmax * (ys * tc + (y0 - ys) * tau * (1.0 - _exp(-tc / tau)))
            + qcap * (t - tc))


def lagged(y0: float, ys: float, tau: float, t: float) -> float:
    """Exact first-order lag: y after t seconds from y0 towards the held target ys."""
    return ys + (y0 - ys) * _exp(-t / tau) if tau > 0.0 else ys


def schedule_volume(y0: float, sched: list[tuple[float, float]], tau: float, t: float,
                    qmax: float, qcap: float) -> float:
    """``swept_volume`` when the lag target changes inside [0, t].

    ``sched`` lists (end_k, target_k) with increasing ends: target_k holds until end_k. The
    volume is the sum of the closed forms of the pieces (y is continuous at each switch).
    """
    v = 0.0
    start = 0.0
    y = y0
    for end, ys in sched:
        if t <= end:
            return v + swept_volume(y, ys, tau, t - start, qmax, qcap)
        d = end - start
        v += swept_volume(y, ys, tau, d, qmax, qcap)
        y = lagged(y, ys, tau, d)
        start = end
    return v


def schedule_opening(y0: float, sched: list[tuple[float, float]], tau: float,
                     t: float) -> float:
    """The lagged opening at time t under the target schedule ``sched``."""
    start = 0.0
    y = y0
    for end, ys in sched:
        if t <= end:
            return lagged(y, ys, tau, t - start)
        y = lagged(y, ys, tau, end - start)
        start = end
    return y


def schedule_shift(sched: list[tuple[float, float]], t: float,
                   rest: float) -> list[tuple[float, float]]:
    """The schedule seen from time t on; the last piece ends at ``rest`` (the time left)."""
    out = [(end - t, ys) for end, ys in sched[:-1] if end > t]
    out.append((rest, sched[-1][1]))
    return out


def time_for_volume(target: float, y0: float, sched: list[tuple[float, float]], tau: float,
                    t_max: float, qmax: float, qcap: float) -> float:
    """Smallest t in [0, t_max] with schedule_volume(t) >= target (bisection; monotone)."""
    lo, hi = 0.0, t_max
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if schedule_volume(y0, sched, tau, mid, qmax, qcap) >= target:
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
        self._arm = arm = ArmParams.from_config(cfg)
        self._grav2, self._grav3 = arm.grav2, arm.grav3
        js = cfg.joints
        self._D = [j.displacement for j in js]
        self._eta = [j.eta_m for j in js]
        self._etad = [j.eta_m * j.displacement for j in js]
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
        self._q_unl = self._q_th - self._c_lp * p_unl
        self._g_lcl = c.dcv_leakage
        self._dcv_delay = round((a.relay_delay + a.dcv.dead_time) * 1e9)
        self._main_delay = round((a.relay_delay + a.main.dead_time) * 1e9)
        self._fcv_delay = round(a.fcv.dead_time * 1e9)
        self.reset()

    # --- interface --------------------------------------------------------------------------
    def reset(self, q0: np.ndarray | None = None) -> None:
        self._reset_io()
        self._q = self.initial_q(q0)
        self._qd = [0.0, 0.0, 0.0]
        self._y = 0.0
        # dead-time FIFOs of (activation time ns, value): DCV spools (one tuple for the three
        # joints, they share the delay), main valve, FCV target opening; and the values in force
        self._dcv_q: deque[tuple[int, tuple[int, int, int]]] = deque()
        self._main_q: deque[tuple[int, bool]] = deque()
        self._fcv_q: deque[tuple[int, float]] = deque()
        self._dirs_now: tuple[int, int, int] = (0, 0, 0)
        self._main_now = False
        self._ys = 0.0
        self._dirs_cmd: list[int] | None = None
        self._dirs_last: tuple[int, int, int] = (0, 0, 0)
        self._main_last = False
        self._ys_last = 0.0
        # last interval: (length s, pump, relief, unloading, actuator and leakage volumes m^3,
        # time integral of p_s); integrated volumes of the same (plain floats: the hot path)
        self._last = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        self._vols = [0.0, 0.0, 0.0, 0.0, 0.0]

    def _command(self, dirs: list[int], main: bool, volts: float) -> None:
        t = self.t_ns
        if dirs is not self._dirs_cmd:  # PlantBase makes a new list when the coils change
            self._dirs_cmd = dirs
            d = (dirs[0], dirs[1], dirs[2])
            if d != self._dirs_last:
                self._dirs_last = d
                self._dcv_q.append((t + self._dcv_delay, d))
        if main != self._main_last:
            self._main_last = main
            self._main_q.append((t + self._main_delay, main))
        y = (volts - self._u0) / (self._ufull - self._u0)
        y = 0.0 if y < 0.0 else (1.0 if y > 1.0 else y)
        if y != self._ys_last:
            self._ys_last = y
            self._fcv_q.append((t + self._fcv_delay, y))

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
    def _p_s(self) -> float:
        seg = self._last[0]
        return self._last[6] / seg if self._main_now and seg > 0.0 else self._p_unl

    @property
    def pressures(self) -> dict[str, float]:
        main = self._main_now
        p_s = self._p_s
        p_r = min(self._p_avail, self._p_cr) if self._last[4] > 0.0 else 0.0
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
        seg, *vols = self._last[:6]
        pump, relief, unl, act, leak = (v / seg for v in vols) if seg > 0.0 else (0.0,) * 5
        out = {"pump": pump, "relief": relief, "unloading": unl, "actuators": act, "fcv": act,
               "leakage": leak, "tank": act + leak}
        for i in range(3):
            out[f"joint{i + 1}"] = self._D[i] * self._qd[i]
        return out

    # --- integration ------------------------------------------------------------------------
    def _loads(self) -> tuple[float, float]:
        q = self._q
        c23 = math.cos(q[1] + q[2])
        g3 = self._grav3 * c23
        return self._grav2 * math.cos(q[1]) + g3, g3

    def _advance(self, dt_ns: int) -> None:
        t = self.t_ns
        t_end = t + dt_ns
        dcv_q, main_q, fcv_q = self._dcv_q, self._main_q, self._fcv_q
        while t < t_end:
            while dcv_q and dcv_q[0][0] <= t:
                self._dirs_now = dcv_q.popleft()[1]
            while main_q and main_q[0][0] <= t:
                self._main_now = main_q.popleft()[1]
            while fcv_q and fcv_q[0][0] <= t:
                self._ys = fcv_q.popleft()[1]
            nxt = t_end
            if dcv_q and dcv_q[0][0] < nxt:
                nxt = dcv_q[0][0]
            if main_q and main_q[0][0] < nxt:
                nxt = main_q[0][0]
            T = (nxt - t) * 1e-9
            if fcv_q and fcv_q[0][0] < nxt:
                # FCV targets activating inside the interval: a piecewise target schedule
                sched = []
                ys = self._ys
                while fcv_q and fcv_q[0][0] < nxt:
                    te, new = fcv_q.popleft()
                    sched.append(((te - t) * 1e-9, ys))
                    ys = new
                sched.append((T, ys))
                self._ys = ys
                self._interval(T, sched)
            else:
                self._interval(T, None)
            t = nxt
        self.t_ns = t_end

    def _interval(self, T: float, sched: list[tuple[float, float]] | None) -> None:
        """Advance T seconds with the switch states in force; ``sched``: FCV target schedule
        inside the interval (None: the target ``self._ys`` holds throughout)."""
        q, D, lo, hi = self._q, self._D, self._lo, self._hi
        dirs = self._dirs_now
        main = self._main_now
        c23 = math.cos(q[1] + q[2])
        g3 = self._grav3 * c23
        loads = (0.0, self._grav2 * math.cos(q[1]) + g3, g3)
        vol = self._vols
        tau = self._tau
        ys = self._ys
        qmax = self._qmax
        while True:
            qd = [0.0, 0.0, 0.0]
            y0 = self._y
            seg = T
            vflow = 0.0
            flowing: list[int] = []
            if main:
                weights: list[float] = []
                g_leak = 0.0
                p_avail = self._p_avail
                for i in (0, 1, 2):
                    s = dirs[i]
                    if s == 0:
                        g_leak += self._g_lcl
                        continue
                    if (q[i] >= hi[i]) if s > 0 else (q[i] <= lo[i]):
                        g_leak += self._gleak[i]
                        continue
                    need = (s * loads[i] + self._tc[i]) / self._etad[i]
                    if need >= p_avail:
                        g_leak += self._gleak[i]
                        continue
                    flowing.append(i)
                    weights.append(math.sqrt(p_avail - need))
                qcap = self._q_th - (self._c_lp + g_leak) * self._p_cr
                if flowing:
                    if len(flowing) == 1:
                        shares = [1.0]
                    else:
                        wsum = sum(weights)
                        shares = [w / wsum for w in weights]
                    if sched is None:
                        vflow = swept_volume(y0, ys, tau, seg, qmax, qcap)
                    else:
                        vflow = schedule_volume(y0, sched, tau, seg, qmax, qcap)
                    # earliest stop reached inside the interval, if any
                    for i, sh in zip(flowing, shares, strict=True):
                        dist = (hi[i] - q[i]) if dirs[i] > 0 else (q[i] - lo[i])
                        if vflow * sh / D[i] > dist:
                            t_hit = time_for_volume(dist * D[i] / sh, y0,
                                                    sched or [(T, ys)], tau, seg, qmax, qcap)
                            if t_hit < seg:
                                seg = t_hit
                    if seg < T:
                        vflow = (swept_volume(y0, ys, tau, seg, qmax, qcap) if sched is None
                                 else schedule_volume(y0, sched, tau, seg, qmax, qcap))
                    for i, sh in zip(flowing, shares, strict=True):
                        s = dirs[i]
                        dq = sh * vflow / D[i]
                        if self._meter_in and s * loads[i] < 0.0:
                            dq = max(dq, self._run_k[i] * math.sqrt(abs(loads[i])) * seg)
                        qi = q[i]
                        nq = qi + s * dq
                        nq = hi[i] if nq > hi[i] else (lo[i] if nq < lo[i] else nq)
                        qd[i] = (nq - qi) / seg
                        q[i] = nq
                ov = self._ov
                ps_int = ((self._p_cr * seg + ov * (self._q_th * seg - vflow))
                          / (1.0 + ov * (self._c_lp + g_leak)))
                v_pump = self._q_th * seg - self._c_lp * ps_int
                v_leak = g_leak * ps_int
                v_rv = v_pump - vflow - v_leak
                vol[0] += v_pump
                vol[1] += v_rv
                vol[3] += vflow
                vol[4] += v_leak
                self._last = (seg, v_pump, v_rv, 0.0, vflow, v_leak, ps_int)
            else:
                v_pump = self._q_unl * seg
                vol[0] += v_pump
                vol[2] += v_pump
                self._last = (seg, v_pump, 0.0, v_pump, 0.0, 0.0, 0.0)
            for i in (1, 2):  # joint 1 carries no gravity load: it never drifts
                if main and dirs[i] != 0:
                    continue  # flowing, stalled or at its stop: held
                if loads[i] == 0.0:
                    continue
                qi = q[i]
                nq = qi - loads[i] / self._drift_den[i] * seg
                nq = hi[i] if nq > hi[i] else (lo[i] if nq < lo[i] else nq)
                qd[i] = (nq - qi) / seg
                q[i] = nq
            if sched is None:
                self._y = ys + (y0 - ys) * _exp(-seg / tau) if tau > 0.0 else ys
            else:
                self._y = schedule_opening(y0, sched, tau, seg)
            T -= seg
            if T < 1e-12:
                break
            if sched is not None:
                sched = schedule_shift(sched, seg, T)
        self._qd = qd
