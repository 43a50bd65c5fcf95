"""What generated modules import: run-time helpers, all named with a double underscore.

Generated code calls these for the operations Python does not do the IEC way (wrapping,
truncating division, single precision), for checks that raise located faults, and for
references. Builtins are re-exported as `b__<name>` so an ST variable called `max` or
`len` cannot shadow them.
"""

from __future__ import annotations

import builtins as _builtins
import math as _math
from typing import Any

from ..frontend import literals as _literals
from ..runtime import heap as _heap
from ..runtime import image_memory as _image_memory
from ..runtime import memory as _memory
from ..runtime import union as _union
from ..runtime import values as _values
from ..runtime.image import value_codec as _value_codec
from ..runtime.faults import PlcFault, StubFault
from .stdlib import functions as SF  # noqa: F401  (used by generated code)
from .stdlib.function_blocks import STANDARD_FBS  # noqa: F401

b__abs = _builtins.abs
b__max = _builtins.max
b__min = _builtins.min
b__float = _builtins.float
b__len = _builtins.len
b__isinstance = _builtins.isinstance
b__type = _builtins.type
b__object = _builtins.object

rt__inf = _math.inf          # the constants a REAL literal or fold beyond the range gives
rt__nan = _math.nan
rt__to_real = _values.to_real
rt__idiv = _values.idiv
rt__imod = _values.imod
rt__real_to_int = _values.real_to_int
rt__truncate = _values.truncate
rt__int_to_real = _values.int_to_real
rt__StubFault = StubFault                  # the body of a library stub: see stubs.py
rt__st_quoted = _literals.string_literal   # a string value as ST, for test reports
rt__Union = _union.UnionValue
rt__union_scalar = _union.scalar_member
rt__union_array = _union.array_member
rt__value_codec = _value_codec
rt__string_codec = _union.StringCodec
# The byte-level memory of pointers (runtime/memory.py): only code taking an address uses it.
rt__shape = _memory.shape_of
rt__BYTE = _memory.BYTE
rt__address = _memory.address
rt__pointer_at = _memory.pointer_at
rt__ptr_add = _memory.add
rt__ptr_difference = _memory.difference
rt__memcpy = _memory.memcpy
rt__memset = _memory.memset
rt__memcmp = _memory.memcmp
rt__new = _heap.allocate
rt__new_instance = _heap.new_instance
rt__delete = _heap.delete
rt__register_class = _memory.register_class     # an FB class's instance bytes
rt__named_instance = _memory.named_instance     # ADR of an FB instance variable
rt__instance_at = _memory.instance_at           # an address as a POINTER TO an FB
rt__instance_pointer = _memory.instance_pointer  # an FB's address as bytes
rt__image_pointer = _image_memory.located_pointer  # ADR of a located variable

for _bits in (8, 16, 32, 64):
    globals()[f"rt__wrap_s{_bits}"] = _values.wrap_signed(_bits)
    globals()[f"rt__wrap_u{_bits}"] = _values.wrap_unsigned(_bits)


def rt__st_hex(value: int) -> str:
    """A bit string value as an ST literal, for test reports."""
    return f"16#{value:X}"


class rt__Return(Exception):
    """Raised by RETURN inside a loop of a FUNCTION or METHOD body."""


class SiteFault(PlcFault):
    """A fault raised at a numbered check site of the generated code. The message may
    hold `{what}`, which the runtime replaces by the site's description (e.g. the array
    and its bounds) when it resolves the site to its ST location."""

    def __init__(self, site: int, message: str):
        super().__init__(message)
        self.site = site


def rt__out_of_range(index: int, site: int) -> int:
    """Raise the fault for an array index outside its bounds."""
    raise SiteFault(site, f"array index {index} is out of range for {{what}}")


def rt__out_of_bounds(index: int, low: int, high: int, site: int) -> int:
    """Raise the fault for an index outside a `*` dimension, whose bounds the caller gave."""
    raise SiteFault(site, f"array index {index} is out of range for {{what}} ({low}..{high})")


def rt__index(index: int, low: int, high: int, site: int) -> int:
    """The list position of a checked array index."""
    if low <= index <= high:
        return index - low
    raise SiteFault(site, f"array index {index} is out of range for {{what}}")


def rt__string_byte(text: str, index: int, length: int, site: int) -> int:
    """`s[index]` of a STRING(length) or WSTRING(length): the code of the character there,
    0 at and after its end (the terminator and the unused rest of its buffer)."""
    if not 0 <= index <= length:
        raise SiteFault(site, f"index {index} is outside 0..{length} of {{what}}")
    return ord(text[index]) if index < len(text) else 0


