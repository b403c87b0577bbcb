"""End to end on the stiff ``hydraulic`` plant (chamber pressures, orifice flows): one default
pick-and-place cycle (about 73 s simulated, a few seconds of CPU).

On this plant joint 3 is faster than one degree per scan at its PID's lower limit, so a move
may end through the settle rule (after MAX_TRIES direction decisions a move step also ends when
the joint passes its setpoint): the PLC's integer error may be +-1 at an arrival, and the true
joint errors stay within 2 degrees (the controller's tolerance, docs/controller.md).
"""

from __future__ import annotations

import numpy as np
import pytest

from stvm.sim import SimSetup, run, summarize
from stvm.sim.loop import default_sources, load_controller
from stvm.sim.reference import ik_reference


@pytest.fixture(scope="module")
def cycle():
    return run(SimSetup(level="hydraulic", until_s=150.0), load_controller(default_sources()))


def test_hydraulic_when_default_cycle_then_completes_with_gripper_holding_the_part(cycle):
    s = summarize(cycle)
    assert cycle.completed and s.status == 2 and s.fault == 0
    assert [a.name for a in s.arrivals] == ["pick", "place", "rest"]
    assert s.gripper_closed_through_transfer
    tr = cycle.trace
    grip = tr["gripper"] > 0.5
    closed = np.nonzero(grip)[0]
    first, last = int(closed[0]), int(closed[-1])
    assert np.all(grip[first:last + 1]) and not grip[-1]        # one closed interval
    tool = np.stack([tr["tool_x_cm"], tr["tool_y_cm"], tr["tool_z_cm"]], axis=1)
    assert np.linalg.norm(tool[first] - cycle.points["pick"]) < 2.0    # closed at the pick
    assert np.linalg.norm(tool[last] - cycle.points["place"]) < 2.0    # opened at the place


def test_hydraulic_when_each_move_ends_then_true_joint_errors_within_2_deg(cycle):
    for a in summarize(cycle).arrivals:
        assert max(abs(e) for e in a.joint_error_deg) < 2.0, a
        assert max(abs(e) for e in a.plc_error) <= 1, a
    # and the arm stays there: the last row of the run, after the settle time, at rest
    tr = cycle.trace
    final = (tr["q1_deg"][-1], tr["q2_deg"][-1], tr["q3_deg"][-1])
    ref = ik_reference(*cycle.points["rest"]).theta
    assert max(abs(q - r) for q, r in zip(final, ref, strict=True)) < 2.0, (final, ref)


def test_hydraulic_when_cycle_runs_then_no_joint_reaches_a_hard_stop(cycle):
    for k, j in enumerate(cycle.plant.config.joints, start=1):
        q = cycle.trace[f"q{k}_deg"]
        assert np.all(q > j.q_min_deg + 0.2) and np.all(q < j.q_max_deg - 0.2)
