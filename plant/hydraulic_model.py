"""Level ``hydraulic``: chamber pressures, orifice flows, relief; stiff (reference/plant.md §3.8).

Integration, per fixed sub-step h (default 1 ms, 150 per 150 ms scan):
1. valve commands leave their dead-time FIFOs at the sub-step boundary (integer-ns clock) and the
   openings take the exact first-order-lag value at the end of the sub-step;
2. hard-stop locks are decided at the start of the sub-step from the free acceleration of a
   joint sitting on its stop (mode inside the equations, §3.4);
3. linearly implicit (Rosenbrock-)Euler: (I - h*J) dx = h*f(x_n, u_{n+1}), with the analytic
   Jacobian of plant.hydraulic_core refreshed every ``jacobian_every`` sub-steps and whenever a
   valve opening moved by more than ``jacobian_valve_change`` or a lock changed; between refreshes
   the factorised inverse is reused;
4. a free joint that crosses a stop during the sub-step is clamped with zero speed (inelastic
   impact); pressures keep the floor -0.98 p_atm;
5. a sub-step with a non-finite result or a pressure jump above ``max_pressure_step`` is redone as
   two half steps with fresh Jacobians (a decision that depends only on the state, so runs stay
   reproducible).

Bookkeeping for the oil balance (§3.11 item 3): boundary flows integrated with the left-point
rule and the stored volume sum (V/beta_eff)*dp, in ``volumes``.
"""

from __future__ import annotations

import math

import numpy as np

from plant.config import PlantConfig
from plant.hydraulic_core import N_STATE, HydraulicCore, hold_pressures
from plant.hydraulics import MATH, DelayLine, fcv_opening, lag_factor
from plant.interface import PRESSURE_KEYS, PlantBase

_VOLUME_KEYS = ("pump", "relief", "unloading", "tank", "storage", "actuators", "leakage")


