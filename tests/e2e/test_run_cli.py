"""``stvm run`` end to end: exit codes, the watch table, CSV, --emit-python, faults."""

from __future__ import annotations

import csv

from stvm.cli import main

_OK = "PROGRAM Main\nVAR n : INT; x : REAL; END_VAR\nn := n + 1;\nx := x + 0.5;\nEND_PROGRAM\n"
_BAD = "PROGRAM Main\nVAR n : INT := 2; q : INT; END_VAR\nn := n - 1;\nq := 10 / n;\nEND_PROGRAM\n"


def test_run_when_scans_and_watch_then_prints_one_row_per_scan(tmp_path, capsys):
    src = tmp_path / "ok.st"
    src.write_text(_OK)
    out_csv = tmp_path / "out.csv"
    rc = main(["run", str(src), "--scans", "4", "--watch", "Main.n", "--watch", "Main.x",
               "--csv", str(out_csv)])
    lines = capsys.readouterr().out.strip().splitlines()
    assert rc == 0
    assert lines[0].split("\t") == ["scan", "time_ms", "Main.n", "Main.x"]
    assert lines[-1].split("\t") == ["4", "30", "4", "2"]
    rows = list(csv.reader(out_csv.open()))
    assert rows[-1] == ["4", "30000000", "4", "2.0"]


def test_run_when_for_duration_and_every_then_prints_every_kth_scan(tmp_path, capsys):
    src = tmp_path / "ok.st"
    src.write_text(_OK)
    rc = main(["run", str(src), "--for", "T#1s", "--every", "25", "--watch", "Main.n"])
    lines = capsys.readouterr().out.strip().splitlines()
    assert rc == 0 and [ln.split("\t")[2] for ln in lines[1:]] == ["25", "50", "75", "100"]


def test_run_when_fault_then_exit_1_with_fault_record(tmp_path, capsys):
    src = tmp_path / "bad.st"
    src.write_text(_BAD)
    rc = main(["run", str(src), "--scans", "5", "--watch", "Main.n"])
    err = capsys.readouterr().err
    assert rc == 1
    assert "F1001" in err and f"{src}:4:6" in err and "Main" in err
    assert "Traceback" not in err


def test_run_when_emit_python_then_prints_generated_source(tmp_path, capsys):
    src = tmp_path / "ok.st"
    src.write_text(_OK)
    assert main(["run", str(src), "--emit-python"]) == 0
    assert "class P_MAIN" in capsys.readouterr().out


def test_run_when_unknown_watch_then_usage_error(tmp_path, capsys):
    src = tmp_path / "ok.st"
    src.write_text(_OK)
    assert main(["run", str(src), "--watch", "Main.nope"]) == 2
    assert "nope" in capsys.readouterr().err


def test_run_when_compile_error_then_exit_1_with_diagnostic(tmp_path, capsys):
    src = tmp_path / "err.st"
    src.write_text("PROGRAM Main\nVAR n : INT; END_VAR\nn := m + 1;\nEND_PROGRAM\n")
    assert main(["run", str(src)]) == 1
    assert "S4001" in capsys.readouterr().err


_STEPS = """PROGRAM Main
VAR n : INT; END_VAR
n := n + 1;
INITIAL_STEP STATE0: END_STEP
STEP STATE3: END_STEP
TRANSITION FROM STATE0 TO STATE3 := n >= 2; END_TRANSITION
TRANSITION FROM STATE3 TO STATE0 := STATE3.T >= T#20ms; END_TRANSITION
END_PROGRAM
"""


def test_run_when_watching_step_flags_then_prints_x_and_t_per_scan(tmp_path, capsys):
    src = tmp_path / "steps.st"
    src.write_text(_STEPS)
    rc = main(["run", str(src), "--scans", "6", "--watch", "Main.STATE3.X",
               "--watch", "Main.STATE3.T"])
    lines = capsys.readouterr().out.strip().splitlines()
    assert rc == 0
    assert [ln.split("\t")[2:] for ln in lines[1:]] == [
        ["FALSE", "0"], ["TRUE", "0"], ["TRUE", "10000000"], ["FALSE", "20000000"],
        ["TRUE", "0"], ["TRUE", "10000000"]]
