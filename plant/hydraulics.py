"""Hydraulic component laws and valve actuation (reference/plant.md §3.3, §3.6).

Component equations, written once for both the single-instance path (``MATH`` namespace:
``math`` functions on floats) and the batch path (``NUMPY`` namespace on arrays):

* ``orifice``: regularised turbulent orifice, Q = K*dp/(dp^2 + p_tr^2)^(1/4), K = Cd*A*sqrt(2/rho)
  (Simscape Fixed Orifice form; smooth, odd, finite slope at dp = 0), and its slope.
* ``beta_eff``: effective bulk modulus with entrained air (Simscape Variable Hydraulic Chamber);
  it softens towards vacuum, which models cavitation and keeps pressures bounded below.
* ``relief_flow``: (Q_nom/dp_ov) * softplus(p_s - p_cr) with width w.
* ``fcv_flow``: the pressure-compensated flow valve: Q = K_f*y*orifice(smin(dp, dp_c)); above the
  compensator setting dp_c the flow does not depend on load.
* ``DelayLine`` and ``lag_factor``: valve dead times as a FIFO of (activation time, value) on an
  integer-nanosecond clock, and the exact first-order lag update over a fixed step.
"""

from __future__ import annotations

import math
from collections import deque
from types import SimpleNamespace
from typing import Any

import numpy as np


def _softplus_math(x: float, w: float) -> float:
    z = x / w
    if z > 0.0:
        return w * (z + math.log1p(math.exp(-z)))
    return w * math.log1p(math.exp(z))


def _sigmoid_math(x: float, w: float) -> float:
    z = x / w
    if z >= 0.0:
        return 1.0 / (1.0 + math.exp(-z))
    e = math.exp(z)
    return e / (1.0 + e)


def _where_math(c: Any, a: Any, b: Any) -> Any:
    return a if c else b


def _clip_math(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else (hi if x > hi else x)


def _softplus_np(x: Any, w: float) -> Any:
    return w * np.logaddexp(0.0, x / w)


def _sigmoid_np(x: Any, w: float) -> Any:
    return 0.5 * (1.0 + np.tanh(0.5 * x / w))


MATH = SimpleNamespace(sqrt=math.sqrt, exp=math.exp, cos=math.cos, sin=math.sin, tanh=math.tanh,
                       softplus=_softplus_math, sigmoid=_sigmoid_math, maximum=max,
                       minimum=min, where=_where_math, clip=_clip_math, abs=abs)
NUMPY = SimpleNamespace(sqrt=np.sqrt, exp=np.exp, cos=np.cos, sin=np.sin, tanh=np.tanh,
                        softplus=_softplus_np, sigmoid=_sigmoid_np, maximum=np.maximum,
                        minimum=np.minimum, where=np.where, clip=np.clip, abs=np.abs)


def orifice_k(cd: float, area: float, rho: float) -> float:
    """Flow gain K = Cd*A*sqrt(2/rho) of an orifice of area A (m^2)."""
    return cd * area * math.sqrt(2.0 / rho)


def orifice(k: Any, dp: Any, ptr2: float, xp: Any = MATH) -> Any:
    """Regularised orifice flow (m^3/s) for gain k and pressure drop dp; ptr2 = p_tr^2."""
    return k * dp / xp.sqrt(xp.sqrt(dp * dp + ptr2))


def orifice_slope(k: Any, dp: Any, ptr2: float, xp: Any = MATH) -> Any:
    """dQ/d(dp) of ``orifice``: k*(dp^2/2 + p_tr^2)/(dp^2 + p_tr^2)^(5/4)."""
    r = dp * dp + ptr2
    return k * (0.5 * dp * dp + ptr2) / (r * xp.sqrt(xp.sqrt(r)))


class Oil:
    """beta_eff(p) = E_l*(1 + a*x) / (1 + a*x*E_l/(n*(p_a + p))), x = (p_a/(p_a + p))^(1/n)."""

    def __init__(self, e_l: float, alpha: float, n: float, p_atm: float) -> None:
        self.e_l, self.alpha, self.inv_n, self.n, self.p_atm = e_l, alpha, 1.0 / n, n, p_atm
        self.p_floor = -0.98 * p_atm

    def beta(self, p: Any, xp: Any = MATH) -> Any:
        pab = xp.maximum(p + self.p_atm, 0.02 * self.p_atm)
        x = (self.p_atm / pab) ** self.inv_n
        ax = self.alpha * x
        return self.e_l * (1.0 + ax) / (1.0 + ax * self.e_l / (self.n * pab))


def relief_flow(p_s: Any, q_nom: float, p_cr: float, dp_ov: float, w: float,
                xp: Any = MATH) -> Any:
    return (q_nom / dp_ov) * xp.softplus(p_s - p_cr, w)


def relief_slope(p_s: Any, q_nom: float, p_cr: float, dp_ov: float, w: float,
                 xp: Any = MATH) -> Any:
    return (q_nom / dp_ov) * xp.sigmoid(p_s - p_cr, w)


def fcv_flow(ky: Any, dp: Any, dp_c: float, w: float, ptr2: float, xp: Any = MATH) -> Any:
    """Compensated FCV flow for gain ky = K_f*y; the effective drop is smin(dp, dp_c)."""
    dpe = dp_c - xp.softplus(dp_c - dp, w)
    return orifice(ky, dpe, ptr2, xp)


def fcv_slope(ky: Any, dp: Any, dp_c: float, w: float, ptr2: float, xp: Any = MATH) -> Any:
    dpe = dp_c - xp.softplus(dp_c - dp, w)
    return orifice_slope(ky, dpe, ptr2, xp) * xp.sigmoid(dp_c - dp, w)


def fcv_opening(volts: float, u0: float, u_full: float) -> float:
    """Opening y* in [0, 1] for a command voltage: dead band below u0, linear up to u_full."""
    y = (volts - u0) / (u_full - u0)
    return 0.0 if y < 0.0 else (1.0 if y > 1.0 else y)


def lag_factor(step: float, tau: float) -> float:
    """exp(-h/tau): x_next = x_target + (x - x_target)*lag_factor, exact for a held target."""
    return math.exp(-step / tau) if tau > 0.0 else 0.0


class DelayLine:
    """Dead time as a FIFO: a value written at time t takes effect at t + delay (ns clock)."""

    __slots__ = ("delay_ns", "value", "_queue", "_last")

    def __init__(self, delay: float, value: Any) -> None:
        self.delay_ns = round(delay * 1e9)
        self.value = value
        self._last = value
        self._queue: deque[tuple[int, Any]] = deque()

    def write(self, t_ns: int, value: Any) -> None:
        if value != self._last if not isinstance(value, np.ndarray) else not np.array_equal(
                value, self._last):
            self._queue.append((t_ns + self.delay_ns, value))
            self._last = value

    def advance(self, t_ns: int) -> Any:
        """Apply every queued value due at or before t_ns; return the effective value."""
        q = self._queue
        while q and q[0][0] <= t_ns:
            self.value = q.popleft()[1]
        return self.value

    def take_before(self, t_ns: int) -> list[tuple[int, Any]]:
        """Remove and return the queued (time, value) pairs due strictly before t_ns, in order;
        ``value`` becomes the last of them."""
        q = self._queue
        out = []
        while q and q[0][0] < t_ns:
            out.append(q.popleft())
        if out:
            self.value = out[-1][1]
        return out

    def next_event(self, t_ns: int) -> int | None:
        """Activation time of the next queued value after t_ns, if any."""
        q = self._queue
        return q[0][0] if q else None

    def reset(self, value: Any) -> None:
        self.value = value
        self._last = value
        self._queue.clear()
