"""Hypothesis strategies for ASTs of the shapes the parser produces.

"Parser-shaped" matters for the round-trip law: the printer can print trees the parser never
builds (an untyped negative IntLiteral, a Member whose base is a Call), and those cannot come
back equal. Each rule below says which parser behaviour it mirrors.
"""

from __future__ import annotations

import datetime

from hypothesis import strategies as st

from stvm.syntax import nodes as n
from stvm.syntax.literals import (
    DATE_PREFIXES,
    DT_PREFIXES,
    DURATION_PREFIXES,
    ELEMENTARY_TYPES,
    TOD_PREFIXES,
)
from stvm.syntax.parser import KEYWORDS, get_parser

get_parser()  # fills KEYWORDS
_RESERVED = set(KEYWORDS) | ELEMENTARY_TYPES | set(DURATION_PREFIXES) | set(DATE_PREFIXES) \
    | set(TOD_PREFIXES) | set(DT_PREFIXES) | {"STRING", "WSTRING"}

names = st.from_regex(r"\A[A-Za-z][A-Za-z0-9_]{0,5}\Z").filter(
    lambda s: s.upper() not in _RESERVED and "__" not in s and not s.endswith("_"))
idents = names.map(n.Ident)


# ------------------------------------------------------------------------------ literals
untyped_ints = st.builds(n.IntLiteral, st.integers(0, 2**40), st.none(),
                         st.sampled_from([10, 16, 8, 2]))
typed_ints = st.builds(n.IntLiteral, st.integers(-2**31, 2**31), st.sampled_from(["INT", "DINT", "WORD"]),
                       st.sampled_from([10, 16, 2]))
finite = st.floats(allow_nan=False, allow_infinity=False)
untyped_reals = st.builds(n.RealLiteral, st.floats(min_value=0.0, allow_nan=False,
                                                   allow_infinity=False), st.none())
typed_reals = st.builds(n.RealLiteral, finite, st.sampled_from(["REAL", "LREAL"]))
bools = st.builds(n.BoolLiteral, st.booleans(), st.sampled_from([None, "BOOL"]))
string_text = st.text(st.characters(codec="latin-1", exclude_categories=("Cs",)), max_size=8) | \
    st.text("ab$'\"\n\t\r", max_size=6)
strings = st.builds(n.StringLiteral, string_text, st.booleans(),
                    st.sampled_from([None, None, "STRING"])).map(
    lambda s: n.StringLiteral(s.value, s.wide, ("WSTRING" if s.wide else "STRING")
                              if s.type_name else None))
durations = st.builds(n.DurationLiteral, st.integers(-10**15, 10**15), st.sampled_from(["TIME", "LTIME"]))
dates = st.dates(datetime.date(1970, 1, 1), datetime.date(2200, 12, 31))
date_lits = st.builds(lambda d, t: n.DateLiteral(d.year, d.month, d.day, t), dates,
                      st.sampled_from(["DATE", "LDATE"]))
tods = st.builds(n.TimeOfDayLiteral, st.integers(0, 86_400 * 10**9 - 1), st.sampled_from(["TOD", "LTOD"]))
dts = st.builds(lambda d, v, t: n.DateTimeLiteral(d.year, d.month, d.day, v, t), dates,
                st.integers(0, 86_400 * 10**9 - 1), st.sampled_from(["DT", "LDT"]))
enum_lits = st.builds(n.EnumLiteral, names, names)


def _location(area: str, size: str, indices: list[int]) -> n.Location:
    return n.Location(f"%{area}{size}" + ".".join(map(str, indices)), area, size, tuple(indices))


_LOCATIONS = st.builds(_location, st.sampled_from("IQMKS"),
                       st.sampled_from(["", "X", "B", "W", "D", "L", "F"]),
                       st.lists(st.integers(0, 300), min_size=1, max_size=3))


def locations() -> st.SearchStrategy:
    return _LOCATIONS


literals = st.one_of(untyped_ints, typed_ints, untyped_reals, typed_reals, bools, strings,
                     durations, date_lits, tods, dts, enum_lits)


# ------------------------------------------------------------------------------ expressions
def variables(depth: int = 2) -> st.SearchStrategy:
    base = st.one_of(names.map(n.Name), locations())
    if depth <= 0:
        return base
    # never a Location under a postfix: the lexer reads %IX0.3 as one address, not a bit of %IX0
    inner = names.map(n.Name) if depth == 1 else variables(depth - 1).filter(
        lambda v: not isinstance(v, n.Location))
    return st.one_of(
        base,
        st.builds(n.Member, inner, names),
        st.builds(n.Index, inner, st.lists(expressions(0), min_size=1, max_size=2).map(tuple)),
        st.builds(n.Deref, inner),
        st.builds(n.BitAccess, inner, st.integers(0, 31)),
    )


