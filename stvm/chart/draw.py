"""The built-in renderer: a :mod:`.layout` drawn with matplotlib to SVG or PNG.

matplotlib is already a dependency of stvm, so pictures need nothing installed on the machine
(Graphviz's ``dot`` is optional, see :func:`stvm.chart.render`). matplotlib is imported inside
:func:`draw`, never at module level, so ``stvm check`` does not pay for it. SVG output is made
byte-for-byte repeatable (no date, fixed id salt), so a picture can be checked into a repository.
"""

from __future__ import annotations

from collections.abc import Collection
from pathlib import Path

from stvm.chart.dot import ACTIVE_FILL
from stvm.chart.graph import ChartGraph
from stvm.chart.layout import (
    LANE_MARGIN,
    Box,
    Layout,
    label_lines,
    layout,
    step_key,
    transition_key,
)

X_INCH = 0.075  # one character cell of the 8 pt monospaced font
Y_INCH = 0.17
FONT = {"family": "DejaVu Sans Mono", "size": 8}


def draw(graph: ChartGraph, path: str | Path, active: Collection[str] = (),
         title: str | None = None) -> None:
    """Write the chart to ``path``; the format comes from its suffix (.svg or .png)."""
    import matplotlib
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    fmt = Path(path).suffix.lower().lstrip(".")
    if fmt not in ("svg", "png"):
        raise ValueError(f"cannot draw {fmt!r}: use .svg or .png (or .dot for DOT text)")
    lay = layout(graph)
    on = {step_key(a) for a in active}
    backs = [e for e in lay.edges if e.back]
    width = lay.width + 4.0
    height = lay.height + 4.0
    fig = Figure(figsize=(max(width * X_INCH, 2.0), max(height * Y_INCH, 1.5)))
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(lay.left - 2.0, lay.left + width - 2.0)
    ax.set_ylim(-lay.height - 2.0, 2.0)
    ax.axis("off")
    ax.text(lay.left, 1.2, title or f"SFC {graph.pou}", fontdict={**FONT, "size": 10},
            va="center", ha="left", weight="bold")

    def line(points: list[tuple[float, float]], arrow: bool = False) -> None:
        xs, ys = zip(*points, strict=True)
        ax.plot(xs, ys, color="black", linewidth=0.9, solid_capstyle="butt")
        if arrow:
            (x0, y0), (x1, y1) = points[-2], points[-1]
            ax.annotate("", xy=(x1, y1), xytext=(x0, y0),
                        arrowprops={"arrowstyle": "-|>", "color": "black", "lw": 0.9,
                                    "shrinkA": 0, "shrinkB": 0, "mutation_scale": 7})

    for box in lay.boxes.values():
        if box.kind == "step":
            _draw_step(ax, Rectangle, box, graph, on)
        elif box.kind == "jump":  # IEC jump: the arrow ends at the name of the step it enters
            ax.text(box.x, box.y, "\u2192 " + lay.jumps[box.key], fontdict=FONT, va="center",
                    ha="center", style="italic")
    for t in graph.transitions:
        bar = lay.boxes[transition_key(t.index)]
        ax.add_patch(Rectangle((bar.x - bar.w / 2, bar.bottom), bar.w, bar.h, color="black"))
        ax.text(bar.x + bar.w / 2 + 0.8, bar.y, "\n".join(label_lines(t.label)), fontdict=FONT,
                va="center", ha="left", linespacing=1.0)
    _draw_edges(lay, graph, line)
    for e in backs:
        src, dst = lay.boxes[e.source], lay.boxes[e.target]
        x = e.lane_x
        low, high = src.bottom - LANE_MARGIN, dst.top + LANE_MARGIN
        line([(src.x, src.bottom), (src.x, low), (x, low), (x, high), (dst.x, high),
              (dst.x, dst.top)], arrow=True)
    kwargs: dict = {"format": fmt}
    if fmt == "svg":
        matplotlib.rcParams["svg.hashsalt"] = "stvm-chart"
        matplotlib.rcParams["svg.fonttype"] = "none"  # text stays text: searchable, smaller
        kwargs["metadata"] = {"Date": None}
    else:
        kwargs["dpi"] = 150
        kwargs["metadata"] = {"Software": None}
    fig.savefig(path, **kwargs)


def _draw_step(ax, rectangle, box: Box, graph: ChartGraph, on: set[str]) -> None:  # noqa: ANN001
    step = graph.step(box.key[2:])
    fill = ACTIVE_FILL if box.key in on else "white"
    left = box.x - box.w / 2
    ax.add_patch(rectangle((left, box.bottom), box.w, box.h, facecolor=fill, edgecolor="black",
                           linewidth=0.9, linestyle="-" if step else "--"))
    if step is not None and step.initial:
        ax.add_patch(rectangle((left + 0.4, box.bottom + 0.25), box.w - 0.8, box.h - 0.5,
                               fill=False, edgecolor="black", linewidth=0.9))
    name = step.name if step else box.key[2:] + " ?"
    ax.text(box.x, box.y, name, fontdict=FONT, va="center", ha="center")
    if box.key in on:
        ax.plot([left - 0.8], [box.y], marker="o", color="black", markersize=3)
    if step is not None and step.actions:
        x0 = box.x + box.w / 2 + 1.5
        w = box.right - 2.5
        ax.plot([box.x + box.w / 2, x0], [box.y, box.y], color="black", linewidth=0.9)
        ax.add_patch(rectangle((x0, box.bottom), w, box.h, fill=False, edgecolor="black",
                               linewidth=0.9))
        for i, text in enumerate(step.actions):
            ax.text(x0 + 0.5, box.top - 0.9 - 1.2 * i, text, fontdict=FONT, va="center")


def _draw_edges(lay: Layout, graph: ChartGraph, line) -> None:  # noqa: ANN001
    """Forward edges as orthogonal lines; simultaneous branches hang from a double bar."""
    forks = {transition_key(t.index) for t in graph.transitions if len(t.targets) > 1}
    joins = {transition_key(t.index) for t in graph.transitions if len(t.sources) > 1}
    spans: dict[str, list[float]] = {}
    for e in lay.edges:
        if e.back:
            continue
        chain = [lay.boxes[k] for k in (e.source, *e.via, e.target)]
        points = [(chain[0].x, chain[0].bottom)]
        for a, b in zip(chain, chain[1:], strict=False):
            knee = a.bottom - GAP_BEND
            if e.source in forks and a is chain[0]:
                spans.setdefault(e.source + ":fork", [a.x]).append(b.x)
            if e.target in joins and b is chain[-1]:
                knee = b.top + GAP_BEND
                spans.setdefault(e.target + ":join", [b.x]).append(a.x)
            points += [(a.x, knee), (b.x, knee), (b.x, b.top)]
        line(points, arrow=lay.boxes[e.target].kind in ("step", "jump"))
    for key, xs in spans.items():
        bar = lay.boxes[key.rsplit(":", 1)[0]]
        y = bar.bottom - GAP_BEND if key.endswith("fork") else bar.top + GAP_BEND
        for dy in (-0.12, 0.12):
            line([(min(xs) - 1.0, y + dy), (max(xs) + 1.0, y + dy)])


GAP_BEND = 0.7
