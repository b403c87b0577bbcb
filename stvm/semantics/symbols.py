"""The declaration pass: who is declared where. No types yet.

Walks the compilation units once and records every declaration in tables: user types (as
their ``TypeDecl`` nodes), POUs (as :class:`~.model.PouInfo` with one
:class:`~.model.VarSymbol` per declared name, typed :data:`~.types.ERROR` until
``resolve`` types them), top-level and configuration globals, configurations with their
resources, tasks and program instances, and each chart's steps and actions.

Reported here: duplicate declarations in one scope (S2001) and local names that hide a global
variable (S2002, a warning).

Postcondition: every ``VarDecl`` name of every POU, global block and configuration has
exactly one VarSymbol (the first of duplicates), and every POU name is in ``Tables.pous``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from stvm.diagnostics import codes
from stvm.diagnostics.diagnostic import Diagnostic, Label
from stvm.semantics import types as t
from stvm.semantics.model import (
    ActionSymbol,
    ConfigurationInfo,
    PouInfo,
    ProgramInstance,
    ResourceInfo,
    SfcInfo,
    StepSymbol,
    TaskInfo,
    VarSymbol,
)
from stvm.syntax import nodes as n

_POU_KIND = {n.Function: "FUNCTION", n.FunctionBlock: "FUNCTION_BLOCK", n.Program: "PROGRAM"}


@dataclass(eq=False, slots=True)
class Tables:
    """What the declaration pass found. Keys are upper-case names."""

    type_decls: dict[str, n.TypeDecl] = field(default_factory=dict)
    pous: dict[str, PouInfo] = field(default_factory=dict)
    #: top-level VAR_GLOBAL blocks (an extension): visible in every POU
    top_globals: dict[str, VarSymbol] = field(default_factory=dict)
    top_global_blocks: list[n.VarBlock] = field(default_factory=list)
    configurations: list[ConfigurationInfo] = field(default_factory=list)
    #: every global (top-level and all configurations), for VAR_EXTERNAL
    all_globals: dict[str, VarSymbol] = field(default_factory=dict)
    #: VarSymbol of every VarDecl name: id(Ident) -> symbol
    by_ident: dict[int, VarSymbol] = field(default_factory=dict)
    #: ids of VarSymbols used other than through a Name (a callee named like a variable)
    used: set[int] = field(default_factory=set)


def _dup(diags: list[Diagnostic], what: str, ident: n.Ident, first: n.Node) -> None:
    diags.append(Diagnostic(
        codes.DUPLICATE_DECLARATION, ident.span,
        f"{what} '{ident.name}' is declared twice",
        hint="rename one of them or remove the second declaration",
        labels=(Label(first.span, "first declared here"),)))


def _add_vars(blocks: tuple[n.VarBlock, ...], owner: str, into: dict[str, VarSymbol],
              tables: Tables, diags: list[Diagnostic],
              taken: dict[str, n.Node] | None = None) -> None:
    for block in blocks:
        constant = "CONSTANT" in block.qualifiers
        retain = "RETAIN" in block.qualifiers or "PERSISTENT" in block.qualifiers
        for decl in block.decls:
            for ident in decl.names:
                key = ident.name.upper()
                if key in into:
                    first = into[key].ident
                    _dup(diags, "variable", ident, first if first is not None else ident)
                    continue
                if taken is not None and key in taken:
                    _dup(diags, "name", ident, taken[key])
                    continue
                sym = VarSymbol(ident.name, t.ERROR, block.kind, owner, decl, ident,
                                constant=constant, retain=retain,
                                location_node=decl.location, edge=decl.edge)
                into[key] = sym
                tables.by_ident[id(ident)] = sym


def _collect_sfc(pou: PouInfo, sfc: n.Sfc, diags: list[Diagnostic]) -> SfcInfo:
    info = SfcInfo(sfc)
    for step in sfc.steps:
        key = step.name.name.upper()
        if key in info.steps:
            _dup(diags, "step", step.name, info.steps[key].node.name)
            continue
        sym = StepSymbol(step.name.name, pou.key, step, step.initial)
        info.steps[key] = sym
        if step.initial and info.initial is None:
            info.initial = sym
    for action in sfc.actions:
        key = action.name.name.upper()
        if key in info.actions:
            first = info.actions[key].node
            _dup(diags, "action", action.name, first.name if first else action.name)
            continue
        if key in info.steps:
            _dup(diags, "name", action.name, info.steps[key].node.name)
            continue
        info.actions[key] = ActionSymbol(action.name.name, pou.key, action)
    return info


def _collect_pou(node: n.Function | n.FunctionBlock | n.Program, tables: Tables,
                 diags: list[Diagnostic]) -> None:
    key = node.name.name.upper()
    if key in tables.pous:
        _dup(diags, "POU", node.name, tables.pous[key].node.name)
        return
    if key in tables.type_decls:
        _dup(diags, "name", node.name, tables.type_decls[key].name)
        return
    pou = PouInfo(node.name.name, _POU_KIND[type(node)], node)
    tables.pous[key] = pou
    taken: dict[str, n.Node] = {key: node.name} if isinstance(node, n.Function) else {}
    _add_vars(node.var_blocks, key, pou.variables, tables, diags, taken)
    sfc = getattr(node, "sfc", None)
    if sfc is not None:
        pou.sfc = _collect_sfc(pou, sfc, diags)


def _collect_configuration(node: n.Configuration, tables: Tables,
                           diags: list[Diagnostic]) -> None:
    cfg = ConfigurationInfo(node.name.name, node)
    _add_vars(node.var_blocks, node.name.name.upper(), cfg.globals, tables, diags)
    for res in node.resources:
        rinfo = ResourceInfo(res.name.name if res.name else None, res)
        _add_vars(res.var_blocks, node.name.name.upper(), rinfo.globals, tables, diags,
                  {k: v.ident for k, v in cfg.globals.items() if v.ident is not None})
        for task in res.tasks:
            tkey = task.name.name.upper()
            if tkey in rinfo.tasks:
                _dup(diags, "task", task.name, rinfo.tasks[tkey].node.name)
                continue
            rinfo.tasks[tkey] = TaskInfo(task.name.name, task)
        seen: dict[str, n.Ident] = {}
        for prog in res.programs:
            pkey = prog.name.name.upper()
            if pkey in seen:
                _dup(diags, "program instance", prog.name, seen[pkey])
                continue
            seen[pkey] = prog.name
            rinfo.programs.append(ProgramInstance(prog.name.name, prog.type_name.upper(), prog))
        cfg.resources.append(rinfo)
    tables.configurations.append(cfg)


def collect(units: list[n.CompilationUnit], diags: list[Diagnostic]) -> Tables:
    """Run the declaration pass over ``units``; appends S2001/S2002 to ``diags``."""
    tables = Tables()
    for unit in units:
        for el in unit.elements:
            if isinstance(el, n.TypeBlock):
                for decl in el.decls:
                    key = decl.name.name.upper()
                    if key in tables.type_decls:
                        _dup(diags, "type", decl.name, tables.type_decls[key].name)
                    elif t.elementary(key) is not None or key in ("STRING", "WSTRING"):
                        _dup(diags, "type", decl.name, decl.name)
                    else:
                        tables.type_decls[key] = decl
    for unit in units:
        for el in unit.elements:
            if isinstance(el, (n.Function, n.FunctionBlock, n.Program)):
                _collect_pou(el, tables, diags)
            elif isinstance(el, n.VarBlock):
                tables.top_global_blocks.append(el)
                _add_vars((el,), "", tables.top_globals, tables, diags)
    for unit in units:
        for el in unit.elements:
            if isinstance(el, n.Configuration):
                _collect_configuration(el, tables, diags)
    tables.all_globals.update(tables.top_globals)
    for cfg in tables.configurations:
        for scope in (cfg.globals, *(r.globals for r in cfg.resources)):
            for key, sym in scope.items():
                if key in tables.all_globals and tables.all_globals[key] is not sym:
                    if tables.all_globals[key].owner == "" and sym.ident is not None:
                        first = tables.all_globals[key].ident
                        _dup(diags, "global", sym.ident, first or sym.ident)
                    continue
                tables.all_globals[key] = sym
    _report_shadowing(tables, diags)
    return tables


def _report_shadowing(tables: Tables, diags: list[Diagnostic]) -> None:
    for pou in tables.pous.values():
        for key, sym in pou.variables.items():
            if sym.section == "VAR_EXTERNAL" or sym.ident is None:
                continue
            glob = tables.all_globals.get(key)
            if glob is not None and glob.ident is not None:
                diags.append(Diagnostic(
                    codes.SHADOWED_NAME, sym.ident.span,
                    f"local variable '{sym.name}' hides the global variable of the same name",
                    hint="rename the local, or declare it VAR_EXTERNAL to use the global",
                    labels=(Label(glob.ident.span, "global declared here"),)))
