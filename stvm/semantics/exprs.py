"""Typing of expressions: names, literals, operators, members, indexing.

Bidirectional in the small: an expression is first typed on its own (:meth:`ExprMixin.expr`);
untyped literals come back as :class:`~.types.LiteralT` and take their type from the context
when the caller :meth:`~ExprMixin.conform`-s them to an expected type, or the default
(DINT/LREAL) when the value is used with no context (:meth:`~ExprMixin.value`). Operands of
different widths meet at their common type (INT + DINT is DINT; the INT side is recorded in
``coerce``). Constants are folded on the way (``constant`` table).
"""

from __future__ import annotations

import datetime
from typing import TYPE_CHECKING, Any

from stvm.diagnostics import codes
from stvm.semantics import constants as c
from stvm.semantics import locations
from stvm.semantics import types as t
from stvm.semantics.model import (
    ActionSymbol,
    EnumValueSymbol,
    FieldSymbol,
    LocatedSymbol,
    ParamSymbol,
    PouInfo,
    StepFlagSymbol,
    StepSymbol,
    Symbol,
    TransitionSymbol,
    VarSymbol,
)
from stvm.syntax import nodes as n

if TYPE_CHECKING:
    from stvm.semantics.resolve import Resolver

NC = c.NOT_CONSTANT
_CMP = frozenset({"=", "<>", "<", ">", "<=", ">="})
_ARITH = frozenset({"+", "-", "*", "/", "MOD", "**"})
_LOGIC = frozenset({"AND", "OR", "XOR"})
_EPOCH = datetime.date(1970, 1, 1)
_DAY_NS = 86_400 * 10**9


#: expressions whose type may depend on the context (``expr``'s ``hint``)
HINTED = frozenset({n.Call, n.Unary, n.Binary})


def hint_of(typ: t.Type | None) -> t.Type | None:
    """The context hint a type gives its operands and arguments: elementary types only."""
    b = t.base_of(typ) if typ is not None else None
    return b if isinstance(b, t.Elementary) else None


class Scope:
    """Names visible in one POU (or the global scope when ``pou`` is None).

    Lookup order: the POU's variables, the FUNCTION's result, the chart's steps, actions and
    ``extra`` (a transition's own name), top-level globals, then unqualified enum values.
    Configuration globals are visible only through VAR_EXTERNAL, as the standard requires.
    """

    __slots__ = ("r", "pou", "extra", "loop_vars")

    def __init__(self, r: Resolver, pou: PouInfo | None,
                 extra: dict[str, Symbol] | None = None) -> None:
        self.r = r
        self.pou = pou
        self.extra = extra or {}
        self.loop_vars: list[VarSymbol] = []

    def lookup(self, name: str) -> Symbol | None:
        key = name.upper()
        pou = self.pou
        if pou is not None:
            v = pou.variables.get(key)
            if v is not None:
                return v
            if pou.result is not None and key == pou.key:
                return pou.result
            if key in self.extra:
                return self.extra[key]
            if pou.sfc is not None:
                s = pou.sfc.steps.get(key)
                if s is not None:
                    return s
                a = pou.sfc.actions.get(key)
                if a is not None:
                    return a
        g = self.r.tables.top_globals.get(key)
        if g is not None:
            return g
        ev = self.r.enum_values.get(key)
        if ev:
            return ev[0] if len(ev) == 1 else ev  # type: ignore[return-value]
        return None

    def names(self) -> list[str]:
        out: list[str] = []
        if self.pou is not None:
            out += [v.name for v in self.pou.variables.values()]
            if self.pou.sfc is not None:
                out += [s.name for s in self.pou.sfc.steps.values()]
        out += [v.name for v in self.r.tables.top_globals.values()]
        out += [ev[0].name for ev in self.r.enum_values.values()]
        return out


