"""Potentiometers and the 12-bit 0-10 V analog inputs (reference/plant.md §2.2, §3.5).

Plant side: the wiper voltage is the seed's chapter-5 line inverted, v = (theta_deg - b)/m, with
an optional fixed gain/offset error per channel. Each read adds Gaussian noise from the channel's
own generator, clips to [0, full scale] and quantises: raw = clip(floor(v*4096/10), 0, 4095).

Determinism: one ``numpy.random.Generator(PCG64)`` per channel, spawned from the plant seed with
``SeedSequence``; noise is drawn in blocks (one draw per read, consumed in order) so a run's
numbers depend only on the seed and on how many reads were made, never on the sub-step size.

PLC side helpers (``counts_to_volts``, ``PLC_LINES``) reproduce the constants the seed's program
uses, so tests and the controller can compare like with like.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from plant.config import PlantConfig

_BLOCK = 1024
_DEG = 180.0 / math.pi

# PLC-side conversions (degrees from volts). Joints 1-2: the chapter-5 lines (the listing's
# coefficients were not extracted); joint 3: the listing's |-10.564*V - 30.77| (rungs 0-6).
PLC_LINES: tuple[tuple[float, float, bool], ...] = (
    (-36.28, 214.0, False),
    (11.94, -42.37, False),
    (-10.564, -30.77, True),
)
PLC_VOLTS_PER_COUNT = 0.0024414  # %KF60


def counts_to_volts(raw: int) -> float:
    """The PLC's scaling raw * 0.0024414 V (%KF60, about 10/4096)."""
    return raw * PLC_VOLTS_PER_COUNT


def plc_angle_deg(joint: int, raw: int) -> float:
    """Angle in degrees the seed's PLC computes from a raw count (joint 3 as |theta3|)."""
    m, b, absolute = PLC_LINES[joint]
    deg = m * counts_to_volts(raw) + b
    return abs(deg) if absolute else deg


class PotentiometerBank:
    """Three potentiometers on three ADC channels, with seeded per-read noise."""

    def __init__(self, cfg: PlantConfig, seed: int) -> None:
        s = cfg.sensors
        self.names = tuple(j.adc_channel for j in cfg.joints)
        self._slope = tuple(j.pot_slope_deg_per_v for j in cfg.joints)
        self._offset = tuple(j.pot_offset_deg for j in cfg.joints)
        self._gain = tuple(1.0 + g for g in s.gain_error)
        self._voff = s.offset_error_v
        self._sigma = s.noise_v
        self._fs = s.full_scale_v
        self._levels = 1 << s.adc_bits
        self._scale = self._levels / s.full_scale_v
        self._seed = seed
        self.reset()

    def reset(self) -> None:
        children = np.random.SeedSequence(self._seed).spawn(len(self.names))
        self._rngs = [np.random.Generator(np.random.PCG64(c)) for c in children]
        # every read draws once on every channel, so one position serves all channel blocks
        self._blocks: list[list[float]] = [[] for _ in self.names]
        self._pos = _BLOCK
        self.reads = 0
        self._chan = tuple(zip(self.names, self._offset, self._slope, self._gain, self._voff,
                               strict=True))

    def _refill(self) -> None:
        self._blocks = [rng.standard_normal(_BLOCK).tolist() for rng in self._rngs]
        self._pos = 0

    def voltage(self, ch: int, q_rad: float) -> float:
        """Noise-free wiper voltage of channel ch for a joint angle (rad), before clipping."""
        v = (q_rad * _DEG - self._offset[ch]) / self._slope[ch]
        return v * self._gain[ch] + self._voff[ch]

    def read(self, q: Sequence[float]) -> dict[str, int]:
        """One ADC conversion of every channel (one noise draw each).

        Written out for the three channels (the configuration always has three joints): this
        runs once per PLC scan, and the loop form costs half as much again."""
        self.reads += 1
        (n0, o0, s0, g0, w0), (n1, o1, s1, g1, w1), (n2, o2, s2, g2, w2) = self._chan
        v0 = (q[0] * _DEG - o0) / s0 * g0 + w0
        v1 = (q[1] * _DEG - o1) / s1 * g1 + w1
        v2 = (q[2] * _DEG - o2) / s2 * g2 + w2
        sigma = self._sigma
        if sigma:
            pos = self._pos
            if pos >= _BLOCK:
                self._refill()
                pos = 0
            self._pos = pos + 1
            b0, b1, b2 = self._blocks
            v0 += sigma * b0[pos]
            v1 += sigma * b1[pos]
            v2 += sigma * b2[pos]
        scale = self._scale
        top = self._levels - 1
        x0, x1, x2 = v0 * scale, v1 * scale, v2 * scale
        # int() truncates, which equals floor for x >= 0; negative values clip to 0
        return {n0: 0 if x0 < 0.0 else (top if x0 >= top else int(x0)),
                n1: 0 if x1 < 0.0 else (top if x1 >= top else int(x1)),
                n2: 0 if x2 < 0.0 else (top if x2 >= top else int(x2))}


class BatchPotentiometerBank:
    """The same chain for n instances at once; instance k uses seed ``seeds[k]``.

    Each instance has its own bank of per-channel generators, so instance k of a batch reads the
    same counts as a single plant built with seed ``seeds[k]``.
    """

    def __init__(self, cfg: PlantConfig, seeds: Sequence[int]) -> None:
        self._banks = [PotentiometerBank(cfg, int(s)) for s in seeds]
        self.names = self._banks[0].names
        s = cfg.sensors
        self._slope = np.array([j.pot_slope_deg_per_v for j in cfg.joints])
        self._offset = np.array([j.pot_offset_deg for j in cfg.joints])
        self._gain = 1.0 + np.array(s.gain_error)
        self._voff = np.array(s.offset_error_v)
        self._sigma = s.noise_v
        self._levels = 1 << s.adc_bits
        self._scale = self._levels / s.full_scale_v
        self._n = len(seeds)
        self._noise = np.zeros((self._n, 3))
        self._pos = _BLOCK

    def reset(self) -> None:
        for b in self._banks:
            b.reset()
        self._pos = _BLOCK

    def _refill(self) -> None:
        blocks = np.empty((_BLOCK, self._n, 3))
        for k, bank in enumerate(self._banks):
            for ch in range(3):
                blocks[:, k, ch] = bank._rngs[ch].standard_normal(_BLOCK)
        self._blocks = blocks
        self._pos = 0

    def read(self, q: np.ndarray) -> dict[str, np.ndarray]:
        v = (np.degrees(q) - self._offset) / self._slope * self._gain + self._voff
        if self._sigma:
            if self._pos >= _BLOCK:
                self._refill()
            v = v + self._sigma * self._blocks[self._pos]
            self._pos += 1
        raw = np.clip(np.floor(v * self._scale), 0, self._levels - 1).astype(np.int64)
        return {name: raw[:, ch] for ch, name in enumerate(self.names)}
