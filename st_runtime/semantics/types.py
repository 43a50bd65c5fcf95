"""ST types: elementary and derived, with the IEC 61131-3 implicit-conversion rules and
those of the CODESYS dialect (`dialect_conversion`, `dialect_common_type`).

The target (`Target`: x64, x86, arm32) is the address width the checker and the
compiler see inside `target_scope`; the address-wide names (XWORD, UXINT, XINT, PVOID)
look up the elementary type of that width.

Types are immutable values. Derived types (structs, enums, arrays, FBs) compare by
identity of their declaration, so two structs with the same members are still different
types, as in IEC. Elementary types are singletons looked up by name.
"""

from __future__ import annotations

from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field
from typing import Iterator, Optional, Protocol


class Type:
    """Base of all types; `name` is what diagnostics show."""

    __slots__ = ()
    name: str

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True, eq=False, slots=True)
class Elementary(Type):
    """An elementary type: category is one of bool, signed, unsigned, bits, real, time,
    date, tod, dt, string, char; bits is the storage width."""

    name: str
    category: str
    bits: int
    long: bool = False

    @property
    def is_integer(self) -> bool:
        """SINT…ULINT (not the bit strings)."""
        return self.category in ("signed", "unsigned")

    @property
    def is_numeric(self) -> bool:
        """ANY_NUM: integers and reals."""
        return self.category in ("signed", "unsigned", "real")

    @property
    def is_bits(self) -> bool:
        """ANY_BIT without BOOL: BYTE, WORD, DWORD, LWORD."""
        return self.category == "bits"

    @property
    def is_integral(self) -> bool:
        """Integers and bit strings: the types with bit access and bitwise operators."""
        return self.category in ("signed", "unsigned", "bits")

    @property
    def range(self) -> tuple[int, int]:
        """Smallest and largest value of an integer, bit string or BOOL."""
        if self.category == "signed":
            return -(1 << (self.bits - 1)), (1 << (self.bits - 1)) - 1
        return 0, (1 << self.bits) - 1


def _elementary() -> dict[str, Elementary]:
    table = [
        ("BOOL", "bool", 1), ("SINT", "signed", 8), ("INT", "signed", 16),
        ("DINT", "signed", 32), ("LINT", "signed", 64), ("USINT", "unsigned", 8),
        ("UINT", "unsigned", 16), ("UDINT", "unsigned", 32), ("ULINT", "unsigned", 64),
        ("BYTE", "bits", 8), ("WORD", "bits", 16), ("DWORD", "bits", 32), ("LWORD", "bits", 64),
        ("REAL", "real", 32), ("LREAL", "real", 64), ("TIME", "time", 32), ("LTIME", "time", 64),
        ("DATE", "date", 32), ("LDATE", "date", 64), ("TOD", "tod", 32), ("LTOD", "tod", 64),
        ("DT", "dt", 32), ("LDT", "dt", 64), ("CHAR", "char", 8), ("WCHAR", "char", 16),
    ]
    types = {n: Elementary(n, c, b, n.startswith("L") and c in ("time", "date", "tod", "dt"))
             for n, c, b in table}
    for alias, target in (("TIME_OF_DAY", "TOD"), ("DATE_AND_TIME", "DT"),
                          ("LTIME_OF_DAY", "LTOD"), ("LDATE_AND_TIME", "LDT"), ("BIT", "BOOL"),
                          # CODESYS's types of an address's width: 64 bits on a 64-bit
                          # target (a 32-bit one: _ElementaryTable).
                          ("__XWORD", "LWORD"), ("__UXINT", "ULINT"), ("__XINT", "LINT"),
                          # TwinCAT's names of them, and PVOID (a UXINT: Beckhoff, "Special
                          # data types XINT, UXINT, XWORD and PVOID").
                          ("XWORD", "LWORD"), ("UXINT", "ULINT"), ("XINT", "LINT"),
                          ("PVOID", "ULINT")):
        types[alias] = types[target]
    return types


# ---------------------------------------------------------------- targets


@dataclass(frozen=True)
class Target:
    """The PLC a program's memory is laid out for (`[project] target`): little-endian,
    with addresses of `pointer_bytes` bytes (pointers, references, interface
    references, an FB instance's table pointer; the width of __XWORD, __UXINT, __XINT,
    PVOID and of `p - q`), and `pack` the alignment of the elementary types larger than
    it (semantics/layout.py; docs/semantics.md, "Sizes and alignment"). `data_bytes` is
    the most one variable may occupy (E018): more than a PLC of the kind gives its
    application's data."""

    name: str
    pointer_bytes: int
    pack: int
    data_bytes: int = 1 << 30


