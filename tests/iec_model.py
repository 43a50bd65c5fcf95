"""An independent reference model of IEC 61131-3 arithmetic, for the differential tests.

Nothing here imports the engine: wrapping, truncating division, MOD, single-precision
rounding, the standard functions and REAL-to-integer rounding are written out from the
semantics the project has decided on (DESIGN.md "Semantics" and issue 19, "Bit-exact
numerics"):

- Integer stores wrap to the declared width (two's complement for signed types, modulo
  2**n for unsigned types).
- Intermediate integer results live in a register, as CODESYS computes them on x86/ARM:
  an operation whose type is 32 bits or narrower is computed in 32-bit two's complement;
  the unsigned 32-bit type (UDINT) is computed modulo 2**32; LINT wraps at 64 bits signed,
  ULINT modulo 2**64. Only a store (or a function input, below) truncates to a width.
- The type of a binary operation is the least type both operand types widen to (IEC's
  implicit-conversion table); an untyped literal takes the type of the other operand.
- `/` truncates toward zero, MOD takes the sign of the dividend, and an integer division or
  MOD by zero is a fault. Real division is IEEE (x/0 = ±inf, 0/0 = NaN).
- "REAL is IEEE single precision, as the PLC's FPU computes it: every operation and every
  standard function's REAL result rounds to single precision" (DESIGN.md; issue 19: SSE/VFP
  single instructions, C `float`). So every REAL +, -, *, / is an IEEE single operation
  (computed here with numpy.float32), its result beyond FLT_MAX is ±inf; unary minus is
  exact. LREAL is IEEE double. REAL op LREAL is an LREAL operation on the REAL value widened
  (exactly). A REAL literal is the single nearest its decimal text (±inf beyond the range),
  an LREAL one the double nearest; a typed literal `REAL#1.5` is a REAL constant, and a
  constant expression has the value it has at run time.
- "A function input is a store into its type": the input type of MIN, MAX, LIMIT, SEL, MUX,
  MOVE and ABS is the common type of their (shared) arguments (IEC's generic ANY_NUM /
  ANY_ELEMENTARY resolution: the least type all argument types widen to, untyped literals
  adapting); each argument is computed by the register rule above and then stored into
  that type (a narrow integer wraps, an integer given to a real input becomes that real:
  0 is 0.0, a real rounds) before the function sees it. A
  function's result is a value of its type (ABS(INT#-32768) is -32768). A conversion
  `X_TO_Y(e)` stores `e` into X first. SQRT, EXP, SIN, ATAN of a REAL (or of an integer
  that widens to REAL) give the single nearest the exact result (SQRT exactly; the others
  through the double libm result); of an LREAL (or DINT, UDINT) a double.
- LIMIT(MN, IN, MX) is MIN(MAX(IN, MN), MX) (CODESYS and IEC define it so). SEL and MUX
  give the selected input; a fault in an input they do not select is `Unspecified` (CODESYS
  computes only the selected input's expression; stplc computes them all), and so is MUX
  with K outside 0..n-1 (CODESYS passes the last input on; stplc faults, docs/running.md).
- REAL_TO_<int> rounds to nearest with halves away from zero (CODESYS); NaN, infinities and
  values outside the target range are platform-dependent (`Unspecified`), and so are MIN,
  MAX and LIMIT of NaN or of +0.0 against -0.0.
- AND, OR and XOR evaluate both operands; AND_THEN and OR_ELSE short-circuit.

Expressions are small immutable trees (`Var`, `IntLit`, `RealLit`, `TypedLit`, `Neg`,
`Bin`, `Cmp`, `Logic`, `Not`, `Conv`, `Call`); `type_of` gives a tree's IEC type, `evaluate`
its value, `store` the value a target variable holds afterwards, and `render` its
Structured Text. Statement sequences (`Assign`, `ForLoop`) run with `execute` and render
with `program_text`.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction
from typing import Callable, Optional, Union

import numpy as np


# ------------------------------------------------------------------ types


@dataclass(frozen=True)
class IecType:
    name: str
    kind: str          # 'signed', 'unsigned', 'real' or 'bool'
    bits: int

    @property
    def is_int(self) -> bool:
        return self.kind in ("signed", "unsigned")

    @property
    def is_real(self) -> bool:
        return self.kind == "real"

    @property
    def signed(self) -> bool:
        return self.kind == "signed"

    @property
    def low(self) -> int:
        return -(1 << (self.bits - 1)) if self.signed else 0

    @property
    def high(self) -> int:
        return (1 << (self.bits - 1)) - 1 if self.signed else (1 << self.bits) - 1

    def fits(self, value: int) -> bool:
        return self.low <= value <= self.high

    def __str__(self) -> str:
        return self.name


SINT = IecType("SINT", "signed", 8)
INT = IecType("INT", "signed", 16)
DINT = IecType("DINT", "signed", 32)
LINT = IecType("LINT", "signed", 64)
USINT = IecType("USINT", "unsigned", 8)
UINT = IecType("UINT", "unsigned", 16)
UDINT = IecType("UDINT", "unsigned", 32)
ULINT = IecType("ULINT", "unsigned", 64)
REAL = IecType("REAL", "real", 32)
LREAL = IecType("LREAL", "real", 64)
BOOL = IecType("BOOL", "bool", 1)

INT_TYPES = (SINT, INT, DINT, LINT, USINT, UINT, UDINT, ULINT)
REAL_TYPES = (REAL, LREAL)
NUMERIC_TYPES = INT_TYPES + REAL_TYPES
BY_NAME = {t.name: t for t in NUMERIC_TYPES + (BOOL,)}

# IEC 61131-3 (3rd edition) implicit conversions among the types used here.
_IMPLICIT = {
    SINT: (INT, DINT, LINT, REAL, LREAL),
    INT: (DINT, LINT, REAL, LREAL),
    DINT: (LINT, LREAL),
    LINT: (),
    USINT: (UINT, UDINT, ULINT, INT, DINT, LINT, REAL, LREAL),
    UINT: (UDINT, ULINT, DINT, LINT, REAL, LREAL),
    UDINT: (ULINT, LINT, LREAL),
    ULINT: (),
    REAL: (LREAL,),
    LREAL: (),
}


def widens(source: IecType, target: IecType) -> bool:
    """True when a `source` value converts implicitly to `target` (or they are equal)."""
    return source == target or target in _IMPLICIT.get(source, ())


def join(a: IecType, b: IecType) -> Optional[IecType]:
    """The least type both `a` and `b` widen to (integers meet in an integer type), or None."""
    pool = INT_TYPES if a.is_int and b.is_int else NUMERIC_TYPES
    common = [t for t in pool if widens(a, t) and widens(b, t)]
    least = [t for t in common if all(widens(t, u) for u in common)]
    return least[0] if least else None


# ------------------------------------------------------------------ arithmetic


class ModelFault(Exception):
    """The model predicts a run-time fault (integer division or MOD by zero)."""


class Unspecified(Exception):
    """The result is platform-dependent (REAL_TO_INT of NaN, ±inf or out of range, MAX of
    NaN, MUX with a negative K)."""


def wrap(value: int, bits: int, signed: bool) -> int:
    """`value` reduced modulo 2**bits, in the signed (two's complement) or unsigned range."""
    modulus = 1 << bits
    value %= modulus
    if signed and value >= modulus >> 1:
        value -= modulus
    return value


# How USINT and UINT operations are computed. The decision reads "computed in 32-bit two's
# complement (for unsigned 32-bit types: modulo 2**32)": USINT/UINT operands are promoted
# to a signed 32-bit register, as C promotes unsigned char/short to int. Setting this to
# False models the other conceivable reading (every unsigned type modulo 2**32).
NARROW_UNSIGNED_IN_SIGNED_REGISTER = True


def register(t: IecType) -> tuple[int, bool]:
    """(width, signed) of the register an operation of integer type `t` is computed in."""
    if t.bits <= 32:
        if t.kind == "unsigned":
            return 32, t.bits < 32 and NARROW_UNSIGNED_IN_SIGNED_REGISTER
        return 32, True
    return 64, t.signed


def to_register(value: int, t: IecType) -> int:
    width, signed = register(t)
    return wrap(value, width, signed)


def truncating_div(a: int, b: int) -> int:
    """a / b rounded toward zero (exact for any size of integer)."""
    if b == 0:
        raise ModelFault("division by zero")
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def iec_mod(a: int, b: int) -> int:
    """a MOD b with the sign of the dividend: a = (a / b) * b + a MOD b."""
    if b == 0:
        raise ModelFault("MOD by zero")
    r = abs(a) % abs(b)
    return r if a >= 0 else -r


_F32_MANTISSA = 24
_F32_MIN_QUANTUM = -149          # exponent of the smallest subnormal
_F32_OVERFLOW = Fraction(2) ** 128
_FLT_MAX = 3.4028234663852886e38


def f32(x: Union[float, int, Fraction]) -> float:
    """The IEEE single-precision value nearest `x` (ties to even; beyond the range ±inf)."""
    if isinstance(x, float):
        if math.isnan(x) or math.isinf(x):
            return x
        if x == 0:
            return x            # keeps the sign of zero
        if abs(x) <= _FLT_MAX and float(np.float32(x)) == x:
            return x            # already a single (a shortcut: the rounding below is exact)
    exact = Fraction(x)
    if exact == 0:
        return 0.0
    negative = exact < 0
    magnitude = -exact if negative else exact
    # e such that 2**(e-1) <= magnitude < 2**e
    e = magnitude.numerator.bit_length() - magnitude.denominator.bit_length()
    if Fraction(2) ** e <= magnitude:
        e += 1
    elif Fraction(2) ** (e - 1) > magnitude:
        e -= 1
    quantum = max(e - _F32_MANTISSA, _F32_MIN_QUANTUM)
    scaled = magnitude / (Fraction(2) ** quantum)
    n = math.floor(scaled)
    rest = scaled - n
    if rest > Fraction(1, 2) or (rest == Fraction(1, 2) and n % 2 == 1):
        n += 1
    value = Fraction(n) * Fraction(2) ** quantum
    if value >= _F32_OVERFLOW:
        result = math.inf
    else:
        result = float(value)          # exact: at most 24 significant bits
    return -result if negative else result


def ieee_div(a: float, b: float) -> float:
    """IEEE double division, x/0 giving ±inf and 0/0 (or NaN/0) NaN."""
    if b == 0:
        if a == 0 or math.isnan(a):
            return math.nan
        negative = (math.copysign(1.0, a) < 0) != (math.copysign(1.0, b) < 0)
        return -math.inf if negative else math.inf
    return a / b


def is_single(x: float) -> bool:
    """True when the float `x` is a value a REAL holds (NaN and ±inf included)."""
    return math.isnan(x) or float(np.float32(x)) == x


def real_arith(op: str, a: float, b: float, t: IecType) -> float:
    """`a op b` as an operation of real type `t`: one IEEE single-precision operation for
    REAL (numpy.float32: the result rounded to nearest-even, beyond FLT_MAX ±inf), one
    double operation for LREAL."""
    if t == LREAL:
        if op == "+":
            return a + b
        if op == "-":
            return a - b
        if op == "*":
            return a * b
        if op == "/":
            return ieee_div(a, b)
        raise ValueError(f"{op} on {t}")
    assert is_single(a) and is_single(b), (a, b)
    x, y = np.float32(a), np.float32(b)
    with np.errstate(all="ignore"):
        if op == "+":
            r = x + y
        elif op == "-":
            r = x - y
        elif op == "*":
            r = x * y
        elif op == "/":
            r = x / y
        else:
            raise ValueError(f"{op} on {t}")
    assert r.dtype == np.float32
    return float(r)


def _libm(name: str, x: float) -> float:
    """The double result of a standard function, IEEE style (NaN or ±inf, no exception)."""
    if math.isnan(x):
        return x
    if name == "SQRT":
        return math.nan if x < 0 else math.sqrt(x)
    if name == "EXP":
        try:
            return math.exp(x)
        except OverflowError:
            return math.inf
    if name == "SIN":
        return math.nan if math.isinf(x) else math.sin(x)
    if name == "ATAN":
        return math.atan(x)
    raise ValueError(name)


def real_function(name: str, x: float, t: IecType) -> float:
    """SQRT/EXP/SIN/ATAN of `x` with result type `t`: for REAL the single nearest the
    exact result (SQRT as the FPU's single square root, correctly rounded; the others
    rounded from the double libm result), for LREAL the double result."""
    if t == LREAL:
        return _libm(name, x)
    assert is_single(x), x
    if name == "SQRT":
        with np.errstate(all="ignore"):
            return float(np.sqrt(np.float32(x)))
    return f32(_libm(name, x))


def round_half_away(x: float) -> int:
    """The integer nearest `x`, halves rounded away from zero (exact)."""
    exact = Fraction(x)
    magnitude = abs(exact)
    n = math.floor(magnitude)
    if magnitude - n >= Fraction(1, 2):
        n += 1
    return -n if exact < 0 else n


# ------------------------------------------------------------------ expression trees


@dataclass(frozen=True)
class Var:
    name: str
    type: IecType
    init: Union[int, float]      # an integer in range, or a float exact in the type
    text: Optional[str] = None   # the initial value as written, if not `init` printed


@dataclass(frozen=True)
class IntLit:
    value: int                   # untyped: takes the type of the other operand


@dataclass(frozen=True)
class RealLit:
    text: str                    # decimal text as written in ST (no sign)


@dataclass(frozen=True)
class TypedLit:
    """A typed real literal, `REAL#1.5` or `LREAL#1.0E300`: a constant of that type."""
    type: IecType
    text: str                    # decimal text (no sign)


@dataclass(frozen=True)
class Neg:
    operand: "Expr"


@dataclass(frozen=True)
class Bin:
    op: str                      # '+', '-', '*', '/', 'MOD'
    left: "Expr"
    right: "Expr"


@dataclass(frozen=True)
class Cmp:
    op: str                      # '=', '<>', '<', '>', '<=', '>='
    left: "Expr"
    right: "Expr"


@dataclass(frozen=True)
class Logic:
    op: str                      # 'AND', 'OR', 'XOR', 'AND_THEN', 'OR_ELSE'
    left: "Expr"
    right: "Expr"


@dataclass(frozen=True)
class Not:
    operand: "Expr"


@dataclass(frozen=True)
class Conv:
    source: IecType
    target: IecType
    arg: "Expr"


@dataclass(frozen=True)
class Call:
    """A call of a standard function with positional arguments: MIN, MAX (2 or more), LIMIT
    (MN, IN, MX), ABS, MOVE, SEL (G, IN0, IN1), MUX (K, IN0, ...), SQRT, EXP, SIN, ATAN."""
    name: str
    args: tuple


@dataclass(frozen=True)
class Paren:
    """Redundant parentheses, as a user may write them; no effect on the value."""
    inner: "Expr"


Expr = Union[Var, IntLit, RealLit, TypedLit, Neg, Bin, Cmp, Logic, Not, Conv, Call, Paren]
LITERALS = (IntLit, RealLit)
SELECTORS = ("SEL", "MUX")                       # the first argument selects
REAL_FUNCTIONS = ("SQRT", "EXP", "SIN", "ATAN")  # IN: ANY_REAL, result the same type
GENERIC_FUNCTIONS = ("MIN", "MAX", "LIMIT", "ABS", "MOVE") + SELECTORS
_ARITY = {"LIMIT": (3, 3), "ABS": (1, 1), "MOVE": (1, 1), "SEL": (3, 3), "MIN": (2, 99),
          "MAX": (2, 99), "MUX": (2, 99), **{n: (1, 1) for n in REAL_FUNCTIONS}}


def is_literal(e: Expr) -> bool:
    """An untyped constant (a literal, possibly negated or parenthesised)."""
    while isinstance(e, (Neg, Paren)):
        e = e.operand if isinstance(e, Neg) else e.inner
    return isinstance(e, LITERALS)


@functools.lru_cache(maxsize=4096)
def real_literal_value(text: str, t: IecType) -> float:
    """The REAL (single nearest, ±inf beyond the range) or LREAL a decimal text denotes."""
    exact = Fraction(Decimal(text))
    if t == REAL:
        return f32(exact)
    try:
        return float(exact)      # correctly rounded
    except OverflowError:
        return math.inf


def literal_int(e: Expr) -> Optional[int]:
    """The value of an untyped integer literal (possibly negated or parenthesised)."""
    sign = 1
    while isinstance(e, (Neg, Paren)):
        if isinstance(e, Neg):
            sign = -sign
            e = e.operand
        else:
            e = e.inner
    return sign * e.value if isinstance(e, IntLit) else None


# ------------------------------------------------------------------ typing


class TypeRuleError(Exception):
    """The expression has no IEC type (the generator should not produce it)."""


def type_of(e: Expr, context: Optional[IecType] = None) -> IecType:
    """The IEC type of `e`; `context` is the type an untyped literal takes."""
    if isinstance(e, Paren):
        return type_of(e.inner, context)
    if isinstance(e, (Var, TypedLit)):
        return e.type
    if isinstance(e, Call):
        return input_type(e)
    if isinstance(e, IntLit):
        if context is None:
            raise TypeRuleError("integer literal without context")
        return context
    if isinstance(e, RealLit):
        if context is None:
            raise TypeRuleError("real literal without context")
        return context if context.is_real else REAL
    if isinstance(e, Neg):
        return type_of(e.operand, context)
    if isinstance(e, Conv):
        return e.target
    if isinstance(e, (Cmp, Logic, Not)):
        return BOOL
    if isinstance(e, Bin):
        return _operand_type(e.left, e.right)
    raise TypeError(e)


def _operand_type(left: Expr, right: Expr) -> IecType:
    """The common type the two operands of a binary operator are computed in."""
    if is_literal(left) and is_literal(right):
        raise TypeRuleError("two untyped constants")
    if is_literal(left):
        return type_of(left, type_of(right))
    if is_literal(right):
        return type_of(right, type_of(left))
    a, b = type_of(left), type_of(right)
    t = join(a, b)
    if t is None:
        raise TypeRuleError(f"no common type for {a} and {b}")
    return t


def shared_args(c: Call) -> tuple:
    """The arguments of `c` that take the common input type (all but SEL's G, MUX's K)."""
    return c.args[1:] if c.name in SELECTORS else c.args


def input_type(c: Call) -> IecType:
    """The type of the inputs (and of the result) of a standard function call: the least
    type all its typed shared arguments widen to (untyped literals adapt to it); for the
    ANY_REAL functions, an integer argument's type promoted to REAL (or LREAL)."""
    low, high = _ARITY[c.name]
    if not low <= len(c.args) <= high:
        raise TypeRuleError(f"{c.name} of {len(c.args)} arguments")
    if c.name == "SEL" and type_of(c.args[0]) != BOOL:
        raise TypeRuleError("SEL needs a BOOL G")
    if c.name == "MUX" and (is_literal(c.args[0]) or not type_of(c.args[0]).is_int):
        raise TypeRuleError("MUX needs an integer variable K")
    if c.name in REAL_FUNCTIONS:
        (arg,) = c.args
        if is_literal(arg):
            raise TypeRuleError(f"{c.name} of a literal")
        a = type_of(arg)
        if a.is_real:
            return a
        if not a.is_int:
            raise TypeRuleError(f"{c.name} of {a}")
        return REAL if widens(a, REAL) else LREAL
    common: Optional[IecType] = None
    typed = []
    for a in shared_args(c):
        if is_literal(a):
            continue
        t = type_of(a)
        if t == BOOL:
            raise TypeRuleError(f"{c.name} of BOOL (not modelled)")
        typed.append(t)
        common = t if common is None else join(common, t)
        if common is None:
            raise TypeRuleError(f"{c.name}: no common type")
    if common is None:
        raise TypeRuleError(f"{c.name} of literals only")
    for a in shared_args(c):
        if not is_literal(a):
            continue
        n = literal_int(a)
        if n is None and not common.is_real:
            raise TypeRuleError(f"{c.name}: real literal among {common} arguments")
        if n is not None and common.is_int and not all(t.fits(n) for t in typed):
            raise TypeRuleError(f"{c.name}: literal {n} does not fit every argument type")
    return common


# ------------------------------------------------------------------ evaluation


def evaluate(e: Expr, t: Optional[IecType] = None) -> Union[int, float, bool]:
    """The value of `e` computed as type `t` (default: its own type). Integer values are
    register contents (see `register`); REAL and LREAL values are Python floats, a REAL
    one always a single-precision value (or ±inf, NaN)."""
    own = type_of(e, t)
    t = own if t is None else t
    if isinstance(e, Paren):
        return evaluate(e.inner, t)
    if isinstance(e, (Cmp, Logic, Not)):
        return _evaluate_bool(e)
    if t.is_real:
        return _as_real(e, own, t)
    return _convert_int(_evaluate_int(e, own), own, t)


def _convert_int(value: int, source: IecType, target: IecType) -> int:
    """Implicit widening of a register value (sign- or zero-extension, no truncation)."""
    if source == target:
        return value
    return to_register(value, target)


def _as_real(e: Expr, own: IecType, t: IecType) -> float:
    """`e` (of type `own`) as an operand of a real operation of type `t`: a REAL value
    widens exactly to LREAL; an integer (register) value converts to the nearest REAL or
    LREAL."""
    if own.is_real:
        return _evaluate_real(e, own)
    value = _evaluate_int(e, own)
    return f32(value) if t == REAL else float(value)


def _evaluate_int(e: Expr, t: IecType) -> int:
    if isinstance(e, Paren):
        return _evaluate_int(e.inner, t)
    if isinstance(e, Var):
        return to_register(e.init, t)
    if isinstance(e, IntLit):
        return to_register(e.value, t)
    if isinstance(e, Neg):
        return to_register(-_evaluate_int(e.operand, t), t)
    if isinstance(e, Conv):
        return _conversion(e)
    if isinstance(e, Call):
        return _call(e)
    if isinstance(e, Bin):
        a = evaluate(e.left, t)
        b = evaluate(e.right, t)
        if e.op == "+":
            v = a + b
        elif e.op == "-":
            v = a - b
        elif e.op == "*":
            v = a * b
        elif e.op == "/":
            v = truncating_div(a, b)
        elif e.op == "MOD":
            v = iec_mod(a, b)
        else:
            raise ValueError(e.op)
        return to_register(v, t)
    raise TypeError(e)


def _evaluate_real(e: Expr, t: IecType) -> float:
    if isinstance(e, Paren):
        return _evaluate_real(e.inner, t)
    if isinstance(e, Var):
        return float(e.init)
    if isinstance(e, RealLit):
        return real_literal_value(e.text, t)
    if isinstance(e, TypedLit):
        return real_literal_value(e.text, e.type)
    if isinstance(e, IntLit):
        return float(e.value) if t == LREAL else f32(e.value)
    if isinstance(e, Neg):
        return -_evaluate_real(e.operand, t)      # exact: flips the sign bit
    if isinstance(e, Conv):
        return _conversion(e)
    if isinstance(e, Call):
        return _call(e)
    if isinstance(e, Bin):
        return real_arith(e.op, evaluate(e.left, t), evaluate(e.right, t), t)
    raise TypeError(e)


def function_input(e: Expr, t: IecType) -> Union[int, float]:
    """The value a function input of type `t` holds when given `e`: `e` computed (register
    rule inside it), then stored into `t`."""
    value = evaluate(e, t)
    if t.is_int:
        return wrap(value, t.bits, t.signed)
    return f32(value) if t == REAL else float(value)


def _call(c: Call) -> Union[int, float]:
    t = input_type(c)
    if c.name in REAL_FUNCTIONS:
        return real_function(c.name, function_input(c.args[0], t), t)
    if c.name in SELECTORS:
        inputs = c.args[1:]
        if c.name == "SEL":
            k = 1 if _evaluate_bool(c.args[0]) else 0
        else:
            kt = type_of(c.args[0])
            k = wrap(evaluate(c.args[0]), kt.bits, kt.signed)
            if not 0 <= k < len(inputs):
                raise Unspecified(f"MUX with K = {k} of 0..{len(inputs) - 1}")
        value = function_input(inputs[k], t)
        for other in inputs[:k] + inputs[k + 1:]:
            try:
                function_input(other, t)
            except ModelFault as fault:
                raise Unspecified(f"{c.name}: {fault} in an input not selected") from None
            except Unspecified:
                pass                          # a value nobody uses
        return value
    values = [function_input(a, t) for a in c.args]
    if c.name == "MOVE":
        return values[0]
    if c.name == "ABS":
        v = values[0]
        return wrap(abs(v), t.bits, t.signed) if t.is_int else abs(v)
    if t.is_real:
        if any(math.isnan(v) for v in values):
            raise Unspecified(f"{c.name} of NaN")
        if any(v == 0 and math.copysign(1.0, v) < 0 for v in values) and \
                any(v == 0 and math.copysign(1.0, v) > 0 for v in values):
            raise Unspecified(f"{c.name} of +0.0 and -0.0")
    if c.name == "MIN":
        return min(values)
    if c.name == "MAX":
        return max(values)
    if c.name == "LIMIT":
        mn, x, mx = values
        return min(max(x, mn), mx)
    raise ValueError(c.name)


def _conversion(e: Conv) -> Union[int, float]:
    source, target = e.source, e.target
    if type_of(e.arg, source) != source:
        raise TypeRuleError(f"{source}_TO_{target} of a {type_of(e.arg, source)}")
    value = evaluate(e.arg, source)
    # the input of X_TO_Y is a store into X
    if source.is_int:
        value = wrap(value, source.bits, source.signed)
    elif source == REAL:
        value = f32(value)
    if source.is_int and target.is_int:
        return wrap(value, target.bits, target.signed)
    if source.is_int and target.is_real:
        return f32(value) if target == REAL else float(value)
    if source.is_real and target.is_real:
        return f32(value) if target == REAL else value
    if not math.isfinite(value):
        raise Unspecified(f"{source}_TO_{target}({value})")
    n = round_half_away(value)
    if not target.fits(n):
        raise Unspecified(f"{source}_TO_{target}({value}) out of range")
    return n


def _evaluate_bool(e: Expr) -> bool:
    if isinstance(e, Var):
        return bool(e.init)
    if isinstance(e, Paren):
        return _evaluate_bool(e.inner)
    if isinstance(e, Not):
        return not _evaluate_bool(e.operand)
    if isinstance(e, Logic):
        a = _evaluate_bool(e.left)
        if e.op == "AND_THEN":
            return a and _evaluate_bool(e.right)
        if e.op == "OR_ELSE":
            return a or _evaluate_bool(e.right)
        b = _evaluate_bool(e.right)       # both sides evaluated: faults happen
        return {"AND": a and b, "OR": a or b, "XOR": a != b}[e.op]
    if isinstance(e, Cmp):
        t = _operand_type(e.left, e.right)
        a = evaluate(e.left, t)
        b = evaluate(e.right, t)
        return {"=": a == b, "<>": a != b, "<": a < b, ">": a > b,
                "<=": a <= b, ">=": a >= b}[e.op]
    raise TypeError(e)


def store(e: Expr, target: IecType) -> Union[int, float, bool]:
    """The value variable `target` holds after `r := e` (raises ModelFault/Unspecified)."""
    if target == BOOL:
        return _evaluate_bool(e)
    own = type_of(e, target)
    if target.is_int:
        if not own.is_int:
            raise TypeRuleError(f"cannot store {own} in {target}")
        return wrap(evaluate(e), target.bits, target.signed)
    if own.is_int:
        value = evaluate(e)
        return f32(value) if target == REAL else float(value)
    value = evaluate(e)
    return f32(value) if target == REAL else value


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


def variables(e: Expr) -> list[Var]:
    """Every variable of `e`, in order of appearance."""
    if isinstance(e, Var):
        return [e]
    if isinstance(e, (IntLit, RealLit, TypedLit)):
        return []
    if isinstance(e, (Neg, Not)):
        return variables(e.operand)
    if isinstance(e, Paren):
        return variables(e.inner)
    if isinstance(e, Conv):
        return variables(e.arg)
    if isinstance(e, Call):
        return [v for a in e.args for v in variables(a)]
    return variables(e.left) + variables(e.right)


def map_vars(e: Expr, f: Callable[[Var], Expr]) -> Expr:
    """`e` with every variable leaf `v` replaced by `f(v)` (in order of appearance)."""
    if isinstance(e, Var):
        return f(e)
    if isinstance(e, (IntLit, RealLit, TypedLit)):
        return e
    if isinstance(e, Neg):
        return Neg(map_vars(e.operand, f))
    if isinstance(e, Not):
        return Not(map_vars(e.operand, f))
    if isinstance(e, Paren):
        return Paren(map_vars(e.inner, f))
    if isinstance(e, Conv):
        return Conv(e.source, e.target, map_vars(e.arg, f))
    if isinstance(e, Call):
        return Call(e.name, tuple(map_vars(a, f) for a in e.args))
    return type(e)(e.op, map_vars(e.left, f), map_vars(e.right, f))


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
