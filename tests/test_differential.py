"""Differential tests of the engine's arithmetic against an independent model.

Hypothesis builds random typed expression trees (integer, mixed-width, REAL/LREAL with
typed and out-of-range literals, BOOL, and calls of MIN, MAX, LIMIT, ABS, MOVE, SEL, MUX,
SQRT, EXP, SIN, ATAN and conversions of expressions), renders each as `PROGRAM Main VAR ...
END_VAR r := <expr>; END_PROGRAM`, runs one scan through the engine and requires the
value of `r` (or the fault) that `tests/iec_model.py` predicts from the decided IEC
semantics (issue 19: REAL rounds to single precision at every operation, a function input
is a store into its type). It also builds statement sequences over variables of mixed
types (later statements reading earlier results) and FOR loops accumulating a REAL, and
compares every variable's final value bit for bit (a REAL as a float32 bit pattern, any
NaN equal to any NaN). Seeded (derandomized), so a run is reproducible.
"""

from __future__ import annotations

import dataclasses
import math
import struct
import tempfile
from pathlib import Path
from typing import Any, Callable, Optional

from hypothesis import HealthCheck, assume, event, example, given, note, settings, strategies as st

import iec_model as M
from st_runtime.runtime.faults import PlcFault
from st_runtime.runtime.program import LoadError, load

SETTINGS = settings(max_examples=150, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.filter_too_much,
                                           HealthCheck.large_base_example])

_WORKDIR = tempfile.TemporaryDirectory(prefix="stplc-differential-")
SOURCE = Path(_WORKDIR.name) / "differential.st"


# ------------------------------------------------------------------ values


def int_values(t: M.IecType) -> st.SearchStrategy[int]:
    """Values of type `t`: anywhere in range, small, at the bounds, or a few bits set
    (the patterns where wrapping and rounding go wrong)."""
    edges = sorted({t.low, t.low + 1, t.high - 1, t.high, 1, 2, 3, 7} |
                   ({-1, -2, -7} if t.signed else set()))
    sparse = st.lists(st.tuples(st.integers(0, t.bits - 1), st.sampled_from([1, -1])),
                      min_size=1, max_size=3).map(
        lambda bits: M.wrap(sum(s << b for b, s in bits), t.bits, t.signed))
    small = st.integers(max(t.low, -300), min(t.high, 300))
    choices = [st.integers(t.low, t.high), st.sampled_from(edges), sparse, small]
    if t.bits > 25:
        # next to a tie of single-precision rounding: 2**a + 2**(a-24) (+ a little)
        top = t.bits - 2 if t.signed else t.bits - 1
        choices.append(st.builds(
            lambda a, offset, negative: M.wrap((-1 if negative else 1) *
                                               ((1 << a) + (1 << (a - 24)) + offset),
                                               t.bits, t.signed),
            st.integers(25, top), st.sampled_from([-1, 0, 1, 2, 3, 255]),
            st.booleans() if t.signed else st.just(False)))
    return st.one_of(*choices)


def real_values(t: M.IecType) -> st.SearchStrategy[float]:
    """Finite values exactly representable in `t` (initial values are ST literals)."""
    nice = st.builds(lambda k, frac: k + frac, st.integers(-1000, 1000),
                     st.sampled_from([0.0, 0.5, 0.25, 0.1, 0.75]))
    if t == M.REAL:
        return st.one_of(st.floats(width=32, allow_nan=False, allow_infinity=False),
                         nice.map(M.f32), st.floats(-1e6, 1e6, width=32))
    return st.one_of(st.floats(allow_nan=False, allow_infinity=False), nice,
                     st.floats(-1e9, 1e9), st.floats(-1e40, 1e40))


@st.composite
def real_literal_text(draw) -> str:
    """A positive ST real literal: `12.5`, `0.001`, `1.5E3`, `2.0E-7`."""
    digits = draw(st.integers(0, 99_999_999))
    scale = draw(st.integers(0, 6))
    whole, frac = divmod(digits, 10 ** scale)
    text = f"{whole}.{str(frac).rjust(scale, '0')}" if scale else f"{whole}.0"
    if draw(st.booleans()):
        text += f"E{draw(st.integers(-12, 12))}"
    return text


# Literals at the ends of the REAL range (as a REAL: FLT_MAX, the smallest subnormal, 0.0,
# a tie), for typed and untyped literals; beyond it (+inf as a REAL), untyped ones only
# (REAL#1.0E39 may be refused, like SINT#300). 3.4028235E38 is above FLT_MAX but rounds
# to it; REAL#3.4028235E38 is tests/test_numerics.py's.
EDGE_REAL_TEXTS = ["3.4028234663852886E38", "3.0E38", "1.0E-39", "1.4E-45", "1.0E-46",
                   "16777217.0"]
BEYOND_REAL_TEXTS = ["3.4028235E38", "1.0E39", "3.5E38", "3.4028236E38", "1.0E300"]


# ------------------------------------------------------------------ expression trees

PERMILLE = st.sampled_from(range(1000))


