"""Typing of literals: untyped literals stay :class:`~.types.LiteralT` until the context
types them; typed ones (``INT#5``, ``T#2s``, dates) are checked and folded here."""

from __future__ import annotations

import datetime
from typing import TYPE_CHECKING, Any

from stvm.diagnostics import codes
from stvm.semantics import constants as c
from stvm.semantics import types as t
from stvm.semantics.model import EnumValueSymbol
from stvm.syntax import nodes as n

_EPOCH = datetime.date(1970, 1, 1)
_DAY_NS = 86_400 * 10**9

if TYPE_CHECKING:
    from stvm.semantics.exprs import Scope
    from stvm.semantics.resolve import Resolver


class LiteralMixin:
    """Literal typing for :class:`~stvm.semantics.resolve.Resolver`."""

    def _typed_literal(self: Resolver, e: Any, value: Any, family: str) -> t.Type:
        if e.type_name is None:
            self.prog.constant[id(e)] = value
            return t.LiteralT(family, value)
        typ = self.named_type(e.type_name, e.span)
        base = t.base_of(typ)
        if isinstance(typ, t.ErrorT):
            return typ
        lit = t.LiteralT(family, value)
        if not t.literal_fits(lit, base):
            rng = base.range if isinstance(base, t.Elementary) else None
            self.report(codes.CONSTANT_OUT_OF_RANGE, e.span,
                        f"{value} is not a value of {typ}"
                        + (f" ({rng[0]}..{rng[1]})" if rng else ""))
            return typ
        self.prog.constant[id(e)] = c.fit(value, base)
        return typ

    def _e_IntLiteral(self: Resolver, e: n.IntLiteral, sc: Scope) -> t.Type:
        return self._typed_literal(e, e.value, "INT")

    def _e_RealLiteral(self: Resolver, e: n.RealLiteral, sc: Scope) -> t.Type:
        return self._typed_literal(e, e.value, "REAL")

    def _e_BoolLiteral(self: Resolver, e: n.BoolLiteral, sc: Scope) -> t.Type:
        self.prog.constant[id(e)] = bool(e.value)
        return t.BOOL

    def _e_StringLiteral(self: Resolver, e: n.StringLiteral, sc: Scope) -> t.Type:
        self.prog.constant[id(e)] = e.value
        return t.StringT(e.wide, max(1, len(e.value)))

    def _e_DurationLiteral(self: Resolver, e: n.DurationLiteral, sc: Scope) -> t.Type:
        self.prog.constant[id(e)] = e.value
        return t.LTIME if e.type_name.upper() == "LTIME" else t.TIME

    def _date_ns(self: Resolver, e: Any) -> int | None:
        try:
            return (datetime.date(e.year, e.month, e.day) - _EPOCH).days * _DAY_NS
        except ValueError:
            self.report(codes.CONSTANT_OUT_OF_RANGE, e.span,
                        f"{e.year:04}-{e.month:02}-{e.day:02} is not a date")
            return None

    def _e_DateLiteral(self: Resolver, e: n.DateLiteral, sc: Scope) -> t.Type:
        v = self._date_ns(e)
        if v is not None:
            self.prog.constant[id(e)] = v
        return t.elementary(e.type_name) or t.DATE

    def _e_TimeOfDayLiteral(self: Resolver, e: n.TimeOfDayLiteral, sc: Scope) -> t.Type:
        if not 0 <= e.value < _DAY_NS:
            self.report(codes.CONSTANT_OUT_OF_RANGE, e.span, "a time of day must be < 24:00")
        self.prog.constant[id(e)] = e.value
        return t.elementary(e.type_name) or t.TOD

    def _e_DateTimeLiteral(self: Resolver, e: n.DateTimeLiteral, sc: Scope) -> t.Type:
        v = self._date_ns(e)
        if v is not None:
            self.prog.constant[id(e)] = v + e.time_of_day
        return t.elementary(e.type_name) or t.DT

    def _e_EnumLiteral(self: Resolver, e: n.EnumLiteral, sc: Scope) -> t.Type:
        typ = self.named_type(e.type_name, e.span)
        if isinstance(typ, t.ErrorT):
            return typ
        if not isinstance(typ, t.EnumT):
            self.report(codes.TYPE_MISMATCH, e.span, f"'{e.type_name}' is not an enumeration")
            return t.ERROR
        value = typ.value_of(e.value)
        if value is None:
            from stvm.semantics.resolve import did_you_mean
            self.report(codes.NO_SUCH_MEMBER, e.span,
                        f"enumeration {typ.name} has no value '{e.value}'",
                        hint=did_you_mean(e.value, [m for m, _ in typ.members]))
            return t.ERROR
        name = next(m for m, _ in typ.members if m.upper() == e.value.upper())
        self.prog.symbol[id(e)] = EnumValueSymbol(typ, name, value)
        self.prog.constant[id(e)] = value
        return typ
