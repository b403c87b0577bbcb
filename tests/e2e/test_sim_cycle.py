"""End to end: st_src/ driving the flow-level plant through a pick-and-place cycle."""

from __future__ import annotations

import math
from datetime import timedelta

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from plant import kinematics
from plant.manipulator import make_plant
from stvm.sim import ClosedLoop, IoBinding, SimSetup, run, summarize
from stvm.sim.loop import HMI, default_sources, load_controller
from stvm.sim.reference import IK_OK, base_m_to_hmi, ik_reference

MOVE_STEPS = (5, 6, 12, 13, 19, 20)


@pytest.fixture(scope="module")
def project():
    return load_controller(default_sources())


@pytest.fixture(scope="module")
def cycle(project):
    return run(SimSetup(until_s=240.0), project)


def test_cycle_when_default_points_then_completes(cycle):
    s = summarize(cycle)
    assert cycle.completed and s.status == 2 and s.fault == 0
    assert [a.name for a in s.arrivals] == ["pick", "place", "rest"]
    assert [p.name for p in s.phases][:8] == ["check", "to pick", "close gripper", "to place",
                                            "open gripper", "to rest", "done", "idle"]


def test_cycle_when_each_move_ends_then_plc_error_zero_and_true_angle_within_2_deg(cycle):
    for a in summarize(cycle).arrivals:
        assert a.plc_error == (0, 0, 0), a
        assert max(abs(e) for e in a.joint_error_deg) < 2.0, a
        assert a.tool_error_cm < 2.0, a


def test_cycle_when_gripper_closes_then_it_holds_the_part_from_pick_to_place(cycle):
    tr = cycle.trace
    grip = tr["gripper"] > 0.5
    tool = np.stack([tr["tool_x_cm"], tr["tool_y_cm"], tr["tool_z_cm"]], axis=1)
    closed = np.nonzero(grip)[0]
    first, last = int(closed[0]), int(closed[-1])
    assert np.all(grip[first:last + 1])                       # one closed interval
    assert np.linalg.norm(tool[first] - cycle.points["pick"]) < 2.0   # closed at the pick
    assert np.linalg.norm(tool[last] - cycle.points["place"]) < 2.0   # opened at the place
    assert np.all(grip[tr["phase"] == 4])                     # held through the transfer
    assert not grip[-1]


def test_cycle_when_any_move_then_one_direction_coil_per_joint_at_a_time(cycle):
    tr = cycle.trace
    for ccw, cw in (("%QX0.11", "%QX0.12"), ("%QX0.6", "%QX0.7"), ("%QX0.9", "%QX0.8")):
        assert not np.any((tr[ccw] > 0.5) & (tr[cw] > 0.5))
    coils = sum(tr[c] for c in ("%QX0.11", "%QX0.12", "%QX0.6", "%QX0.7", "%QX0.9", "%QX0.8"))
    assert np.all(coils <= 1.0)                                # one joint at a time
    assert np.all((coils > 0.5) == (tr["%QX0.10"] > 0.5))      # main valve iff a coil
    assert np.all((tr["ao_counts"] > 0) == (coils > 0.5))


def _loop(project, level="flow", seed=0):
    plc = project.start()
    plant = make_plant(level, None, seed)
    return ClosedLoop(plc, plant, IoBinding.from_plant(plant.config))


def test_stop_when_joint_moving_then_next_scan_closes_every_valve_and_returns_to_state0(project):
    loop = _loop(project)
    mem = loop.memory
    loop.step()                                  # the points hold their declared defaults
    mem[HMI["start"]] = True
    for _ in range(400):
        loop.step()
        moving = any(loop.ports.digital().values()) and mem["%MW1"] == 0 and mem["%MW0"] & (
            1 << 12 | 1 << 13)
        if moving:
            break
    assert moving, "joint 2 never moved"
    mem[HMI["stop"]] = True
    loop.step()
    outs = loop.ports.digital()
    assert not any(v for k, v in outs.items() if k != "%QX0.13")   # every valve off
    assert loop.ports.analog()["%QW1.0"] == 0
    assert mem["%MW0"] == 1 and mem["%MW1"] == 0                   # STATE0 only
    assert mem[HMI["phase"]] == 0 and mem[HMI["status"]] == 50
    for _ in range(20):                                            # and it stays stopped
        loop.step()
        assert not any(v for k, v in loop.ports.digital().items() if k != "%QX0.13")