# x64 is TwinCAT 3 / CODESYS on 64-bit; x86 and arm32 are the 32-bit targets, which
# TwinCAT 3 aligns to 8 bytes as well (Beckhoff, "Alignment").
TARGETS: dict[str, Target] = {t.name: t for t in (
    Target("x64", 8, 8), Target("x86", 4, 8, 256 << 20), Target("arm32", 4, 8, 256 << 20))}
DEFAULT_TARGET = TARGETS["x64"]
_current_target: ContextVar[Target] = ContextVar("stplc_target", default=DEFAULT_TARGET)


def current_target() -> Target:
    """The target the program being checked or compiled is laid out for (x64 outside
    `target_scope`)."""
    return _current_target.get()


def find_target(name: "str | Target | None") -> Target:
    """The target named `name` (x64 for None); ValueError naming the choices for an
    unknown name."""
    if isinstance(name, Target):
        return name
    if name is None:
        return DEFAULT_TARGET
    found = TARGETS.get(str(name).strip().lower())
    if found is None:
        raise ValueError(f"unknown target {name!r}: choose one of "
                         + ", ".join(repr(n) for n in TARGETS))
    return found


@contextmanager
def target_scope(name: "str | Target | None") -> Iterator[Target]:
    """Check and compile for target `name` inside the block (this thread or task only)."""
    token = _current_target.set(find_target(name))
    try:
        yield _current_target.get()
    finally:
        _current_target.reset(token)


# The types of an address's width (CODESYS; Beckhoff, "Special data types XINT, UXINT,
# XWORD and PVOID"): 64 bits on a 64-bit target, 32 on a 32-bit one.
_ADDRESS_WIDE = {"__XWORD": "DWORD", "__UXINT": "UDINT", "__XINT": "DINT", "XWORD": "DWORD",
                 "UXINT": "UDINT", "XINT": "DINT", "PVOID": "UDINT"}


class _ElementaryTable(dict):
    """The elementary types by name; the address-wide ones (`_ADDRESS_WIDE`) are those
    of the current target's width."""

    def __getitem__(self, key: str) -> Elementary:
        narrow = _ADDRESS_WIDE.get(key)
        if narrow is not None and _current_target.get().pointer_bytes == 4:
            key = narrow
        return dict.__getitem__(self, key)

    def get(self, key, default=None):
        """The type named `key` (as `[]` finds it), else `default`."""
        return self[key] if key in self else default


ELEMENTARY: dict[str, Elementary] = _ElementaryTable(_elementary())
BOOL = ELEMENTARY["BOOL"]
INT = ELEMENTARY["INT"]
DINT = ELEMENTARY["DINT"]
LINT = ELEMENTARY["LINT"]
UDINT = ELEMENTARY["UDINT"]
REAL = ELEMENTARY["REAL"]
LREAL = ELEMENTARY["LREAL"]
TIME = ELEMENTARY["TIME"]


@dataclass(frozen=True, eq=False, slots=True)
class StringType(Type):
    """STRING[n] or WSTRING[n]; length in characters (default 80, as in IEC/CODESYS)."""

    wide: bool
    length: int = 80

    @property
    def name(self) -> str:  # type: ignore[override]
        base = "WSTRING" if self.wide else "STRING"
        return base if self.length == 80 else f"{base}[{self.length}]"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, StringType) and other.wide == self.wide and other.length == self.length

    def __hash__(self) -> int:
        return hash((self.wide, self.length))


STRING = StringType(False)
WSTRING = StringType(True)


@dataclass(frozen=True, eq=False, slots=True)
class ArrayType(Type):
    """ARRAY[l1..h1, l2..h2] OF element; a dimension of None bounds is `*`."""

    dims: tuple[tuple[Optional[int], Optional[int]], ...]
    element: Type

    @property
    def name(self) -> str:  # type: ignore[override]
        dims = ", ".join("*" if lo is None else f"{lo}..{hi}" for lo, hi in self.dims)
        return f"ARRAY[{dims}] OF {self.element}"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, ArrayType) and other.dims == self.dims and other.element == self.element

    def __hash__(self) -> int:
        return hash((self.dims, self.element))