def uniform(low: int, high: int) -> st.SearchStrategy[int]:
    """An integer drawn uniformly from low..high (for shapes and choices, not values)."""
    return st.sampled_from(range(low, high + 1))



class Builder:
    """Draws typed expression trees; every variable leaf is a fresh variable."""

    def __init__(self, draw: Callable, mixed: bool = True, calls: bool = False,
                 pool: Optional[dict] = None):
        self.draw = draw
        self.mixed = mixed
        self.calls = calls             # standard function calls and conversions of expressions
        self.pool = pool               # type -> variables to reuse; None: every leaf fresh
        self.declared: list[M.Var] = []
        self.count = 0
        self.texts: list[str] = []     # real literals used as initial values

    def chance(self, p: float) -> bool:
        # sampled_from draws uniformly (st.integers favours small values), and shrinks
        # toward True: toward leaves, which makes the shrunk examples small
        return self.draw(PERMILLE) < p * 1000

    def pick(self, items):
        return self.draw(st.sampled_from(list(items)))

    def var(self, t: M.IecType, init: Any = None) -> M.Var:
        if self.pool is not None and init is None and self.pool.get(t) and self.chance(0.6):
            return self.pick(self.pool[t])
        self.count += 1
        text = None
        if init is None:
            if t == M.BOOL:
                init = self.draw(st.booleans())
            elif t.is_real and self.chance(0.3):
                # initialised from a decimal literal, which later literals may repeat
                text = self.draw(real_literal_text())
                self.texts.append(text)
                init = M.real_literal_value(text, t)
                if self.chance(0.3):
                    init, text = -init, "-" + text
            elif t.is_real:
                init = self.draw(real_values(t))
            else:
                init = self.draw(int_values(t))
        v = M.Var(f"v{self.count}", t, init, text)
        if self.pool is not None:
            self.pool.setdefault(t, []).append(v)
        self.declared.append(v)
        return v

    def real_literal(self) -> M.RealLit:
        if self.texts and self.chance(0.5):
            return M.RealLit(self.pick(self.texts))
        if self.chance(0.1):
            return M.RealLit(self.pick(EDGE_REAL_TEXTS + BEYOND_REAL_TEXTS))
        return M.RealLit(self.draw(real_literal_text()))

    def typed_literal(self, t: M.IecType) -> M.TypedLit:
        """`REAL#...` (in an LREAL expression also `LREAL#...`): constants the compiler folds."""
        lt = self.pick([M.REAL, M.LREAL]) if t == M.LREAL else M.REAL
        edges = EDGE_REAL_TEXTS + (BEYOND_REAL_TEXTS if lt == M.LREAL else [])
        text = self.pick(edges) if self.chance(0.3) else self.draw(real_literal_text())
        return M.TypedLit(lt, text)

    def paren(self, e: M.Expr) -> M.Expr:
        return M.Paren(e) if self.chance(0.1) else e

    def int_literal(self, t: M.IecType, nonzero: bool = False) -> M.IntLit:
        low = 1 if nonzero else 0
        magnitude = self.draw(st.one_of(st.integers(low, 10), st.integers(low, t.high)))
        negative = t.signed and self.chance(0.3) and -magnitude >= t.low
        return M.IntLit(-magnitude if negative else magnitude)

    # integers

    def int_pairs(self, t: M.IecType) -> list[tuple[M.IecType, M.IecType]]:
        if not self.mixed:
            return [(t, t)]
        return [(a, b) for a in M.INT_TYPES for b in M.INT_TYPES if M.join(a, b) == t]

    def int_leaf(self, t: M.IecType, depth: int) -> M.Expr:
        if self.mixed and self.chance(0.15):
            if self.chance(0.5):
                source = self.pick(x for x in M.INT_TYPES if x != t)
                if self.calls and depth > 0 and self.chance(0.6):
                    # the input of the conversion is a store into `source`
                    return M.Conv(source, t, self.int_expr(source, min(depth, 2)))
                return M.Conv(source, t, self.var(source))
            arg = self.real_expr(self.pick(M.REAL_TYPES), min(depth, 2))
            return M.Conv(M.type_of(arg), t, arg)
        return self.var(t)

    def int_expr(self, t: M.IecType, depth: int, widen: bool = False) -> M.Expr:
        """A non-literal expression of integer type exactly `t`; with `widen`, a binary
        operation in `t` on operands of different types."""
        if not widen:
            if depth <= 0 or self.chance(0.25):
                return self.int_leaf(t, depth)
            if self.calls and self.chance(0.3):
                return self.int_call(t, depth)
            if self.chance(0.2):
                return M.Neg(self.int_expr(t, depth - 1))
        op = self.pick(["+", "-", "*", "+", "-", "*", "/", "MOD"])   # + - * overflow
        pairs = self.int_pairs(t)
        if widen and len(pairs) > 1:
            pairs = [p for p in pairs if p != (t, t)]
            full = [p for p in pairs if 32 in (p[0].bits, p[1].bits) and t.bits == 64]
            if full and self.chance(0.5):
                pairs = full      # a full 32-bit register widened to 64 bits
        a, b = (t, t) if not widen and self.chance(0.25) else self.pick(pairs)
        if a == b == t and self.chance(0.35):
            if self.chance(0.5) and op not in ("/", "MOD"):
                left, right = self.int_literal(t), self.int_expr(t, depth - 1)
            else:
                left, right = self.int_expr(t, depth - 1), self.int_literal(t, nonzero=True)
        else:
            left, right = self.int_expr(a, depth - 1), self.int_expr(b, depth - 1)
        return self.paren(M.Bin(op, left, right))

    # reals

    def real_leaf(self, t: M.IecType, depth: int) -> M.Expr:
        roll = self.draw(uniform(0, 10))
        if roll <= 5:
            return self.var(t)
        if roll <= 7:
            source = self.pick(M.INT_TYPES)
            return M.Conv(source, t, self.var(source))
        if roll == 10:
            return self.typed_literal(t)
        if depth > 0:
            inner = M.LREAL if t == M.REAL else M.REAL
            arg = self.real_expr(inner, depth - 1)
            return M.Conv(M.type_of(arg), t, arg)
        return self.var(t)

    def implicit_int(self, t: M.IecType) -> M.IecType:
        return self.pick(x for x in M.INT_TYPES if M.widens(x, t))

    def real_expr(self, t: M.IecType, depth: int) -> M.Expr:
        """A non-literal expression of a real type (`t`, or REAL inside an LREAL one)."""
        if depth <= 0 or self.chance(0.25):
            return self.real_leaf(t, depth)
        if self.calls and self.chance(0.3):
            return self.real_call(t, depth)
        if self.chance(0.1):
            return M.Neg(self.real_expr(t, depth - 1))
        op = self.pick(["+", "-", "*", "/"])
        kind = self.pick(["same", "same", "literal", "int", "other"])
        if kind == "literal":
            lit = self.paren(self.real_literal()) if self.chance(0.8) \
                else M.IntLit(self.draw(st.integers(0, 1000)))
            if self.chance(0.2):
                lit = M.Neg(lit)
            other = self.real_expr(t, depth - 1)
            left, right = (lit, other) if self.chance(0.5) else (other, lit)
        elif kind == "int":
            iv = self.var(self.implicit_int(t))
            other = self.real_expr(t, depth - 1)
            left, right = (iv, other) if self.chance(0.5) else (other, iv)
        elif kind == "other" and t == M.LREAL:
            left, right = self.real_expr(M.REAL, depth - 1), self.real_expr(t, depth - 1)
            if self.chance(0.5):
                left, right = right, left
        else:
            left, right = self.real_expr(t, depth - 1), self.real_expr(t, depth - 1)
        return self.paren(M.Bin(op, left, right))

    # standard function calls

    def _call_shape(self, name: str) -> int:
        """How many shared (typed) arguments a call of `name` gets."""
        if name in ("MIN", "MAX", "MUX"):
            return self.draw(uniform(2, 4))
        return {"LIMIT": 3, "SEL": 2}.get(name, 1)

    def _selector(self, name: str, count: int) -> list[M.Expr]:
        """SEL's G or MUX's K (K in range but now and then anything of its type)."""
        if name == "SEL":
            return [self.var(M.BOOL) if self.chance(0.5) else self.comparison(1)]
        if name == "MUX":
            kt = self.pick(M.INT_TYPES)
            k = self.draw(uniform(0, count - 1)) if self.chance(0.9) else \
                self.draw(int_values(kt))
            return [self.var(kt, k)]
        return []

    def int_call(self, t: M.IecType, depth: int) -> M.Expr:
        """A call of MIN/MAX/LIMIT/ABS/MOVE/SEL/MUX whose input type is exactly `t`: one
        argument of type `t`, the others of types that widen to it or untyped literals that
        fit every argument type (where a narrow argument's register value differs from the
        value its input holds)."""
        name = self.pick(["MIN", "MAX", "LIMIT", "ABS", "MOVE", "SEL", "MUX", "MAX", "ABS"])
        count = self._call_shape(name)
        head = self._selector(name, count)
        anchor = self.draw(uniform(0, count - 1))
        narrower = [x for x in M.INT_TYPES if M.widens(x, t)]
        args: list[Optional[M.Expr]] = []
        for i in range(count):
            if i != anchor and self.chance(0.3):
                args.append(None)               # an untyped literal, drawn below
            else:
                a = t if i == anchor or not self.mixed else self.pick(narrower)
                args.append(self.int_expr(a, depth - 1))
        typed = [M.type_of(a) for a in args if a is not None]
        for i, a in enumerate(args):
            if a is None:
                n = self.draw(st.one_of(int_values(t), st.integers(0, 7)))
                args[i] = M.IntLit(n if all(x.fits(n) for x in typed) else n % 8)
        return M.Call(name, tuple(head + args))

    def real_call(self, t: M.IecType, depth: int) -> M.Expr:
        """A call of a standard function of a real type (`t`, or REAL inside an LREAL
        expression): SQRT/EXP/SIN/ATAN of a real or integer argument, or the generic
        functions over real expressions, integer variables and literals."""
        name = self.pick(["MIN", "MAX", "LIMIT", "ABS", "MOVE", "SEL", "MUX"] +
                         list(M.REAL_FUNCTIONS) + ["SQRT", "SQRT"])
        if name in M.REAL_FUNCTIONS:
            arg = self.real_expr(t, depth - 1) if self.chance(0.8) \
                else self.var(self.implicit_int(t))
            return M.Call(name, (arg,))
        count = self._call_shape(name)
        head = self._selector(name, count)
        anchor = self.draw(uniform(0, count - 1))
        args = []
        for i in range(count):
            roll = self.draw(uniform(0, 9))
            if i == anchor or roll < 5:
                args.append(self.real_expr(t, depth - 1))
            elif roll < 7:
                args.append(self.var(self.implicit_int(t)))
            elif roll < 9:
                args.append(self.real_literal())
            else:
                args.append(M.IntLit(self.draw(st.integers(0, 1000))))
        return M.Call(name, tuple(head + args))

    # booleans

    def comparison(self, depth: int) -> M.Expr:
        op = self.pick(["=", "<>", "<", ">", "<=", ">="])
        domain = self.pick(["int", "int", "real", "int_real"])
        if domain == "int":
            t = self.pick(M.INT_TYPES)
            a, b = self.pick(self.int_pairs(t))
            left = self.int_expr(a, depth)
            right = self.int_literal(a) if a == b and self.chance(0.3) else self.int_expr(b, depth)
        elif domain == "real":
            left = self.real_expr(self.pick(M.REAL_TYPES), depth)
            right = self.paren(self.real_literal()) if self.chance(0.4) \
                else self.real_expr(self.pick(M.REAL_TYPES), depth)
        else:
            t = self.pick(M.REAL_TYPES)
            left, right = self.var(self.implicit_int(t)), self.real_expr(t, depth)
        if self.chance(0.5):
            left, right = right, left
        return M.Cmp(op, left, right)

    def bool_expr(self, depth: int) -> M.Expr:
        if depth <= 0 or self.chance(0.3):
            return self.var(M.BOOL) if self.chance(0.15) else self.comparison(2)
        if self.chance(0.15):
            return M.Not(self.bool_expr(depth - 1))
        op = self.pick(["AND", "OR", "XOR", "AND", "OR", "AND_THEN", "OR_ELSE"])
        return self.paren(M.Logic(op, self.bool_expr(depth - 1), self.bool_expr(depth - 1)))

    # faults

    def zero_divisor(self, t: M.IecType) -> M.Expr:
        roll = self.draw(uniform(0, 2))
        if roll == 0:
            return self.var(t, 0)
        if roll == 1:
            k = self.draw(int_values(t))
            return M.Bin("-", self.var(t, k), self.var(t, k))
        return M.Bin("*", self.var(t, 0), self.int_expr(t, 1))