@pytest.mark.parametrize(("field", "point", "code"), [
    ("pick", (100.0, 0.0, 0.0), 11), ("place", (-40.0, -9.3, 12.0), 22),
    ("rest", (0.0, 0.0, 90.0), 31)])
def test_cycle_when_a_point_is_unreachable_then_refused_and_no_valve_opens(project, field,
                                                                          point, code):
    r = run(SimSetup(until_s=3.0, stop_when_done=False, **{field: point}), project)
    tr = r.trace
    assert not r.completed and r.final_status == code
    for c in tr.columns:
        if c.startswith("%Q") or c == "ao_counts":
            assert not np.any(tr[c]), c
    assert np.ptp(tr["q1_deg"]) < 0.5 and np.ptp(tr["q2_deg"]) < 0.5


def test_move_when_single_target_unreachable_then_status_41_and_no_valve_opens(project):
    r = run(SimSetup(command="move", target=(100.0, 0.0, 0.0), until_s=3.0,
                     stop_when_done=False), project)
    assert r.final_status == 41
    assert not any(np.any(r.trace[c]) for c in r.trace.columns if c.startswith("%Q"))


def test_sim_when_same_seed_twice_then_identical_traces(project):
    a = run(SimSetup(until_s=20.0, stop_when_done=False, seed=7), project)
    b = run(SimSetup(until_s=20.0, stop_when_done=False, seed=7), project)
    c = run(SimSetup(until_s=20.0, stop_when_done=False, seed=8), project)
    assert a.trace.rows() == b.trace.rows()
    assert a.trace.rows() != c.trace.rows()


