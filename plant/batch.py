"""Batches: n instances of one level stepped together with numpy (shape (n,) or (n, 3)).

Same equations as the single-instance classes (the hydraulic level shares plant.hydraulic_core
with ``xp = NUMPY``; the flow level repeats the interval law of plant.flow_model with array
operations). All instances share the configuration and therefore the valve dead times, so the
command activation times are common; what differs per instance are commands, states and seeds.
Instance k's sensor noise equals that of a single plant with seed ``seeds[k]``. Batch results
follow the same model (the flow batch also folds FCV activations into its intervals) but need
not be bit-identical to single runs: the hydraulic batch refreshes
its Jacobian when any instance needs it, and array math may round differently.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from plant.config import PlantConfig
from plant.hydraulic_core import N_STATE, HydraulicCore, hold_pressures
from plant.hydraulics import NUMPY, DelayLine, lag_factor, orifice_k
from plant.mechanics import ArmParams
from plant.sensors import BatchPotentiometerBank


class BatchBase:
    level = ""

    def __init__(self, config: PlantConfig | None, seeds: Sequence[int]) -> None:
        self.config = cfg = config or PlantConfig()
        self.n = len(seeds)
        self.sensors = BatchPotentiometerBank(cfg, seeds)
        self._coils = [(j.ccw_coil, j.cw_coil, j.ccw_sign) for j in cfg.joints]
        self._digital: dict[str, np.ndarray] = {}
        self._analog: dict[str, np.ndarray] = {}
        self._vpc = cfg.io.analog_out_full_scale_v / cfg.io.analog_out_counts
        self.t_ns = 0
        c = cfg.circuit
        self._u0, self._ufull = c.fcv_deadband_v, c.fcv_full_v

    def set_outputs(self, digital: Mapping[str, Sequence[bool] | bool],
                    analog: Mapping[str, Sequence[int] | int] | None = None) -> None:
        """Per point an array of n values (or one value for all instances)."""
        n = self.n
        for k, val in digital.items():
            self._digital[k] = np.broadcast_to(np.asarray(val, dtype=bool), (n,))
        for k, val in (analog or {}).items():
            self._analog[k] = np.broadcast_to(np.asarray(val, dtype=float), (n,))
        off = np.zeros(n, dtype=bool)
        dirs = np.zeros((n, 3))
        for i, (ccw, cw, sign) in enumerate(self._coils):
            a = self._digital.get(ccw, off)
            b = self._digital.get(cw, off)
            dirs[:, i] = np.where(a & ~b, sign, np.where(b & ~a, -sign, 0))
        io = self.config.io
        main = self._digital.get(io.main_valve, off).astype(float)
        volts = np.clip(self._analog.get(io.fcv_command, np.zeros(n)) * self._vpc, 0.0,
                        io.analog_out_full_scale_v)
        y = np.clip((volts - self._u0) / (self._ufull - self._u0), 0.0, 1.0)
        self._command(dirs, main, y)

    def _command(self, dirs: np.ndarray, main: np.ndarray, y: np.ndarray) -> None:
        raise NotImplementedError

    def step(self, dt: float) -> None:
        self._advance(round(dt * 1e9))

    def _advance(self, dt_ns: int) -> None:
        raise NotImplementedError

    @property
    def time(self) -> float:
        return self.t_ns * 1e-9

    def analog_inputs(self) -> dict[str, np.ndarray]:
        return self.sensors.read(self.q)


class HydraulicBatch(BatchBase):
    level = "hydraulic"

    def __init__(self, config: PlantConfig | None, seeds: Sequence[int]) -> None:
        super().__init__(config, seeds)
        cfg = self.config
        self.core = HydraulicCore(cfg, NUMPY)
        self.h = cfg.numerics.hydraulic_step
        self._h_ns = round(self.h * 1e9)
        a = cfg.actuation
        taus = (a.main.lag, a.fcv.lag, a.dcv.lag, a.dcv.lag, a.dcv.lag)
        self._lag = [lag_factor(self.h, t) for t in taus]
        self._delays = (a.relay_delay + a.main.dead_time, a.fcv.dead_time) + (
            a.relay_delay + a.dcv.dead_time,) * 3
        self._jac_every = cfg.numerics.jacobian_every
        self._jac_dv = cfg.numerics.jacobian_valve_change
        self._dp_max = cfg.numerics.max_pressure_step
        self.reset()

    def reset(self, q0: np.ndarray | None = None) -> None:
        n = self.n
        if q0 is None:
            q0 = np.radians([j.q0_deg for j in self.config.joints])
        q0 = np.broadcast_to(np.asarray(q0, dtype=float), (n, 3))
        x = [np.full(n, 3.0e5), np.full(n, 0.5e5), np.full(n, 0.5e5)]
        holds = np.array([hold_pressures(self.core, list(q), 5.0e5) for q in q0])
        x += [holds[:, k].copy() for k in range(6)]
        x += [q0[:, i].copy() for i in range(3)] + [np.zeros(n) for _ in range(3)]
        self.x = x
        self.valves = [np.zeros(n) for _ in range(5)]
        self._lines = [DelayLine(d, np.zeros(n)) for d in self._delays]
        self._free = (np.ones(n), np.ones(n), np.ones(n))
        self._inv: np.ndarray | None = None
        self._age = 0
        self._inv_valves = [v.copy() for v in self.valves]
        self._inv_free = tuple(f.copy() for f in self._free)
        self.t_ns = 0
        self.sensors.reset()
        self.jacobians = 0
        self.fallbacks = 0

    def _command(self, dirs: np.ndarray, main: np.ndarray, y: np.ndarray) -> None:
        t = self.t_ns
        self._lines[0].write(t, main.copy())
        self._lines[1].write(t, y.copy())
        for i in range(3):
            self._lines[2 + i].write(t, dirs[:, i].copy())

    @property
    def q(self) -> np.ndarray:
        return np.stack(self.x[9:12], axis=1)

    @property
    def qdot(self) -> np.ndarray:
        return np.stack(self.x[12:15], axis=1)

    @property
    def pressures(self) -> np.ndarray:
        return np.stack(self.x[:9], axis=1)

    def _advance(self, dt_ns: int) -> None:
        end = self.t_ns + dt_ns
        while self.t_ns < end:
            self._substep()
            self.t_ns += self._h_ns

    def _substep(self) -> None:
        h, n = self.h, self.n
        v = self.valves
        for k in range(5):
            tgt = self._lines[k].advance(self.t_ns)
            v[k] = tgt + (v[k] - tgt) * self._lag[k]
        x = self.x
        self._free = self._lock_modes(x, v)
        changed = max(float(np.max(np.abs(a - b))) for a, b in zip(v, self._inv_valves,
                                                                 strict=True))
        lock_changed = any((a != b).any() for a, b in zip(self._free, self._inv_free,
                                                          strict=True))
        if self._inv is None or self._age >= self._jac_every or changed > self._jac_dv \
                or lock_changed:
            self._inv = self._inverse(x, v, self._free, h)
            self._age = 0
            self._inv_valves = [a.copy() for a in v]
            self._inv_free = tuple(a.copy() for a in self._free)
        self._age += 1
        dx = h * np.einsum("nij,nj->ni", self._inv, self._stack(self._f, n))
        dp = np.max(np.abs(dx[:, :9]), axis=1)
        bad = ~np.isfinite(dp) | (dp > self._dp_max)
        new = self._finish(x, dx, self._free)
        if bad.any():
            # deterministic fallback, as in the single model: the offending instances are
            # redone as two half steps with fresh Jacobians (computed for all, then selected)
            half = self._half_steps(x, v, 0.5 * h)
            new = [np.where(bad, a, b) for a, b in zip(half, new, strict=True)]
            self.fallbacks += int(bad.sum())
            self._inv = None
        self.x = new

    @staticmethod
    def _stack(f: list, n: int) -> np.ndarray:
        return np.stack([np.broadcast_to(e, (n,)) for e in f], axis=1)

    def _lock_modes(self, x: list[np.ndarray], v: list[np.ndarray]) -> tuple:
        """Decide the hard-stop locks at the sub-step start (x's speeds of locked joints are
        zeroed in place) and leave the right-hand side with those locks in ``self._f``."""
        core, n = self.core, self.n
        ones = np.ones(n)
        f, _, tau = core.rhs(x, v, (ones, ones, ones))
        free = []
        for i in range(3):
            qi, qdi, ai = x[9 + i], x[12 + i], f[12 + i]
            lock = ((qi >= core.hi[i]) & (qdi >= 0.0) & (ai >= 0.0)) | (
                (qi <= core.lo[i]) & (qdi <= 0.0) & (ai <= 0.0))
            x[12 + i] = np.where(lock, 0.0, qdi)
            free.append(np.where(lock, 0.0, 1.0))
        frees = (free[0], free[1], free[2])
        if any((fr == 0.0).any() for fr in free):
            core.set_accelerations(f, x, tau, frees)
        self._f = f
        return frees

    def _inverse(self, x: list[np.ndarray], v: list[np.ndarray], free: tuple,
                 h: float) -> np.ndarray:
        J = np.zeros((self.n, N_STATE, N_STATE))

        def add(i: int, j: int, value: np.ndarray | float) -> None:
            J[:, i, j] += value

        self.core.jacobian(add, x, tuple(v), free)
        self.jacobians += 1
        return np.linalg.inv(np.eye(N_STATE) - h * J)

    def _finish(self, x: list[np.ndarray], dx: np.ndarray, free: tuple) -> list[np.ndarray]:
        """x + dx with the pressure floor, locked joints held and stop crossings clamped."""
        core = self.core
        new = [x[k] + dx[:, k] for k in range(N_STATE)]
        floor = core.oil.p_floor
        for k in range(9):
            new[k] = np.maximum(new[k], floor)
        for i in range(3):
            fr = free[i]
            qn = np.where(fr == 0.0, x[9 + i], new[9 + i])
            qdn = np.where(fr == 0.0, 0.0, new[12 + i])
            hit = (qn > core.hi[i]) | (qn < core.lo[i])
            new[9 + i] = np.clip(qn, core.lo[i], core.hi[i])
            new[12 + i] = np.where(hit, 0.0, qdn)
        return new

    def _half_steps(self, x: list[np.ndarray], v: list[np.ndarray],
                    hh: float) -> list[np.ndarray]:
        cur = list(x)
        for _ in range(2):
            free = self._lock_modes(cur, v)
            inv = self._inverse(cur, v, free, hh)
            dx = hh * np.einsum("nij,nj->ni", inv, self._stack(self._f, self.n))
            cur = self._finish(cur, dx, free)
        return cur


class FlowBatch(BatchBase):
    """The ``flow`` interval law of plant.flow_model on arrays of n instances."""

    level = "flow"

    def __init__(self, config: PlantConfig | None, seeds: Sequence[int]) -> None:
        super().__init__(config, seeds)
        cfg = self.config
        c, a, js = cfg.circuit, cfg.actuation, cfg.joints
        self._arm = ArmParams.from_config(cfg)
        self._D = np.array([j.displacement for j in js])
        self._eta = np.array([j.eta_m for j in js])
        self._tc = np.array([j.coulomb for j in js])
        self._lo = np.array([j.q_min for j in js])
        self._hi = np.array([j.q_max for j in js])
        ws = cfg.arm.friction_speed
        gl = np.array([c.dcv_leakage + j.cross_leakage for j in js])
        self._gleak = gl
        with np.errstate(divide="ignore"):
            self._drift_den = (np.where(gl > 0, self._eta * self._D ** 2 / gl, np.inf)
                               + np.array([j.viscous + j.coulomb / ws for j in js]))
        self._q_th, self._c_lp = c.pump_flow_theoretical, c.pump_leakage
        self._p_cr, self._ov = c.relief_crack, c.relief_override / c.relief_q_nom
        self._p_avail = c.relief_crack - c.fcv_compensation
        self._qmax, self._tau = c.fcv_max_flow, a.fcv.lag
        self._meter_in = c.fcv_location == "meter_in"
        self._run_k = orifice_k(c.cd, c.dcv_area, cfg.oil.rho) * np.sqrt(1.0 / self._D) / self._D
        self._g_lcl = c.dcv_leakage
        k_mv = orifice_k(c.cd, c.main_valve_area, cfg.oil.rho)
        p_unl = 0.0
        for _ in range(5):
            p_unl = ((self._q_th - self._c_lp * p_unl) / k_mv) ** 2
        self._q_unl = self._q_th - self._c_lp * p_unl
        self._delays = (a.relay_delay + a.dcv.dead_time, a.relay_delay + a.main.dead_time,
                        a.fcv.dead_time)
        self.reset()

    def reset(self, q0: np.ndarray | None = None) -> None:
        n = self.n
        if q0 is None:
            q0 = np.radians([j.q0_deg for j in self.config.joints])
        self._q = np.array(np.broadcast_to(np.asarray(q0, dtype=float), (n, 3)))
        self._qd = np.zeros((n, 3))
        self._y = np.zeros(n)
        self._lines = [DelayLine(d, np.zeros((n, 3)) if k == 0 else np.zeros(n))
                       for k, d in enumerate(self._delays)]
        self.volumes = {k: np.zeros(n) for k in ("pump", "relief", "unloading", "actuators",
                                                 "leakage")}
        self.t_ns = 0
        self.sensors.reset()

    def _command(self, dirs: np.ndarray, main: np.ndarray, y: np.ndarray) -> None:
        t = self.t_ns
        self._lines[0].write(t, dirs.copy())
        self._lines[1].write(t, main.copy())
        self._lines[2].write(t, y.copy())

    @property
    def q(self) -> np.ndarray:
        return self._q.copy()

    @property
    def qdot(self) -> np.ndarray:
        return self._qd.copy()

    def _advance(self, dt_ns: int) -> None:
        t, end = self.t_ns, self.t_ns + dt_ns
        dcv, main_line, fcv = self._lines
        while t < end:
            dirs, main, ys = (ln.advance(t) for ln in self._lines)
            nxt = end
            for ln in (dcv, main_line):
                e = ln.next_event(t)
                if e is not None and e < nxt:
                    nxt = e
            # FCV targets activating inside the interval: a piecewise target schedule with
            # common switch times (as in plant.flow_model)
            T = (nxt - t) * 1e-9
            sched = []
            for te, new in fcv.take_before(nxt):
                sched.append(((te - t) * 1e-9, ys))
                ys = new
            sched.append((T, ys))
            self._interval(T, dirs, main, sched)
            t = nxt
        self.t_ns = end

    def _swept_sched(self, y0: np.ndarray, sched: list[tuple[float, np.ndarray]],
                     el: np.ndarray, t: np.ndarray,
                     qcap: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Swept volume over [el, el + t] of the interval and the opening at el + t, for the
        FCV target schedule ``sched`` (piece ends in s from the interval start); y0 is the
        opening at el. Vector form of plant.flow_model.schedule_volume/schedule_opening."""
        tau = self._tau
        if len(sched) == 1:
            ys = sched[0][1]
            y = ys + (y0 - ys) * np.exp(-t / tau) if tau > 0 else ys
            return self._swept(y0, ys, t, qcap), y
        v = np.zeros(self.n)
        y = y0
        start = 0.0
        for end, ys in sched:
            a = np.maximum(start - el, 0.0)
            d = np.maximum(np.minimum(end - el, t) - a, 0.0)  # time spent in this piece
            v = v + self._swept(y, ys, d, qcap)
            y = ys + (y - ys) * np.exp(-d / tau) if tau > 0 else np.where(d > 0, ys, y)
            start = end
        return v, y

    def _swept(self, y0: np.ndarray, ys: np.ndarray, t: np.ndarray,
               qcap: np.ndarray) -> np.ndarray:
        """Vector form of plant.flow_model.swept_volume."""
        tau, qmax = self._tau, self._qmax
        ysat = qcap / qmax

        def unsat(a: np.ndarray, b: np.ndarray, r: np.ndarray) -> np.ndarray:
            return qmax * (b * r + (a - b) * tau * (1.0 - np.exp(-r / tau)))

        with np.errstate(divide="ignore", invalid="ignore"):
            tc = -tau * np.log((ysat - ys) / (y0 - ys))
        tc = np.where(np.isfinite(tc), tc, 0.0)
        never = (ysat >= y0) & (ysat >= ys)
        always = (ysat <= y0) & (ysat <= ys)
        falling = y0 > ys
        fall = np.where(t <= tc, qcap * t, qcap * tc + unsat(ysat, ys, np.maximum(t - tc, 0.0)))
        tcm = np.minimum(tc, t)
        rise = np.where(t <= tc, unsat(y0, ys, t),
                        unsat(y0, ys, tcm) + qcap * np.maximum(t - tc, 0.0))
        return np.where(never, unsat(y0, ys, t), np.where(always, qcap * t,
                                                          np.where(falling, fall, rise)))

    def _interval(self, T: float, dirs: np.ndarray, main: np.ndarray,
                  sched: list[tuple[float, np.ndarray]]) -> None:
        q, D, lo, hi = self._q, self._D, self._lo, self._hi
        p = self._arm
        c23 = np.cos(q[:, 1] + q[:, 2])
        g3 = p.grav3 * c23
        loads = np.stack([np.zeros(self.n), p.grav2 * np.cos(q[:, 1]) + g3, g3], axis=1)
        rem = np.full(self.n, T)
        on = main > 0.5
        qd = np.zeros_like(q)
        for _ in range(8):  # at most one stop reached per joint and interval
            if not (rem > 1e-12).any():
                break
            s = dirs * on[:, None]
            at_stop = ((s > 0) & (q >= hi)) | ((s < 0) & (q <= lo))
            need = (s * loads + self._tc) / (self._eta * D)
            flowing = (s != 0) & ~at_stop & (need < self._p_avail)
            g_leak = np.where(s == 0, self._g_lcl, np.where(flowing, 0.0, self._gleak)).sum(1)
            w = np.where(flowing, np.sqrt(np.maximum(self._p_avail - need, 0.0)), 0.0)
            wsum = w.sum(1)
            share = w / np.where(wsum > 0, wsum, 1.0)[:, None]
            qcap = self._q_th - (self._c_lp + g_leak) * self._p_cr
            y0 = self._y
            seg = rem.copy()
            el = T - rem
            v, y_end = self._swept_sched(y0, sched, el, seg, qcap)
            v = v * on * (wsum > 0)
            dist = np.where(s > 0, hi - q, q - lo)
            with np.errstate(divide="ignore", invalid="ignore"):
                cross = flowing & (v[:, None] * share / D > dist)
            if cross.any():
                target = np.where(cross, dist * D / np.where(share > 0, share, 1.0), np.inf)
                tgt = target.min(1)
                lo_t, hi_t = np.zeros(self.n), seg.copy()
                for _ in range(50):
                    mid = 0.5 * (lo_t + hi_t)
                    ok = self._swept_sched(y0, sched, el, mid, qcap)[0] >= tgt
                    hi_t = np.where(ok, mid, hi_t)
                    lo_t = np.where(ok, lo_t, mid)
                seg = np.where(np.isfinite(tgt), np.minimum(hi_t, seg), seg)
                v, y_end = self._swept_sched(y0, sched, el, seg, qcap)
                v = v * on * (wsum > 0)
            dq = share * v[:, None] / D
            if self._meter_in:
                run = self._run_k * np.sqrt(np.abs(loads)) * seg[:, None]
                dq = np.where(flowing & (s * loads < 0), np.maximum(dq, run), dq)
            drift = np.where(s == 0, -loads / self._drift_den, 0.0)
            nq = np.clip(q + s * dq + drift * seg[:, None], lo, hi)
            active = seg > 0
            qd = np.where(active[:, None], (nq - q) / np.where(active, seg, 1.0)[:, None], qd)
            q = nq
            den = 1.0 + self._ov * (self._c_lp + g_leak)
            ps_int = (self._p_cr * seg + self._ov * (self._q_th * seg - v)) / den
            v_pump_on = self._q_th * seg - self._c_lp * ps_int
            vol = self.volumes
            vol["pump"] += np.where(on, v_pump_on, self._q_unl * seg)
            vol["actuators"] += v
            vol["leakage"] += np.where(on, g_leak * ps_int, 0.0)
            vol["relief"] += np.where(on, v_pump_on - v - g_leak * ps_int, 0.0)
            vol["unloading"] += np.where(on, 0.0, self._q_unl * seg)
            self._y = y_end
            rem = rem - seg
        self._q = q
        self._qd = qd
