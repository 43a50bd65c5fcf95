"""Global variable lists by name: `GVL_Main.x` in the code is the global `x` of the list
`GVL_Main` (a TwinCAT `.TcGVL` file names its list).

The parser cannot tell `GVL_Main.x` from a member of a variable `GVL_Main`; once every
file is parsed the names of the lists are known, and `qualify` rewrites each such
member access into a `QualifiedName`, a `Name` that the checker resolves among the
list's globals and that everything after it treats as the variable it names. Without
named lists the units are returned as they are, untouched.
"""

from __future__ import annotations

from dataclasses import fields, replace
from typing import Any

from ..frontend import ast as A


def qualify(units: list[A.CompilationUnit]) -> list[A.CompilationUnit]:
    """The units with every `List.x` of a named global variable list as a QualifiedName."""
    names = {item.namespace.upper() for unit in units for item in unit.items
             if isinstance(item, A.GlobalVarDecl) and item.namespace}
    if not names:
        return units
    return [_rewritten(unit, names) for unit in units]


def _rewritten(node: Any, names: set[str]) -> Any:
    """`node` with its qualified accesses rewritten; the very same object where nothing
    in it changes."""
    if isinstance(node, A.Member) and type(node.base) is A.Name and \
            node.base.name.upper() in names:
        return A.QualifiedName(node.name, node.base.name, span=node.span)
    if isinstance(node, tuple):
        items = tuple(_rewritten(item, names) for item in node)
        return node if all(a is b for a, b in zip(items, node)) else items
    if not isinstance(node, A.Node):
        return node
    changes = {}
    for f in fields(node):
        if f.name == "span":
            continue
        value = getattr(node, f.name)
        if isinstance(value, (A.Node, tuple)):
            new = _rewritten(value, names)
            if new is not value:
                changes[f.name] = new
    return replace(node, **changes) if changes else node
