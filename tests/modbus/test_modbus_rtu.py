"""Modbus RTU over a pty pair (parity N: a pty cannot do the seed's 8E1)."""

from __future__ import annotations

import asyncio
import os
import select
import struct
import threading
import time
import tty
from collections.abc import Iterator

import pytest

from stvm.modbus.host import ScanHost
from stvm.modbus.rtu import RtuServer, crc16, open_serial, with_crc
from tests.modbus.conftest import FunctionTarget, demo_scan


@pytest.fixture
def line() -> Iterator[tuple[int, RtuServer, ScanHost]]:
    master, slave = os.openpty()
    tty.setraw(master)
    path = os.ttyname(slave)
    host = ScanHost(FunctionTarget(demo_scan), period_s=0.01)
    host.start()
    loop = asyncio.new_event_loop()
    server = RtuServer(host, unit=1)
    started = threading.Event()

    def main() -> None:
        asyncio.set_event_loop(loop)

        async def go() -> None:
            server.start(path, parity="N")
            started.set()

        loop.run_until_complete(go())
        loop.run_forever()

    t = threading.Thread(target=main, daemon=True)
    t.start()
    assert started.wait(5)
    yield master, server, host
    loop.call_soon_threadsafe(loop.stop)
    t.join(5)
    if server.fd is not None:
        os.close(server.fd)
    os.close(master)
    os.close(slave)
    host.close()


def ask(master: int, frame: bytes, wait: float = 0.5) -> bytes:
    os.write(master, frame)
    out = b""
    deadline = time.monotonic() + wait
    while time.monotonic() < deadline:
        r, _, _ = select.select([master], [], [], 0.02)
        if r:
            out += os.read(master, 256)
        elif out:
            break
    return out


def test_crc16_when_spec_example_then_known_value() -> None:
    # "01 03 00 00 00 0A" -> CRC C5CD sent as CD C5 (a frame common in Modbus tutorials)
    assert with_crc(bytes.fromhex("01030000000A"))[-2:] == bytes.fromhex("C5CD")
    assert crc16(b"") == 0xFFFF


def test_rtu_when_fc16_float_then_written_and_read_back(line) -> None:  # noqa: ANN001
    master, _, host = line
    lo, hi = struct.unpack("<HH", struct.pack("<f", 2.5))
    reply = ask(master, with_crc(struct.pack(">BBHHBHH", 1, 16, 130, 2, 4, lo, hi)))
    assert reply == with_crc(struct.pack(">BBHH", 1, 16, 130, 2))
    assert host.memory["%MF130"] == 2.5
    reply = ask(master, with_crc(struct.pack(">BBHH", 1, 3, 130, 2)))
    assert reply == with_crc(struct.pack(">BBBHH", 1, 3, 4, lo, hi))


def test_rtu_when_other_slave_or_bad_crc_then_silent(line) -> None:  # noqa: ANN001
    master, server, _ = line
    assert ask(master, with_crc(struct.pack(">BBHH", 2, 3, 0, 1)), 0.2) == b""
    bad = bytearray(with_crc(struct.pack(">BBHH", 1, 3, 0, 1)))
    bad[-1] ^= 0xFF
    assert ask(master, bytes(bad), 0.2) == b""
    assert server.dropped == 1
    # and the line still works afterwards
    assert ask(master, with_crc(struct.pack(">BBHH", 1, 3, 0, 1)))[:3] == bytes((1, 3, 2))


def test_rtu_when_exception_case_then_exception_reply(line) -> None:  # noqa: ANN001
    master, _, _ = line
    assert ask(master, with_crc(struct.pack(">BBHH", 1, 3, 2999, 2))) == with_crc(
        bytes((1, 0x83, 2)))


def test_rtu_when_broadcast_write_then_applied_without_reply(line) -> None:  # noqa: ANN001
    master, _, host = line
    assert ask(master, with_crc(struct.pack(">BBHH", 0, 6, 5, 77)), 0.2) == b""
    assert host.memory["%MW5"] == 77


def test_open_serial_when_pty_and_even_parity_then_clear_error() -> None:
    master, slave = os.openpty()
    try:
        with pytest.raises(OSError, match="parity|cannot set"):
            fd = open_serial(os.ttyname(slave), 19200, "E")
            os.close(fd)
        with pytest.raises(ValueError):
            open_serial(os.ttyname(slave), 12345, "N")
    finally:
        os.close(master)
        os.close(slave)
