"""Calls of the standard functions and of the type conversions.

The IEC standard functions by their argument types (arithmetic, selection MIN/MAX/LIMIT/
SEL/MUX, bit shifts and rotations, strings, time and date), SIZEOF, the ST unit tests'
assertions, and every `<type>_TO_<type>` conversion (folded at compile time for a
constant argument).

User POUs are CallsMixin's; the run-time implementations of the functions live in
stdlib/functions.py.
"""

from __future__ import annotations

from typing import Optional

from ..frontend import ast as A
from ..frontend import literals as L
from ..semantics import stdlib as SL
from ..semantics import types as T
from ..semantics.layout import size_of
from ..semantics.checker import Conversion
from ..semantics.checker.standard_calls import bind_standard_arguments
from .code import Code, CompileError, Scope, py_name
from .facts import int_bits, is_integer, is_real, magnitude_bits, type_name, variable_dims
from .folding import (
    INTEGER_TEXT, bcd_conversion, folded_conversion, is_single_literal, wrap_text,
)


# The types of the function inputs that an argument is stored into (see _as_input).
_NUMBER_CATEGORIES = ("signed", "unsigned", "bits", "real")

# The time and date functions that are an operator (ADD_DT_TIME(a, b) is a + b).
_TIME_OPERATOR_FUNCTIONS = {
    "ADD_TIME": "+", "SUB_TIME": "-", "MUL_TIME": "*", "DIV_TIME": "/", "ADD_TOD_TIME": "+",
    "ADD_DT_TIME": "+", "SUB_DATE_DATE": "-", "SUB_TOD_TIME": "-", "SUB_TOD_TOD": "-",
    "SUB_DT_TIME": "-", "SUB_DT_DT": "-",
}


# Tc2_System's and SysMem's byte operations: the helpers of runtime/memory.py.
_MEMORY_FUNCTIONS = {"MEMCPY": "rt__memcpy", "MEMMOVE": "rt__memcpy", "MEMSET": "rt__memset",
                     "MEMCMP": "rt__memcmp", "SYSMEMCPY": "rt__memcpy",
                     "SYSMEMMOVE": "rt__memcpy", "SYSMEMSET": "rt__memset",
                     "SYSMEMCMP": "rt__memcmp"}


