"""``stvm chart FILE --pou NAME -o OUT``: draw a POU's SFC chart as SVG, PNG or DOT text.

The format follows the output's suffix (default ``<POU>.svg``). ``--engine builtin`` (default)
lays the chart out in pure Python and draws it with matplotlib: the same picture on every
machine, nothing to install. ``--engine graphviz`` renders the DOT text with Graphviz's ``dot``
when it is installed. ``--trace FILE [--scan N]`` marks the steps that were active after scan N
(default: the last row) of a trace: a CSV with an ``active`` column (``StepRecorder.to_csv``) or
with ``STEP.X`` columns. The chart is drawn from the parsed source, so a chart with semantic
errors can still be seen; syntax errors are reported and exit 1.

Exit status: 0 written, 1 syntax errors or no such chart, 2 usage or I/O error.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("chart", help="draw an SFC chart (SVG, PNG or DOT)",
                              description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("paths", nargs="+", metavar="FILE", help="ST source files")
    p.add_argument("--pou", help="the PROGRAM or FUNCTION_BLOCK whose chart to draw "
                   "(needed when several POUs have one)")
    p.add_argument("-o", "--output", metavar="OUT", help="output file: .svg, .png or .dot")
    p.add_argument("--engine", choices=("builtin", "graphviz"), default="builtin",
                   help="renderer for SVG/PNG (default: builtin)")
    p.add_argument("--trace", metavar="CSV", help="mark the steps active in this trace")
    p.add_argument("--scan", type=int, metavar="N", help="the trace's scan to show (default: last)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from stvm.chart import RenderError, TraceError, active_at, charts_in, graph_of, render
    from stvm.cli import EXIT_OK, EXIT_USAGE, EXIT_USER_ERROR
    from stvm.diagnostics.diagnostic import has_errors
    from stvm.diagnostics.render import render_text, text_lines
    from stvm.syntax import parse_file

    found: dict[str, tuple[str, object]] = {}
    for path in args.paths:
        if not Path(path).is_file():
            print(f"stvm chart: {path}: no such file", file=sys.stderr)
            return EXIT_USAGE
        result = parse_file(path)
        if has_errors(result.diagnostics) or result.unit is None:
            line_of = text_lines(result.text)
            for d in result.diagnostics:
                print(render_text(d, line_of), file=sys.stderr)
            return EXIT_USER_ERROR
        found.update(charts_in(result.unit))
    if not found:
        print("stvm chart: no PROGRAM or FUNCTION_BLOCK with an SFC body", file=sys.stderr)
        return EXIT_USER_ERROR
    if args.pou is None:
        if len(found) > 1:
            names = ", ".join(name for name, _ in found.values())
            print(f"stvm chart: several charts ({names}); choose one with --pou", file=sys.stderr)
            return EXIT_USAGE
        key = next(iter(found))
    else:
        key = args.pou.upper()
        if key not in found:
            print(f"stvm chart: {args.pou} has no SFC chart (charts: "
                  f"{', '.join(n for n, _ in found.values())})", file=sys.stderr)
            return EXIT_USER_ERROR
    name, sfc = found[key]
    graph = graph_of(name, sfc)  # type: ignore[arg-type]
    active: set[str] = set()
    title = None
    if args.trace:
        try:
            active = active_at(args.trace, [s.name for s in graph.steps], args.scan, name)
        except (OSError, TraceError) as exc:
            print(f"stvm chart: {exc}", file=sys.stderr)
            return EXIT_USAGE
        title = f"SFC {name}, scan {args.scan if args.scan is not None else 'last'}"
    out = args.output or f"{name}.svg"
    try:
        render(graph, out, engine=args.engine, active=active, title=title)
    except (RenderError, ValueError, OSError) as exc:
        print(f"stvm chart: {exc}", file=sys.stderr)
        return EXIT_USAGE
    print(f"stvm chart: wrote {out}")
    return EXIT_OK
