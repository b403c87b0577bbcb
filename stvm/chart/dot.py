"""Graphviz DOT text for a chart, written by hand (no graphviz Python package needed).

The drawing follows the IEC 61131-3 graphical conventions as closely as DOT allows: steps are
boxes (the initial step with a double border), each with its action associations in a box
beside it; transitions are short black bars with their condition as a label; a simultaneous
divergence or convergence is a double bar (a node with two peripheries) between the transition
and its branches. A selective divergence is simply several transitions leaving one step.
Active steps (from ``--trace``) are filled green and marked with a token.
"""

from __future__ import annotations

from collections.abc import Collection

from stvm.chart.graph import ChartGraph

ACTIVE_FILL = "#8fd18f"


def quote(text: str) -> str:
    """A DOT double-quoted string (backslashes and quotes escaped, newlines as \\n)."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _step_id(name: str) -> str:
    return quote("step:" + name.upper())


def to_dot(graph: ChartGraph, active: Collection[str] = (), title: str | None = None) -> str:
    """The chart as a DOT digraph; ``active`` names steps to mark (case-insensitive)."""
    on = {a.upper() for a in active}
    out = [f"digraph {quote(graph.pou)} {{",
           '  graph [rankdir=TB, nodesep=0.5, ranksep=0.35, fontname="Helvetica", '
           f"label={quote(title or 'SFC ' + graph.pou)}, labelloc=t];",
           '  node [fontname="Helvetica", fontsize=11];',
           '  edge [arrowsize=0.6];']
    for s in graph.steps:
        attrs = ["shape=box", f"label={quote(s.name)}", "width=1.1"]
        if s.initial:
            attrs.append("peripheries=2")
        if s.name.upper() in on:
            attrs += ["style=filled", f"fillcolor={quote(ACTIVE_FILL)}",
                      f"xlabel={quote(chr(0x25CF))}"]
        out.append(f"  {_step_id(s.name)} [{', '.join(attrs)}];")
        if s.actions:
            aid = quote("actions:" + s.name.upper())
            text = "\\l".join(a.replace("\\", "\\\\").replace('"', '\\"') for a in s.actions)
            out.append(f'  {aid} [shape=box, fontsize=10, label="{text}\\l"];')
            out.append(f"  {_step_id(s.name)} -> {aid} [arrowhead=none, minlen=1];")
            out.append(f"  {{rank=same; {_step_id(s.name)}; {aid};}}")
    for name in graph.undeclared:
        out.append(f"  {_step_id(name)} [shape=box, style=dashed, "
                   f"label={quote(name + ' (undeclared)')}];")
    for t in graph.transitions:
        tid = quote(f"tr:{t.index}")
        out.append(f"  {tid} [shape=box, style=filled, fillcolor=black, label=\"\", "
                   f"width=0.5, height=0.04, xlabel={quote(t.label)}];")
        if len(t.sources) > 1:  # simultaneous convergence: double bar above the transition
            bar = quote(f"join:{t.index}")
            out.append(f"  {bar} [shape=box, peripheries=2, label=\"\", height=0.02, "
                       f"width={0.9 * len(t.sources):.1f}];")
            for s in t.sources:
                out.append(f"  {_step_id(s)} -> {bar} [arrowhead=none];")
            out.append(f"  {bar} -> {tid} [arrowhead=none];")
        else:
            out.append(f"  {_step_id(t.sources[0])} -> {tid} [arrowhead=none];")
        if len(t.targets) > 1:  # simultaneous divergence: double bar below the transition
            bar = quote(f"fork:{t.index}")
            out.append(f"  {bar} [shape=box, peripheries=2, label=\"\", height=0.02, "
                       f"width={0.9 * len(t.targets):.1f}];")
            out.append(f"  {tid} -> {bar} [arrowhead=none];")
            for s in t.targets:
                out.append(f"  {bar} -> {_step_id(s)};")
        else:
            out.append(f"  {tid} -> {_step_id(t.targets[0])};")
    out.append("}")
    return "\n".join(out) + "\n"
