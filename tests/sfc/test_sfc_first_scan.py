"""The first scan after a cold start (or ``reset()``/``SFCInit``), scan by scan, as matiec runs it.

matiec (beremiz/matiec, ``stage4/generate_c/generate_c_sfcdecl.cc``, case ``sfcinit_sd``) sets the
initial step's ``X`` to 1 in the POU's init function, with ``prev_state`` 0; the body
(``generate_c_sfc.cc``, ``visit(sequential_function_chart_c*)``) starts every execution with
``prev_state = X`` for every step, then tests the transitions. So in scan 1 the initial step is
active *at the start* of the scan: its transitions are tested, it is not "activated" (its P
actions do not run), and if it clears, its P0 actions run.

Chart: IDLE -go-> RUN -stop-> IDLE. IDLE has ``Lamp(N)``, ``Entry(P)`` and ``Leave(P0)``; RUN has
``Motor(N)``. Each row: inputs TRUE during the scan, active steps after it, Lamp, Motor, how many
times Entry and Leave ran so far, IDLE.T after the scan (ms).
"""

from __future__ import annotations

from sfc_testlib import MS, SCAN, Inputs, Outputs, assoc, body_action, bool_action, chart, tr

from stvm.runtime.sfc import ChartRuntime


def idle_run(ins: Inputs, out: Outputs, **flags) -> ChartRuntime:
    return chart("IDLE RUN", [tr("IDLE", "RUN", ins.cond("go")), tr("RUN", "IDLE", ins.cond("stop"))],
                 [bool_action("Lamp", out), bool_action("Motor", out), body_action("Entry", out),
                  body_action("Leave", out)],
                 [assoc("IDLE", "Lamp"), assoc("IDLE", "Entry", "P"), assoc("IDLE", "Leave", "P0"),
                  assoc("RUN", "Motor")], **flags)


def play(c: ChartRuntime, ins: Inputs, out: Outputs, script) -> None:
    for k, (inputs, steps, lamp, motor, entry, leave, idle_t) in enumerate(script):
        ins.clear()
        ins.update(dict.fromkeys(inputs.split(), True))
        c.scan(k * SCAN)
        got = (c.active_steps, out["Lamp"], out["Motor"], out.get("Entry", 0), out.get("Leave", 0),
               c.elapsed("IDLE") // MS)
        assert got == (tuple(steps.split()), lamp, motor, entry, leave, idle_t), f"scan {k + 1}"


def test_first_scan_when_transition_true_then_initial_step_clears_in_scan_1() -> None:
    ins, out = Inputs(), Outputs()
    play(idle_run(ins, out), ins, out, [
        ("go",   "RUN",  False, True,  0, 1, 0),    # tested in scan 1; Leave(P0) runs, Entry(P) not
        ("stop", "IDLE", True,  False, 1, 1, 0),    # a real activation: Entry runs
        ("",     "IDLE", True,  False, 1, 1, 150),
    ])


def test_first_scan_when_transition_false_then_initial_step_runs_without_p_and_t_from_zero() -> None:
    ins, out = Inputs(), Outputs()
    play(idle_run(ins, out), ins, out, [
        ("",   "IDLE", True,  False, 0, 0, 0),
        ("",   "IDLE", True,  False, 0, 0, 150),
        ("go", "RUN",  False, True,  0, 1, 300),
    ])


def test_first_scan_when_after_python_reset_then_same_as_cold_start() -> None:
    ins, out = Inputs(), Outputs()
    c = idle_run(ins, out)
    play(c, ins, out, [("go", "RUN", False, True, 0, 1, 0)])
    c.reset()
    assert (c.active_steps, out["Lamp"], out["Motor"]) == (("IDLE",), False, False)
    ins["go"] = True
    c.scan(SCAN)
    assert (c.active_steps, out.get("Entry", 0), out["Leave"]) == (("RUN",), 0, 2)


def test_first_scan_when_sfcreset_then_reset_scan_activates_initial_step_and_tests_nothing() -> None:
    ins, out = Inputs(), Outputs()
    c = idle_run(ins, out, reset_flag=ins.cond("reset"))
    play(c, ins, out, [
        ("go",       "RUN",  False, True,  0, 1, 0),
        ("reset go", "IDLE", True,  False, 1, 1, 0),    # jump to IDLE: P runs, go not tested
        ("go",       "RUN",  False, True,  1, 2, 150),  # released: an ordinary scan
    ])


def test_first_scan_when_controller_gets_start_before_scan_1_then_cycle_leaves_idle() -> None:
    from stvm.sim.loop import default_sources, load_controller

    plc = load_controller(default_sources()).start()
    plc["%MX57"] = True  # START, written by the HMI before the PLC's first scan
    plc.scan()
    # the request is honoured in scan 1, although HmiStatus clears START at the end of it
    assert plc.sfc("CycleInst").active_steps == ("PP_CHECK",) and plc["%MX57"] is False
