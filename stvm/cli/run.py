"""``stvm run``: execute ST on the virtual clock and print watched variables per scan.

    stvm run main.st --scans 100 --watch Main.counter --watch %MW10 --every 10
    stvm run st_src/ --for T#10s --watch Main.state --csv out.csv
    stvm run main.st --emit-python        # print the generated Python and exit

Exit codes: 0 ran to the end; 1 compile errors or a PLC fault (the fault record is printed to
stderr); 2 usage or I/O error.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("run", help="run ST programs on the virtual clock",
                              description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("paths", nargs="+", help="ST files or directories")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--scans", type=int, metavar="N", help="run N scans (default 1)")
    g.add_argument("--for", dest="duration", metavar="TIME",
                   help="run for a virtual duration, e.g. T#10s")
    p.add_argument("--watch", action="append", default=[], metavar="VAR",
                   help="variable or address to print (repeatable): Main.x, %%MW10")
    p.add_argument("--every", type=int, default=1, metavar="K", help="print every K scans")
    p.add_argument("--csv", metavar="FILE", help="also write the watched values as CSV")
    p.add_argument("--profile", choices=("twido", "iec"), default="twido")
    p.add_argument("--cycle", metavar="TIME", help="default task period (default T#10ms)")
    p.add_argument("--watchdog", metavar="TIME", help="fault when a scan runs longer (stops endless loops too)")
    p.add_argument("--emit-python", "--dump-py", action="store_true", dest="emit_python",
                   help="print the generated Python source and exit")
    p.set_defaults(func=run)


def _fmt(value: Any) -> str:
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, float):
        return f"{value:.7g}"
    return str(value)


def run(args: argparse.Namespace) -> int:
    from stvm.cli import EXIT_OK, EXIT_USAGE, EXIT_USER_ERROR
    from stvm.diagnostics.render import render_all_text
    from stvm.project import CompileError, load
    from stvm.runtime.access import PathError
    from stvm.runtime.duration import parse_duration
    from stvm.runtime.faults import PlcFault

    if args.every < 1 or (args.scans is not None and args.scans < 0):
        print("stvm run: --scans and --every must be positive", file=sys.stderr)
        return EXIT_USAGE
    try:
        project = load(args.paths, profile=args.profile)
    except CompileError as exc:
        print(render_all_text([d for d in exc.diagnostics], _line_source()), file=sys.stderr)
        return EXIT_USER_ERROR
    if args.emit_python:
        sys.stdout.write(project.python_source())
        return EXIT_OK
    try:
        plc = project.start(cycle=args.cycle, watchdog=args.watchdog)
        trace = plc.trace(args.watch, every=args.every)
        if args.duration is not None:
            ticks = -(-parse_duration(args.duration) // plc.tick_ns)
        else:
            ticks = args.scans if args.scans is not None else 1
    except (PathError, ValueError) as exc:
        print(f"stvm run: {exc}", file=sys.stderr)
        return EXIT_USAGE
    out = sys.stdout
    header = ["scan", "time_ms", *args.watch]
    out.write("\t".join(header) + "\n")
    printed = 0
    status = EXIT_OK
    try:
        for _ in range(ticks):
            plc.scan(1)
            printed = _flush(out, trace, printed)
    except PlcFault as exc:
        printed = _flush(out, trace, printed)
        f = exc.fault
        where = f"{f.file}:{f.line}:{f.column}" if f.file else f"line {f.line}"
        print(f"stvm run: PLC fault {f.code} in {f.pou} at {where} (scan {f.scan}, "
              f"t={f.time_ns / 1e6:g} ms): {f.message}", file=sys.stderr)
        print("outputs are in their safe state (all 0 / FALSE)", file=sys.stderr)
        status = EXIT_USER_ERROR
    if args.csv:
        try:
            trace.to_csv(args.csv)
        except OSError as exc:
            print(f"stvm run: cannot write {args.csv}: {exc.strerror}", file=sys.stderr)
            return EXIT_USAGE
    return status


def _flush(out: Any, trace: Any, printed: int) -> int:
    rows = trace.rows(printed)
    for row in rows:
        scan, t_ns, *vals = row
        out.write("\t".join([str(scan), f"{t_ns / 1e6:g}", *(_fmt(v) for v in vals)]) + "\n")
    return printed + len(rows)


def _line_source() -> Any:
    cache: dict[str, list[str]] = {}

    def line_of(path: str, line: int) -> str:
        if path not in cache:
            try:
                with open(path, encoding="utf-8", errors="replace") as fh:
                    cache[path] = fh.read().splitlines()
            except OSError:
                cache[path] = []
        lines = cache[path]
        return lines[line - 1] if 0 < line <= len(lines) else ""

    return line_of
