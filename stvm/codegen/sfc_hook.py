"""The seam between POU code generation and the SFC engine (``stvm.runtime.sfc``).

For a POU with a chart, the POU's class gets one method per chart element, compiled like any
other code block (cached locals, line map):

- ``_sfc_t<i>(self) -> bool``: transition ``i`` (index in ``SfcInfo.transitions``), its
  condition expression, or its body (which assigns the transition's name, a local ``_tr``);
- ``_sfc_a_<ACTION>(self)``: the body of each ``ACTION``;
- ``_sfc_s_<ACTION>(self, q)``: for an action that is a BOOL variable, the store of Q into it;
- ``_sfc_d<k>(self) -> int``: a non-constant qualifier duration (``A(L, t_var)``), in ns.

``__init__`` sets ``self._sfc = _chart_<POU>(self)``, a factory built here that assembles a
:class:`~stvm.runtime.sfc.ChartDef` from those bound methods (steps in ``SfcInfo.steps`` order, so
step index ``i`` is the ``i``-th declared step) and returns its ``ChartRuntime``. ``_body`` runs
the POU's ST statements, if any, stores what they assigned back into the instance, then calls
``self._sfc.scan(_now)`` (so ``SFCReset := stop;`` acts in the same scan, and an action's
assignment is the one that stays). In expressions ``step.X`` is
``self._sfc.active[i]`` and ``step.T`` is ``self._sfc.t(i)``. Association indicators
(``A(N, done)``) go into the ChartDef as written, so ``chart.indicators`` lists them; the action
writes the indicator variable like any other variable.

``action.Q`` / ``action.A`` (an :class:`~stvm.semantics.model.ActionFlagSymbol`) are
``self._sfc.q(j)`` / ``self._sfc.a(j)``, ``j`` = the action's index in ``SfcInfo.actions``,
which is the order :func:`chart_factory` builds the ``ActionDef``s in. Read by the POU's own
statements they are the last scan's flags (the statements run before ``scan``); Python reads
the same flags as ``plc["Main.Blink.Q"]`` (:mod:`stvm.runtime.access`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from stvm.codegen import expr as ex
from stvm.codegen import stmt
from stvm.codegen.context import CodegenError, Ctx
from stvm.semantics import model as m
from stvm.syntax import nodes as n


def _step_index(pou: m.PouInfo, step: m.StepSymbol) -> int:
    assert pou.sfc is not None
    for i, key in enumerate(pou.sfc.steps):
        if key == step.name.upper():
            return i
    raise CodegenError(f"step {step.name} is not in the chart of {pou.name}")


def step_flag_code(ctx: Ctx, step: m.StepSymbol, flag: str) -> str:
    pou = ctx.pou
    if pou is None or pou.sfc is None or step.pou.upper() != pou.key:
        raise CodegenError(f"step {step.name} is read outside its chart")
    i = _step_index(pou, step)
    return f"self._sfc.active[{i}]" if flag == "X" else f"self._sfc.t({i})"


def action_flag_code(ctx: Ctx, action: m.ActionSymbol, flag: str) -> str:
    """``action.Q`` / ``action.A`` of the current POU's chart."""
    pou = ctx.pou
    if pou is None or pou.sfc is None or action.pou.upper() != pou.key:
        raise CodegenError(f"action {action.name} is read outside its chart")
    for j, key in enumerate(pou.sfc.actions):  # the ActionDef order of chart_factory
        if key == action.name.upper():
            return f"self._sfc.{'q' if flag == 'Q' else 'a'}({j})"
    raise CodegenError(f"action {action.name} is not in the chart of {pou.name}")