def replace_var(e: M.Expr, index: int, new: M.Expr) -> M.Expr:
    """`e` with its `index`-th variable (in order of appearance) replaced by `new`."""
    counter = [index]

    def replace(x: M.Var) -> M.Expr:
        counter[0] -= 1
        return new if counter[0] == -1 else x

    return M.map_vars(e, replace)


def renumber(e: M.Expr) -> M.Expr:
    """Give the variables of `e` the names v1, v2, ... in order of appearance."""
    for i, v in enumerate(M.variables(e)):
        e = replace_var(e, i, dataclasses.replace(v, name=f"v{i + 1}"))
    return e


# ------------------------------------------------------------------ strategies

@st.composite
def single_type_case(draw):
    t = draw(st.sampled_from(M.INT_TYPES))
    b = Builder(draw, mixed=False)
    return b.int_expr(t, draw(uniform(1, 4))), t


@st.composite
def mixed_width_case(draw):
    b = Builder(draw, mixed=True)
    if draw(st.booleans()):
        # an operation on narrower operands at the root: where register widths show most
        target = t = draw(st.sampled_from([M.LINT, M.ULINT, M.DINT, M.UDINT, M.LINT, M.ULINT]))
        return b.int_expr(t, draw(uniform(2, 4)), widen=True), target
    target = draw(st.sampled_from(M.INT_TYPES))
    t = draw(st.one_of(st.just(target),
                       st.sampled_from([x for x in M.INT_TYPES if M.widens(x, target)])))
    return b.int_expr(t, draw(uniform(2, 4))), target


