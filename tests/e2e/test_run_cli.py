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
    assert lines[-1].split("\t") == ["4", "30", "4", "2.0"]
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
        ["FALSE", "T#0s"], ["TRUE", "T#0s"], ["TRUE", "T#10ms"], ["FALSE", "T#20ms"],
        ["TRUE", "T#0s"], ["TRUE", "T#10ms"]]


def test_run_when_several_names_after_one_watch_then_all_watched_with_repeated_flags(
        tmp_path, capsys):
    src = tmp_path / "ok.st"
    src.write_text(_OK)
    rc = main(["run", str(src), "--scans", "2", "--watch", "Main.x", "Main.n", "--every", "1",
               "--watch", "%MW10"])
    lines = capsys.readouterr().out.strip().splitlines()
    assert rc == 0
    assert lines[0].split("\t") == ["scan", "time_ms", "Main.x", "Main.n", "%MW10"]
    assert lines[-1].split("\t") == ["2", "10", "1.0", "2", "0"]


def test_run_when_path_only_after_watch_then_usage_error_says_paths_come_first(
        tmp_path, capsys):
    src = tmp_path / "ok.st"
    src.write_text(_OK)
    assert main(["run", "--watch", "Main.n", str(src)]) == 2
    assert "before --watch" in capsys.readouterr().err


def test_run_help_when_asked_then_documents_several_watch_names(capsys):
    main(["run", "--help"])
    out = capsys.readouterr().out
    assert "--watch VAR [VAR ...]" in out and "before --watch" in out


_TYPED = """TYPE Color : (Red, Green); END_TYPE
PROGRAM Main
VAR z : REAL; tenth : REAL := 0.1; whole : REAL := 42.0; big : REAL := 1.0E20;
    d : LREAL := 0.1; tm : TIME := T#1s500ms; b : BOOL := TRUE; c : Color := Green;
    s : STRING := 'it$'s'; END_VAR
z := z * 2.0;
END_PROGRAM
"""


def test_run_when_typed_values_then_table_has_st_literals_and_csv_machine_numbers(
        tmp_path, capsys):
    src = tmp_path / "typed.st"
    src.write_text(_TYPED)
    out_csv = tmp_path / "typed.csv"
    names = ["Main.z", "Main.tenth", "Main.whole", "Main.big", "Main.d", "Main.tm", "Main.b",
             "Main.c", "Main.s"]
    rc = main(["run", str(src), "--scans", "1", "--watch", *names, "--csv", str(out_csv)])
    lines = capsys.readouterr().out.strip().splitlines()
    assert rc == 0
    assert lines[1].split("\t")[2:] == ["0.0", "0.1", "42.0", "1.0E+20", "0.1", "T#1s500ms",
                                         "TRUE", "Color#Green", "'it$'s'"]
    rows = list(csv.reader(out_csv.open()))
    assert rows[1][2:] == ["0.0", "0.1", "42.0", "1.0E+20", "0.1", "1500000000", "1", "1",
                           "it's"]
    assert float(rows[1][3]) == 0.1 and float(rows[1][5]) == 1.0E20
