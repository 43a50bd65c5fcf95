"""Structured Text for the reference model's expressions, and statement sequences.

`render` gives an expression's ST with the parentheses precedence needs, `program` a
PROGRAM Main that stores one expression (`iec_model`) into `r`. Statement sequences
(`Assign`, `ForLoop`) run in the model with `execute` and render with `program_text`; a
FOR counter's value after its loop is implementation-defined (issue 19). Nothing here
imports the engine.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Union

from iec_model import (Bin, Call, Cmp, Conv, Expr, IntLit, Logic, Neg, Not, Paren, RealLit,
                       TypedLit, Var, map_vars, store, variables)
from iec_numbers import BOOL, IecType


# ------------------------------------------------------------------ Structured Text


_PRECEDENCE = {"OR": 1, "OR_ELSE": 1, "XOR": 2, "AND": 3, "AND_THEN": 3,
               "=": 4, "<>": 4, "<": 5, ">": 5, "<=": 5, ">=": 5,
               "+": 6, "-": 6, "*": 7, "/": 7, "MOD": 7}
_UNARY = 8
_PRIMARY = 9


def _precedence(e: Expr) -> int:
    if isinstance(e, (Bin, Cmp, Logic)):
        return _PRECEDENCE[e.op]
    if isinstance(e, (Neg, Not)):
        return _UNARY
    if isinstance(e, IntLit) and e.value < 0:
        return _UNARY
    return _PRIMARY


def render(e: Expr) -> str:
    """ST source for `e`, with the parentheses precedence needs (plus any `Paren`)."""
    if isinstance(e, Paren):
        return f"({render(e.inner)})"
    if isinstance(e, Var):
        return e.name
    if isinstance(e, IntLit):
        return str(e.value)
    if isinstance(e, RealLit):
        return e.text
    if isinstance(e, TypedLit):
        return f"{e.type.name}#{e.text}"
    if isinstance(e, Call):
        return f"{e.name}({', '.join(render(a) for a in e.args)})"
    if isinstance(e, Neg):
        return "-" + _operand(e.operand, _PRIMARY)
    if isinstance(e, Not):
        return "NOT " + _operand(e.operand, _PRIMARY)
    if isinstance(e, Conv):
        return f"{e.source.name}_TO_{e.target.name}({render(e.arg)})"
    if isinstance(e, (Bin, Cmp, Logic)):
        p = _PRECEDENCE[e.op]
        left_needs = p if not isinstance(e, Cmp) else p + 1     # no chained comparisons
        right_needs = p + 1
        return f"{_operand(e.left, left_needs)} {e.op} {_operand(e.right, right_needs)}"
    raise TypeError(e)


def _operand(e: Expr, needed: int) -> str:
    text = render(e)
    return text if _precedence(e) >= needed else f"({text})"


def real_text(x: float) -> str:
    """An ST literal (without sign) that reads back as exactly the float `x`."""
    text = repr(abs(x))
    if "e" in text or "E" in text:
        mantissa, exponent = text.lower().split("e")
        if "." not in mantissa:
            mantissa += ".0"
        return f"{mantissa}E{int(exponent)}"
    if "." not in text:
        text += ".0"
    return text


def init_text(v: Var) -> str:
    if v.text is not None:
        return v.text
    if v.type == BOOL:
        return "TRUE" if v.init else "FALSE"
    if v.type.is_real:
        text = real_text(float(v.init))
        return "-" + text if math.copysign(1.0, v.init) < 0 else text
    return str(v.init)


def program(e: Expr, target: IecType) -> str:
    """A PROGRAM Main that declares the variables of `e` and stores `e` into `r`."""
    decls = [f"    {v.name} : {v.type.name} := {init_text(v)};" for v in variables(e)]
    return ("PROGRAM Main\nVAR\n" + "\n".join(decls) + f"\n    r : {target.name};\nEND_VAR\n"
            f"r := {render(e)};\nEND_PROGRAM\n")


# ------------------------------------------------------------------ statement sequences


@dataclass(frozen=True)
class Assign:
    """`target := value;`"""
    target: Var
    value: Expr


@dataclass(frozen=True)
class ForLoop:
    """`FOR counter := start TO stop DO body END_FOR;` (step 1, start <= stop, the body does
    not assign the counter)."""
    counter: Var
    start: int
    stop: int
    body: tuple


Statement = Union[Assign, ForLoop]


def bind(e: Expr, env: dict) -> Expr:
    """`e` with each variable's value taken from `env` (name -> current value)."""
    return map_vars(e, lambda v: dataclasses.replace(v, init=env[v.name])
                    if v.name in env else v)


def execute(declared: list[Var], statements: list[Statement]) -> dict:
    """The value of every declared variable after one run of `statements` (raises
    ModelFault / Unspecified). A FOR counter's value after its loop is implementation-
    defined (issue 19): it is None here."""
    env = {v.name: v.init for v in declared}
    for s in statements:
        _execute(s, env)
    return env


def _execute(s: Statement, env: dict) -> None:
    if isinstance(s, Assign):
        env[s.target.name] = store(bind(s.value, env), s.target.type)
        return
    for i in range(s.start, s.stop + 1):
        env[s.counter.name] = i
        for b in s.body:
            _execute(b, env)
    env[s.counter.name] = None


def statement_text(s: Statement, indent: str = "") -> str:
    if isinstance(s, Assign):
        return f"{indent}{s.target.name} := {render(s.value)};"
    body = "\n".join(statement_text(b, indent + "    ") for b in s.body)
    return (f"{indent}FOR {s.counter.name} := {s.start} TO {s.stop} DO\n{body}\n"
            f"{indent}END_FOR;")


def program_text(declared: list[Var], statements: list[Statement]) -> str:
    """A PROGRAM Main declaring `declared` (with their initial values) and running
    `statements`."""
    decls = [f"    {v.name} : {v.type.name} := {init_text(v)};" for v in declared]
    body = "\n".join(statement_text(s) for s in statements)
    return "PROGRAM Main\nVAR\n" + "\n".join(decls) + f"\nEND_VAR\n{body}\nEND_PROGRAM\n"
