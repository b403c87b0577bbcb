"""One test per action qualifier, scan by scan on the seed's 150 ms clock.

The chart is A -go-> B -leave-> C -back-> D -again-> A (A initial). The action under test is a
BOOL action ``Q`` associated with B (and, for R, with D). Each row of a script is: the inputs that
are TRUE during that scan, the active steps after it, and the value of ``Q`` after it.
"""

from __future__ import annotations

from sfc_testlib import MS, SCAN, Inputs, Outputs, assoc, body_action, bool_action, chart, tr

from stvm.runtime.sfc import ActionDef, ChartRuntime

STEPS = "A B C D"


def abcd(ins: Inputs, out: Outputs, associations, actions=None) -> ChartRuntime:
    return chart(STEPS, [tr("A", "B", ins.cond("go")), tr("B", "C", ins.cond("leave")),
                         tr("C", "D", ins.cond("back")), tr("D", "A", ins.cond("again"))],
                 actions or [bool_action("Q", out)], associations)


def play(c: ChartRuntime, ins: Inputs, out: Outputs, script) -> None:
    for k, (inputs, steps, q) in enumerate(script):
        ins.clear()
        ins.update(dict.fromkeys(inputs.split(), True))
        c.scan(k * SCAN)
        assert (c.active_steps, out.get("Q")) == (tuple(steps.split()), q), f"scan {k + 1}"


def test_qualifier_when_n_then_q_follows_step_from_its_clearing_scan() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "N")])
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("", "B", True),
                       ("leave", "C", False), ("", "C", False)])


def test_qualifier_when_l_then_q_only_while_step_time_below_limit() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "L", 300 * MS)])
    # B.T after each scan in B: 0, 150, 300, 450 ms
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("", "B", True),
                       ("", "B", False), ("", "B", False), ("leave", "C", False)])


def test_qualifier_when_l_and_step_left_early_then_q_drops_with_step() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "L", 3000 * MS)])
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("leave", "C", False)])


def test_qualifier_when_d_then_q_from_delay_until_step_leaves() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "D", 300 * MS)])
    play(c, ins, out, [("", "A", False), ("go", "B", False), ("", "B", False),
                       ("", "B", True), ("", "B", True), ("leave", "C", False)])


def test_qualifier_when_d_and_step_left_before_delay_then_q_never_set() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "D", 300 * MS)])
    play(c, ins, out, [("", "A", False), ("go", "B", False), ("leave", "C", False),
                       ("", "C", False), ("", "C", False)])


def test_qualifier_when_p_then_q_for_one_scan_per_activation() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "P")])
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("", "B", False),
                       ("leave", "C", False), ("back", "D", False), ("again", "A", False),
                       ("go", "B", True), ("", "B", False)])


def test_qualifier_when_p_body_then_body_runs_once_per_activation() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Body", "P")], [body_action("Body", out)])
    for k, inputs in enumerate(["", "go", "", "", "leave back again", "back", "again", "go", ""]):
        ins.clear()
        ins.update(dict.fromkeys(inputs.split(), True))
        c.scan(k * SCAN)
    assert out["Body"] == 2


def test_qualifier_when_p1_then_same_as_p() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "P1")])
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("", "B", False),
                       ("leave", "C", False)])


def test_qualifier_when_p0_then_q_in_the_deactivation_scan_only() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "P0")])
    play(c, ins, out, [("", "A", False), ("go", "B", False), ("", "B", False),
                       ("leave", "C", True), ("", "C", False)])


def test_qualifier_when_s_then_q_survives_the_step_until_r() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "S"), assoc("D", "Q", "R")])
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("leave", "C", True),
                       ("", "C", True), ("back", "D", False), ("again", "A", False),
                       ("", "A", False)])


def test_qualifier_when_s_and_r_active_together_then_r_wins() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "S"), assoc("B", "Q", "R")])
    play(c, ins, out, [("", "A", False), ("go", "B", False), ("leave", "C", False)])


def test_qualifier_when_r_and_n_active_together_then_n_keeps_q() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "S"), assoc("C", "Q", "R"), assoc("C", "Q", "N")])
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("leave", "C", True),
                       ("back", "D", False)])


def test_qualifier_when_sd_then_stored_at_activation_and_delayed_even_after_step_left() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "SD", 450 * MS), assoc("D", "Q", "R")])
    # stored at 150 ms (B activated); on from 600 ms although B was left at 300 ms
    play(c, ins, out, [("", "A", False), ("go", "B", False), ("leave", "C", False),
                       ("", "C", False), ("", "C", True), ("", "C", True),
                       ("back", "D", False), ("", "D", False)])


def test_qualifier_when_sd_reset_before_delay_then_q_never_set() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "SD", 600 * MS), assoc("D", "Q", "R")])
    play(c, ins, out, [("", "A", False), ("go", "B", False), ("leave", "C", False),
                       ("back", "D", False), ("again", "A", False), ("", "A", False),
                       ("", "A", False), ("", "A", False)])


def test_qualifier_when_ds_and_step_stays_for_delay_then_stored_until_r() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "DS", 300 * MS), assoc("D", "Q", "R")])
    play(c, ins, out, [("", "A", False), ("go", "B", False), ("", "B", False),
                       ("", "B", True), ("leave", "C", True), ("", "C", True),
                       ("back", "D", False)])


def test_qualifier_when_ds_and_step_left_before_delay_then_never_stored() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "DS", 300 * MS), assoc("D", "Q", "R")])
    play(c, ins, out, [("", "A", False), ("go", "B", False), ("", "B", False),
                       ("leave", "C", False), ("", "C", False), ("", "C", False)])


def test_qualifier_when_sl_then_on_for_limit_even_after_step_left() -> None:
    ins, out = Inputs(), Outputs()
    c = abcd(ins, out, [assoc("B", "Q", "SL", 450 * MS), assoc("D", "Q", "R")])
    # stored at 150 ms: on at 150, 300, 450; off from 600 ms although still stored
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("leave", "C", True),
                       ("", "C", True), ("", "C", False), ("", "C", False)])


def test_qualifier_when_sl_still_stored_then_reactivation_does_not_restart_it() -> None:
    ins, out = Inputs(), Outputs()
    c = chart("A B", [tr("A", "B", ins.cond("go")), tr("B", "A", ins.cond("back"))],
              [bool_action("Q", out)], [assoc("B", "Q", "SL", 300 * MS)])
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("back", "A", True),
                       ("go", "B", False), ("", "B", False)])


def test_qualifier_when_two_steps_hold_an_action_then_q_has_no_gap_between_them() -> None:
    ins, seen = Inputs(), []
    c = chart(STEPS, [tr("A", "B", ins.cond("go")), tr("B", "C", ins.cond("leave")),
                      tr("C", "D", ins.cond("back"))],
              [ActionDef("Q", setter=seen.append)], [assoc("B", "Q", "N"), assoc("C", "Q", "N")])
    for k, inputs in enumerate(["", "go", "leave", "back"]):
        ins.clear()
        ins.update(dict.fromkeys(inputs.split(), True))
        c.scan(k * SCAN)
    assert seen == [False, True, True, False]


def test_qualifier_when_duration_is_a_variable_then_it_is_read_each_scan() -> None:
    ins, out = Inputs(), Outputs()
    limit = {"t": 300 * MS}
    c = abcd(ins, out, [assoc("B", "Q", "L", lambda: limit["t"])])
    play(c, ins, out, [("", "A", False), ("go", "B", True), ("", "B", True)])
    limit["t"] = 100 * MS
    ins.clear()
    c.scan(3 * SCAN)
    assert out["Q"] is False