def rt__string_with_byte(text: str, index: int, code: int, length: int, site: int) -> str:
    """The string after `s[index] := code`: the character there replaced, the string ended
    there by 0, made one longer by a character written at its end. stplc keeps a string's
    characters, not the bytes of its buffer after the end, so a character written further
    out is a fault that says so."""
    if not 0 <= index <= length:
        raise SiteFault(site, f"index {index} is outside 0..{length} of {{what}}")
    if index < len(text):
        return text[:index] if code == 0 else text[:index] + chr(code) + text[index + 1:]
    if code == 0:
        return text
    if index == len(text) and index < length:
        return text + chr(code)
    raise SiteFault(site, f"character {code} written at {index}, after the end ({len(text)}) "
                          "of {what}: stplc keeps no characters beyond a string's end; write "
                          "the ones before it first")


def rt__subrange(value: int, low: int, high: int, site: int) -> int:
    """A value stored into a subrange variable, checked."""
    if low <= value <= high:
        return value
    raise SiteFault(site, f"value {value} outside the subrange {low}..{high}")


def rt__nonnull(ref: Any, site: int) -> Any:
    """A pointer or reference that is about to be dereferenced, checked."""
    if ref is None:
        raise SiteFault(site, "null pointer dereference")
    return ref


def rt__mux_negative(k: int, site: int) -> Any:
    """Raise the fault for a negative MUX selector (one beyond the inputs selects the last)."""
    raise SiteFault(site, f"MUX selector {k} is negative")


def rt__fdiv(a: float, b: float) -> float:
    """REAL division: IEEE (x/0 = ±inf, 0/0 = NaN), as the PLC's FPU does."""
    try:
        return a / b
    except ZeroDivisionError:
        if a == 0 or a != a:
            return _math.nan
        return _math.copysign(_math.inf, a) * _math.copysign(1.0, b)


def rt__expt(a: float, b: float) -> float:
    """`a ** b` (EXPT) with IEEE results instead of exceptions."""
    return SF.expt(a, b)


def rt__shift_op(kind: str, width: int, signed: bool):
    """SHL/SHR/ROL/ROR for one bit width (bit strings are unsigned). SHR of a signed
    integer is an arithmetic shift, filling with its sign bit, as CODESYS documents it
    (SHR(INT#-16, 2) is -4); the others shift the bit pattern of the operand's width. A
    negative count is read as the PLC reads its bits, unsigned: far beyond the width, so
    SHL and SHR give 0 (a signed SHR its sign), and ROL and ROR rotate by it MOD the
    width (ROR(w, -1) is ROL(w, 1))."""
    mask = (1 << width) - 1
    if signed and kind == "SHR":
        return lambda v, n: v >> n if 0 <= n < width else (-1 if v < 0 else 0)

    def shl(v: int, n: int) -> int:
        return ((v & mask) << n) & mask if 0 <= n < width else 0

    def shr(v: int, n: int) -> int:
        return (v & mask) >> n if 0 <= n < width else 0

    def rol(v: int, n: int) -> int:
        n %= width
        v &= mask
        return ((v << n) | (v >> (width - n))) & mask

    def ror(v: int, n: int) -> int:
        n %= width
        v &= mask
        return ((v >> n) | (v << (width - n))) & mask

    fn = {"SHL": shl, "SHR": shr, "ROL": rol, "ROR": ror}[kind]
    if signed:
        wrap = _values.wrap_signed(width)
        return lambda v, n: wrap(fn(v, n))
    return fn


class rt__AttrRef:
    """A pointer to a scalar attribute of an object (a variable of an instance)."""

    __slots__ = ("obj", "attr")

    def __init__(self, obj: Any, attr: str):
        self.obj = obj
        self.attr = attr

    def get(self) -> Any:
        """The value pointed to."""
        return getattr(self.obj, self.attr)

    def set(self, value: Any) -> None:
        """Store through the pointer."""
        setattr(self.obj, self.attr, value)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, rt__AttrRef) and other.obj is self.obj and other.attr == self.attr

    def __hash__(self) -> int:
        return hash((id(self.obj), self.attr))


