"""Bad requests on the wire: exception codes, malformed frames, half frames; the server goes on."""

from __future__ import annotations

import struct

import pytest

from stvm.modbus.register_map import RegisterMap, WriteProtection, parse_ranges
from tests.modbus.conftest import Rig, adu, is_closed, make_rig, recv_adu, transact


def read_req(fc: int, start: int, count: int) -> bytes:
    return struct.pack(">BHH", fc, start, count)


@pytest.mark.parametrize("fc", [7, 11, 17, 20, 22, 23, 24, 0x41, 0x7F])
def test_server_when_function_unsupported_then_exception_01(rig: Rig, fc: int) -> None:
    with rig.raw() as s:
        assert transact(s, bytes((fc, 0, 0, 0, 1))) == bytes((fc | 0x80, 1))


@pytest.mark.parametrize("pdu", [
    read_req(3, 2999, 2), read_req(3, 3000, 1), read_req(3, 65535, 1), read_req(1, 256, 1),
    read_req(1, 250, 7), read_req(2, 24, 1), read_req(4, 4, 1), read_req(4, 0, 5),
    struct.pack(">BHH", 6, 3000, 1), struct.pack(">BHH", 5, 256, 0xFF00),
    struct.pack(">BHHB", 16, 2999, 2, 4) + b"\0" * 4, struct.pack(">BHHB", 15, 255, 2, 1) + b"\3",
])
def test_server_when_address_outside_image_then_exception_02(rig: Rig, pdu: bytes) -> None:
    with rig.raw() as s:
        assert transact(s, pdu) == bytes((pdu[0] | 0x80, 2))


@pytest.mark.parametrize("pdu", [
    read_req(3, 0, 0), read_req(3, 0, 126), read_req(4, 0, 0), read_req(1, 0, 2001),
    read_req(2, 0, 0), read_req(1, 0, 0),
    struct.pack(">BHH", 5, 3, 0x1234),                           # coil value not 0000/FF00
    struct.pack(">BHHB", 16, 0, 124, 2) + b"\0" * 2,              # > 123 registers
    struct.pack(">BHHB", 16, 0, 2, 3) + b"\0" * 3,                # byte count != 2*quantity
    struct.pack(">BHHB", 16, 0, 2, 4) + b"\0" * 3,                # data shorter than byte count
    struct.pack(">BHHB", 16, 0, 0, 0),                            # zero quantity
    struct.pack(">BHHB", 15, 0, 1969, 247) + b"\0" * 247,         # > 1968 coils
    struct.pack(">BHHB", 15, 0, 9, 1) + b"\0",                    # 9 coils need 2 bytes
    struct.pack(">BHH", 3, 0, 1) + b"\0",                         # FC3 one byte too long
    bytes((3, 0, 0)),                                             # FC3 too short
    bytes((6, 0)),                                                # FC6 too short
    bytes((43, 0x0E, 5, 0)),                                      # bad read device id code
])
def test_server_when_quantity_or_value_bad_then_exception_03(rig: Rig, pdu: bytes) -> None:
    with rig.raw() as s:
        assert transact(s, pdu) == bytes((pdu[0] | 0x80, 3))


def test_server_when_bad_request_then_image_untouched(rig: Rig) -> None:
    before = rig.host.snapshot.words
    with rig.raw() as s:
        transact(s, struct.pack(">BHHB", 16, 2999, 2, 4) + b"\1\1\1\1")
    assert rig.host.memory.words[2999] == before[2999]


def test_server_when_write_protected_then_exception_02_or_01() -> None:
    for code in (2, 1):
        prot = WriteProtection(parse_ranges(["130-135", "0-1"]), parse_ranges(["57", "59"]), code)
        r = make_rig(rmap=RegisterMap.for_profile("twido", prot))
        try:
            with r.raw() as s:
                assert transact(s, struct.pack(">BHH", 6, 130, 5)) == struct.pack(">BHH", 6, 130, 5)
                assert transact(s, struct.pack(">BHH", 6, 136, 5)) == bytes((0x86, code))
                assert transact(s, struct.pack(">BHHB", 16, 134, 3, 6) + b"\0" * 6) == bytes(
                    (0x90, code))  # 134..136 crosses the end of the writable range
                assert transact(s, struct.pack(">BHH", 5, 57, 0xFF00))[0] == 5
                assert transact(s, struct.pack(">BHH", 5, 58, 0xFF00)) == bytes((0x85, code))
                assert transact(s, read_req(3, 136, 1))[0] == 3  # reads stay allowed
            assert r.host.memory["%MW136"] == 0 and r.host.memory["%M58"] is False
        finally:
            r.thread.stop()
            r.host.close()


