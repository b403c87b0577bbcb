"""Batches follow the single-instance model (same equations, numpy arrays)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from plant import PlantConfig, make_batch, make_plant
from tests.plant.helpers import ALL_COILS, FCV, J1_CCW, J2_UP, J3_DEC, MAIN, counts, outputs

SEQ = [([J2_UP], 3.5, 0.9), ([J1_CCW], 5.0, 0.6), ([J3_DEC], 4.0, 1.2), ([], 0.0, 0.6)]


@pytest.mark.parametrize("level,tol_deg", [("flow", 1e-9), ("hydraulic", 1e-3)])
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


def test_flow_batch_when_valve_command_changes_every_scan_and_stop_reached_then_matches_single():
    # FCV activations inside the scan (folded into the interval) plus a stop hit mid-scan.
    q0 = np.radians([20.0, 30.0, -120.0])
    single = make_plant("flow", seed=3)
    single.reset(q0)
    batch = make_batch("flow", 2, seeds=[3, 4])
    batch.reset(q0)
    for k in range(12):
        volts = 6.3 - 0.25 * k
        for p in (single, batch):
            p.set_outputs(outputs(J2_UP, J1_CCW), {FCV: counts(volts)})
            p.step(0.15)
    assert single.q[1] == pytest.approx(math.radians(45.0), abs=1e-12)  # J2 at its stop
    assert np.allclose(batch.q, single.q[None, :], rtol=0.0, atol=math.radians(1e-9))
    assert batch.volumes["actuators"][0] == pytest.approx(single.volumes["actuators"], rel=1e-12)


def test_hydraulic_batch_when_sub_steps_exceed_pressure_jump_then_halves_them_like_single():
    # A 2 bar limit makes the valve-opening transients take the fallback (two half steps).
    cfg = PlantConfig().with_changes(numerics={"max_pressure_step": 2e5})
    q0 = np.radians([20.0, 0.0, -120.0])
    single = make_plant("hydraulic", cfg, seed=3)
    single.reset(q0)
    batch = make_batch("hydraulic", 2, cfg, seeds=[3, 4])
    batch.reset(q0)
    for coils, volts, scans in [([J2_UP], 3.5, 2), ([J3_DEC], 8.0, 1)]:
        for p in (single, batch):
            p.set_outputs(outputs(*coils), {FCV: counts(volts)})
            for _ in range(scans):
                p.step(0.15)
    assert single.fallbacks > 0
    assert batch.fallbacks == 2 * single.fallbacks
    assert np.allclose(batch.q, single.q[None, :], rtol=0.0, atol=math.radians(1e-6))