class ExprMixin:
    """Expression typing for :class:`~stvm.semantics.resolve.Resolver`."""

    # ------------------------------------------------------------------ entry points
    def expr(self: Resolver, e: n.Expr, sc: Scope, hint: t.Type | None = None) -> t.Type:
        """Type ``e`` on its own; may return LiteralT (the caller settles it).

        ``hint`` is the type the context expects, when it has one: a generic standard call
        whose type variable only literals bind takes it (``i := MAX(1, 2)`` is INT), and
        operators pass it on to their operands. Nothing else looks at it."""
        method = getattr(self, "_e_" + type(e).__name__, None)
        if method is None:
            self.report(codes.NOT_A_VALUE, e.span, "this is not an expression")
            typ: t.Type = t.ERROR
        elif hint is not None and type(e) in HINTED:
            typ = method(e, sc, hint)
        else:
            typ = method(e, sc)
        self.prog.expr_type[id(e)] = typ
        return typ

    def value(self: Resolver, e: n.Expr, sc: Scope) -> t.Type:
        """Type ``e`` where no context gives a type: literals take their default type."""
        typ = self.expr(e, sc)
        if isinstance(typ, t.LiteralT):
            typ = t.default_literal_type(typ)
            self.settle(e, typ)
        return typ

    def use(self: Resolver, e: n.Expr, sc: Scope, expected: t.Type, what: str,
            code: Any = None) -> t.Type:
        """Type ``e`` where a value of ``expected`` is needed (assignment, parameter...)."""
        return self.conform(e, self.expr(e, sc, hint_of(expected)), expected, what, code)

    def conform(self: Resolver, e: n.Expr, actual: t.Type, expected: t.Type, what: str,
                code: Any = None) -> t.Type:
        """Check that ``actual`` (the type of ``e``) may be used as ``expected``; settle
        literals, record widening in ``coerce``, report S2004 (or ``code``) otherwise."""
        if isinstance(expected, t.ErrorT) or isinstance(actual, t.ErrorT):
            if isinstance(actual, t.LiteralT):
                self.settle(e, t.default_literal_type(actual))
            return expected
        target = t.base_of(expected)
        if isinstance(target, t.EnumT) and isinstance(actual, t.LiteralT):
            actual = self._settled(e, actual)  # an integer is not an enum value
        if isinstance(actual, t.LiteralT):
            if t.literal_fits(actual, target):
                self.settle(e, target)  # type: ignore[arg-type]
                self._check_subrange(e, expected)
                return expected
            concrete = t.default_literal_type(actual)
            self.settle(e, concrete)
            if isinstance(target, t.Elementary) and actual.family == "INT" and (
                    target.is_integer or target.is_bitstring):
                rng = target.range
                self.report(codes.CONSTANT_OUT_OF_RANGE, e.span,
                            f"constant {actual.value} does not fit {target}"
                            + (f" ({rng[0]}..{rng[1]})" if rng else ""),
                            hint="use a wider type")
                return expected
            actual = concrete
        if actual == expected or (t.base_of(actual) == target and not
                                  isinstance(expected, t.SubrangeT)):
            return expected
        if t.can_widen(actual, expected):
            src = t.base_of(actual)
            if isinstance(src, t.Elementary) and isinstance(target, t.Elementary) \
                    and src != target:
                self.prog.coerce[id(e)] = target
            self._check_subrange(e, expected)
            return expected
        conv = t.conversion_name(actual, expected)
        self.report(code or codes.TYPE_MISMATCH, e.span,
                    f"{what}: expected {expected}, found {actual}",
                    hint=f"use {conv}(...) to convert" if conv else None)
        return expected

    def _check_subrange(self: Resolver, e: n.Expr, expected: t.Type) -> None:
        if isinstance(expected, t.SubrangeT):
            v = self.prog.constant.get(id(e), NC)
            if isinstance(v, int) and not expected.low <= v <= expected.high:
                self.report(codes.CONSTANT_OUT_OF_RANGE, e.span,
                            f"constant {v} is outside {expected}")

    def settle(self: Resolver, e: n.Expr, typ: t.Type) -> None:
        """Give the untyped literal expression ``e`` (and its literal operands) type ``typ``,
        re-folding its constant with the semantics of ``typ`` (``5/2`` as REAL is 2.5)."""
        if not isinstance(self.prog.expr_type.get(id(e)), t.LiteralT):
            return
        self.prog.expr_type[id(e)] = typ
        if isinstance(e, n.Unary):
            self.settle(e.operand, typ)
            a = self.prog.constant.get(id(e.operand), NC)
            v = NC if a is NC else c.fold_unary(e.op, a, typ)
        elif isinstance(e, n.Binary):
            self.settle(e.left, typ)
            self.settle(e.right, typ)
            a = self.prog.constant.get(id(e.left), NC)
            b = self.prog.constant.get(id(e.right), NC)
            v = NC if a is NC or b is NC else c.fold_binary(e.op, a, b, typ, typ)
        else:
            v = self.prog.constant.get(id(e), NC)
            v = NC if v is NC else c.fit(v, typ)
        if v is NC:
            self.prog.constant.pop(id(e), None)
        else:
            self.prog.constant[id(e)] = v

    def condition(self: Resolver, e: n.Expr, sc: Scope) -> None:
        """A condition must be BOOL (S4026)."""
        self.use(e, sc, t.BOOL, "condition", codes.CONDITION_NOT_BOOL)

    # ------------------------------------------------------------------ literals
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

    # ------------------------------------------------------------------ names
    def _e_Name(self: Resolver, e: n.Name, sc: Scope) -> t.Type:
        sym = sc.lookup(e.name)
        if isinstance(sym, list):
            self.report(codes.AMBIGUOUS_ENUM_VALUE, e.span,
                        f"'{e.name}' is a value of several enumerations: "
                        + ", ".join(str(s.type) for s in sym),
                        hint=f"qualify it, e.g. {sym[0].type}#{e.name}")
            return t.ERROR
        if sym is None:
            return self._undeclared(e, sc)
        self.prog.symbol[id(e)] = sym
        if isinstance(sym, VarSymbol):
            typ = self.var_type(sym)
            if sym.constant:
                v = self.const_of(sym)
                if v is not NC:
                    self.prog.constant[id(e)] = v
            return typ
        if isinstance(sym, EnumValueSymbol):
            self.prog.constant[id(e)] = sym.value
            return sym.type
        if isinstance(sym, (StepSymbol, TransitionSymbol)):
            return t.BOOL
        if isinstance(sym, ActionSymbol):
            del self.prog.symbol[id(e)]
            self.report(codes.NOT_A_VALUE, e.span, f"'{e.name}' is an action, not a value")
        return t.ERROR

    def const_of(self: Resolver, sym: VarSymbol) -> Any:
        """The folded value of a CONSTANT variable, or NOT_CONSTANT."""
        target = sym.external_of or sym
        self.var_type(target)
        init = target.initial
        if target.node is None or target.node.init is None:
            return NC
        if isinstance(init, (bool, int, float, str)):
            return init
        return NC

    def _undeclared(self: Resolver, e: n.Name, sc: Scope) -> t.Type:
        from stvm.semantics.resolve import did_you_mean
        key = e.name.upper()
        if key in self.tables.pous or key in self.tables.type_decls:
            self.report(codes.NOT_A_VALUE, e.span,
                        f"'{e.name}' is a POU or type, not a value")
            return t.ERROR
        hint = did_you_mean(e.name, sc.names())
        if key in self.tables.all_globals:
            hint = f"declare it in VAR_EXTERNAL to use the global '{e.name}'"
        self.report(codes.UNDECLARED_NAME, e.span, f"undeclared name '{e.name}'", hint=hint)
        return t.ERROR

    def _e_Location(self: Resolver, e: n.Location, sc: Scope) -> t.Type:
        addr = locations.resolve(e, self.options.profile, self.diags)
        if addr is None:
            return t.ERROR
        typ = locations.natural_type(addr, self.options.profile)
        self.prog.symbol[id(e)] = LocatedSymbol(e, typ, addr)
        return typ

    # ------------------------------------------------------------------ structured access
    def _e_Member(self: Resolver, e: n.Member, sc: Scope) -> t.Type:
        from stvm.semantics.resolve import did_you_mean
        if isinstance(e.base, n.Name):
            sym = sc.lookup(e.base.name)
            if isinstance(sym, StepSymbol):
                self.prog.symbol[id(e.base)] = sym
                self.prog.expr_type[id(e.base)] = t.BOOL
                flag = e.member.upper()
                if flag in ("X", "T"):
                    self.prog.symbol[id(e)] = StepFlagSymbol(sym, flag)
                    return t.BOOL if flag == "X" else t.TIME
                self.report(codes.NO_SUCH_MEMBER, e.span,
                            f"a step has only .X and .T, not .{e.member}")
                return t.ERROR
            key = e.base.name.upper()
            if sym is None and (key in self.tables.pous or self.std_lookup(key)):
                pou = self.tables.pous.get(key)
                if pou is None or pou.kind == "FUNCTION" or self.std_lookup(key):
                    self.report(codes.FUNCTION_USED_AS_FB, e.span,
                                f"'{e.base.name}' is a function: it has no members",
                                hint="call it and use its result")
                    return t.ERROR
        base = self.value(e.base, sc)
        bt = t.base_of(base)
        if isinstance(bt, t.ErrorT):
            return bt
        if isinstance(bt, t.StructT):
            ft = bt.field(e.member)
            if ft is None:
                self.report(codes.NO_SUCH_MEMBER, e.span,
                            f"structure {bt.name} has no field '{e.member}'",
                            hint=did_you_mean(e.member, [f for f, _ in bt.fields]))
                return t.ERROR
            fname = next(f for f, _ in bt.fields if f.upper() == e.member.upper())
            self.prog.symbol[id(e)] = FieldSymbol(bt, fname, ft)
            return ft
        if isinstance(bt, t.FbT):
            return self._fb_member(e, bt)
        if isinstance(bt, t.Elementary) and bt.is_bitstring and e.member.isdigit():
            return self._bit(e, bt, int(e.member))
        self.report(codes.NO_SUCH_MEMBER, e.span, f"a value of type {base} has no members")
        return t.ERROR

    def _fb_member(self: Resolver, e: n.Member, fb: t.FbT) -> t.Type:
        from stvm.semantics.resolve import did_you_mean
        pou = self.tables.pous.get(fb.name)
        if pou is not None:
            v = pou.variables.get(e.member.upper())
            public = ("VAR_INPUT", "VAR_OUTPUT", "VAR_IN_OUT")
            if v is None or v.section not in public:
                names = [x.name for x in pou.variables.values() if x.section in public]
                msg = (f"'{e.member}' of {pou.name} is internal: only inputs and outputs are"
                       " visible from outside" if v is not None else
                       f"function block {pou.name} has no parameter '{e.member}'")
                self.report(codes.NO_SUCH_MEMBER, e.span, msg,
                            hint=did_you_mean(e.member, names))
                return t.ERROR
            self.prog.symbol[id(e)] = v
            return self.var_type(v)
        std = self.std_lookup(fb.name)
        if std is None:
            return t.ERROR
        p = std.param(e.member)
        if p is None:
            self.report(codes.NO_SUCH_MEMBER, e.span,
                        f"function block {std.name} has no parameter '{e.member}'",
                        hint=did_you_mean(e.member, [q.name for q in std.params]))
            return t.ERROR
        typ = t.elementary(p.type) or t.ERROR
        self.prog.symbol[id(e)] = ParamSymbol(std, p.name, p.direction, typ)
        return typ

    def _bit(self: Resolver, e: Any, bt: t.Elementary, bit: int) -> t.Type:
        if bt.is_bool or bit >= bt.bits:
            self.report(codes.INVALID_INDEX, e.span,
                        f"bit {bit} does not exist in a {bt} ({bt.bits} bits)")
            return t.ERROR
        return t.BOOL

    def _e_BitAccess(self: Resolver, e: n.BitAccess, sc: Scope) -> t.Type:
        bt = t.base_of(self.value(e.base, sc))
        if isinstance(bt, t.ErrorT):
            return bt
        if not (isinstance(bt, t.Elementary) and (bt.is_bitstring or bt.is_integer)):
            self.report(codes.INVALID_OPERAND, e.span, f"bit access needs a bit string, not {bt}")
            return t.ERROR
        return self._bit(e, bt, e.bit)

    def _e_Index(self: Resolver, e: n.Index, sc: Scope) -> t.Type:
        at = t.base_of(self.value(e.base, sc))
        idx_types = [self.value(i, sc) for i in e.indices]
        if isinstance(at, t.ErrorT):
            return at
        if not isinstance(at, t.ArrayT):
            self.report(codes.INVALID_INDEX, e.span, f"a value of type {at} cannot be indexed")
            return t.ERROR
        if len(e.indices) != len(at.dims):
            self.report(codes.INVALID_INDEX, e.span,
                        f"{len(e.indices)} index(es) given for a {len(at.dims)}-dimensional"
                        " array")
            return t.ERROR
        for ix, it, (lo, hi) in zip(e.indices, idx_types, at.dims, strict=True):
            ib = t.base_of(it)
            if isinstance(ib, t.ErrorT):
                continue
            if not (isinstance(ib, t.Elementary) and ib.is_integer) and not isinstance(
                    ib, t.EnumT):
                self.report(codes.INVALID_INDEX, ix.span,
                            f"an array index must be an integer, not {it}")
                continue
            v = self.prog.constant.get(id(ix), NC)
            if isinstance(v, int) and not lo <= v <= hi:
                self.report(codes.INVALID_INDEX, ix.span,
                            f"index {v} is outside the bounds {lo}..{hi}")
        return at.element

    def _e_Deref(self: Resolver, e: n.Deref, sc: Scope) -> t.Type:
        bt = self.value(e.base, sc)
        if isinstance(bt, t.ErrorT):
            return bt
        if not isinstance(bt, t.RefT):
            self.report(codes.INVALID_OPERAND, e.span, f"'^' needs a REF_TO value, not {bt}")
            return t.ERROR
        return bt.target

    def _e_Call(self: Resolver, e: n.Call, sc: Scope, hint: t.Type | None = None) -> t.Type:
        return self.call_expr(e, sc, hint)

    # ------------------------------------------------------------------ operators
    def _e_Unary(self: Resolver, e: n.Unary, sc: Scope, hint: t.Type | None = None) -> t.Type:
        typ = self.expr(e.operand, sc, hint)
        a = self.prog.constant.get(id(e.operand), NC)
        if isinstance(typ, t.LiteralT):
            if e.op == "NOT":  # NOT 16#FF: a bit string of the narrowest width that holds it
                typ = next((w for w in (t.BYTE, t.WORD, t.DWORD, t.LWORD)
                            if t.literal_fits(typ, w)), t.default_literal_type(typ))
                self.settle(e.operand, typ)
            else:
                v = c.fold_unary(e.op, a, typ) if a is not NC else NC
                if v is NC:
                    return self._settled(e.operand, typ)
                self.prog.constant[id(e)] = v
                return t.LiteralT(typ.family, v)
        bt = t.base_of(typ)
        if isinstance(bt, t.ErrorT):
            return bt
        ok = isinstance(bt, t.Elementary) and (
            bt.is_bitstring if e.op == "NOT" else (bt.is_numeric or bt.is_duration))
        if not ok:
            what = "a BOOL or bit string" if e.op == "NOT" else "a number or duration"
            self.report(codes.INVALID_OPERAND, e.span,
                        f"'{e.op}' needs {what}, not {typ}")
            return t.ERROR
        if a is not NC:
            v = c.fold_unary(e.op, a, bt)
            if v is not NC:
                self.prog.constant[id(e)] = v
        return bt

    def _settled(self: Resolver, e: n.Expr, lit: t.LiteralT) -> t.Type:
        typ = t.default_literal_type(lit)
        self.settle(e, typ)
        return typ

    def _e_Binary(self: Resolver, e: n.Binary, sc: Scope, hint: t.Type | None = None
                  ) -> t.Type:
        op = e.op
        if op in ("AND_THEN", "OR_ELSE"):
            self.use(e.left, sc, t.BOOL, f"operand of {op}", codes.INVALID_OPERAND)
            self.use(e.right, sc, t.BOOL, f"operand of {op}", codes.INVALID_OPERAND)
            return self._fold(e, t.BOOL, t.BOOL)
        # the operands' context: the other operand's type, else (for an operator whose result
        # has its operands' type) the context of the whole operation
        outer = hint if op in _ARITH or op in _LOGIC else None
        if op == "**":
            outer = None
        if type(e.left) in HINTED and type(e.right) not in HINTED:
            rt = self.expr(e.right, sc, outer)
            lt = self.expr(e.left, sc, hint_of(rt) or outer)
        else:
            lt = self.expr(e.left, sc, outer)
            rt = self.expr(e.right, sc, hint_of(lt) or outer)
        if isinstance(lt, t.LiteralT) and isinstance(rt, t.LiteralT):
            return self._binary_literals(e, lt, rt)
        if isinstance(lt, t.ErrorT) or isinstance(rt, t.ErrorT):
            for side, st in ((e.left, lt), (e.right, rt)):
                if isinstance(st, t.LiteralT):
                    self._settled(side, st)
            return t.BOOL if op in _CMP else t.ERROR
        # durations and dates have operators of their own
        special = self._time_binary(e, lt, rt)
        if special is not None:
            return special
        if isinstance(lt, t.LiteralT):
            lt = self._literal_operand(e.left, lt, rt, f"left operand of '{op}'")
        elif isinstance(rt, t.LiteralT):
            rt = self._literal_operand(e.right, rt, lt, f"right operand of '{op}'")
        lb, rb = t.base_of(lt), t.base_of(rt)
        if op == "**":
            return self._power(e, lb, rb)
        common = t.common_type(lb, rb)
        if common is None or isinstance(common, (t.ErrorT,)):
            return self._operand_error(e, lt, rt)
        if not self._operator_accepts(op, common):
            self.report(codes.INVALID_OPERAND, e.span,
                        f"'{op}' cannot be applied to {common}",
                        hint=self._operator_hint(op, common))
            return t.BOOL if op in _CMP else t.ERROR
        for side, st in ((e.left, lb), (e.right, rb)):
            if st != common and isinstance(common, t.Elementary):
                self.prog.coerce[id(side)] = common
        result = t.BOOL if op in _CMP else common
        return self._fold(e, common, result)

    def _literal_operand(self: Resolver, e: n.Expr, lit: t.LiteralT, other: t.Type,
                         what: str) -> t.Type:
        """An untyped literal meets a typed operand: it takes the operand's type when it fits
        (``i + 1`` is INT), else its own default, and the two meet at their common type
        (``i + 70000`` is DINT)."""
        ob = t.base_of(other)
        if t.literal_fits(lit, ob) or not isinstance(ob, t.Elementary) or lit.family != "INT":
            return self.conform(e, lit, ob, what, codes.INVALID_OPERAND)
        return self._settled(e, lit)

    def _operator_accepts(self, op: str, typ: t.Type) -> bool:
        if op in _CMP:
            if op in ("=", "<>"):
                return isinstance(typ, (t.Elementary, t.StringT, t.EnumT, t.RefT))
            return isinstance(typ, (t.Elementary, t.StringT, t.EnumT))
        if not isinstance(typ, t.Elementary):
            return False
        if op in _LOGIC:
            return typ.is_bitstring
        if op == "MOD":
            return typ.is_integer or typ.kind == "bits"
        return typ.is_numeric or typ.kind == "bits"  # bit-string arithmetic: --strict S5004

    def _operator_hint(self, op: str, typ: t.Type) -> str | None:
        if op in _LOGIC:
            return "AND, OR, XOR and NOT take BOOL or bit strings; compare numbers with <> 0"
        if isinstance(typ, t.Elementary) and typ.is_bool:
            return "use AND/OR/XOR for BOOL"
        return None

    def _operand_error(self: Resolver, e: n.Binary, lt: t.Type, rt: t.Type) -> t.Type:
        conv = t.conversion_name(rt, lt) or t.conversion_name(lt, rt)
        src, dst = (rt, lt) if t.conversion_name(rt, lt) else (lt, rt)
        self.report(codes.INVALID_OPERAND, e.span,
                    f"'{e.op}' cannot combine {lt} and {rt}",
                    hint=f"use {conv}(...) to convert the {src} side to {dst}" if conv else None)
        return t.BOOL if e.op in _CMP else t.ERROR

    def _power(self: Resolver, e: n.Binary, lb: t.Type, rb: t.Type) -> t.Type:
        if not (isinstance(lb, t.Elementary) and lb.is_real):
            self.report(codes.INVALID_OPERAND, e.left.span,
                        f"the base of '**' must be REAL or LREAL, not {lb}",
                        hint=t.conversion_name(lb, t.REAL) and
                        f"use {t.conversion_name(lb, t.REAL)}(...) to convert")
            return t.ERROR
        if not (isinstance(rb, t.Elementary) and rb.is_numeric):
            self.report(codes.INVALID_OPERAND, e.right.span,
                        f"the exponent of '**' must be a number, not {rb}")
            return t.ERROR
        return self._fold(e, lb, lb, mixed=True)

    def _fold(self: Resolver, e: n.Binary, operand: t.Type, result: t.Type,
              mixed: bool = False) -> t.Type:
        a = self.prog.constant.get(id(e.left), NC)
        b = self.prog.constant.get(id(e.right), NC)
        if a is not NC and b is not NC:
            if not mixed and isinstance(operand, t.Elementary):
                a, b = c.fit(a, operand), c.fit(b, operand)
            v = c.fold_binary(e.op, a, b, operand, result)
            if v is not NC:
                self.prog.constant[id(e)] = v
        return result

    def _binary_literals(self: Resolver, e: n.Binary, lt: t.LiteralT,
                         rt: t.LiteralT) -> t.Type:
        op = e.op
        family = "REAL" if "REAL" in (lt.family, rt.family) else "INT"
        bad = (op in _LOGIC or op == "MOD") and family == "REAL"
        if bad:
            self.report(codes.INVALID_OPERAND, e.span, f"'{op}' cannot be applied to REAL")
        if op in _CMP or bad or op == "**":
            typ = t.LREAL if family == "REAL" or op == "**" else t.default_literal_type(
                t.LiteralT("INT", max(abs(lt.value), abs(rt.value))))
            self.settle(e.left, typ)
            self.settle(e.right, typ)
            if bad:
                return t.ERROR
            return self._fold(e, typ, t.BOOL if op in _CMP else typ)
        lit = t.LiteralT(family, 0)
        a = self.prog.constant.get(id(e.left), NC)
        b = self.prog.constant.get(id(e.right), NC)
        v = NC if a is NC or b is NC else c.fold_binary(op, a, b, lit, lit)
        if v is NC:  # e.g. 1/0: typed at the default, left to the run time
            typ = t.default_literal_type(lit)
            self.settle(e.left, typ)
            self.settle(e.right, typ)
            return typ
        self.prog.constant[id(e)] = v
        return t.LiteralT(family, v)

    def _time_binary(self: Resolver, e: n.Binary, lt: t.Type, rt: t.Type) -> t.Type | None:
        """``TIME + TIME``, ``TIME * 2``, ``TOD - TOD`` and the other duration and date forms
        (IEC 61131-3 table 30, as overloads of the arithmetic operators); None if not such."""
        lb, rb = t.base_of(lt), t.base_of(rt)
        timeish = {"dur", "date", "tod", "dt"}
        lk = lb.kind if isinstance(lb, t.Elementary) else None
        rk = rb.kind if isinstance(rb, t.Elementary) else None
        if lk not in timeish and rk not in timeish:
            return None
        op = e.op
        if op in _CMP:
            if isinstance(lt, t.LiteralT) or isinstance(rt, t.LiteralT) or lk != rk:
                return self._operand_error(e, self._settle_any(e.left, lt),
                                           self._settle_any(e.right, rt))
            common = t.common_type(lb, rb)
            if common is None:
                return self._operand_error(e, lt, rt)
            return self._fold(e, common, t.BOOL)
        result: t.Type | None = None
        if op in ("*", "/") and lk == "dur" and (isinstance(rt, t.LiteralT) or (
                isinstance(rb, t.Elementary) and rb.is_numeric)):
            self._settle_any(e.right, rt)
            result = lb
        elif op == "*" and rk == "dur" and (isinstance(lt, t.LiteralT) or (
                isinstance(lb, t.Elementary) and lb.is_numeric)):
            self._settle_any(e.left, lt)
            result = rb
        elif op in ("+", "-") and rk == "dur" and lk in ("dur", "tod", "dt"):
            result = lb if lk != "dur" else t.common_type(lb, rb)
        elif op == "-" and lk == rk and lk in ("date", "tod", "dt"):
            result = t.LTIME if "L" == lb.name[0] else t.TIME  # type: ignore[union-attr]
        if result is None:
            return self._operand_error(e, self._settle_any(e.left, lt),
                                       self._settle_any(e.right, rt))
        return self._fold(e, result, result, mixed=True)

    def _settle_any(self: Resolver, e: n.Expr, typ: t.Type) -> t.Type:
        if isinstance(typ, t.LiteralT):
            return self._settled(e, typ)
        return typ
