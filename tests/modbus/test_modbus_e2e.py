"""End to end: ``stvm serve`` (the ST controller of st_src/ and the flow plant) in a subprocess,
driven by the HMI client and ``stvm hmi`` through Modbus TCP on loopback."""

from __future__ import annotations

import re
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from stvm.modbus.client import HmiClient

ROOT = Path(__file__).resolve().parents[2]
# Points reached by the plant's kinematics at (0, 20, -100), (40, 5, -80) and (20, 10, -90)
# degrees, in the HMI frame (cm, Y shifted by -9.3 as the seed's PLC does).
PICK = (45.3, -9.3, 11.5)
PLACE = (37.5, 22.1, 5.4)
REST = (43.7, 6.6, 7.1)


@pytest.fixture(scope="module")
def served() -> Iterator[int]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "stvm", "serve", str(ROOT / "st_src"), "--tcp", "127.0.0.1:0",
         "--speed", "20", "--duration", "120"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        m = re.search(r"Modbus TCP on 127\.0\.0\.1:(\d+)", line)
        if not m:
            proc.kill()
            pytest.fail(f"stvm serve did not start: {line}{proc.stderr.read() if proc.stderr else ''}")
        yield int(m.group(1))
    finally:
        proc.terminate()
        proc.wait(10)


def test_hmi_when_pick_and_place_then_cycle_completes_through_the_slave(served: int) -> None:
    with HmiClient("127.0.0.1", served, timeout=3) as hmi:
        before = hmi.wait_for(lambda s: s.plc["scan_count"] >= 1, timeout=10, poll=0.02)
        assert before.plc["state"] == "RUN" and before.steps == (0,)
        hmi.pick_place(PICK, PLACE, REST)
        phases: list[int] = []
        deadline = time.monotonic() + 60
        while True:
            st = hmi.status()
            if not phases or phases[-1] != st.phase:
                phases.append(st.phase)
            if st.cycles >= before.cycles + 1:
                break
            assert st.status < 10, f"target refused or fault: {st.render()}"
            assert time.monotonic() < deadline, f"no cycle after 60 s: {phases}\n{st.render()}"
            time.sleep(0.02)
        assert {2, 3, 4, 5, 6} <= set(phases)  # to pick, close, to place, open, to rest
        st = hmi.status()
        assert st.status == 2 and st.fault_code == 0 and st.plc["state"] == "RUN"
        assert st.plc["scan_count"] > before.plc["scan_count"]
        # the arm came back to rest: measured angles close to the rest pose (20, 10, -90)
        assert all(abs(a - d) <= 3.0 for a, d in zip(st.actual_deg, st.desired_deg, strict=True))


def test_hmi_cli_when_status_and_bad_usage_then_output_and_exit_codes(served: int) -> None:
    run = [sys.executable, "-m", "stvm", "hmi", "--port", str(served)]
    done = subprocess.run(run + ["status"], capture_output=True, text=True, timeout=30, cwd=ROOT)
    assert done.returncode == 0 and "PLC RUN" in done.stdout and "J3" in done.stdout
    done = subprocess.run(run + ["--count", "2", "--interval", "0.05", "watch"],
                          capture_output=True, text=True, timeout=30, cwd=ROOT)
    assert done.returncode == 0 and done.stdout.count("PLC RUN") == 2
    done = subprocess.run(run + ["goto", "1", "2"], capture_output=True, text=True, timeout=30)
    assert done.returncode == 2 and "goto takes 3 numbers" in done.stderr
    done = subprocess.run(run + ["dance"], capture_output=True, text=True, timeout=30)
    assert done.returncode == 2 and "unknown command" in done.stderr


def test_hmi_when_stop_then_plc_back_to_state0(served: int) -> None:
    with HmiClient("127.0.0.1", served, timeout=3) as hmi:
        hmi.goto(*PICK)
        hmi.wait_for(lambda s: s.phase == 8 or s.status == 1, timeout=20, poll=0.02)
        hmi.stop()
        st = hmi.wait_for(lambda s: s.steps == (0,) and s.phase == 0, timeout=20, poll=0.02)
        assert st.valves == ()


def test_hmi_when_no_slave_then_clear_error() -> None:
    done = subprocess.run([sys.executable, "-m", "stvm", "hmi", "--port", "1", "--timeout",
                           "0.5", "status"], capture_output=True, text=True, timeout=30, cwd=ROOT)
    assert done.returncode in (1, 2) and "stvm hmi:" in done.stderr and "Traceback" not in done.stderr