def args(depth: int) -> st.SearchStrategy:
    return st.lists(st.one_of(
        st.builds(n.PositionalArg, expressions(depth)),
        st.builds(n.NamedArg, names, expressions(depth)),
        st.builds(n.OutputArg, names, variables(1), st.booleans()),
    ), max_size=3).map(tuple)


def expressions(depth: int = 3) -> st.SearchStrategy:
    leaf = st.one_of(literals, variables(0 if depth <= 0 else 1))
    if depth <= 0:
        return leaf
    sub = expressions(depth - 1)
    return st.one_of(
        leaf,
        st.builds(n.Binary, st.sampled_from(sorted(n.BINARY_OPERATORS)), sub, sub),
        st.builds(n.Unary, st.sampled_from(["-", "+", "NOT"]), sub),
        st.builds(n.Call, names, args(depth - 1)),
    )


# ------------------------------------------------------------------------------ statements
def statements(depth: int = 2) -> st.SearchStrategy:
    e = expressions(2)
    simple = st.one_of(
        st.builds(n.Assign, variables(1), e),
        st.builds(n.CallStmt, variables(1), args(1)),
        st.builds(n.Exit), st.builds(n.Continue), st.builds(n.Return), st.builds(n.Empty),
    )
    if depth <= 0:
        return simple
    body = st.lists(statements(depth - 1), max_size=3).map(tuple)
    label_value = st.one_of(st.builds(n.IntLiteral, st.integers(0, 1000)),
                            st.builds(n.IntLiteral, st.integers(0, 1000)).map(
                                lambda i: n.Unary("-", i)),
                            names.map(n.Name), enum_lits,
                            st.builds(n.IntLiteral, st.integers(-100, 100), st.just("INT")))
    label = st.one_of(label_value, st.builds(n.Range, label_value, label_value))
    return st.one_of(
        simple,
        st.builds(n.If, e, body, st.lists(st.builds(n.ElsIf, e, body), max_size=2).map(tuple),
                  st.none() | body),
        st.builds(n.Case, e, st.lists(st.builds(
            n.CaseBranch, st.lists(label, min_size=1, max_size=3).map(tuple), body),
            max_size=3).map(tuple), st.none() | body),
        st.builds(n.For, idents, e, e, st.none() | e, body),
        st.builds(n.While, e, body),
        st.builds(n.Repeat, body, e),
    )


# ------------------------------------------------------------------------------ types and declarations
def type_specs(depth: int = 1) -> st.SearchStrategy:
    small_int = st.builds(n.IntLiteral, st.integers(0, 99))
    rng = st.builds(n.Range, small_int, small_int)
    simple = st.one_of(
        names.map(n.NamedType),
        st.builds(n.StringType, st.booleans(), st.none() | small_int),
        st.builds(n.SubrangeType, names, rng),
        st.builds(n.EnumType, st.lists(st.builds(n.EnumMember, idents, st.none() | small_int),
                                       min_size=1, max_size=3).map(tuple), st.none() | names),
    )
    if depth <= 0:
        return simple
    return st.one_of(
        simple,
        st.builds(n.ArrayType, st.lists(rng, min_size=1, max_size=3).map(tuple), type_specs(depth - 1)),
        st.builds(n.RefType, type_specs(depth - 1)),
        st.builds(n.StructType, st.lists(var_decls(0), min_size=1, max_size=2).map(tuple)),
    )


def initializers(depth: int = 1) -> st.SearchStrategy:
    e = expressions(1)
    if depth <= 0:
        return e
    inner = initializers(depth - 1)
    item = st.one_of(st.builds(n.ArrayInitItem, inner, st.none()),
                     st.builds(n.ArrayInitItem, st.none() | inner,
                               st.builds(n.IntLiteral, st.integers(0, 50))))
    return st.one_of(
        e,
        st.builds(n.ArrayInit, st.lists(item, min_size=1, max_size=3).map(tuple)),
        st.builds(n.StructInit, st.lists(st.builds(n.FieldInit, names, inner),
                                         min_size=1, max_size=2).map(tuple)),
    )