@dataclass(eq=False, slots=True)
class StructType(Type):
    """A STRUCT (or UNION); members in declaration order, keyed by upper-case name."""

    name: str
    members: dict[str, "Member"] = field(default_factory=dict)
    union: bool = False
    base: Optional["StructType"] = None
    pack: Optional[int] = None      # {attribute 'pack_mode' := 'N'}; None: the target's

    def member(self, name: str) -> Optional["Member"]:
        """The member called `name` (any case), searching base structs too."""
        found = self.members.get(name.upper())
        if found is None and self.base is not None:
            return self.base.member(name)
        return found


@dataclass(eq=False, slots=True)
class GenericInputType(StructType):
    """An input declared ANY or ANY_<type> (`constraint`, upper-case): inside its POU the
    struct __SYSTEM.AnyType (TypeClass, pValue, diSize; its members shared), and a call
    passes any argument of a type the generic admits (CODESYS's "Data Type: ANY")."""

    constraint: str = "ANY"


@dataclass(slots=True)
class Member:
    """A struct member, with its initial value (an AST initialiser) if declared, and the
    span of its declaration."""

    name: str
    type: Type
    init: object = None
    span: object = None


@dataclass(eq=False, slots=True)
class EnumType(Type):
    """An enumeration; values keyed by upper-case name → (spelling, integer value)."""

    name: str
    values: dict[str, tuple[str, int]] = field(default_factory=dict)
    base: Elementary = INT
    strict: bool = False    # {attribute 'strict'}: no implicit conversion to its base
    flags: bool = False     # {attribute 'flags'}: AND, OR, XOR and NOT without W003


@dataclass(frozen=True, eq=False, slots=True)
class SubrangeType(Type):
    """INT(0..100): the base type restricted to low..high."""

    base: Elementary
    low: int
    high: int

    @property
    def name(self) -> str:  # type: ignore[override]
        return f"{self.base.name}({self.low}..{self.high})"


@dataclass(frozen=True, eq=False, slots=True)
class PointerType(Type):
    """POINTER TO t, REF_TO t or REFERENCE TO t (kind 'POINTER', 'REF_TO', 'REFERENCE')."""

    kind: str
    target: Type

    @property
    def name(self) -> str:  # type: ignore[override]
        spelling = {"POINTER": "POINTER TO", "REF_TO": "REF_TO", "REFERENCE": "REFERENCE TO"}
        return f"{spelling[self.kind]} {self.target}"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PointerType) and other.kind == self.kind and other.target == self.target

    def __hash__(self) -> int:
        return hash((self.kind, self.target))


class Pou(Protocol):
    """What a type needs of the POU it is an instance of (`index.PouSymbol` is one): types
    do not depend on the symbol table, the symbol table depends on them."""

    name: str
    kind: str

    def derives_from(self, other: "Pou") -> bool:
        """True when an instance of this POU may stand where `other` is expected."""


@dataclass(frozen=True, eq=False, slots=True)
class PouInstanceType(Type):
    """The type of an FB instance (or of a PROGRAM, or an INTERFACE reference)."""

    pou: Pou

    @property
    def name(self) -> str:  # type: ignore[override]
        return self.pou.name

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PouInstanceType) and other.pou is self.pou

    def __hash__(self) -> int:
        return id(self.pou)


@dataclass(frozen=True, eq=False, slots=True)
class IntLiteralType(Type):
    """An integer literal without a type prefix: it takes the type its context needs,
    if its value fits (IEC ANY_INT literal)."""

    value: Optional[int]
    name: str = "integer literal"


@dataclass(frozen=True, eq=False, slots=True)
class RealLiteralType(Type):
    """A real literal without a type prefix (REAL or LREAL by context)."""

    name: str = "real literal"


@dataclass(frozen=True, eq=False, slots=True)
class ErrorType(Type):
    """The type of an expression that already has an error: accepted everywhere, so one
    mistake gives one diagnostic."""

    name: str = "<error>"


ERROR = ErrorType()
REAL_LITERAL = RealLiteralType()


@dataclass(frozen=True, eq=False, slots=True)
class VoidType(Type):
    """The result of a FUNCTION without return type, or of a statement-only call."""

    name: str = "VOID"


VOID = VoidType()


# ---------------------------------------------------------------- conversion rules

