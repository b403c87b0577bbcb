"""Evolution rules: divergences, convergences, priorities, the order of a scan, step.T, resets."""

from __future__ import annotations

import pytest
from sfc_testlib import MS, SCAN, Inputs, Outputs, assoc, body_action, bool_action, chart, tr

from stvm.runtime.sfc import ActionDef, Association, ChartDef, ChartError, StepDef, TransitionDef


def set_inputs(ins: Inputs, names: str) -> None:
    ins.clear()
    ins.update(dict.fromkeys(names.split(), True))


# ------------------------------------------------------------------ reference trace
# INIT -start-> (L1 || R1); L1 -a-> L2; R1 -b-> R2 -c-> R3; (L2, R3) -join-> END -back-> INIT
# LA(N) in L1, Stored(S) in L2 and Stored(R) in INIT, RP(P) counted in R2.
REFERENCE = [
    # inputs TRUE in the scan, active steps after it,  LA,    Stored, RP runs so far
    ("start",              "L1 R1",                    True,  False, 0),  # scan 1 tests INIT's transitions; L1's N runs
    ("a b",                "L2 R2",                    False, True,  1),  # both branches move together
    ("a b c join",         "L2 R3",                    False, True,  1),  # one step per branch; join not yet enabled
    ("join",               "END",                      False, True,  1),  # convergence once both inputs active
    ("back",               "INIT",                     False, False, 1),  # R in INIT resets the stored action
    ("start a b",          "L1 R1",                    True,  False, 1),  # a, b TRUE but L1, R1 only just activated
    ("start a b",          "L2 R2",                    False, True,  2),  # P runs again on the new activation
]


def test_chart_when_simultaneous_branches_then_trace_matches_reference_table() -> None:
    ins, out = Inputs(), Outputs()
    c = chart("INIT L1 L2 R1 R2 R3 END",
              [tr("INIT", "L1 R1", ins.cond("start")), tr("L1", "L2", ins.cond("a")),
               tr("R1", "R2", ins.cond("b")), tr("R2", "R3", ins.cond("c")),
               tr("L2 R3", "END", ins.cond("join")), tr("END", "INIT", ins.cond("back"))],
              [bool_action("LA", out), bool_action("Stored", out), body_action("RP", out)],
              [assoc("L1", "LA"), assoc("L2", "Stored", "S"), assoc("INIT", "Stored", "R"),
               assoc("R2", "RP", "P")])
    got = []
    for k, (inputs, *_expected) in enumerate(REFERENCE):
        set_inputs(ins, inputs)
        c.scan(k * SCAN)
        got.append((inputs, " ".join(c.active_steps), out["LA"], out["Stored"], out.get("RP", 0)))
    assert got == REFERENCE


# ------------------------------------------------------------------ divergences
def test_selective_divergence_when_two_conditions_true_then_leftmost_wins() -> None:
    ins = Inputs(x=True, y=True)
    c = chart("S0 S1 S2", [tr("S0", "S1", ins.cond("x")), tr("S0", "S2", ins.cond("y"))])
    c.scan(0)
    c.scan(SCAN)
    assert c.active_steps == ("S1",)


def test_selective_divergence_when_left_condition_false_then_next_branch_clears() -> None:
    ins = Inputs(y=True)
    c = chart("S0 S1 S2", [tr("S0", "S1", ins.cond("x")), tr("S0", "S2", ins.cond("y"))])
    c.scan(0)
    c.scan(SCAN)
    assert c.active_steps == ("S2",)


def test_selective_divergence_when_explicit_priority_then_smaller_number_wins() -> None:
    ins = Inputs(x=True, y=True)
    c = chart("S0 S1 S2", [tr("S0", "S1", ins.cond("x"), priority=2),
                           tr("S0", "S2", ins.cond("y"), priority=1)])
    c.scan(0)
    c.scan(SCAN)
    assert c.active_steps == ("S2",)


def test_selective_divergence_when_only_one_has_priority_then_it_goes_before_unprioritised() -> None:
    ins = Inputs(x=True, y=True)
    c = chart("S0 S1 S2", [tr("S0", "S1", ins.cond("x")), tr("S0", "S2", ins.cond("y"), priority=5)])
    c.scan(0)
    c.scan(SCAN)
    assert c.active_steps == ("S2",)


def test_selective_divergence_when_sibling_clears_then_lower_condition_is_not_evaluated() -> None:
    calls = []
    c = chart("S0 S1 S2", [tr("S0", "S1", lambda: True),
                           tr("S0", "S2", lambda: calls.append("y") or True)])
    c.scan(0)
    c.scan(SCAN)
    assert calls == []


def test_transition_when_source_inactive_then_condition_is_not_evaluated() -> None:
    calls = []
    c = chart("S0 S1 S2", [tr("S0", "S1", lambda: False),
                           tr("S1", "S2", lambda: calls.append(1) or True)])
    for k in range(4):
        c.scan(k * SCAN)
    assert calls == [] and c.active_steps == ("S0",)


