"""SFC action associations checked on the tree itself (the parser refuses these mistakes in
source text; the checker holds the rule for any tree, e.g. one built by a tool)."""

from __future__ import annotations

import dataclasses

import pytest

from stvm.semantics import AnalysisOptions, analyze
from stvm.syntax import nodes as n
from stvm.syntax import parse

SRC = """PROGRAM P
VAR go : BOOL; END_VAR
INITIAL_STEP Idle:
  Fill(L, T#2s);
END_STEP
STEP Run:
END_STEP
TRANSITION FROM Idle TO Run := go; END_TRANSITION
TRANSITION FROM Run TO Idle := NOT go; END_TRANSITION
ACTION Fill:
  go := FALSE;
END_ACTION
END_PROGRAM"""


def _with_assoc(**changes: object) -> list[str]:
    unit = parse(SRC).unit
    pou = unit.elements[0]
    step = pou.sfc.steps[0]
    assoc = dataclasses.replace(step.actions[0], **changes)
    new_step = dataclasses.replace(step, actions=(assoc,))
    elements = tuple(new_step if e is step else e for e in pou.sfc.elements)
    new_pou = dataclasses.replace(pou, sfc=dataclasses.replace(pou.sfc, elements=elements))
    new_unit = dataclasses.replace(unit, elements=(new_pou,))
    return [d.code.code for d in analyze([new_unit], AnalysisOptions()).diagnostics
            if d.is_error]


def test_association_when_unchanged_then_clean() -> None:
    assert _with_assoc() == []


@pytest.mark.parametrize("qualifier", ["X", "NN", "P2"])
def test_association_when_qualifier_unknown_then_s4032(qualifier: str) -> None:
    assert _with_assoc(qualifier=qualifier) == ["S4032"]


@pytest.mark.parametrize("qualifier", sorted(n.TIMED_QUALIFIERS))
def test_association_when_timed_qualifier_without_time_then_s4032(qualifier: str) -> None:
    assert _with_assoc(qualifier=qualifier, duration=None) == ["S4032"]


@pytest.mark.parametrize("qualifier", sorted(set(n.ACTION_QUALIFIERS) - n.TIMED_QUALIFIERS))
def test_association_when_untimed_qualifier_with_time_then_s4032(qualifier: str) -> None:
    assert _with_assoc(qualifier=qualifier) == ["S4032"]
    assert _with_assoc(qualifier=qualifier, duration=None) == []


def test_action_member_when_q_or_a_then_read_only_bool_action_flag_symbol() -> None:
    from stvm.semantics.model import ActionFlagSymbol, ActionSymbol
    from stvm.semantics.types import BOOL

    src = SRC.replace("  go := FALSE;", "  go := Fill.Q OR Fill.a;")
    unit = parse(src).unit
    analysis = analyze([unit], AnalysisOptions())
    prog = analysis.program
    assert prog is not None, [d.message for d in analysis.diagnostics]
    members = [x for x in n.walk(unit) if isinstance(x, n.Member)]
    got = [(prog.symbol[id(x)], prog.expr_type[id(x)]) for x in members]
    assert [(s.action.name, s.flag, typ) for s, typ in got] == [("Fill", "Q", BOOL),
                                                                ("Fill", "A", BOOL)]
    assert all(isinstance(s, ActionFlagSymbol) for s, _ in got)
    assert all(isinstance(prog.symbol[id(x.base)], ActionSymbol) for x in members)
