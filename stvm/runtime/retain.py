"""RETAIN variables: collected by path, saved atomically, restored after a warm restart.

A variable is retained when it is declared in a ``VAR RETAIN`` block (or ``VAR_GLOBAL RETAIN``);
an FB instance declared RETAIN keeps all its variables, standard FBs (counters, timers) their
inputs and outputs. Internal state that belongs to the scan clock or to the previous scan
restarts: a timer's running interval (the clock restarts at 0), edge memories (R_TRIG,
a counter's CU edge, R_EDGE inputs) and the steps of a chart inside the instance. Values are stored as JSON by path
(``"MAIN.COUNTER"``), arrays as lists and structs as objects, with REAL written exactly (a
float32 is exactly representable in JSON's double). ``save`` writes a temporary file in the same
directory, flushes and fsyncs it, then ``os.replace``\\ s it over the target, so a crash leaves
either the old file or the new one, never a torn one.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

FORMAT = "stvm-retain/1"


def _slots(cls: type) -> list[str] | None:
    """Every slot of ``cls`` and its bases (standard FBs declare theirs in a base class)."""
    names: list[str] = []
    found = False
    for klass in reversed(cls.__mro__):
        slots = klass.__dict__.get("__slots__")
        if slots is None:
            continue
        found = True
        for k in (slots,) if isinstance(slots, str) else slots:
            if k not in names:
                names.append(k)
    return names if found else None


def _plain(value: Any) -> Any:
    if isinstance(value, list):
        return [_plain(v) for v in value]
    slots = None if isinstance(value, (int, float, str, bool)) else _slots(type(value))
    if slots is not None:
        return {k: _plain(getattr(value, k)) for k in slots if not k.startswith("_")}
    if hasattr(value, "__dict__"):
        return {k: _plain(v) for k, v in vars(value).items() if not k.startswith("_")}
    return value


def _assign(obj: Any, key: Any, plain: Any) -> None:
    current = obj[key] if isinstance(key, int) else getattr(obj, key)
    if isinstance(current, list) and isinstance(plain, list):
        for i, v in enumerate(plain[:len(current)]):
            _assign(current, i, v)
    elif isinstance(plain, dict) and not isinstance(current, dict):
        for k, v in plain.items():
            if hasattr(current, k):
                _assign(current, k, v)
    elif isinstance(key, int):
        obj[key] = plain
    else:
        setattr(obj, key, plain)


def _retained(plc: Any) -> list[tuple[str, Any, str]]:
    """(path, container object, attribute) of every RETAIN variable."""
    from stvm.codegen import all_globals

    out = []
    for name, inst in plc.instances.items():
        pou = plc.instance_pous[name]
        for v in pou.variables.values():
            if v.retain and v.location is None and v.section not in ("VAR_EXTERNAL",
                                                                       "VAR_GLOBAL"):
                out.append((f"{name}.{v.key}", inst, v.key))
    for v in all_globals(plc.project.program).values():
        if v.retain and v.location is None:
            out.append((v.key, plc.globals, v.key))
    return out


def collect(plc: Any) -> dict[str, Any]:
    return {path: _plain(getattr(obj, key)) for path, obj, key in _retained(plc)}


def restore(plc: Any, values: dict[str, Any]) -> None:
    for path, obj, key in _retained(plc):
        if path in values:
            _assign(obj, key, values[path])


def save(path: str | os.PathLike[str], values: dict[str, Any]) -> None:
    target = Path(path)
    data = json.dumps({"format": FORMAT, "values": values}, sort_keys=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent or ".")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def load(path: str | os.PathLike[str]) -> dict[str, Any]:
    with open(path, encoding="utf-8") as fh:
        doc = json.load(fh)
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise ValueError(f"{path}: not a stvm retain file")
    values = doc.get("values", {})
    if not isinstance(values, dict):
        raise ValueError(f"{path}: malformed retain file")
    return values
