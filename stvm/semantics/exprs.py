"""Typing of expressions: the entry points (``expr``, ``value``, ``use``, ``conform``,
``settle``), scopes and names. Literals, structured access and operators are typed by the
mixins in :mod:`.literals`, :mod:`.access` and :mod:`.operators`.

Bidirectional in the small: an expression is first typed on its own (:meth:`ExprMixin.expr`);
untyped literals come back as :class:`~.types.LiteralT` and take their type from the context
when the caller :meth:`~ExprMixin.conform`-s them to an expected type, or the default
(DINT/LREAL) when the value is used with no context (:meth:`~ExprMixin.value`). Operands of
different widths meet at their common type (INT + DINT is DINT; the INT side is recorded in
``coerce``). Constants are folded on the way (``constant`` table).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from stvm.diagnostics import codes
from stvm.semantics import constants as c
from stvm.semantics import locations
from stvm.semantics import types as t
from stvm.semantics.model import (
    ActionSymbol,
    EnumValueSymbol,
    LocatedSymbol,
    PouInfo,
    StepSymbol,
    Symbol,
    TransitionSymbol,
    VarSymbol,
)
from stvm.syntax import nodes as n

if TYPE_CHECKING:
    from stvm.semantics.resolve import Resolver

NC = c.NOT_CONSTANT


_MISSING: Any = object()
#: node class -> its ``_e_`` method (or None), filled on first use
_EXPR_METHODS: dict[type, Any] = {}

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
    Inside POUs configuration globals are visible only through VAR_EXTERNAL, as the standard
    requires. With no POU (a configuration's task initialisers and program arguments),
    ``extra`` holds the globals of that configuration and resource, looked up first.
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
        elif key in self.extra:
            return self.extra[key]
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
        else:
            out += [s.name for s in self.extra.values() if isinstance(s, VarSymbol)]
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
        cls = type(e)
        method = _EXPR_METHODS.get(cls, _MISSING)
        if method is _MISSING:  # once per node class: the ``_e_<Class>`` method, unbound
            method = _EXPR_METHODS[cls] = getattr(type(self), "_e_" + cls.__name__, None)
        if method is None:
            self.report(codes.NOT_A_VALUE, e.span, "this is not an expression")
            typ: t.Type = t.ERROR
        elif hint is not None and cls in HINTED:
            typ = method(self, e, sc, hint)
        else:
            typ = method(self, e, sc)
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
        if actual is expected:  # the common case: nothing to settle, widen or check
            return expected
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


    def _settled(self: Resolver, e: n.Expr, lit: t.LiteralT) -> t.Type:
        typ = t.default_literal_type(lit)
        self.settle(e, typ)
        return typ

    def _settle_any(self: Resolver, e: n.Expr, typ: t.Type) -> t.Type:
        if isinstance(typ, t.LiteralT):
            return self._settled(e, typ)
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

    def _e_Call(self: Resolver, e: n.Call, sc: Scope, hint: t.Type | None = None) -> t.Type:
        return self.call_expr(e, sc, hint)
