"""The cycle's default points are the ``:=`` initial values of st_src/config.st, and nothing else.

The engine writes located variables' declared initial values at a cold start
(``PICK_X AT %MD140 : REAL := 42.0`` holds 42.0 before the first scan), so the HMI fields hold
the declared points, ``stvm sim`` without ``--pick/--place/--rest`` runs the cycle on them
(it writes only the points it is given) and ``stvm hmi start`` against ``stvm serve`` too.
"""

from __future__ import annotations

import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from stvm.modbus.client import HmiClient
from stvm.sim import SimSetup, run
from stvm.sim.loop import HMI, POINT_GLOBALS, declared_points, default_sources, load_controller
from stvm.sim.reference import IK_LIMITS_DEG, IK_OK, ik_reference

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def project():
    return load_controller(default_sources())


def test_defaults_when_declared_in_config_then_every_point_has_an_initial_value(project):
    globals_ = project.program.globals
    for names in POINT_GLOBALS.values():
        for name in names:
            sym = globals_[name]
            assert sym.location is not None and isinstance(sym.initial, float), name
    pick = declared_points(project)["pick"]
    assert pick != (0.0, 0.0, 0.0)


def test_defaults_when_solved_then_each_point_reachable_inside_the_limits_with_margin(project):
    # reachable (status 0) and not on the edge of a joint window: 2 degrees inside each
    # limit, so a float32 rounding in the ST kinematics cannot turn a default into a refusal
    for key, p in declared_points(project).items():
        ref = ik_reference(*p)
        assert ref.status == IK_OK, (key, p, ref)
        for t, (lo, hi) in zip(ref.theta, IK_LIMITS_DEG, strict=True):
            assert lo + 2.0 <= t <= hi - 2.0, (key, p, ref.theta)


def test_sim_when_no_points_given_then_the_cycle_runs_on_the_declared_defaults(project):
    r = run(SimSetup(until_s=0.6, stop_when_done=False), project)
    assert r.points == declared_points(project)
    assert r.final_status == 1                         # checked and accepted: busy


def test_defaults_when_first_scan_then_hmi_fields_hold_the_declared_values(project):
    plc = project.start()
    plc.scan()
    mem = plc.memory
    for key, point in declared_points(project).items():
        got = tuple(float(mem[a]) for a in HMI[key])
        assert got == point, (key, got, point)


def test_serve_when_hmi_start_on_defaults_then_cycle_completes():
    proc = subprocess.Popen(
        [sys.executable, "-m", "stvm", "serve", str(ROOT / "st_src"), "--tcp", "127.0.0.1:0",
         "--speed", "50", "--duration", "60"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        assert proc.stdout is not None
        m = re.search(r"Modbus TCP on 127\.0\.0\.1:(\d+)", proc.stdout.readline())
        assert m, "stvm serve did not start"
        port = m.group(1)
        with HmiClient("127.0.0.1", int(port), timeout=3) as hmi:
            hmi.wait_for(lambda s: s.plc["scan_count"] >= 2, timeout=10, poll=0.02)
            done = subprocess.run([sys.executable, "-m", "stvm", "hmi", "--port", port, "start"],
                                  capture_output=True, text=True, timeout=30, cwd=ROOT)
            assert done.returncode == 0, done.stderr
            deadline = time.monotonic() + 30
            while True:
                st = hmi.status()
                assert st.status < 10, f"refused or fault: {st.render()}"
                if st.cycles >= 1:
                    break
                assert time.monotonic() < deadline, st.render()
                time.sleep(0.05)
            assert st.status == 2 and st.fault_code == 0
    finally:
        proc.terminate()
        proc.wait(10)
