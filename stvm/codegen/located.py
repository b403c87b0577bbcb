"""Source text for reading and writing located variables straight in the memory image.

Generated code binds each store of :class:`stvm.runtime.memory.MemoryImage` to a module global
of the POU's namespace (``_words``, ``_mbits``, ``_iwords``...), so ``x AT %MW10 : INT`` reads as
``((_words[10] ^ 32768) - 32768)``: one list index and two integer operations, no call. A
REAL at ``%MF130`` packs its two words (low word first) with a precompiled ``struct``.

Nothing here is cached between statements: overlapping addresses (``%MF203`` and ``%MF204``
share ``%MW204``) must see each other's writes at once.
"""

from __future__ import annotations

from stvm.codegen.values import base, int_width, is_bool
from stvm.runtime.memory import Address
from stvm.semantics import types as t


def store_name(a: Address) -> str:
    return f"_{a.store}"


def read(a: Address, ty: t.Type) -> str:
    """A Python expression with the value of ``ty`` held at ``a``."""
    s, o = store_name(a), a.offset
    b = base(ty)
    if a.store in ("mbits", "sbits", "ibits", "qbits"):
        return f"({s}[{o}] != 0)"
    if a.width < 16:  # bit or byte inside a word (iec profile)
        if is_bool(b) or a.width == 1:
            return f"(({s}[{o}] >> {a.bit} & 1) != 0)"
        raw = f"({s}[{o}] >> {a.bit} & {(1 << a.width) - 1})"
        return _signed(raw, a.width) if _signed_type(b) else raw
    if is_bool(b):
        return f"({s}[{o}] != 0)"
    if b == t.REAL and a.width == 32:
        return f"_hh_f(_hh_p({s}[{o}], {s}[{o + 1}]))[0]"
    if b == t.LREAL and a.width == 64:
        return f"_h4_d(_h4_p({s}[{o}], {s}[{o + 1}], {s}[{o + 2}], {s}[{o + 3}]))[0]"
    if a.width == 16:
        raw = f"{s}[{o}]"
    elif a.width == 32:
        raw = f"({s}[{o}] | {s}[{o + 1}] << 16)"
    else:
        raw = f"({s}[{o}] | {s}[{o + 1}] << 16 | {s}[{o + 2}] << 32 | {s}[{o + 3}] << 48)"
    return _signed(raw, a.width) if _signed_type(b) else raw


def write(a: Address, ty: t.Type, value: str, temp: str) -> list[str]:
    """Python statements storing ``value`` (exact for ``ty``) at ``a``; ``temp`` is a free local."""
    s, o = store_name(a), a.offset
    b = base(ty)
    if a.store in ("mbits", "sbits", "ibits", "qbits"):
        return [f"{s}[{o}] = {value}"]
    if a.width < 16:
        mask = ((1 << a.width) - 1) << a.bit
        return [f"{s}[{o}] = {s}[{o}] & {0xFFFF ^ mask} | "
                f"(({value}) & {(1 << a.width) - 1}) << {a.bit}"]
    if is_bool(b):
        return [f"{s}[{o}] = 1 if {value} else 0"]
    if b == t.REAL and a.width == 32:
        return [f"{s}[{o}], {s}[{o + 1}] = _f_hh(_f_p({value}))"]
    if b == t.LREAL and a.width == 64:
        return [f"{s}[{o}:{o + 4}] = _d_h4(_d_p({value}))"]
    if a.width == 16:
        return [f"{s}[{o}] = ({value}) & 65535"]
    n = a.width // 16
    lines = [f"{temp} = {value}"]
    lines += [f"{s}[{o + k}] = {temp} >> {16 * k} & 65535" if k else f"{s}[{o}] = {temp} & 65535"
              for k in range(n)]
    return lines


def _signed_type(b: t.Type) -> bool:
    w = int_width(b)
    return bool(w and w[1]) or (isinstance(b, t.EnumT))


def _signed(raw: str, width: int) -> str:
    half = 1 << (width - 1)
    return f"(({raw} ^ {half}) - {half})"
