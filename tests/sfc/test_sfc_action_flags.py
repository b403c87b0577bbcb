"""Action flags ``.Q`` and ``.A``, the optional final scan, and association indicators.

Chart A -go-> B -leave-> C -back-> A (A initial), action ``Act`` associated with B (N unless a
test says otherwise). Each row: inputs TRUE during the scan, active steps after it, Act.Q and
Act.A after it.
"""

from __future__ import annotations

from sfc_testlib import SCAN, Inputs, Outputs, assoc, body_action, chart, tr

from stvm.runtime.sfc import ActionDef, Association, ChartRuntime


def abc(ins: Inputs, actions, associations, **flags) -> ChartRuntime:
    return chart("A B C", [tr("A", "B", ins.cond("go")), tr("B", "C", ins.cond("leave")),
                           tr("C", "A", ins.cond("back"))], actions, associations, **flags)


def play_flags(c: ChartRuntime, ins: Inputs, script) -> None:
    i = c.action_index("act")
    for k, (inputs, steps, q, a) in enumerate(script):
        ins.clear()
        ins.update(dict.fromkeys(inputs.split(), True))
        c.scan(k * SCAN)
        got = (c.active_steps, c.action_q("Act"), c.action_a("ACT"), c.q(i), c.a(i))
        assert got == (tuple(steps.split()), q, a, q, a), f"scan {k + 1}"


def test_action_flags_when_step_left_then_q_falls_and_a_lasts_one_more_scan() -> None:
    ins, out = Inputs(), Outputs()
    c = abc(ins, [body_action("Act", out)], [assoc("B", "Act")])
    play_flags(c, ins, [("", "A", False, False), ("go", "B", True, True), ("", "B", True, True),
                        ("leave", "C", False, True), ("", "C", False, False)])
    assert out["Act"] == 2  # no final call unless the chart asks for it


def test_action_flags_when_p_action_then_q_one_scan_and_a_two_scans() -> None:
    ins, out = Inputs(), Outputs()
    c = abc(ins, [body_action("Act", out)], [assoc("B", "Act", "P")])
    play_flags(c, ins, [("go", "B", True, True), ("", "B", False, True), ("", "B", False, False)])


def test_action_flags_when_stored_then_q_and_a_until_reset_association() -> None:
    ins, out = Inputs(), Outputs()
    c = abc(ins, [body_action("Act", out)], [assoc("B", "Act", "S"), assoc("A", "Act", "R")])
    play_flags(c, ins, [("go", "B", True, True), ("leave", "C", True, True),
                        ("back", "A", False, True), ("", "A", False, False)])


def test_final_scan_when_enabled_then_body_runs_once_more_seeing_q_false_and_a_true() -> None:
    ins, seen = Inputs(), []
    box: dict[str, ChartRuntime] = {}

    def body() -> None:
        c = box["c"]
        seen.append((c.active_steps[0], c.action_q("Act"), c.action_a("Act")))

    c = abc(ins, [ActionDef("Act", body=body)], [assoc("B", "Act")], final_scan=True)
    box["c"] = c
    for k, inputs in enumerate(["go", "", "leave", "", "back go"]):
        ins.clear()
        ins.update(dict.fromkeys(inputs.split(), True))
        c.scan(k * SCAN)
    # Q/A are read inside the body after this scan's control: B, B, then the final call in C
    assert seen == [("B", True, True), ("B", True, True), ("C", False, True)]


def test_final_scan_when_chart_reset_then_no_final_call_and_flags_cleared() -> None:
    ins, out = Inputs(), Outputs()
    c = abc(ins, [body_action("Act", out)], [assoc("B", "Act")], final_scan=True,
            reset_flag=ins.cond("stop"))
    play_flags(c, ins, [("go", "B", True, True), ("stop", "A", False, False), ("", "A", False, False)])
    assert out["Act"] == 1


def test_indicators_when_association_names_them_then_listed_and_never_written() -> None:
    ins, written = Inputs(), []
    c = abc(ins, [ActionDef("Act", setter=written.append)],
            [Association("B", "Act", "N", None, ("Done",)), Association("C", "Act", "P0"),
             Association("C", "Act", "N", None, ("Busy", "Err"))])
    assert c.indicators == (("B", "Act", "Done"), ("C", "Act", "Busy"), ("C", "Act", "Err"))
    ins["go"] = True
    c.scan(0)
    assert written == [True]  # only the action's own variable is written, with its Q


def test_action_flags_when_read_by_transition_then_last_scans_values() -> None:
    ins, out, seen = Inputs(), Outputs(), []
    box: dict[str, ChartRuntime] = {}

    def act_done() -> bool:
        c = box["c"]
        seen.append((c.action_q("Act"), c.action_a("Act")))
        return c.action_q("Act")

    c = chart("A B C", [tr("A", "B", ins.cond("go")), tr("B", "C", act_done)],
              [body_action("Act", out)], [assoc("B", "Act")])
    box["c"] = c
    ins["go"] = True
    c.scan(0)  # A -> B; Act becomes active after the transitions were tested
    c.scan(SCAN)  # B's transition sees scan 1's Q TRUE and clears
    assert seen == [(True, True)] and c.active_steps == ("C",) and out["Act"] == 1
