"""``stvm chart``: files written, charts chosen by --pou, traces marked, errors as exit codes."""

from __future__ import annotations

from pathlib import Path

from stvm.chart import write_trace
from stvm.cli import main

FIXTURES = Path(__file__).parent / "fixtures"
BRANCHES = str(FIXTURES / "branches.st")


def test_chart_cli_when_dot_output_then_file_holds_digraph(tmp_path: Path) -> None:
    out = tmp_path / "main.dot"
    assert main(["chart", BRANCHES, "--pou", "main", "-o", str(out)]) == 0
    assert out.read_text().startswith('digraph "Main"')


def test_chart_cli_when_trace_given_then_steps_of_that_scan_are_filled(tmp_path: Path) -> None:
    trace, out = tmp_path / "t.csv", tmp_path / "m.dot"
    write_trace(trace, [(1, 0, ["S0"]), (2, 150, ["L1", "R1"])])
    assert main(["chart", BRANCHES, "-o", str(out), "--trace", str(trace), "--scan", "2"]) == 0
    text = out.read_text()
    assert '"step:R1" [shape=box, label="R1", width=1.1, style=filled' in text
    assert '"step:S0" [shape=box, label="S0", width=1.1, peripheries=2];' in text


def test_chart_cli_when_svg_then_written(tmp_path: Path) -> None:
    out = tmp_path / "m.svg"
    assert main(["chart", BRANCHES, "-o", str(out)]) == 0
    assert "<svg" in out.read_text()


def test_chart_cli_when_pou_has_no_chart_then_exit_1(tmp_path: Path, capsys) -> None:
    assert main(["chart", BRANCHES, "--pou", "Other", "-o", str(tmp_path / "x.svg")]) == 1
    assert "Other has no SFC chart" in capsys.readouterr().err


def test_chart_cli_when_syntax_error_then_exit_1_with_diagnostic(tmp_path: Path, capsys) -> None:
    bad = tmp_path / "bad.st"
    bad.write_text("PROGRAM P\nINITIAL_STEP A: END_STEP\nTRANSITION FROM A TO A := ;\n")
    assert main(["chart", str(bad)]) == 1
    assert "error[S0" in capsys.readouterr().err


def test_chart_cli_when_file_missing_or_bad_format_then_exit_2(tmp_path: Path) -> None:
    assert main(["chart", str(tmp_path / "none.st")]) == 2
    assert main(["chart", BRANCHES, "-o", str(tmp_path / "x.gif")]) == 2
