"""Acquire (st_src/calibration.st) against the Python transcription of the seed's lines."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plant.sensors import plc_angle_deg
from stvm.sim.reference import plc_angle, plc_angle_int


@pytest.fixture(scope="module")
def plc():
    from stvm.sim.loop import default_sources, load_controller

    return load_controller(default_sources()).start()


@settings(max_examples=60, deadline=None)
@given(st.tuples(st.integers(0, 4095), st.integers(0, 4095), st.integers(0, 4095)))
def test_acquire_when_any_counts_then_angles_match_seed_lines(plc, counts):
    for k, c in enumerate(counts):
        plc.memory[f"%IW1.{k}"] = c
    plc.scan()
    for j, (real_addr, int_addr) in enumerate((("%MF202", "%MW20"), ("%MF302", "%MW90"),
                                               ("%MF402", "%MW39"))):
        assert plc.memory[real_addr] == plc_angle(j, counts[j])
        assert plc.memory[int_addr] == plc_angle_int(j, counts[j])
        assert plc.memory[real_addr] == pytest.approx(plc_angle_deg(j, counts[j]), abs=1e-3)


def test_acquire_when_joint3_at_listing_line_then_reads_absolute_angle(plc):
    # 3800 counts = 9.277 V: listing line -10.564 V - 30.77 = -128.77 -> |.| = 128.77
    plc.memory["%IW1.2"] = 3800
    plc.scan()
    assert plc.memory["%MF402"] == pytest.approx(128.77, abs=0.01)
    assert plc.memory["%MW39"] == 129
