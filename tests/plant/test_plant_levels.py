"""Behaviour checks of reference/plant.md §3.11 run against every fidelity level."""

from __future__ import annotations

import hashlib
import math

import numpy as np
import pytest

from plant import PlantConfig, make_plant
from plant.config import BAR
from tests.plant.helpers import FCV, J1_CCW, J2_DOWN, J2_UP, J3_DEC, J3_INC, counts, outputs, run

LEVELS = ["flow", "hydraulic"]
CFG = PlantConfig()
Q0 = np.radians([20.0, 0.0, -90.0])


def expected_speed(volts: float, joint: int, cfg: PlantConfig = CFG) -> float:
    c = cfg.circuit
    y = (volts - c.fcv_deadband_v) / (c.fcv_full_v - c.fcv_deadband_v)
    return c.fcv_max_flow * y / cfg.joints[joint].displacement


@pytest.fixture(params=LEVELS)
def level(request):
    return request.param


def make(level, cfg=CFG, seed=0, q0=Q0):
    p = make_plant(level, cfg, seed)
    p.reset(q0)
    return p


NO_LEAK = CFG.with_changes(circuit={"dcv_leakage": 0.0, "main_valve_leakage": 0.0,
                                    "fcv_leakage": 0.0},
                           joints=[{"cross_leakage": 0.0}] * 3)


def raise_then_lower(level, cfg):
    p = make(level, cfg)
    run(p, [J2_UP], 3.5, 1.5)
    up = p.qdot[1]
    run(p, [J2_DOWN], 3.5, 1.5)
    return up, p.qdot[1]


def test_plant_when_raising_and_lowering_meter_out_then_speed_symmetric_and_load_independent(level):
    up, down = raise_then_lower(level, NO_LEAK)
    target = expected_speed(3.5, 1)
    assert up == pytest.approx(target, rel=0.01)
    assert -down == pytest.approx(target, rel=0.01)


def test_plant_when_raising_and_lowering_with_default_leakage_then_within_three_percent(level):
    # Leakage between the chambers, the gallery and the shared return manifold takes up to ~3 %
    # of the metered flow from the moving joint (less when raising, more when lowering).
    up, down = raise_then_lower(level, CFG)
    target = expected_speed(3.5, 1)
    assert up == pytest.approx(target, rel=0.035)
    assert -down == pytest.approx(target, rel=0.035)


def test_plant_when_flow_command_above_dead_band_then_speed_proportional(level):
    speeds = []
    for volts in (3.0, 3.5, 4.5):
        p = make(level)
        run(p, [J2_UP], volts, 0.9)
        speeds.append(p.qdot[1] / expected_speed(volts, 1))
    assert max(speeds) / min(speeds) == pytest.approx(1.0, abs=0.03)


def test_plant_when_command_below_dead_band_then_no_motion(level):
    p = make(level, NO_LEAK)
    run(p, [J2_UP], 2.0, 0.6)  # hydraulic: the oil column is compressed first (about 1 deg)
    q_a = p.q[1]
    run(p, [J2_UP], 2.0, 1.5)
    assert abs(p.q[1] - q_a) < math.radians(0.01)


def test_plant_when_all_directional_valves_closed_and_no_leakage_then_no_motion(level):
    p = make(level, NO_LEAK)
    run(p, [], 6.0, 3.0)
    assert np.allclose(p.q, Q0, atol=math.radians(0.01))


def test_plant_when_valves_closed_with_leakage_then_drift_matches_prediction(level):
    p = make(level)
    run(p, [], 0.0, 1.5)
    q_a = p.q[1]
    run(p, [], 0.0, 3.0)
    rate = (p.q[1] - q_a) / 3.0
    j = CFG.joints[1]
    g2 = 9.81 * (3.0 * 0.13 + 2.5 * 0.2604)  # gravity torque at q2 = 0, q3 = -90 deg
    leak = CFG.circuit.dcv_leakage + j.cross_leakage
    predicted = -leak * g2 / (j.eta_m * j.displacement ** 2)
    assert rate == pytest.approx(predicted, rel=0.2)


