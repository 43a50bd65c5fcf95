"""How diagnostics name things: a type with its article, a type's range, a conversion
function's name, what a symbol is, an expression's short text, and the hint for an
operator that does not apply.

Pure functions that build message text: they must not decide what is an error.
"""

from __future__ import annotations

from typing import Any

from ...frontend import ast as A
from ...frontend.printer import format_expr
from .. import types as T
from ..index import PouSymbol
from .type_rules import LOGIC_OPS, is_numeric


def an(t: T.Type, capital: bool = False) -> str:
    """`t` with an indefinite article, for messages ('an INT', 'a REAL', 'the integer 5')."""
    if isinstance(t, T.IntLiteralType):
        text = f"the integer {t.value}" if t.value is not None else "an integer constant"
    elif isinstance(t, T.RealLiteralType):
        text = "a real constant"
    else:
        name = str(t)
        text = f"{'an' if name[:1] in 'AEIO' else 'a'} {name}"
    return text[0].upper() + text[1:] if capital else text


def range_text(t: T.Type) -> str:
    """The values `t` holds, `low..high`, for messages (the type's name if unbounded)."""
    if isinstance(t, T.SubrangeType):
        return f"{t.low}..{t.high}"
    s = T.strip(t)
    if isinstance(s, T.Elementary):
        lo, hi = s.range
        return f"{lo}..{hi}"
    return str(t)


def conversion_name(source: T.Type, target: T.Type) -> str:
    """The name of the standard conversion from `source` to `target` (`INT_TO_REAL`)."""
    return f"{T.strip(source)}_TO_{T.strip(target)}"


def describe_symbol(sym: Any) -> str:
    """What a symbol that is not a variable is, for messages ("the function 'F'")."""
    if isinstance(sym, PouSymbol):
        kinds = {"FUNCTION": "function", "FUNCTION_BLOCK": "function block type",
                 "PROGRAM": "program", "INTERFACE": "interface", "METHOD": "method"}
        return f"the {kinds.get(sym.kind, sym.kind.lower())} '{sym.name}'"
    if isinstance(sym, tuple) and isinstance(sym[0], T.EnumType):
        return f"a value of the enumeration {sym[0].name}"
    return "not a variable"


def expr_text(e: A.Expr) -> str:
    """Short source-like text of an expression, for messages."""
    text = format_expr(e)
    return text if len(text) <= 40 else text[:37] + "..."


def binary_hint(op: str, a: T.Type, b: T.Type) -> tuple[str, ...]:
    """The note for an operator `op` that cannot combine `a` and `b`: how to fix it."""
    strict = next((t for t in (a, b) if isinstance(t, T.EnumType) and t.strict), None)
    if strict is not None:
        return (f"{strict.name} has {{attribute 'strict'}}: convert it explicitly, e.g. "
                f"TO_{strict.base.name}",)
    if op in LOGIC_OPS and (a is T.BOOL) != (b is T.BOOL):
        return ("both operands must be BOOL, or both integers/bit strings",)
    if is_numeric(a) and is_numeric(b):
        return (f"convert one side explicitly, e.g. {T.concrete(a)}_TO_{T.concrete(b)}",)
    return ()