@st.composite
def real_case(draw):
    """A REAL/LREAL expression stored into a REAL or LREAL; now and then an integer
    expression instead, which the store converts (CODESYS accepts any integer there)."""
    target = draw(st.sampled_from(M.REAL_TYPES))
    b = Builder(draw)
    if draw(uniform(0, 9)) == 0:
        return b.int_expr(draw(st.sampled_from(M.INT_TYPES)), draw(uniform(0, 2))), target
    e = b.real_expr(target, draw(uniform(1, 4)))
    if target == M.REAL and M.type_of(e) == M.LREAL:
        e = M.Conv(M.LREAL, M.REAL, e)
    return e, target


@st.composite
def call_case(draw):
    """A standard function call (integer or real), stored into its type or a wider one, or
    compared with 0 (`ABS(k + 1) < 0`)."""
    b = Builder(draw, calls=True)
    depth = draw(uniform(1, 3))
    if draw(st.booleans()):
        t = draw(st.sampled_from(M.INT_TYPES))
        e = b.int_call(t, depth)
        target = draw(st.sampled_from([x for x in M.INT_TYPES if M.widens(t, x)]))
    else:
        target = draw(st.sampled_from(M.REAL_TYPES))
        e = b.real_call(target, depth)
        if target == M.REAL and M.type_of(e) == M.LREAL:
            e = M.Conv(M.LREAL, M.REAL, e)
    if draw(uniform(0, 5)) == 0:
        return M.Cmp(draw(st.sampled_from(["<", ">=", "="])), e, M.IntLit(0)), M.BOOL
    return e, target