def test_plant_when_dead_headed_against_stop_then_pump_flow_goes_over_relief(level):
    q0 = np.radians([20.0, 0.0, -134.0])
    p = make(level, q0=q0)
    run(p, [J3_DEC], 5.0, 3.0)
    assert p.q[2] == pytest.approx(CFG.joints[2].q_min, abs=1e-9)
    assert abs(p.qdot[2]) < 1e-9
    f = p.flows
    c = CFG.circuit
    assert f["joint3"] == 0.0
    p_s = p.pressures["p_s"]
    assert p_s == pytest.approx(c.relief_crack + c.relief_override * f["relief"] / c.relief_q_nom,
                                abs=0.5 * BAR)
    assert f["pump"] == pytest.approx(f["relief"] + f["unloading"] + f["tank"], rel=0.01)
    assert f["relief"] > 0.85 * f["pump"]


def test_plant_when_held_against_stop_then_passes_no_fictitious_flow(level):
    q0 = np.radians([20.0, 44.9, -90.0])
    p = make(level, q0=q0)
    run(p, [J2_UP], 4.0, 2.0)
    assert p.q[1] == pytest.approx(CFG.joints[1].q_max, abs=1e-9)
    v0 = dict(p.volumes)
    run(p, [J2_UP], 4.0, 1.5)
    dv = {k: p.volumes[k] - v0[k] for k in v0}
    assert p.q[1] == CFG.joints[1].q_max and p.flows["joint2"] == 0.0
    assert abs(dv["actuators"]) < 0.01 * dv["pump"]  # only the other joints' leakage drift
    assert dv["relief"] > 0.85 * dv["pump"]
    assert dv["relief"] + dv["unloading"] + dv["tank"] + dv["storage"] == pytest.approx(
        dv["pump"], rel=0.005)


def test_plant_when_command_reversed_at_stop_then_leaves_within_two_scans(level):
    q0 = np.radians([20.0, 0.0, -134.0])
    p = make(level, q0=q0)
    run(p, [J3_DEC], 5.0, 1.5)
    p.set_outputs(outputs(J3_INC), {FCV: counts(5.0)})
    p.step(0.15)
    p.step(0.15)
    assert p.q[2] > CFG.joints[2].q_min + math.radians(0.5)


def test_plant_when_main_valve_off_then_pump_unloads_at_low_pressure(level):
    p = make(level)
    run(p, [], 0.0, 1.5, main=False)
    assert p.pressures["p_s"] == pytest.approx(3.0 * BAR, abs=0.5 * BAR)
    assert p.flows["unloading"] == pytest.approx(p.flows["pump"], rel=0.01)


def test_plant_when_any_run_then_oil_mass_balance_closes(level):
    p = make(level)
    run(p, [], 0.0, 0.6, main=False)
    run(p, [J2_UP], 3.5, 1.2)
    run(p, [J1_CCW], 6.0, 0.9)
    run(p, [J3_DEC], 9.0, 2.4)
    run(p, [], 0.0, 0.9)
    v = p.volumes
    out = v["relief"] + v["unloading"] + v["tank"] + v["storage"]
    assert v["actuators"] > 0.0
    assert out == pytest.approx(v["pump"], rel=0.005)


def command_sequence(plant):
    trace = []
    seq = [([J2_UP], 3.5, 0.9), ([], 0.0, 0.3), ([J1_CCW], 5.0, 0.6), ([J3_INC], 4.0, 0.6)]
    for coils, volts, secs in seq:
        plant.set_outputs(outputs(*coils), {FCV: counts(volts)})
        for _ in range(round(secs / 0.15)):
            plant.step(0.15)
            trace.append((tuple(plant.q), tuple(sorted(plant.analog_inputs().items()))))
    return trace


def digest(trace):
    return hashlib.sha256(repr(trace).encode()).hexdigest()


def test_plant_when_rerun_with_same_seed_then_bit_identical(level):
    a = command_sequence(make(level, seed=7))
    b = command_sequence(make(level, seed=7))
    assert digest(a) == digest(b)
    p = make(level, seed=7)
    command_sequence(p)
    p.reset(Q0)
    assert digest(command_sequence(p)) == digest(a)


def test_plant_when_seed_changes_then_only_sensor_readings_change(level):
    a = command_sequence(make(level, seed=1))
    b = command_sequence(make(level, seed=2))
    assert [x[0] for x in a] == [x[0] for x in b]
    assert [x[1] for x in a] != [x[1] for x in b]


AGREE_SEQ = [([], 0.0, 0.6, False), ([J1_CCW], 4.0, 1.5, True), ([], 0.0, 0.3, True),
             ([J2_UP], 3.5, 1.2, True), ([], 0.0, 0.3, False), ([J3_INC], 3.2, 1.5, True),
             ([J2_DOWN], 5.0, 0.9, True), ([], 0.0, 0.9, False)]


