"""pymodbus client round trips for every function code and data type, through a scanning PLC."""

from __future__ import annotations

import time
from collections.abc import Iterator

import pytest
from pymodbus.client import ModbusTcpClient

from stvm.runtime.memory import StoreWrite
from tests.modbus.conftest import Rig


@pytest.fixture
def client(rig: Rig) -> Iterator[ModbusTcpClient]:
    c = ModbusTcpClient("127.0.0.1", port=rig.port, timeout=2, retries=0)
    assert c.connect()
    yield c
    c.close()


def wait_scans(rig: Rig, n: int = 2, timeout: float = 2.0) -> None:
    start = rig.host.scan_count
    deadline = time.monotonic() + timeout
    while rig.host.scan_count < start + n:
        assert time.monotonic() < deadline, "the PLC stopped scanning"
        time.sleep(0.002)


def test_fc3_fc16_when_float_written_then_plc_copies_it(rig: Rig, client: ModbusTcpClient) -> None:
    regs = client.convert_to_registers(-12.375, client.DATATYPE.FLOAT32, word_order="little")
    assert not client.write_registers(130, regs).isError()
    assert rig.host.memory["%MF130"] == -12.375  # applied between scans, before the reply
    wait_scans(rig)
    r = client.read_holding_registers(200, count=2)
    assert client.convert_from_registers(r.registers, client.DATATYPE.FLOAT32,
                                         word_order="little") == -12.375


def test_fc6_when_register_written_then_echo_and_read_back(rig: Rig, client: ModbusTcpClient) -> None:
    r = client.write_register(7, 41)
    assert not r.isError() and r.registers == [41]
    assert client.read_holding_registers(7, count=1).registers == [41]
    assert rig.host.memory["%MW7"] == 41


def test_fc16_when_dint_and_int_then_signed_low_word_first(rig: Rig, client: ModbusTcpClient) -> None:
    regs = client.convert_to_registers(-100000, client.DATATYPE.INT32, word_order="little")
    client.write_registers(20, regs)
    client.write_registers(30, client.convert_to_registers(-5, client.DATATYPE.INT16))
    assert rig.host.memory["%MD20"] == -100000 and rig.host.memory["%MW30"] == -5
    back = client.read_holding_registers(20, count=2).registers
    assert client.convert_from_registers(back, client.DATATYPE.INT32, word_order="little") == -100000


def test_fc3_when_many_registers_then_max_125(rig: Rig, client: ModbusTcpClient) -> None:
    client.write_registers(2800, list(range(1, 124)))
    r = client.read_holding_registers(2800, count=125)
    assert r.registers[:123] == list(range(1, 124)) and len(r.registers) == 125


def test_fc5_fc1_when_coil_written_then_plc_mirrors_it(rig: Rig, client: ModbusTcpClient) -> None:
    assert not client.write_coil(57, True).isError()
    wait_scans(rig)
    assert client.read_coils(57, count=4).bits[:4] == [True, False, False, True]  # %M60 mirror
    client.write_coil(57, False)
    wait_scans(rig)
    assert client.read_coils(60, count=1).bits[0] is False


def test_fc15_when_coils_written_then_bits_land(rig: Rig, client: ModbusTcpClient) -> None:
    pattern = [True, False, True, True, False, False, False, True, True]
    assert not client.write_coils(200, pattern).isError()
    assert client.read_coils(200, count=9).bits[:9] == pattern
    assert [rig.host.memory[f"%M{200 + k}"] for k in range(9)] == pattern


def test_fc2_fc4_when_inputs_latched_then_readable(rig: Rig, client: ModbusTcpClient) -> None:
    rig.host.submit([StoreWrite("ibits", 3, (1,)), StoreWrite("iwords", 2, (4095,))]).result(1)
    assert client.read_discrete_inputs(0, count=24).bits[:5] == [False] * 3 + [True, False]
    assert client.read_input_registers(0, count=4).registers == [0, 0, 4095, 0]


def test_fc43_when_device_id_then_names_stvm(client: ModbusTcpClient) -> None:
    r = client.read_device_information(read_code=1)
    assert not r.isError() and r.information[0] == b"stvm"
    r = client.read_device_information(read_code=2)
    assert b"Twido" in r.information[4]
    r = client.read_device_information(read_code=4, object_id=5)
    assert list(r.information) == [5]


def test_fc8_when_echo_then_same_data(client: ModbusTcpClient) -> None:
    r = client.diag_query_data(msg=b"\x12\x34")
    assert not r.isError() and r.message == b"\x12\x34"


def test_status_block_when_scanning_then_run_and_counts(rig: Rig, client: ModbusTcpClient) -> None:
    from stvm.modbus.register_map import status_registers_for

    wait_scans(rig, 3)
    base = rig.server.rmap.status.base
    regs = client.read_holding_registers(base, count=rig.server.rmap.status.SIZE).registers
    status = status_registers_for([0] * base + regs, rig.server.rmap.status)
    assert status["state"] == "RUN" and status["scan_count"] >= 3
    assert status["fault_code"] == 0 and status["fault_pou"] == ""