@st.composite
def bool_case(draw):
    b = Builder(draw)
    return b.bool_expr(draw(uniform(0, 3))), M.BOOL


@st.composite
def fault_case(draw):
    """An expression with a division or MOD by zero somewhere; it must fault unless an
    AND_THEN/OR_ELSE skips it (or the model says the value is unspecified)."""
    b = Builder(draw)
    if draw(st.booleans()):
        e, target = draw(mixed_width_case())
    else:
        e, target = b.bool_expr(draw(uniform(1, 3))), M.BOOL
    slots = [i for i, v in enumerate(M.variables(e)) if v.type.is_int]
    if not slots:
        return e, target
    i = draw(st.sampled_from(slots))
    t = M.variables(e)[i].type
    core = M.Bin(draw(st.sampled_from(["/", "MOD"])), b.int_expr(t, 2), b.zero_divisor(t))
    return renumber(replace_var(e, i, M.Paren(core))), target


# ------------------------------------------------------------------ the comparison


def run_engine(source: str, names: tuple[str, ...] = ("r",)) -> tuple[str, Any]:
    """("value", value of r) or ("value", {name: value}) for several names, ("fault",
    message) or ("rejected", diagnostics) after one scan of `source`."""
    SOURCE.write_text(source, encoding="utf-8")
    try:
        prog = load([str(SOURCE)])
    except LoadError as exc:
        return "rejected", "; ".join(f"{d.code}: {d.message}" for d in exc.diagnostics)
    try:
        prog.run(1)
    except PlcFault as fault:
        return "fault", fault.message
    main = prog.instance("Main")
    if names == ("r",):
        return "value", main.read("r")
    return "value", {n: main.read(n) for n in names}


def run_model(e: M.Expr, target: M.IecType) -> tuple[str, Any]:
    try:
        return "value", M.store(e, target)
    except M.ModelFault as fault:
        return "fault", str(fault)


def bits(x: float, t: M.IecType) -> int:
    """The IEEE bit pattern of `x` as a `t` (a REAL's float32 pattern)."""
    if t == M.REAL:
        return struct.unpack("<I", struct.pack("<f", x))[0]
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def same_value(a: Any, b: Any, target: M.IecType) -> bool:
    """Engine value `a` is model value `b`: integers and BOOLs exactly, reals bit for bit
    (any NaN is any NaN), and a REAL holds a value a REAL can hold."""
    if target == M.BOOL:
        return isinstance(a, bool) and a is b
    if target.is_int:
        return type(a) is int and a == b
    if not isinstance(a, float):
        return False
    if target == M.REAL and not M.is_single(a):
        return False                   # e.g. 3.0000000054977558e+39 in a REAL
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return bits(a, target) == bits(b, target)


def constant_real_fold(e: M.Expr) -> bool:
    """True when `e` has a variable-free real operation (`REAL#3.0E38 * REAL#10.0`), whose
    overflow the compiler may reject (issue 19, defect 4) instead of folding it to ±inf."""
    parts = [e.inner] if isinstance(e, M.Paren) else [e.operand] if isinstance(e, (M.Neg, M.Not)) \
        else [e.arg] if isinstance(e, M.Conv) else list(e.args) if isinstance(e, M.Call) \
        else [e.left, e.right] if isinstance(e, (M.Bin, M.Cmp, M.Logic)) else []
    if isinstance(e, (M.Bin, M.Call)) and not M.variables(e):
        try:
            if M.type_of(e).is_real:
                return True
        except M.TypeRuleError:
            pass
    return any(constant_real_fold(p) for p in parts)


def rejected(diagnostics: str, source: str, exprs: list[M.Expr]) -> None:
    """The engine refused a program the model types. A REAL literal beyond the range must
    give ±inf (issue 19, defect 3: it may warn, not refuse), so a refusal fails the test,
    unless the program folds a constant real expression (which may be refused)."""
    event(f"rejected: {diagnostics[:60]}")
    assert any(constant_real_fold(e) for e in exprs), (
        f"engine rejects {diagnostics} for\n{source}")
    assume(False)


