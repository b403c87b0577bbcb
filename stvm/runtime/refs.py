"""REF_TO values: a reference is an object with ``get()`` and ``set(v)``; NULL is ``None``.

``REF(x)`` on a variable of a FUNCTION_BLOCK or PROGRAM instance, or on a global, refers to the
attribute of the instance that holds it; on an array element, to the list slot. References to a
FUNCTION's own variables are refused by the code generator: they would dangle once the function
returns.
"""

from __future__ import annotations

from typing import Any


class AttrRef:
    __slots__ = ("obj", "name")

    def __init__(self, obj: Any, name: str) -> None:
        self.obj = obj
        self.name = name

    def get(self) -> Any:
        return getattr(self.obj, self.name)

    def set(self, value: Any) -> None:
        setattr(self.obj, self.name, value)

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, AttrRef) and other.obj is self.obj
                and other.name == self.name)

    def __hash__(self) -> int:
        return hash((id(self.obj), self.name))


class ItemRef:
    __slots__ = ("seq", "index")

    def __init__(self, seq: Any, index: int) -> None:
        self.seq = seq
        self.index = index

    def get(self) -> Any:
        return self.seq[self.index]

    def set(self, value: Any) -> None:
        self.seq[self.index] = value

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, ItemRef) and other.seq is self.seq
                and other.index == self.index)

    def __hash__(self) -> int:
        return hash((id(self.seq), self.index))


def with_fields(obj: Any, **fields: Any) -> Any:
    """``obj`` with the given attributes set (struct and FB instance initialisers)."""
    for name, value in fields.items():
        setattr(obj, name, value)
    return obj
