"""Binding of a POU's SFC: transitions to steps, action associations to actions.

Reported here: transitions naming unknown steps (S4022), associations with an action that
is neither an ``ACTION`` of the chart nor a BOOL variable (S4024), and associations with a
qualifier that is not IEC's, a time that is missing (L, D, SD, DS, SL) or not allowed, or an
indicator that is not a BOOL variable (S4032); a time must be a TIME (S2004). The structural checks
(exactly one initial step, reachability) are the rule ``rule_sfc_structure``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from stvm.diagnostics import codes
from stvm.semantics import types as t
from stvm.semantics.model import (
    ActionSymbol,
    PouInfo,
    StepSymbol,
    TransitionInfo,
    TransitionSymbol,
    VarSymbol,
)
from stvm.syntax import nodes as n

if TYPE_CHECKING:
    from stvm.semantics.exprs import Scope
    from stvm.semantics.resolve import Resolver


class SfcMixin:
    """SFC binding for :class:`~stvm.semantics.resolve.Resolver`."""

    def resolve_sfc(self: Resolver, pou: PouInfo, sc: Scope) -> None:
        from stvm.semantics.exprs import Scope
        from stvm.semantics.resolve import did_you_mean
        info = pou.sfc
        assert info is not None
        for step in info.node.steps:
            for assoc in step.actions:
                self._action_assoc(pou, assoc, sc)
        for action in info.node.actions:
            self.stmts(action.body, sc)
        for tr in info.node.transitions:
            ends: list[list[StepSymbol]] = [[], []]
            for i, idents in enumerate((tr.from_steps, tr.to_steps)):
                for ident in idents:
                    s = info.steps.get(ident.name.upper())
                    if s is None:
                        self.report(codes.SFC_UNKNOWN_STEP, ident.span,
                                    f"transition names unknown step '{ident.name}'",
                                    hint=did_you_mean(ident.name, [x.name for x in
                                                                   info.steps.values()]))
                    else:
                        ends[i].append(s)
            prio = 0
            if tr.priority is not None:
                p = self.const_int(tr.priority, "a transition priority")
                prio = p if p is not None else 0
            info.transitions.append(TransitionInfo(tr, tuple(ends[0]), tuple(ends[1]), prio))
            if tr.condition is not None:
                self.condition(tr.condition, sc)
            elif tr.body:
                extra = {}
                if tr.name is not None:
                    extra[tr.name.name.upper()] = TransitionSymbol(tr.name.name, pou.key, tr)
                self.stmts(tr.body, Scope(self, pou, extra))

    def _action_assoc(self: Resolver, pou: PouInfo, assoc: n.ActionAssoc, sc: Scope) -> None:
        from stvm.semantics.resolve import did_you_mean
        info = pou.sfc
        assert info is not None
        key = assoc.action.upper()
        if key not in info.actions:
            var = pou.variables.get(key) or self.tables.top_globals.get(key)
            if isinstance(var, VarSymbol) and t.base_of(self.var_type(var)) == t.BOOL:
                info.actions[key] = ActionSymbol(var.name, pou.key, None, var)
            else:
                why = (f"'{assoc.action}' is {var.type}, not BOOL" if var is not None else
                       f"action '{assoc.action}' is never defined")
                self.report(codes.SFC_UNDEFINED_ACTION, assoc.span, why,
                            hint=did_you_mean(assoc.action, list(info.actions) + [
                                v.name for v in pou.variables.values()])
                            or "define it with ACTION ... END_ACTION or declare a BOOL")
        self._qualifier(assoc, sc)
        for ind in assoc.indicators:
            var = sc.lookup(ind)
            if var is None:
                self.report(codes.UNDECLARED_NAME, assoc.span,
                            f"undeclared indicator variable '{ind}'")
            elif not isinstance(var, VarSymbol) or t.base_of(self.var_type(var)) != t.BOOL:
                what = var.type if isinstance(var, VarSymbol) else "not a variable"
                self.report(codes.SFC_INVALID_ASSOCIATION, assoc.span,
                            f"indicator '{ind}' of action '{assoc.action}' is {what}:"
                            " an indicator must be a BOOL variable")
            else:
                self.tables.used.add(id(var))

    def _qualifier(self: Resolver, assoc: n.ActionAssoc, sc: Scope) -> None:
        """The qualifier is one of IEC 61131-3's (table 56); L, D, SD, DS and SL take a TIME,
        the others none. The parser already refuses most mistakes; this holds for any tree."""
        q = assoc.qualifier or "N"
        if q not in n.ACTION_QUALIFIERS:
            self.report(codes.SFC_INVALID_ASSOCIATION, assoc.span,
                        f"'{q}' is not an action qualifier",
                        hint="use one of " + ", ".join(n.ACTION_QUALIFIERS))
        elif q in n.TIMED_QUALIFIERS and assoc.duration is None:
            self.report(codes.SFC_INVALID_ASSOCIATION, assoc.span,
                        f"qualifier {q} needs a time",
                        hint=f"write {assoc.action}({q}, T#2s)")
        elif q not in n.TIMED_QUALIFIERS and assoc.duration is not None:
            self.report(codes.SFC_INVALID_ASSOCIATION, assoc.duration.span,
                        f"qualifier {q} takes no time",
                        hint="only L, D, SD, DS and SL are timed")
        if assoc.duration is not None:
            self.use(assoc.duration, sc, t.TIME, "action duration")
