"""Numerical checks of reference/plant.md §3.11: energy (item 5), step size (item 7), reference
integrator (item 8) and step-response shape (item 10)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from plant import PlantConfig, make_plant
from plant.sensors import plc_angle_deg
from tests.plant.helpers import (
    FCV,
    J1_CCW,
    J2_DOWN,
    J2_UP,
    J3_DEC,
    counts,
    outputs,
    run,
)

CFG = PlantConfig()


# --- item 5: energy ----------------------------------------------------------------------------
def mechanical_energy(q, qd, cfg=CFG):
    """Kinetic and potential energy from the link geometry (slender rods, centres of mass),
    written independently of plant.mechanics: v_c from the COM positions, PE from its heights."""
    g, a = cfg.geometry, cfg.arm
    i2 = a.m2 * g.a2 ** 2 / 12.0 if a.i2 is None else a.i2
    i3 = a.m3 * g.a3 ** 2 / 12.0 if a.i3 is None else a.i3
    _, q2, q3 = q
    w1, w2, w3 = qd
    c2, s2, c23, s23 = math.cos(q2), math.sin(q2), math.cos(q2 + q3), math.sin(q2 + q3)
    # COM of each link in the arm plane: radius r from the base axis and height z
    r2, z2 = a.lc2 * c2, a.lc2 * s2
    r2d, z2d = -a.lc2 * s2 * w2, a.lc2 * c2 * w2
    r3, z3 = g.a2 * c2 + a.lc3 * c23, g.a2 * s2 + a.lc3 * s23
    r3d = -g.a2 * s2 * w2 - a.lc3 * s23 * (w2 + w3)
    z3d = g.a2 * c2 * w2 + a.lc3 * c23 * (w2 + w3)
    ke = 0.5 * a.i1 * w1 ** 2
    # |v|^2 = rdot^2 + zdot^2 + (r*w1)^2; a rod turns about its normals at (w1*cos, w_plane)
    ke += 0.5 * a.m2 * (r2d ** 2 + z2d ** 2 + (r2 * w1) ** 2) + 0.5 * i2 * ((w1 * c2) ** 2 + w2 ** 2)
    ke += (0.5 * a.m3 * (r3d ** 2 + z3d ** 2 + (r3 * w1) ** 2)
           + 0.5 * i3 * ((w1 * c23) ** 2 + (w2 + w3) ** 2))
    return ke, a.gravity * (a.m2 * z2 + a.m3 * z3)


def joint_powers(plant, cfg=CFG):
    """Actuator power sum(eta*D*(p_A - p_B)*qd) and friction power sum(tau_f*qd), W."""
    pr, qd = plant.pressures, plant.qdot
    ws = cfg.arm.friction_speed
    hyd = fric = 0.0
    for i, j in enumerate(cfg.joints):
        hyd += j.eta_m * j.displacement * (pr[f"p_A{i + 1}"] - pr[f"p_B{i + 1}"]) * qd[i]
        fric += (j.viscous * qd[i] + j.coulomb * math.tanh(qd[i] / ws)) * qd[i]
    return hyd, fric


def test_hydraulic_when_three_joints_move_together_then_work_balances_energy_and_friction():
    # All three joints at once, so the base's inertia changes with q2, q3 and the Coriolis and
    # centrifugal couplings carry energy between the joints; no stop is reached (no impacts).
    p = make_plant("hydraulic")
    q0 = np.radians([-40.0, -30.0, -80.0])
    p.reset(q0)
    p.set_outputs(outputs(J2_UP, J1_CCW, J3_DEC), {FCV: counts(9.0)})
    h = CFG.numerics.hydraulic_step
    ke0, pe0 = mechanical_energy(p.q, p.qdot)
    work = friction = 0.0
    prev = joint_powers(p)
    for _ in range(1200):
        p.step(h)
        cur = joint_powers(p)
        work += 0.5 * h * (prev[0] + cur[0])
        friction += 0.5 * h * (prev[1] + cur[1])
        prev = cur
    ke1, pe1 = mechanical_energy(p.q, p.qdot)
    moved = np.degrees(p.q - q0)
    assert moved[0] > 30.0 and moved[1] > 5.0 and moved[2] < -20.0
    assert all(j.q_min < qi < j.q_max for qi, j in zip(p.q, CFG.joints, strict=True))
    assert pe1 - pe0 > 0.2 * work  # the balance is not just friction
    # §3.11 asks for 1 %. Trapezoidal quadrature of 1 ms samples closes to ~2e-5 here, so the
    # check is held at 2e-4: leaving out the velocity-product terms h(q, qd) alone costs 1e-3.
    assert work == pytest.approx(ke1 - ke0 + pe1 - pe0 + friction, rel=2e-4)


# --- item 7: hard stop at two step sizes -------------------------------------------------------
def dead_head(step):
    cfg = CFG.with_changes(numerics={"hydraulic_step": step})
    p = make_plant("hydraulic", cfg)
    p.reset(np.radians([20.0, 0.0, -134.0]))
    run(p, [J3_DEC], 5.0, 3.0)
    return p


def test_hydraulic_when_dead_headed_at_half_step_then_within_half_percent_of_one_ms():
    coarse, fine = dead_head(1e-3), dead_head(0.5e-3)
    assert fine.substeps == 2 * coarse.substeps
    for p in (coarse, fine):
        assert all(math.isfinite(v) for v in p.pressures.values())
        assert p.q[2] == CFG.joints[2].q_min and p.qdot[2] == 0.0
        assert p.pressures["p_B3"] > CFG.circuit.relief_crack
    for key in ("p_s", "p_B3", "p_g"):  # J3_DEC drives theta3 down: B3 is the loaded chamber
        assert fine.pressures[key] == pytest.approx(coarse.pressures[key], rel=0.005)
    assert fine.flows["relief"] == pytest.approx(coarse.flows["relief"], rel=0.005)
    assert fine.volumes["relief"] == pytest.approx(coarse.volumes["relief"], rel=0.005)


# --- item 8: classical RK4 at 0.1 ms as the reference ------------------------------------------
class ValveSchedule:
    """Exact valve openings of the hydraulic level for commands written at known times:
    each valve follows its target after the dead time with the first-order lag."""

    def __init__(self, cfg, commands):
        a = cfg.actuation
        c = cfg.circuit
        delays = (a.relay_delay + a.main.dead_time, a.fcv.dead_time) + (
            a.relay_delay + a.dcv.dead_time,) * 3
        self.taus = (a.main.lag, a.fcv.lag) + (a.dcv.lag,) * 3
        self.events = [[] for _ in range(5)]
        for t, dirs, main, volts in commands:
            y = min(max((volts - c.fcv_deadband_v) / (c.fcv_full_v - c.fcv_deadband_v), 0.0), 1.0)
            for k, val in enumerate((1.0 if main else 0.0, y, *map(float, dirs))):
                self.events[k].append((t + delays[k], val))

    def at(self, t):
        out = []
        for ev, tau in zip(self.events, self.taus, strict=True):
            v = tgt = t0 = 0.0
            for ta, new in ev:
                if ta > t:
                    break
                v = tgt + (v - tgt) * math.exp(-(ta - t0) / tau)
                tgt, t0 = new, ta
            out.append(tgt + (v - tgt) * math.exp(-(t - t0) / tau))
        return tuple(out)


def rk4_reference(core, x0, valves, t_end, h, sample_every):
    free = (1.0, 1.0, 1.0)
    x = list(x0)
    out = [list(x)]
    n = round(t_end / h)
    for k in range(n):
        t = k * h
        va, vm, vb = valves.at(t), valves.at(t + 0.5 * h), valves.at(t + h)
        k1 = core.rhs(x, va, free)[0]
        k2 = core.rhs([a + 0.5 * h * b for a, b in zip(x, k1, strict=True)], vm, free)[0]
        k3 = core.rhs([a + 0.5 * h * b for a, b in zip(x, k2, strict=True)], vm, free)[0]
        k4 = core.rhs([a + h * b for a, b in zip(x, k3, strict=True)], vb, free)[0]
        x = [a + h / 6.0 * (b + 2.0 * c + 2.0 * d + e)
             for a, b, c, d, e in zip(x, k1, k2, k3, k4, strict=True)]
        if (k + 1) % sample_every == 0:
            out.append(list(x))
    return out


def test_hydraulic_when_compared_with_rk4_at_a_tenth_ms_then_within_a_tenth_degree():
    # A 3.9 s raise-then-lower of J2 at 3.5 V, meter-out (reference/plant.md §3.8); no stop is
    # reached, so neither integrator needs a lock mode.
    p = make_plant("hydraulic")
    p.reset(np.radians([20.0, 0.0, -90.0]))
    x0 = list(p.x)
    scan = 0.15
    plan = {0: [J2_UP], 13: [J2_DOWN]}  # scan index -> coils
    traj = []
    for k in range(26):
        if k in plan:
            p.set_outputs(outputs(*plan[k]), {FCV: counts(3.5)})
        p.step(scan)
        traj.append(list(p.x))
    volts = counts(3.5) * CFG.io.analog_out_full_scale_v / CFG.io.analog_out_counts
    valves = ValveSchedule(CFG, [(k * scan, [0, 1 if plan[k] == [J2_UP] else -1, 0], True, volts)
                                 for k in sorted(plan)])
    h_ref = 1e-4
    ref = rk4_reference(p.core, x0, valves, len(traj) * scan, h_ref, round(scan / h_ref))[1:]
    assert len(ref) == len(traj)
    span = max(x[10] for x in traj) - min(x[10] for x in traj)
    assert math.degrees(span) > 20.0
    assert min(min(x[:9]) for x in ref) > -0.98 * CFG.oil.p_atm  # the pressure floor is not hit
    q_err = max(abs(a[9 + i] - b[9 + i]) for a, b in zip(traj, ref, strict=True)
                for i in range(3))
    assert math.degrees(q_err) < 0.1


# --- item 10: step-response shape --------------------------------------------------------------
LEVELS = ["flow", "hydraulic"]
Q0 = np.radians([20.0, 0.0, -90.0])


def speed_after_valve_step(level, volts, ms=400):
    """J2 speed every 1 ms after all valve commands step at t = 0 (main valve already on)."""
    p = make_plant(level)
    p.reset(Q0)
    run(p, [], 0.0, 0.6)  # main valve on, DCVs closed: the supply side is pressurised
    p.set_outputs(outputs(J2_UP), {FCV: counts(volts)})
    speeds = []
    for _ in range(ms):
        p.step(1e-3)
        speeds.append(p.qdot[1])
    return np.array(speeds)


def first_time(speeds, level):
    return (int(np.argmax(speeds >= level)) + 1) * 1e-3


@pytest.mark.parametrize("level", LEVELS)
@pytest.mark.parametrize("volts", [3.5, 5.0])
def test_plant_when_valves_step_open_then_dead_time_and_rise_time_in_band(level, volts):
    c = CFG.circuit
    target = c.fcv_max_flow * (volts - c.fcv_deadband_v) / (
        c.fcv_full_v - c.fcv_deadband_v) / CFG.joints[1].displacement
    speeds = speed_after_valve_step(level, volts)
    steady = speeds[-100:].mean()
    assert steady == pytest.approx(target, rel=0.035)
    t10, t90 = first_time(speeds, 0.1 * steady), first_time(speeds, 0.9 * steady)
    a = CFG.actuation
    still = round((a.relay_delay + a.dcv.dead_time) * 1e3) - 1
    assert np.abs(speeds[:still]).max() < 0.02 * steady  # no motion before the DCV's dead time
    assert 0.030 <= t10 <= 0.060  # relay + DCV dead time, §3.11 item 10
    assert t90 - t10 < 0.100


class PlcJointLoop:
    """The seed's per-joint loop as the reference emulates it (§2.5-§2.7, §3.10): every 150 ms
    scan read the pot, REAL_TO_INT the PLC's angle, stop when it equals the target; otherwise
    keep the main valve and the direction coil on and run the incremental P of PID 1 (Kp = 50
    counts per degree, Ti = 1200 s, output limits 1280..2000 counts) on the valve command. The
    PID starts from output 0 and error 0, so the first kick Kp*|e| is clamped to the limits."""

    KP, TS_TI, LO, HI = 50.0, 0.02 / 1200.0, 1280, 2000

    def __init__(self, plant, joint, target_deg, up_coil, down_coil):
        self.plant, self.joint, self.target = plant, joint, target_deg
        self.coils = (up_coil, down_coil)
        self.u = 0.0
        self.err_prev = 0.0
        self.done_at = None
        self.commands = []

    def scan(self, k):
        raw = self.plant.analog_inputs()[CFG.joints[self.joint].adc_channel]
        act = round(plc_angle_deg(self.joint, raw))
        err = self.target - act
        if self.done_at is None and err == 0:
            self.done_at = k
        if self.done_at is not None:
            self.plant.set_outputs(outputs(main=False), {FCV: 0})
            return act
        e = abs(err)  # direct or reverse action by direction: e > 0 drives towards the target
        self.u += self.KP * ((e - self.err_prev) + self.TS_TI * e)
        self.u = min(max(self.u, self.LO), self.HI)
        self.err_prev = e
        coil = self.coils[0] if err > 0 else self.coils[1]
        self.plant.set_outputs(outputs(coil), {FCV: round(self.u)})
        self.commands.append((k, coil, round(self.u)))
        return act


@pytest.mark.parametrize("level", LEVELS)
@pytest.mark.parametrize("start_deg,target_deg", [(11.5, 30), (11.5, -2)])
def test_plant_when_plc_loop_steps_joint_angle_then_fopdt_like_ramp_and_settles(
        level, start_deg, target_deg):
    p = make_plant(level, seed=4)
    p.reset(np.radians([20.0, start_deg, -90.0]))
    loop = PlcJointLoop(p, 1, target_deg, J2_UP, J2_DOWN)
    scan = 0.15
    seen, true = [], []
    for k in range(40):
        seen.append(loop.scan(k))
        p.step(scan)
        true.append(math.degrees(p.q[1]))
    assert loop.done_at is not None
    # one direction only: no hunting between the coils
    assert len({coil for _, coil, _ in loop.commands}) == 1
    # apparent dead time: the PLC's integer angle first moves 1-2 scans after the first command
    first_move = next(k for k, a in enumerate(seen) if a != seen[0])
    assert 1 <= first_move <= 2
    # then a near-ramp at the saturated minimum command: from the third scan of motion on the
    # steps per scan are within 15 % of the steady speed Q_fcv(u_min)/D. The band covers the
    # hydraulic level's leakage (up to 4 % faster when lowering) and the tail of its
    # pressurisation sweep (docs/plant.md, "Agreement of the levels"); flow is within 1e-3.
    assert {u for _, _, u in loop.commands} == {loop.LO}
    c = CFG.circuit
    u_min = loop.LO * CFG.io.analog_out_full_scale_v / CFG.io.analog_out_counts
    ramp = math.degrees(c.fcv_max_flow * (u_min - c.fcv_deadband_v) / (
        c.fcv_full_v - c.fcv_deadband_v) / CFG.joints[1].displacement) * scan
    steps = np.abs(np.diff(true[2:loop.done_at]))
    assert len(steps) >= 4
    assert np.all(np.abs(steps / ramp - 1.0) < (0.15 if level == "hydraulic" else 1e-3))
    assert ramp < 2.0  # slow enough for the integer "error = 0" test to catch the joint
    # settles within 2 deg of the target and stays there with the valves closed
    assert abs(true[loop.done_at] - target_deg) <= 2.0
    assert max(abs(a - target_deg) for a in true[loop.done_at:]) <= 2.0
    assert 0.9 <= loop.done_at * scan <= 3.0