def test_levels_when_same_command_sequence_then_final_angles_agree():
    finals = {}
    speeds = {}
    for level in LEVELS:
        p = make(level, q0=np.radians([20.0, 0.0, -120.0]))
        for coils, volts, secs, main in AGREE_SEQ:
            run(p, coils, volts, secs, main=main)
            if coils == [J1_CCW]:
                speeds[level] = p.qdot[0]
        finals[level] = p.q
    # Steady speeds agree closely; the remaining difference is the hydraulic level's oil
    # compliance: a move that starts with a depressurised return side sweeps 1-2 deg extra while
    # the B chamber and the return manifold pressurise (docs/plant.md, "Agreement of the levels").
    assert speeds["hydraulic"] == pytest.approx(speeds["flow"], rel=0.02)
    assert np.allclose(finals["hydraulic"], finals["flow"], atol=math.radians(5.0))


def test_flow_when_valve_target_switches_inside_interval_then_volume_is_exact_integral():
    from plant.flow_model import schedule_opening, schedule_volume
    tau, qmax = 0.05, 6.0e-5
    sched = [(0.010, 0.9), (0.060, 0.05), (0.150, 0.6)]
    for qcap in (1.0, 4.0e-5, 2.0e-5):  # never saturated, saturated for a while, mostly capped
        n = 30_000
        dt = 0.150 / n
        y = 0.3
        vol = 0.0
        for k in range(n):
            t = (k + 0.5) * dt
            ys = next(v for end, v in sched if t <= end)
            y_mid = ys + (y - ys) * math.exp(-0.5 * dt / tau)
            vol += min(qmax * y_mid, qcap) * dt
            y = ys + (y - ys) * math.exp(-dt / tau)
        assert schedule_volume(0.3, sched, tau, 0.150, qmax, qcap) == pytest.approx(vol, rel=1e-6)
        assert schedule_opening(0.3, sched, tau, 0.150) == pytest.approx(y, rel=1e-9)


def test_flow_when_scan_split_at_valve_switch_then_same_motion_as_one_step():
    # The FCV target activating 10 ms into the scan is folded into one interval; stepping to the
    # switch first and then on must give the same motion, up to the loads being taken at the
    # scan start instead of 10 ms in (J3's leakage drift near vertical is the most sensitive).
    whole, split = make("flow"), make("flow")
    for volts in (3.5, 4.8, 3.1, 6.0, 2.0):
        for p in (whole, split):
            p.set_outputs(outputs(J2_UP, J1_CCW), {FCV: counts(volts)})
        whole.step(0.15)
        split.step(0.01)
        split.step(0.14)
    assert np.allclose(whole.q, split.q, rtol=0.0, atol=math.radians(5e-4))
    assert whole.volumes["actuators"] == pytest.approx(split.volumes["actuators"], rel=1e-9)
    assert whole.fcv_opening == pytest.approx(split.fcv_opening, rel=1e-12)


@pytest.mark.parametrize("first,second,joint", [(J2_UP, J2_DOWN, 1), (J3_INC, J3_DEC, 2)])
def test_levels_when_move_starts_pressurised_then_agree_within_a_degree_unlike_from_unloaded(
        first, second, joint):
    # The levels differ by the hydraulic level's pressurisation sweep (docs/plant.md, "Agreement
    # of the levels"): large for a move out of the unloaded state, small for the reversal that
    # follows with the supply on (its outlet chamber was the pressurised inlet).
    moved = {}
    for level in LEVELS:
        p = make(level, q0=np.radians([20.0, 0.0, -100.0]))
        run(p, [], 0.0, 0.6, main=False)
        out = []
        for coil, volts in ((first, 3.5), (second, 3.5)):
            q0 = p.q[joint]
            run(p, [coil], volts, 1.2)
            out.append(math.degrees(p.q[joint] - q0))
        moved[level] = out
    from_unloaded = abs(moved["hydraulic"][0] - moved["flow"][0])
    pressurised = abs(moved["hydraulic"][1] - moved["flow"][1])
    assert abs(moved["flow"][0]) > 10.0 and abs(moved["flow"][1]) > 10.0
    assert from_unloaded > 1.5
    assert pressurised < 1.0