def emit_chart_methods(ctx: Ctx, pou: m.PouInfo) -> None:
    """The per-element methods described in the module docstring."""
    from stvm.codegen.pou import emit_method_block

    sfc = pou.sfc
    assert sfc is not None
    em = ctx.em
    for i, tr in enumerate(sfc.transitions):
        node = tr.node
        if node.condition is not None:
            cond = node.condition

            def emit_cond(cond: n.Expr = cond) -> None:
                em.line(f"return {ex.value(ctx, cond)}", cond.span)

            emit_method_block(ctx, f"_sfc_t{i}(self)", (cond,), emit_cond, span=node.span)
        else:
            body = node.body

            def emit_tbody(body: tuple[n.Stmt, ...] = body) -> None:
                em.line("_tr = False")
                stmt.emit_body(ctx, body)
                em.line("return _tr")

            emit_method_block(ctx, f"_sfc_t{i}(self)", body, emit_tbody, span=node.span)
    for key, act in sfc.actions.items():
        if act.node is not None:
            abody = act.node.body
            emit_method_block(ctx, f"_sfc_a_{key}(self)", abody,
                              lambda abody=abody: stmt.emit_body(ctx, abody),
                              span=act.node.span)
        if act.variable is not None:
            em.line(f"def _sfc_s_{key}(self, q):")
            em.indent += 1
            saved = ctx.block
            ctx.block = type(saved)()
            for line in ctx.write_var(act.variable, "q"):
                em.line(line)
            ctx.block = saved
            em.indent -= 1
    for k, (_step, assoc) in enumerate(_associations(sfc)):
        if assoc.duration is not None and id(assoc.duration) not in ctx.prog.constant:
            d = assoc.duration
            emit_method_block(ctx, f"_sfc_d{k}(self)", (d,),
                              lambda d=d: em.line(f"return {ex.value(ctx, d)}", d.span))


def _associations(sfc: m.SfcInfo) -> list[tuple[m.StepSymbol, n.ActionAssoc]]:
    out = []
    for step in sfc.steps.values():
        for assoc in step.node.actions:
            out.append((step, assoc))
    return out


def chart_factory(ctx: Ctx, pou: m.PouInfo) -> str:
    """Bind ``_chart_<POU>``: a function of the instance that builds its ChartRuntime."""
    from stvm.runtime.sfc import (
        ActionDef,
        Association,
        ChartDef,
        ChartRuntime,
        StepDef,
        TransitionDef,
    )

    sfc = pou.sfc
    assert sfc is not None
    steps = tuple(StepDef(s.name, s.initial) for s in sfc.steps.values())
    const = ctx.prog.constant
    assoc_info: list[tuple[str, str, str, Any, tuple[str, ...]]] = []
    for k, (step, assoc) in enumerate(_associations(sfc)):
        dur: Any = None
        if assoc.duration is not None:
            dur = const.get(id(assoc.duration), ("method", k))
        assoc_info.append((step.name, assoc.action, assoc.qualifier or "N", dur,
                           tuple(assoc.indicators)))
    trans = [(tuple(s.name for s in tr.sources), tuple(s.name for s in tr.targets),
              tr.priority if tr.node.priority is not None else None,
              tr.node.name.name if tr.node.name else None) for tr in sfc.transitions]
    actions = [(key, act.name, act.node is not None, act.variable is not None)
               for key, act in sfc.actions.items()]
    flags = {k: pou.variables[k] for k in ("SFCINIT", "SFCRESET") if k in pou.variables}

    def make(inst: Any) -> ChartRuntime:
        def bound(name: str) -> Callable[..., Any]:
            return getattr(inst, name)

        tdefs = tuple(TransitionDef(src, dst, bound(f"_sfc_t{i}"), prio, name)
                      for i, (src, dst, prio, name) in enumerate(trans))
        adefs = tuple(ActionDef(name, bound(f"_sfc_a_{key}") if has_body else None,
                                bound(f"_sfc_s_{key}") if has_var else None)
                      for key, name, has_body, has_var in actions)
        assocs = []
        for step, action, qual, dur, inds in assoc_info:
            if isinstance(dur, tuple):
                dur = bound(f"_sfc_d{dur[1]}")
            assocs.append(Association(step, action, qual, dur, inds))
        init_flag = ((lambda: bool(inst.SFCINIT)) if "SFCINIT" in flags else None)
        reset_flag = ((lambda: bool(inst.SFCRESET)) if "SFCRESET" in flags
                      else None)
        chart = ChartDef(pou.name, steps, tdefs, adefs, tuple(assocs), init_flag, reset_flag)
        return ChartRuntime(chart)

    return ctx.bind(f"_chart_{pou.key}", make)