# IEC 61131-3 (3rd ed.) implicit type conversions, figure 11: the types each one widens to.
_WIDENS_TO: dict[str, tuple[str, ...]] = {
    "SINT": ("INT", "DINT", "LINT", "REAL", "LREAL"),
    "INT": ("DINT", "LINT", "REAL", "LREAL"),
    "DINT": ("LINT", "LREAL"),
    "USINT": ("UINT", "UDINT", "ULINT", "INT", "DINT", "LINT", "REAL", "LREAL"),
    "UINT": ("UDINT", "ULINT", "DINT", "LINT", "REAL", "LREAL"),
    "UDINT": ("ULINT", "LINT", "LREAL"),
    "REAL": ("LREAL",),
    "BOOL": ("BYTE", "WORD", "DWORD", "LWORD"),
    "BYTE": ("WORD", "DWORD", "LWORD"),
    "WORD": ("DWORD", "LWORD"),
    "DWORD": ("LWORD",),
    "TIME": ("LTIME",),
    "DATE": ("LDATE",),
    "TOD": ("LTOD",),
    "DT": ("LDT",),
    "CHAR": ("WCHAR",),
}


def strip(t: Type) -> Type:
    """A subrange stands for its base type in every conversion and operator rule."""
    return t.base if isinstance(t, SubrangeType) else t


def is_interface(t: Type) -> bool:
    """A variable of an INTERFACE type: a reference to an instance, or none (0)."""
    s = strip(t)
    return isinstance(s, PouInstanceType) and s.pou.kind == "INTERFACE"


def is_nullable(t: Type) -> bool:
    """A pointer (POINTER TO, REF_TO) or an interface: 0 is its null reference, which
    may be assigned to it and compared with it."""
    s = strip(t)
    return (isinstance(s, PointerType) and s.kind != "REFERENCE") or is_interface(s)


def reinterprets(source: Type, target: Type) -> bool:
    """Whether a pointer to a `source` may be seen as a pointer to a `target`: two
    different elementary types of the same size (not strings), whose bytes each reads
    as its own (a REAL's bits as a DWORD, as OSCAT's REAL_TO_DW does)."""
    s, t = strip(source), strip(target)
    return isinstance(s, Elementary) and isinstance(t, Elementary) and s is not t and \
        s.bits == t.bits and s.bits >= 8 and \
        not {s.category, t.category} & {"string", "char", "bool"}


def widens(source: Type, target: Type) -> bool:
    """True when IEC converts `source` to `target` implicitly (or they are the same)."""
    source, target = strip(source), strip(target)
    if source is target or source == target:
        return True
    if isinstance(source, Elementary) and isinstance(target, Elementary):
        return target.name in _WIDENS_TO.get(source.name, ())
    if isinstance(source, StringType) and isinstance(target, StringType):
        return source.wide == target.wide   # lengths differ: the store truncates, as IEC says
    if isinstance(source, PouInstanceType) and isinstance(target, PouInstanceType):
        return source.pou.derives_from(target.pou)
    return False


def codesys_accepts(source: Type, target: Type) -> bool:
    """Conversions CODESYS and TwinCAT make silently but IEC does not: between integers
    and bit strings of no lesser width, and integer to REAL/LREAL."""
    source, target = strip(source), strip(target)
    if not (isinstance(source, Elementary) and isinstance(target, Elementary)):
        return False
    if source.is_integral and target.is_integral:
        return source.category != target.category and source.bits <= target.bits \
            and "bits" in (source.category, target.category)
    return source.is_integer and target.category == "real"


# How the CODESYS dialect stores a value of one elementary type in another without a
# conversion function (`dialect_conversion`): silently, or with the warning CODESYS gives.
EXACT = "exact"         # every value arrives unchanged: no warning
SIGN_LOST = "sign"      # signed into unsigned (CODESYS C0195): a negative value wraps
SIGN_GAINED = "unsign"  # unsigned into a signed type no wider (C0196): large values wrap
INFO_LOST = "loss"      # narrower, or a REAL that cannot hold every value (C0197)

# Mantissa bits of REAL and LREAL: integers up to this magnitude convert exactly.
_MANTISSA = {32: 24, 64: 53}


def _magnitude(t: Elementary) -> int:
    """Bits of magnitude of an integer or bit string (the sign bit not counted)."""
    return t.bits - 1 if t.category == "signed" else t.bits