_DECL_NAMES = st.lists(idents, max_size=3)
_LOCATION = locations()
_EDGE = st.sampled_from([None, None, "R_EDGE", "F_EDGE"])
_INIT = st.none() | initializers(1)
_TYPES: dict[int, st.SearchStrategy] = {}


@st.composite
def var_decls(draw: st.DrawFn, depth: int = 1) -> n.VarDecl:
    # strategies are built once: constructing them inside draw() dominated the run time
    if depth not in _TYPES:
        _TYPES[depth] = type_specs(depth)
    names_ = tuple(draw(_DECL_NAMES))
    location = draw(_LOCATION) if not names_ or draw(st.booleans()) else None
    edge = draw(_EDGE) if names_ else None
    return n.VarDecl(names_, draw(_TYPES[depth]), draw(_INIT), location, edge)


var_blocks = st.builds(n.VarBlock, st.sampled_from(n.VAR_KINDS),
                       st.lists(var_decls(), max_size=3).map(tuple),
                       st.lists(st.sampled_from(n.VAR_QUALIFIERS), max_size=2).map(tuple))


# ------------------------------------------------------------------------------ SFC and POUs
_QUALIFIER = st.none() | st.sampled_from(n.ACTION_QUALIFIERS)
_DURATION_ARG = durations | names.map(n.Name)
_INDICATORS = st.lists(names, max_size=2)
_STEPS = st.lists(idents, min_size=1, max_size=3).map(tuple)
_CONDITION = expressions(2)
_TRANSITION_BODY = st.lists(statements(0), max_size=2).map(tuple)
_PRIORITY = st.none() | expressions(0)


@st.composite
def action_assocs(draw: st.DrawFn) -> n.ActionAssoc:
    qualifier = draw(_QUALIFIER)
    duration = draw(_DURATION_ARG) if qualifier in n.TIMED_QUALIFIERS else None
    return n.ActionAssoc(draw(names), qualifier, duration, tuple(draw(_INDICATORS)))


@st.composite
def transitions(draw: st.DrawFn) -> n.Transition:
    use_body = draw(st.booleans())
    return n.Transition(draw(_STEPS), draw(_STEPS),
                        None if use_body else draw(_CONDITION),
                        draw(_TRANSITION_BODY) if use_body else (),
                        draw(st.none() | idents), draw(_PRIORITY))


sfc_elements = st.one_of(
    st.builds(n.Step, idents, st.lists(action_assocs(), max_size=3).map(tuple), st.booleans()),
    transitions(),
    st.builds(n.Action, idents, st.lists(statements(1), max_size=2).map(tuple)),
)
sfcs = st.none() | st.lists(sfc_elements, min_size=1, max_size=4).map(lambda e: n.Sfc(tuple(e)))
bodies = st.lists(statements(2), max_size=4).map(tuple)
blocks = st.lists(var_blocks, max_size=2).map(tuple)

pous = st.one_of(
    st.builds(n.Function, idents, st.none() | type_specs(0), blocks, bodies),
    st.builds(n.FunctionBlock, idents, blocks, bodies, sfcs),
    st.builds(n.Program, idents, blocks, bodies, sfcs),
)

tasks = st.builds(n.TaskInit, idents, st.none() | durations, st.none() | names.map(n.Name),
                  st.none() | st.builds(n.IntLiteral, st.integers(0, 9)))
program_configs = st.builds(n.ProgramConfig, idents, names, st.none() | names,
                            st.sampled_from([None, "RETAIN", "NON_RETAIN"]), args(1))
resources = st.builds(n.Resource, idents, names, blocks,
                      st.lists(tasks, max_size=2).map(tuple),
                      st.lists(program_configs, max_size=2).map(tuple))
single_resource = st.builds(n.Resource, st.none(), st.none(), st.just(()),
                            st.lists(tasks, max_size=2).map(tuple),
                            st.lists(program_configs, max_size=2).map(tuple))
configurations = st.builds(
    n.Configuration, idents, blocks,
    single_resource.map(lambda r: (r,)) | st.lists(resources, min_size=1, max_size=2).map(tuple))
type_blocks = st.builds(n.TypeBlock, st.lists(
    st.builds(n.TypeDecl, idents, type_specs(1), st.none() | initializers(1)),
    min_size=1, max_size=3).map(tuple))

units = st.builds(n.CompilationUnit, st.lists(
    st.one_of(pous, type_blocks, configurations, var_blocks), max_size=3).map(tuple))