def check(case: tuple[M.Expr, M.IecType]) -> None:
    e, target = case
    e = renumber(e)
    source = M.program(e, target)
    note(source)
    try:
        expected = run_model(e, target)
    except M.Unspecified as why:
        event(f"unspecified (platform-dependent): {str(why)[:20]}")
        assume(False)
    actual = run_engine(source)
    if actual[0] == "rejected":
        rejected(actual[1], source, [e])
    event(f"outcome: {expected[0]}")
    if expected[0] == "fault" or actual[0] == "fault":
        assert actual[0] == expected[0] and "division by zero" in str(actual[1]), (
            f"engine {actual}, model {expected} for\n{source}")
        return
    assert same_value(actual[1], expected[1], target), (
        f"engine r = {actual[1]!r}, model r = {expected[1]!r} for\n{source}")


def check_program(case: tuple[list[M.Var], list[M.Statement]]) -> None:
    """Run a statement sequence in the model and the engine; every variable's final value
    must agree (a FOR counter's value after its loop is not compared)."""
    declared, statements = case
    source = M.program_text(declared, statements)
    note(source)
    try:
        expected: tuple[str, Any] = ("value", M.execute(declared, statements))
    except M.ModelFault as fault:
        expected = ("fault", str(fault))
    except M.Unspecified as why:
        event(f"unspecified (platform-dependent): {str(why)[:20]}")
        assume(False)
    actual = run_engine(source, tuple(v.name for v in declared))
    if actual[0] == "rejected":
        rejected(actual[1], source, [s.value for s in statements if isinstance(s, M.Assign)])
    event(f"outcome: {expected[0]}")
    if expected[0] == "fault" or actual[0] == "fault":
        assert actual[0] == expected[0] and "division by zero" in str(actual[1]), (
            f"engine {actual}, model {expected} for\n{source}")
        return
    wrong = [f"{v.name} : {v.type} engine {actual[1][v.name]!r}, model {expected[1][v.name]!r}"
             for v in declared if expected[1][v.name] is not None
             and not same_value(actual[1][v.name], expected[1][v.name], v.type)]
    assert not wrong, "\n".join(wrong) + f" for\n{source}"


@st.composite
def sequence_case(draw):
    """3 to 6 assignments to variables of mixed types (integers, REAL, LREAL, BOOL), each
    reading variables earlier statements may have assigned."""
    b = Builder(draw, calls=True, pool={})
    statements: list[M.Statement] = []
    for _ in range(draw(uniform(3, 6))):
        t = draw(st.sampled_from(M.NUMERIC_TYPES + (M.REAL, M.LREAL, M.BOOL)))
        depth = draw(uniform(1, 3))
        if t == M.BOOL:
            value = b.bool_expr(depth - 1)
        elif t.is_int:
            value = b.int_expr(draw(st.sampled_from([x for x in M.INT_TYPES
                                                      if M.widens(x, t)])), depth)
        else:
            value = b.real_expr(t, depth)
            if t == M.REAL and M.type_of(value) == M.LREAL:
                value = M.Conv(M.LREAL, M.REAL, value)
        statements.append(M.Assign(b.var(t), value))
    return b.declared, statements


# Factors and increments of `x := x * c + d` that neither blow up nor die out at once.
LOOP_FACTORS = ["1.0001", "0.9999", "1.001", "0.999", "1.01", "0.99", "1.1", "0.5", "2.0"]
LOOP_STEPS = ["0.3", "0.1", "1.0E-3", "1.0E-7", "0.7", "3.0", "1.0"]


@st.composite
def loop_case(draw):
    """`FOR i := 1 TO n DO x := x * c + d; [s := s + x;] END_FOR;` on a REAL (or LREAL) x,
    with c and d literals or variables: a long chain of rounded operations."""
    t = draw(st.sampled_from([M.REAL, M.REAL, M.LREAL]))
    x = M.Var("x", t, M.real_literal_value("1.0", t), "1.0") if draw(st.booleans()) else \
        M.Var("x", t, draw(real_values(t).filter(lambda v: abs(v) < 1e6)))
    declared = [x]

    def operand(name: str, texts: list[str]) -> M.Expr:
        text = draw(st.one_of(st.sampled_from(texts), real_literal_text()))
        if draw(st.booleans()):
            return M.RealLit(text)
        v = M.Var(name, t, M.real_literal_value(text, t), text)
        declared.append(v)
        return v

    c, d = operand("c", LOOP_FACTORS), operand("d", LOOP_STEPS)
    body = [M.Assign(x, M.Bin(draw(st.sampled_from(["+", "-"])),
                              M.Bin(draw(st.sampled_from(["*", "*", "/"])), x, c), d))]
    if draw(st.booleans()):
        acc = M.Var("s", t, 0.0)
        declared.append(acc)
        body.append(M.Assign(acc, M.Bin("+", acc, x)))
    counter = M.Var("i", draw(st.sampled_from([M.INT, M.DINT])), 0)
    declared.append(counter)
    n = draw(st.one_of(st.sampled_from(range(1, 1001)), st.sampled_from([1, 2, 3, 100])))
    return declared, [M.ForLoop(counter, 1, n, tuple(body))]


# ------------------------------------------------------------------ properties
#
# Each property also replays, as explicit examples, the smallest programs on which the
# engine and the model have disagreed so far (random search finds some of them only now
# and then in 150 examples).


