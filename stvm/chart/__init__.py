"""Pictures of SFC charts: DOT text, and SVG/PNG by the built-in renderer or Graphviz.

``graph_of(pou, sfc)`` takes what to draw from the AST; ``render(graph, path)`` writes it in the
format its suffix names. The built-in renderer (matplotlib, pure-Python layout) is the default
because it needs nothing beyond stvm's own dependencies and gives the same picture everywhere;
``engine="graphviz"`` pipes the DOT text through the ``dot`` binary instead, which lays large
charts out more compactly, when it is installed.
"""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Collection
from pathlib import Path

from stvm.chart.dot import to_dot
from stvm.chart.graph import ChartGraph, charts_in, graph_of
from stvm.chart.trace import TraceError, active_at, write_trace

FORMATS = ("svg", "png", "dot")
ENGINES = ("builtin", "graphviz")


class RenderError(RuntimeError):
    pass


def render(graph: ChartGraph, path: str | Path, engine: str = "builtin",
           active: Collection[str] = (), title: str | None = None) -> None:
    """Write ``graph`` to ``path`` (.svg, .png or .dot)."""
    fmt = Path(path).suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise RenderError(f"unknown picture format {fmt!r}; use one of .svg, .png, .dot")
    if fmt == "dot":
        Path(path).write_text(to_dot(graph, active, title), encoding="utf-8")
    elif engine == "graphviz":
        dot = shutil.which("dot")
        if dot is None:
            raise RenderError("Graphviz 'dot' is not installed; use --engine builtin")
        done = subprocess.run([dot, f"-T{fmt}", "-o", str(path)], input=to_dot(graph, active, title),
                              text=True, capture_output=True, check=False)
        if done.returncode != 0:
            raise RenderError(f"dot failed: {done.stderr.strip()}")
    elif engine == "builtin":
        from stvm.chart.draw import draw

        draw(graph, path, active, title)
    else:
        raise RenderError(f"unknown engine {engine!r}; use one of {', '.join(ENGINES)}")


__all__ = ["ENGINES", "FORMATS", "ChartGraph", "RenderError", "TraceError", "active_at",
           "charts_in", "graph_of", "render", "to_dot", "write_trace"]
