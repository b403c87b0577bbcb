"""``stvm sim`` from the command line: summary, CSV, plot, exit codes."""

from __future__ import annotations

import csv

from stvm.cli import main
from stvm.sim.loop import default_sources


def test_sim_cli_when_defaults_then_cycle_completes_and_writes_plot_and_csv(tmp_path, capsys):
    png, out = tmp_path / "sim.png", tmp_path / "trace.csv"
    rc = main(["sim", *default_sources(), "--plot", str(png), "--csv", str(out)])
    text = capsys.readouterr().out
    assert rc == 0
    assert "cycle completed" in text and "arrival at place" in text and "valve switching" in text
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with open(out) as fh:
        rows = list(csv.reader(fh))
    assert rows[0][:4] == ["t_s", "q1_deg", "q2_deg", "q3_deg"] and len(rows) > 100


def test_sim_cli_when_pick_unreachable_then_exit_1_with_status(capsys):
    rc = main(["sim", *default_sources(), "--pick", "100,0,0", "--until", "T#3s", "--no-plot"])
    assert rc == 1
    assert "status 11" in capsys.readouterr().out


def test_sim_cli_when_point_malformed_then_usage_error(capsys):
    assert main(["sim", "--pick", "1,2", "--no-plot"]) == 2
    assert "X,Y,Z" in capsys.readouterr().err
