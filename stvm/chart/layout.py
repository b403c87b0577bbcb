"""A layered (Sugiyama-style) layout of a chart in pure Python, for the built-in renderer.

Steps and transitions are both nodes; a chart flows top to bottom. The layout is deterministic
(the same chart gives the same picture on every machine), which is why it, and not Graphviz,
draws the default SVG/PNG. Steps are:

1. a depth-first walk from the initial step, in source order, marks the edges that close a
   loop (``back``); they are routed up the right-hand side of the picture;
2. every other edge points down: a node's rank is the longest path to it; an edge that spans
   several ranks gets dummy nodes, so its line never crosses a box;
3. nodes in a rank are ordered by the barycentre of their neighbours (two sweeps each way);
4. x positions follow the predecessors' mean, pushed apart so that boxes and labels never
   overlap. Sizes are in character cells of the monospaced font the renderer uses.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from stvm.chart.graph import ChartGraph

STEP_H = 2.0
BAR_H = 0.4
GAP_X = 3.0
GAP_Y = 1.6


@dataclass(slots=True)
class Box:
    key: str
    kind: str  # "step", "transition" or "dummy"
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


@dataclass(slots=True)
class Layout:
    boxes: dict[str, Box]
    edges: list[Edge]
    width: float = 0.0
    height: float = 0.0
    left: float = 0.0


def step_key(name: str) -> str:
    return "s:" + name.upper()


def transition_key(index: int) -> str:
    return f"t:{index}"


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
        boxes[key] = Box(key, "transition", 5.0, BAR_H, right=len(t.label) + 1.0)
        edges += [Edge(step_key(s), key) for s in t.sources]
        edges += [Edge(key, step_key(s)) for s in t.targets]
    order = _mark_back_edges(graph, boxes, edges)
    _rank(order, boxes, edges)
    ranks = _insert_dummies(boxes, edges)
    _order(ranks, boxes, edges)
    return _coordinates(ranks, boxes, edges)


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
    for rank in ranks:
        wanted = []
        for k in rank:
            preds = up.get(k)
            wanted.append(sum(boxes[p].x for p in preds) / len(preds) if preds else None)
        # left to right at the wanted place or just right of the previous box
        edge = None
        for k, want in zip(rank, wanted, strict=True):
            b = boxes[k]
            x = want if want is not None else (edge + b.w / 2 if edge is not None else 0.0)
            if edge is not None:
                x = max(x, edge + GAP_X + b.w / 2)
            b.x = x
            edge = x + b.w / 2 + b.right
    left = min(b.x - b.w / 2 for b in boxes.values())
    right = max(b.x + b.w / 2 + b.right for b in boxes.values())
    return Layout(boxes, edges, width=right - left, height=-y, left=left)