def test_server_when_default_map_then_status_block_refused_but_control_word(rig: Rig) -> None:
    status = rig.server.rmap.status
    base = status.base
    with rig.raw() as s:
        for reg in range(base + 1, base + status.SIZE):
            assert transact(s, struct.pack(">BHH", 6, reg, 2)) == bytes((0x86, 2)), reg
        assert transact(s, struct.pack(">BHH", 6, base - 1, 2))[0] == 6
        # the control word takes PLC commands only, one register at a time
        assert transact(s, struct.pack(">BHH", 6, base, 9)) == bytes((0x86, 3))
        assert transact(s, struct.pack(">BHHBHH", 16, base, 2, 4, 2, 0)) == bytes((0x90, 2))
        assert transact(s, struct.pack(">BHHBHH", 16, base - 1, 2, 4, 5, 9)) == bytes((0x90, 3))
        assert transact(s, struct.pack(">BHH", 6, base, 0))[0] == 6  # no command
        assert transact(s, struct.pack(">BHH", 6, base, 2))[0] == 6  # STOP
    assert rig.host.state == 0 and rig.host.command_count == 1
    assert rig.host.memory.words[base - 1] == 2 and rig.host.memory.words[base] == 0


def test_register_map_when_protection_file_lists_status_block_then_still_refused() -> None:
    prot = WriteProtection(parse_ranges(["0-2999"]), None, 2)
    rmap = RegisterMap.for_profile("twido", prot)
    base = rmap.status.base
    assert rmap.protection.allows("holding_registers", 0, base + 1)  # control word listed
    assert not rmap.protection.allows("holding_registers", base + 1, 1)
    assert not rmap.protection.allows("holding_registers", 2999, 1)
    only_hmi = RegisterMap.for_profile("twido", WriteProtection(parse_ranges(["130-135"])))
    assert not only_hmi.protection.allows("holding_registers", base, 1)  # not listed


def test_server_when_unit_ids_restricted_then_others_get_0b() -> None:
    r = make_rig(unit_ids={1})
    try:
        with r.raw() as s:
            assert transact(s, read_req(3, 0, 1), unit=1)[0] == 3
            assert transact(s, read_req(3, 0, 1), unit=7) == bytes((0x83, 0x0B))
    finally:
        r.thread.stop()
        r.host.close()


@pytest.mark.parametrize("unit", [0, 1, 2, 247, 255])
def test_server_when_any_unit_id_then_answered(rig: Rig, unit: int) -> None:
    with rig.raw() as s:
        assert transact(s, read_req(3, 0, 1), unit=unit)[0] == 3


@pytest.mark.parametrize("frame", [
    struct.pack(">HHHB", 1, 1, 6, 1) + read_req(3, 0, 1),   # protocol id 1
    struct.pack(">HHHB", 1, 0, 1, 1),                        # length 1: no function code
    struct.pack(">HHHB", 1, 0, 0, 1),                        # length 0
    struct.pack(">HHHB", 1, 0, 300, 1) + b"\0" * 299,        # longer than an ADU can be
])
def test_server_when_mbap_malformed_then_only_that_connection_closes(rig: Rig, frame: bytes) -> None:
    with rig.raw() as bad, rig.raw() as good:
        assert transact(good, read_req(3, 0, 1))[0] == 3
        bad.sendall(frame)
        assert is_closed(bad)
        assert transact(good, read_req(3, 100, 1), tid=2)[0] == 3
    with rig.raw() as fresh:
        assert transact(fresh, read_req(3, 0, 1))[0] == 3


def test_server_when_valid_request_precedes_malformed_then_it_is_answered(rig: Rig) -> None:
    with rig.raw() as s:
        s.sendall(adu(5, 1, read_req(3, 0, 1)) + struct.pack(">HHHB", 6, 9, 6, 1))
        tid, _, reply = recv_adu(s)
        assert tid == 5 and reply[0] == 3
        assert is_closed(s)


def test_server_when_half_frame_then_closed_after_timeout_others_served() -> None:
    r = make_rig(frame_timeout=0.3)
    try:
        with r.raw() as half, r.raw() as good:
            half.sendall(adu(1, 1, read_req(3, 0, 1))[:9])
            for tid in range(1, 20):  # the other client keeps being served meanwhile
                assert transact(good, read_req(3, 0, 10), tid=tid)[0] == 3
            assert is_closed(half, wait=3.0)
            assert transact(good, read_req(3, 0, 1), tid=99)[0] == 3
    finally:
        r.thread.stop()
        r.host.close()


def test_server_when_frame_arrives_in_pieces_then_answered(rig: Rig) -> None:
    import time

    frame = adu(3, 1, read_req(3, 0, 2))
    with rig.raw() as s:
        for i in range(len(frame)):
            s.sendall(frame[i:i + 1])
            time.sleep(0.005)
        assert recv_adu(s)[0] == 3


def test_server_when_client_disconnects_mid_frame_then_server_keeps_serving(rig: Rig) -> None:
    s = rig.raw()
    s.sendall(adu(1, 1, read_req(3, 0, 1))[:5])
    s.close()
    with rig.raw() as good:
        assert transact(good, read_req(3, 0, 1))[0] == 3