def test_selective_convergence_when_either_branch_clears_then_common_step_active() -> None:
    ins = Inputs(right=True, r_done=True)
    c = chart("S0 L R J", [tr("S0", "L", ins.cond("left")), tr("S0", "R", ins.cond("right")),
                           tr("L", "J", ins.cond("l_done")), tr("R", "J", ins.cond("r_done"))])
    c.scan(0)
    c.scan(SCAN)
    c.scan(2 * SCAN)
    assert c.active_steps == ("J",)


def test_simultaneous_divergence_when_cleared_then_all_targets_active_in_same_scan() -> None:
    c = chart("S0 A B C", [tr("S0", "A B C", lambda: True)])
    c.scan(0)
    c.scan(SCAN)
    assert c.active_steps == ("A", "B", "C")


def test_convergence_when_one_input_inactive_then_it_does_not_fire() -> None:
    ins = Inputs(go=True, join=True)
    c = chart("S0 A A2 B E", [tr("S0", "A B", ins.cond("go")), tr("A", "A2", ins.cond("a")),
                              tr("A2 B", "E", ins.cond("join"))])
    for k in range(5):
        c.scan(k * SCAN)
    assert c.active_steps == ("A", "B")
    ins["a"] = True
    c.scan(5 * SCAN)
    assert c.active_steps == ("A2", "B")
    c.scan(6 * SCAN)
    assert c.active_steps == ("E",)


def test_convergence_when_all_inputs_active_and_condition_false_then_it_waits() -> None:
    ins = Inputs(go=True)
    c = chart("S0 A B E", [tr("S0", "A B", ins.cond("go")), tr("A B", "E", ins.cond("join"))])
    for k in range(4):
        c.scan(k * SCAN)
    assert c.active_steps == ("A", "B")


# ------------------------------------------------------------------ order within a scan
def test_scan_when_chain_of_true_conditions_then_one_step_per_scan() -> None:
    c = chart("S0 S1 S2 S3", [tr("S0", "S1", lambda: True), tr("S1", "S2", lambda: True),
                              tr("S2", "S3", lambda: True)])
    seen = []
    for k in range(4):
        c.scan(k * SCAN)
        seen.append(c.active_steps)
    assert seen == [("S1",), ("S2",), ("S3",), ("S3",)]


def test_scan_when_swap_transitions_both_clear_then_they_clear_simultaneously() -> None:
    # A and B both active; A->C and B->D see the start-of-scan states and clear together
    c = chart("S0 A B C D", [tr("S0", "A B", lambda: True), tr("A", "C", lambda: True),
                             tr("B", "D", lambda: True)])
    c.scan(0)
    c.scan(SCAN)
    assert c.active_steps == ("C", "D") and c.fired_names == ("#1", "#2")


def test_scan_when_condition_reads_step_flag_then_it_sees_start_of_scan_state() -> None:
    box = {}
    c = chart("S0 S1 S2", [tr("S0", "S1", lambda: True), tr("S1", "S2", lambda: box["c"].x(1))])
    box["c"] = c
    c.scan(0)
    assert c.active_steps == ("S1",)  # S1.X was FALSE at the start of the scan that set it
    c.scan(SCAN)
    assert c.active_steps == ("S2",)


def test_scan_when_loop_transition_reenters_step_then_time_restarts_and_p_fires_again() -> None:
    out = Outputs()
    ins = Inputs()
    c = chart("S0", [tr("S0", "S0", ins.cond("again"))], [body_action("P", out)],
              [assoc("S0", "P", "P")])
    c.scan(0)
    c.scan(SCAN)
    assert (c.t(0), out.get("P", 0)) == (SCAN, 0)  # active from the start: no activation, no P
    ins["again"] = True
    c.scan(2 * SCAN)
    assert (c.active_steps, c.t(0), out["P"]) == (("S0",), 0, 1)


# ------------------------------------------------------------------ step.T
def test_step_time_when_active_then_counts_from_activation_and_resets_on_next_activation() -> None:
    ins = Inputs()
    c = chart("S0 S1", [tr("S0", "S1", ins.cond("go")), tr("S1", "S0", ins.cond("back"))])
    c.scan(0)
    assert c.elapsed("S0") == 0  # the initial step's T counts from the first scan
    ins["go"] = True
    c.scan(SCAN)
    assert c.elapsed("s1") == 0  # names are case-insensitive
    ins.clear()
    c.scan(2 * SCAN)
    c.scan(3 * SCAN)
    assert c.elapsed("S1") == 2 * SCAN
    ins["back"] = True
    c.scan(4 * SCAN)
    assert c.elapsed("S1") == 3 * SCAN  # kept after deactivation
    ins.clear()
    c.scan(5 * SCAN)
    assert c.elapsed("S1") == 3 * SCAN
    ins["go"] = True
    c.scan(6 * SCAN)
    assert c.elapsed("S1") == 0


