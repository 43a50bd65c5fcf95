"""Where the rules run: `Context` (the POU a body belongs to, loop nesting, the result
name), `RuleBase` (the state every rule set shares: scope, side tables, diagnostics), and
the pseudo-symbols of the global scope and of EN/ENO.

Owns no rule; it must not import the rule modules (they all import it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional

from ...diagnostics import Diagnostic, error
from ...source import Span
from .. import types as T
from ..index import GlobalScope, Indexer, PouSymbol, VarSymbol


@dataclass
class Context:
    """Where a body is being checked: the POU whose variables are visible, the FB for
    THIS/SUPER, the name that denotes the result value, and loop nesting."""

    pou: PouSymbol
    fb: Optional[PouSymbol]
    result_name: Optional[str] = None
    result_type: T.Type = T.VOID
    loops: int = 0
    in_function: bool = False


class RuleBase:
    """The state the rule mixins share: the indexed scope, the side tables they fill
    (type and symbol of each node, by `id()`), and the diagnostics they report."""

    def __init__(self, scope: GlobalScope, indexer: Indexer):
        self.scope = scope
        self.indexer = indexer
        self.diags: list[Diagnostic] = []
        self.types: dict[int, T.Type] = {}
        self.symbols: dict[int, Any] = {}

    def err(self, code: str, span: Span, message: str, *notes: str) -> None:
        """Report an error."""
        self.diags.append(error(code, span, message, *notes))


GLOBAL_POU = PouSymbol("GLOBAL", "<globals>", Span("<globals>", 0, 0, 0, 0))

# EN and ENO, which every call of a FUNCTION, METHOD, FB or PROGRAM may give (IEC
# 61131-3 execution control) unless the POU declares variables of these names.
EXECUTION_CONTROL = {name: VarSymbol(name, T.BOOL, section, GLOBAL_POU.span)
                     for name, section in (("EN", "VAR_INPUT"), ("ENO", "VAR_OUTPUT"))}
