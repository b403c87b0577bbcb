"""Check benchmark: lines per second for parse plus semantic analysis on the generated program
of ``bench/parse.py`` (the same text, so the two figures compare).

    .venv/bin/python bench/check.py [--lines 6000] [--repeat 5] [--strict]

Prints parse alone, analysis alone and the two together, as wall-clock time and as the
process's CPU time (``time.process_time``: steadier on a loaded machine, where the wall clock
also counts the time other processes hold the CPU). Nothing here asserts a time.
"""

from __future__ import annotations

import argparse
import re
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from parse import generate  # noqa: E402 - the generator of bench/parse.py

from stvm.semantics import AnalysisOptions, analyze  # noqa: E402
from stvm.syntax import parse  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lines", type=int, default=6000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--strict", action="store_true")
    args = ap.parse_args()
    # bench/parse.py spreads the calls over %IW1.0..5; the twido profile's TM2AMM6HT has four
    # analog inputs, so fold the channel numbers into 0..3 to keep the program valid.
    text = re.sub(r"%IW1\.(\d+)", lambda m: f"%IW1.{int(m.group(1)) % 4}", generate(args.lines))
    lines = text.count("\n")
    options = AnalysisOptions(strict=args.strict)
    result = parse(text, "bench.st")  # warm the parser tables
    analysis = analyze([result.unit], options)
    errors = [d for d in analysis.diagnostics if d.is_error]
    if errors:
        raise SystemExit(f"generated program has errors: {errors[0].span}: {errors[0].message}")
    clocks = {"wall": time.perf_counter, "cpu": time.process_time}
    times: dict[tuple[str, str], list[float]] = {}
    for _ in range(args.repeat):
        marks = []
        for clock in clocks.values():
            marks.append(clock())
        unit = parse(text, "bench.st").unit
        mid = [clock() for clock in clocks.values()]
        analyze([unit], options)
        end = [clock() for clock in clocks.values()]
        for i, name in enumerate(clocks):
            times.setdefault((name, "parse"), []).append(mid[i] - marks[i])
            times.setdefault((name, "analyze"), []).append(end[i] - mid[i])
            times.setdefault((name, "parse + analyze"), []).append(end[i] - marks[i])
    for name in clocks:
        for what in ("parse", "analyze", "parse + analyze"):
            best = min(times[(name, what)])
            print(f"{what:>16}: {lines} lines in {best * 1000:6.0f} ms {name:>4} (best of"
                  f" {args.repeat}) = {lines / best:9,.0f} lines/s")
    print(f"{'diagnostics':>16}: {len(analysis.diagnostics)} (warnings) with"
          f" strict={args.strict}")


if __name__ == "__main__":
    main()
