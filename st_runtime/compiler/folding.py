"""Constant folding on generated text, and the inline integer wrap.

Where an operand's Python text is a number literal, the generator computes at compile time
what the generated code would compute at run time: the arithmetic of two literals, a type
conversion of a literal (by the run time's own converter, so the two cannot differ), a BCD
conversion of a constant. `wrap_text` writes the wrap of an integer to a width inline.

Functions of text and types only: no generator state, no emitted lines. A fold that would
fault or overflow returns None and leaves the work to the run time, which reports it where
it happens.
"""

from __future__ import annotations

import math
import re
from typing import Any, Optional

from ..semantics import types as T
from ..runtime.values import to_real, wrap_signed, wrap_unsigned
from .code import Code
from .facts import int_bits, magnitude_bits
from .stdlib.functions import bcd_to_int, int_to_bcd


def bcd_conversion(kind: str, value: Code, source: T.Type, target: T.Type) -> Code:
    """A from_bcd conversion (the decimal digits of a bit string as an integer, -1 where a
    nibble is no digit) or a to_bcd one (an integer as decimal digits in the target's
    width, all ones where it has none), computed here for a constant argument."""
    width, signed = int_bits(target)
    literal = value.text.strip("()")
    if INTEGER_TEXT.fullmatch(literal):
        number = int(literal)
        result = int_to_bcd(number, width) if kind == "to_bcd" else bcd_to_int(number)
        result = (wrap_signed(width) if signed else wrap_unsigned(width))(result)
        return Code(repr(result) if result >= 0 else f"({result!r})",
                    max(1, abs(result).bit_length()), simple=True, nonneg=result >= 0)
    if kind == "to_bcd":
        return Code(f"SF.int_to_bcd({value.text}, {width})", width, nonneg=True)
    text = f"SF.bcd_to_int({value.text})"
    largest = 10**(int_bits(source)[0] // 4) - 1
    if signed and largest.bit_length() < width:
        return Code(text, largest.bit_length())
    # A decoded value the target cannot hold (or -1 in an unsigned one) wraps into it.
    return Code(wrap_text(text, width, signed), magnitude_bits(target))


def folded_real(left: str, op: str, right: str, single: bool) -> Optional[Code]:
    """`left op right` of two number literals, computed here as the generated code would
    compute it: in double precision, and then rounded to single precision when `single`
    (a REAL operation: `TIME_TO_REAL(T#50ms) / 1000.0` becomes the REAL 0.05). A result
    beyond the type's range is its infinity, as the FPU gives it (`REAL#3.0E38 * 10.0`);
    None unless both are literals, and for a division by zero (left to the run time)."""
    a, b = number_literal(left), number_literal(right)
    if a is None or b is None or (op == "/" and b == 0.0):
        return None
    value = a + b if op == "+" else a - b if op == "-" else a * b if op == "*" else a / b
    if single:
        value = to_real(value)
    return Code(real_text(value), 0, simple=True, single=to_real(value) == value)


def real_text(value: float) -> str:
    """The Python text of a REAL or LREAL constant: its repr (in parentheses when it is
    negative), or the prelude's names of the infinities and NaN, which have no literal."""
    if math.isnan(value):
        return "rt__nan"
    if math.isinf(value):
        return "rt__inf" if value > 0 else "(-rt__inf)"
    return repr(value) if value >= 0 else f"({value!r})"


FOLDABLE_CATEGORIES = ("bool", "signed", "unsigned", "bits", "real", "time")


def folded_conversion(text: str, source: T.Type, target: T.Type, source_name: str,
                       target_name: str) -> Optional[Code]:
    """A conversion of a number literal between numeric, bit string and time types,
    computed here by the run time's own converter (`TIME_TO_REAL(CONTROL_PERIOD)`, the
    constant inlined as 50, becomes 50.0); None for anything else."""
    if not (isinstance(source, T.Elementary) and isinstance(target, T.Elementary)
            and source.category in FOLDABLE_CATEGORIES and target.category in FOLDABLE_CATEGORIES):
        return None
    literal: Any = number_literal(text)
    if literal is None:
        return None
    if source.category != "real":
        digits = text.strip("()")
        if not INTEGER_TEXT.fullmatch(digits):
            return None
        literal = int(digits)     # exactly: a LINT beyond 2**53 is no float
    from .stdlib.functions import conversion

    try:
        value = conversion(source_name, target_name)(literal)
    except (ArithmeticError, ValueError):
        return None     # left to the run time, which reports it where it happens
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, bool):
        return Code(repr(value), 1, simple=True, nonneg=True)
    shown = repr(value) if value >= 0 else f"({value!r})"
    if isinstance(value, float):
        return Code(shown, 0, simple=True, single=target.bits == 32)
    return Code(shown, max(1, abs(value).bit_length()), simple=True, nonneg=value >= 0)


INTEGER_TEXT = re.compile(r"-?\d+")


NUMBER_TEXT = re.compile(r"\(?-?(?:\d+\.?\d*(?:e[+-]?\d+)?|\.\d+(?:e[+-]?\d+)?)\)?", re.IGNORECASE)


def number_literal(text: str) -> Optional[float]:
    """The value of Python text that is a number literal (`10.0`, `(-5)`, `1e-05`), else
    None."""
    if not NUMBER_TEXT.fullmatch(text) or text.count("(") != text.count(")"):
        return None
    return float(text.strip("()"))


def is_single_literal(text: str) -> bool:
    """Whether `text` is a number literal that a REAL holds exactly (10.0, not 0.1)."""
    value = number_literal(text)
    return value is not None and to_real(value) == value


def wrap_text(text: str, width: int, signed: bool) -> str:
    """Python text wrapping the integer `text` to `width` bits. Written inline rather than
    as a call: a store that may overflow pays two operators instead of a function call.

    A signed wrap tests the range first and only folds a value that is outside it: two
    comparisons of the usual in-range value cost about 40 % less than the add-and-mask.
    One temporary name serves every wrap, nested ones too: an inner wrap has produced
    its value before the outer one assigns the name."""
    mask = (1 << width) - 1
    if signed:
        half = 1 << (width - 1)
        return (f"(w__ if {-half} <= (w__ := {text}) <= {half - 1} "
                f"else ((w__ + {half}) & {mask}) - {half})")
    return f"(({text}) & {mask})"
