"""Program-configuration arguments: ``PROGRAM p WITH t : Main (in := value, out => target)``.

IEC 61131-3 connects a program instance's VAR_INPUTs to data sources (configuration, resource
or top-level globals, constants, located addresses) and its VAR_OUTPUTs to data sinks. The
engine runs such an instance through a *runner* instead of its bare ``_body``: the runner
copies every input's value into the instance, runs the body, then stores every output into its
target, with the store semantics of an FB call's ``=>`` (widening, REAL rounding, located
words). It runs only when the instance's task fires, so nothing is copied on other ticks.

``connection_unit`` generates a GeneratedUnit defining ``_connect(_inst) -> runner``; execute it
in the PLC's namespace. Inputs named in ``held`` (forced own variables of the instance) are not
copied, so the forced value holds against the connection as against the program.
"""

from __future__ import annotations

from typing import Any

from stvm.codegen import _compile
from stvm.codegen import expr as ex
from stvm.codegen.calls import convert_for_store, fit_target, store_stmts
from stvm.codegen.context import Ctx
from stvm.codegen.linemap import Emitter
from stvm.semantics import model as m


def connection_unit(prog: m.CheckedProgram, inst: m.ProgramInstance, pou: m.PouInfo,
                    bindings: dict[str, Any], held: frozenset[str] = frozenset()) -> Any:
    em = Emitter(f"<stvm:{inst.name} (configuration)>", inst.name)
    ctx = Ctx(prog, None, em, bindings)
    ctx.held = held
    em.line("def _connect(_inst):", inst.node.span)
    em.indent = 1
    em.line("def _run():")
    em.indent = 2
    for v in pou.inputs():
        arg = inst.inputs.get(v.key)
        if arg is None or v.key in held:
            continue
        code = convert_for_store(ctx, ex.value(ctx, arg), v.type, arg)
        em.line(f"_inst.{v.key} = {code}", arg.span)
    em.line("_inst._body()", inst.node.span)
    for v in pou.outputs():
        target = inst.outputs.get(v.key)
        if target is None:
            continue
        src = f"_inst.{v.key}"
        if v.key in inst.negated:
            src = f"(not {src})"
        for line in store_stmts(ctx, target, fit_target(ctx, src, target, v.type)):
            em.line(line, target.span)
    em.indent = 1
    em.line("return _run")
    em.indent = 0
    return _compile(inst.name, em)