class HydraulicPlant(PlantBase):
    """Single instance, float arithmetic for the model, numpy for the 15x15 linear algebra."""

    level = "hydraulic"

    def __init__(self, config: PlantConfig | None = None, seed: int = 0) -> None:
        super().__init__(config, seed)
        cfg = self.config
        self.core = HydraulicCore(cfg, MATH)
        a = cfg.actuation
        n = cfg.numerics
        self.h = n.hydraulic_step
        self._h_ns = round(self.h * 1e9)
        self._delays = (a.relay_delay + a.main.dead_time, a.fcv.dead_time,
                        a.relay_delay + a.dcv.dead_time)
        self._taus = (a.main.lag, a.fcv.lag, a.dcv.lag)
        self._lag = [lag_factor(self.h, t) for t in (a.main.lag, a.fcv.lag, a.dcv.lag,
                                                     a.dcv.lag, a.dcv.lag)]
        self._lag_half = [lag_factor(0.5 * self.h, t) for t in (a.main.lag, a.fcv.lag, a.dcv.lag,
                                                                a.dcv.lag, a.dcv.lag)]
        self._jac_every = n.jacobian_every
        self._jac_dv = n.jacobian_valve_change
        self._dp_max = n.max_pressure_step
        c = cfg.circuit
        self._u0, self._ufull = c.fcv_deadband_v, c.fcv_full_v
        self.reset()

    # --- interface --------------------------------------------------------------------------
    def reset(self, q0: np.ndarray | None = None) -> None:
        self._reset_io()
        q = self.initial_q(q0)
        p_idle = 3.0e5
        self.x = [p_idle, 0.5e5, 0.5e5, *hold_pressures(self.core, q, 5.0e5), *q, 0.0, 0.0, 0.0]
        self.valves = [0.0, 0.0, 0.0, 0.0, 0.0]
        self._lines = [DelayLine(self._delays[0], 0.0), DelayLine(self._delays[1], 0.0)] + [
            DelayLine(self._delays[2], 0.0) for _ in range(3)]
        self._free = (1.0, 1.0, 1.0)
        self._inv: np.ndarray | None = None
        self._inv_age = 0
        self._inv_valves = list(self.valves)
        self._inv_free = self._free
        self._last_flows = (0.0, 0.0, 0.0, 0.0)
        self.volumes = dict.fromkeys(_VOLUME_KEYS, 0.0)
        self.substeps = 0
        self.jacobians = 0
        self.fallbacks = 0

    def _command(self, dirs: list[int], main: bool, volts: float) -> None:
        t = self.t_ns
        ln = self._lines
        ln[0].write(t, 1.0 if main else 0.0)
        ln[1].write(t, fcv_opening(volts, self._u0, self._ufull))
        for i in range(3):
            ln[2 + i].write(t, float(dirs[i]))

    @property
    def q(self) -> np.ndarray:
        return np.array(self.x[9:12])

    @property
    def qdot(self) -> np.ndarray:
        return np.array(self.x[12:15])

    def _q_list(self) -> list[float]:
        return self.x[9:12]

    @property
    def pressures(self) -> dict[str, float]:
        return dict(zip(PRESSURE_KEYS, self.x[:9], strict=True))

    @property
    def flows(self) -> dict[str, float]:
        """Boundary flows at the last sub-step (m^3/s), plus per-joint swept flows D*qd."""
        q_p, q_rv, q_unl, q_rt = self._last_flows
        x = self.x
        act = sum(abs(d * x[12 + i]) for i, d in enumerate(self.core.D))
        out = {"pump": q_p, "relief": q_rv, "unloading": q_unl, "fcv": q_rt, "tank": q_rt,
               "actuators": act, "leakage": q_p - q_rv - q_unl - act}
        for i, d in enumerate(self.core.D):
            out[f"joint{i + 1}"] = d * x[12 + i]
        return out

    # --- integration ------------------------------------------------------------------------
    def _advance(self, dt_ns: int) -> None:
        end = self.t_ns + dt_ns
        while self.t_ns < end:
            h_ns = min(self._h_ns, end - self.t_ns)
            self._substep(h_ns)
            self.t_ns += h_ns

    def _locks(self, x: list[float], f: list[float], tau: tuple[float, float, float]) -> None:
        core = self.core
        lo, hi = core.lo, core.hi
        free = [1.0, 1.0, 1.0]
        for i in range(3):
            qi, qdi = x[9 + i], x[12 + i]
            if (qi >= hi[i] and qdi >= 0.0 and f[12 + i] >= 0.0) or (
                    qi <= lo[i] and qdi <= 0.0 and f[12 + i] <= 0.0):
                free[i] = 0.0
                x[12 + i] = 0.0
        self._free = (free[0], free[1], free[2])
        if self._free != (1.0, 1.0, 1.0):
            core.set_accelerations(f, x, tau, self._free)

    def _inverse(self, x: list[float], v: list[float], h: float) -> np.ndarray:
        rows = [[0.0] * N_STATE for _ in range(N_STATE)]

        def add(i: int, j: int, value: float) -> None:
            rows[i][j] += value

        self.core.jacobian(add, x, tuple(v), self._free)
        self.jacobians += 1
        return np.linalg.inv(np.eye(N_STATE) - h * np.array(rows))

    def _substep(self, h_ns: int) -> None:
        lines = self._lines
        t = self.t_ns
        v = self.valves
        lag = self._lag if h_ns == self._h_ns else [
            lag_factor(h_ns * 1e-9, tau) for tau in (self._taus[0], self._taus[1], self._taus[2],
                                                     self._taus[2], self._taus[2])]
        for k in range(5):
            tgt = lines[k].advance(t)
            v[k] = tgt + (v[k] - tgt) * lag[k]
        h = h_ns * 1e-9
        x = self.x
        core = self.core
        f, flows, tau = core.rhs(x, v, (1.0, 1.0, 1.0))
        storage = core.storage
        self._locks(x, f, tau)
        refresh = (self._inv is None or h_ns != self._h_ns or self._inv_age >= self._jac_every
                   or self._free != self._inv_free
                   or max(abs(a - b) for a, b in zip(v, self._inv_valves, strict=True))
                   > self._jac_dv)
        if refresh:
            self._inv = self._inverse(x, v, h)
            self._inv_age = 0
            self._inv_valves = list(v)
            self._inv_free = self._free
        self._inv_age += 1
        new = self._solve(x, f, self._inv, h)
        if new is None:
            self.fallbacks += 1
            new = self._half_steps(x, v, h)
        self._account(x, new, flows, h, storage)
        self.x = new
        self._last_flows = flows
        self.substeps += 1

    def _solve(self, x: list[float], f: list[float], inv: np.ndarray,
               h: float) -> list[float] | None:
        dx = (inv @ np.array(f)).tolist()
        free = self._free
        new = [a + h * b for a, b in zip(x, dx, strict=True)]
        for i in range(3):
            if free[i] == 0.0:
                new[9 + i] = x[9 + i]
                new[12 + i] = 0.0
        dp = max(abs(h * dx[k]) for k in range(9))
        if not math.isfinite(dp) or dp > self._dp_max:
            return None
        self._finish(new)
        return new

    def _finish(self, new: list[float]) -> None:
        core = self.core
        floor = core.oil.p_floor
        for k in range(9):
            if new[k] < floor:
                new[k] = floor
        for i in range(3):
            qi = new[9 + i]
            if qi > core.hi[i]:
                new[9 + i] = core.hi[i]
                new[12 + i] = 0.0
            elif qi < core.lo[i]:
                new[9 + i] = core.lo[i]
                new[12 + i] = 0.0

    def _half_steps(self, x: list[float], v: list[float], h: float) -> list[float]:
        """Deterministic fallback: two half steps, each with a fresh Jacobian."""
        cur = list(x)
        hh = 0.5 * h
        for _ in range(2):
            f, _, tau = self.core.rhs(cur, v, (1.0, 1.0, 1.0))
            self._locks(cur, f, tau)
            inv = self._inverse(cur, v, hh)
            dx = (inv @ np.array(f)).tolist()
            nxt = [a + hh * b for a, b in zip(cur, dx, strict=True)]
            for i in range(3):
                if self._free[i] == 0.0:
                    nxt[9 + i] = cur[9 + i]
                    nxt[12 + i] = 0.0
            self._finish(nxt)
            cur = nxt
        self._inv = None
        return cur

    def _account(self, x: list[float], new: list[float], flows: tuple[float, ...],
                 h: float, storage: list[float]) -> None:
        q_p, q_rv, q_unl, q_rt = flows
        vol = self.volumes
        vol["pump"] += q_p * h
        vol["relief"] += q_rv * h
        vol["unloading"] += q_unl * h
        vol["tank"] += q_rt * h
        core = self.core
        vol["storage"] += sum(storage[k] * (new[k] - x[k]) for k in range(9))
        vol["actuators"] += sum(abs(core.D[i] * (new[9 + i] - x[9 + i])) for i in range(3))
        vol["leakage"] = vol["pump"] - vol["relief"] - vol["unloading"] - vol["actuators"]

