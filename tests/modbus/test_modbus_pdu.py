"""The PDU layer alone (no sockets): device identification, diagnostics, the iec map."""

from __future__ import annotations

import struct
import subprocess
import sys

from stvm.modbus import pdu as P
from stvm.modbus.register_map import RegisterMap
from stvm.runtime.memory import MemoryImage


def _handle(pdu: bytes, profile: str = "twido") -> bytes | P.WriteRequest:
    return P.handle(pdu, RegisterMap.for_profile(profile), MemoryImage(profile).snapshot())


def test_pdu_when_device_id_individual_unknown_then_02() -> None:
    assert _handle(bytes((43, 14, 4, 0x55))) == bytes((0xAB, 2))


def test_pdu_when_device_id_basic_then_three_objects() -> None:
    reply = _handle(bytes((43, 14, 1, 0)))
    assert isinstance(reply, bytes) and reply[:7] == bytes((43, 14, 1, 0x82, 0, 0, 3))
    assert reply[7:13] == bytes((0, 4)) + b"stvm"


def test_pdu_when_mei_type_not_14_then_01() -> None:
    assert _handle(bytes((43, 13, 1, 0))) == bytes((0xAB, 1))


def test_pdu_when_diagnostics_other_subfunction_then_01() -> None:
    assert _handle(bytes((8, 0, 1, 0, 0))) == bytes((0x88, 1))


def test_pdu_when_iec_profile_then_no_coils_but_registers() -> None:
    assert _handle(struct.pack(">BHH", 1, 0, 1), "iec") == bytes((0x81, 1))
    assert isinstance(_handle(struct.pack(">BHH", 6, 10, 1), "iec"), P.WriteRequest)


def test_pdu_when_write_valid_then_one_store_write_for_the_whole_request() -> None:
    req = _handle(struct.pack(">BHHBHH", 16, 130, 2, 4, 0, 0x3FC0))
    assert isinstance(req, P.WriteRequest) and len(req.writes) == 1
    assert req.writes[0].values == (0, 0x3FC0) and req.reply == struct.pack(">BHH", 16, 130, 2)


def test_memory_when_imported_then_no_numpy_or_pymodbus() -> None:
    code = ("import sys, stvm.runtime.memory; "
            "bad = [m for m in ('numpy', 'pymodbus') if m in sys.modules]; "
            "sys.exit(1 if bad else 0)")
    assert subprocess.run([sys.executable, "-c", code], timeout=30).returncode == 0
