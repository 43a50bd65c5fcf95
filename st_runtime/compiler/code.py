"""What generated code is made of, shared by every part of the generator.

`Code` is a Python expression with what is known of its value (magnitude bits, a wrap
pending, a string's longest length...); `Scope` says how ST variables map to Python where
code is being generated; `ModuleCode` is the generator's result; `CompileError` a construct
the checker accepts and the engine cannot run; `py_name` the Python name of an ST name.

Data and naming only: nothing here emits code or reads the checked program.
"""

from __future__ import annotations

import keyword
from dataclasses import dataclass, field
from typing import Any, Optional

from ..semantics.index import PouSymbol, VarSymbol
from ..source import Span


# Width of the intermediate results of integer arithmetic: CODESYS computes in the target's
# register width (32 bits on x86/ARM, 64 on x64) and truncates only on store.
REGISTER_BITS = 32


class CompileError(Exception):
    """A construct the checker accepts but the engine cannot run; carries a span."""

    def __init__(self, span: Span, message: str):
        super().__init__(message)
        self.span = span
        self.message = message


# The result variable of a FUNCTION or METHOD whose address its body takes lives in a
# cell (a reference can reach it); its value is then this lvalue.
BOXED_RESULT = "result__.value"

# The file name the generated module is compiled under: its frames are the ST program's.
GENERATED_FILE = "<stplc generated>"


@dataclass
class ModuleCode:
    """The generated Python module: its source, where each line came from, and the
    sites (ST spans) that run-time checks refer to by number."""

    source: str
    line_spans: list[Optional[Span]]
    sites: list[tuple[Span, str]]
    program_classes: dict[str, str] = field(default_factory=dict)   # PROGRAM name → class
    pou_classes: dict[str, str] = field(default_factory=dict)       # FB/PROGRAM → class


def py_name(name: str) -> str:
    """The Python identifier for an ST identifier (a Python keyword gets a suffix)."""
    if keyword.iskeyword(name) or keyword.issoftkeyword(name) or name in ("self", "G"):
        return name + "__k"
    if name.startswith("%"):             # a direct address's variable: %IX0.1 is AT__IX0_1
        return "AT__" + name[1:].replace(".", "_")
    if "." in name:                      # a qualified_only list's global: GVL.x is GVL__x
        return name.replace(".", "__")
    return name


@dataclass
class Code:
    """A generated Python expression, with the number of magnitude bits its integer
    value may need (so that stores and registers wrap only where overflow is possible)."""

    text: str
    bits: int = 0
    simple: bool = False   # a name, attribute or literal: cheap and safe to evaluate twice
    # (width, signed) when the value is only right modulo 2**width: a chain of + - * keeps
    # it unwrapped and one wrap at the end (or the store's own wrap) makes it exact.
    pending: Optional[tuple[int, bool]] = None
    strlen: Optional[int] = None   # the longest a STRING value can be, when known
    nonneg: bool = False           # the integer value is known to be >= 0
    single: bool = False           # a value a REAL holds exactly: a REAL store keeps it as is
    # "+" when the text is `(a + b)` or `(a - b)` as generated, "*" for `(a * b)`: a chain
    # of the same level on its left needs no parentheses of its own.
    level: str = ""


@dataclass
class Scope:
    """Where code is being generated: how ST variables map to Python expressions."""

    pou: Optional[PouSymbol]          # the POU (or method) whose body this is
    fb: Optional[PouSymbol] = None    # the FB/PROGRAM `self` stands for
    locals: set[int] = field(default_factory=set)   # ids of VarSymbols held as Python locals
    result: Optional[str] = None      # Python lvalue of the result variable
    loop_steps: list[Any] = field(default_factory=list)   # per loop: what CONTINUE runs first
    indent: Optional[int] = None   # where the statement being generated goes
    in_function: bool = False
    temp_counter: int = 0
    return_mode: str = "return"   # how RETURN leaves: 'return', 'break' or 'raise'
    boxed: set[int] = field(default_factory=set)   # locals kept in a cell (they are referenced)
    ranges: dict[int, tuple[int, int]] = field(default_factory=dict)   # FOR counters' bounds
    # FOR counters running over a `*` dimension: counter id → that dimension's bounds
    dimension_loops: dict[int, tuple[str, str]] = field(default_factory=dict)
    aliases: dict[int, str] = field(default_factory=dict)   # instance variables held in locals
    # FB instances looked up into a temporary for a call, by the lookup's text: later
    # reads of their outputs use the temporary (see Generator._remember_instance)
    instance_temps: dict[str, tuple[str, list[VarSymbol]]] = field(default_factory=dict)

    def temp(self) -> str:
        """A fresh Python local name."""
        self.temp_counter += 1
        return f"t__{self.temp_counter}"
