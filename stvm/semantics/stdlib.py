"""The interfaces of the standard functions and function blocks, as the checker sees them.

The checker needs every standard name with its parameters and generic types, so that calls are
checked even before (or without) the runtime's library. This module holds the IEC 61131-3
interfaces as data (:class:`~stvm.semantics.model.StdFunction`); conversions ``X_TO_Y`` and
``TRUNC``-like families are synthesised by :func:`lookup`.

Generic parameters follow the standard's convention: within one signature, all parameters
(and the result) written with the same generic family take one concrete type, the common type
of the arguments (``LIMIT(MN, IN, MX)`` with INT, DINT, INT binds ANY_ELEMENTARY to DINT).
"""

from __future__ import annotations

from stvm.semantics import types as t
from stvm.semantics.model import Param, StdFunction


def _f(name: str, params: str, returns: str, extensible: bool = False) -> StdFunction:
    ps = tuple(_param(*p.split(":")) for p in params.split()) if params else ()
    return StdFunction(name, "FUNCTION", ps, returns, extensible,
                       returns_binds=returns if returns in t.GENERIC_FAMILIES else None)


def _param(name: str, typ: str, direction: str = "IN") -> Param:
    """In this fallback table, generic parameters of one family share one type variable."""
    return Param(name, typ, direction, typ if typ in t.GENERIC_FAMILIES else None)


def _fb(name: str, inputs: str, outputs: str) -> StdFunction:
    ps = tuple(_param(*p.split(":"), "IN") for p in inputs.split())
    ps += tuple(_param(*p.split(":"), "OUT") for p in outputs.split())
    return StdFunction(name, "FUNCTION_BLOCK", ps, None)


