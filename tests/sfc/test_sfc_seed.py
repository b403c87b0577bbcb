"""The seed's 22-state graph, written in textual SFC, run through the whole toolchain.

Each row: the inputs written before the scan (as the HMI and the calculation sections would),
the active step after the scan, and the outputs that must be TRUE (all others FALSE).
"""

from __future__ import annotations

from pathlib import Path

import pytest

import stvm.project

SOURCE = Path(__file__).parent / "fixtures" / "seed_graph.st"
OUTPUTS = ("MainValve", "Ccw1", "Cw1", "Ccw2", "Cw2", "Up3", "Down3", "Pid0", "Pid1", "Pid2",
           "Calc1", "Calc2", "Calc3")

CYCLE = [
    # inputs for this scan,                          step after it, outputs TRUE
    ({},                                               "STATE0",  ""),
    ({"START": True, "TARGET_OK": True, "Z1_DIS": 100, "Z1_ACT": 40,
      "Z2_DIS": 10, "Z2_ACT": 60, "Z3_DIS": 5, "Z3_ACT": 5},
                                                       "STATE1",  ""),
    ({"START": False},                                 "STATE2",  "Calc1"),
    ({},                                               "STATE3",  "Calc1"),
    ({},                                               "STATE4",  "Calc1"),
    ({},                                               "STATE5",  "Calc1 MainValve Ccw1 Pid0"),  # 100 >= 40: CCW
    ({"Z1_ACT": 80},                                   "STATE5",  "Calc1 MainValve Ccw1 Pid0"),
    ({"Z1_ACT": 100},                                  "STATE7",  "Calc2"),  # reached; R Calc1, S Calc2
    ({},                                               "STATE8",  "Calc2"),
    ({},                                               "STATE9",  "Calc2"),
    ({},                                               "STATE8",  "Calc2"),  # not stable: re-measure
    ({"STABLE2": True},                                "STATE9",  "Calc2"),
    ({},                                               "STATE10", "Calc2"),
    ({},                                               "STATE11", "Calc2"),
    ({},                                               "STATE13", "Calc2 MainValve Cw2 Pid1"),  # 10 < 60: CW
    ({"Z2_ACT": 10},                                   "STATE14", "Calc3"),
    ({"STABLE3": True},                                "STATE15", "Calc3"),
    ({},                                               "STATE16", "Calc3"),
    ({},                                               "STATE17", "Calc3"),
    ({},                                               "STATE18", "Calc3"),
    ({},                                               "STATE19", "Calc3 MainValve Up3 Pid2"),  # 5 >= 5
    ({},                                               "STATE21", ""),  # already there
    ({"ACK": True},                                    "STATE0",  ""),
]


@pytest.fixture(scope="module")
def project():
    return stvm.project.load(SOURCE)


def play(plc, rows) -> None:
    for k, (inputs, step, on) in enumerate(rows, start=1):
        for name, value in inputs.items():
            plc[f"SeedGraph.{name}"] = value
        plc.scan()
        got = (plc.sfc("SeedGraph").active_steps,
               {o for o in OUTPUTS if plc[f"SeedGraph.{o}"]})
        assert got == ((step,), set(on.split())), f"scan {k}"


def test_seed_graph_when_full_cycle_then_steps_and_outputs_follow_reference(project) -> None:
    plc = project.start(cycle="T#150ms")
    play(plc, CYCLE)
    assert plc["SeedGraph.latches"] == 1  # STATE1's P action ran once


def test_seed_graph_when_stop_during_a_move_then_state0_and_every_output_off(project) -> None:
    plc = project.start(cycle="T#150ms")
    play(plc, CYCLE[:15])  # in STATE13: joint 2 moving CW, Calc2 stored
    plc["SeedGraph.SFCReset"] = True  # STOP
    plc.scan()
    assert plc.sfc("SeedGraph").active_steps == ("STATE0",)
    assert not any(plc[f"SeedGraph.{o}"] for o in OUTPUTS)
    plc["SeedGraph.START"] = True
    plc.scan(3)  # STOP held: START is ignored
    assert plc.sfc("SeedGraph").active_steps == ("STATE0",)
    plc["SeedGraph.SFCReset"] = False
    plc.scan()
    assert plc.sfc("SeedGraph").active_steps == ("STATE1",)


def test_seed_graph_when_target_invalid_then_back_to_state0(project) -> None:
    plc = project.start(cycle="T#150ms")
    plc["SeedGraph.START"] = True
    plc.scan(2)
    plc["SeedGraph.START"] = False
    plc.scan()
    assert plc.sfc("SeedGraph").active_steps == ("STATE0",)  # T1_0: NOT TARGET_OK
