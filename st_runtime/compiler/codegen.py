"""Code generation: a checked ST program becomes one Python module.

Every type decision is taken here, at compile time, from the checker's side tables: the
generated code holds no type tests, only the operations the types call for (a wrap on an
integer store, a single-precision rounding on a REAL store, a truncating division...).

Shape of the generated module:
- `Globals__`: one object `G` holding every VAR_GLOBAL.
- a class per STRUCT (`S_<name>`), FUNCTION_BLOCK (`FB_<name>`) and PROGRAM (`P_<name>`),
  with `__slots__`, `__init__` (initial values), `copy__`, and for POUs `body__` plus
  `m__<method>`, `get__/set__<property>`, `a__<action>`; a UNION's class (`S_<name>`
  too) has one bytearray and a property per member over it (runtime/union.py);
- a Python function per FUNCTION (`F_<name>`), whose variables are Python locals.
Names of things the generator adds contain a double underscore, which IEC identifiers
cannot, so they never collide with the user's names.

Each emitted line remembers the ST span it came from (`ModuleCode.line_spans`), so a
Python exception raised in generated code is reported at the ST statement.
"""

from __future__ import annotations

import keyword
import math
import re
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Iterator, Optional

from ..frontend import ast as A
from ..frontend import literals as L
from ..semantics import stdlib as SL
from ..semantics import types as T
from ..semantics.checker import ActionRef, CheckedProgram, Conversion, ResultValue
from ..semantics.index import PouSymbol, PropertySymbol, VarSymbol, fb_init_arguments
from ..runtime.values import to_real, wrap_signed, wrap_unsigned
from ..source import Span
from .stdlib.functions import bcd_to_int, int_to_bcd, unit_ns

# Width of the intermediate results of integer arithmetic: CODESYS computes in the target's
# register width (32 bits on x86/ARM, 64 on x64) and truncates only on store.
REGISTER_BITS = 32


class CompileError(Exception):
    """A construct the checker accepts but the engine cannot run; carries a span."""

    def __init__(self, span: Span, message: str):
        super().__init__(message)
        self.span = span
        self.message = message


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


def _sym_key(name: str) -> str:
    return name.upper()


# ---------------------------------------------------------------- type facts


def _int_bits(t: T.Type) -> Optional[tuple[int, bool]]:
    """(width, signed) of an integer-like type, or None."""
    s = T.strip(t)
    if isinstance(s, T.Elementary):
        if s.category == "signed":
            return s.bits, True
        if s.category in ("unsigned", "bits"):
            return s.bits, False
        if s.category == "time":
            return (64, True) if s.long else (32, True)
        if s.category in ("date", "dt"):
            return 64, True
        if s.category == "tod":
            return (64, True) if s.long else (32, True)
        if s.category == "char":
            return s.bits, False
    if isinstance(s, T.EnumType):
        return _int_bits(s.base)
    return None


def _magnitude(t: T.Type) -> int:
    """Bits needed for the magnitude of any value of integer type `t`."""
    bits = _int_bits(t)
    if bits is None:
        return 64
    width, signed = bits
    return width - 1 if signed else width


def _is_real(t: T.Type) -> bool:
    s = T.strip(t)
    return isinstance(s, (T.RealLiteralType,)) or (isinstance(s, T.Elementary) and s.category == "real")


def _is_integer(t: Optional[T.Type]) -> bool:
    """A signed or unsigned integer type (not a bit string, TIME or enum)."""
    return isinstance(t, T.Elementary) and t.category in ("signed", "unsigned")


def _is_point_in_time(t: T.Type) -> bool:
    """A DATE, TOD or DT type, long or not: a point in time, where TIME is a duration."""
    s = T.strip(t)
    return isinstance(s, T.Elementary) and s.category in ("date", "tod", "dt")


