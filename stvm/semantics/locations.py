"""Located variables and direct addresses: resolve against the memory profile, check the type.

The geometry belongs to ``stvm.runtime.memory`` (light to import); this module only asks it
for an :class:`~stvm.runtime.memory.Address` and decides which declared types fit the size.
"""

from __future__ import annotations

from stvm.diagnostics import codes
from stvm.diagnostics.diagnostic import Diagnostic
from stvm.runtime.memory import Address, AddressError, get_profile
from stvm.semantics import types as t
from stvm.syntax import nodes as n

#: Which declared types a located address of each size holds.
FITS: dict[str, frozenset[str]] = {
    "bit": frozenset({"BOOL"}),
    "byte": frozenset({"BYTE", "SINT", "USINT"}),
    "word": frozenset({"WORD", "INT", "UINT"}),
    "dword": frozenset({"DWORD", "DINT", "UDINT", "REAL"}),
    "real": frozenset({"REAL"}),
    "lword": frozenset({"LWORD", "LINT", "ULINT", "LREAL"}),
}

_NATURAL = {
    "twido": {"bit": t.BOOL, "byte": t.BYTE, "word": t.INT, "dword": t.DINT, "real": t.REAL,
              "lword": t.LINT},
    "iec": {"bit": t.BOOL, "byte": t.BYTE, "word": t.WORD, "dword": t.DWORD, "real": t.REAL,
            "lword": t.LWORD},
}


def resolve(loc: n.Location, profile: str, diags: list[Diagnostic]) -> Address | None:
    """The Address of ``loc`` in ``profile``, or None after reporting S2010."""
    try:
        return get_profile(profile).resolve_location(loc)
    except AddressError as exc:
        diags.append(Diagnostic(codes.INVALID_ADDRESS, loc.span, exc.message, hint=exc.hint))
        return None


def natural_type(address: Address, profile: str) -> t.Elementary:
    """The type of a direct address used in an expression (``%MW10`` is INT on a Twido, where
    words are signed, and WORD in the iec profile)."""
    return _NATURAL.get(profile, _NATURAL["iec"]).get(address.kind, t.WORD)


def check_fit(decl_type: t.Type, address: Address, loc: n.Location,
              diags: list[Diagnostic]) -> None:
    """Report S2009 when ``decl_type`` does not fit the size of ``address``."""
    typ = t.base_of(decl_type)
    if isinstance(typ, t.EnumT):
        typ = typ.base or t.INT
    allowed = FITS.get(address.kind, frozenset())
    if isinstance(typ, t.ErrorT):
        return
    if isinstance(typ, t.Elementary) and typ.name in allowed:
        return
    diags.append(Diagnostic(
        codes.LOCATION_TYPE_MISMATCH, loc.span,
        f"{loc.text} is a {address.width}-bit {address.kind} location and cannot hold {typ}",
        hint=f"declare it as one of {', '.join(sorted(allowed))}"))