class rt__ItemRef:
    """A pointer to an element of an array."""

    __slots__ = ("seq", "index")

    def __init__(self, seq: list, index: int):
        self.seq = seq
        self.index = index

    def get(self) -> Any:
        """The value pointed to."""
        return self.seq[self.index]

    def set(self, value: Any) -> None:
        """Store through the pointer."""
        self.seq[self.index] = value

    def __eq__(self, other: object) -> bool:
        return isinstance(other, rt__ItemRef) and other.seq is self.seq and other.index == self.index

    def __hash__(self) -> int:
        return hash((id(self.seq), self.index))


class rt__View:
    """A pointer to a variable of one elementary type seen as a pointer to another of the
    same size: a read is the variable's bytes (little-endian, as the I/O image and the
    PLC hold them) read as the other type; a store writes the other type's bytes."""

    __slots__ = ("ref", "stored", "seen")

    def __init__(self, ref: Any, stored: str, seen: str):
        self.ref = ref
        self.stored = _value_codec(stored)
        self.seen = _value_codec(seen)

    def get(self) -> Any:
        """The variable's bytes as the type pointed to."""
        data = bytearray(self.stored.nbytes)
        self.stored.store(data, 0, self.ref.get(), self.stored.label)
        return self.seen.load(data, 0)

    def set(self, value: Any) -> None:
        """Store `value`'s bytes in the variable."""
        data = bytearray(self.seen.nbytes)
        self.seen.store(data, 0, value, self.seen.label)
        self.ref.set(self.stored.load(data, 0))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, rt__View) and other.ref == self.ref and \
            other.seen is self.seen

    def __hash__(self) -> int:
        return hash((self.ref, id(self.seen)))


def rt__view(ref: Any, stored: str, seen: str) -> Any:
    """`ref` (None: the null pointer) seen as a pointer to a `seen`."""
    if isinstance(ref, _memory.Pointer):
        return ref.moved(0, _memory.shape_of(("E", seen)))
    return None if ref is None else rt__View(ref, stored, seen)


def rt__region_pointer(holder: Any, shape: Any, name: str) -> Any:
    """ADR of a variable: a pointer to the first byte of its region."""
    return _memory.Pointer(_memory.region(holder, shape, name), 0, shape)


def rt__moved(pointer: Any, delta: int, shape: Any) -> Any:
    """ADR of an element or member: `delta` bytes into the variable's region."""
    return pointer.moved(delta, shape) if isinstance(pointer, _memory.Pointer) else pointer


def rt__retarget(pointer: Any, shape: Any) -> Any:
    """A pointer stored in a pointer to another type: the same address, read as that
    type."""
    return pointer.moved(0, shape) if isinstance(pointer, _memory.Pointer) else pointer


def rt__live(pointer: Any) -> Any:
    """The array or struct a pointer points at (a pointer to an FB instance is the
    instance)."""
    return pointer.live() if isinstance(pointer, _memory.Pointer) else pointer


class rt__Fixed:
    """The holder of an array or struct that is its own reference (a local one, or what
    a VAR_IN_OUT or REFERENCE TO reaches): get() is the object."""

    __slots__ = ("obj",)

    def __init__(self, obj: Any):
        self.obj = obj

    def get(self) -> Any:
        """The object."""
        return self.obj

    def __eq__(self, other: object) -> bool:
        return isinstance(other, rt__Fixed) and other.obj is self.obj

    def __hash__(self) -> int:
        return id(self.obj)


# A local variable of a FUNCTION or METHOD whose address is taken (ADR, REF, a
# VAR_IN_OUT argument) lives in a cell, so that a reference can reach it.
rt__Cell = _memory.Cell


def rt__assign_into(target: Any, value: Any) -> None:
    """Whole assignment to a struct, array or FB reached through a pointer or VAR_IN_OUT:
    copy in place, so every reference to the target sees the new value."""
    if isinstance(target, (list, _memory.Window)):
        target[:] = value
    elif isinstance(target, _union.IN_PLACE):
        target.assign__(value)   # a union's bytes, which views of its arrays share
    else:
        for cls in type(target).__mro__:
            for name in getattr(cls, "__slots__", ()):
                setattr(target, name, getattr(value, name))


def rt__copy_slots(source: Any, target: Any, cls: type) -> None:
    """Copy the (scalar) slots that `cls` and its bases define from `source` to `target`:
    the state of a standard FB that a user FB extends."""
    for klass in cls.__mro__:
        for name in klass.__dict__.get("__slots__", ()):
            setattr(target, name, getattr(source, name))


def rt__init(obj: Any, **fields: Any) -> Any:
    """`obj` with some fields set (structured initial values)."""
    for name, value in fields.items():
        setattr(obj, name, value)
    return obj
