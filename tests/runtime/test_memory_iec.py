"""The iec (CODESYS byte-offset) profile over the same word array."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from stvm.runtime.memory import AddressError, MemoryImage, get_profile


@pytest.fixture
def mem() -> MemoryImage:
    return MemoryImage("iec")


def test_iec_when_md1_written_then_mw2_and_mw3_change(mem: MemoryImage) -> None:
    mem["%MD1"] = 0x12345678
    assert mem.read("%MW2", "unsigned") == 0x5678 and mem.read("%MW3", "unsigned") == 0x1234
    assert mem["%MB4"] == 0x78 and mem["%MB7"] == 0x12


def test_iec_when_bit_written_then_byte_shows_it(mem: MemoryImage) -> None:
    mem["%MX1.3"] = True
    assert mem["%MB1"] == 8 and mem["%MB0"] == 0 and mem.words[0] == 0x0800
    mem["%MB1"] = 0xFF
    mem["%MX1.3"] = False
    assert mem["%MB1"] == 0xF7


@given(st.integers(0, 5999), st.integers(0, 255))
def test_iec_when_byte_written_then_only_that_byte_changes(byte: int, v: int) -> None:
    mem = MemoryImage("iec")
    mem[f"%MB{byte}"] = v
    assert mem[f"%MB{byte}"] == v
    assert sum(mem.words) == v << ((byte % 2) * 8)


def test_iec_when_ml_written_then_four_words(mem: MemoryImage) -> None:
    mem["%ML1"] = -2
    assert mem.words[4:8] == [0xFFFE, 0xFFFF, 0xFFFF, 0xFFFF] and mem["%ML1"] == -2
    mem["%ML2"] = 1.5  # a float in a 64-bit address is stored as LREAL bits
    assert mem.read("%ML2", "real") == 1.5


def test_iec_when_real_in_md_then_read_as_real(mem: MemoryImage) -> None:
    mem["%MD10"] = 0.25
    assert mem.read("%MD10", "real") == 0.25


@pytest.mark.parametrize("text", ["%M57", "%MF1", "%MX1", "%MX1.8", "%MX6000.0", "%MB6000",
                                  "%MW3000", "%MD1500", "%ML750", "%KW0", "%IW0.1.2"])
def test_iec_when_twido_spelling_or_out_of_range_then_error(text: str) -> None:
    with pytest.raises(AddressError):
        get_profile("iec").parse(text)


def test_iec_when_io_then_same_points_as_twido() -> None:
    iec, twido = get_profile("iec"), get_profile("twido")
    for text in ("%IX0.23", "%QX0.15", "%IW1.3", "%QW1.1"):
        assert iec.parse(text) == twido.parse(text)
    assert MemoryImage("iec").outputs().keys() == MemoryImage("twido").outputs().keys()
