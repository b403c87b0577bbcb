"""The rules' shared walk (``rules.context.fast_walk``) visits what ``nodes.walk`` visits, in the
same order, for every fixture of the corpus."""

from __future__ import annotations

from pathlib import Path

import pytest

from stvm.semantics.rules.context import fast_walk
from stvm.syntax import nodes as n
from stvm.syntax import parse

FILES = sorted((Path(__file__).parent / "fixtures").glob("*.st"))


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_fast_walk_when_fixture_then_same_nodes_in_same_order_as_walk(path: Path) -> None:
    unit = parse(path.read_text(), str(path)).unit
    assert unit is not None
    assert [id(x) for x in fast_walk(unit, [])] == [id(x) for x in n.walk(unit)]
