"""The ST Twido PID (st_src/pid.st) against the Python transcription of the Twido law."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from st_harness import harness

from stvm.sim.reference import TwidoPidRef

MAIN = """
PROGRAM Main
    VAR
        en, direct : BOOL;
        sp, pv, kp, ti, td, ts, lo, hi, out : INT;
        pid : TwidoPid;
    END_VAR
    pid(ENABLE := en, DIRECT := direct, SP := sp, PV := pv, KP := kp, TI := ti, TD := td,
        TS := ts, OUT_MIN := lo, OUT_MAX := hi);
    out := pid.OUT;
END_PROGRAM
"""


@pytest.fixture(scope="module")
def project_plc():
    return harness(["pid.st"], MAIN)


def run_both(plc, params, steps):
    kp, ti, td, ts, lo, hi = params
    ref = TwidoPidRef(kp, ti, td, ts, lo, hi)
    ref.reset()
    for name, v in zip(("kp", "ti", "td", "ts", "lo", "hi"), params, strict=True):
        plc[f"Main.{name}"] = v
    plc["Main.en"] = False
    plc.scan()
    outs = []
    for en, direct, sp, pv in steps:
        plc["Main.en"], plc["Main.direct"], plc["Main.sp"], plc["Main.pv"] = en, direct, sp, pv
        plc.scan()
        outs.append((plc["Main.out"], ref.step(en, direct, sp, pv)))
    return outs


params = st.tuples(st.integers(1, 10000), st.sampled_from([0, 1, 50, 12000, 20000]),
                   st.sampled_from([0, 0, 5, 100]), st.integers(1, 100),
                   st.integers(0, 2000), st.integers(2000, 10000))
steps = st.lists(st.tuples(st.booleans() | st.just(True), st.booleans(),
                           st.integers(-200, 200), st.integers(-200, 200)), min_size=1, max_size=40)


@settings(max_examples=80, deadline=None)
@given(params, steps)
def test_pid_when_random_error_sequence_then_st_matches_transcription(project_plc, p, seq):
    for got, want in run_both(project_plc, p, seq):
        assert got == want


def test_pid_when_seed_settings_then_starts_high_and_closes_down(project_plc):
    # joint 1 (PID 0): 20 degrees to go, the joint closing in one degree per scan
    seq = [(True, False, 20, pv) for pv in range(0, 21)]
    outs = [got for got, _ in run_both(project_plc, (5000, 12000, 0, 2, 1023, 1440), seq)]
    assert outs[0] == 1440                     # OUT_MIN + 50 * 20 clamps at the top
    assert all(a >= b for a, b in zip(outs, outs[1:], strict=False))  # then only closes down
    assert outs[-1] == 1023                    # at zero error it sits at the lower limit


def test_pid_when_ti_zero_then_positional_with_5000_offset(project_plc):
    outs = run_both(project_plc, (100, 0, 0, 2, 0, 10000), [(True, False, 30, 10)])
    assert outs[0][0] == 5000 + 20             # Kp 1.00 * e 20 + 5000


def test_pid_when_disabled_then_output_zero(project_plc):
    outs = run_both(project_plc, (5000, 12000, 0, 2, 1023, 1440), [(False, False, 50, 0)])
    assert outs[0][0] == 0


def test_pid_when_direct_action_then_error_sign_flips(project_plc):
    rev = run_both(project_plc, (5000, 12000, 0, 2, 1023, 1440), [(True, False, 0, 5)])
    direct = run_both(project_plc, (5000, 12000, 0, 2, 1023, 1440), [(True, True, 0, 5)])
    assert rev[0][0] == 1023 and direct[0][0] == 1023 + 250