def v(name: str, t: M.IecType, init: Any, text: Optional[str] = None) -> M.Var:
    return M.Var(name, t, init, text)


DINT_MIN = M.DINT.low


@SETTINGS
@example(case=(M.Bin("/", M.Neg(v("v1", M.UDINT, 1)), M.IntLit(2)), M.UDINT))
@example(case=(M.Bin("/", M.Neg(v("v1", M.ULINT, 425)), M.Neg(v("v2", M.ULINT, 521))), M.ULINT))
@example(case=(M.Bin("/", M.Bin("*", M.Bin("*", M.Bin("-", v("v1", M.UINT, 0), v("v2", M.UINT, 1)),
                                             v("v3", M.UINT, 1)), v("v4", M.UINT, 1)),
                      M.IntLit(2)), M.UINT))
@given(single_type_case())
def test_integer_expressions_of_one_type(case):
    check(case)


@SETTINGS
@example(case=(M.Bin("+", M.Bin("-", M.IntLit(0), v("v1", M.UDINT, 1)), v("v2", M.SINT, 0)),
               M.LINT))
@example(case=(M.Bin("+", M.Bin("*", v("v1", M.DINT, 300000), v("v2", M.DINT, 300000)),
                     v("v3", M.LINT, 0)), M.LINT))
@example(case=(M.Neg(v("v1", M.USINT, 1)), M.UINT))
@example(case=(M.Neg(v("v1", M.UDINT, 93)), M.LINT))
@example(case=(M.Neg(v("v1", M.DINT, DINT_MIN)), M.LINT))
@example(case=(M.Bin("-", v("v1", M.UINT, 0), v("v2", M.UINT, 1)), M.UDINT))
@given(mixed_width_case())
def test_mixed_width_integer_expressions(case):
    check(case)


@SETTINGS
@example(case=(M.Bin("/", M.RealLit("0.8935E9"), v("v1", M.REAL, 936730.75)), M.REAL))
@example(case=(v("v1", M.ULINT, (1 << 58) + (1 << 34) + 2), M.REAL))
@example(case=(v("v1", M.LINT, (1 << 60) + (1 << 36) + 1), M.REAL))
@example(case=(M.Neg(v("v1", M.DINT, DINT_MIN)), M.LREAL))
@given(real_case())
def test_real_expressions(case):
    check(case)


REAL_B = M.real_literal_value("0.29651162028312683", M.REAL)


@settings(SETTINGS, max_examples=100)
@example(case=(M.Conv(M.REAL, M.INT, M.Bin("*", v("v1", M.REAL, 86.0, "86.0"),
                                          v("v2", M.REAL, REAL_B, "0.29651162028312683"))),
               M.INT))
@example(case=(M.Conv(M.REAL, M.LREAL, M.Call("SQRT", (v("v1", M.REAL, 2.0),))), M.LREAL))
@example(case=(M.Call("MAX", (M.Bin("+", v("v1", M.INT, 32767), M.IntLit(1)), M.IntLit(5))),
               M.INT))
@example(case=(M.Cmp("<", M.Call("ABS", (M.Bin("+", v("v1", M.INT, 32767), M.IntLit(1)),)),
                     M.IntLit(0)), M.BOOL))
@example(case=(M.Conv(M.INT, M.DINT, M.Bin("+", v("v1", M.INT, 32767), M.IntLit(1))), M.DINT))
@example(case=(M.Bin("*", v("v1", M.REAL, 1.0), M.RealLit("1.0E39")), M.REAL))
@example(case=(M.Bin("*", M.TypedLit(M.REAL, "3.0E38"), M.TypedLit(M.REAL, "10.0")), M.REAL))
@given(call_case())
def test_standard_function_calls(case):
    check(case)


@SETTINGS
@example(case=(M.Cmp("=", v("v1", M.REAL, M.real_literal_value("0.1", M.REAL), "0.1"),
                     M.RealLit("0.1")), M.BOOL))
@example(case=(M.Cmp("<", M.IntLit(0), M.Neg(v("v1", M.UDINT, 220))), M.BOOL))
@example(case=(M.Cmp(">", M.Bin("-", v("v1", M.UINT, 0), v("v2", M.UINT, 1)),
                     v("v3", M.UDINT, 5)), M.BOOL))
@example(case=(M.Cmp(">", v("v1", M.USINT, 254),
                     M.Bin("*", M.Neg(v("v2", M.UINT, 7)), v("v3", M.UINT, 1))), M.BOOL))
@example(case=(M.Cmp(">", M.Neg(v("v1", M.DINT, DINT_MIN)), M.IntLit(0)), M.BOOL))
@given(bool_case())
def test_comparisons_and_bool_logic(case):
    check(case)


@SETTINGS
@example(case=(M.Logic("AND", M.Cmp("<", v("v1", M.INT, 1), v("v2", M.INT, 0)),
                       M.Cmp(">", M.Bin("/", v("v3", M.INT, 5), v("v4", M.INT, 0)),
                             M.IntLit(0))), M.BOOL))