_FUNCTIONS: list[StdFunction] = [
    # numeric (table 22)
    _f("ABS", "IN:ANY_NUM", "ANY_NUM"),
    *[_f(n, "IN:ANY_REAL", "ANY_REAL") for n in
      ("SQRT", "LN", "LOG", "EXP", "SIN", "COS", "TAN", "ASIN", "ACOS", "ATAN")],
    _f("ATAN2", "Y:ANY_REAL X:ANY_REAL", "ANY_REAL"),  # an extension (Twido, CODESYS)
    # arithmetic (table 23)
    _f("ADD", "IN1:ANY_MAGNITUDE IN2:ANY_MAGNITUDE", "ANY_MAGNITUDE", True),
    _f("MUL", "IN1:ANY_MAGNITUDE IN2:ANY_MAGNITUDE", "ANY_MAGNITUDE", True),
    _f("SUB", "IN1:ANY_MAGNITUDE IN2:ANY_MAGNITUDE", "ANY_MAGNITUDE"),
    _f("DIV", "IN1:ANY_MAGNITUDE IN2:ANY_MAGNITUDE", "ANY_MAGNITUDE"),
    _f("MOD", "IN1:ANY_INT IN2:ANY_INT", "ANY_INT"),
    _f("EXPT", "IN1:ANY_REAL IN2:ANY_NUM", "ANY_REAL"),
    _f("MOVE", "IN:ANY", "ANY"),
    # bit shift and bitwise (tables 24, 25)
    *[_f(n, "IN:ANY_BIT N:ANY_INT", "ANY_BIT") for n in ("SHL", "SHR", "ROL", "ROR")],
    *[_f(n, "IN1:ANY_BIT IN2:ANY_BIT", "ANY_BIT", True) for n in ("AND", "OR", "XOR")],
    _f("NOT", "IN:ANY_BIT", "ANY_BIT"),
    # selection (table 26)
    _f("SEL", "G:BOOL IN0:ANY IN1:ANY", "ANY"),
    _f("MAX", "IN1:ANY_ELEMENTARY IN2:ANY_ELEMENTARY", "ANY_ELEMENTARY", True),
    _f("MIN", "IN1:ANY_ELEMENTARY IN2:ANY_ELEMENTARY", "ANY_ELEMENTARY", True),
    _f("LIMIT", "MN:ANY_ELEMENTARY IN:ANY_ELEMENTARY MX:ANY_ELEMENTARY", "ANY_ELEMENTARY"),
    _f("MUX", "K:ANY_INT IN0:ANY IN1:ANY", "ANY", True),
    # comparison (table 27)
    *[_f(n, "IN1:ANY_ELEMENTARY IN2:ANY_ELEMENTARY", "BOOL", True)
      for n in ("GT", "GE", "EQ", "LE", "LT")],
    _f("NE", "IN1:ANY_ELEMENTARY IN2:ANY_ELEMENTARY", "BOOL"),
    # strings (table 29)
    _f("LEN", "IN:ANY_STRING", "INT"),
    _f("LEFT", "IN:ANY_STRING L:ANY_INT", "ANY_STRING"),
    _f("RIGHT", "IN:ANY_STRING L:ANY_INT", "ANY_STRING"),
    _f("MID", "IN:ANY_STRING L:ANY_INT P:ANY_INT", "ANY_STRING"),
    _f("CONCAT", "IN1:ANY_STRING IN2:ANY_STRING", "ANY_STRING", True),
    _f("INSERT", "IN1:ANY_STRING IN2:ANY_STRING P:ANY_INT", "ANY_STRING"),
    _f("DELETE", "IN:ANY_STRING L:ANY_INT P:ANY_INT", "ANY_STRING"),
    _f("REPLACE", "IN1:ANY_STRING IN2:ANY_STRING L:ANY_INT P:ANY_INT", "ANY_STRING"),
    _f("FIND", "IN1:ANY_STRING IN2:ANY_STRING", "INT"),
    # time (table 30)
    _f("ADD_TIME", "IN1:TIME IN2:TIME", "TIME"),
    _f("SUB_TIME", "IN1:TIME IN2:TIME", "TIME"),
    _f("MUL_TIME", "IN1:TIME IN2:ANY_NUM", "TIME"),
    _f("DIV_TIME", "IN1:TIME IN2:ANY_NUM", "TIME"),
    _f("ADD_TOD_TIME", "IN1:TOD IN2:TIME", "TOD"),
    _f("ADD_DT_TIME", "IN1:DT IN2:TIME", "DT"),
    _f("SUB_TOD_TIME", "IN1:TOD IN2:TIME", "TOD"),
    _f("SUB_DT_TIME", "IN1:DT IN2:TIME", "DT"),
    _f("SUB_DATE_DATE", "IN1:DATE IN2:DATE", "TIME"),
    _f("SUB_TOD_TOD", "IN1:TOD IN2:TOD", "TIME"),
    _f("SUB_DT_DT", "IN1:DT IN2:DT", "TIME"),
    _f("CONCAT_DATE_TOD", "IN1:DATE IN2:TOD", "DT"),
    # conversions with a generic side (table 22 / 2.5.1.5.1)
    _f("TRUNC", "IN:ANY_REAL", "DINT"),
]

_FBS: list[StdFunction] = [
    _fb("SR", "S1:BOOL R:BOOL", "Q1:BOOL"),
    _fb("RS", "S:BOOL R1:BOOL", "Q1:BOOL"),
    _fb("R_TRIG", "CLK:BOOL", "Q:BOOL"),
    _fb("F_TRIG", "CLK:BOOL", "Q:BOOL"),
    _fb("CTU", "CU:BOOL R:BOOL PV:INT", "Q:BOOL CV:INT"),
    _fb("CTD", "CD:BOOL LD:BOOL PV:INT", "Q:BOOL CV:INT"),
    _fb("CTUD", "CU:BOOL CD:BOOL R:BOOL LD:BOOL PV:INT", "QU:BOOL QD:BOOL CV:INT"),
    _fb("TP", "IN:BOOL PT:TIME", "Q:BOOL ET:TIME"),
    _fb("TON", "IN:BOOL PT:TIME", "Q:BOOL ET:TIME"),
    _fb("TOF", "IN:BOOL PT:TIME", "Q:BOOL ET:TIME"),
]

FUNCTIONS: dict[str, StdFunction] = {f.name: f for f in _FUNCTIONS}
FUNCTION_BLOCKS: dict[str, StdFunction] = {f.name: f for f in _FBS}