def dialect_conversion(source: Type, target: Type) -> Optional[str]:
    """How CODESYS and TwinCAT convert a `source` value stored in a `target` implicitly:
    EXACT, SIGN_LOST, SIGN_GAINED, INFO_LOST (they compile it with that warning), or
    None when they need a conversion function. Between integers and bit strings any way
    (the store wraps to the target), BOOL into any of them (0 or 1), integers and bit
    strings into REAL/LREAL (INFO_LOST where the mantissa is too short), LREAL into
    REAL and REAL/LREAL into integers (rounded, as REAL_TO_INT rounds)."""
    s, t = strip(source), strip(target)
    if widens(s, t):
        return EXACT
    if not (isinstance(s, Elementary) and isinstance(t, Elementary)):
        return None
    if s.category == "bool" and t.is_integral:
        return EXACT
    if s.is_integral and t.is_integral:
        lo, hi = s.range
        t_lo, t_hi = t.range
        if t_lo <= lo and hi <= t_hi:
            return EXACT
        if s.category == "signed" and t.category != "signed":
            return SIGN_LOST
        if s.category != "signed" and t.category == "signed":
            return SIGN_GAINED
        return INFO_LOST
    if s.is_integral and t.category == "real":
        return EXACT if _magnitude(s) <= _MANTISSA[t.bits] else INFO_LOST
    if s.category == "real" and (t.category == "real" or t.is_integral):
        return INFO_LOST      # LREAL into REAL, or a REAL rounded into an integer
    return None


def dialect_common_type(a: Type, b: Type) -> Optional[Type]:
    """The type CODESYS computes `a op b` in for two integers or bit strings that IEC
    gives no common type: the bigger of the two (a bit string counts as the unsigned
    integer of its width; of an integer and a bit string of one width, the integer);
    a signed with an unsigned type is the smallest signed type that holds both ranges
    (INT with UINT is DINT, DINT with DWORD is LINT), LINT at most."""
    a, b = strip(a), strip(b)
    if not (isinstance(a, Elementary) and isinstance(b, Elementary) and a.is_integral
            and b.is_integral):
        return None
    common = common_type(a, b)
    if common is not None:
        return common
    signed_a, signed_b = a.category == "signed", b.category == "signed"
    if signed_a == signed_b:
        if a.bits != b.bits:
            return a if a.bits > b.bits else b
        return a if a.category != "bits" else b
    signed, unsigned = (a, b) if signed_a else (b, a)
    if signed.bits > unsigned.bits:
        return signed
    for name in _INTEGER_LADDER:
        if ELEMENTARY[name].bits > unsigned.bits:
            return ELEMENTARY[name]
    return LINT


def fits(value: int, t: Type) -> bool:
    """True when the integer `value` lies within the range of type `t`."""
    t_stripped = strip(t)
    if isinstance(t, SubrangeType):
        return t.low <= value <= t.high
    if isinstance(t_stripped, Elementary) and (t_stripped.is_integral or t_stripped.category == "bool"):
        lo, hi = t_stripped.range
        return lo <= value <= hi
    return False


_INTEGER_LADDER = ("SINT", "INT", "DINT", "LINT")
_UNSIGNED_LADDER = ("USINT", "UINT", "UDINT", "ULINT")


def smallest_integer(value: int) -> Elementary:
    """The IEC type of an integer literal used where no context types it: DINT when it
    fits (as CODESYS), else LINT, else ULINT."""
    for name in ("DINT", "LINT", "ULINT"):
        if fits(value, ELEMENTARY[name]):
            return ELEMENTARY[name]
    return ELEMENTARY["ULINT"]


def common_type(a: Type, b: Type) -> Optional[Type]:
    """The type two operands are converted to for a binary operator, or None if IEC has
    none. Literals adapt to the other operand."""
    a, b = strip(a), strip(b)
    if isinstance(a, ErrorType) or isinstance(b, ErrorType):
        return ERROR
    if isinstance(a, IntLiteralType) and isinstance(b, IntLiteralType):
        return a
    if isinstance(a, IntLiteralType):
        a, b = b, a
    if isinstance(b, IntLiteralType):
        if isinstance(a, Elementary) and (a.is_integral or a.category == "real"):
            if b.value is None or fits(b.value, a) or a.category == "real":
                return a
            return _widest_for(a, b.value)
        if isinstance(a, RealLiteralType):
            return a
        return None
    if isinstance(a, RealLiteralType) and isinstance(b, RealLiteralType):
        return a
    if isinstance(a, RealLiteralType):
        a, b = b, a
    if isinstance(b, RealLiteralType):
        return a if isinstance(a, Elementary) and a.category == "real" else (
            REAL if isinstance(a, Elementary) and a.is_integer else None)
    if widens(a, b):
        return b
    if widens(b, a):
        return a
    if isinstance(a, Elementary) and isinstance(b, Elementary):
        # The smallest type both widen to (INT and UINT meet in DINT).
        for name in _WIDENS_TO.get(a.name, ()):
            if name in _WIDENS_TO.get(b.name, ()):
                return ELEMENTARY[name]
    return None


