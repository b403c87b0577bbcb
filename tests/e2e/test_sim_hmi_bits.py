"""The seed's transition bits (%M0..%M52) and reached flags (%M100/101) as the HMI reads them.

The seed's symbol table (shared/seed listing, "Memory bits (%M)" and "Symbols") names a bit per
transition of its state graph: the 28 it used (%M0..%M48) and the ones it declared for arcs it
left unused (Tk_0, T5_4, ...), which this controller uses. The table below is copied from the
listing, not from st_src/, so it checks the addresses as well as the behaviour: a bit is TRUE
exactly in the scan its transition clears.
"""

from __future__ import annotations

import pytest

from plant.manipulator import make_plant
from stvm.sim import ClosedLoop, IoBinding
from stvm.sim.loop import (
    HMI,
    active_step,
    default_sources,
    load_controller,
)

# the seed's used transition bits (symbol table "Yes")
SEED_USED = {
    "T0_1": 0, "T1_2": 1, "T2_3": 2, "T3_4": 3, "T4_5": 4, "T4_6": 5, "T1_0": 6, "T5_7": 14,
    "T6_7": 15, "T7_8": 16, "T8_9": 17, "T9_10": 18, "T10_11": 19, "T11_12": 20, "T11_13": 21,
    "T12_14": 22, "T13_14": 23, "T14_15": 31, "T15_16": 32, "T21_0": 40, "T9_8": 41,
    "T16_15": 42, "T16_17": 43, "T17_18": 44, "T18_19": 45, "T18_20": 46, "T19_21": 47,
    "T20_21": 48}
# declared "No" in the seed's symbol table, used by this controller's graph
SEED_DECLARED = {
    "T2_0": 7, "T3_0": 8, "T4_0": 9, "T5_0": 10, "T5_4": 12, "T6_4": 13, "T7_0": 24,
    "T8_0": 25, "T9_0": 26, "T10_0": 27, "T11_0": 28, "T12_0": 29, "T13_0": 30, "T14_0": 33,
    "T15_0": 34, "T16_0": 35, "T17_0": 36, "T18_0": 37, "T19_0": 38, "T20_0": 39,
    "T13_11": 49, "T12_11": 50, "T20_18": 51, "T19_18": 52}
BITS = {**SEED_USED, **SEED_DECLARED}
ANGLE1_REACHED, ANGLE2_REACHED = 100, 101


@pytest.fixture(scope="module")
def project():
    return load_controller(default_sources())


def _loop(project):
    plc = project.start()
    plant = make_plant("flow", None, 0)
    loop = ClosedLoop(plc, plant, IoBinding.from_plant(plant.config))
    loop.step()
    return loop


def _step(mem) -> int:
    return active_step(int(mem["%MW0"]) & 0xFFFF, int(mem["%MW1"]) & 0xFFFF)


def _bits(mem) -> set[str]:
    bits = mem.mbits
    return {name for name, i in BITS.items() if bits[i]}


def test_bits_when_cycle_runs_then_each_bit_is_true_exactly_in_the_scan_its_arc_fires(project):
    loop = _loop(project)
    mem = loop.memory
    mem[HMI["start"]] = True
    prev, seen, arrivals = _step(mem), set(), 0
    for _ in range(3000):
        loop.step()
        step, bits = _step(mem), _bits(mem)
        expected = set() if step == prev else {f"T{prev}_{step}"}
        assert bits == expected, (prev, step, bits)
        seen |= bits
        if step == 21:
            arrivals += 1
            assert mem.mbits[ANGLE1_REACHED] and mem.mbits[ANGLE2_REACHED]
        if step == 1:
            assert not mem.mbits[ANGLE1_REACHED] and not mem.mbits[ANGLE2_REACHED]
        if step in (8, 9, 10, 11, 12, 13):
            assert mem.mbits[ANGLE1_REACHED] and not mem.mbits[ANGLE2_REACHED]
        prev = step
        if int(mem[HMI["cycles"]]) >= 1:
            break
    assert arrivals == 3
    # every arc of the normal path of the graph, in both directions of at least one joint
    assert {"T0_1", "T1_2", "T2_3", "T3_4", "T7_8", "T8_9", "T9_10", "T10_11", "T14_15",
            "T15_16", "T16_17", "T17_18", "T21_0"} <= seen
    assert {"T4_5", "T4_6"} <= seen and ({"T5_7", "T6_7"} & seen)


def test_bits_when_stop_during_joint2_move_then_its_stop_arc_bit_is_set_in_that_scan(project):
    loop = _loop(project)
    mem = loop.memory
    mem[HMI["start"]] = True
    for _ in range(600):
        loop.step()
        if _step(mem) in (12, 13) and any(loop.ports.digital().values()):
            break
    step = _step(mem)
    assert step in (12, 13), "joint 2 never moved"
    mem[HMI["stop"]] = True
    loop.step()
    assert _step(mem) == 0 and _bits(mem) == {f"T{step}_0"}
    assert not mem.mbits[ANGLE1_REACHED] and not mem.mbits[ANGLE2_REACHED]
    loop.step()
    assert _bits(mem) == set()