_CONVERTIBLE = {name for name, e in t.ELEMENTARY.items()
                if e.is_numeric or e.is_bitstring or e.is_duration or e.is_date}


def _conversion(name: str) -> StdFunction | None:
    if "_TO_" not in name:
        return None
    src, _, dst = name.partition("_TO_")
    src_t, dst_t = t.elementary(src), t.elementary(dst)
    strings = {"STRING", "WSTRING"}
    if src in strings and dst_t is not None:
        return StdFunction(name, "FUNCTION", (Param("IN", "ANY_STRING"),), dst_t.name,
                           conversion=True)
    if src_t is None:
        return None
    if dst in strings:
        return StdFunction(name, "FUNCTION", (Param("IN", src_t.name),), dst, conversion=True)
    if dst_t is None or src_t.name not in _CONVERTIBLE or dst_t.name not in _CONVERTIBLE:
        return None
    if (src_t.is_date or dst_t.is_date) and not (src_t.is_date and dst_t.is_date):
        return None
    return StdFunction(name, "FUNCTION", (Param("IN", src_t.name),), dst_t.name,
                       conversion=True)


def _from_library(up: str) -> StdFunction | None:
    """The interface from the library's own table (``stvm.stdlib.signatures``), converted."""
    try:
        from stvm.stdlib import signatures as lib
    except ImportError:  # pragma: no cover - the table ships with stvm
        return None
    fb = lib.function_block(up)
    if fb is not None:
        ps = tuple(Param(p.name, p.type, "IN") for p in fb.inputs)
        ps += tuple(Param(p.name, p.type, "OUT") for p in fb.outputs)
        return StdFunction(fb.name, "FUNCTION_BLOCK", ps, None)
    fn = lib.function(up)
    if fn is None:
        return None
    sigs = []
    for sig in fn.signatures:
        ps = tuple(Param(p.name, p.type, "IN", p.binds) for p in sig.inputs)
        ps += tuple(Param(p.name, p.type, "OUT", p.binds) for p in sig.outputs)
        res = sig.result
        sigs.append(StdFunction(fn.name, "FUNCTION", ps, res.type if res else None,
                                sig.extensible, fn.family == "conversion",
                                returns_binds=res.binds if res else None))
    return StdFunction(**{**{f: getattr(sigs[0], f) for f in sigs[0].__slots__},
                          "overloads": tuple(sigs[1:])})


_CACHE: dict[str, StdFunction | None] = {}


def lookup(name: str) -> StdFunction | None:
    """The standard function or FB called ``name`` (any case), or None.

    The library's table (``stvm.stdlib.signatures``) is the source of truth; the table above
    answers for names it does not know."""
    up = name.upper()
    if up in _CACHE:
        return _CACHE[up]
    found = _from_library(up) or _lookup_fallback(up)
    _CACHE[up] = found
    return found


def _lookup_fallback(up: str) -> StdFunction | None:
    found = FUNCTIONS.get(up) or FUNCTION_BLOCKS.get(up)
    if found is not None:
        return found
    if up.startswith("TRUNC_"):  # TRUNC_INT, TRUNC_DINT... (edition 3 typed forms)
        dst = t.elementary(up[6:])
        if dst is not None and dst.is_integer:
            return StdFunction(up, "FUNCTION", (Param("IN", "ANY_REAL"),), dst.name)
    return _conversion(up)


def all_names() -> list[str]:
    """Names for "did you mean" hints (conversions are left out: there are too many)."""
    names = {*FUNCTIONS, *FUNCTION_BLOCKS}
    try:
        from stvm.stdlib import signatures as lib
        names |= {n for n, f in lib.FUNCTIONS.items() if f.family != "conversion"}
        names |= set(lib.FUNCTION_BLOCKS)
    except ImportError:  # pragma: no cover
        pass
    return sorted(names)


def fb_names() -> list[str]:
    try:
        from stvm.stdlib import signatures as lib
        return sorted({*FUNCTION_BLOCKS, *lib.FUNCTION_BLOCKS})
    except ImportError:  # pragma: no cover
        return list(FUNCTION_BLOCKS)