# --- properties over random reachable pick/place pairs -----------------------------------------
# Targets are drawn in joint space and turned into tool points, so every example is reachable by
# construction; the rest point is the default (40, 5, 12). One example is one whole cycle, bounded
# by until_s = 400 s of simulated time (at most 2667 scans, well under a second of CPU).
SETTLE_TOLERANCE = 2   # PLC integer degrees: after MAX_TRIES decisions a move ends on passing
POSE_WIDE = st.tuples(st.floats(-50.0, 100.0), st.floats(-30.0, 35.0), st.floats(-122.0, -75.0))
POSE_SEED = st.tuples(st.floats(-50.0, 100.0), st.floats(-30.0, 35.0), st.floats(-122.0, -100.0))
POSE_CROSS = st.tuples(st.floats(-50.0, 100.0), st.floats(-30.0, 35.0), st.floats(-114.0, -110.0))
PROPERTY = settings(max_examples=40, deadline=timedelta(seconds=20),
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


def _tool_hmi(q_deg):
    q = [math.radians(v) for v in q_deg]
    return tuple(round(v, 2) for v in base_m_to_hmi(tuple(kinematics.tool_position(q))))


def _random_cycle(project, q_pick, q_place):
    pick, place = _tool_hmi(q_pick), _tool_hmi(q_place)
    assume(ik_reference(*pick).status == IK_OK and ik_reference(*place).status == IK_OK)
    r = run(SimSetup(pick=pick, place=place, until_s=400.0), project)
    assert r.completed and r.final_fault == 0 and r.final_status == 2
    s = summarize(r)
    assert [a.name for a in s.arrivals] == ["pick", "place", "rest"]
    assert s.gripper_closed_through_transfer
    for a in s.arrivals:
        assert max(abs(e) for e in a.plc_error) <= SETTLE_TOLERANCE, a
    return r, s


@PROPERTY
@given(POSE_WIDE, POSE_WIDE)
def test_cycle_when_random_reachable_pick_and_place_then_completes_without_hard_stop(
        project, q_pick, q_place):
    """Domain: pick and place are the tool points (HMI frame, cm, rounded to 0.01 cm) of joint
    poses drawn uniformly with theta1 in [-50, 100], theta2 in [-30, 35] and theta3 in
    [-122, -75] degrees (inside the IK windows -64..110, -42..42, -130..-50 with 14, 7..12 and
    8..25 degrees to spare), kept when the reference IK accepts the rounded point (front,
    elbow-up). Claim: the cycle completes (status 2, no fault), the gripper holds the part from
    pick to place, every arrival ends within the settle tolerance (PLC integer error <= 2) and
    no joint comes within 0.2 degree of a hard stop."""
    r, _ = _random_cycle(project, q_pick, q_place)
    stops = [(j.q_min_deg, j.q_max_deg) for j in r.plant.config.joints]
    for k, (lo, hi) in enumerate(stops, start=1):
        q = r.trace[f"q{k}_deg"]
        assert np.all(q > lo + 0.2) and np.all(q < hi - 0.2)


@PROPERTY
@given(POSE_SEED, POSE_SEED)
def test_cycle_when_random_pair_with_theta3_minus100_to_minus122_then_true_angles_close(
        project, q_pick, q_place):
    """Domain: as above but theta3 in [-122, -100] degrees (theta1 in [-50, 100], theta2 in
    [-30, 35]), where the PLC's joint-3 line (the listing's, |-10.564 v - 30.77|) is within
    1.2 degrees of the plant's chapter-5 line. Claim: at each arrival the true joint 1 and 2
    angles are within 2 degrees of the reference IK, and joint 3 within 3 degrees. Joint 3 runs
    2-5 degrees per scan even at its PID's lower limit; Drive's lead (docs/controller.md, The
    state graph) stops it within about 1.2 PLC degrees of its setpoint, short fast moves within
    about 1.7, and the calibration offset adds up to 1.2 near -100 (worst seen over 4500 random
    arrivals: 2.87, at theta3 -100.4; 4.29 before the lead)."""
    _, s = _random_cycle(project, q_pick, q_place)
    for a in s.arrivals:
        e1, e2, e3 = (abs(e) for e in a.joint_error_deg)
        assert e1 < 2.0 and e2 < 2.0 and e3 < 3.0, a


@PROPERTY
@given(POSE_CROSS, POSE_CROSS)
def test_cycle_when_random_pair_with_theta3_minus110_to_minus114_then_every_joint_within_2_deg(
        project, q_pick, q_place):
    """Domain: as above but theta3 in [-114, -110] degrees, around -112.5 where the PLC's
    joint-3 line crosses the plant's (the offset is at most 0.25 degree there). Claim: at each
    arrival, the rest point's included, every true joint angle is within 2 degrees of the
    reference IK (worst joint 3 seen: 1.71 over 1000 random cycles drawn with theta3 in
    [-116, -110]; 2.04 at -115.6, outside this domain)."""
    _, s = _random_cycle(project, q_pick, q_place)
    for a in s.arrivals:
        assert max(abs(e) for e in a.joint_error_deg) < 2.0, a


def test_trace_when_recorded_then_tool_columns_are_the_plant_forward_kinematics(cycle):
    tr = cycle.trace
    geom = cycle.plant.config.geometry
    for i in range(0, len(tr), 37):
        q = [math.radians(tr[f"q{k}_deg"][i]) for k in (1, 2, 3)]
        want = base_m_to_hmi(tuple(kinematics.tool_position(q, geom)))
        got = (tr["tool_x_cm"][i], tr["tool_y_cm"][i], tr["tool_z_cm"][i])
        assert max(abs(a - b) for a, b in zip(got, want, strict=True)) < 1e-9, (i, got, want)