def _widest_for(t: Elementary, value: int) -> Elementary:
    ladder = _UNSIGNED_LADDER if t.category == "unsigned" and value >= 0 else _INTEGER_LADDER
    for name in ladder:
        if ELEMENTARY[name].bits >= t.bits and fits(value, ELEMENTARY[name]):
            return ELEMENTARY[name]
    return ELEMENTARY["LINT"]


def concrete(t: Type) -> Type:
    """A literal's type made concrete (untyped integers become DINT or wider, reals REAL)."""
    if isinstance(t, IntLiteralType):
        return smallest_integer(t.value) if t.value is not None else DINT
    if isinstance(t, RealLiteralType):
        return REAL
    return t


def struct_chain(t: StructType) -> list[StructType]:
    """`t` and the structs it extends, `t` first."""
    chain = []
    s: Optional[StructType] = t
    while s is not None:
        chain.append(s)
        s = s.base
    return chain


# The generic types an input may be declared with, and the elementary categories each
# admits (Beckhoff's "ANY and ANY_<type>" hierarchy); ANY admits every type.
_GENERIC_CATEGORIES: dict[str, frozenset] = {
    "ANY_ELEMENTARY": frozenset(("bool", "signed", "unsigned", "bits", "real", "time", "date",
                                 "tod", "dt", "char", "string")),
    "ANY_MAGNITUDE": frozenset(("signed", "unsigned", "real", "time")),
    "ANY_NUM": frozenset(("signed", "unsigned", "real")),
    "ANY_REAL": frozenset(("real",)),
    "ANY_INT": frozenset(("signed", "unsigned")),
    "ANY_SIGNED": frozenset(("signed",)),
    "ANY_UNSIGNED": frozenset(("unsigned",)),
    "ANY_DURATION": frozenset(("time",)),
    "ANY_BIT": frozenset(("bool", "bits")),
    "ANY_DATE": frozenset(("date", "tod", "dt")),
    "ANY_CHAR": frozenset(("char",)),
    "ANY_CHARS": frozenset(("char", "string")),
    "ANY_STRING": frozenset(("string",)),
}
GENERIC_INPUT_TYPES = frozenset(("ANY", *_GENERIC_CATEGORIES))


def generic_admits(constraint: str, t: Type) -> bool:
    """Whether an argument of type `t` may be given to an input declared `constraint`
    (ANY, ANY_NUM, ...): ANY takes any type, the others the elementary types of their
    family (an integer literal is also a bit string, a real literal a REAL)."""
    s = strip(t)
    if constraint == "ANY" or isinstance(s, ErrorType):
        return True
    allowed = _GENERIC_CATEGORIES.get(constraint, frozenset())
    if isinstance(s, IntLiteralType):
        return bool(allowed & {"signed", "unsigned", "bits"})
    if isinstance(s, RealLiteralType):
        return "real" in allowed
    if isinstance(s, StringType):
        return "string" in allowed
    return isinstance(s, Elementary) and s.category in allowed


def generic_input(constraint: str, any_type: Type) -> Type:
    """The type of an input declared `constraint` (ANY, ANY_NUM, ...): a struct with the
    members of `any_type`, __SYSTEM.AnyType."""
    if not isinstance(any_type, StructType):
        return ERROR
    return GenericInputType(constraint, any_type.members, constraint=constraint)


def misplaced_generic(t: Type, section: str, owner_kind: Optional[str]) -> Optional[str]:
    """Why a variable of type `t` in `section` of a POU of kind `owner_kind` may not be
    declared generic (ANY and ANY_<type> are for inputs of functions, FBs and methods
    only), or None."""
    if not isinstance(t, GenericInputType) or section == "VAR_INPUT" and \
            owner_kind in ("FUNCTION", "FUNCTION_BLOCK", "METHOD"):
        return None
    return f"the generic type {t.constraint} is only for a VAR_INPUT of a FUNCTION, " \
        "FUNCTION_BLOCK or METHOD"