def test_step_time_when_read_by_transition_then_d_like_timeout_works() -> None:
    box = {}
    c = chart("S0 S1", [tr("S0", "S1", lambda: box["c"].t(0) >= 400 * MS)])
    box["c"] = c
    seen = []
    for k in range(6):
        c.scan(k * SCAN)
        seen.append(c.active_steps[0])
    # S0 active from 0 ms; T = 450 ms at the scan at 450 ms, which clears
    assert seen == ["S0", "S0", "S0", "S1", "S1", "S1"]


# ------------------------------------------------------------------ reset
def seed_like(ins: Inputs, out: Outputs, **flags):
    return chart("IDLE RUN MORE", [tr("IDLE", "RUN", ins.cond("start")),
                                   tr("RUN", "MORE", ins.cond("next"))],
                 [bool_action("Valve", out), bool_action("Kept", out), body_action("Entry", out)],
                 [assoc("RUN", "Valve"), assoc("RUN", "Kept", "S"), assoc("IDLE", "Entry", "P")],
                 **flags)


def test_reset_flag_when_true_then_chart_returns_to_initial_step_and_outputs_off() -> None:
    ins, out = Inputs(), Outputs()
    c = seed_like(ins, out, reset_flag=ins.cond("stop"))
    set_inputs(ins, "start next")
    for k in range(3):
        c.scan(k * SCAN)
    assert (c.active_steps, out["Valve"], out["Kept"]) == (("MORE",), False, True)
    assert out.get("Entry", 0) == 0  # IDLE was active from the start: no activation
    set_inputs(ins, "stop start")
    c.scan(3 * SCAN)
    # back in IDLE, stored action cleared; the reset activates IDLE, so its P action runs
    assert (c.active_steps, out["Valve"], out["Kept"], out["Entry"]) == (("IDLE",), False, False, 1)
    c.scan(4 * SCAN)
    assert c.active_steps == ("IDLE",)  # held while the flag stays TRUE
    set_inputs(ins, "start")
    c.scan(5 * SCAN)
    assert c.active_steps == ("RUN",) and out["Valve"] is True


def test_init_flag_when_true_then_initial_step_active_but_not_executed() -> None:
    ins, out = Inputs(), Outputs()
    c = seed_like(ins, out, init_flag=ins.cond("init"))
    set_inputs(ins, "init start")
    c.scan(0)
    c.scan(SCAN)
    assert (c.active_steps, out.get("Entry", 0), out["Valve"]) == (("IDLE",), 0, False)
    set_inputs(ins, "start")
    c.scan(2 * SCAN)  # released: the initial situation, as after a cold start
    assert (c.active_steps, out.get("Entry", 0), out["Valve"]) == (("RUN",), 0, True)


def test_reset_when_called_from_python_then_next_scan_is_like_a_cold_start() -> None:
    ins, out = Inputs(next=True), Outputs()
    c = seed_like(ins, out)
    ins["start"] = True
    c.scan(0)
    c.scan(SCAN)
    assert c.active_steps == ("MORE",) and out["Kept"] is True
    c.reset()
    assert c.active_steps == ("IDLE",) and (out["Valve"], out["Kept"]) == (False, False)
    ins["start"] = False
    c.scan(2 * SCAN)
    assert c.active_steps == ("IDLE",) and c.elapsed("IDLE") == 0 and out.get("Entry", 0) == 0
    c.reset()
    ins["start"] = True
    c.scan(3 * SCAN)  # IDLE's transitions are tested in the first scan after the reset
    assert c.active_steps == ("RUN",) and out["Valve"] is True


# ------------------------------------------------------------------ malformed definitions
ONE_STEP = (StepDef("A", True),)


def _def(steps=ONE_STEP, transitions=(), actions=(), associations=()) -> ChartDef:
    return ChartDef("bad", steps, transitions, actions, associations)


@pytest.mark.parametrize("definition, message", [
    (_def(steps=(StepDef("A"),)), "exactly one initial step"),
    (_def(steps=(StepDef("A", True), StepDef("B", True))), "exactly one initial step"),
    (_def(steps=(StepDef("A", True), StepDef("a"))), "defined twice"),
    (_def(transitions=(TransitionDef(("A",), ("Z",), lambda: True),)), "unknown step 'Z'"),
    (_def(transitions=(TransitionDef(("A",), (), lambda: True),)), "at least one"),
    (_def(actions=(ActionDef("Q"),), associations=(Association("A", "Q", "L"),)), "needs time"),
    (_def(actions=(ActionDef("Q"),), associations=(Association("A", "Q", "N", 5),)), "takes no"),
    (_def(actions=(ActionDef("Q"),), associations=(Association("A", "Q", "X"),)), "unknown qualifier"),
    (_def(associations=(Association("A", "Nope"),)), "unknown action 'Nope'"),
])
def test_chart_def_when_malformed_then_chart_error(definition: ChartDef, message: str) -> None:
    with pytest.raises(ChartError, match=message):
        definition.resolve()
