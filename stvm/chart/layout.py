"""A layered (Sugiyama-style) layout of a chart in pure Python, for the built-in renderer.

Steps and transitions are both nodes; a chart flows top to bottom. The layout is deterministic
(the same chart gives the same picture on every machine), which is why it, and not Graphviz,
draws the default SVG/PNG. Steps are:

1. a depth-first walk from the initial step, in source order, marks the edges that close a
   loop (``back``). When several of them return to the initial step (every STOP arc of a state
   graph), those become *jumps*: the transition ends in an arrow to a small "-> STEP" marker
   below it, the IEC 61131-3 / Grafcet convention, instead of a line up the whole chart. The
   other back edges go up in a lane just right of the ranks they span (shortest spans first,
   each lane right of the lanes it overlaps), so a local loop stays beside its steps;
2. every other edge points down: a node's rank is the longest path to it; an edge that spans
   several ranks gets dummy nodes, so its line never crosses a box;
3. nodes in a rank are ordered by the barycentre of their neighbours (two sweeps each way);
4. x positions follow the predecessors' mean, pushed apart so that boxes and labels never
   overlap. Sizes are in character cells of the monospaced font the renderer uses.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass, field

from stvm.chart.graph import ChartGraph

STEP_H = 2.0
BAR_H = 0.4
GAP_X = 3.0
GAP_Y = 1.6


@dataclass(slots=True)
class Box:
    key: str
    kind: str  # "step", "transition", "jump" (a jump marker, "-> STEP") or "dummy"
    w: float  # the box itself, centred on x
    h: float
    right: float = 0.0  # extra room taken to the right (actions, condition label)
    rank: int = 0
    x: float = 0.0
    y: float = 0.0

    @property
    def top(self) -> float:
        return self.y + self.h / 2

    @property
    def bottom(self) -> float:
        return self.y - self.h / 2


@dataclass(slots=True)
class Edge:
    source: str
    target: str
    back: bool = False
    via: list[str] = field(default_factory=list)  # dummy boxes of a long forward edge
    lane_x: float = 0.0  # the x of a back edge's vertical line


@dataclass(slots=True)
class Layout:
    boxes: dict[str, Box]
    edges: list[Edge]
    width: float = 0.0
    height: float = 0.0
    left: float = 0.0
    lanes: int = 0  # distinct columns taken by back edges
    jumps: dict[str, str] = field(default_factory=dict)  # jump box key -> target step name


def step_key(name: str) -> str:
    return "s:" + name.upper()


def transition_key(index: int) -> str:
    return f"t:{index}"


def jump_key(index: int) -> str:
    return f"j:{index}"


def label_lines(label: str) -> list[str]:
    """A transition label as drawn: one line, or two when longer than ``WRAP`` (broken at a
    space; a second line that would not fit ends in an ellipsis)."""
    if len(label) <= WRAP + 4:
        return [label]
    lines = textwrap.wrap(label, WRAP, break_long_words=False, break_on_hyphens=False)
    if len(lines) <= 2:
        return lines
    rest = " ".join(lines[1:])
    return [lines[0], rest if len(rest) <= WRAP + 4 else rest[: WRAP + 3] + "\u2026"]


#: A step that is the target of at least this many back edges, and is the initial step, gets
#: them drawn as jump markers.
JUMP_MIN = 2
#: Transition labels longer than this are drawn on two lines (the bar's rank has room for
#: them between the bends of the edges above and below), which keeps divergences narrow.
WRAP = 28
JUMP_H = 1.2
LANE_MARGIN = 0.5  # how far below a source and above a target a lane turns
LANE_GAP = 2.0  # between two lanes side by side


def layout(graph: ChartGraph) -> Layout:
    boxes: dict[str, Box] = {}
    for s in graph.steps:
        action_w = max((len(a) for a in s.actions), default=0)
        boxes[step_key(s.name)] = Box(step_key(s.name), "step", max(len(s.name) + 2.0, 8.0),
                                      max(STEP_H, 1.2 * len(s.actions) + 0.6),
                                      right=action_w + 4.0 if s.actions else 0.0)
    for name in graph.undeclared:
        boxes[step_key(name)] = Box(step_key(name), "step", len(name) + 14.0, STEP_H)
    edges: list[Edge] = []
    for t in graph.transitions:
        key = transition_key(t.index)
        width = max(len(line) for line in label_lines(t.label))
        boxes[key] = Box(key, "transition", 5.0, BAR_H, right=width + 1.0)
        edges += [Edge(step_key(s), key) for s in t.sources]
        edges += [Edge(key, step_key(s)) for s in t.targets]
    order = _mark_back_edges(graph, boxes, edges)
    jumps = _jumps(graph, boxes, edges, order)
    _rank(order, boxes, edges)
    ranks = _insert_dummies(boxes, edges)
    _order(ranks, boxes, edges)
    lay = _coordinates(ranks, boxes, edges)
    lay.jumps = jumps
    lay.lanes = _lanes(lay)
    right = max([lay.left + lay.width] + [e.lane_x + LANE_GAP for e in edges if e.back])
    lay.width = right - lay.left
    return lay


def _jumps(graph: ChartGraph, boxes: dict[str, Box], edges: list[Edge],
           order: list[str]) -> dict[str, str]:
    """Turn the back edges into the initial step into jump markers, when there are several.
    Only a transition with a single target jumps (a simultaneous divergence keeps its bar)."""
    initial = next((s for s in graph.steps if s.initial), None)
    if initial is None:
        return {}
    target = step_key(initial.name)
    single = {transition_key(t.index) for t in graph.transitions if len(t.targets) == 1}
    into = [e for e in edges if e.back and e.target == target and e.source in single]
    if len(into) < JUMP_MIN:
        return {}
    jumps = {}
    for e in into:
        key = jump_key(int(e.source[2:]))
        boxes[key] = Box(key, "jump", len(initial.name) + 3.0, JUMP_H)
        e.target, e.back = key, False
        order.append(key)  # after its transition, which is its only predecessor
        jumps[key] = initial.name
    return jumps


def _lanes(lay: Layout) -> int:
    """Place every back edge's vertical line: right of every box in the ranks it spans, and
    ``LANE_GAP`` right of every lane already placed whose span overlaps it, shortest spans
    first. Returns the number of distinct columns."""
    boxes = lay.boxes
    right_of_rank: dict[int, float] = {}
    for b in boxes.values():
        right_of_rank[b.rank] = max(right_of_rank.get(b.rank, b.x), b.x + b.w / 2 + b.right)
    spans = []
    for e in lay.edges:
        if e.back:
            src, dst = boxes[e.source], boxes[e.target]
            low, high = src.bottom - LANE_MARGIN, dst.top + LANE_MARGIN
            ranks = range(min(src.rank, dst.rank), max(src.rank, dst.rank) + 1)
            spans.append((high - low, low, high, max(right_of_rank[r] for r in ranks), e))
    placed: list[tuple[float, float, float]] = []  # (low, high, x)
    for _length, low, high, base, e in sorted(spans, key=lambda s: (s[0], s[1])):
        x = base + 1.0
        blocking = sorted(px for lo, hi, px in placed if not (high < lo - 0.5 or low > hi + 0.5))
        for px in blocking:
            if abs(px - x) < LANE_GAP:
                x = px + LANE_GAP
        placed.append((low, high, x))
        e.lane_x = x
    return len({round(x, 3) for _lo, _hi, x in placed})


def _mark_back_edges(graph: ChartGraph, boxes: dict[str, Box], edges: list[Edge]) -> list[str]:
    """Depth-first from the initial step; returns the nodes in reverse postorder."""
    out: dict[str, list[Edge]] = {k: [] for k in boxes}
    for e in edges:
        out[e.source].append(e)
    initial = [step_key(s.name) for s in graph.steps if s.initial]
    roots = initial + [k for k in boxes if k not in initial]
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    post: list[str] = []
    for root in roots:
        if root in state:
            continue
        stack = [(root, iter(out[root]))]
        state[root] = 1
        while stack:
            node, it = stack[-1]
            e = next(it, None)
            if e is None:
                stack.pop()
                state[node] = 2
                post.append(node)
            elif state.get(e.target) == 1:
                e.back = True
            elif e.target not in state:
                state[e.target] = 1
                stack.append((e.target, iter(out[e.target])))
    return post[::-1]


def _rank(order: list[str], boxes: dict[str, Box], edges: list[Edge]) -> None:
    preds: dict[str, list[str]] = {k: [] for k in boxes}
    for e in edges:
        if not e.back:
            preds[e.target].append(e.source)
    for key in order:  # reverse postorder is a topological order of the forward edges
        boxes[key].rank = max((boxes[p].rank + 1 for p in preds[key]), default=0)


def _insert_dummies(boxes: dict[str, Box], edges: list[Edge]) -> list[list[str]]:
    for i, e in enumerate(edges):
        if e.back:
            continue
        low, high = boxes[e.source].rank, boxes[e.target].rank
        for r in range(low + 1, high):
            key = f"d:{i}:{r}"
            boxes[key] = Box(key, "dummy", 1.0, 0.0, rank=r)
            e.via.append(key)
    ranks: list[list[str]] = [[] for _ in range(1 + max(b.rank for b in boxes.values()))]
    for key, box in boxes.items():
        ranks[box.rank].append(key)
    return ranks


def _neighbours(edges: list[Edge]) -> tuple[dict[str, list[str]], dict[str, list[str]]]:
    up: dict[str, list[str]] = {}
    down: dict[str, list[str]] = {}
    for e in edges:
        if e.back:
            continue
        chain = [e.source, *e.via, e.target]
        for a, b in zip(chain, chain[1:], strict=False):
            down.setdefault(a, []).append(b)
            up.setdefault(b, []).append(a)
    return up, down


def _order(ranks: list[list[str]], boxes: dict[str, Box], edges: list[Edge]) -> None:
    up, down = _neighbours(edges)
    pos = {k: float(i) for rank in ranks for i, k in enumerate(rank)}
    for sweep in range(4):
        downward = sweep % 2 == 0
        sequence = ranks[1:] if downward else ranks[-2::-1]
        for rank in sequence:
            near = up if downward else down

            def centre(key: str, near: dict[str, list[str]] = near) -> float:
                others = near.get(key)
                return sum(pos[o] for o in others) / len(others) if others else pos[key]
            rank.sort(key=lambda k: (centre(k), pos[k]))
            for i, k in enumerate(rank):
                pos[k] = float(i)


def _coordinates(ranks: list[list[str]], boxes: dict[str, Box], edges: list[Edge]) -> Layout:
    up, _down = _neighbours(edges)
    y = 0.0
    for rank in ranks:
        height = max(boxes[k].h for k in rank)
        for k in rank:
            boxes[k].y = y - height / 2
        y -= height + GAP_Y
    ending = {e.source for e in edges if boxes[e.target].kind == "jump"}
    for rank in ranks:
        wanted = []
        for k in rank:
            preds = up.get(k)
            wanted.append(sum(boxes[p].x for p in preds) / len(preds) if preds else None)
        priority = [_priority(boxes[k], ending) for k in rank]
        _place_rank([boxes[k] for k in rank], wanted, priority)
    left = min(b.x - b.w / 2 for b in boxes.values())
    right = max(b.x + b.w / 2 + b.right for b in boxes.values())
    return Layout(boxes, edges, width=right - left, height=-y, left=left)


def _priority(box: Box, ending: set[str]) -> int:
    """Who gets its wanted x first: long edges (kept straight), then the chart's boxes, and
    last the jump markers and the transitions that end in one (they make way, so that a chart
    full of STOP jumps keeps a straight spine)."""
    if box.kind == "dummy":
        return 2
    if box.kind == "jump" or box.key in ending:
        return 0
    return 1


def _place_rank(rank: list[Box], wanted: list[float | None], priority: list[int]) -> None:
    """The priority method: boxes, highest priority first (then left to right), go to their
    wanted x, or as near as the boxes already placed allow, always leaving room for the boxes
    between them (so the rank's order is kept and nothing overlaps)."""
    n = len(rank)
    extent = [GAP_X + b.w + b.right for b in rank]  # a box and the gap after it
    placed: list[float | None] = [None] * n
    for i in sorted(range(n), key=lambda i: (-priority[i], i)):
        b = rank[i]
        lo = hi = None
        for j in range(i - 1, -1, -1):
            x = placed[j]
            if x is not None:
                a = rank[j]
                lo = x - a.w / 2 + sum(extent[j:i]) + b.w / 2
                break
        for j in range(i + 1, n):
            x = placed[j]
            if x is not None:
                c = rank[j]
                hi = x - c.w / 2 - sum(extent[i:j]) + b.w / 2
                break
        want = wanted[i]
        if want is None:
            want = lo if lo is not None else hi if hi is not None else 0.0
        if lo is not None:
            want = max(want, lo)
        if hi is not None:
            want = min(want, hi)
        placed[i] = want
        b.x = want
