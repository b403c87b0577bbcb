"""The ST inverse kinematics (st_src/kinematics.st) against plant.kinematics, the reference."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from st_harness import harness

from plant import kinematics
from stvm.sim.reference import (
    IK_LIMITS_DEG,
    IK_OK,
    IK_OUTSIDE_LIMITS,
    IK_OUTSIDE_WORKSPACE,
    base_m_to_hmi,
    hmi_to_base_m,
    ik_reference,
)

MAIN = """
PROGRAM Main
    VAR
        x, y, z, t1, t2, t3 : REAL;
        code : INT;
        ik : InverseKinematics;
    END_VAR
    ik(X := x, Y := y, Z := z);
    t1 := ik.THETA1; t2 := ik.THETA2; t3 := ik.THETA3; code := ik.CODE;
END_PROGRAM
"""


@pytest.fixture(scope="module")
def plc():
    return harness(["kinematics.st"], MAIN)


def solve(plc, p):
    plc["Main.x"], plc["Main.y"], plc["Main.z"] = p
    plc.scan()
    return plc["Main.code"], (plc["Main.t1"], plc["Main.t2"], plc["Main.t3"])


def front(q_deg, margin_cm=1.0):
    """The wrist centre is in front of the base axis (a2 c2 + a3 c23 > margin)."""
    q2, q3 = math.radians(q_deg[1]), math.radians(q_deg[2])
    return 26.04 * math.cos(q2) + 25.0 * math.cos(q2 + q3) > margin_cm


def tool_point_hmi(q_deg):
    q = [math.radians(v) for v in q_deg]
    return base_m_to_hmi(tuple(kinematics.tool_position(q)))


def plant_ik_deg(p_hmi):
    """plant's reference: the front, elbow-up candidate for the wrist centre of the tool point."""
    wrist = kinematics.tool_to_wrist(hmi_to_base_m(p_hmi))
    cands = kinematics.ik_all(wrist)
    assert cands and cands[0].elbow == "up" and cands[0].branch == "front"
    return np.degrees(cands[0].q)


inside = st.tuples(*(st.floats(lo + 0.05, hi - 0.05) for lo, hi in IK_LIMITS_DEG))


@settings(max_examples=150, deadline=None)
@given(inside)
def test_ik_when_target_inside_limits_then_st_matches_plant_within_001_deg(plc, q_deg):
    assume(front(q_deg))
    p = tool_point_hmi(q_deg)
    code, theta = solve(plc, p)
    assert code == IK_OK
    ref = plant_ik_deg(p)
    assert np.max(np.abs(np.array(theta) - ref)) < 0.01
    assert np.max(np.abs(np.array(theta) - np.array(q_deg))) < 0.01


@settings(max_examples=60, deadline=None)
@given(st.floats(-180, 180), st.floats(-80, 80), st.floats(-170, -10))
def test_ik_when_any_elbow_up_pose_then_status_matches_reference(plc, a, b, c):
    assume(front((a, b, c)))
    p = tool_point_hmi((a, b, c))
    ref = ik_reference(*p)
    code, theta = solve(plc, p)
    near_edge = any(min(abs(t - lo), abs(t - hi)) < 0.01
                    for t, (lo, hi) in zip(ref.theta, IK_LIMITS_DEG, strict=True))
    if not near_edge:
        assert code == ref.status
    if code != IK_OUTSIDE_WORKSPACE:
        diff = (np.array(theta) - np.array(ref.theta) + 180.0) % 360.0 - 180.0  # +-180 is one angle
        assert np.max(np.abs(diff)) < 0.01


@pytest.mark.parametrize("p", [(100.0, 0.0, 0.0), (0.0, -9.3, 27.0), (5.0, -9.3, 150.0)])
def test_ik_when_target_out_of_reach_then_refused_as_outside_workspace(plc, p):
    code, _ = solve(plc, p)
    assert code == IK_OUTSIDE_WORKSPACE
    assert ik_reference(*p).status == IK_OUTSIDE_WORKSPACE


def test_ik_when_target_needs_joint_beyond_limits_then_refused_as_outside_limits(plc):
    p = tool_point_hmi((150.0, 0.0, -100.0))  # reachable geometrically, base beyond 110 deg
    code, theta = solve(plc, p)
    assert code == IK_OUTSIDE_LIMITS
    assert theta[0] == pytest.approx(150.0, abs=0.01)


@settings(max_examples=40, deadline=None)
@given(st.floats(-1e4, 1e4), st.floats(-1e4, 1e4))
def test_arctan2_when_any_point_then_matches_math_atan2(y, x):
    # the angle of the origin is undefined (ArcTan2 gives 0; math.atan2 looks at signed zeros)
    assume(float(np.float32(x)) != 0.0 or float(np.float32(y)) != 0.0)
    plc = _atan_plc()
    plc["Main.y"], plc["Main.x"] = y, x
    plc.scan()
    ref = math.atan2(np.float32(y), np.float32(x))
    diff = (plc["Main.a"] - ref + math.pi) % (2 * math.pi) - math.pi  # -pi and pi: one angle
    assert abs(diff) < 2e-6


_ATAN = []


def _atan_plc():
    if not _ATAN:
        _ATAN.append(harness(["kinematics.st"], """
PROGRAM Main
    VAR y, x, a : REAL; END_VAR
    a := ArcTan2(Y := y, X := x);
END_PROGRAM
"""))
    return _ATAN[0]
