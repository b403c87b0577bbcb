"""Standard FBs driven by step tables of Write / Scan / Run(ms) / Expect (STYLE.md habit 11).

``Run(ms)`` advances the virtual clock one scan period at a time and executes the FB at each
new timestamp; ``Scan()`` executes once at the current timestamp (to latch a Write).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from hypothesis import given
from hypothesis import strategies as st

from stvm.stdlib import block_class
from stvm.stdlib.signatures import FUNCTION_BLOCKS

MS = 1_000_000


@dataclass
class Write:
    values: dict[str, Any]


@dataclass
class Run:
    ms: int


@dataclass
class Scan:
    pass


@dataclass
class Expect:
    values: dict[str, Any]


def drive(fb_name: str, steps: list[object], scan_ms: int = 1) -> Any:
    fb = block_class(fb_name)()
    now = 0
    for i, step in enumerate(steps):
        if isinstance(step, Write):
            for k, val in step.values.items():
                setattr(fb, k, val)
        elif isinstance(step, Scan):
            fb.execute(now)
        elif isinstance(step, Run):
            for _ in range(step.ms // scan_ms):
                now += scan_ms * MS
                fb.execute(now)
        elif isinstance(step, Expect):
            got = {k: getattr(fb, k) for k in step.values}
            assert got == step.values, f"step {i} at {now / MS} ms: {got} != {step.values}"
    return fb


def test_every_fb_when_built_then_has_its_iec_attributes_in_initial_state() -> None:
    for name, fb in FUNCTION_BLOCKS.items():
        inst = block_class(name)()
        for p in fb.inputs + fb.outputs:
            value = getattr(inst, p.name)
            assert value in (False, 0), (name, p.name)
        inst.execute(0)


def test_ton_when_in_held_then_q_exactly_at_pt() -> None:
    drive("TON", [
        Write({"PT": 100 * MS, "IN": True}), Scan(), Expect({"Q": False, "ET": 0}),
        Run(99), Expect({"Q": False, "ET": 99 * MS}),
        Run(1), Expect({"Q": True, "ET": 100 * MS}),
        Run(50), Expect({"Q": True, "ET": 100 * MS}),
        Write({"IN": False}), Scan(), Expect({"Q": False, "ET": 0}),
        Write({"IN": True}), Run(60), Write({"IN": False}), Run(1), Write({"IN": True}),
        Run(60), Expect({"Q": False, "ET": 59 * MS}),  # restarted at the new rising edge
    ])


def test_ton_when_pt_zero_then_q_follows_in() -> None:
    drive("TON", [Write({"IN": True}), Scan(), Expect({"Q": True, "ET": 0})])


@given(st.integers(0, 500), st.integers(1, 40))
def test_ton_when_any_pt_and_scan_then_q_rises_at_first_scan_past_pt(pt_ms: int,
                                                                    scan: int) -> None:
    fb = block_class("TON")()
    fb.PT, fb.IN = pt_ms * MS, True
    fb.execute(0)
    now, first = 0, None
    while first is None:
        if fb.Q:
            first = now
        else:
            assert fb.ET == now < pt_ms * MS
            now += scan * MS
            fb.execute(now)
    assert first >= pt_ms * MS > first - scan * MS or first == 0 == pt_ms
    assert fb.ET == pt_ms * MS


def test_ton_ltime_when_ns_pt_then_same_semantics() -> None:
    fb = block_class("TON_LTIME")()
    fb.PT, fb.IN = 5, True
    fb.execute(100)
    fb.execute(104)
    assert not fb.Q and fb.ET == 4
    fb.execute(105)
    assert fb.Q and fb.ET == 5


def test_tof_when_in_falls_then_q_holds_for_pt() -> None:
    drive("TOF", [
        Write({"PT": 50 * MS}), Scan(), Expect({"Q": False, "ET": 0}),
        Write({"IN": True}), Scan(), Expect({"Q": True, "ET": 0}),
        Run(10), Write({"IN": False}), Scan(), Expect({"Q": True, "ET": 0}),
        Run(49), Expect({"Q": True, "ET": 49 * MS}),
        Run(1), Expect({"Q": False, "ET": 50 * MS}),
        Run(30), Expect({"Q": False, "ET": 50 * MS}),
        Write({"IN": True}), Scan(), Expect({"Q": True, "ET": 0}),
        Write({"IN": False}), Run(20), Write({"IN": True}), Scan(),
        Expect({"Q": True, "ET": 0}),  # IN back before PT: Q never fell
    ])


def test_tp_when_in_pulses_then_fixed_length_pulse() -> None:
    drive("TP", [
        Write({"PT": 30 * MS, "IN": True}), Scan(), Expect({"Q": True, "ET": 0}),
        Run(5), Write({"IN": False}), Run(10), Expect({"Q": True, "ET": 15 * MS}),
        Write({"IN": True}), Run(10), Expect({"Q": True, "ET": 25 * MS}),  # edge ignored
        Run(5), Expect({"Q": False, "ET": 30 * MS}),  # IN still TRUE: ET holds PT
        Run(10), Expect({"Q": False, "ET": 30 * MS}),
        Write({"IN": False}), Scan(), Expect({"Q": False, "ET": 0}),
        Write({"IN": True}), Scan(), Expect({"Q": True, "ET": 0}),  # a new pulse
    ])


def test_tp_when_in_falls_before_end_then_et_resets_at_end() -> None:
    drive("TP", [
        Write({"PT": 10 * MS, "IN": True}), Scan(), Write({"IN": False}),
        Run(9), Expect({"Q": True, "ET": 9 * MS}),
        Run(1), Expect({"Q": False, "ET": 0}),
    ])


def test_ctu_when_edges_then_counts_and_q_at_pv() -> None:
    steps: list[object] = [Write({"PV": 3})]
    for n in range(1, 5):
        steps += [Write({"CU": True}), Scan(), Scan(), Write({"CU": False}), Scan(),
                  Expect({"CV": n, "Q": n >= 3})]
    steps += [Write({"R": True, "CU": True}), Scan(), Expect({"CV": 0, "Q": False}),
              Write({"R": False}), Scan(), Expect({"CV": 0})]  # edge was consumed while R
    drive("CTU", steps)


def test_counters_when_at_type_limits_then_saturate() -> None:
    fb = block_class("CTU")()
    fb.CV = 32767
    for cu in (True, False, True):
        fb.CU = cu
        fb.execute(0)
    assert fb.CV == 32767
    fb = block_class("CTD_UDINT")()
    for cd in (True, False, True):
        fb.CD = cd
        fb.execute(0)
    assert fb.CV == 0 and fb.Q
    fb = block_class("CTU_DINT")()
    fb.CV = 40000
    fb.CU = True
    fb.execute(0)
    assert fb.CV == 40001


def test_ctd_when_load_and_edges_then_counts_down() -> None:
    drive("CTD", [
        Write({"PV": 2, "LD": True}), Scan(), Expect({"CV": 2, "Q": False}),
        Write({"LD": False, "CD": True}), Scan(), Expect({"CV": 1, "Q": False}),
        Write({"CD": False}), Scan(), Write({"CD": True}), Scan(), Expect({"CV": 0, "Q": True}),
        Write({"CD": False}), Scan(), Write({"CD": True}), Scan(), Expect({"CV": -1, "Q": True}),
    ])


def test_ctud_when_both_edges_then_no_change_and_reset_dominates() -> None:
    drive("CTUD", [
        Write({"PV": 2, "CU": True}), Scan(), Expect({"CV": 1, "QU": False, "QD": False}),
        Write({"CU": False}), Scan(), Write({"CU": True}), Scan(),
        Expect({"CV": 2, "QU": True, "QD": False}),
        Write({"CU": False}), Scan(), Write({"CU": True, "CD": True}), Scan(),
        Expect({"CV": 2}),
        Write({"CU": False, "CD": False}), Scan(), Write({"CD": True}), Scan(),
        Expect({"CV": 1}),
        Write({"R": True, "LD": True}), Scan(), Expect({"CV": 0, "QD": True}),
        Write({"R": False}), Scan(), Expect({"CV": 2, "QU": True}),
    ])


def test_r_trig_when_clk_rises_then_one_scan_pulse() -> None:
    drive("R_TRIG", [
        Scan(), Expect({"Q": False}),
        Write({"CLK": True}), Scan(), Expect({"Q": True}), Scan(), Expect({"Q": False}),
        Write({"CLK": False}), Scan(), Expect({"Q": False}),
    ])


def test_f_trig_when_first_call_with_clk_false_then_standard_initial_pulse() -> None:
    drive("F_TRIG", [
        Scan(), Expect({"Q": True}), Scan(), Expect({"Q": False}),
        Write({"CLK": True}), Scan(), Expect({"Q": False}),
        Write({"CLK": False}), Scan(), Expect({"Q": True}), Scan(), Expect({"Q": False}),
    ])


def test_sr_rs_when_both_inputs_then_set_or_reset_dominates() -> None:
    for s, r, q_sr, q_rs in ((True, True, True, False), (True, False, True, True),
                             (False, True, False, False)):
        sr = block_class("SR")()
        sr.S1, sr.R = s, r
        sr.execute(0)
        rs = block_class("RS")()
        rs.S, rs.R1 = s, r
        rs.execute(0)
        assert (sr.Q1, rs.Q1) == (q_sr, q_rs)
    drive("SR", [Write({"S1": True}), Scan(), Write({"S1": False}), Scan(),
                 Expect({"Q1": True}), Write({"R": True}), Scan(), Expect({"Q1": False})])
    drive("RS", [Write({"S": True}), Scan(), Write({"S": False}), Scan(),
                 Expect({"Q1": True}), Write({"R1": True}), Scan(), Expect({"Q1": False})])


def test_fb_when_slots_then_no_stray_attributes() -> None:
    fb = block_class("TON")()
    try:
        fb.Pt = 5  # a misspelt input must not be silently accepted
    except AttributeError:
        return
    raise AssertionError("TON accepted an unknown attribute")
