"""Batches follow the single-instance model (same equations, numpy arrays)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from plant import make_batch, make_plant
from tests.plant.helpers import ALL_COILS, FCV, J1_CCW, J2_UP, J3_DEC, MAIN, counts, outputs

SEQ = [([J2_UP], 3.5, 0.9), ([J1_CCW], 5.0, 0.6), ([J3_DEC], 4.0, 1.2), ([], 0.0, 0.6)]


@pytest.mark.parametrize("level,tol_deg", [("flow", 1e-6), ("hydraulic", 1e-3)])
def test_batch_when_same_commands_as_single_then_same_angles(level, tol_deg):
    q0 = np.radians([20.0, 0.0, -120.0])
    single = make_plant(level, seed=3)
    single.reset(q0)
    batch = make_batch(level, 4, seeds=[3, 4, 5, 6])
    batch.reset(q0)
    for coils, volts, secs in SEQ:
        single.set_outputs(outputs(*coils), {FCV: counts(volts)})
        batch.set_outputs(outputs(*coils), {FCV: counts(volts)})
        for _ in range(round(secs / 0.15)):
            single.step(0.15)
            batch.step(0.15)
    assert np.allclose(batch.q, single.q[None, :], atol=math.radians(tol_deg))
    reads = batch.analog_inputs()
    first = single.analog_inputs()
    assert {k: int(v[0]) for k, v in reads.items()} == first


def test_batch_when_instances_get_different_commands_then_they_diverge():
    batch = make_batch("flow", 3)
    batch.reset(np.radians([20.0, 0.0, -90.0]))
    digital = dict.fromkeys(ALL_COILS, np.zeros(3, dtype=bool))
    digital[MAIN] = np.ones(3, dtype=bool)
    digital[J2_UP] = np.array([True, True, False])
    batch.set_outputs(digital, {FCV: np.array([counts(3.5), counts(5.0), counts(5.0)])})
    for _ in range(6):
        batch.step(0.15)
    d = np.degrees(batch.q[:, 1])
    assert d[1] > d[0] > d[2] + 5.0
