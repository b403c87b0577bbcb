"""Typing of statements, assignment targets and initialisers."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from stvm.diagnostics import codes
from stvm.semantics import types as t
from stvm.semantics.constants import NOT_CONSTANT
from stvm.semantics.exprs import hint_of
from stvm.semantics.model import (
    ActionFlagSymbol,
    EnumValueSymbol,
    FieldSymbol,
    LocatedSymbol,
    ParamSymbol,
    StepFlagSymbol,
    StepSymbol,
    TransitionSymbol,
    VarSymbol,
)
from stvm.syntax import nodes as n

if TYPE_CHECKING:
    from stvm.semantics.exprs import Scope
    from stvm.semantics.resolve import Resolver


_MISSING: Any = object()
#: node class -> its ``_s_`` method (or None), filled on first use
_STMT_METHODS: dict[type, Any] = {}


class StmtMixin:
    """Statement typing for :class:`~stvm.semantics.resolve.Resolver`."""

    def stmts(self: Resolver, body: tuple[n.Stmt, ...], sc: Scope) -> None:
        methods = _STMT_METHODS
        for s in body:
            cls = type(s)
            method = methods.get(cls, _MISSING)
            if method is _MISSING:  # once per node class: the ``_s_<Class>`` method, unbound
                method = methods[cls] = getattr(type(self), "_s_" + cls.__name__, None)
            if method is not None:
                method(self, s, sc)

    def lvalue(self: Resolver, e: n.Expr, sc: Scope) -> t.Type:
        """Type an assignment target; report S4020 when it is not storage."""
        typ = self.value(e, sc)
        if isinstance(typ, t.ErrorT):
            return typ
        sym = self.prog.symbol.get(id(e))
        if isinstance(e, n.Name):
            if isinstance(sym, TransitionSymbol):
                return typ
            if not isinstance(sym, VarSymbol):
                what = ("an enumeration value" if isinstance(sym, EnumValueSymbol) else
                        "a step" if isinstance(sym, StepSymbol) else "not a variable")
                self.report(codes.NOT_ASSIGNABLE, e.span,
                            f"'{e.name}' is {what} and cannot be assigned")
                return t.ERROR
        elif isinstance(e, n.Member):
            if isinstance(sym, StepFlagSymbol):
                self.report(codes.NOT_ASSIGNABLE, e.span, "a step's flags are read-only")
                return t.ERROR
            if isinstance(sym, ActionFlagSymbol):
                self.report(codes.NOT_ASSIGNABLE, e.span,
                            "an action's flags are read-only: the chart keeps them")
                return t.ERROR
            if not isinstance(sym, (VarSymbol, FieldSymbol, ParamSymbol)):
                self.report(codes.NOT_ASSIGNABLE, e.span, "this member cannot be assigned")
                return t.ERROR
        elif isinstance(e, n.Location):
            if isinstance(sym, LocatedSymbol):
                return typ
        elif not isinstance(e, (n.Index, n.Deref, n.BitAccess)):
            self.report(codes.NOT_ASSIGNABLE, e.span,
                        "the left side of ':=' must be a variable")
            return t.ERROR
        return typ

    def _s_Assign(self: Resolver, s: n.Assign, sc: Scope) -> None:
        ttype = self.lvalue(s.target, sc)
        self.use(s.value, sc, ttype, "assignment")

    def _s_CallStmt(self: Resolver, s: n.CallStmt, sc: Scope) -> None:
        self.call_stmt(s, sc)

    def _s_If(self: Resolver, s: n.If, sc: Scope) -> None:
        self.condition(s.condition, sc)
        self.stmts(s.then_body, sc)
        for branch in s.elsifs:
            self.condition(branch.condition, sc)
            self.stmts(branch.body, sc)
        if s.else_body is not None:
            self.stmts(s.else_body, sc)

    def _s_While(self: Resolver, s: n.While, sc: Scope) -> None:
        self.condition(s.condition, sc)
        self.stmts(s.body, sc)

    def _s_Repeat(self: Resolver, s: n.Repeat, sc: Scope) -> None:
        self.stmts(s.body, sc)
        self.condition(s.until, sc)

    def _s_For(self: Resolver, s: n.For, sc: Scope) -> None:
        sym = sc.lookup(s.variable.name)
        vtype: t.Type = t.ERROR
        if isinstance(sym, VarSymbol):
            self.prog.symbol[id(s.variable)] = sym
            vtype = self.var_type(sym)
            vb = t.base_of(vtype)
            if not isinstance(vb, t.ErrorT) and not (
                    isinstance(vb, t.Elementary) and vb.is_integer):
                self.report(codes.FOR_NOT_INTEGER, s.variable.span,
                            f"FOR control variable '{s.variable.name}' is {vtype}:"
                            " it must be an integer")
                vtype = t.ERROR
        elif sym is None:
            from stvm.semantics.resolve import did_you_mean
            self.report(codes.UNDECLARED_NAME, s.variable.span,
                        f"undeclared name '{s.variable.name}'",
                        hint=did_you_mean(s.variable.name, sc.names()))
        else:
            self.report(codes.NOT_ASSIGNABLE, s.variable.span,
                        f"'{s.variable.name}' is not a variable")
        for part, what in ((s.start, "start"), (s.end, "end"), (s.step, "step")):
            if part is None:
                continue
            if isinstance(vtype, t.ErrorT):
                ptype = self.value(part, sc)
                pb = t.base_of(ptype)
                if isinstance(pb, t.Elementary) and not pb.is_integer:
                    self.report(codes.FOR_NOT_INTEGER, part.span,
                                f"FOR {what} is {ptype}: it must be an integer")
            else:
                self.use(part, sc, vtype, f"FOR {what}", codes.FOR_NOT_INTEGER)
        self.stmts(s.body, sc)

    def _s_Case(self: Resolver, s: n.Case, sc: Scope) -> None:
        sel = self.value(s.selector, sc)
        sb = t.base_of(sel)
        ok = isinstance(sb, t.ErrorT) or isinstance(sb, t.EnumT) or (
            isinstance(sb, t.Elementary) and (sb.is_integer or sb.is_bitstring))
        if not ok:
            self.report(codes.CASE_LABEL_TYPE, s.selector.span,
                        f"a CASE selector must be an integer or enumeration, not {sel}")
            sel = t.ERROR
        for branch in s.branches:
            for label in branch.labels:
                parts = (label.low, label.high) if isinstance(label, n.Range) else (label,)
                for p in parts:
                    self._case_label(p, sel, sc)
            self.stmts(branch.body, sc)
        if s.else_body is not None:
            self.stmts(s.else_body, sc)

    def _case_label(self: Resolver, p: n.Expr, sel: t.Type, sc: Scope) -> None:
        self.use(p, sc, sel, "CASE label", codes.CASE_LABEL_TYPE)
        if id(p) not in self.prog.constant and not isinstance(
                self.prog.expr_type.get(id(p)), t.ErrorT):
            self.report(codes.NOT_CONSTANT, p.span, "a CASE label must be a constant",
                        hint="use literals, enumeration values and CONSTANT variables")

    # ------------------------------------------------------------------ initialisers
    def initializer(self: Resolver, init: n.Initializer, typ: t.Type, sc: Scope) -> Any:
        """Type an initialiser against ``typ``; return its folded value, or the node itself
        when it is not constant (see VarSymbol.initial)."""
        base = t.base_of(typ)
        if isinstance(init, n.ArrayInit):
            if not isinstance(base, t.ArrayT):
                self.report(codes.INVALID_INITIALIZER, init.span,
                            f"an array initialiser cannot initialise {typ}")
                return None
            size = 1
            for lo, hi in base.dims:
                size *= hi - lo + 1
            values: list[Any] = []
            folded = True
            for item in init.items:
                count = 1
                if item.repeat is not None:
                    rc = self.const_int(item.repeat, "a repeat count")
                    count = rc if rc is not None and rc >= 0 else 0
                v = None
                if item.value is not None:
                    v = self.initializer(item.value, base.element, sc)
                    if isinstance(v, n.Node):
                        folded = False
                values.extend([v] * count)
            if len(values) > size:
                self.report(codes.INVALID_INITIALIZER, init.span,
                            f"{len(values)} initial values for an array of {size} elements")
            return values[:size] if folded else init
        if isinstance(init, n.StructInit):
            return self._struct_init(init, typ, sc)
        vtype = self.expr(init, sc, hint_of(typ))
        self.conform(init, vtype, typ, "initial value")
        v = self.prog.constant.get(id(init), NOT_CONSTANT)
        return init if v is NOT_CONSTANT else v

    def _struct_init(self: Resolver, init: n.StructInit, typ: t.Type, sc: Scope) -> Any:
        from stvm.semantics.resolve import did_you_mean
        base = t.base_of(typ)
        fields: dict[str, t.Type] = {}
        if isinstance(base, t.StructT):
            fields = {f.upper(): ft for f, ft in base.fields}
        elif isinstance(base, t.FbT):
            pou = self.tables.pous.get(base.name)
            if pou is not None:
                fields = {k: self.var_type(v) for k, v in pou.variables.items()
                          if v.section in ("VAR_INPUT", "VAR_OUTPUT", "VAR")}
            else:
                std = self.std_lookup(base.name)
                fields = {p.name: t.elementary(p.type) or t.ERROR
                          for p in (std.params if std else ())}
        else:
            self.report(codes.INVALID_INITIALIZER, init.span,
                        f"a structure initialiser cannot initialise {typ}")
            return None
        out: dict[str, Any] = {}
        folded = True
        for f in init.fields:
            ft = fields.get(f.name.upper())
            if ft is None:
                self.report(codes.INVALID_INITIALIZER, f.span,
                            f"{typ} has no field '{f.name}'", hint=did_you_mean(f.name, fields))
                continue
            v = self.initializer(f.value, ft, sc)
            if isinstance(v, n.Node):
                folded = False
            out[f.name.upper()] = v
        return out if folded else init