class StandardCallsMixin:
    """Generator methods that emit standard function calls and conversions."""

    def _sizeof(self, c: A.Call, scope: Scope) -> Code:
        """SIZEOF of a variable or of a type (whose name the checker typed as it)."""
        value = c.args[0].value
        t = T.strip(self.program.type_of(value))
        if variable_dims(t):
            counts = [f"({hi} - {lo} + 1)" for lo, hi in
                      (self._dim_bounds(value, k, scope) for k in range(len(t.dims)))]
            return Code(f"{' * '.join(counts)} * {size_of(t.element)}", 32, nonneg=True)
        return Code(repr(size_of(t)), 16, True)

    def _std_call(self, f: SL.StdFunction, c: A.Call, scope: Scope) -> Code:
        """A call of a standard function, with the EN and ENO it may give: with EN FALSE
        the function does not run, its result is its type's initial value (as MatIEC,
        the OpenPLC compiler, gives it) and ENO is FALSE; else ENO is TRUE."""
        control = {a.name.upper(): a for a in c.args if a.name is not None and
                   a.name.upper() in ("EN", "ENO") and SL.parameter_named(f.params, a.name) is None}
        if not control and all(a.name is None for a in c.args):
            return self._std_value(f, c, scope)
        if control and scope.indent is None:
            raise CompileError(c.span, "a call with EN or ENO cannot stand in an initial value")
        left_out = {id(a) for a in control.values()}
        # The inputs in their declared order, as positional arguments: a formal call
        # (SUB(IN2 := 3, IN1 := 10)), or one whose positional arguments follow formal ones.
        rest = [a for a in c.args if id(a) not in left_out]
        ordered = [A.Argument(None, a.value, span=a.span) for _, _, a in
                   sorted(bind_standard_arguments(f, rest), key=lambda b: b[0])]
        inner = A.Call(c.callee, tuple(ordered), span=c.span)
        t = self.program.types.get(id(c), T.VOID)
        self.program.types[id(inner)] = t
        if id(c) in self.program.symbols:      # __POUNAME's name
            self.program.symbols[id(inner)] = self.program.symbols[id(c)]
        try:
            value = self._std_value(f, inner, scope)
        finally:
            del self.program.types[id(inner)]
            self.program.symbols.pop(id(inner), None)
        if not control:
            return value
        indent = scope.indent
        en, eno = control.get("EN"), control.get("ENO")
        enabled = "True"
        if en is not None and en.value is not None:
            enabled = scope.temp()
            self.emit(indent, f"{enabled} = {self.expr(en.value, scope).text}")
        result = Code("None")
        if t is not T.VOID:
            result = Code(scope.temp(), value.bits, True)
            self.emit(indent, f"{result.text} = ({value.text} if {enabled} else "
                              f"{self.default_value(t)})")
        elif enabled != "True":
            self.emit(indent, f"if {enabled}: {value.text}")
        else:
            self.emit(indent, value.text)
        if eno is not None and eno.value is not None:
            self._store(eno.value, Code(f"(not {enabled})" if eno.negated else enabled, 1),
                        T.BOOL, scope, indent)
        return result

    def _query_interface(self, c: A.Call, scope: Scope) -> Code:
        """__QUERYINTERFACE(source, dest): dest := the instance behind source when its FB
        implements dest's interface (or one extending it), else 0; TRUE when it does."""
        if scope.indent is None:
            raise CompileError(c.span, "__QUERYINTERFACE cannot stand in an initial value")
        named = {a.name.upper(): a.value for a in c.args if a.name is not None}
        source, dest = (named["SOURCE"], named["DEST"]) if named else \
            (c.args[0].value, c.args[1].value)
        dest_type = self.program.type_of(dest)
        interface = T.strip(dest_type).pou.name.upper()
        found = scope.temp()
        self.emit(scope.indent, f"{found} = {self.expr(source, scope).text}")
        self.emit(scope.indent, f"{found} = ({found} if {found} is not None and "
                                f"{interface!r} in b__type({found}).implements__ else None)")
        self._store(dest, Code(found, 0, True), dest_type, scope, scope.indent)
        return Code(f"({found} is not None)", 1)

    def _std_value(self, f: SL.StdFunction, c: A.Call, scope: Scope) -> Code:
        """The value of a call of a standard function (its EN and ENO left out)."""
        if f.name == "SIZEOF":     # nothing to evaluate: SIZEOF(ST_Event) names a type
            return self._sizeof(c, scope)
        if f.name in ("__NEW", "__DELETE"):     # (compiler/pointers.py)
            return self.heap_call(f.name, c, scope)
        t = self.program.types.get(id(c), T.VOID)
        params = list(f.params)
        if f.extensible and len(c.args) > len(params):
            params += [params[-1]] * (len(c.args) - len(params))
        # (_std_call made the arguments positional, in the inputs' order.)
        args = [(self.expr(a.value, scope), self.program.type_of(a.value)) for a in c.args]
        args = self._as_inputs(args, params)
        texts = [a.text for a, _ in args]
        name = f.name
        if name in SL.TEST_FUNCTIONS:
            return self._test_call(name, c, args)
        real = is_real(t)
        bits = max((a.bits for a, _ in args), default=0)
        if name in ("SQRT", "LN", "LOG", "EXP", "SIN", "COS", "TAN", "ASIN", "ACOS", "ATAN",
                    "ATAN2", "EXPT"):
            fn = self.helper(f"sf__{name.lower()}", f"SF.{name.lower()}")
            if T.strip(t) is T.REAL:   # the single-precision result of the REAL function
                return Code(f"rt__to_real({fn}({', '.join(texts)}))", 0, single=True)
            return Code(f"{fn}({', '.join(texts)})", 0)
        # A selection among REAL values gives one of them: exact when they all are.
        chosen = [a for a, _ in (args[1:] if name in ("SEL", "MUX") else args)]
        single = real and all(a.single or is_single_literal(a.text) for a in chosen)
        if name == "ABS":     # an INT result holds ABS(-32768) as -32768, as on the PLC
            return self._as_result(Code(f"b__abs({texts[0]})", bits + 1), t) if not real \
                else Code(f"b__abs({texts[0]})", 0, single=single)
        if name in ("MAX", "MIN") and len(args) == 2:
            return Code(self._selection(name, args[0][0], args[1][0], scope), bits,
                        single=single)
        if name in ("MAX", "MIN"):
            return Code(f"b__{name.lower()}({', '.join(texts)})", bits, single=single)
        if name == "LIMIT":
            low, value, high = (a for a, _ in args)
            bounded = Code(self._selection("MAX", low, value, scope), bits)
            return Code(self._selection("MIN", bounded, high, scope), bits, single=single)
        # SEL and MUX compute only the input they select, as CODESYS and TwinCAT document
        # (SEL(FALSE, a, x / 0) is a, no division fault).
        if name == "SEL":
            return Code(f"({texts[2]} if {texts[0]} else {texts[1]})", bits, single=single)
        if name == "MUX":
            return Code(self._multiplexed(args[0][0], texts[1:], c, scope), bits, single=single)
        if name == "MOVE":
            return args[0][0]
        if name in ("ADD", "MUL", "SUB", "DIV", "MOD"):
            folded = c.args[0].value
            from functools import reduce
            op = {"ADD": "+", "MUL": "*", "SUB": "-", "DIV": "/", "MOD": "MOD"}[name]
            node = reduce(lambda acc, a: A.Binary(op, acc, a.value, span=c.span), c.args[1:], folded)
            self.program.types[id(node)] = t
            self._type_fold(node, t)
            return self.expr(node, scope)   # CODESYS's ADD is its + operator, and so on
        if name in ("GT", "GE", "EQ", "LE", "LT", "NE"):
            pyop = {"GT": ">", "GE": ">=", "EQ": "==", "LE": "<=", "LT": "<", "NE": "!="}[name]
            pairs = [f"({texts[i]} {pyop} {texts[i + 1]})" for i in range(len(texts) - 1)]
            return Code("(" + " and ".join(pairs) + ")", 1)
        if name in ("AND", "OR", "XOR"):
            sym = {"AND": "&", "OR": "|", "XOR": "^"}[name]
            return Code("(" + f" {sym} ".join(texts) + ")", bits)
        if name == "NOT":
            width, signed = int_bits(t) or (1, False)
            if T.strip(t) is T.BOOL:
                return Code(f"(not {texts[0]})", 1)
            return Code(f"(~{texts[0]})" if signed else f"({texts[0]} ^ {(1 << width) - 1})", width)
        if name in ("SHL", "SHR", "ROL", "ROR"):
            width, signed = int_bits(t)
            # One helper per operation, width and signedness (SHR of an INT is arithmetic,
            # of a WORD logical: the two must not share a name).
            fn = self.helper(f"rt__{name.lower()}{'_s' if signed else ''}{width}",
                             f"rt__shift_op({name!r}, {width}, {signed})")
            return Code(f"{fn}({texts[0]}, {texts[1]})", width)
        if name in ("LEN", "LEFT", "RIGHT", "MID", "CONCAT", "INSERT", "DELETE", "REPLACE", "FIND"):
            return self._string_call(name, c, [a for a, _ in args], scope)
        if name == "TRUNC":
            return Code(f"SF.trunc({texts[0]})", 31)
        if name in _TIME_OPERATOR_FUNCTIONS:
            node = A.Binary(_TIME_OPERATOR_FUNCTIONS[name], c.args[0].value, c.args[1].value,
                            span=c.span)
            self.program.types[id(node)] = t
            return self.expr(node, scope)
        if name == "CONCAT_DATE_TOD":
            fn = self.helper("sf__concat_date_tod", "SF.concat_date_tod")
            return Code(f"{fn}({', '.join(texts)})", 32, nonneg=True)
        if name in ("LOWER_BOUND", "UPPER_BOUND"):
            _, array, k = self._bound_call(c)
            low, high = self._dim_bounds(array, k, scope)
            text = low if name == "LOWER_BOUND" else high
            if INTEGER_TEXT.fullmatch(text):
                return Code(text, abs(int(text)).bit_length(), True, nonneg=int(text) >= 0)
            return Code(text, magnitude_bits(T.DINT), True)
        if name in ("ADR", "REF"):
            return Code(self.pointer_to(c.args[0].value, scope), 0)
        if name in _MEMORY_FUNCTIONS:
            return Code(f"{_MEMORY_FUNCTIONS[name]}({', '.join(texts)})", 64)
        if name == "TIME":
            return Code(f"{self.helper('sf__time_since_start', 'SF.time_since_start')}()", 32)
        if name == "__POUNAME":
            pou_name = self.program.symbol_of(c)
            return Code(repr(pou_name.text), 0, True, strlen=len(pou_name.text))
        if name == "__QUERYINTERFACE":
            return self._query_interface(c, scope)
        if name == "__QUERYPOINTER":     # dest := the instance behind source (pointers.py)
            return self.query_pointer(c, scope)
        if name == "__ISVALIDREF":
            # The reference variable's own value (its binding), None while unbound; the
            # checker made the argument a REFERENCE TO variable.
            e = c.args[0].value
            sym = self.program.symbol_of(e)
            binding = self.var_place(sym, scope) if isinstance(e, A.Name) else \
                f"{self.expr(e.base, scope).text}.{py_name(sym.name)}"
            return Code(f"({binding} is not None)", 1)
        raise CompileError(c.span, f"the standard function {name} is not supported yet")

    def _as_inputs(self, args: list[tuple[Code, T.Type]],
                   params: list[SL.Param]) -> list[tuple[Code, T.Type]]:
        """The arguments of a standard function as its inputs hold them. Those of its
        shared type T are in T's units (MAX(T#1s, LTIME#2s) compares nanoseconds), and an
        input of a number type is a store into it: the register value of an INT `k + 1`
        wraps to the INT input (MAX(k + 1, 5) of k = 32767 is 5), an integer given to a
        REAL input becomes a REAL."""
        common: Optional[T.Type] = None
        for (_, arg_type), p in zip(args, params):
            if p.shared:
                common = arg_type if common is None else T.common_type(common, arg_type)
        if common is not None:
            args = [(self._in_units_of(code, arg_type, common) if p.shared else code, arg_type)
                    for (code, arg_type), p in zip(args, params)]
        return [(self._as_input(code, arg_type, common if p.shared else arg_type), arg_type)
                for (code, arg_type), p in zip(args, params)]

    def _as_result(self, code: Code, t: T.Type) -> Code:
        """The value a function returns in its result type `t`: an integer wraps to the
        type's width, where an operator's value stays in the register (ABS(k + 1) of the
        INT k = 32767 is -32768, `-(k + 1)` is 32768 until it is stored)."""
        return self._as_input(code, t, t) if int_bits(t) is not None else code

    def _as_input(self, code: Code, source: T.Type, target: Optional[T.Type]) -> Code:
        """`code` stored into a function input of the number type `target` (anything else
        is passed as it is)."""
        t = T.strip(target) if target is not None else None
        if not isinstance(t, T.Elementary) or t.category not in _NUMBER_CATEGORIES:
            return code
        if t.category == "real" and int_bits(source) is not None and \
                magnitude_bits(source) <= (24 if t.bits == 32 else 53):
            # An integer the type holds exactly: made a float, nothing to round (MAX(i, 0.5)
            # of the INT 0 is the REAL 0.0, not the integer 0; -MAX(...) is then -0.0).
            return Code(f"b__float({code.text})", 0, single=magnitude_bits(source) <= 24)
        text = self.coerce(code, source, t)
        if text == code.text:
            return code
        if t.category == "real":
            return Code(text, 0, single=t.bits == 32)
        return Code(text, magnitude_bits(t), nonneg=t.category != "signed")

    def _test_call(self, name: str, c: A.Call, args: list[tuple[Code, T.Type]]) -> Code:
        """An assertion of an ST unit test: a call into the program's test log `TESTS__`
        with the values, the site of the call (its file:line) and, for ASSERT_EQUAL, a
        function that writes a value as ST text (enum names, T#1s500ms, 'text')."""
        if name == "TEST_FINISHED":
            return Code("TESTS__.finish()")
        site = self.site(c.span, name)
        texts = [code.text for code, _ in args]
        if name in ("ASSERT_TRUE", "ASSERT_FALSE"):
            return Code(f"TESTS__.check({name == 'ASSERT_TRUE'}, {texts[0]}, {site}, {texts[1]})")
        (_, e_type), (_, a_type) = args[0], args[1]
        common = T.common_type(e_type, a_type) or T.strip(a_type)
        if name == "ASSERT_NEAR":
            common = SL.real_for(common)
        if isinstance(T.strip(common), T.IntLiteralType):
            common = T.LINT
        values = [self.coerce(code, source, common) for code, source in args[:2]]
        if name == "ASSERT_NEAR":
            tolerance = self.coerce(*args[2], common)
            return Code(f"TESTS__.near({values[0]}, {values[1]}, {tolerance}, {site}, {texts[3]}, "
                        f"{self._st_formatter(common)})")
        return Code(f"TESTS__.equal({values[0]}, {values[1]}, {site}, {texts[2]}, "
                    f"{self._st_formatter(common)})")

    def _st_formatter(self, t: T.Type) -> str:
        """A helper that writes a value of type `t` as an ST engineer reads it."""
        t = T.strip(t)
        if isinstance(t, T.EnumType):
            names = {value: f"{t.name}#{spelling}" for spelling, value in t.values.values()}
            return self.helper(f"fmt__{t.name}", f"{names!r}.get")
        if isinstance(t, T.StringType):
            return "rt__st_quoted"
        if isinstance(t, T.SubrangeType):
            t = t.base
        if isinstance(t, T.Elementary) and t.category == "bits":
            return "rt__st_hex"     # WORD 16#FF00 reads better than 65280
        if isinstance(t, T.Elementary) and t.name not in ("STRING", "WSTRING"):
            return self.helper(f"fmt__{t.name}", f"SF.conversion({t.name!r}, 'STRING')")
        return "repr"

    def _string_call(self, name: str, c: A.Call, args: list[Code], scope: Scope) -> Code:
        """A string function. Where the argument lengths are known to stay within the
        255 characters the standard functions work on, the common ones become Python
        string operations (several times faster than the general functions)."""
        from ..semantics.constants import const_int
        limit = 255   # STRING(255): what CODESYS's string functions take and return
        lengths = [a.strlen for a in args]
        # The string arguments (the others are lengths and positions, of no length).
        strings = range(len(args)) if name == "CONCAT" else \
            (0, 1) if name in ("FIND", "INSERT", "REPLACE") else (0,)
        fits = all(lengths[i] is not None and lengths[i] <= limit for i in strings)
        texts = [a.text for a in args]
        if fits and name == "CONCAT":
            total = sum(n for n in lengths if n is not None)
            text = "(" + " + ".join(texts) + ")"
            if total > limit:
                return Code(f"{text}[:{limit}]", 0, strlen=limit)
            return Code(text, 0, strlen=total)
        if fits and name == "LEN":
            return Code(f"b__len({texts[0]})", max(1, (lengths[0] or 0).bit_length()))
        if fits and name == "FIND" and isinstance(c.args[1].value, A.StringLiteral) \
                and L.string_value(c.args[1].value.text):
            return Code(f"({texts[0]}.find({texts[1]}) + 1)", max(1, (lengths[0] or 0).bit_length()))
        if fits and name in ("LEFT", "RIGHT"):
            count = const_int(c.args[1].value, self._const_lookup) if len(c.args) > 1 else None
            if count is not None and count > 0:
                sliced = f"{texts[0]}[:{count}]" if name == "LEFT" else f"{texts[0]}[-{count}:]"
                return Code(sliced, 0, strlen=min(count, lengths[0]))
        if fits and name == "MID":
            # Positions P .. P+L-1 that exist: Python's slice clips at the end itself.
            s_text, l_text, _ = texts
            p_first, p_var = self._once(args[2], scope)
            start = scope.temp()
            text = f"{s_text}[({start} := b__max({p_first} - 1, 0)):b__max({p_var} - 1 + {l_text}, {start})]"
            return Code(text, 0, strlen=lengths[0])
        fn = self.helper(f"sf__{name}", f"SF.{name}")
        text = f"{fn}({', '.join(texts)})"
        if name in ("LEN", "FIND"):
            return Code(text, 8)
        longest = lengths[0] if name in ("LEFT", "RIGHT", "MID", "DELETE") and fits else limit
        return Code(text, 0, strlen=min(limit, longest if fits else limit))

    @staticmethod
    def _once(code: Code, scope: Scope) -> tuple[str, str]:
        """For an expression used more than once: the text for its first (evaluated)
        use and for the uses after it. A simple one is repeated; any other is stored in
        a temporary at its first use (`(t__1 := ...)`, then `t__1`)."""
        if code.simple:
            return code.text, code.text
        temp = scope.temp()
        return f"({temp} := {code.text})", temp

    def _selection(self, name: str, first: Code, second: Code, scope: Scope) -> str:
        """MAX or MIN of two values as a conditional expression rather than a call of
        Python's max/min (a call costs several times the comparison), with their result:
        max(a, b) is b only if b > a, min(a, b) is b only if b < a, so a NaN compares as
        it does in them. Each operand is evaluated once, the first first; one that is not
        simple goes through a temporary."""
        a_first, a = self._once(first, scope)
        b_first, b = self._once(second, scope)
        test = "<" if name == "MAX" else ">"
        return f"({b} if {a_first} {test} {b_first} else {a})"

    def _multiplexed(self, selector: Code, inputs: list[str], c: A.Call, scope: Scope) -> str:
        """MUX(K, IN0, ..., INn) as a chain of conditional expressions: the K-th input, the
        last one for a K beyond it (CODESYS passes INn on), a located fault for a negative
        K, which CODESYS leaves undefined."""
        first, k = self._once(selector, scope)
        site = self.site(c.span, "MUX selector")
        last = len(inputs) - 1      # at least 1: the checker wants two inputs or more
        chain = f"{inputs[last]} if {k} >= {last} else rt__mux_negative({k}, {site})"
        for i in range(last - 1, -1, -1):
            chain = f"{inputs[i]} if {first if i == 0 else k} == {i} else {chain}"
        return f"({chain})"

    def _type_fold(self, node: A.Binary, t: T.Type) -> None:
        if isinstance(node.left, A.Binary) and id(node.left) not in self.program.types:
            self.program.types[id(node.left)] = t
            self._type_fold(node.left, t)

    def _conversion_call(self, conv: Conversion, c: A.Call, scope: Scope) -> Code:
        arg = c.args[0].value
        value = self.expr(arg, scope)
        source = T.strip(self.program.type_of(arg))
        declared = T.strip(conv.source) if conv.source is not None else None
        if is_integer(declared) and (is_integer(source) or isinstance(source, T.IntLiteralType)):
            # An integer argument is widened to the conversion's own input type, as a store
            # into it: DINT_TO_REAL(a - b) of two INTs converts the 32-bit difference.
            source = declared
        target = T.strip(conv.target)
        source_name = type_name(T.concrete(source)) if not isinstance(source, T.EnumType) else "DINT"
        target_name = type_name(target)
        # Bits of the magnitude of the value converted: its source type's, or fewer when
        # the argument's arithmetic says so (INT - INT needs 17).
        magnitude = magnitude_bits(source)
        if int_bits(source) is not None and isinstance(source, T.Elementary):
            if value.pending is None:
                magnitude = min(magnitude, value.bits)
            # The conversion takes a value of its source type: wrap a wider intermediate.
            value = Code(self.coerce(value, source, source), value.bits, nonneg=value.nonneg)
        if conv.kind in ("from_bcd", "to_bcd"):
            return bcd_conversion(conv.kind, value, T.concrete(source), target)
        if conv.kind == "trunc":
            width, signed = int_bits(target)
            return Code(wrap_text(f"rt__truncate({value.text})", width, signed), magnitude_bits(target))
        if source_name == target_name:
            return value
        folded = folded_conversion(value.text, T.concrete(source), target, source_name,
                                    target_name)
        if folded is not None:
            return folded
        to_single = isinstance(target, T.Elementary) and target.category == "real" and \
            target.bits == 32
        if isinstance(target, T.Elementary) and target.category == "real" and \
                isinstance(source, T.Elementary) and source.is_integral and \
                magnitude <= (24 if to_single else 53):
            # Every value the argument can have is exact in the target: nothing to round.
            return Code(f"b__float({value.text})", 0, single=to_single)
        fn = self.helper(f"cv__{source_name}_{target_name}",
                         f"SF.conversion({source_name!r}, {target_name!r})")
        code = Code(f"{fn}({value.text})", magnitude_bits(target), single=to_single)
        if isinstance(target, T.StringType):
            bits = int_bits(source) if isinstance(source, T.Elementary) and source.is_integral else None
            if bits is not None:
                width, signed = bits
                code.strlen = len(str(-(1 << (width - 1)) if signed else (1 << width) - 1))
            else:
                code.strlen = 255
        return code
