"""Pipelining, float-write atomicity under concurrent writers, 20 clients while the PLC scans."""

from __future__ import annotations

import struct
import threading

from pymodbus.client import ModbusTcpClient

from stvm.runtime.memory import MemoryImage
from tests.modbus.conftest import Rig, adu, make_rig, recv_adu, transact


def test_server_when_requests_pipelined_then_all_answered_in_order(rig: Rig) -> None:
    frames, expect = [], []
    for k in range(60):
        tid = 1000 + k
        if k % 3 == 0:
            frames.append(adu(tid, 1, struct.pack(">BHH", 6, 10, k)))
            expect.append((tid, struct.pack(">BHH", 6, 10, k)))
        else:
            last = k - (k % 3)  # the value written by the last write before this read
            frames.append(adu(tid, 1, struct.pack(">BHH", 3, 10, 1)))
            expect.append((tid, struct.pack(">BBH", 3, 2, last)))
    with rig.raw() as s:
        s.sendall(b"".join(frames))  # one segment (or as few as the kernel makes)
        got = [recv_adu(s) for _ in frames]
    assert [(tid, pdu) for tid, _, pdu in got] == expect


def _torn_counter(m: MemoryImage) -> None:
    """The PLC program: count scans that see %MF130 with unequal halves (a torn float)."""
    if m.words[130] != m.words[131]:
        m.words[300] = (m.words[300] + 1) & 0xFFFF
    m.words[301] = (m.words[301] + 1) & 0xFFFF


def test_server_when_concurrent_float_writers_then_never_torn() -> None:
    r = make_rig(period_s=0.001, scan=_torn_counter)
    errors: list[str] = []

    def writer(i: int) -> None:
        with r.raw() as s:
            for k in range(150):
                x = 0x3F80 + 16 * i + (k % 16)  # both halves equal: a mix of two writes shows
                value = struct.unpack("<f", struct.pack("<HH", x, x))[0]
                lo, hi = struct.unpack("<HH", struct.pack("<f", value))
                reply = transact(s, struct.pack(">BHHBHH", 16, 130, 2, 4, lo, hi), tid=k)
                if reply != struct.pack(">BHH", 16, 130, 2):
                    errors.append(f"writer {i}: {reply!r}")

    def reader() -> None:
        with r.raw() as s:
            for k in range(300):
                reply = transact(s, struct.pack(">BHH", 3, 130, 2), tid=k)
                lo, hi = struct.unpack_from(">HH", reply, 2)
                if lo != hi and (lo, hi) != (0, 0):
                    errors.append(f"torn read {lo:#x} {hi:#x}")

    try:
        threads = [threading.Thread(target=writer, args=(i,)) for i in range(6)]
        threads += [threading.Thread(target=reader) for _ in range(3)]
        for t in threads:
            t.start()
        for t in threads:
            t.join(60)
        assert not any(t.is_alive() for t in threads)
        assert errors == []
        snap = r.host.snapshot
        assert snap.words[300] == 0 and snap.words[301] > 0  # scanned, never saw a torn float
    finally:
        r.thread.stop()
        r.host.close()


def test_server_when_20_clients_poll_and_write_while_scanning_then_no_loss() -> None:
    r = make_rig(period_s=0.002)
    errors: list[str] = []
    n = 60

    def raw_client(i: int) -> None:
        reg = 1000 + i
        with r.raw(timeout=5) as s:
            for k in range(1, n + 1):
                if transact(s, struct.pack(">BHH", 6, reg, k), tid=2 * k) != struct.pack(
                        ">BHH", 6, reg, k):
                    errors.append(f"client {i}: bad echo")
                reply = transact(s, struct.pack(">BHH", 3, reg, 10), tid=2 * k + 1)
                if reply[:2] != b"\x03\x14" or len(reply) != 22:
                    errors.append(f"client {i}: malformed {reply!r}")
                elif struct.unpack_from(">H", reply, 2)[0] != k:
                    errors.append(f"client {i}: read {struct.unpack_from('>H', reply, 2)} not {k}")

    def pymodbus_client(i: int) -> None:
        reg = 1000 + i
        c = ModbusTcpClient("127.0.0.1", port=r.port, timeout=5, retries=0)
        assert c.connect()
        try:
            for k in range(1, n + 1):
                if c.write_register(reg, k).isError():
                    errors.append(f"pymodbus {i}: write error")
                rr = c.read_holding_registers(reg, count=10)
                if rr.isError() or rr.registers[0] != k:
                    errors.append(f"pymodbus {i}: read {rr}")
        finally:
            c.close()

    try:
        threads = [threading.Thread(target=raw_client, args=(i,)) for i in range(15)]
        threads += [threading.Thread(target=pymodbus_client, args=(i,)) for i in range(15, 20)]
        scans_before = r.host.scan_count
        for t in threads:
            t.start()
        for t in threads:
            t.join(90)
        assert not any(t.is_alive() for t in threads)
        assert errors == []
        assert [r.host.memory.words[1000 + i] for i in range(20)] == [n] * 20  # no lost write
        assert r.host.scan_count > scans_before  # the PLC kept scanning throughout
    finally:
        r.thread.stop()
        r.host.close()
