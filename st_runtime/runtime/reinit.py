"""A restart of a loaded program: its variables initialised again as the program's
loading initialised them, except those the kind of restart keeps, in the very objects
they live in.

What each kind keeps, as CODESYS and TwinCAT document their resets (docs/tasks.md cites
them): a warm restart (a power cycle, "Reset warm") keeps RETAIN and PERSISTENT
variables, a cold one ("Reset cold") only PERSISTENT ones, an origin reset ("Reset
origin": the retain memory lost) none. A RETAIN or PERSISTENT variable declared inside an
FB is kept in every instance of the FB, wherever the instance lies; an FB instance
declared RETAIN is kept whole. TwinCAT's `{attribute 'TcRetain'}` makes a variable
RETAIN, and `{attribute 'TcInitOnReset'}` on a PERSISTENT one lets a cold restart
initialise it.

How. Fresh objects are made of the globals' and of each program instance's class (the
code the loading ran: initial values, FB_init); then the live objects take the fresh
values of every variable that is not kept, member by member down through FB instances,
structs and arrays, so that every object keeps its identity (the trace, the I/O
bindings, VAR_CONFIG's addresses inside FB instances and the pointers the program holds
still reach it). A reference the initialisation itself sets (an interface, a pointer to
an FB instance, a REFERENCE TO) that names a fresh object is turned to the live object
it stands for. Then VAR_CONFIG's initial values and the instance paths are written again,
and the %Q and %M areas of the image start from zero with the located variables' initial
values, as at loading.

Owns: which declarations are RETAIN or PERSISTENT, and the re-initialisation. It must
not step the plant or touch the scheduler (the machine restarts the tasks).
"""

from __future__ import annotations

from typing import Any, Iterable

from ..compiler.code import py_name
from ..compiler.facts import walk
from ..compiler.prelude import rt__AttrRef, rt__ItemRef
from ..frontend import ast as A
from ..semantics import types as T
from ..semantics.layout import instance_variables
from .instance_paths import write_instance_paths
from .memory import Pointer
from .tasks import apply_var_config

KEPT: dict[str, frozenset[str]] = {
    "warm": frozenset({"RETAIN", "PERSISTENT"}),
    "cold": frozenset({"PERSISTENT"}),
    "origin": frozenset(),
}
"""What each kind of restart keeps."""

_MISSING = object()
_SLOTS: dict[type, frozenset[str]] = {}


def remanence(units: Iterable[A.Node]) -> dict[int, str]:
    """'RETAIN' or 'PERSISTENT' by id of each VarDecl so declared (a VAR RETAIN block or
    TwinCAT's TcRetain pragma; a PERSISTENT block, or with TcInitOnReset, RETAIN)."""
    kinds: dict[int, str] = {}
    for node in walk(tuple(units)):
        if not isinstance(node, A.VarBlock) or "NON_RETAIN" in node.qualifiers:
            continue
        for decl in node.decls:
            pragmas = " ".join(p.replace('"', "'").lower() for p in decl.pragmas)
            if "PERSISTENT" in node.qualifiers:
                kinds[id(decl)] = "RETAIN" if "'tcinitonreset'" in pragmas else "PERSISTENT"
            elif "RETAIN" in node.qualifiers or "'tcretain'" in pragmas:
                kinds[id(decl)] = "RETAIN"
    return kinds


