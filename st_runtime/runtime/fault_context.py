"""Where in the machine a run-time fault happened: the ST call path of the instances whose
code was running (`Control.Regulator.fbPI`), read from the fault's traceback.

The generated code runs each POU body as a method of its instance's object, so the
traceback's frames of the generated module hold, from the outside in, the program
instance and the FB instances it called into. Each inner instance is found among the
variables of the one around it (an FB of an array by its index). This module only reads
objects; it runs no ST code and changes nothing.
"""

from __future__ import annotations

import traceback
from typing import Any, Iterable, Optional

from ..compiler.code import GENERATED_FILE, py_name
from ..semantics import types as T


def call_path(tb: Any, program: Any) -> Optional[str]:
    """The instance path of the innermost running instance (`Control.Regulator.fbPI`,
    `Main.axes[2]`), from the traceback `tb` of a fault of `program` (a runtime
    `Program`). None when no program instance's frame is in the traceback (code run
    while the instances are made, say). An instance not found among the variables of the
    one around it (reached through a pointer or a reference) ends the path with `^`."""
    programs = {id(obj): (name, pou) for name, (pou, obj) in program.instances.items()}
    selves = _instances(frame for frame, _ in traceback.walk_tb(tb)
                        if frame.f_code.co_filename == GENERATED_FILE)
    path: list[str] = []
    outer: Any = None
    outer_pou: Any = None
    for obj in selves:
        if outer is None:
            if id(obj) not in programs:
                continue          # a frame outside any program instance
            name, outer_pou = programs[id(obj)]
        else:
            found = _member(outer, outer_pou, obj)
            if found is None:
                path.append("^")
                break
            name, outer_pou = found
        path.append(name)
        outer = obj
    return ".".join(path) or None


def _instances(frames: Iterable[Any]) -> list[Any]:
    """The `self` of each generated frame, outermost first, each object once (a
    method's frame has its FB's own)."""
    out: list[Any] = []
    for frame in frames:
        obj = frame.f_locals.get("self")
        if obj is not None and (not out or out[-1] is not obj):
            out.append(obj)
    return out


def _member(outer: Any, pou: Any, inner: Any) -> Optional[tuple[str, Any]]:
    """The name of the variable of `outer` (an instance of `pou`, or None if unknown)
    that holds `inner` (`fbPI`, `axes[2]`, with the array's own bounds), and `inner`'s
    POU; by the generated attributes when the declarations do not say (an inherited
    variable), with positions from 0."""
    for var in (getattr(pou, "vars", {}) or {}).values():
        value = getattr(outer, py_name(var.name), None)
        declared = T.strip(var.type)
        if value is inner:
            return var.name, getattr(declared, "pou", None)
        if isinstance(value, list) and isinstance(declared, T.ArrayType):
            index = _index_in(value, inner)
            if index is not None:
                lows = [low or 0 for low, _ in declared.dims]
                shown = ", ".join(str(i + low) for i, low in zip(index, lows))
                return f"{var.name}[{shown}]", getattr(T.strip(declared.element), "pou", None)
    for slot in _slots(type(outer)):
        value = getattr(outer, slot, None)
        name = slot[:-3] if slot.endswith("__k") else slot     # a keyword's name + __k
        if value is inner:
            return name, None
        if isinstance(value, list):
            index = _index_in(value, inner)
            if index is not None:
                return f"{name}[{', '.join(map(str, index))}]", None
    return None


def _index_in(values: list, inner: Any) -> Optional[list[int]]:
    """`inner`'s positions in a (nested) list of FB instances, from 0."""
    for i, value in enumerate(values):
        if value is inner:
            return [i]
        if isinstance(value, list):
            deeper = _index_in(value, inner)
            if deeper is not None:
                return [i, *deeper]
    return None


def _slots(cls: type) -> list[str]:
    names: list[str] = []
    for klass in cls.__mro__:
        names.extend(getattr(klass, "__slots__", ()))
    return names