def test_serve_when_bad_arguments_then_usage_errors() -> None:
    for extra, msg in ((["--tcp", "nonsense"], "HOST:PORT"), (["--rtu", "/nonexistent/tty"], "RTU on"),
                       (["--rtu-line", "19200,9E1"], "--rtu-line"),
                       (["--unit-ids", "1,300"], "0..255"), (["--speed", "0"], "--speed"),
                       (["--frame-timeout", "0"], "--frame-timeout"),
                       (["--frame-timeout", "-1"], "--frame-timeout")):
        done = subprocess.run([sys.executable, "-m", "stvm", "serve", *extra], capture_output=True,
                              text=True, timeout=30, cwd=ROOT)
        assert done.returncode == 2 and msg in done.stderr, done.stderr


def test_serve_when_rtu_on_a_pty_then_answers_as_slave_1() -> None:
    import os
    import select
    import struct
    import tty

    from stvm.modbus.rtu import with_crc

    master, slave = os.openpty()
    tty.setraw(master)
    proc = subprocess.Popen(
        [sys.executable, "-m", "stvm", "serve", str(ROOT / "st_src"), "--tcp", "127.0.0.1:0",
         "--rtu", os.ttyname(slave), "--rtu-line", "19200,8N1", "--duration", "60"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        assert proc.stdout is not None
        lines = [proc.stdout.readline(), proc.stdout.readline()]
        assert any("Modbus RTU on" in line for line in lines), lines
        os.write(master, with_crc(struct.pack(">BBHH", 1, 3, 2980, 1)))  # PLC state word
        reply = b""
        deadline = time.monotonic() + 5
        while len(reply) < 7 and time.monotonic() < deadline:
            if select.select([master], [], [], 0.05)[0]:
                reply += os.read(master, 64)
        assert reply == with_crc(bytes((1, 3, 2, 0, 1)))  # RUN
    finally:
        proc.terminate()
        proc.wait(10)
        os.close(master)
        os.close(slave)


def test_hmi_cli_when_plc_stop_run_restart_then_states(served: int) -> None:
    """Last in this module: it restarts the shared server's PLC."""
    run = [sys.executable, "-m", "stvm", "hmi", "--port", str(served)]

    def hmi(*words: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(run + list(words), capture_output=True, text=True, timeout=30,
                              cwd=ROOT)

    done = hmi("plc-stop")
    assert done.returncode == 0 and "PLC stop: PLC STOP" in done.stdout, done.stderr
    with HmiClient("127.0.0.1", served, timeout=3) as client:
        first = client.plc_status()
        time.sleep(0.3)
        st = client.status()
        assert st.plc["state"] == "STOP" and st.plc["idle_ticks"] > first["idle_ticks"]
        assert st.plc["scan_count"] == first["scan_count"]  # no program scans in STOP
    done = hmi("plc-status")
    assert done.returncode == 0 and "PLC STOP" in done.stdout and "idle ticks" in done.stdout
    done = hmi("status")
    assert done.returncode == 0 and "PLC STOP" in done.stdout
    done = hmi("plc-run")
    assert done.returncode == 0 and "PLC run: PLC RUN" in done.stdout
    done = hmi("plc-restart", "--cold")
    assert done.returncode == 0 and "PLC cold restart: PLC RUN" in done.stdout
    done = hmi("plc-restart")
    assert done.returncode == 0 and "PLC warm restart: PLC RUN" in done.stdout
    done = hmi("--cold", "plc-run")
    assert done.returncode == 2 and "--cold goes with plc-restart" in done.stderr


def test_serve_when_frame_timeout_option_then_half_frame_closed_after_it(tmp_path: Path) -> None:
    import socket

    src = tmp_path / "count.st"
    src.write_text("PROGRAM Main\n VAR n AT %MW10 : INT; END_VAR\n n := n + 1;\nEND_PROGRAM\n")
    proc = subprocess.Popen(
        [sys.executable, "-m", "stvm", "serve", str(src), "--plant", "none", "--tcp",
         "127.0.0.1:0", "--frame-timeout", "0.4", "--duration", "30"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        m = re.search(r"Modbus TCP on 127\.0\.0\.1:(\d+)", line)
        assert m, line
        with socket.create_connection(("127.0.0.1", int(m.group(1))), timeout=5) as s:
            s.sendall(bytes((0, 1, 0, 0, 0, 6, 1)))  # an MBAP header without its PDU
            t0 = time.monotonic()
            s.settimeout(5)
            assert s.recv(1) == b""  # closed by the server
            waited = time.monotonic() - t0
        assert 0.3 <= waited < 2.5, waited  # 0.4 s, not the default 3 s
    finally:
        proc.terminate()
        proc.wait(10)