class Restarter:
    """The restarts of one loaded `program` (a runtime.program.Program)."""

    def __init__(self, program: Any):
        self.program = program
        self.kinds = remanence(program.checked.units)

    def restart(self, kind: str) -> None:
        """Initialise every variable `kind` ('warm', 'cold', 'origin') does not keep, as
        the loading did (see the module docstring). KeyError for another kind."""
        program = self.program
        keep = KEPT[kind]
        # In the order of the loading: the globals first (the programs' FB_init may
        # read them), then the statics, then the program instances.
        globals_reset = _Reset(self.kinds, keep)
        live_globals = program.globals_obj
        globals_reset.variables(live_globals, type(live_globals)(),
                                program.checked.scope.globals.values())
        globals_reset.apply()
        statics = program.namespace.get("STATIC__")
        if statics is not None:
            fresh = type(statics)()
            for slot in _slots(type(statics)):
                _copy_slot(statics, fresh, slot)
        programs_reset = _Reset(self.kinds, keep)
        seen: set[int] = set()
        for pou, live in self._program_objects():
            if id(live) not in seen:
                seen.add(id(live))
                fresh = program.new_instance(pou.name)
                programs_reset.variables(live, fresh, instance_variables(pou))
        programs_reset.apply()
        kept = globals_reset.kept + programs_reset.kept
        apply_var_config(program)           # its initial values (its bindings stay)
        for holder, slot, value in kept:    # ... which do not reach a kept variable
            setattr(holder, slot, value)
        write_instance_paths(program)
        self._image_from_zero()

    def _program_objects(self) -> list[tuple[Any, Any]]:
        """(PROGRAM symbol, live object) of every program instance, those no task runs
        included."""
        program = self.program
        found = list(program.instances.values())
        pous = program.checked.scope.pous
        found += [(pous[name], live) for name, live in program.programs.items()
                  if name in pous]
        return found

    def _image_from_zero(self) -> None:
        """The task side's %Q and the %M area zeroed, then the located %Q and %M
        variables' values stored there, in the order of their bindings (what a loaded
        program's first scan stores)."""
        program = self.program
        image = program.image
        for area in ("Q", "M"):
            zero_area(image, area)
        bindings = [b for name in program.instances for b in program.bindings_of(name)]
        for binding in bindings + program.global_bindings():
            if binding.slot.area in "QM":
                image.write_typed(binding.location, binding.type_name,
                                  getattr(binding.instance, binding.attribute))


class _Reset:
    """One re-initialisation walk: the live objects paired with fresh ones of the same
    type, the assignments it will make (`apply`), the kept variables it passed."""

    def __init__(self, kinds: dict[int, str], keep: frozenset[str]):
        self.kinds, self.keep = kinds, keep
        self.fresh_to_live: dict[int, Any] = {}
        self.fresh: list[Any] = []       # holds the fresh objects while ids stand for them
        self.assignments: list[tuple[Any, Any, Any, bool]] = []  # holder, key, value, ref
        self.kept: list[tuple[Any, str, Any]] = []

    def variables(self, live: Any, fresh: Any, variables: Iterable[Any]) -> None:
        """Pair the variables (VarSymbols) of object `live` with those of `fresh`; the
        object's other attributes (an FB's hidden state) take the fresh values."""
        slots = _slots(type(live))
        handled = set()
        for v in variables:
            slot = py_name(v.name)
            if slot not in slots:
                continue
            handled.add(slot)
            if v.decl is not None and self.kinds.get(id(v.decl)) in self.keep:
                self.kept.append((live, slot, getattr(live, slot, None)))
                continue
            self.member(live, fresh, slot, v.type, v.section == "VAR_IN_OUT")
        for slot in slots - handled:
            self.assign(live, slot, _get(fresh, slot), False)
        self.paired(live, fresh)

    def member(self, live: Any, fresh: Any, key: Any, t: T.Type, reference: bool) -> None:
        """Pair the value at `key` (an attribute name or a list index) of a variable of
        type `t`: an aggregate member by member, anything else as a whole."""
        old, new = _get(live, key), _get(fresh, key)
        s = T.strip(t)
        if not reference and old is not None and type(old) is type(new):
            if isinstance(s, T.PouInstanceType) and s.pou.kind == "FUNCTION_BLOCK":
                self.variables(old, new, instance_variables(s.pou))
                return
            if isinstance(s, T.StructType):
                self.struct(old, new, s)
                return
            if isinstance(s, T.ArrayType) and isinstance(old, list) and len(old) == len(new):
                self.array(old, new, s.element, len(s.dims))
                return
        self.assign(live, key, new, reference or _refers(s))

    def struct(self, live: Any, fresh: Any, s: T.StructType) -> None:
        """A STRUCT member by member (base members first); a UNION's bytes at once."""
        if hasattr(live, "mem__"):
            live.mem__[:] = fresh.mem__
            self.paired(live, fresh)
            return
        handled = set()
        for part in reversed(T.struct_chain(s)):
            for m in part.members.values():
                slot = py_name(m.name)
                handled.add(slot)
                self.member(live, fresh, slot, m.type, False)
        for slot in _slots(type(live)) - handled:
            self.assign(live, slot, _get(fresh, slot), False)
        self.paired(live, fresh)

    def array(self, live: list, fresh: list, element: T.Type, depth: int) -> None:
        """An array (nested lists, one per dimension) element by element where the
        elements are aggregates or references, else all its elements at once."""
        self.paired(live, fresh)
        if depth > 1:
            for old, new in zip(live, fresh):
                self.array(old, new, element, depth - 1)
            return
        s = T.strip(element)
        if _refers(s) or isinstance(s, (T.StructType, T.ArrayType)) or \
                (isinstance(s, T.PouInstanceType) and s.pou.kind == "FUNCTION_BLOCK"):
            for index in range(len(live)):
                self.member(live, fresh, index, element, False)
        else:
            self.assign(live, slice(None), list(fresh), False)

    def paired(self, live: Any, fresh: Any) -> None:
        """`fresh` stands for `live` from now on."""
        self.fresh_to_live[id(fresh)] = live
        self.fresh.append(fresh)

    def assign(self, holder: Any, key: Any, value: Any, reference: bool) -> None:
        """Store `value` at `key` of `holder` when the walk is done."""
        if value is not _MISSING:
            self.assignments.append((holder, key, value, reference))

    def apply(self) -> None:
        """Make the assignments, references to fresh objects turned to the live ones."""
        for holder, key, value, reference in self.assignments:
            if reference and value is not None:
                value = self._live(value, _get(holder, key))
            _set(holder, key, value)

    def _live(self, value: Any, current: Any) -> Any:
        """The reference `value` (fresh) as it reaches the live objects. A pointer into a
        fresh object's bytes (an ADR the initialisation took) keeps the `current` one:
        the variable it points to is the same live one."""
        mapped = self.fresh_to_live
        found = mapped.get(id(value))
        if found is not None:
            return found
        if isinstance(value, rt__AttrRef) and id(value.obj) in mapped:
            return rt__AttrRef(mapped[id(value.obj)], value.attr)
        if isinstance(value, rt__ItemRef) and id(value.seq) in mapped:
            return rt__ItemRef(mapped[id(value.seq)], value.index)
        if isinstance(value, Pointer) and value.region is not None:
            holder = value.region.holder
            inner = getattr(holder, "obj", getattr(holder, "seq", None))
            if inner is not None and id(inner) in mapped:
                return current
        return value


