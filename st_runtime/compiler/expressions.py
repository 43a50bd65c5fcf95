"""Expressions: dispatch, literals and operators, with the IEC semantics of each type.

`expr` gives the exact value of an ST expression, `lazy_expr` lets an integer + - * chain
come back with one wrap pending. Integer arithmetic computes in the target's register
width and wraps only where overflow is possible (the intervals of values decide), `/`
truncates toward zero and MOD takes the dividend's sign, REAL results round to single
precision, TIME and DATE arithmetic keeps its units.

Variable access is PlacesMixin's and calls are CallsMixin's; nothing here emits lines
(a call inside an expression emits its own).
"""

from __future__ import annotations

from typing import Optional

from ..frontend import ast as A
from ..frontend import literals as L
from ..semantics import types as T
from ..runtime.values import to_real
from .pointers import is_pointer
from .code import Code, Scope
from .facts import int_bits, is_point_in_time, is_real, magnitude_bits, type_name, unit_factor
from .folding import INTEGER_TEXT, folded_real, number_literal, real_text, wrap_text


class ExpressionsMixin:
    """Generator methods that compute expressions."""

    def expr(self, e: A.Expr, scope: Scope) -> Code:
        """Python code computing the exact value of ST expression `e`."""
        return self._exact(self.lazy_expr(e, scope))

    def lazy_expr(self, e: A.Expr, scope: Scope) -> Code:
        """Like `expr`, but integer + - * chains may come back with a wrap pending."""
        method = getattr(self, "_expr_" + type(e).__name__)
        code = method(e, scope)
        if not code.nonneg and not isinstance(e, (A.Binary, A.Unary)):
            # A stored or returned value of an unsigned type is never negative.
            bits = int_bits(self.program.types.get(id(e), T.VOID))
            code.nonneg = bits is not None and not bits[1]
        if isinstance(e, (A.Name, A.Member, A.Index, A.Deref)):
            t = T.strip(self.program.types.get(id(e), T.VOID))
            if code.strlen is None and isinstance(t, T.StringType):
                code.strlen = t.length     # a stored STRING never exceeds its length
            if t is T.REAL:
                code.single = True         # a stored REAL is single precision
        return code

    def _in_units_of(self, code: Code, source: T.Type, target: T.Type) -> Code:
        """`code`, a value of type `source`, in the units of `target` where that is the
        long form of a date/time type (a TIME widened to LTIME counts ns, not ms);
        anything else as it is."""
        factor = unit_factor(source, target)
        if factor == 1:
            return code
        if INTEGER_TEXT.fullmatch(code.text):
            value = int(code.text) * factor
            return Code(repr(value), abs(value).bit_length(), True, nonneg=value >= 0)
        code = self._exact(code)
        return Code(f"({code.text} * {factor})", code.bits + factor.bit_length(),
                    nonneg=code.nonneg)

    def _exact(self, code: Code) -> Code:
        """`code` with any pending register wrap applied."""
        if code.pending is None:
            return code
        width, signed = code.pending
        return Code(wrap_text(code.text, width, signed), width - 1 if signed else width)

    def interval(self, e: A.Expr, scope: Scope) -> Optional[tuple[int, int]]:
        """Bounds of an integer expression known at compile time: constants, FOR counters
        of range loops, and + - * of those. None when unknown."""
        from ..semantics.constants import const_int
        value = const_int(e, self._const_lookup)
        if value is not None:
            return value, value
        if isinstance(e, A.Name):
            sym = self.program.symbol_of(e)
            return scope.ranges.get(id(sym)) if sym is not None else None
        bound = self._bound_call(e)
        if bound is not None:
            name, array, k = bound
            lo, hi = T.strip(self.program.type_of(array)).dims[k]
            if lo is None:
                return self._declared_bounds()
            return (lo, lo) if name == "LOWER_BOUND" else (hi, hi)
        if isinstance(e, A.Binary) and e.op in ("+", "-", "*"):
            a, b = self.interval(e.left, scope), self.interval(e.right, scope)
            if a is None or b is None:
                return None
            if e.op == "+":
                return a[0] + b[0], a[1] + b[1]
            if e.op == "-":
                return a[0] - b[1], a[1] - b[0]
            products = [x * y for x in a for y in b]
            return min(products), max(products)
        return None

    def _expr_IntegerLiteral(self, e: A.IntegerLiteral, scope: Scope) -> Code:
        value = L.integer_value(e.text)
        t = self.program.type_of(e)
        if is_real(t):
            return Code(repr(float(value)), 0, True)
        if T.strip(t) is T.BOOL:
            return Code("True" if value else "False", 1, True)
        return Code(repr(value), value.bit_length(), True, nonneg=value >= 0)

    def _expr_RealLiteral(self, e: A.RealLiteral, scope: Scope) -> Code:
        value = L.real_value(e.text)
        single = T.strip(self.program.type_of(e)) is T.REAL
        if single:
            value = to_real(value)     # beyond the range of REAL: its infinity
        return Code(real_text(value), 0, True, single=single)

    def _expr_BoolLiteral(self, e: A.BoolLiteral, scope: Scope) -> Code:
        return Code("True" if e.value else "False", 1, True)

    def _expr_StringLiteral(self, e: A.StringLiteral, scope: Scope) -> Code:
        value = L.string_value(e.text)
        return Code(repr(value), 0, True, strlen=len(value))

    def _expr_DurationLiteral(self, e: A.DurationLiteral, scope: Scope) -> Code:
        value = L.duration_value(e.text)
        return Code(repr(value), abs(value).bit_length(), True)

    def _expr_DateTimeLiteral(self, e: A.DateTimeLiteral, scope: Scope) -> Code:
        kind = L.datetime_kind(e.text)
        import datetime as _dt
        epoch = _dt.date(1970, 1, 1)
        if kind in ("DATE", "LDATE"):
            seconds = (L.date_value(e.text) - epoch).days * 86_400
            value = seconds if kind == "DATE" else seconds * 10**9
        elif kind in ("TOD", "LTOD"):
            ns = L.time_of_day_ns(e.text)
            value = ns // 1_000_000 if kind == "TOD" else ns
        else:
            date, ns = L.date_and_time_ns(e.text)
            total_ns = (date - epoch).days * 86_400 * 10**9 + ns
            value = total_ns // 10**9 if kind == "DT" else total_ns
        return Code(repr(value), abs(value).bit_length(), True)

    def _expr_EnumLiteral(self, e: A.EnumLiteral, scope: Scope) -> Code:
        enum, key = self.program.symbol_of(e)
        value = enum.values[key][1]
        return Code(repr(value), abs(value).bit_length(), True)

    def _expr_Unary(self, e: A.Unary, scope: Scope) -> Code:
        operand = self.expr(e.operand, scope)
        t = self.program.type_of(e)
        if e.op == "NOT":
            if T.strip(t) is T.BOOL:
                return Code(f"(not {operand.text})", 1)
            width, signed = int_bits(t)
            if signed:
                return Code(f"(~{operand.text})", operand.bits)
            return Code(f"({operand.text} ^ {(1 << width) - 1})", width, nonneg=True)
        if e.op == "-":
            if int_bits(t) is not None and not is_real(t):
                width, signed = self._register_of(t)
                if not signed:   # the negation of an unsigned register value is 2**n - x
                    return Code(wrap_text(f"-{operand.text}", width, False), width, nonneg=True)
                return self._register(Code(f"(-{operand.text})", operand.bits + 1), t)
            return Code(f"(-{operand.text})", operand.bits + 1)
        return operand

    @staticmethod
    def _reference_comparison(op: str, left: Code, lt: T.Type, right: Code,
                              rt: T.Type) -> Code:
        """`p = 0`, `p <> 0`, `p1 = p2` of pointers and interfaces: 0 is the null
        reference (None here); two interfaces are equal when they hold the same
        instance, two pointers when they point at the same variable."""
        negate = op == "<>"
        if isinstance(T.strip(lt), T.IntLiteralType) or isinstance(T.strip(rt), T.IntLiteralType):
            other = right if isinstance(T.strip(lt), T.IntLiteralType) else left
            return Code(f"({other.text} is {'not ' if negate else ''}None)", 1)
        if T.is_interface(lt) or T.is_interface(rt):
            return Code(f"({left.text} is {'not ' if negate else ''}{right.text})", 1)
        return Code(f"({left.text} {'!=' if negate else '=='} {right.text})", 1)

    def _expr_Binary(self, e: A.Binary, scope: Scope) -> Code:
        op = e.op
        t = self.program.type_of(e)
        lt, rt = self.program.type_of(e.left), self.program.type_of(e.right)
        if (is_pointer(lt) or is_pointer(rt)) and (op in ("+", "-", "<", ">", "<=", ">=") or (
                op in ("=", "<>") and isinstance(T.strip(rt if is_pointer(lt) else lt),
                                                 T.Elementary))):
            # Byte arithmetic on addresses, an address compared (memory.py).
            return self.pointer_binary(e, self.expr(e.left, scope), self.expr(e.right, scope))
        if op in ("+", "-") and (is_point_in_time(lt) or is_point_in_time(rt)):
            return self._date_time_arithmetic(e, scope)
        if op in ("+", "-", "*") and int_bits(t) is not None and not is_real(lt) \
                and not is_real(rt):
            return self._integer_chain(e, t, scope)
        left = self.expr(e.left, scope)
        right = self.expr(e.right, scope)
        if op in ("=", "<>") and (T.is_nullable(lt) or T.is_nullable(rt)):
            return self._reference_comparison(op, left, lt, right, rt)
        if op in ("/", "MOD", "=", "<>", "<", ">", "<=", ">="):
            # An operation in an unsigned type sees its operands as unsigned register
            # values: a negative intermediate (`-u`, `a - b`) is 2**n minus it.
            operand_type = t if op in ("/", "MOD") else T.common_type(lt, rt)
            left = self._in_units_of(left, lt, operand_type)
            right = self._in_units_of(right, rt, operand_type)
            left = self._unsigned_view(left, operand_type)
            right = self._unsigned_view(right, operand_type)
        if op in ("AND_THEN", "OR_ELSE"):
            word = "and" if op == "AND_THEN" else "or"
            return Code(f"({left.text} {word} {right.text})", 1)
        if op in ("AND", "OR", "XOR"):
            # CODESYS evaluates both operands (no short circuit): the bitwise operators do,
            # and on Python bools they give bools.
            sym = {"AND": "&", "OR": "|", "XOR": "^"}[op]
            return Code(f"({left.text} {sym} {right.text})", max(left.bits, right.bits),
                        nonneg=left.nonneg and right.nonneg)
        if op in ("=", "<>", "<", ">", "<=", ">="):
            pyop = {"=": "==", "<>": "!="}.get(op, op)
            return Code(f"({left.text} {pyop} {right.text})", 1)
        real = is_real(t)
        if real and op in ("+", "-", "*", "/", "**"):
            return self._real_operation(op, left, right, T.strip(t) is T.REAL)
        if op in ("/", "MOD") and not real and int_bits(t) is not None:
            divisor = self._positive_constant(e.right)
            if divisor is not None:
                return self._by_constant(op, left, divisor, t, scope)
        if op == "/":
            if not (int_bits(lt) and int_bits(rt)) and is_real(lt):
                return self._real_operation(op, left, right, False)
            if int_bits(t) is not None and T.strip(t).category == "time":
                if is_real(rt):
                    return Code(f"rt__real_to_int({left.text} / {right.text})", magnitude_bits(t))
            # MIN / -1 is the one quotient larger than its dividend (by one bit).
            return self._register(Code(f"rt__idiv({left.text}, {right.text})", left.bits + 1), t)
        if op == "MOD":
            return self._register(Code(f"rt__imod({left.text}, {right.text})", left.bits), t)
        if op == "*" and int_bits(t) is not None and T.strip(t).category == "time" and \
                (is_real(lt) or is_real(rt)):
            return Code(f"rt__real_to_int({left.text} * {right.text})", magnitude_bits(t))
        pyop = {"+": "+", "-": "-", "*": "*"}[op]
        bits = left.bits + right.bits if op == "*" else max(left.bits, right.bits) + 1
        return self._register(Code(f"({_ungrouped(left, op)} {pyop} {right.text})", bits,
                                   level=_level(op)), t)

    def _real_operation(self, op: str, left: Code, right: Code, single: bool) -> Code:
        """A REAL or LREAL + - * / or **. Python computes in double; a REAL operation's
        result is then rounded to single precision, as the PLC's FPU rounds every
        single-precision instruction (an operation of two singles computed in double and
        rounded once is the correctly rounded single result: double has more than twice
        the digits). Two literals are folded here with the same rounding."""
        if op != "**":
            folded = folded_real(left.text, op, right.text, single)
            if folded is not None:
                return folded
        if op == "**":
            text = f"rt__expt({left.text}, {right.text})"
        elif op == "/":
            divisor = number_literal(right.text)
            # No division by zero to turn into ±inf/NaN: Python's own operator.
            text = f"({left.text} / {right.text})" if divisor is not None and divisor != 0.0 \
                else f"rt__fdiv({left.text}, {right.text})"
        else:
            text = f"({left.text} {op} {right.text})"
        if not single:
            return Code(text, 0)
        return Code(f"rt__to_real({text})", 0, single=True)

    def _date_time_arithmetic(self, e: A.Binary, scope: Scope) -> Code:
        """`+` or `-` with a DATE, TOD or DT operand (and ADD_DT_TIME, SUB_DT_DT and the
        like, which become these operators): a call of the run time's function for the
        two operand types, which converts between their units."""
        left_type = type_name(T.strip(self.program.type_of(e.left)))
        right_type = type_name(T.strip(self.program.type_of(e.right)))
        op_name = "add" if e.op == "+" else "sub"
        fn = self.helper(f"dt__{op_name}_{left_type}_{right_type}",
                         f"SF.date_time_arithmetic({e.op!r}, {left_type!r}, {right_type!r})")
        left, right = self.expr(e.left, scope), self.expr(e.right, scope)
        result = T.strip(self.program.type_of(e))
        return Code(f"{fn}({self._exact(left).text}, {self._exact(right).text})",
                    magnitude_bits(result), nonneg=is_point_in_time(result))

    def _unsigned_view(self, code: Code, t: Optional[T.Type]) -> Code:
        """`code` as the unsigned register value an unsigned operation works on. Types
        narrower than the register are promoted to it as signed values (every USINT or
        UINT value fits), as the C-like code CODESYS generates does; UDINT, ULINT, DWORD
        and LWORD fill it and are operated on unsigned."""
        if t is None or int_bits(t) is None or code.nonneg:
            return code
        width, signed = self._register_of(t)
        if signed:
            return code
        return Code(wrap_text(code.text, width, False), width, nonneg=True)

    def _positive_constant(self, e: A.Expr) -> Optional[int]:
        from ..semantics.constants import const_int
        value = const_int(e, self._const_lookup)
        return value if value is not None and value > 0 else None

    def _by_constant(self, op: str, left: Code, divisor: int, t: T.Type, scope: Scope) -> Code:
        """`x / c` and `x MOD c` for a constant c > 0: Python's // and % where x >= 0,
        negated where x < 0, which is the IEC truncation (no helper call)."""
        pyop = "//" if op == "/" else "%"
        test, x = self._once(left, scope)
        text = f"({x} {pyop} {divisor} if {test} >= 0 else -(-{x} {pyop} {divisor}))"
        bits = left.bits if op == "MOD" else max(0, left.bits - divisor.bit_length() + 1)
        return Code(text, bits, nonneg=left.nonneg)

    def _integer_chain(self, e: A.Binary, t: T.Type, scope: Scope) -> Code:
        """Integer + - *: exact while the result fits the register, else computed modulo
        2**register_width with the wrap left pending (mod-2**n arithmetic gives the same
        result however many of + - * run before the one wrap)."""
        width, signed = self._register_of(t)
        left, right = self.lazy_expr(e.left, scope), self.lazy_expr(e.right, scope)
        # A TIME operand of an LTIME operation counts its milliseconds as nanoseconds.
        left = self._in_units_of(left, self.program.type_of(e.left), t)
        right = self._in_units_of(right, self.program.type_of(e.right), t)
        # An operand computed in a narrower register owes its own wrap first.
        if left.pending is not None and left.pending != (width, signed):
            left = self._exact(left)
        if right.pending is not None and right.pending != (width, signed):
            right = self._exact(right)
        # `a + b + c` as Python reads it, not `((a + b) + c)`: a sum of hundreds of terms
        # (FBD editors write them) stays within Python's 200 nested parentheses.
        text = f"({_ungrouped(left, e.op)} {e.op} {right.text})"
        level = _level(e.op)
        limit = width - 1 if signed else width
        if left.pending or right.pending:
            return Code(text, limit + 1, pending=(width, signed), level=level)
        bits = left.bits + right.bits if e.op == "*" else max(left.bits, right.bits) + 1
        nonneg = e.op != "-" and left.nonneg and right.nonneg
        if bits <= limit and (signed or nonneg):
            return Code(text, bits, nonneg=nonneg, level=level)
        # Overflow is possible, or a negative result in an unsigned register.
        return Code(text, limit + 1, pending=(width, signed), level=level)

    def _register_of(self, t: T.Type) -> tuple[int, bool]:
        """(width, signed) of the register an operation of type `t` computes in: at least
        the register width; a type narrower than that is promoted to it as a signed value
        (every USINT or UINT value fits), wider or equal ones keep their signedness."""
        width, signed = int_bits(t)
        if width < self.register_bits:
            return self.register_bits, True
        return width, signed

    def _register(self, code: Code, t: T.Type) -> Code:
        """Keep an intermediate integer result within the register width, as the PLC does."""
        if int_bits(t) is None:
            return code
        width, signed = self._register_of(t)
        limit = width - 1 if signed else width
        if code.bits <= limit:
            return code
        return Code(wrap_text(code.text, width, signed), limit)


def _level(op: str) -> str:
    """The precedence level of an integer operator: "+" for + and -, "*" for *."""
    return "+" if op in ("+", "-") else "*" if op == "*" else ""


def _ungrouped(code: Code, op: str) -> str:
    """The text of `code` for the left of `op`: without its parentheses when it is a
    generated group of the same level (`(a + b)` on the left of `- c`), so that a sum of
    thousands of terms stays within Python's 200 nested parentheses."""
    if code.level and code.level == _level(op):
        return code.text[1:-1]
    return code.text
