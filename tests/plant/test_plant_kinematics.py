"""Kinematics checks of reference/plant.md §3.11 item 1 (tolerances from there)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plant import kinematics as kin
from plant.config import GeometryConfig

G = GeometryConfig()
LIM = kin.default_limits()
WIDE = [(-math.pi, math.pi)] * 3


def joint_vectors(limits=LIM, margin=1e-3):
    return st.tuples(*[st.floats(lo + margin, hi - margin) for lo, hi in limits])


def test_fk_when_zero_angles_then_arm_stretched_along_x():
    assert np.allclose(kin.fk([0, 0, 0]), [0.5104, 0.0, 0.27235], atol=1e-12)


@given(joint_vectors(WIDE, 0.0))
def test_fk_when_random_q_then_matches_transform_and_closed_form(q):
    q1, q2, q3 = q
    rho = G.a2 * math.cos(q2) + G.a3 * math.cos(q2 + q3)
    expected = [math.cos(q1) * rho, math.sin(q1) * rho,
                G.d1 + G.a2 * math.sin(q2) + G.a3 * math.sin(q2 + q3)]
    assert np.allclose(kin.fk(q), expected, atol=1e-12)
    assert np.allclose(kin.fk_transform(q)[:3, 3], expected, atol=1e-12)
    rot = kin.fk_transform(q)[:3, :3]
    assert np.allclose(rot @ rot.T, np.eye(3), atol=1e-12)


@given(joint_vectors())
@settings(max_examples=300)
def test_ik_when_fk_of_q_in_limits_then_returns_q_for_its_elbow(q):
    p = kin.fk(q)
    res = kin.ik(p, elbow="up", q_ref=q)
    assert res.reachable, res.reason
    assert np.allclose(res.q, q, atol=1e-9)
    assert any(c.within_limits and np.allclose(c.q, q, atol=1e-9) for c in kin.ik_all(p))


@given(joint_vectors(WIDE, 1e-2))
@settings(max_examples=300)
def test_ik_when_any_configuration_then_all_candidates_reproduce_point(q):
    p = kin.fk(q)
    cands = kin.ik_all(p, limits=WIDE)
    if abs(math.sin(q[2])) > 1e-3:
        assert len(cands) == 4
    for c in cands:
        assert np.allclose(kin.fk(c.q), p, atol=1e-9)
        assert c.elbow == ("up" if c.q[2] <= 0 else "down")


@given(st.floats(0.02, 0.50), st.floats(-math.pi, math.pi), st.floats(-math.pi / 2, math.pi / 2))
@settings(max_examples=300)
def test_ik_when_point_in_annulus_then_fk_of_ik_is_point(radius, azimuth, elevation):
    p = np.array([radius * math.cos(elevation) * math.cos(azimuth),
                  radius * math.cos(elevation) * math.sin(azimuth),
                  G.d1 + radius * math.sin(elevation)])
    for elbow in ("up", "down"):
        res = kin.ik(p, elbow=elbow, limits=WIDE)
        assert res.reachable
        assert res.elbow == elbow
        assert np.linalg.norm(kin.fk(res.q) - p) < 1e-9


def test_ik_when_beyond_reach_then_outside_workspace():
    res = kin.ik([0.6, 0.0, G.d1])
    assert not res.reachable and res.reason == "outside workspace" and res.q is None
    inner = kin.ik([0.005, 0.0, G.d1])
    assert not inner.reachable and inner.reason == "outside workspace"


def test_ik_when_reachable_but_beyond_stops_then_outside_joint_limits():
    p = kin.fk([0.0, 0.0, -0.2])  # theta3 = -11.5 deg, outside -135..-45
    res = kin.ik(p)
    assert not res.reachable and res.reason == "outside joint limits"
    assert kin.ik(p, limits=WIDE).reachable


def test_ik_when_on_base_axis_then_keeps_reference_base_angle():
    q2 = 1.0
    q3 = math.acos(-G.a2 * math.cos(q2) / G.a3) - q2  # a2c2 + a3c23 = 0
    p = kin.fk([0.0, q2, q3])
    p[:2] = 0.0
    cands = kin.ik_all(p, limits=WIDE, q1_ref=0.3)
    assert cands and any(abs(c.q[0] - 0.3) < 1e-12 for c in cands)
    for c in cands:
        assert np.allclose(kin.fk(c.q), p, atol=1e-9)


@given(joint_vectors(WIDE, 0.0))
def test_jacobian_when_compared_with_finite_differences_then_agrees(q):
    q = np.array(q)
    jac = kin.jacobian(q)
    eps = 1e-6
    fd = np.column_stack([(kin.fk(q + eps * e) - kin.fk(q - eps * e)) / (2 * eps)
                          for e in np.eye(3)])
    assert np.allclose(jac[:3], fd, atol=1e-6)
    assert math.isclose(kin.jacobian_det(q), np.linalg.det(jac[:3]), abs_tol=1e-12)


def test_jacobian_det_when_reference_configuration_then_sign_is_positive():
    q = np.radians([10.0, 20.0, -90.0])
    assert kin.jacobian_det(q) == pytest.approx(0.0215, abs=5e-5)
    assert kin.jacobian_det(q) > 0


def test_is_singular_when_stretched_or_on_axis_then_true():
    assert kin.singularity_kind([0.2, 0.3, 0.0]) == "elbow"
    q2 = 1.0
    q3 = math.acos(-G.a2 * math.cos(q2) / G.a3) - q2  # a2c2 + a3c23 = 0
    assert "base-axis" in kin.singularity_kind([0.0, q2, q3])
    assert not kin.is_singular(np.radians([10, 20, -90]))
    with pytest.raises(ValueError):
        kin.joint_velocity([0.2, 0.3, 0.0], [0.01, 0, 0])


def test_joint_velocity_when_regular_then_inverts_jacobian():
    q = np.radians([10, 20, -90])
    qd = kin.joint_velocity(q, [0.01, -0.02, 0.03])
    assert np.allclose(kin.jacobian(q)[:3] @ qd, [0.01, -0.02, 0.03], atol=1e-12)


@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(0.1, 20))
def test_cubic_when_evaluated_at_ends_then_boundary_conditions_exact(q0, qf, tf):
    q, qd, _ = kin.cubic_trajectory(q0, qf, tf, [0.0, tf])
    assert q[0] == q0 and q[1] == qf
    assert qd[0] == 0.0 and qd[1] == 0.0
    _, qd_mid, qdd_mid = kin.cubic_trajectory(q0, qf, tf, tf / 2)
    assert qd_mid == pytest.approx(1.5 * (qf - q0) / tf, rel=1e-12, abs=1e-15)
    assert qdd_mid == pytest.approx(0.0, abs=1e-9)


@given(st.floats(-3, 3, allow_subnormal=False), st.floats(-3, 3, allow_subnormal=False),
       st.floats(0.1, 20), st.floats(1.0, 3.0))
def test_lspb_when_evaluated_at_ends_then_boundary_conditions_exact(q0, qf, tf, factor):
    a = factor * 4.0 * abs(qf - q0) / tf**2
    q, qd, _ = kin.lspb_trajectory(q0, qf, tf, [0.0, tf], accel=a if a > 0 else None)
    assert q[0] == q0 and q[1] == qf
    assert qd[0] == 0.0 and qd[1] == 0.0


def test_lspb_when_velocity_given_then_cruises_at_it_and_is_continuous():
    t = np.linspace(0, 2.0, 2001)
    q, qd, qdd = kin.lspb_trajectory(0.1, 1.1, 2.0, t, velocity=0.75)
    tb = (0.1 - 1.1 + 0.75 * 2.0) / 0.75
    assert qd.max() == pytest.approx(0.75, rel=1e-12)
    assert np.all(np.abs(np.diff(q)) < 0.75 * 0.001 + 1e-12)
    assert qdd[0] == pytest.approx(0.75 / tb)
    # area under the velocity equals the displacement
    assert np.trapezoid(qd, t) == pytest.approx(1.0, abs=1e-6)


def test_lspb_when_acceleration_too_small_then_rejected():
    with pytest.raises(ValueError):
        kin.lspb_trajectory(0.0, 1.0, 1.0, 0.5, accel=3.9)


def test_trajectories_when_per_joint_vectors_then_shape_time_by_joint():
    t = np.linspace(0, 1, 11)
    q, _, _ = kin.cubic_trajectory([0, 1, 2], [1, 1, 0], 1.0, t)
    assert q.shape == (11, 3)
    ql, _, _ = kin.lspb_trajectory([0, 1, 2], [1, 1, 0], 1.0, t)
    assert ql.shape == (11, 3)
    assert np.allclose(ql[-1], [1, 1, 0]) and np.allclose(q[-1], [1, 1, 0])


@given(joint_vectors())
def test_gripper_when_tool_point_of_q_then_wrist_centre_recovered(q):
    tool = kin.tool_position(q)
    wrist = kin.fk(q)
    assert math.isclose(np.linalg.norm((tool - wrist)[:2]), kin.GRIPPER_OFFSET_M, rel_tol=1e-12)
    if math.hypot(wrist[0], wrist[1]) > 1e-6 and G.a2 * math.cos(q[1]) + G.a3 * math.cos(
            q[1] + q[2]) > 0:
        assert np.allclose(kin.tool_to_wrist(tool), wrist, atol=1e-12)


def test_plc_wrist_centre_when_angle_is_pi_minus_theta1_then_matches_geometric_form():
    x0, y0, z0 = 40.0, 10.0, 20.0
    y1 = y0 + 9.3
    t1 = math.atan2(y1, x0)
    xc, yc, zc = kin.plc_wrist_centre_cm(x0, y0, z0, math.pi - t1)
    geo = kin.tool_to_wrist([x0 / 100, y1 / 100, z0 / 100]) * 100
    assert np.allclose([xc, yc, zc], geo, atol=1e-9)