def _refers(s: T.Type) -> bool:
    """Whether values of (stripped) type `s` are references to other objects: pointers,
    references, interfaces."""
    return isinstance(s, T.PointerType) or \
        (isinstance(s, T.PouInstanceType) and s.pou.kind == "INTERFACE")


def _slots(cls: type) -> frozenset[str]:
    """Every `__slots__` name of a generated class and of its bases."""
    found = _SLOTS.get(cls)
    if found is None:
        names: set[str] = set()
        for base in cls.__mro__:
            slots = base.__dict__.get("__slots__", ())
            names.update((slots,) if isinstance(slots, str) else slots)
        found = _SLOTS[cls] = frozenset(names - {"__weakref__", "__dict__"})
    return found


def _get(holder: Any, key: Any) -> Any:
    if isinstance(key, (int, slice)):
        return holder[key]
    return getattr(holder, key, _MISSING)


def _set(holder: Any, key: Any, value: Any) -> None:
    if isinstance(key, (int, slice)):
        holder[key] = value
    else:
        setattr(holder, key, value)


def _copy_slot(live: Any, fresh: Any, slot: str) -> None:
    value = getattr(fresh, slot, _MISSING)
    if value is not _MISSING:
        setattr(live, slot, value)


def zero_area(side: Any, area: str) -> None:
    """Every byte of `area` ('I', 'Q', 'M') of one side of the image zero (%M has one
    copy for both sides)."""
    size = side.area_bytes(area)
    whole = size - size % 8
    for offset in range(0, whole, 8):
        side.write(area, "L", offset, 0)
    for offset in range(whole, size):
        side.write(area, "B", offset, 0)
