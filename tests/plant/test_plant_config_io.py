"""Configuration loading, I/O binding, sensors and gripper."""

from __future__ import annotations

import math

import numpy as np
import pytest

from plant import PlantConfig, make_plant
from plant.sensors import PotentiometerBank, plc_angle_deg
from tests.plant.helpers import FCV, J2_DOWN, J2_UP, counts, outputs, run


def test_config_when_loaded_from_toml_then_overrides_merge_over_defaults(tmp_path):
    path = tmp_path / "plant.toml"
    path.write_text('[circuit]\nrelief_crack = 6e6\nfcv_location = "meter_in"\n'
                    '[actuation.fcv]\nlag = 0.02\n'
                    '[[joints]]\n[[joints]]\nq_max_deg = 40\n[[joints]]\nccw_coil = "%QX0.1"\n')
    cfg = PlantConfig.from_toml(path)
    assert cfg.circuit.relief_crack == 6e6 and cfg.circuit.fcv_location == "meter_in"
    assert cfg.actuation.fcv.lag == 0.02 and cfg.actuation.fcv.dead_time == 0.010
    assert cfg.joints[1].q_max_deg == 40.0 and cfg.joints[1].q_min_deg == -45.0
    assert cfg.joints[2].ccw_coil == "%QX0.1" and cfg.joints[0] == PlantConfig().joints[0]


def test_config_when_unknown_key_then_rejected():
    with pytest.raises(ValueError, match="unknown"):
        PlantConfig.from_dict({"circuit": {"relief_crak": 1.0}})
    with pytest.raises(ValueError):
        PlantConfig.from_dict({"circuit": {"fcv_location": "sideways"}})


def test_sensors_when_angle_read_then_counts_follow_inverse_calibration_line():
    cfg = PlantConfig().with_changes(sensors={"noise_v": 0.0})
    bank = PotentiometerBank(cfg, 0)
    q = np.radians([50.0, 10.0, -100.0])
    raw = bank.read(q)
    for ch, (name, joint) in enumerate(zip(bank.names, cfg.joints, strict=True)):
        v = (math.degrees(q[ch]) - joint.pot_offset_deg) / joint.pot_slope_deg_per_v
        assert raw[name] == math.floor(v * 409.6)
    # theta2 = -45 deg is below 0 V on the calibration line: the ADC saturates at 0
    assert bank.read(np.radians([0.0, -45.0, -90.0]))["%IW1.1"] == 0
    assert plc_angle_deg(1, raw["%IW1.1"]) == pytest.approx(10.0, abs=0.05)


def test_sensors_when_noise_on_then_spread_matches_sigma_and_seed_repeats():
    q = np.radians([50.0, 10.0, -100.0])
    a = PotentiometerBank(PlantConfig(), 5)
    reads = np.array([a.read(q)["%IW1.0"] for _ in range(4000)])
    assert reads.std() / 409.6 == pytest.approx(0.003, rel=0.15)
    b = PotentiometerBank(PlantConfig(), 5)
    assert [b.read(q)["%IW1.0"] for _ in range(4000)] == reads.tolist()


@pytest.mark.parametrize("level", ["flow", "hydraulic"])
def test_plant_when_both_coils_of_a_joint_on_then_spool_centred_and_counted(level):
    p = make_plant(level)
    p.reset(np.radians([20.0, 0.0, -90.0]))
    run(p, [J2_UP, J2_DOWN], 5.0, 0.6)
    assert p.invalid_coil_events == 1
    assert abs(p.q[1]) < math.radians(0.5)


def test_gripper_when_commanded_then_closes_after_delay():
    p = make_plant("flow")
    d = outputs(main=False)
    d["%QX0.13"] = True
    p.set_outputs(d, {FCV: counts(0)})
    for _ in range(3):
        p.step(0.15)
    assert not p.gripper_closed
    p.step(0.15)
    assert p.gripper_closed
    d["%QX0.13"] = False
    p.set_outputs(d, {})
    p.step(0.15)
    assert p.gripper_closed
    p.step(0.15)
    assert not p.gripper_closed


def test_plant_when_snapshot_taken_then_flat_floats_for_traces():
    p = make_plant("hydraulic")
    p.step(0.15)
    snap = p.snapshot()
    assert {"t", "q1", "qd3", "p_s", "p_B3", "Q_pump", "gripper_closed"} <= set(snap)
    assert all(isinstance(v, float) for v in snap.values())


def test_make_plant_when_unknown_level_then_error():
    with pytest.raises(ValueError, match="unknown plant level"):
        make_plant("exact")
