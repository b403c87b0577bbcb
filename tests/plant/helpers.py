"""Shared scenario helpers for the plant tests."""

from __future__ import annotations

import math

MAIN = "%QX0.10"
FCV = "%QW1.0"
J2_UP = "%QX0.6"  # CCW coil of joint 2 (raises)
J2_DOWN = "%QX0.7"
J3_DEC = "%QX0.9"  # CCW coil of joint 3: theta3 decreases (|theta3| increases)
J3_INC = "%QX0.8"
J1_CCW = "%QX0.11"
ALL_COILS = ("%QX0.6", "%QX0.7", "%QX0.8", "%QX0.9", "%QX0.11", "%QX0.12")


def counts(volts: float) -> int:
    return min(4095, max(0, round(volts / 10.0 * 4096)))


def outputs(*coils: str, main: bool = True) -> dict[str, bool]:
    d = dict.fromkeys(ALL_COILS, False)
    d.update(dict.fromkeys(coils, True))
    d[MAIN] = main
    return d


def run(plant, coils, volts, seconds, dt=0.15, main=True):
    plant.set_outputs(outputs(*coils, main=main), {FCV: counts(volts)})
    for _ in range(round(seconds / dt)):
        plant.step(dt)


def deg(x):
    return math.degrees(x)