def _unit_factor(source: T.Type, target: T.Type) -> int:
    """Units of the date/time type `target` in one unit of `source` when `target` is its
    long form (TIME to LTIME: 1000000 ns in a ms, DT to LDT 10**9); 1 for anything else."""
    s, t = T.strip(source), T.strip(target)
    if not (isinstance(s, T.Elementary) and isinstance(t, T.Elementary)
            and s.category == t.category and s.category in ("time", "date", "tod", "dt")):
        return 1
    return max(1, unit_ns(s.name) // unit_ns(t.name))


def _is_aggregate(t: T.Type) -> bool:
    """Structs, arrays and FB instances: values held as mutable Python objects."""
    return isinstance(T.strip(t), (T.StructType, T.ArrayType, T.PouInstanceType))


def _implemented(pou: PouSymbol) -> set[str]:
    """The upper-case names of the interfaces an FB implements: its own, its base FBs',
    and those they extend."""
    found: set[str] = set()
    stack = []
    p: Optional[PouSymbol] = pou
    while p is not None:
        stack.extend(p.interfaces)
        p = p.base
    while stack:
        interface = stack.pop()
        if interface.name.upper() not in found:
            found.add(interface.name.upper())
            stack.extend(interface.interfaces)
    return found


def _variable_dims(t: T.Type) -> list[int]:
    """The positions of the `*` dimensions of an ARRAY[*] type; none for anything else."""
    s = T.strip(t)
    if not isinstance(s, T.ArrayType):
        return []
    return [k for k, (lo, _) in enumerate(s.dims) if lo is None]


def _bound_names(home: str, k: int) -> tuple[str, str]:
    """Where the bounds of `*` dimension `k` (from 0) of the array at `home` are kept:
    beside it, as hidden parameters of its FUNCTION or METHOD or attributes of its FB."""
    return f"{home}__lo{k + 1}", f"{home}__hi{k + 1}"


def _hidden_bounds(v: VarSymbol) -> list[tuple[str, str]]:
    """(name, initial value) of the bounds that travel with an ARRAY[*] VAR_IN_OUT `v`;
    until a caller gives them its dimensions are empty (1..0 would do, 0..-1 is chosen)."""
    names = [_bound_names(py_name(v.name), k) for k in _variable_dims(v.type)]
    return [pair for lo, hi in names for pair in ((lo, "0"), (hi, "-1"))]


def _is_reference(t: T.Type) -> bool:
    """REFERENCE TO: passing a variable to an input of this type binds the reference."""
    return isinstance(t, T.PointerType) and t.kind == "REFERENCE"


def _passes_reference(param: VarSymbol) -> bool:
    """A parameter given the caller's variable itself, not a copy of its value: a
    VAR_IN_OUT (a scalar's reference, an aggregate's object) or a REFERENCE TO input."""
    return param.section == "VAR_IN_OUT" or _is_reference(param.type)


def _by_reference(sym: VarSymbol) -> bool:
    """A scalar VAR_IN_OUT: it holds a reference (get/set) to the caller's variable.
    (Aggregates are objects and passed as they are.)"""
    return sym.section == "VAR_IN_OUT" and not _is_aggregate(sym.type)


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


@dataclass
class Scope:
    """Where code is being generated: how ST variables map to Python expressions."""

    pou: Optional[PouSymbol]          # the POU (or method) whose body this is
    fb: Optional[PouSymbol] = None    # the FB/PROGRAM `self` stands for
    locals: set[int] = field(default_factory=set)   # ids of VarSymbols held as Python locals
    result: Optional[str] = None      # Python name of the result variable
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


class Generator:
    """Generates the module for one CheckedProgram."""

    def __init__(self, program: CheckedProgram, register_bits: int = REGISTER_BITS,
                 timing: Optional[str] = None, profile: Any = None,
                 unpreemptible: frozenset[str] = frozenset()):
        self.program = program
        self.register_bits = register_bits
        # see _program_keeps_addresses_private
        self._private_programs: dict[str, bool] = {}
        self._named_programs: Optional[set[str]] = None
        # Upper-case names of POUs that only the highest-priority task runs: nothing can
        # preempt them, so their statements only account their cost.
        self.unpreemptible = unpreemptible
        self._pou_name: Optional[str] = None
        # None: plain code (one task, nothing to preempt). "virtual": every statement adds
        # its modelled cost to CPU.t and lets a due interrupt run; "wall": the same check
        # against the wall clock.
        self.timing = timing
        self.profile = profile
        self.lines: list[str] = []
        self.spans: list[Optional[Span]] = []
        self.sites: list[tuple[Span, str]] = []
        self.struct_classes: dict[int, str] = {}
        self.type_inits: dict[int, Any] = {}
        self.helpers: dict[str, str] = {}      # name in module → import expression
        # VAR_STAT variables by their attribute of STATIC__ (see _static_name)
        self.statics: dict[str, VarSymbol] = {}
        # property accessors' symbols (by id) → 'FB__Property__get'
        self._accessor_paths: dict[int, str] = {}
        self._addressed: Optional[set[int]] = None   # see _addressed_variables
        self._bound_extent: Optional[tuple[int, int]] = None   # see _declared_bounds
        self._span: Optional[Span] = None
        self._checked_loops = 0   # enclosing loops whose rounds check the due time

    # ---------------------------------------------------------------- output

    def emit(self, indent: int, text: str, span: Optional[Span] = None) -> None:
        """Append one line of Python."""
        self.lines.append("    " * indent + text)
        self.spans.append(span if span is not None else self._span)

    def site(self, span: Span, what: str) -> int:
        """Register a run-time check location; its number goes into the generated code."""
        self.sites.append((span, what))
        return len(self.sites) - 1

    def helper(self, name: str, expression: str) -> str:
        """Bind a module-level helper once (e.g. a conversion function) and return its name."""
        self.helpers.setdefault(name, expression)
        return name

    # ---------------------------------------------------------------- module

    def generate(self) -> ModuleCode:
        """The whole module."""
        scope = self.program.scope
        self._collect_type_inits()
        body_start = len(self.lines)
        self.emit(0, "")
        for t in scope.types.values():
            # A type the engine cannot lay out is refused where it is used, not where it
            # is declared (a library may declare what a program never uses).
            if isinstance(t, T.StructType) and not self._cannot_lay_out(t, set()):
                self._struct_class(t)
        for t in list(self.struct_classes_pending()):
            self._struct_class(t)
        self._globals_class()
        order = self._pou_order()
        module = ModuleCode("", [], [])
        for pou in order:
            if pou.standard:
                continue
            if pou.kind == "FUNCTION":
                self._function(pou)
            elif pou.kind in ("FUNCTION_BLOCK", "PROGRAM"):
                cls = self._pou_class(pou)
                module.pou_classes[pou.name.upper()] = cls
                if pou.kind == "PROGRAM":
                    module.program_classes[pou.name.upper()] = cls
            elif pou.kind == "INTERFACE":
                self.emit(0, f"class I_{pou.name}:", pou.span)
                self.emit(1, f'"""INTERFACE {pou.name}."""')
                self.emit(1, "__slots__ = ()")
                self.emit(0, "")
        self.emit(0, "G = Globals__()")
        self._statics_class()
        header = ["# Generated by stplc from: " + ", ".join(u.path for u in self.program.units),
                  "from st_runtime.compiler.prelude import *  # noqa: F401,F403"]
        header += [f"{name} = {expr}" for name, expr in sorted(self.helpers.items())]
        lines = header + self.lines[body_start:]
        spans = [None] * len(header) + self.spans[body_start:]
        module.source = "\n".join(lines) + "\n"
        module.line_spans = spans
        module.sites = self.sites
        return module

    def _collect_type_inits(self) -> None:
        for unit in self.program.units:
            for item in unit.items:
                if isinstance(item, A.TypeDecl) and item.init is not None:
                    t = self.program.scope.types.get(item.name.upper())
                    if t is not None:
                        self.type_inits[id(t)] = item.init

    def struct_classes_pending(self) -> list[T.StructType]:
        """Anonymous structs (declared inline in a variable) still without a class."""
        found: list[T.StructType] = []

        def visit(t: T.Type) -> None:
            t = T.strip(t)
            if isinstance(t, T.StructType) and id(t) not in self.struct_classes:
                if all(f is not t for f in found):
                    found.append(t)
                for m in t.members.values():
                    visit(m.type)
            elif isinstance(t, T.ArrayType):
                visit(t.element)

        for sym in self._all_vars():
            visit(sym.type)
        return found

    def _all_vars(self) -> list[VarSymbol]:
        scope = self.program.scope
        out = list(scope.globals.values())
        for pou in scope.pous.values():
            out += list(pou.vars.values())
            for m in pou.methods.values():
                out += list(m.vars.values())
        return out

    def _pou_order(self) -> list[PouSymbol]:
        """POUs with every base FB before the FBs that extend it."""
        done: list[PouSymbol] = []
        seen: set[int] = set()

        def visit(p: PouSymbol) -> None:
            if id(p) in seen:
                return
            seen.add(id(p))
            if p.base is not None:
                visit(p.base)
            done.append(p)

        for p in self.program.scope.pous.values():
            visit(p)
        return done

    # ---------------------------------------------------------------- classes

    def struct_class(self, t: T.StructType) -> str:
        """The class name of a struct type (generated on first use)."""
        name = self.struct_classes.get(id(t))
        if name is None:
            name = self._struct_class(t)
        return name

    def _struct_class(self, t: T.StructType) -> str:
        if id(t) in self.struct_classes:
            return self.struct_classes[id(t)]
        name = f"S_{t.name}" if t.name.isidentifier() else f"S__anon{len(self.struct_classes)}"
        self.struct_classes[id(t)] = name
        if t.base is not None and any(s.union != t.union for s in T.struct_chain(t)):
            raise CompileError(self._type_span(t), f"{t.name}: a STRUCT and a UNION extending "
                               "one another are not supported by the execution engine")
        # A UNION extending a UNION has no base class: all the members share its bytes.
        base = self.struct_class(t.base) if t.base is not None and not t.union else None
        saved_lines, saved_spans = self.lines, self.spans
        self.lines, self.spans = [], []
        if t.union:
            self._union_class(t, name)
        else:
            own = [m for m in t.members.values()]
            fields = [(py_name(m.name), self.init_value(m.type, m.init) if m.init is not None
                       else self.default_value(m.type), None) for m in own]
            self._class_start(name, base, f"STRUCT {t.name}.", fields)
            self._copy_methods(base, [(m.name, m.type) for m in own], standard_base=False)
        struct_lines, struct_spans = self.lines, self.spans
        self.lines, self.spans = saved_lines, saved_spans
        self.lines.extend(struct_lines)
        self.spans.extend(struct_spans)
        return name

    def _union_class(self, t: T.StructType, name: str) -> None:
        """A UNION's class: one bytearray `mem__` the size of the largest member, and a
        property per member reading and writing its leading bytes (runtime/union.py),
        so the generated code reads and stores members exactly as a STRUCT's. The union
        starts zeroed, then holds the value of its first member that has an initial
        value (or the first member's default: an enum's first value, say)."""
        members = self._struct_members(t)
        self.emit(0, f"class {name}(rt__Union):")
        self.emit(1, f'"""UNION {t.name}: every member lies at byte 0 of mem__."""')
        self.emit(1, "__slots__ = ()")
        for m in members:
            self.emit(1, f"{py_name(m.name)} = {self._union_member(t, m)}", m.span)
        self.emit(0, "")
        self.emit(1, "def __init__(self):")
        self.emit(2, f"self.mem__ = bytearray({T.size_of(t)})")
        first = next((m for m in members if m.init is not None), members[0] if members else None)
        if first is not None:
            value = self.init_value(first.type, first.init) if first.init is not None \
                else self.default_value(first.type)
            self.emit(2, f"self.{py_name(first.name)} = {value}", first.span)
        self.emit(0, "")

    def _union_member(self, t: T.StructType, m: T.Member) -> str:
        """The property of UNION member `m`; a CompileError for a member whose bytes the
        engine does not lay out (a STRUCT, UNION, FB, pointer or array of those)."""
        accessor = self._union_accessor(m.type)
        if accessor is None:
            raise CompileError(m.span or Span("?", 0, 0, 0, 0),
                               f"UNION {t.name}: member '{m.name}' of type {m.type} is not "
                               "supported by the execution engine (union members can be "
                               "elementary types, enums, strings and arrays of them)")
        return accessor

    def _union_accessor(self, t: T.Type) -> Optional[str]:
        """The property expression of a union member of type `t`, or None."""
        s = T.strip(t)
        if not isinstance(s, T.ArrayType):
            codec = self._union_codec(s)
            return f"rt__union_scalar({codec})" if codec is not None else None
        codec = self._union_codec(s.element)
        if codec is None or any(lo is None for lo, _ in s.dims):
            return None
        shape = tuple(hi - lo + 1 for lo, hi in s.dims)
        return f"rt__union_array({codec}, {shape!r})"

    def _cannot_lay_out(self, t: T.Type, seen: set[int]) -> bool:
        """Whether type `t` is or contains (in a member or an array element) a type that
        `_struct_class` refuses: a UNION with a member `_union_member` refuses, or a
        STRUCT and a UNION extending one another. `seen` holds the structs visited."""
        s = T.strip(t)
        if isinstance(s, T.ArrayType):
            return self._cannot_lay_out(s.element, seen)
        if not isinstance(s, T.StructType) or id(s) in seen:
            return False
        seen.add(id(s))
        if any(c.union != s.union for c in T.struct_chain(s)):
            return True
        if s.union:
            return any(self._union_accessor(m.type) is None for m in self._struct_members(s))
        return any(self._cannot_lay_out(m.type, seen) for m in self._struct_members(s))

    def _union_codec(self, t: T.Type) -> Optional[str]:
        """The expression of the codec that lays a `t` out in a union's bytes, or None."""
        s = T.strip(t)
        if isinstance(s, T.EnumType):
            s = s.base
        if isinstance(s, T.Elementary):
            return f"rt__value_codec({s.name!r})"
        if isinstance(s, T.StringType):
            return f"rt__string_codec({s.length}, {s.wide})"
        return None

    def _class_start(self, name: str, base: Optional[str], doc: str,
                     fields: list[tuple[str, str, Optional[Span]]], span: Optional[Span] = None) -> None:
        """A class header, its __slots__ and the __init__ that sets each field's initial
        value (after the base class's)."""
        self.emit(0, f"class {name}{f'({base})' if base else ''}:", span)
        self.emit(1, f'"""{doc}"""')
        self.emit(1, f"__slots__ = ({''.join(repr(f) + ', ' for f, _, _ in fields)})")
        self.emit(0, "")
        self.emit(1, "def __init__(self):")
        if base:
            self.emit(2, f"{base}.__init__(self)")
        for field_name, value, field_span in fields:
            self.emit(2, f"self.{field_name} = {value}", field_span)
        if not fields and not base:
            self.emit(2, "pass")
        self.emit(0, "")

    def _copy_methods(self, base: Optional[str], own: list[tuple[str, T.Type]],
                      standard_base: bool) -> None:
        """`copy__` (an independent copy, of the instance's own class) and `copy_into__`
        (copy this class's variables, then its base class's, into another object)."""
        self.emit(1, "def copy__(self):")
        self.emit(2, "c = type(self).__new__(type(self))")
        self.emit(2, "self.copy_into__(c)")
        self.emit(2, "return c")
        self.emit(0, "")
        self.emit(1, "def copy_into__(self, c):")
        if base is not None and standard_base:
            self.emit(2, f"rt__copy_slots(self, c, {base})")
        elif base is not None:
            self.emit(2, f"{base}.copy_into__(self, c)")
        for name, t in own:
            self.emit(2, f"c.{py_name(name)} = {self.copy_value(f'self.{py_name(name)}', t)}")
        if not own and base is None:
            self.emit(2, "pass")
        self.emit(0, "")

    def _struct_members(self, t: T.StructType) -> list[T.Member]:
        return [m for s in reversed(T.struct_chain(t)) for m in s.members.values()]

    def _type_span(self, t: T.Type) -> Span:
        """Where the named type `t` is declared."""
        for unit in self.program.units:
            for item in unit.items:
                if isinstance(item, A.TypeDecl) and item.name.upper() == t.name.upper():
                    return item.span
        return Span("?", 0, 0, 0, 0)

    def _statics_class(self) -> None:
        """STATIC__, the one home of every VAR_STAT (made after all classes, so that a
        static of a struct or FB type finds its class)."""
        fields = [(name, self.initial_value(v), v.span) for name, v in self.statics.items()]
        self._class_start("Statics__", None, "Every VAR_STAT of the program.", fields)
        self.emit(0, "STATIC__ = Statics__()")

    def _globals_class(self) -> None:
        scope = self.program.scope
        gvars = list(scope.globals.values())
        self.emit(0, "class Globals__:")
        self.emit(1, '"""Every VAR_GLOBAL of the program."""')
        self.emit(1, f"__slots__ = ({''.join(repr(py_name(v.name)) + ', ' for v in gvars)})")
        self.emit(0, "")
        self.emit(1, "def __init__(self):")
        for v in gvars:
            self.emit(2, f"self.{py_name(v.name)} = {self.initial_value(v)}", v.span)
        if not gvars:
            self.emit(2, "pass")
        self.emit(0, "")

    def _instance_vars(self, pou: PouSymbol) -> list[VarSymbol]:
        """Variables stored in the instance: all but VAR_TEMP, VAR_EXTERNAL and VAR_STAT
        (one for all instances, in STATIC__)."""
        return [v for v in pou.vars.values()
                if v.section not in ("VAR_TEMP", "VAR_EXTERNAL", "VAR_STAT")]

    def _method_instance_vars(self, pou: PouSymbol) -> list[VarSymbol]:
        """The VAR_INST variables of the POU's own methods and property accessors: stored
        in the instance, so they keep their values from one call to the next."""
        decl: A.PouDecl = pou.decl
        owners = [pou.methods[m.name.upper()] for m in decl.methods]
        owners += [self._accessor_holder(pou, p, kind) for p in decl.properties
                   for kind, accessor in (("get", p.getter), ("set", p.setter))
                   if accessor is not None]
        return [v for owner in owners for v in owner.vars.values() if v.section == "VAR_INST"]

    def _accessor_holder(self, fb: PouSymbol, prop: A.PropertyDecl, kind: str) -> PouSymbol:
        """The symbol holding a property accessor's variables (`kind` 'get' or 'set')."""
        holder = fb.properties[prop.name.upper()].accessors[kind.upper()]
        self._accessor_paths[id(holder)] = f"{fb.name}__{prop.name}__{kind}"
        return holder

    def _pou_class(self, pou: PouSymbol) -> str:
        self._pou_name = pou.name.upper()
        prefix = "P" if pou.kind == "PROGRAM" else "FB"
        name = f"{prefix}_{pou.name}"
        base = f"FB_{pou.base.name}" if pou.base is not None and not pou.base.standard else None
        if pou.base is not None and pou.base.standard:
            base = self.helper(f"SFB__{pou.base.name}", f"STANDARD_FBS[{pou.base.name.upper()!r}]")
        decl: A.PouDecl = pou.decl
        own = [(py_name(v.name), v) for v in self._instance_vars(pou)]
        own += [(self._method_instance_name(v), v) for v in self._method_instance_vars(pou)]
        fields = [(field_name, self.initial_value(v), v.span) for field_name, v in own]
        bounds = [(bound, value, v.span) for v in self._instance_vars(pou)
                  for bound, value in _hidden_bounds(v)]
        self._class_start(name, base, f"{pou.kind} {pou.name}.", fields + bounds, pou.span)
        self.emit(1, f"implements__ = frozenset({sorted(_implemented(pou))!r})   # for ?=")
        self.emit(0, "")
        self._copy_methods(base, [(field_name, v.type) for field_name, v in own] +
                           [(bound, T.DINT) for bound, _, _ in bounds],
                           standard_base=pou.base is not None and pou.base.standard)
        for v in pou.vars.values():
            if v.section == "VAR_STAT":
                # Read and written as an attribute of the instance by the dump, traces
                # and the HMI; the generated code goes to STATIC__ directly.
                static = self._static_name(v)
                self.emit(1, f"{py_name(v.name)} = property(lambda self: STATIC__.{static}, "
                             f"lambda self, value: setattr(STATIC__, {static!r}, value))")
        if any(v.section == "VAR_STAT" for v in pou.vars.values()):
            self.emit(0, "")
        scope = Scope(pou, pou)
        self.emit(1, "def body__(self):", decl.span)
        held = self._hold_in_locals(decl.body, scope, 2)
        indent = 3 if held else 2
        self._body_with_temps(pou, decl.body, scope, indent)
        self._release_held(held, scope, indent)
        self.emit(0, "")
        for m in decl.methods:
            self._method(pou, pou.methods[m.name.upper()], m)
        if "FB_INIT" in pou.methods:
            self._fb_init(pou)
        for p_decl in decl.properties:
            self._property(pou, p_decl)
        for action in decl.actions:
            self.emit(1, f"def a__{action.name}(self):", action.span)
            self._statements(action.body, Scope(pou, pou), 2, allow_empty=True)
            self.emit(0, "")
        return name

    def _body_with_temps(self, pou: PouSymbol, body: tuple, scope: Scope, indent: int) -> None:
        temps = [v for v in pou.vars.values() if v.section == "VAR_TEMP"]
        for v in temps:
            scope.locals.add(id(v))
            self.emit(indent, f"{py_name(v.name)} = {self.initial_value(v)}", v.span)
        self._statements(body, scope, indent, allow_empty=not temps)

    def _method(self, fb: PouSymbol, m: PouSymbol, decl: A.MethodDecl) -> None:
        params = [v for v in m.vars.values() if v.section in ("VAR_INPUT", "VAR_IN_OUT")]
        outputs = _returned_extras(m)
        scope = Scope(m, fb, result="result__")
        args = "".join(f", {p}" for p in self._signature(params))
        self.emit(1, f"def m__{m.name}(self{args}):", decl.span)
        self._function_body(m, decl.body, scope, outputs, 2)
        self.emit(0, "")

    def _property(self, fb: PouSymbol, decl: A.PropertyDecl) -> None:
        psym = fb.properties[decl.name.upper()]
        for kind, accessor in (("get", decl.getter), ("set", decl.setter)):
            if accessor is None:
                continue
            holder = self._accessor_holder(fb, decl, kind)
            scope = Scope(holder, fb, result="result__")
            if kind == "get":
                self.emit(1, f"def get__{decl.name}(self):", accessor.span)
                self._function_body(holder, accessor.body, scope, [], 2, psym.type)
            else:
                self.emit(1, f"def set__{decl.name}(self, result__):", accessor.span)
                self._locals_init(holder, scope, 2, accessor.body)
                self._statements(accessor.body, scope, 2, allow_empty=True)
            self.emit(0, "")

    def _function(self, pou: PouSymbol) -> None:
        self._pou_name = pou.name.upper()
        decl: A.PouDecl = pou.decl
        params = [v for v in pou.vars.values() if v.section in ("VAR_INPUT", "VAR_IN_OUT")]
        outputs = _returned_extras(pou)
        scope = Scope(pou, None, result="result__", in_function=True)
        args = ", ".join(self._signature(params))
        self.emit(0, f"def F_{pou.name}({args}):", decl.span)
        self.emit(1, f'"""FUNCTION {pou.name}."""')
        self._function_body(pou, decl.body, scope, outputs, 1)
        self.emit(0, "")

    def _signature(self, params: list[VarSymbol]) -> list[str]:
        """The Python parameters of a FUNCTION or METHOD: each input with its initial
        value, and after an ARRAY[*] the bounds of its `*` dimensions."""
        out = []
        for v in params:
            out.append(f"{py_name(v.name)}={self.initial_value(v)}")
            out += [f"{bound}={value}" for bound, value in _hidden_bounds(v)]
        return out

    def _locals_init(self, pou: PouSymbol, scope: Scope, indent: int, body: tuple = ()) -> None:
        referenced = self._referenced_names(body)
        for v in pou.vars.values():
            if v.section in ("VAR_EXTERNAL", "VAR_STAT", "VAR_INST"):
                continue   # globals, statics (STATIC__) and method instance variables (self)
            scope.locals.add(id(v))
            boxed = id(v) in referenced and not _is_aggregate(v.type) and not _by_reference(v)
            if boxed:
                # A local whose address is taken lives in a cell that a reference can reach.
                scope.boxed.add(id(v))
            if v.section in ("VAR_INPUT", "VAR_IN_OUT"):
                if boxed:
                    self.emit(indent, f"{py_name(v.name)} = rt__Cell({py_name(v.name)})")
                continue
            value = self.initial_value(v)
            self.emit(indent, f"{py_name(v.name)} = {f'rt__Cell({value})' if boxed else value}", v.span)

    def _addressed_variables(self) -> set[int]:
        """Ids of the variables whose address some code of the program takes (ADR, REF,
        REF=), found once: a pointer to a variable can change it from anywhere."""
        if self._addressed is None:
            self._addressed = set()
            for node in _walk(tuple(self.program.units)):
                targets: tuple = ()
                if isinstance(node, A.Call) and isinstance(self.program.symbol_of(node.callee),
                                                           SL.StdFunction) and \
                        self.program.symbol_of(node.callee).name in ("ADR", "REF"):
                    targets = tuple(a.value for a in node.args if a.value is not None)
                elif isinstance(node, A.Assign) and node.op == "REF=":
                    targets = (node.value,)
                for target in targets:
                    while isinstance(target, (A.Index, A.BitAccess)):
                        target = target.base
                    sym = self.program.symbol_of(target)
                    if isinstance(sym, VarSymbol):
                        self._addressed.add(id(sym))
        return self._addressed

    def _referenced_names(self, body: tuple) -> set[int]:
        """Ids of the variables whose address some statement of `body` takes: arguments
        of ADR/REF, REF= sources, and arguments bound to a scalar VAR_IN_OUT."""
        found: set[int] = set()

        def visit(node: Any) -> None:
            if isinstance(node, A.Call):
                for i, a in enumerate(node.args):
                    if a.value is None or a.output:
                        continue
                    param = self._param_of(node, i)
                    callee = self.program.symbol_of(node.callee)
                    takes_address = isinstance(callee, SL.StdFunction) and callee.name in ("ADR", "REF")
                    if takes_address or (isinstance(param, VarSymbol) and _by_reference(param)):
                        sym = self.program.symbol_of(a.value)
                        if isinstance(a.value, A.Name) and isinstance(sym, VarSymbol):
                            found.add(id(sym))
            elif isinstance(node, A.Assign) and node.op == "REF=":
                sym = self.program.symbol_of(node.value)
                if isinstance(node.value, A.Name) and isinstance(sym, VarSymbol):
                    found.add(id(sym))
            if isinstance(node, A.Node):
                for name in node.__dataclass_fields__:
                    child = getattr(node, name)
                    if isinstance(child, tuple):
                        for c in child:
                            visit(c)
                    elif isinstance(child, A.Node):
                        visit(child)

        for s in body:
            visit(s)
        return found

    def _param_of(self, c: A.Call, index: int) -> Optional[VarSymbol]:
        """The parameter of a user POU that argument `index` of call `c` binds to."""
        callee = self.program.symbol_of(c.callee)
        if isinstance(callee, PouSymbol) and callee.kind in ("FUNCTION", "METHOD", "PROGRAM"):
            pou = callee
        elif isinstance(callee, ActionRef):
            pou = callee.pou           # an action given its block's inputs (TwinCAT)
        else:
            t = self.program.types.get(id(c.callee))
            s = T.strip(t) if t is not None else None
            if not isinstance(s, T.PouInstanceType):
                return None
            pou = s.pou
        a = c.args[index]
        if a.name is not None:
            return pou.var(a.name)
        positional = [p for p in pou.params if p.section in ("VAR_INPUT", "VAR_IN_OUT")]
        return positional[index] if index < len(positional) else None

    def _function_body(self, pou: PouSymbol, body: tuple, scope: Scope, outputs: list,
                       indent: int, result_type: Optional[T.Type] = None) -> None:
        rtype = result_type if result_type is not None else pou.return_type
        self._locals_init(pou, scope, indent, body)
        has_result = rtype is not T.VOID
        if has_result:
            self.emit(indent, f"result__ = {self.default_value(rtype)}")
        ret = self._return_value(has_result, outputs)
        returns = _return_depths(body)
        if not returns:
            self._statements(body, scope, indent)
        elif max(returns) == 0:
            # RETURN must still deliver the result and outputs: the body runs in a
            # one-pass loop that RETURN leaves with `break`.
            scope.return_mode = "break"
            self.emit(indent, "while True:")
            self._statements(body, scope, indent + 1, tail="break")
        else:
            # RETURN from inside a loop: an exception (free in Python until raised).
            scope.return_mode = "raise"
            self.emit(indent, "try:")
            self._statements(body, scope, indent + 1)
            self.emit(indent, "except rt__Return:")
            self.emit(indent + 1, "pass")
        self.emit(indent, f"return {ret}" if ret else "return None")

    def _return_value(self, has_result: bool, outputs: list) -> str:
        parts = (["result__"] if has_result else []) + [py_name(v.name) for v in outputs]
        if not parts:
            return ""
        if len(parts) == 1 and not outputs:
            return parts[0]
        return "(" + ", ".join(parts) + ("," if len(parts) == 1 else "") + ")"

    # ---------------------------------------------------------------- values

    def default_value(self, t: T.Type) -> str:
        """Python expression for the IEC default value of type `t`."""
        init = self.type_inits.get(id(t))
        if init is not None:
            return self.init_value(t, init)
        s = T.strip(t)
        if isinstance(t, T.SubrangeType):
            return repr(t.low)
        if isinstance(s, T.Elementary):
            if s.category == "bool":
                return "False"
            if s.category == "real":
                return "0.0"
            if s.category == "char":
                return repr("\x00")
            return "0"
        if isinstance(s, T.StringType):
            return "''"
        if isinstance(s, T.EnumType):
            return repr(next(iter(s.values.values()))[1]) if s.values else "0"
        if isinstance(s, T.ArrayType):
            return self._array_default(s.dims, s.element)
        if isinstance(s, T.StructType):
            return f"{self.struct_class(s)}()"
        if isinstance(s, T.PouInstanceType):
            if s.pou.kind == "INTERFACE":
                return "None"
            return self._new_instance(s.pou)
        if isinstance(s, T.PointerType):
            return "None"
        return "None"

    def pou_class_ref(self, pou: PouSymbol) -> str:
        """The expression naming the class of an FB or PROGRAM."""
        if pou.standard:
            return self.helper(f"SFB__{pou.name}", f"STANDARD_FBS[{pou.name.upper()!r}]")
        return ("P_" if pou.kind == "PROGRAM" else "FB_") + pou.name

    def _array_default(self, dims: tuple, element: T.Type) -> str:
        lo, hi = dims[0]
        count = (hi - lo + 1) if lo is not None else 0
        if len(dims) > 1:
            inner = self._array_default(dims[1:], element)
            return f"[{inner} for _ in range({count})]"
        value = self.default_value(element)
        if _is_aggregate(element) or value.endswith(")"):
            return f"[{value} for _ in range({count})]"
        return f"[{value}] * {count}"

    def initial_value(self, v: VarSymbol) -> str:
        """Python expression for a variable's initial value."""
        arguments = fb_init_arguments(v)
        if arguments:
            fb_init = T.strip(v.type).pou.method("FB_INIT")
            given = []
            for a in arguments:
                param = fb_init.var(a.name)
                value = self.coerce(self.expr(a.value, Scope(None)),
                                    self.program.type_of(a.value), param.type)
                given.append(f"{py_name(param.name)}={value}")
            if isinstance(v.decl.init, A.StructInit):
                return self.init_value(v.type, v.decl.init, ", ".join(given))
            return self._new_instance(T.strip(v.type).pou, None, ", ".join(given))
        if v.decl is not None and v.decl.init is not None:
            return self.init_value(v.type, v.decl.init)
        return self.default_value(v.type)

    def _new_instance(self, pou: PouSymbol, created: Optional[str] = None,
                      fb_init_args: str = "") -> str:
        """A new instance of the FB `pou` (`created`: one with structured initial values
        applied), on which the FB_init methods then run (see `_fb_init`)."""
        created = created or f"{self.pou_class_ref(pou)}()"
        if not _fb_init_chain(pou):
            return created
        return f"{created}.fb_init__({fb_init_args})"

    def _fb_init(self, pou: PouSymbol) -> None:
        """`fb_init__`, run on every new instance (not on copies): the FB_init method of
        each FB in the EXTENDS chain, base FB first, with bInitRetains and bInCopyCode
        FALSE (a cold start) and its other inputs given in the declaration or else their
        initial values. Emitted in the FBs that declare an FB_init of their own."""
        chain = _fb_init_chain(pou)
        params: dict[str, VarSymbol] = {}
        for fb_init in chain:
            for v in fb_init.vars.values():
                if v.section == "VAR_INPUT" and v.name.upper() not in _FB_INIT_FLAGS:
                    params.setdefault(v.name.upper(), v)
        args = "".join(f", {py_name(v.name)}={self.initial_value(v)}" for v in params.values())
        self.emit(1, "def fb_init__(self" + args + "):")
        for fb_init in chain:
            passed = [f"{py_name(v.name)}=" + ("False" if v.name.upper() in _FB_INIT_FLAGS
                                                else py_name(v.name))
                      for v in fb_init.vars.values() if v.section == "VAR_INPUT"]
            self.emit(2, f"{self.pou_class_ref(fb_init.owner)}.m__{fb_init.name}(self"
                         f"{''.join(', ' + p for p in passed)})")
        self.emit(2, "return self")
        self.emit(0, "")

    def init_value(self, t: T.Type, init: Any, fb_init_args: str = "") -> str:
        """Python expression for an initialiser of type `t` (an FB instance's: with the
        arguments of its FB_init)."""
        s = T.strip(t)
        if isinstance(init, A.ArrayInit) and isinstance(s, T.ArrayType):
            return self._array_init(s, init)
        if isinstance(init, A.StructInit):
            fields = []
            for f in init.fields:
                if isinstance(s, T.StructType):
                    ftype = s.member(f.name).type
                else:
                    ftype = s.pou.var(f.name).type   # type: ignore[union-attr]
                fields.append(f"{py_name(f.name)}={self.init_value(ftype, f.value)}")
            if isinstance(s, T.StructType):
                return f"rt__init({self.struct_class(s)}(), {', '.join(fields)})"
            return self._new_instance(
                s.pou, f"rt__init({self.pou_class_ref(s.pou)}(), {', '.join(fields)})",
                fb_init_args)
        if isinstance(s, T.ArrayType):
            # A single value for an array: the first element.
            return self._array_init(s, A.ArrayInit((init,)))
        code = self.expr(init, Scope(None))
        return self.coerce(code, self.program.type_of(init), t)

    def _array_init(self, t: T.ArrayType, init: A.ArrayInit) -> str:
        lo, hi = t.dims[0]
        size = hi - lo + 1
        nested = len(t.dims) > 1 and all(isinstance(e, A.ArrayInit) for e in init.elements)
        if len(t.dims) > 1 and not nested:
            # A flat list fills a multi-dimensional array row by row.
            inner_size = 1
            for a, b in t.dims[1:]:
                inner_size *= b - a + 1
            flat = self._flat_values(init, t.element)
            flat += [self.default_value(t.element)] * (size * inner_size - len(flat))
            return self._reshape(flat, t.dims)
        element_type = T.ArrayType(t.dims[1:], t.element) if len(t.dims) > 1 else t.element
        values: list[str] = []
        for e in init.elements:
            if isinstance(e, A.RepeatedInit):
                value = (self.init_value(element_type, e.value) if e.value is not None
                         else self.default_value(element_type))
                values += [value] * e.count
            else:
                values.append(self.init_value(element_type, e))
        values += [self.default_value(element_type)] * (size - len(values))
        return "[" + ", ".join(values[:size]) + "]"

    def _flat_values(self, init: A.ArrayInit, element: T.Type) -> list[str]:
        out: list[str] = []
        for e in init.elements:
            if isinstance(e, A.RepeatedInit):
                v = self.init_value(element, e.value) if e.value is not None else self.default_value(element)
                out += [v] * e.count
            else:
                out.append(self.init_value(element, e))
        return out

    def _reshape(self, flat: list[str], dims: tuple) -> str:
        if len(dims) == 1:
            lo, hi = dims[0]
            return "[" + ", ".join(flat[: hi - lo + 1]) + "]"
        lo, hi = dims[0]
        rows = hi - lo + 1
        per = len(flat) // rows
        return "[" + ", ".join(self._reshape(flat[i * per:(i + 1) * per], dims[1:])
                              for i in range(rows)) + "]"

    def copy_value(self, expr: str, t: T.Type) -> str:
        """Python expression for an independent copy of a value (value semantics)."""
        s = T.strip(t)
        if isinstance(s, T.ArrayType):
            return self._copy_array(expr, s.dims, s.element)
        if isinstance(s, (T.StructType,)):
            return f"{expr}.copy__()"
        if isinstance(s, T.PouInstanceType) and s.pou.kind != "INTERFACE":
            return f"{expr}.copy__()"
        return expr

    def _copy_array(self, expr: str, dims: tuple, element: T.Type) -> str:
        if len(dims) > 1:
            inner = self._copy_array("r__", dims[1:], element)
            return f"[{inner} for r__ in {expr}]" if inner != "r__" else f"list({expr})"
        if _is_aggregate(element):
            return f"[{self.copy_value('e__', element)} for e__ in {expr}]"
        return f"list({expr})"

    # ---------------------------------------------------------------- stores

    def coerce(self, code: Code, source: T.Type, target: T.Type) -> str:
        """The Python expression that stores `code` (of type `source`) into a `target`."""
        code = self._in_units_of(code, source, target)
        t = T.strip(target)
        if T.is_nullable(t) and isinstance(T.strip(source), T.IntLiteralType):
            return "None"        # p := 0: the null pointer (the checker admits only 0)
        if code.pending is not None:
            bits = _int_bits(t)
            if bits is not None and not isinstance(target, T.SubrangeType) and \
                    bits[0] <= code.pending[0]:
                # The store's own wrap to a width that divides the register's suffices.
                return _wrap_text(code.text, bits[0], bits[1])
            code = self._exact(code)
        if isinstance(target, T.SubrangeType):
            site = self.site(self._span or Span("?", 0, 0, 0, 0), f"subrange {target}")
            return f"rt__subrange({code.text}, {target.low}, {target.high}, {site})"
        bits = _int_bits(t)
        if bits is not None and not isinstance(t, T.EnumType):
            width, signed = bits
            if _is_real(source):
                return f"rt__real_to_int({code.text})"
            # The checker admits only sources whose values fit, except where arithmetic
            # may overflow (or go negative); `code.bits` says when that can happen.
            limit = width - 1 if signed else width
            if code.bits <= limit and (signed or code.nonneg):
                return code.text
            return _wrap_text(code.text, width, signed)
        if isinstance(t, T.Elementary) and t.category == "real":
            if t.bits == 32:
                if code.single:
                    return code.text
                if _int_bits(source) is not None and _magnitude(source) > 53:
                    return f"rt__int_to_real({code.text})"   # LINT/ULINT: round once
                constant = _number_literal(code.text)
                if constant is not None and math.isfinite(to_real(constant)) and \
                        abs(constant) < (1 << 53):
                    return repr(to_real(constant))          # rounded here, not at each store
                if _is_real(source) and T.strip(source) is T.REAL and code.simple:
                    return code.text     # a REAL variable: it holds a single already
                return f"rt__to_real({code.text})"
            if _int_bits(source) is not None:
                return f"b__float({code.text})"
            return code.text
        if isinstance(t, T.StringType):
            if code.strlen is not None and code.strlen <= t.length:
                return code.text
            return f"({code.text})[:{t.length}]"
        if _is_aggregate(t) and not (isinstance(t, T.PouInstanceType) and t.pou.kind == "INTERFACE"):
            if isinstance(T.strip(source), T.PouInstanceType) and isinstance(t, T.PouInstanceType) \
                    and t.pou.kind == "INTERFACE":
                return code.text
            return self.copy_value(code.text, t) if not code.text.endswith(")") or code.simple \
                else code.text
        return code.text


    # ---------------------------------------------------------------- statements

    def _statements(self, stmts: tuple, scope: Scope, indent: int, allow_empty: bool = True,
                    tail: Optional[str] = None, accounted_all: bool = False,
                    fold_runs: bool = True) -> None:
        outer_temps = dict(scope.instance_temps)
        try:
            self._statement_list(stmts, scope, indent, allow_empty, tail, accounted_all,
                                 fold_runs)
        finally:
            # A lookup made in this block does not hold after it (the block may not have
            # run); one it invalidated stays invalid.
            scope.instance_temps = {text: entry for text, entry in outer_temps.items()
                                    if text in scope.instance_temps}

    def _statement_list(self, stmts: tuple, scope: Scope, indent: int, allow_empty: bool,
                        tail: Optional[str], accounted_all: bool, fold_runs: bool) -> None:
        before = len(self.lines)
        # Statements whose cost an earlier line already added (all of them when the
        # enclosing loop accounted its whole run in advance).
        accounted = len(stmts) if accounted_all else 0
        i = 0
        while i < len(stmts):
            s = stmts[i]
            run = self._straight_run(stmts, i) if accounted == 0 and fold_runs else 0
            if run > 1:
                total = sum(self._statement_cost(x) for x in stmts[i:i + run])
                if self._pou_name in self.unpreemptible:
                    # Nothing preempts this code: one cost line for the run.
                    self.emit(indent, f"CPU.t += {total}", s.span)
                    accounted = run
                else:
                    self._checked_run(stmts[i:i + run], total, scope, indent)
                    i += run
                    continue
            self._statement(s, scope, indent, accounted=accounted > 0)
            accounted = max(0, accounted - 1)
            i += 1
        if tail is not None:
            self.emit(indent, tail)
        elif len(self.lines) == before:
            self.emit(indent, "pass")

    def _straight_run(self, stmts: tuple, i: int) -> int:
        """How many statements from `stmts[i]` on form a run of assignments and calls
        whose cost can be accounted at once (virtual time only): in code nothing
        preempts, any; in preemptible code, those that run no accounted code (no call of
        a user POU, no property), so that the run's cost is known before it starts."""
        if self.timing != "virtual":
            return 0
        preemptible = self._pou_name not in self.unpreemptible
        run = 0
        while i + run < len(stmts) and isinstance(stmts[i + run], (A.Assign, A.CallStmt)) \
                and not (preemptible and self._runs_accounted_code(stmts[i + run])):
            run += 1
        return run

    def _checked_run(self, run: tuple, total: int, scope: Scope, indent: int) -> None:
        """A run of straight-line statements in preemptible code: when no interrupt can
        fall due before the run's end, its cost is added once and it runs without the
        per-statement checks; otherwise it runs checked at every statement, as any code
        does. Both are exactly the per-statement accounting (costs are never negative,
        and nothing in the run changes the due time), the first at a fraction of its
        cost; the price is the run's code twice."""
        self.emit(indent, f"if CPU.t + {total} < CPU.due:", run[0].span)
        self.emit(indent + 1, f"CPU.t += {total}")
        self._statements(run, scope, indent + 1, accounted_all=True)
        self.emit(indent, "else:")
        self._statements(run, scope, indent + 1, fold_runs=False)

    def _runs_accounted_code(self, s: A.Stmt) -> bool:
        """Whether statement `s` calls code that accounts its own cost: a user FUNCTION,
        FB, method or property (standard functions, conversions and standard FBs do not)."""
        for node in _walk((s,)):
            if isinstance(node, A.Call):
                callee = self.program.symbol_of(node.callee)
                if isinstance(callee, (SL.StdFunction, Conversion)):
                    continue
                instance = self._instance_called(node)
                if instance is None or not instance.pou.standard:
                    return True
            elif isinstance(node, (A.Name, A.Member)) and \
                    isinstance(self.program.symbol_of(node), PropertySymbol):
                return True
        return False

    def _statement(self, s: A.Stmt, scope: Scope, indent: int, accounted: bool = False) -> None:
        if scope.instance_temps:
            scope.instance_temps = {
                text: entry for text, entry in scope.instance_temps.items()
                if not any(self._writes((s,), sym) for sym in entry[1])}
        saved = self._span, scope.indent
        self._span = s.span
        scope.indent = indent
        try:
            if self.timing is not None and not accounted:
                self._statement_boundary(s, indent)
            method = getattr(self, "_stmt_" + type(s).__name__)
            method(s, scope, indent)
        finally:
            self._span, scope.indent = saved

    def _statement_boundary(self, s: A.Stmt, indent: int) -> None:
        """Before a statement: account its modelled cost, and let an interrupt task that
        has fallen due run here (preemption happens only at statement boundaries)."""
        preemptible = self._pou_name not in self.unpreemptible
        if self.timing == "virtual":
            self.emit(indent, f"CPU.t += {self._statement_cost(s)}")
            if preemptible:
                self.emit(indent, "if CPU.t >= CPU.due: CPU.interrupt()")
        elif preemptible:
            self.emit(indent, "if CPU.clock() >= CPU.due: CPU.interrupt()")

    @contextmanager
    def _loop_rounds(self, body: tuple, indent: int, bounded: bool = False) -> Iterator[None]:
        """Emit what the top of each round of a loop adds (virtual time), then the body
        (in the `with`). A body without statements costs one statement a round (the
        loop's test): else such a loop, a busy wait or an endless one, would take no
        modelled time at all. In code nothing preempts, which has no statement checks,
        the round checks the due time, which holds the running scans' watchdog deadlines:
        so a watchdog ends an endless loop there too, at the price of one test a round
        rather than one a statement. A `bounded` loop (FOR over a range: it ends) inside
        a loop that checks leaves the checks to that one: an inner loop's rounds are the
        many, and the outer round ends soon enough."""
        checks = False
        if self.timing == "virtual":
            preemptible = self._pou_name not in self.unpreemptible
            if not body:
                self.emit(indent, f"CPU.t += {self.profile.statement_ns}")
            checks = (not body) if preemptible else not (bounded and self._checked_loops)
            if checks:
                self.emit(indent, "if CPU.t >= CPU.due: CPU.interrupt()")
        self._checked_loops += checks
        try:
            yield
        finally:
            self._checked_loops -= checks

    def _statement_cost(self, s: A.Stmt) -> int:
        """The modelled cost of a statement itself: the profile's cost per statement and
        per call it makes (nested statements count their own)."""
        calls = sum(1 for node in _walk(_own_parts(s)) if isinstance(node, A.Call))
        return self.profile.statement_ns + calls * self.profile.call_ns

    def _condition(self, e: A.Expr, scope: Scope, indent: int) -> tuple[str, bool]:
        """The Python text of a condition evaluated at `indent`, and whether computing it
        emitted lines there first (a call with `=>` outputs is hoisted into statements)."""
        before = len(self.lines)
        saved = scope.indent
        scope.indent = indent
        try:
            text = self.expr(e, scope).text
        finally:
            scope.indent = saved
        return text, len(self.lines) > before

    def _stmt_Assign(self, s: A.Assign, scope: Scope, indent: int) -> None:
        target_type = self.program.type_of(s.target)
        if s.op in ("S=", "R="):
            cond = self.expr(s.value, scope).text
            self.emit(indent, f"if {cond}:")
            self._store(s.target, Code("True" if s.op == "S=" else "False", 1, True), T.BOOL,
                        scope, indent + 1)
            return
        if s.op == "REF=":
            ref = self.address_of(s.value, scope)
            self._store_reference(s.target, ref, scope, indent)
            return
        if s.op == "?=":
            value = self.expr(s.value, scope)
            self.emit(indent, f"t__ = {value.text}")
            if T.is_interface(target_type):
                # Whether the instance's FB implements the interface (or one extending it).
                name = T.strip(target_type).pou.name.upper()
                test = f"{name!r} in b__type(t__).implements__"
                cast = f"(t__ if t__ is not None and {test} else None)"
            else:
                cast = f"(t__ if b__isinstance(t__, {self._class_of_type(target_type)}) else None)"
            self._store(s.target, Code(cast, 0, True), target_type, scope, indent)
            return
        value = self.lazy_expr(s.value, scope)
        self._store(s.target, value, self.program.type_of(s.value), scope, indent)

    def _class_of_type(self, t: T.Type) -> str:
        s = T.strip(t)
        if isinstance(s, T.PouInstanceType):
            if s.pou.kind == "INTERFACE":
                return f"I_{s.pou.name}"
            return self.pou_class_ref(s.pou)
        return "b__object"

    def _store(self, target: A.Expr, value: Code, source_type: T.Type, scope: Scope,
               indent: int) -> None:
        """Emit the assignment of `value` to the ST lvalue `target`."""
        target_type = self.program.type_of(target)
        text = self.coerce(value, source_type, target_type)
        if isinstance(target, A.Index) and \
                isinstance(string := T.strip(self.program.type_of(target.base)), T.StringType):
            # `s[i] := code`: the whole string stored anew, through whatever place s is.
            site = self.site(target.span, f"the string '{self._source_text(target.base)}'")
            index = self.expr(target.indices[0], scope).text
            changed = f"rt__string_with_byte({self.expr(target.base, scope).text}, {index}, " \
                f"{text}, {string.length}, {site})"
            self._store(target.base, Code(changed), self.program.type_of(target.base), scope,
                        indent)
            return
        sym = self.program.symbol_of(target)
        declared = getattr(sym, "type", None)
        if isinstance(declared, T.PointerType) and declared.kind == "REFERENCE" and \
                isinstance(target, (A.Name, A.Member)):
            # Assigning to a REFERENCE TO writes the variable it refers to.
            ref = self.place(target, scope)
            site = self.site(target.span, "null reference")
            if _is_aggregate(declared.target):
                self.emit(indent, f"rt__assign_into(rt__nonnull({ref}, {site}), {text})")
            else:
                self.emit(indent, f"rt__nonnull({ref}, {site}).set({text})")
            return
        if isinstance(target, A.Name):
            if isinstance(sym, PropertySymbol):
                self.emit(indent, f"self.set__{sym.name}({text})")
                return
            if isinstance(sym, VarSymbol) and (_by_reference(sym) or id(sym) in scope.boxed):
                self.emit(indent, f"{self.var_place(sym, scope)}.set({text})")
                return
            if isinstance(sym, VarSymbol) and sym.section == "VAR_IN_OUT" and \
                    not T.is_interface(sym.type):
                # The caller's own array, struct or instance: changed in place.
                self.emit(indent, f"rt__assign_into({self.var_place(sym, scope)}, {text})")
                return
            self.emit(indent, f"{self.place(target, scope)} = {text}")
            return
        if isinstance(target, A.Member) and isinstance(sym, PropertySymbol):
            base = self.expr(target.base, scope).text
            self.emit(indent, f"{base}.set__{sym.name}({text})")
            return
        if isinstance(target, A.BitAccess):
            # Read the whole variable, change one bit, store it back (through any path).
            base_type = self.program.type_of(target.base)
            width, signed = _int_bits(base_type)
            current = self.expr(target.base, scope).text
            mask = 1 << target.bit
            new = f"(({current} | {mask}) if {text} else ({current} & ~{mask}))"
            self._store(target.base, Code(new, width + 1), base_type, scope, indent)
            return
        if isinstance(target, A.Deref):
            ptr = self.expr(target.base, scope).text
            site = self.site(target.span, "null pointer dereference")
            if _is_aggregate(target_type):
                self.emit(indent, f"rt__assign_into(rt__nonnull({ptr}, {site}), {text})")
            else:
                self.emit(indent, f"rt__nonnull({ptr}, {site}).set({text})")
            return
        self.emit(indent, f"{self.place(target, scope)} = {text}")

    def _store_reference(self, target: A.Expr, ref: str, scope: Scope, indent: int) -> None:
        self.emit(indent, f"{self.place(target, scope, raw=True)} = {ref}")

    def _stmt_CallStmt(self, s: A.CallStmt, scope: Scope, indent: int) -> None:
        self.call(s.call, scope, indent)

    def _stmt_If(self, s: A.If, scope: Scope, indent: int) -> None:
        cond, _ = self._condition(s.branches[0].condition, scope, indent)
        self.emit(indent, f"if {cond}:", s.branches[0].span)
        self._statements(s.branches[0].body, scope, indent + 1)
        for branch in s.branches[1:]:
            # An ELSIF condition is evaluated only when the earlier ones were FALSE: if it
            # needs statements first, it becomes `else:` + those statements + `if`.
            self.emit(indent, "else:")
            mark = len(self.lines)
            cond, hoisted = self._condition(branch.condition, scope, indent + 1)
            if not hoisted:
                del self.lines[mark - 1:], self.spans[mark - 1:]
                self.emit(indent, f"elif {cond}:", branch.span)
                self._statements(branch.body, scope, indent + 1)
                continue
            self.emit(indent + 1, f"if {cond}:", branch.span)
            self._statements(branch.body, scope, indent + 2)
            later = s.branches[s.branches.index(branch) + 1:]
            if later or s.else_body:
                self.emit(indent + 1, "else:")
                tail = A.If(tuple(later), s.else_body, span=s.span) if later else None
                if tail is not None:
                    self._stmt_If(tail, scope, indent + 2)
                else:
                    self._statements(s.else_body, scope, indent + 2)
            return
        if s.else_body:
            self.emit(indent, "else:")
            self._statements(s.else_body, scope, indent + 1)

    def _stmt_Case(self, s: A.Case, scope: Scope, indent: int) -> None:
        selector = self.expr(s.selector, scope)
        sel = selector.text
        if not selector.simple:
            sel = scope.temp()
            self.emit(indent, f"{sel} = {selector.text}")
        first = True
        for branch in s.branches:
            tests = []
            singles = []
            for label in branch.labels:
                if isinstance(label, A.CaseRange):
                    tests.append(f"{self._case_value(label.low)} <= {sel} <= {self._case_value(label.high)}")
                else:
                    singles.append(self._case_value(label))
            if len(singles) == 1:
                tests.insert(0, f"{sel} == {singles[0]}")
            elif singles:
                tests.insert(0, f"{sel} in ({', '.join(singles)})")
            self.emit(indent, f"{'if' if first else 'elif'} {' or '.join(tests)}:", branch.span)
            self._statements(branch.body, scope, indent + 1)
            first = False
        if s.else_body:
            if first:
                self._statements(s.else_body, scope, indent)
            else:
                self.emit(indent, "else:")
                self._statements(s.else_body, scope, indent + 1)

    def _case_value(self, e: A.Expr) -> str:
        from ..semantics.constants import const_int
        value = const_int(e, self._const_lookup)
        if value is None:
            raise CompileError(e.span, "CASE label is not a constant")
        return repr(value)

    def _const_lookup(self, e: A.Expr) -> Optional[int]:
        sym = self.program.symbol_of(e)
        if isinstance(sym, tuple) and isinstance(sym[0], T.EnumType):
            return sym[0].values[sym[1]][1]
        if isinstance(sym, VarSymbol) and sym.constant and sym.decl is not None \
                and isinstance(sym.decl.init, A.Expr):
            from ..semantics.constants import const_int
            return const_int(sym.decl.init, self._const_lookup)
        return None

    def _stmt_For(self, s: A.For, scope: Scope, indent: int) -> None:
        counter_type = self.program.type_of(s.var)
        place = self.place(s.var, scope)
        width, signed = _int_bits(counter_type)
        start = self.coerce(self.expr(s.start, scope), self.program.type_of(s.start), counter_type)
        if self._for_as_range(s, scope, indent, place, start, width, signed):
            return
        end = self.expr(s.end, scope)
        step_value = None
        step_text = "1"
        if s.step is not None:
            from ..semantics.constants import const_int
            step_value = const_int(s.step, self._const_lookup)
            step_text = self.expr(s.step, scope).text
        else:
            step_value = 1
        end_text = end.text
        if not end.simple:
            end_name = scope.temp()
            self.emit(indent, f"{end_name} = {end.text}")
            end_text = end_name
        step_name = step_text
        if step_value is None:
            step_name = scope.temp()
            self.emit(indent, f"{step_name} = {step_text}")
        self.emit(indent, f"{place} = {start}")
        if step_value is None:
            cond = f"({place} <= {end_text} if {step_name} >= 0 else {place} >= {end_text})"
        elif step_value >= 0:
            cond = f"{place} <= {end_text}"
        else:
            cond = f"{place} >= {end_text}"
        increment = f"{place} = {_wrap_text(f'{place} + {step_name}', width, signed)}"
        self.emit(indent, f"while {cond}:")
        scope.loop_steps.append(lambda at: self.emit(at, increment))
        with self._loop_rounds(s.body, indent + 1):
            self._statements(s.body, scope, indent + 1, tail=None)
        scope.loop_steps.pop()
        self.emit(indent + 1, increment)

    def _for_as_range(self, s: A.For, scope: Scope, indent: int, place: str, start: str,
                      width: int, signed: bool) -> bool:
        """Emit the FOR loop as a Python `for ... in range(...)` when that is exactly the
        IEC loop: a constant step, a counter the body never writes, and an end value the
        counter can pass without overflowing (else the PLC loop never ends, and so must
        ours: the general `while` form then runs). A range loop is several times faster."""
        from ..semantics.constants import const_int
        step = const_int(s.step, self._const_lookup) if s.step is not None else 1
        if not step:
            return False
        counter = self.program.symbol_of(s.var)
        if counter is None or self._writes(s.body, counter) or id(counter) in scope.boxed \
                or _by_reference(counter) or id(counter) in self._addressed_variables():
            # A pointer or reference to the counter (made anywhere, also before the loop)
            # may change it inside the body: the loop must then read it back each round.
            return False
        low = -(1 << (width - 1)) if signed else 0
        high = (1 << (width - 1)) - 1 if signed else (1 << width) - 1
        end_value = const_int(s.end, self._const_lookup)
        end = self.expr(s.end, scope)
        end_bounds = self.interval(s.end, scope)
        if end_bounds is None:
            # A variable end: what its type can hold.
            span = 1 << end.bits
            end_bounds = (-span, span - 1)
        safe = (end_bounds[1] + step <= high) if step > 0 else (end_bounds[0] + step >= low)
        if not safe:
            return False
        start_bounds = self.interval(s.start, scope)
        end_text = repr(end_value) if end_value is not None else end.text
        if end_value is None and not end.simple:
            end_text = scope.temp()
            self.emit(indent, f"{end_text} = {end.text}")
        stop = f"{end_text} + 1" if step > 0 else f"{end_text} - 1"
        if end_value is not None:
            stop = repr(end_value + (1 if step > 0 else -1))
        aliased_before = dict(scope.aliases)
        held = self._hold_in_locals((s,), scope, indent, keep=counter)
        place = self.var_place(counter, scope)
        if held:
            indent += 1
        self.emit(indent, f"{place} = {start}")
        step_text = f", {step}" if step != 1 else ""
        # In code nothing preempts, a body of straight-line statements costs the same each
        # round: account all rounds at once instead of every statement of every round.
        prepaid = self.timing == "virtual" and self._pou_name in self.unpreemptible and \
            bool(s.body) and all(isinstance(x, (A.Assign, A.CallStmt)) for x in s.body)
        if prepaid:
            per_round = sum(self._statement_cost(x) for x in s.body)
            self.emit(indent, f"CPU.t += {per_round} * b__len(range({place}, {stop}{step_text}))")
            if not self._checked_loops:
                # The rounds neither account nor check (see _loop_rounds): the loop's
                # whole cost is checked here.
                self.emit(indent, "if CPU.t >= CPU.due: CPU.interrupt()")
        self.emit(indent, f"for {place} in range({place}, {stop}{step_text}):")
        scope.loop_steps.append(None)
        if start_bounds is not None:
            # Inside the body the counter stays between the start and the end.
            lo_c, hi_c = (start_bounds[0], end_bounds[1]) if step > 0 else (end_bounds[0], start_bounds[1])
            scope.ranges[id(counter)] = (lo_c, hi_c)
        over = self._dimension_run(s, step, scope)
        if over is not None:
            scope.dimension_loops[id(counter)] = over
        if prepaid:
            self._statements(s.body, scope, indent + 1, accounted_all=True)
        else:
            with self._loop_rounds(s.body, indent + 1, bounded=True):
                self._statements(s.body, scope, indent + 1)
        scope.ranges.pop(id(counter), None)
        scope.dimension_loops.pop(id(counter), None)
        scope.loop_steps.pop()
        # After a complete loop the counter is one step past the last value, as the
        # IEC loop leaves it (and it keeps its start value when the loop did not run).
        self.emit(indent, "else:")
        self.emit(indent + 1, f"if {place} {'<=' if step > 0 else '>='} {end_text}:")
        self.emit(indent + 2, f"{place} = {place} + {step}")
        self._release_held(held, scope, indent)
        scope.aliases = aliased_before
        return True

    def _dimension_run(self, s: A.For, step: int, scope: Scope) -> Optional[tuple[str, str]]:
        """The bounds of an array dimension that FOR loop `s` runs over, from
        LOWER_BOUND(a, k) TO UPPER_BOUND(a, k) (or back down with a negative step): its
        counter stays between them."""
        first, last = self._bound_call(s.start), self._bound_call(s.end)
        if first is None or last is None:
            return None
        order = ("LOWER_BOUND", "UPPER_BOUND") if step > 0 else ("UPPER_BOUND", "LOWER_BOUND")
        bounds = self._dim_bounds(first[1], first[2], scope)
        if (first[0], last[0]) != order or self._dim_bounds(last[1], last[2], scope) != bounds:
            return None
        return bounds

    def _hold_in_locals(self, nodes: tuple, scope: Scope, indent: int,
                        keep: Optional[VarSymbol] = None) -> list[tuple[str, str]]:
        """Hold the instance variables that the code of `nodes` uses more than once (and
        `keep`, a loop counter) in Python locals for its duration: a local costs a
        fraction of an attribute access. Returns those whose value `nodes` may change:
        the caller stores them back after the code (in a `finally`, also when a fault
        ends the scan; it emits the `try:` when the list is not empty). Only for code
        whose calls cannot see the instance (`_cannot_see_instance`), without pointers,
        references or properties, and that no task can preempt (a preempting task
        could read the instance meanwhile)."""
        if self.timing is not None and self._pou_name not in self.unpreemptible:
            return []
        uses: dict[int, list] = {}
        for node in _walk(nodes):
            # A pointer or reference may point at a held variable: its reads and writes
            # would miss the local.
            if isinstance(node, (A.This, A.Super, A.Deref)) or \
                    (isinstance(node, A.Assign) and node.op != ":="):
                return []
            if isinstance(node, A.Call) and not self._cannot_see_instance(node):
                return []
            if isinstance(node, (A.Name, A.Member)) and \
                    isinstance(self.program.symbol_of(node), PropertySymbol):
                return []   # a property's code may read the instance
            if isinstance(node, A.Name):
                sym = self.program.symbol_of(node)
                if isinstance(sym, VarSymbol) and _is_reference(sym.type):
                    return []
                if isinstance(sym, VarSymbol) and sym.section != "VAR_TEMP" and \
                        self.var_place(sym, scope).startswith("self.") and not _by_reference(sym):
                    uses.setdefault(id(sym), [sym, 0])[1] += 1
        written = []
        for sym, count in uses.values():
            if count < 2 and sym is not keep:
                continue   # loading and storing a variable used once would cost more
            local = f"{py_name(sym.name)}__l"
            place = self.var_place(sym, scope)
            self.emit(indent, f"{local} = {place}")
            scope.aliases[id(sym)] = local
            if sym is keep or self._writes(nodes, sym):
                written.append((place, local))
        if written:
            self.emit(indent, "try:")
        return written

    def _cannot_see_instance(self, call: A.Call) -> bool:
        """Whether the code `call` runs cannot see the calling instance: a standard
        function or conversion (not ADR/REF), a standard FB instance's body, and, called
        from a PROGRAM that takes no address of its variables and that no POU names, a
        user FB instance or FUNCTION given no VAR_IN_OUT (an FB instance cannot reach
        a program's variables otherwise)."""
        callee = self.program.symbol_of(call.callee)
        if isinstance(callee, (SL.StdFunction, Conversion)):
            return getattr(callee, "name", "") not in ("ADR", "REF")
        instance = self._instance_called(call)
        if instance is not None and instance.pou.standard:
            return True
        user_fb = instance is not None and instance.pou.kind == "FUNCTION_BLOCK"
        function = isinstance(callee, PouSymbol) and callee.kind == "FUNCTION"
        if not (user_fb or function) or not self._program_keeps_addresses_private():
            return False
        for i in range(len(call.args)):
            param = self._param_of(call, i)
            if param is None or _by_reference(param):
                return False
        return True

    def _instance_called(self, call: A.Call) -> Optional[T.PouInstanceType]:
        """The type of the FB instance `call` calls (`timer(...)`, `stations[k](...)`),
        or None for a call of a FUNCTION, method or standard function."""
        if isinstance(self.program.symbol_of(call.callee), PouSymbol):
            return None
        called = self.program.types.get(id(call.callee))
        instance = T.strip(called) if called is not None else None
        return instance if isinstance(instance, T.PouInstanceType) else None

    def _program_keeps_addresses_private(self) -> bool:
        """Whether the POU being generated is a PROGRAM none of whose code takes an
        address or a reference (ADR, REF, REF=) and that no POU names (`Main.x`)."""
        if self._named_programs is None:
            self._named_programs = {
                sym.name.upper() for pou in self.program.scope.pous.values()
                if pou.decl is not None for node in _walk((pou.decl,))
                if isinstance(node, A.Name) and isinstance(
                    sym := self.program.symbol_of(node), PouSymbol) and sym.kind == "PROGRAM"}
        known = self._private_programs.get(self._pou_name)
        if known is None:
            pou = self.program.scope.pous.get(self._pou_name)
            known = pou is not None and pou.kind == "PROGRAM" and \
                self._pou_name not in self._named_programs and not any(
                    (isinstance(node, A.Assign) and node.op == "REF=") or
                    (isinstance(node, A.Call) and isinstance(
                        callee := self.program.symbol_of(node.callee), SL.StdFunction)
                     and callee.name in ("ADR", "REF"))
                    for node in _walk((pou.decl,)))
            self._private_programs[self._pou_name] = known
        return known

    def _remember_instance(self, callee: A.Expr, text: str, temp: str, scope: Scope) -> None:
        """After `temp = text` for an FB call: reads of the instance's outputs further on
        in the block (`Stations[K].State` after `Stations[K](...)`) may use `temp` while
        nothing assigns the variables of `text`. Only for a lookup through Python locals
        (held variables, FOR counters, temporaries): no other code can change those."""
        names: list[VarSymbol] = []
        for node in _walk(callee):
            if isinstance(node, (A.Call, A.Deref, A.This, A.Super)):
                return
            if isinstance(node, A.Name):
                sym = self.program.symbol_of(node)
                if not isinstance(sym, VarSymbol) or _by_reference(sym) or \
                        not (id(sym) in scope.aliases or id(sym) in scope.locals) or \
                        id(sym) in scope.boxed:
                    return
                names.append(sym)
        scope.instance_temps[text] = (temp, names)

    def _release_held(self, held: list[tuple[str, str]], scope: Scope, indent: int) -> None:
        """Close what `_hold_in_locals` opened: store the changed locals back (`held`:
        the variables' places and their locals)."""
        if held:
            self.emit(indent - 1, "finally:")
            for place, local in held:
                self.emit(indent, f"{place} = {local}")

    def _writes(self, body: tuple, sym: VarSymbol) -> bool:
        """True when a statement of `body` may change variable `sym` (assigns it or a
        part of it, a bit, an element or a field; passes it to `=>` or a VAR_IN_OUT,
        takes its address, or uses it as a FOR counter)."""
        def is_sym(e: Any) -> bool:
            return isinstance(e, A.Name) and self.program.symbol_of(e) is sym

        def root(target: Any) -> Any:
            while isinstance(target, (A.Member, A.BitAccess, A.Index)):
                target = target.base
            return target

        for node in _walk(body):
            if isinstance(node, A.Assign) and (is_sym(root(node.target)) or
                                               (node.op == "REF=" and is_sym(node.value))):
                return True
            if isinstance(node, A.For) and is_sym(node.var):
                return True
            if isinstance(node, A.Call):
                callee = self.program.symbol_of(node.callee)
                takes_address = isinstance(callee, SL.StdFunction) and callee.name in ("ADR", "REF")
                for i, a in enumerate(node.args):
                    if not is_sym(a.value):
                        continue
                    if a.output or takes_address:
                        return True
                    param = self._param_of(node, i)
                    if param is not None and _by_reference(param):
                        return True
        return False

    def _stmt_While(self, s: A.While, scope: Scope, indent: int) -> None:
        self.emit(indent, "while True:")
        mark = len(self.lines)
        cond, hoisted = self._condition(s.condition, scope, indent + 1)
        if hoisted:
            # The condition needs statements each time round: test it inside the loop.
            self.emit(indent + 1, f"if not {cond}:", s.condition.span)
            self.emit(indent + 2, "break")
        else:
            del self.lines[mark - 1:], self.spans[mark - 1:]
            self.emit(indent, f"while {cond}:", s.span)
        scope.loop_steps.append(None)
        with self._loop_rounds(s.body, indent + 1):
            self._statements(s.body, scope, indent + 1)
        scope.loop_steps.pop()

    def _stmt_Repeat(self, s: A.Repeat, scope: Scope, indent: int) -> None:
        self.emit(indent, "while True:")

        def until(at: int) -> None:
            cond, _ = self._condition(s.condition, scope, at)
            self.emit(at, f"if {cond}:", s.condition.span)
            self.emit(at + 1, "break")

        scope.loop_steps.append(until)   # CONTINUE tests the condition too
        with self._loop_rounds(s.body, indent + 1):
            self._statements(s.body, scope, indent + 1, tail=None)
        scope.loop_steps.pop()
        until(indent + 1)

    def _stmt_Exit(self, s: A.Exit, scope: Scope, indent: int) -> None:
        self.emit(indent, "break")

    def _stmt_Continue(self, s: A.Continue, scope: Scope, indent: int) -> None:
        step = scope.loop_steps[-1]
        if step is not None:
            step(indent)   # what the loop does before its next round (FOR: increment)
        self.emit(indent, "continue")

    def _stmt_Return(self, s: A.Return, scope: Scope, indent: int) -> None:
        if scope.return_mode == "break":
            self.emit(indent, "break")
        elif scope.return_mode == "raise":
            self.emit(indent, "raise rt__Return")
        else:
            self.emit(indent, "return")

    # ---------------------------------------------------------------- places (lvalues)

    def place(self, e: A.Expr, scope: Scope, raw: bool = False) -> str:
        """The Python lvalue text for an ST variable, element or member."""
        if isinstance(e, A.Name):
            sym = self.program.symbol_of(e)
            if isinstance(sym, ResultValue):
                return "result__"
            if isinstance(sym, VarSymbol):
                return self.var_place(sym, scope)
            raise CompileError(e.span, f"'{e.name}' cannot be assigned")
        if isinstance(e, A.Member):
            sym = self.program.symbol_of(e)
            base = self.expr(e.base, scope).text
            if isinstance(sym, (VarSymbol, T.Member)):
                return f"{base}.{py_name(sym.name)}"
            raise CompileError(e.span, f"'.{e.name}' cannot be assigned")
        if isinstance(e, A.Index):
            return self.expr(e, scope).text
        raise CompileError(e.span, "this cannot be assigned")

    def var_place(self, sym: VarSymbol, scope: Scope) -> str:
        """Where variable `sym` lives, seen from `scope`."""
        alias = scope.aliases.get(id(sym))
        if alias is not None:
            return alias
        if sym.owner is None or sym.section == "VAR_EXTERNAL":
            return f"G.{py_name(sym.name)}"
        if sym.section == "VAR_STAT":
            return f"STATIC__.{self._static_name(sym)}"
        if sym.section == "VAR_INST":
            return f"self.{self._method_instance_name(sym)}"
        if id(sym) in scope.locals:
            return py_name(sym.name)
        return f"self.{py_name(sym.name)}"

    def _static_name(self, sym: VarSymbol) -> str:
        """The attribute of STATIC__ that holds VAR_STAT `sym`: one for the whole
        program, however many instances its POU has (as CODESYS and TwinCAT keep them)."""
        name = f"s__{self._owner_path(sym.owner)}__{py_name(sym.name)}"
        self.statics.setdefault(name, sym)
        return name

    def _method_instance_name(self, sym: VarSymbol) -> str:
        """The attribute of the FB instance that holds a method's VAR_INST `sym`."""
        return f"i__{self._owner_path(sym.owner)}__{py_name(sym.name)}"

    def _owner_path(self, owner: PouSymbol) -> str:
        """'FB__Method' for a method (or a property accessor), 'Pou' for a POU."""
        path = self._accessor_paths.get(id(owner))
        if path is not None:
            return path
        if owner.kind == "METHOD" and owner.owner is not None:
            return f"{owner.owner.name}__{owner.name}"
        return owner.name

    # ---------------------------------------------------------------- expressions

    def expr(self, e: A.Expr, scope: Scope) -> Code:
        """Python code computing the exact value of ST expression `e`."""
        return self._exact(self.lazy_expr(e, scope))

    def lazy_expr(self, e: A.Expr, scope: Scope) -> Code:
        """Like `expr`, but integer + - * chains may come back with a wrap pending."""
        method = getattr(self, "_expr_" + type(e).__name__)
        code = method(e, scope)
        if not code.nonneg and not isinstance(e, (A.Binary, A.Unary)):
            # A stored or returned value of an unsigned type is never negative.
            bits = _int_bits(self.program.types.get(id(e), T.VOID))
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
        factor = _unit_factor(source, target)
        if factor == 1:
            return code
        if _INTEGER.fullmatch(code.text):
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
        return Code(_wrap_text(code.text, width, signed), width - 1 if signed else width)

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
        if _is_real(t):
            return Code(repr(float(value)), 0, True)
        if T.strip(t) is T.BOOL:
            return Code("True" if value else "False", 1, True)
        return Code(repr(value), value.bit_length(), True, nonneg=value >= 0)

    def _expr_RealLiteral(self, e: A.RealLiteral, scope: Scope) -> Code:
        value = L.real_value(e.text)
        t = self.program.type_of(e)
        if T.strip(t) is T.REAL:
            from ..runtime.values import to_real
            value = to_real(value)
        return Code(repr(value), 0, True)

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

    def _expr_Name(self, e: A.Name, scope: Scope) -> Code:
        sym = self.program.symbol_of(e)
        t = self.program.type_of(e)
        if isinstance(sym, VarSymbol):
            if sym.constant and sym.decl is not None and isinstance(sym.decl.init, A.Expr) \
                    and not _is_aggregate(sym.type):
                folded = self._fold_constant(sym, t)
                if folded is not None:
                    return folded
            place = self.var_place(sym, scope)
            if isinstance(sym.type, T.PointerType) and sym.type.kind == "REFERENCE":
                return self._deref_code(place, sym.type.target, e.span)
            if _by_reference(sym) or id(sym) in scope.boxed:
                return Code(f"{place}.get()", _magnitude(t))
            return Code(place, _magnitude(t), True)
        if isinstance(sym, ResultValue):
            return Code("result__", _magnitude(t), True)
        if isinstance(sym, PropertySymbol):
            return Code(f"self.get__{sym.name}()", _magnitude(t))
        if isinstance(sym, tuple):
            enum, key = sym
            value = enum.values[key][1]
            return Code(repr(value), abs(value).bit_length(), True)
        if isinstance(sym, PouSymbol) and sym.kind == "PROGRAM":
            return Code(f"PROGRAMS__[{sym.name.upper()!r}]", 0, True)
        raise CompileError(e.span, f"'{e.name}' has no value")

    _expr_DirectAddress = _expr_Name      # the global the indexer declared for the address
    _expr_QualifiedName = _expr_Name      # GVL.x: the global the checker found for it

    def _fold_constant(self, sym: VarSymbol, t: T.Type) -> Optional[Code]:
        init = sym.decl.init
        if isinstance(init, (A.IntegerLiteral, A.RealLiteral, A.BoolLiteral, A.StringLiteral,
                             A.DurationLiteral, A.DateTimeLiteral, A.EnumLiteral)):
            code = self.expr(init, Scope(None))
            return Code(self.coerce(code, self.program.type_of(init), sym.type), code.bits, True)
        from ..semantics.constants import const_int
        value = const_int(init, self._const_lookup)
        if value is not None and _int_bits(sym.type) is not None:
            return Code(repr(value), abs(value).bit_length(), True)
        return None

    def _expr_This(self, e: A.This, scope: Scope) -> Code:
        return Code("self", 0, True)

    def _expr_Super(self, e: A.Super, scope: Scope) -> Code:
        return Code("self", 0, True)

    def _expr_Member(self, e: A.Member, scope: Scope) -> Code:
        sym = self.program.symbol_of(e)
        t = self.program.type_of(e)
        if isinstance(sym, tuple):
            enum, key = sym
            value = enum.values[key][1]
            return Code(repr(value), abs(value).bit_length(), True)
        base = self.expr(e.base, scope)
        looked_up = scope.instance_temps.get(base.text)
        if looked_up is not None:
            base = Code(looked_up[0], base.bits, True)
        if isinstance(sym, PropertySymbol):
            return Code(f"{base.text}.get__{sym.name}()", _magnitude(t))
        if isinstance(sym, (VarSymbol, T.Member)):
            text = f"{base.text}.{py_name(sym.name)}"
            if isinstance(sym.type, T.PointerType) and sym.type.kind == "REFERENCE":
                return self._deref_code(text, sym.type.target, e.span)
            return Code(text, _magnitude(t), base.simple)
        raise CompileError(e.span, f"'.{e.name}' has no value here")

    def _expr_BitAccess(self, e: A.BitAccess, scope: Scope) -> Code:
        base = self.expr(e.base, scope).text
        return Code(f"(({base} >> {e.bit}) & 1 == 1)", 1)

    def _expr_Index(self, e: A.Index, scope: Scope) -> Code:
        base = self.expr(e.base, scope)
        array = T.strip(self.program.type_of(e.base))
        if isinstance(array, T.StringType):
            site = self.site(e.span, f"the string '{self._source_text(e.base)}'")
            index = self.expr(e.indices[0], scope).text
            return Code(f"rt__string_byte({base.text}, {index}, {array.length}, {site})",
                        16 if array.wide else 8, nonneg=True)
        text = base.text
        for k, (idx, (lo, hi)) in enumerate(zip(e.indices, array.dims)):
            i = self.expr(idx, scope)
            if lo is None:
                text = f"{text}[{self._variable_index(e.base, k, idx, i, scope)}]"
                continue
            bounds = self.interval(idx, scope)
            if bounds is not None and bounds[0] == bounds[1] and lo <= bounds[0] <= hi:
                text = f"{text}[{bounds[0] - lo}]"
                continue
            if bounds is not None and lo <= bounds[0] and bounds[1] <= hi:
                # Proven in range (a FOR counter's bounds): no check needed.
                text = f"{text}[{self._offset(idx, i, lo, scope)}]"
                continue
            site = self.site(idx.span, f"'{self._source_text(e.base)}' ({lo}..{hi})")
            offset = f" - {lo}" if lo else ""
            # The index evaluated once: its first use is in the test, which runs first.
            first, index = self._once(i, scope)
            text = (f"{text}[{index}{offset} if {lo} <= {first} <= {hi} "
                    f"else rt__out_of_range({index}, {site})]")
        simple = base.simple and all(self.interval(idx, scope) is not None for idx in e.indices)
        return Code(text, _magnitude(self.program.type_of(e)), simple)

    def _variable_index(self, array: A.Expr, k: int, idx: A.Expr, i: Code, scope: Scope) -> str:
        """The list position of index `idx` in `*` dimension `k` of `array`, checked
        against the bounds the array was passed with, unless it is one of them or the
        counter of a FOR loop over them."""
        low, high = self._dim_bounds(array, k, scope)
        counter = self.program.symbol_of(idx) if isinstance(idx, A.Name) else None
        bound = self._bound_call(idx)
        if counter is not None and scope.dimension_loops.get(id(counter)) == (low, high) or \
                bound is not None and self._dim_bounds(bound[1], bound[2], scope) == (low, high):
            return f"{i.text} - {low}"
        site = self.site(idx.span, f"'{self._source_text(array)}'")
        first, index = self._once(i, scope)
        return (f"{index} - {low} if {low} <= {first} <= {high} "
                f"else rt__out_of_bounds({index}, {low}, {high}, {site})")

    def _offset(self, idx: A.Expr, code: Code, low: int, scope: Scope) -> str:
        """The list position of index `idx` for lower bound `low`, with `x + low` folded."""
        from ..semantics.constants import const_int
        if low == 0:
            return code.text
        if isinstance(idx, A.Binary) and idx.op in ("+", "-"):
            c = const_int(idx.right, self._const_lookup)
            if c is not None:
                rest = c - low if idx.op == "+" else -c - low
                base = self.expr(idx.left, scope).text
                return base if rest == 0 else f"{base} {'+' if rest > 0 else '-'} {abs(rest)}"
        return f"{code.text} - {low}"

    def _source_text(self, e: A.Expr) -> str:
        from ..frontend.printer import format_expr
        return format_expr(e)

    def _expr_Deref(self, e: A.Deref, scope: Scope) -> Code:
        if isinstance(e.base, (A.This, A.Super)):
            return Code("self", 0, True)
        ptr = self.expr(e.base, scope).text
        return self._deref_code(ptr, self.program.type_of(e), e.span)

    def _deref_code(self, ptr: str, target: T.Type, span: Span) -> Code:
        site = self.site(span, "null pointer dereference")
        if _is_aggregate(target):
            return Code(f"rt__nonnull({ptr}, {site})", 0)
        return Code(f"rt__nonnull({ptr}, {site}).get()", _magnitude(target))

    def address_of(self, e: A.Expr, scope: Scope) -> str:
        """A reference (pointer value) to the ST lvalue `e`."""
        t = self.program.type_of(e)
        if _is_aggregate(t):
            return self.expr(e, scope).text
        if isinstance(e, A.Name):
            sym = self.program.symbol_of(e)
            if isinstance(sym, VarSymbol):
                place = self.var_place(sym, scope)
                if _by_reference(sym) or id(sym) in scope.boxed or _is_reference(sym.type):
                    # Already a reference: a VAR_IN_OUT, a boxed local, or a REFERENCE TO,
                    # whose address is that of what it refers to (`r1 REF= r2`).
                    return place
                obj, attr = place.rsplit(".", 1)
                return f"rt__AttrRef({obj}, {attr!r})"
        if isinstance(e, A.Member):
            base = self.expr(e.base, scope).text
            sym = self.program.symbol_of(e)
            if isinstance(sym, VarSymbol) and _is_reference(sym.type):
                return f"{base}.{py_name(sym.name)}"    # a REFERENCE TO member: its target
            return f"rt__AttrRef({base}, {py_name(sym.name)!r})"
        if isinstance(e, A.Index):
            text = self.expr(e, scope).text
            container, index = _split_last_subscript(text)
            return f"rt__ItemRef({container}, {index})"
        if isinstance(e, A.Deref):
            return self.expr(e.base, scope).text
        raise CompileError(e.span, "cannot take the address of this expression")

    def _expr_Unary(self, e: A.Unary, scope: Scope) -> Code:
        operand = self.expr(e.operand, scope)
        t = self.program.type_of(e)
        if e.op == "NOT":
            if T.strip(t) is T.BOOL:
                return Code(f"(not {operand.text})", 1)
            width, signed = _int_bits(t)
            if signed:
                return Code(f"(~{operand.text})", operand.bits)
            return Code(f"({operand.text} ^ {(1 << width) - 1})", width, nonneg=True)
        if e.op == "-":
            if _int_bits(t) is not None and not _is_real(t):
                width, signed = self._register_of(t)
                if not signed:   # the negation of an unsigned register value is 2**n - x
                    return Code(_wrap_text(f"-{operand.text}", width, False), width, nonneg=True)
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
        if op in ("+", "-") and (_is_point_in_time(lt) or _is_point_in_time(rt)):
            return self._date_time_arithmetic(e, scope)
        if op in ("+", "-", "*") and _int_bits(t) is not None and not _is_real(lt) \
                and not _is_real(rt):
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
        real = _is_real(t)
        if real and op in ("+", "-", "*", "/"):
            folded = _folded_real(left.text, op, right.text)
            if folded is not None:
                return folded
        if op == "**":
            return Code(f"rt__expt({left.text}, {right.text})", 0)
        if op in ("/", "MOD") and not real and _int_bits(t) is not None:
            divisor = self._positive_constant(e.right)
            if divisor is not None:
                return self._by_constant(op, left, divisor, t, scope)
        if op == "/":
            if real or not (_int_bits(lt) and _int_bits(rt)) and _is_real(lt):
                divisor = _number_literal(right.text)
                if divisor is not None and divisor != 0.0:
                    # No division by zero to turn into ±inf/NaN: Python's own operator.
                    return Code(f"({left.text} / {right.text})", 0)
                return Code(f"rt__fdiv({left.text}, {right.text})", 0)
            if _int_bits(t) is not None and T.strip(t).category == "time":
                if _is_real(rt):
                    return Code(f"rt__real_to_int({left.text} / {right.text})", _magnitude(t))
            # MIN / -1 is the one quotient larger than its dividend (by one bit).
            return self._register(Code(f"rt__idiv({left.text}, {right.text})", left.bits + 1), t)
        if op == "MOD":
            return self._register(Code(f"rt__imod({left.text}, {right.text})", left.bits), t)
        if op == "*" and _int_bits(t) is not None and T.strip(t).category == "time" and \
                (_is_real(lt) or _is_real(rt)):
            return Code(f"rt__real_to_int({left.text} * {right.text})", _magnitude(t))
        pyop = {"+": "+", "-": "-", "*": "*"}[op]
        if real:
            return Code(f"({left.text} {pyop} {right.text})", 0)
        bits = left.bits + right.bits if op == "*" else max(left.bits, right.bits) + 1
        return self._register(Code(f"({left.text} {pyop} {right.text})", bits), t)

    def _date_time_arithmetic(self, e: A.Binary, scope: Scope) -> Code:
        """`+` or `-` with a DATE, TOD or DT operand (and ADD_DT_TIME, SUB_DT_DT and the
        like, which become these operators): a call of the run time's function for the
        two operand types, which converts between their units."""
        left_type = _type_name(T.strip(self.program.type_of(e.left)))
        right_type = _type_name(T.strip(self.program.type_of(e.right)))
        op_name = "add" if e.op == "+" else "sub"
        fn = self.helper(f"dt__{op_name}_{left_type}_{right_type}",
                         f"SF.date_time_arithmetic({e.op!r}, {left_type!r}, {right_type!r})")
        left, right = self.expr(e.left, scope), self.expr(e.right, scope)
        result = T.strip(self.program.type_of(e))
        return Code(f"{fn}({self._exact(left).text}, {self._exact(right).text})",
                    _magnitude(result), nonneg=_is_point_in_time(result))

    def _unsigned_view(self, code: Code, t: Optional[T.Type]) -> Code:
        """`code` as the unsigned register value an unsigned operation works on. Types
        narrower than the register are promoted to it as signed values (every USINT or
        UINT value fits), as the C-like code CODESYS generates does; UDINT, ULINT, DWORD
        and LWORD fill it and are operated on unsigned."""
        if t is None or _int_bits(t) is None or code.nonneg:
            return code
        width, signed = self._register_of(t)
        if signed:
            return code
        return Code(_wrap_text(code.text, width, False), width, nonneg=True)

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
        text = f"({left.text} {e.op} {right.text})"
        limit = width - 1 if signed else width
        if left.pending or right.pending:
            return Code(text, limit + 1, pending=(width, signed))
        bits = left.bits + right.bits if e.op == "*" else max(left.bits, right.bits) + 1
        nonneg = e.op != "-" and left.nonneg and right.nonneg
        if bits <= limit and (signed or nonneg):
            return Code(text, bits, nonneg=nonneg)
        # Overflow is possible, or a negative result in an unsigned register.
        return Code(text, limit + 1, pending=(width, signed))

    def _register_of(self, t: T.Type) -> tuple[int, bool]:
        """(width, signed) of the register an operation of type `t` computes in: at least
        the register width; a type narrower than that is promoted to it as a signed value
        (every USINT or UINT value fits), wider or equal ones keep their signedness."""
        width, signed = _int_bits(t)
        if width < self.register_bits:
            return self.register_bits, True
        return width, signed

    def _register(self, code: Code, t: T.Type) -> Code:
        """Keep an intermediate integer result within the register width, as the PLC does."""
        if _int_bits(t) is None:
            return code
        width, signed = self._register_of(t)
        limit = width - 1 if signed else width
        if code.bits <= limit:
            return code
        return Code(_wrap_text(code.text, width, signed), limit)

    # ---------------------------------------------------------------- calls

    def _expr_Call(self, e: A.Call, scope: Scope) -> Code:
        return self.call(e, scope, None)

    def call(self, c: A.Call, scope: Scope, indent: Optional[int]) -> Code:
        """A call; as a statement when `indent` is given (then outputs are stored)."""
        callee_sym = self.program.symbol_of(c.callee)
        if isinstance(callee_sym, SL.StdFunction):
            code = self._std_call(callee_sym, c, scope)
            if indent is not None:
                self.emit(indent, code.text)
            return code
        if isinstance(callee_sym, Conversion):
            code = self._conversion_call(callee_sym, c, scope)
            if indent is not None:
                self.emit(indent, code.text)
            return code
        if isinstance(callee_sym, ActionRef):
            target = "self" if isinstance(c.callee, A.Name) else self.expr(c.callee.base, scope).text
            text = f"{target}.a__{callee_sym.action.name}()"
            if c.args and indent is not None:   # TwinCAT: the block's inputs, then the action
                return self._instance_call(c, target, callee_sym.pou, text, scope, indent)
            if indent is not None:
                self.emit(indent, text)
            return Code(text)
        if isinstance(callee_sym, PouSymbol) and callee_sym.kind in ("FUNCTION", "METHOD"):
            return self._function_call(callee_sym, c, scope, indent)
        # An FB instance (or program) call: set inputs, run the body, read outputs.
        if indent is None:
            raise CompileError(c.span, "an FB call has no value")
        if isinstance(callee_sym, PouSymbol) and callee_sym.kind == "PROGRAM":
            inst = f"PROGRAMS__[{callee_sym.name.upper()!r}]"
            pou = callee_sym
        else:
            inst_code = self.expr(c.callee, scope)
            pou = T.strip(self.program.type_of(c.callee)).pou
            inst = inst_code.text
            uses = 1 + sum(1 for a in c.args if a.value is not None)
            if not inst_code.simple or "[" in inst or (uses >= 3 and "." in inst):
                # Look the instance up once for all its inputs, the call and its outputs.
                name = scope.temp()
                self.emit(indent, f"{name} = {inst}")
                self._remember_instance(c.callee, inst, name, scope)
                inst = name
        if isinstance(c.callee, A.Deref) and isinstance(c.callee.base, A.Super):
            base_cls = self.pou_class_ref(pou)
            self.emit(indent, f"{base_cls}.body__(self)")
            return Code("None")
        return self._instance_call(c, inst, pou, f"{inst}.body__()", scope, indent)

    def _instance_call(self, c: A.Call, inst: str, pou: PouSymbol, run: str, scope: Scope,
                       indent: int) -> Code:
        """A call of FB (or program) instance `inst`: its EN, the inputs set, `run` (its
        body, or one of its actions), its ENO and the outputs read."""
        enabled = self._enable(c, pou, scope, indent)
        if enabled is not None:
            self.emit(indent, f"if {enabled}:")
        outputs = []
        for i, a in enumerate(c.args):
            param = self._param_of(c, i)
            if param is None:
                continue   # EN, ENO
            if a.output:
                if a.value is not None:
                    outputs.append((a, param))
                continue
            if a.value is None:
                continue
            value_text = self._argument(a.value, param, scope)
            self.emit(indent + bool(enabled), f"{inst}.{py_name(param.name)} = {value_text}")
            for bound, value in self._bounds_arguments(a.value, param, scope).items():
                self.emit(indent + bool(enabled), f"{inst}.{bound} = {value}")
        self.emit(indent + bool(enabled), run)
        self._store_eno(c, pou, enabled, scope, indent)
        for a, param in outputs:
            value = Code(f"{inst}.{py_name(param.name)}", _magnitude(param.type), True)
            if a.negated:
                value = Code(f"(not {value.text})", 1)
            self._store(a.value, value, param.type, scope, indent)
        return Code("None")

    def _argument(self, value: A.Expr, param: VarSymbol, scope: Scope) -> str:
        """What an input or in-out parameter of a call is given: a reference for a scalar
        VAR_IN_OUT or a REFERENCE TO input, the caller's own object for a struct, array
        or FB instance VAR_IN_OUT (the callee's writes reach it), else the value as the
        parameter stores it (aggregates copied: value semantics)."""
        if _passes_reference(param):
            return self._reference_argument(value, param, scope)
        return self.coerce(self.expr(value, scope), self.program.type_of(value), param.type)

    def _bounds_arguments(self, value: A.Expr, param: VarSymbol, scope: Scope) -> dict[str, str]:
        """The bounds an ARRAY[*] `param` is given with argument `value`, by the name of
        the hidden parameter (or FB attribute) that takes each: the argument's own bounds,
        constants of its type or those its VAR_IN_OUT was given in turn."""
        given = {}
        for k in _variable_dims(param.type):
            low, high = _bound_names(py_name(param.name), k)
            given[low], given[high] = self._dim_bounds(value, k, scope)
        return given

    def _dim_bounds(self, e: A.Expr, k: int, scope: Scope) -> tuple[str, str]:
        """Python texts of the lower and upper bound of dimension `k` (from 0) of array
        `e`: constants of its type, or for a `*` dimension the bounds its VAR_IN_OUT was
        given (hidden parameters of a FUNCTION or METHOD, attributes of an FB)."""
        lo, hi = T.strip(self.program.type_of(e)).dims[k]
        if lo is not None:
            return repr(lo), repr(hi)
        sym = self.program.symbol_of(e)
        if isinstance(e, A.Name) and isinstance(sym, VarSymbol):
            home = py_name(sym.name) if id(sym) in scope.locals else f"self.{py_name(sym.name)}"
        elif isinstance(e, A.Member) and isinstance(sym, VarSymbol):
            home = f"{self.expr(e.base, scope).text}.{py_name(sym.name)}"
        else:
            raise CompileError(e.span, "the bounds of this ARRAY[*] are not known here")
        return _bound_names(home, k)

    def _bound_call(self, e: A.Expr) -> Optional[tuple[str, A.Expr, int]]:
        """(function name, array, dimension from 0) when `e` calls LOWER_BOUND or
        UPPER_BOUND (the checker made the dimension a constant)."""
        from ..semantics.constants import const_int
        if not isinstance(e, A.Call):
            return None
        f = self.program.symbol_of(e.callee)
        if not (isinstance(f, SL.StdFunction) and f.name in ("LOWER_BOUND", "UPPER_BOUND")):
            return None
        named = {a.name.upper(): a.value for a in e.args if a.name is not None}
        array, dim = (named["ARR"], named["DIM"]) if named else (e.args[0].value, e.args[1].value)
        return f.name, array, const_int(dim, self._const_lookup) - 1

    def _declared_bounds(self) -> tuple[int, int]:
        """The least and greatest bound of any array type of the program: where the
        bounds of every `*` dimension, which some caller's array gave, must lie."""
        if self._bound_extent is None:
            found = [0]
            for t in self.program.types.values():
                t = T.strip(t)
                while isinstance(t, T.ArrayType):
                    found += [b for dim in t.dims if dim[0] is not None for b in dim]
                    t = T.strip(t.element)
            self._bound_extent = (min(found), max(found))
        return self._bound_extent

    def _reference_argument(self, value: A.Expr, param: VarSymbol, scope: Scope) -> str:
        """What a VAR_IN_OUT (or reference) parameter is given: the argument's address; a
        VAR_IN_OUT CONSTANT given a value that is no variable (a literal, an expression)
        gets a cell of its own holding it, since the callee only reads it."""
        if param.constant and param.section == "VAR_IN_OUT" and \
                not isinstance(value, (A.Name, A.Member, A.Index, A.Deref)):
            coerced = self.coerce(self.expr(value, scope), self.program.type_of(value),
                                  param.type)
            return coerced if _is_aggregate(param.type) else f"rt__Cell({coerced})"
        return self.address_of(value, scope)

    def _function_call(self, pou: PouSymbol, c: A.Call, scope: Scope,
                       indent: Optional[int]) -> Code:
        params = [v for v in pou.vars.values() if v.section in ("VAR_INPUT", "VAR_IN_OUT")]
        extras = _returned_extras(pou)
        given: dict[str, str] = {}   # by Python parameter name
        out_targets: dict[str, A.Argument] = {}
        for i, a in enumerate(c.args):
            param = self._param_of(c, i)
            if param is None:
                continue   # EN, ENO
            if a.output:
                if a.value is not None:
                    out_targets[param.name.upper()] = a
                continue
            if a.value is None:
                continue
            given[py_name(param.name)] = self._argument(a.value, param, scope)
            given.update(self._bounds_arguments(a.value, param, scope))
        names = [n for p in params for n in (py_name(p.name), *(b for b, _ in _hidden_bounds(p)))]
        if all(n in given for n in names):
            # Every input given: pass them positionally (faster than keywords).
            args = ", ".join(given[n] for n in names)
        else:
            args = ", ".join(f"{n}={given[n]}" for n in names if n in given)
        if pou.kind == "METHOD":
            if isinstance(c.callee, A.Name):
                target = "self"
                text = f"self.m__{pou.name}({args})"
            elif isinstance(c.callee, A.Member) and isinstance(c.callee.base, A.Deref) and \
                    isinstance(c.callee.base.base, A.Super):
                owner = pou.owner
                text = f"{self.pou_class_ref(owner)}.m__{pou.name}(self{', ' if args else ''}{args})"
            else:
                target = self.expr(c.callee.base, scope).text
                text = f"{target}.m__{pou.name}({args})"
        else:
            text = f"F_{pou.name}({args})"
        has_result = pou.return_type is not T.VOID
        controlled = _execution_control(c, pou)
        if not extras and not controlled:
            if indent is not None:
                self.emit(indent, text)
            return Code(text, _magnitude(pou.return_type))
        # The result and the outputs come back as a tuple.
        if indent is None:
            if not out_targets and not controlled:
                return Code(f"{text}[0]", _magnitude(pou.return_type))
            if scope.indent is None:
                raise CompileError(c.span, "a call that stores outputs (=>) or has EN or "
                                   "ENO cannot stand in an initial value")
            # Outputs are stored by statements, so the call runs just before the
            # statement that uses its result (evaluated once, as the ST evaluates it).
            indent = scope.indent
        tmp = scope.temp()
        enabled = self._enable(c, pou, scope, indent)
        if enabled is None:
            self.emit(indent, f"{tmp} = {text}")
        else:
            # Not enabled, the body does not run: the result and the outputs are the
            # initial values they have before it would.
            skipped = ([self.default_value(pou.return_type)] if has_result else []) + \
                [self.initial_value(extra) for extra in extras]
            if not extras:
                skipped_text = skipped[0] if has_result else "None"
            else:
                skipped_text = f"({', '.join(skipped)},)"
            self.emit(indent, f"if {enabled}:")
            self.emit(indent + 1, f"{tmp} = {text}")
            self.emit(indent, "else:")
            self.emit(indent + 1, f"{tmp} = {skipped_text}")
        self._store_eno(c, pou, enabled, scope, indent)
        if not extras:
            return Code(tmp if has_result else "None", _magnitude(pou.return_type))
        offset = 1 if has_result else 0
        for i, extra in enumerate(extras):
            a = out_targets.get(extra.name.upper())
            if a is not None:
                value = Code(f"{tmp}[{i + offset}]", _magnitude(extra.type), True)
                self._store(a.value, value, extra.type, scope, indent)
        return Code(f"{tmp}[0]" if has_result else "None", _magnitude(pou.return_type))

    def _enable(self, c: A.Call, pou: PouSymbol, scope: Scope, indent: int) -> Optional[str]:
        """The name holding the value of the call's implicit EN input, computed at
        `indent` (TRUE when only ENO is given); None when the call has neither."""
        control = _execution_control(c, pou)
        if not control:
            return None
        en = control.get("EN")
        if en is None or en.value is None:
            return "True"
        name = scope.temp()
        self.emit(indent, f"{name} = {self.expr(en.value, scope).text}")
        return name

    def _store_eno(self, c: A.Call, pou: PouSymbol, enabled: Optional[str], scope: Scope,
                   indent: int) -> None:
        """Store the implicit ENO of a call: whether its body ran (its EN)."""
        eno = _execution_control(c, pou).get("ENO")
        if eno is None or eno.value is None:
            return
        value = Code(f"(not {enabled})" if eno.negated else enabled, 1)
        self._store(eno.value, value, T.BOOL, scope, indent)

    def _args_in_order(self, params: tuple, c: A.Call, scope: Scope) -> list[tuple[Code, T.Type]]:
        named = any(a.name is not None for a in c.args)
        out: list[tuple[Code, T.Type]] = []
        if named:
            by_name = {given.name: a for a in c.args if a.name is not None
                       and (given := SL.parameter_named(params, a.name)) is not None}
            for p in params:
                a = by_name.get(p.name)
                if a is not None and a.value is not None:
                    out.append((self.expr(a.value, scope), self.program.type_of(a.value)))
        else:
            for a in c.args:
                out.append((self.expr(a.value, scope), self.program.type_of(a.value)))
        return out

    def _sizeof(self, c: A.Call, scope: Scope) -> Code:
        """SIZEOF of a variable or of a type (whose name the checker typed as it)."""
        value = c.args[0].value
        t = T.strip(self.program.type_of(value))
        if _variable_dims(t):
            counts = [f"({hi} - {lo} + 1)" for lo, hi in
                      (self._dim_bounds(value, k, scope) for k in range(len(t.dims)))]
            return Code(f"{' * '.join(counts)} * {T.size_of(t.element)}", 32, nonneg=True)
        return Code(repr(T.size_of(t)), 16, True)

    def _std_call(self, f: SL.StdFunction, c: A.Call, scope: Scope) -> Code:
        if f.name == "SIZEOF":     # nothing to evaluate: SIZEOF(ST_Event) names a type
            return self._sizeof(c, scope)
        t = self.program.types.get(id(c), T.VOID)
        params = list(f.params)
        if f.extensible and len(c.args) > len(params):
            params += [params[-1]] * (len(c.args) - len(params))
        args = self._args_in_order(tuple(p for p in f.params), c, scope) if any(
            a.name for a in c.args) else [(self.expr(a.value, scope), self.program.type_of(a.value))
                                          for a in c.args]
        args = self._shared_in_common_units(args, params)
        texts = [a.text for a, _ in args]
        name = f.name
        if name in SL.TEST_FUNCTIONS:
            return self._test_call(name, c, args)
        real = _is_real(t)
        bits = max((a.bits for a, _ in args), default=0)
        if name in ("SQRT", "LN", "LOG", "EXP", "SIN", "COS", "TAN", "ASIN", "ACOS", "ATAN",
                    "ATAN2", "EXPT"):
            fn = self.helper(f"sf__{name.lower()}", f"SF.{name.lower()}")
            return Code(f"{fn}({', '.join(texts)})", 0)
        # A selection among REAL values gives one of them: exact when they all are.
        chosen = [a for a, _ in (args[1:] if name in ("SEL", "MUX") else args)]
        single = real and all(a.single or _is_single_literal(a.text) for a in chosen)
        if name == "ABS":
            return self._register(Code(f"b__abs({texts[0]})", bits + 1), t) if not real \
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
        if name == "SEL":
            return Code(f"(({texts[1]}, {texts[2]})[{texts[0]}])", bits, single=single)
        if name == "MUX":
            site = self.site(c.span, "MUX selector")
            return Code(f"rt__mux({texts[0]}, {site}, {', '.join(texts[1:])})", bits)
        if name == "MOVE":
            return args[0][0]
        if name in ("ADD", "MUL", "SUB", "DIV", "MOD"):
            folded = c.args[0].value
            from functools import reduce
            op = {"ADD": "+", "MUL": "*", "SUB": "-", "DIV": "/", "MOD": "MOD"}[name]
            node = reduce(lambda acc, a: A.Binary(op, acc, a.value, span=c.span), c.args[1:], folded)
            self.program.types[id(node)] = t
            self._type_fold(node, t)
            return self.expr(node, scope)
        if name in ("GT", "GE", "EQ", "LE", "LT", "NE"):
            pyop = {"GT": ">", "GE": ">=", "EQ": "==", "LE": "<=", "LT": "<", "NE": "!="}[name]
            pairs = [f"({texts[i]} {pyop} {texts[i + 1]})" for i in range(len(texts) - 1)]
            return Code("(" + " and ".join(pairs) + ")", 1)
        if name in ("AND", "OR", "XOR"):
            sym = {"AND": "&", "OR": "|", "XOR": "^"}[name]
            return Code("(" + f" {sym} ".join(texts) + ")", bits)
        if name == "NOT":
            width, signed = _int_bits(t) or (1, False)
            if T.strip(t) is T.BOOL:
                return Code(f"(not {texts[0]})", 1)
            return Code(f"(~{texts[0]})" if signed else f"({texts[0]} ^ {(1 << width) - 1})", width)
        if name in ("SHL", "SHR", "ROL", "ROR"):
            width, signed = _int_bits(t)
            fn = self.helper(f"rt__{name.lower()}{width}", f"rt__shift_op({name!r}, {width}, {signed})")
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
            if _INTEGER.fullmatch(text):
                return Code(text, abs(int(text)).bit_length(), True, nonneg=int(text) >= 0)
            return Code(text, _magnitude(T.DINT), True)
        if name in ("ADR", "REF"):
            return Code(self.address_of(c.args[0].value, scope), 0)
        if name == "__ISVALIDREF":
            # The reference variable's own value (its binding), None while unbound; the
            # checker made the argument a REFERENCE TO variable.
            e = c.args[0].value
            sym = self.program.symbol_of(e)
            binding = self.var_place(sym, scope) if isinstance(e, A.Name) else \
                f"{self.expr(e.base, scope).text}.{py_name(sym.name)}"
            return Code(f"({binding} is not None)", 1)
        raise CompileError(c.span, f"the standard function {name} is not supported yet")

    def _shared_in_common_units(self, args: list[tuple[Code, T.Type]],
                                params: list[SL.Param]) -> list[tuple[Code, T.Type]]:
        """The arguments of a generic standard function with those of its shared type T
        in T's units: MAX(T#1s, LTIME#2s) compares nanoseconds."""
        common: Optional[T.Type] = None
        for (_, arg_type), p in zip(args, params):
            if p.shared:
                common = arg_type if common is None else T.common_type(common, arg_type)
        if common is None:
            return args
        return [(self._in_units_of(code, arg_type, common) if p.shared else code, arg_type)
                for (code, arg_type), p in zip(args, params)]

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

    def _type_fold(self, node: A.Binary, t: T.Type) -> None:
        if isinstance(node.left, A.Binary) and id(node.left) not in self.program.types:
            self.program.types[id(node.left)] = t
            self._type_fold(node.left, t)

    def _conversion_call(self, conv: Conversion, c: A.Call, scope: Scope) -> Code:
        arg = c.args[0].value
        value = self.expr(arg, scope)
        source = T.strip(self.program.type_of(arg))
        declared = T.strip(conv.source) if conv.source is not None else None
        if _is_integer(declared) and (_is_integer(source) or isinstance(source, T.IntLiteralType)):
            # An integer argument is widened to the conversion's own input type, as a store
            # into it: DINT_TO_REAL(a - b) of two INTs converts the 32-bit difference.
            source = declared
        target = T.strip(conv.target)
        source_name = _type_name(T.concrete(source)) if not isinstance(source, T.EnumType) else "DINT"
        target_name = _type_name(target)
        # Bits of the magnitude of the value converted: its source type's, or fewer when
        # the argument's arithmetic says so (INT - INT needs 17).
        magnitude = _magnitude(source)
        if _int_bits(source) is not None and isinstance(source, T.Elementary):
            if value.pending is None:
                magnitude = min(magnitude, value.bits)
            # The conversion takes a value of its source type: wrap a wider intermediate.
            value = Code(self.coerce(value, source, source), value.bits, nonneg=value.nonneg)
        if conv.kind in ("from_bcd", "to_bcd"):
            return _bcd_conversion(conv.kind, value, T.concrete(source), target)
        if conv.kind == "trunc":
            width, signed = _int_bits(target)
            return Code(_wrap_text(f"rt__truncate({value.text})", width, signed), _magnitude(target))
        if source_name == target_name:
            return value
        folded = _folded_conversion(value.text, T.concrete(source), target, source_name,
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
        code = Code(f"{fn}({value.text})", _magnitude(target), single=to_single)
        if isinstance(target, T.StringType):
            bits = _int_bits(source) if isinstance(source, T.Elementary) and source.is_integral else None
            if bits is not None:
                width, signed = bits
                code.strlen = len(str(-(1 << (width - 1)) if signed else (1 << width) - 1))
            else:
                code.strlen = 255
        return code


# The time and date functions that are an operator (ADD_DT_TIME(a, b) is a + b).
_TIME_OPERATOR_FUNCTIONS = {
    "ADD_TIME": "+", "SUB_TIME": "-", "MUL_TIME": "*", "DIV_TIME": "/", "ADD_TOD_TIME": "+",
    "ADD_DT_TIME": "+", "SUB_DATE_DATE": "-", "SUB_TOD_TIME": "-", "SUB_TOD_TOD": "-",
    "SUB_DT_TIME": "-", "SUB_DT_DT": "-",
}


def _bcd_conversion(kind: str, value: Code, source: T.Type, target: T.Type) -> Code:
    """A from_bcd conversion (the decimal digits of a bit string as an integer, -1 where a
    nibble is no digit) or a to_bcd one (an integer as decimal digits in the target's
    width, all ones where it has none), computed here for a constant argument."""
    width, signed = _int_bits(target)
    literal = value.text.strip("()")
    if _INTEGER.fullmatch(literal):
        number = int(literal)
        result = int_to_bcd(number, width) if kind == "to_bcd" else bcd_to_int(number)
        result = (wrap_signed(width) if signed else wrap_unsigned(width))(result)
        return Code(repr(result) if result >= 0 else f"({result!r})",
                    max(1, abs(result).bit_length()), simple=True, nonneg=result >= 0)
    if kind == "to_bcd":
        return Code(f"SF.int_to_bcd({value.text}, {width})", width, nonneg=True)
    text = f"SF.bcd_to_int({value.text})"
    largest = 10**(_int_bits(source)[0] // 4) - 1
    if signed and largest.bit_length() < width:
        return Code(text, largest.bit_length())
    # A decoded value the target cannot hold (or -1 in an unsigned one) wraps into it.
    return Code(_wrap_text(text, width, signed), _magnitude(target))


def _folded_real(left: str, op: str, right: str) -> Optional[Code]:
    """`left op right` of two number literals, computed here in double precision as the
    generated code would compute it (`TIME_TO_REAL(T#50ms) / 1000.0` becomes 0.05); None
    unless both are literals and the result is finite."""
    a, b = _number_literal(left), _number_literal(right)
    if a is None or b is None or (op == "/" and b == 0.0):
        return None
    value = a + b if op == "+" else a - b if op == "-" else a * b if op == "*" else a / b
    if not math.isfinite(value):
        return None
    return Code(repr(value) if value >= 0 else f"({value!r})", 0, simple=True,
                single=to_real(value) == value)


_FOLDABLE = ("bool", "signed", "unsigned", "bits", "real", "time")


def _folded_conversion(text: str, source: T.Type, target: T.Type, source_name: str,
                       target_name: str) -> Optional[Code]:
    """A conversion of a number literal between numeric, bit string and time types,
    computed here by the run time's own converter (`TIME_TO_REAL(CONTROL_PERIOD)`, the
    constant inlined as 50, becomes 50.0); None for anything else."""
    if not (isinstance(source, T.Elementary) and isinstance(target, T.Elementary)
            and source.category in _FOLDABLE and target.category in _FOLDABLE):
        return None
    literal: Any = _number_literal(text)
    if literal is None:
        return None
    if source.category != "real":
        digits = text.strip("()")
        if not _INTEGER.fullmatch(digits):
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


_INTEGER = re.compile(r"-?\d+")
_NUMBER = re.compile(r"\(?-?(?:\d+\.?\d*(?:e[+-]?\d+)?|\.\d+(?:e[+-]?\d+)?)\)?", re.IGNORECASE)


def _number_literal(text: str) -> Optional[float]:
    """The value of Python text that is a number literal (`10.0`, `(-5)`, `1e-05`), else
    None."""
    if not _NUMBER.fullmatch(text) or text.count("(") != text.count(")"):
        return None
    return float(text.strip("()"))


def _is_single_literal(text: str) -> bool:
    """Whether `text` is a number literal that a REAL holds exactly (10.0, not 0.1)."""
    value = _number_literal(text)
    return value is not None and to_real(value) == value


def _wrap_text(text: str, width: int, signed: bool) -> str:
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


def _walk(node: Any):
    """Every AST node below (and including) `node`, or in a tuple of nodes."""
    if isinstance(node, tuple):
        for item in node:
            yield from _walk(item)
        return
    if not isinstance(node, A.Node):
        return
    yield node
    for name in node.__dataclass_fields__:
        if name != "span":
            yield from _walk(getattr(node, name))


def _own_parts(s: A.Stmt) -> tuple:
    """The expressions a statement itself evaluates (not those of the statements nested
    in its bodies, which account for themselves)."""
    if isinstance(s, A.Assign):
        return (s.target, s.value)
    if isinstance(s, A.CallStmt):
        return (s.call,)
    if isinstance(s, A.If):
        return tuple(b.condition for b in s.branches)
    if isinstance(s, A.Case):
        return (s.selector,)
    if isinstance(s, A.For):
        return tuple(p for p in (s.start, s.end, s.step) if p is not None)
    if isinstance(s, (A.While, A.Repeat)):
        return (s.condition,)
    return ()


_FB_INIT_FLAGS = ("BINITRETAINS", "BINCOPYCODE")


def _fb_init_chain(pou: PouSymbol) -> list[PouSymbol]:
    """The FB_init methods an instance of `pou` runs when created, base FB's first."""
    chain: list[PouSymbol] = []
    fb: Optional[PouSymbol] = pou
    while fb is not None and not fb.standard:
        if "FB_INIT" in fb.methods:
            chain.insert(0, fb.methods["FB_INIT"])
        fb = fb.base
    return chain


def _execution_control(c: A.Call, pou: PouSymbol) -> dict[str, A.Argument]:
    """The implicit EN and ENO arguments of a call of the user POU `pou`, by name: those
    the call gives and the POU does not declare as variables of its own."""
    return {a.name.upper(): a for a in c.args if a.name is not None
            and a.name.upper() in ("EN", "ENO") and pou.var(a.name) is None}


def _returned_extras(pou: PouSymbol) -> list[VarSymbol]:
    """What a FUNCTION or METHOD returns besides its result: its VAR_OUTPUTs."""
    return [v for v in pou.vars.values() if v.section == "VAR_OUTPUT"]


def _return_depths(body: tuple, depth: int = 0) -> list[int]:
    """The loop depth of every RETURN in a statement list (0: not inside a loop)."""
    found: list[int] = []
    for s in body:
        if isinstance(s, A.Return):
            found.append(depth)
        elif isinstance(s, A.If):
            for b in s.branches:
                found += _return_depths(b.body, depth)
            found += _return_depths(s.else_body or (), depth)
        elif isinstance(s, A.Case):
            for b in s.branches:
                found += _return_depths(b.body, depth)
            found += _return_depths(s.else_body or (), depth)
        elif isinstance(s, (A.For, A.While, A.Repeat)):
            found += _return_depths(s.body, depth + 1)
    return found


def _type_name(t: T.Type) -> str:
    if isinstance(t, T.StringType):
        return "WSTRING" if t.wide else "STRING"
    if isinstance(t, T.RealLiteralType):
        return "REAL"
    return t.name


def _split_last_subscript(text: str) -> tuple[str, str]:
    """'a[1][i - 1 if ...]' → ('a[1]', 'i - 1 if ...'): the container and the last index."""
    depth = 0
    for i in range(len(text) - 1, -1, -1):
        ch = text[i]
        if ch == "]":
            depth += 1
        elif ch == "[":
            depth -= 1
            if depth == 0:
                return text[:i], text[i + 1:-1]
    raise ValueError(text)


def generate(program: CheckedProgram, register_bits: int = REGISTER_BITS,
             timing: Optional[str] = None, profile: Any = None,
             unpreemptible: frozenset[str] = frozenset()) -> ModuleCode:
    """Generate the Python module for a checked program (see Generator for `timing`)."""
    return Generator(program, register_bits, timing, profile, unpreemptible).generate()
