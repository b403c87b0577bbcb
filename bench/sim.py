"""Benchmark: wall time of a full pick-and-place cycle, as a multiple of real time.

    .venv/bin/python bench/sim.py [--levels flow,hydraulic] [--repeat 3] [--trace]

For each plant level: load st_src/ once, run the default cycle (stvm sim's defaults) to its
end, and report the simulated time, the wall time of the loop (loading and compiling excluded,
reported apart), the real-time factor, and the share of the loop spent in the PLC scan versus
the plant (sensor read, output decoding and integration), and "other": the rest of the run's
wall time (a fresh PLC and plant, the first scan, the HMI writes, the trace recorder when on).
Tracing is off by default, because the trace recorder is neither PLC nor plant; ``--trace``
includes it. The run with the least wall time of --repeat runs is reported (the least
disturbed by the machine). Target (issue 7): >= 1000x real time with the
flow plant on the 2-core machine.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from stvm.sim import SimSetup, run  # noqa: E402
from stvm.sim.loop import default_sources, load_controller  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--levels", default="flow,hydraulic")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--trace", action="store_true")
    ap.add_argument("--until", type=float, default=240.0, help="give up after this sim time, s")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    project = load_controller(default_sources())
    load_s = time.perf_counter() - t0
    print(f"load + compile st_src/: {load_s:.2f} s")
    print(f"{'plant':<10} {'completed':>9} {'sim s':>8} {'wall s':>8} {'x real':>8} "
          f"{'PLC %':>6} {'plant %':>7} {'us/scan PLC':>11} {'us/scan plant':>13} {'other ms':>8}")
    for level in args.levels.split(","):
        best = None
        repeat = args.repeat if level == "flow" else 1
        for _ in range(repeat):
            r = run(SimSetup(level=level, until_s=args.until, trace=args.trace), project)
            if best is None or r.wall_seconds < best.wall_seconds:
                best = r
        r = best
        loop_s = r.plc_seconds + r.plant_seconds
        wall = r.wall_seconds
        print(f"{level:<10} {str(r.completed):>9} {r.sim_time_s:8.2f} {wall:8.3f} "
              f"{r.sim_time_s / wall:8.0f} {100 * r.plc_seconds / loop_s:6.1f} "
              f"{100 * r.plant_seconds / loop_s:7.1f} {1e6 * r.plc_seconds / r.scans:11.1f} "
              f"{1e6 * r.plant_seconds / r.scans:13.1f} {1e3 * (wall - loop_s):8.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