@example(case=(M.Logic("AND_THEN", M.Cmp("<", v("v1", M.INT, 1), v("v2", M.INT, 0)),
                       M.Cmp(">", M.Bin("/", v("v3", M.INT, 5), v("v4", M.INT, 0)),
                             M.IntLit(0))), M.BOOL))
@example(case=(M.Bin("MOD", v("v1", M.LINT, 7), M.Bin("-", v("v2", M.LINT, 3),
                                                         v("v3", M.LINT, 3))), M.LINT))
@given(fault_case())
def test_division_by_zero_faults(case):
    check(case)


def _issue_loop() -> tuple[list[M.Var], list[M.Statement]]:
    x, i = M.Var("x", M.REAL, 1.0, "1.0"), M.Var("i", M.INT, 0)
    body = (M.Assign(x, M.Bin("+", M.Bin("*", x, M.RealLit("1.0001")), M.RealLit("0.3"))),)
    return [x, i], [M.ForLoop(i, 1, 5000, body)]


@settings(SETTINGS, max_examples=30)
@example(case=_issue_loop())
@given(loop_case())
def test_for_loops_accumulating_a_real(case):
    check_program(case)


@settings(SETTINGS, max_examples=50)
@given(sequence_case())
def test_statement_sequences(case):
    check_program(case)


# ------------------------------------------------------------------ the model itself


def test_model_arithmetic_primitives():
    assert M.wrap(128, 8, True) == -128 and M.wrap(-1, 16, False) == 65535
    assert M.truncating_div(-7, 2) == -3 and M.truncating_div(7, -2) == -3
    assert M.iec_mod(-7, 2) == -1 and M.iec_mod(7, -2) == 1
    assert M.f32(0.1) == 0.10000000149011612 and M.f32(16777217) == 16777216.0
    assert M.f32(3.4028235677973366e38) == math.inf and M.f32(-1e-50) == 0.0
    assert math.copysign(1.0, M.f32(-1e-50)) == -1.0 and M.f32(1.401298464324817e-45 / 2 * 1.01) > 0
    assert M.f32((1 << 60) + (1 << 36) + 1) == float((1 << 60) + (1 << 37))
    assert M.round_half_away(2.5) == 3 and M.round_half_away(-2.5) == -3
    assert M.round_half_away(0.49999999999999994) == 0
    assert M.join(M.INT, M.UINT) == M.DINT and M.join(M.USINT, M.SINT) == M.INT
    assert M.join(M.UDINT, M.DINT) == M.LINT and M.join(M.SINT, M.ULINT) is None
    assert M.render(M.Bin("-", M.Var("a", M.INT, 0), M.Bin("-", M.Var("b", M.INT, 0),
                                                          M.IntLit(-1)))) == "a - (b - -1)"


def test_model_single_precision_rules():
    """The model's REAL rules against values computed independently (issue 19)."""
    a, b = M.Var("a", M.REAL, 86.0), M.Var("b", M.REAL, REAL_B)
    assert M.evaluate(M.Bin("*", a, b)) == 25.5
    assert M.store(M.Conv(M.REAL, M.INT, M.Bin("*", a, b)), M.INT) == 26
    assert M.real_arith("*", 3.0000000054977558e39 / 10, 10.0, M.LREAL) > 3.4e38
    assert M.real_arith("*", M.f32(3.0e38), 10.0, M.REAL) == math.inf
    assert M.real_arith("+", M.f32(3.4e38), M.f32(3.4e38), M.REAL) == math.inf
    assert M.real_literal_value("1.0E39", M.REAL) == math.inf
    assert M.real_literal_value("3.4028235E38", M.REAL) == 3.4028234663852886e38
    assert M.store(M.Call("SQRT", (M.Var("r", M.REAL, 2.0),)), M.LREAL) == 1.4142135381698608
    k = M.Bin("+", M.Var("k", M.INT, 32767), M.IntLit(1))
    assert M.evaluate(k) == 32768 and M.store(M.Call("MAX", (k, M.IntLit(5))), M.INT) == 5
    assert M.store(M.Cmp("<", M.Call("ABS", (k,)), M.IntLit(0)), M.BOOL) is True
    assert M.store(M.Call("LIMIT", (M.IntLit(9), M.Var("x", M.INT, 5), M.IntLit(3))),
                   M.INT) == 3       # MIN(MAX(IN, MN), MX) when MN > MX
    env = M.execute(*_issue_loop())
    assert round(env["x"], 4) == 1947.8544 and M.is_single(env["x"]) and env["i"] is None
    # a REAL operation is the exactly rounded single result (Fraction arithmetic)
    from fractions import Fraction
    for p, q in [(0.1, 0.2), (1e-30, 3.0), (16777216.0, 1.0), (3.0e38, 3.0e38)]:
        p, q = M.f32(p), M.f32(q)
        assert M.real_arith("+", p, q, M.REAL) == M.f32(Fraction(p) + Fraction(q))
        assert M.real_arith("*", p, q, M.REAL) == M.f32(Fraction(p) * Fraction(q))
        assert M.real_arith("/", p, q, M.REAL) == M.f32(Fraction(p) / Fraction(q))
