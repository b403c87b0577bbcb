"""Chart pictures: the graph taken from the AST, DOT text, the built-in layout and renderer."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from stvm.chart import RenderError, active_at, charts_in, graph_of, render, to_dot, write_trace
from stvm.chart.layout import (
    LANE_GAP,
    WRAP,
    jump_key,
    label_lines,
    layout,
    step_key,
    transition_key,
)
from stvm.syntax import parse

FIXTURES = Path(__file__).parent / "fixtures"


def branches():
    unit = parse((FIXTURES / "branches.st").read_text(), "branches.st").unit
    name, sfc = charts_in(unit)["MAIN"]
    return graph_of(name, sfc)


def test_graph_when_parsed_then_steps_transitions_and_texts_are_taken_from_source() -> None:
    g = branches()
    assert [s.name for s in g.steps] == ["S0", "L1", "L2", "R1", "R2", "END1"]
    assert g.step("s0").initial and g.step("S0").actions == ("P Init",)
    assert g.step("R1").actions == ("L T#2s Pump",)
    t0 = g.transitions[0]
    assert (t0.sources, t0.targets, t0.label) == (("S0",), ("L1", "R1"), "T0: go AND NOT b")
    assert g.transitions[3].label == "[1] NOT a"


def test_graph_when_association_has_indicator_then_it_is_the_blocks_third_field() -> None:
    unit = parse("PROGRAM P\nVAR full, f : BOOL; END_VAR\n"
                 "INITIAL_STEP A: f(S, , full); f(L, T#2s, full); f(N); END_STEP\nEND_PROGRAM\n").unit
    name, sfc = charts_in(unit)["P"]
    assert graph_of(name, sfc).step("A").actions == ("S f | full", "L T#2s f | full", "N f")


def test_graph_when_transition_names_undeclared_step_then_it_is_listed() -> None:
    unit = parse("PROGRAM P\nINITIAL_STEP A: END_STEP\n"
                 "TRANSITION FROM A TO Ghost := TRUE; END_TRANSITION\nEND_PROGRAM\n").unit
    name, sfc = charts_in(unit)["P"]
    assert graph_of(name, sfc).undeclared == ("Ghost",)


def test_dot_when_rendered_then_marks_initial_step_branches_and_active_steps() -> None:
    text = to_dot(branches(), active=["l1"])
    assert text.startswith('digraph "Main" {') and text.rstrip().endswith("}")
    assert '"step:S0" [shape=box, label="S0", width=1.1, peripheries=2];' in text
    assert 'xlabel="T0: go AND NOT b"' in text
    assert '"fork:0"' in text and '"join:4"' in text  # simultaneous divergence / convergence
    assert '"step:L1" [shape=box, label="L1", width=1.1, style=filled' in text
    assert '"step:L2" [shape=box, label="L2", width=1.1];' in text


def test_layout_when_chart_has_loops_then_forward_edges_go_down_and_boxes_do_not_overlap() -> None:
    lay = layout(branches())
    back = {(e.source, e.target) for e in lay.edges if e.back}
    assert back == {(transition_key(5), step_key("S0")), (transition_key(3), step_key("R1"))}
    for e in lay.edges:
        if not e.back:
            assert lay.boxes[e.target].rank > lay.boxes[e.source].rank
    by_rank: dict[int, list] = {}
    for b in lay.boxes.values():
        by_rank.setdefault(b.rank, []).append(b)
    for boxes in by_rank.values():
        boxes.sort(key=lambda b: b.x)
        for a, b in zip(boxes, boxes[1:], strict=False):
            assert a.x + a.w / 2 + a.right < b.x - b.w / 2


def state_graph(n: int = 8):
    """A state graph shaped like st_src/state_graph.st: a sequence S0 .. Sn with a STOP arc from
    every step back to S0, the last step returning to S0, and two re-check loops."""
    lines = ["PROGRAM Graph", "VAR stop, go, again : BOOL; END_VAR", "INITIAL_STEP S0: END_STEP"]
    lines += [f"STEP S{i}: END_STEP" for i in range(1, n + 1)]
    for i in range(n):
        lines.append(f"TRANSITION T{i}_{i + 1} FROM S{i} TO S{i + 1} := go AND NOT stop; "
                     "END_TRANSITION")
    lines.append("TRANSITION FROM S3 TO S2 := again AND NOT go AND NOT stop; END_TRANSITION")
    lines.append("TRANSITION FROM S6 TO S5 := again AND NOT go AND NOT stop; END_TRANSITION")
    lines += [f"TRANSITION T{i}_0 FROM S{i} TO S0 := stop; END_TRANSITION"
              for i in range(1, n)]
    lines += [f"TRANSITION FROM S{n} TO S0 := TRUE; END_TRANSITION", "END_PROGRAM"]
    unit = parse("\n".join(lines) + "\n", "graph.st").unit
    name, sfc = charts_in(unit)["GRAPH"]
    return graph_of(name, sfc)


def assert_no_overlap_in_ranks(lay) -> None:
    by_rank: dict[int, list] = {}
    for b in lay.boxes.values():
        by_rank.setdefault(b.rank, []).append(b)
    for boxes in by_rank.values():
        boxes.sort(key=lambda b: b.x)
        for a, b in zip(boxes, boxes[1:], strict=False):
            assert a.x + a.w / 2 + a.right < b.x - b.w / 2, (a.key, b.key)


def test_layout_when_one_back_edge_to_initial_step_then_it_stays_a_lane() -> None:
    lay = layout(branches())
    assert lay.jumps == {} and lay.lanes == 2
    lanes = sorted((e.lane_x, e.target) for e in lay.edges if e.back)
    assert lanes[-1][1] == step_key("S0")  # the longer loop goes outside the shorter one
    assert lanes[1][0] - lanes[0][0] >= LANE_GAP


def test_layout_when_many_back_edges_to_initial_step_then_they_become_jump_markers() -> None:
    g = state_graph()
    lay = layout(g)
    stops = [t for t in g.transitions if t.targets == ("S0",)]
    assert len(stops) == 8 and set(lay.jumps) == {jump_key(t.index) for t in stops}
    assert set(lay.jumps.values()) == {"S0"}
    edges = {(e.source, e.target) for e in lay.edges}
    for t in stops:  # each transition ends in its jump marker, one rank below it
        bar, marker = lay.boxes[transition_key(t.index)], lay.boxes[jump_key(t.index)]
        assert marker.rank == bar.rank + 1 and (bar.key, marker.key) in edges
    assert not any(e.target == step_key("S0") for e in lay.edges)
    assert sum(e.back for e in lay.edges) == 2  # the re-check loops keep their lanes
    # the main sequence stays straight: the jumps make way
    assert len({lay.boxes[step_key(f"S{i}")].x for i in range(9)}) == 1
    assert_no_overlap_in_ranks(lay)


def test_layout_when_loop_is_local_then_its_lane_runs_beside_the_ranks_it_spans() -> None:
    lay = layout(state_graph())
    backs = [e for e in lay.edges if e.back]
    for e in backs:
        low, high = sorted((lay.boxes[e.source].rank, lay.boxes[e.target].rank))
        spanned = [b for b in lay.boxes.values() if low <= b.rank <= high]
        assert e.lane_x > max(b.x + b.w / 2 + b.right for b in spanned)
        assert e.lane_x < lay.left + lay.width  # inside the picture
    for a in backs:  # lanes side by side keep their distance
        for b in backs:
            if a is not b and a.lane_x != b.lane_x:
                assert abs(a.lane_x - b.lane_x) >= LANE_GAP or not _spans_overlap(lay, a, b)


def _spans_overlap(lay, a, b) -> bool:
    def span(e):
        return lay.boxes[e.source].bottom, lay.boxes[e.target].top
    (alo, ahi), (blo, bhi) = span(a), span(b)
    return not (ahi < blo or bhi < alo)


def test_label_lines_when_label_long_then_two_lines_at_a_space_else_one() -> None:
    assert label_lines("T0: go AND NOT b") == ["T0: go AND NOT b"]
    long = "T5_4: Z1_ACT > Z1_DIS AND NOT SETTLE1 AND NOT ABORT"
    lines = label_lines(long)
    assert len(lines) == 2 and " ".join(lines) == long and max(map(len, lines)) <= WRAP + 4
    lines = label_lines("X: " + " ".join(["ABCDEFGH"] * 12))
    assert len(lines) == 2 and lines[1].endswith("\u2026") and len(lines[1]) <= WRAP + 4


def test_render_when_svg_then_valid_xml_with_step_names_and_repeatable(tmp_path: Path) -> None:
    first, second = tmp_path / "a.svg", tmp_path / "b.svg"
    render(branches(), first, active=["R2"])
    render(branches(), second, active=["R2"])
    assert first.read_bytes() == second.read_bytes()
    texts = {el.text for el in ET.parse(first).iter() if el.tag.endswith("text")}
    assert {"S0", "L1", "END1", "T0: go AND NOT b"} <= texts


def test_render_when_png_then_png_file_written(tmp_path: Path) -> None:
    out = tmp_path / "c.png"
    render(branches(), out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_render_when_state_graph_svg_then_jump_markers_are_drawn_as_text(tmp_path: Path) -> None:
    out = tmp_path / "g.svg"
    render(state_graph(), out)
    texts = [el.text for el in ET.parse(out).iter() if el.tag.endswith("text")]
    assert texts.count("\u2192 S0") == 8


def test_render_when_unknown_format_or_engine_then_render_error(tmp_path: Path) -> None:
    with pytest.raises(RenderError, match="format"):
        render(branches(), tmp_path / "x.gif")
    with pytest.raises(RenderError, match="engine"):
        render(branches(), tmp_path / "x.svg", engine="paint")


def test_trace_when_active_column_then_steps_at_requested_scan(tmp_path: Path) -> None:
    path = tmp_path / "t.csv"
    write_trace(path, [(1, 0, ["S0"]), (2, 150, ["L1", "R1"]), (3, 300, ["L2", "R1"])])
    steps = [s.name for s in branches().steps]
    assert active_at(path, steps, scan=2) == {"L1", "R1"}
    assert active_at(path, steps) == {"L2", "R1"}


def test_trace_when_step_flag_columns_then_true_flags_are_active(tmp_path: Path) -> None:
    path = tmp_path / "v.csv"
    path.write_text("time,Main.S0.X,Main.L1.X,Main.R1.X\n0,TRUE,FALSE,FALSE\n150,0,1,1\n")
    assert active_at(path, ["S0", "L1", "R1"], scan=2) == {"L1", "R1"}
    assert active_at(path, ["S0", "L1", "R1"], scan=1) == {"S0"}


def test_render_when_graphviz_missing_then_render_error_names_builtin(tmp_path: Path,
                                                                     monkeypatch) -> None:
    import shutil

    monkeypatch.setattr(shutil, "which", lambda _name: None)
    with pytest.raises(RenderError, match="--engine builtin"):
        render(branches(), tmp_path / "g.svg", engine="graphviz")


@pytest.mark.skipif(__import__("shutil").which("dot") is None, reason="Graphviz not installed")
def test_render_when_graphviz_present_then_dot_draws_svg(tmp_path: Path) -> None:
    out = tmp_path / "g.svg"
    render(branches(), out, engine="graphviz", active=["S0"])
    assert "<svg" in out.read_text()
