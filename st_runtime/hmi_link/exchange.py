"""The data exchange between the scans and the HMI servers (see the package docstring).

`Exchange.attach(program)` wraps every task's scan: before it, the writes the servers
queued are applied (to program variables, and to the output and memory areas of the
image); after it, the variables and the image are published as one consistent copy.
The servers only ever touch the copy and the queue, under a lock, from their thread.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable, Optional

from ..semantics import types as T


class WriteRefused(Exception):
    """A write the exchange does not accept; `status` names the OPC UA status code
    (BadNotWritable, BadTypeMismatch, BadOutOfRange)."""

    def __init__(self, status: str, message: str):
        super().__init__(message)
        self.status = status


@dataclass
class Variable:
    """One program variable the HMI can see: its name (`GLOBALS.hmiTension`), ST type,
    unit, whether the HMI may write it, how to read and write it, and the (min, max) the
    plant declares for a plant signal (either None where unbounded)."""

    name: str
    type: T.Type
    unit: str
    writable: bool
    read: Callable[[], Any]
    write: Callable[[Any], None]
    range: Optional[tuple[Optional[float], Optional[float]]] = None

    def check(self, value: Any) -> Any:
        """`value` as the variable takes it; WriteRefused if it cannot."""
        if not self.writable:
            raise WriteRefused("BadNotWritable", f"{self.name} is read-only (the project's "
                               "[hmi] writable does not list it)")
        return convert(self.type, value, self.name)


def convert(var_type: T.Type, value: Any, name: str) -> Any:
    """A value from the HMI as a variable of `var_type` holds it, or WriteRefused."""
    s = T.strip(var_type)
    if isinstance(s, T.EnumType):
        values = {v for _, v in s.values.values()}
        if isinstance(value, bool) or not isinstance(value, int):
            raise WriteRefused("BadTypeMismatch", f"{name} takes an integer enum value")
        if value not in values:
            raise WriteRefused("BadOutOfRange", f"{value} is not a value of {s.name}")
        return value
    if isinstance(s, T.StringType):
        if not isinstance(value, str):
            raise WriteRefused("BadTypeMismatch", f"{name} is a string")
        return value
    if not isinstance(s, T.Elementary):
        raise WriteRefused("BadTypeMismatch", f"{name}: only elementary variables are writable")
    if s.category == "bool":
        if not isinstance(value, bool):
            raise WriteRefused("BadTypeMismatch", f"{name} is BOOL")
        return value
    if s.category == "real":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise WriteRefused("BadTypeMismatch", f"{name} is {s.name}")
        value = float(value)
        if not math.isfinite(value):
            raise WriteRefused("BadOutOfRange", f"{name}: {value} is not a finite number")
        if s.name == "REAL":
            from ..runtime.values import to_real

            value = to_real(value)
            if math.isinf(value):
                raise WriteRefused("BadOutOfRange", f"{name}: the value overflows REAL")
        return value
    if s.is_integral:
        if isinstance(value, bool) or not isinstance(value, int):
            raise WriteRefused("BadTypeMismatch", f"{name} is {s.name}")
        low, high = s.range
        if not low <= value <= high:
            raise WriteRefused("BadOutOfRange", f"{name}: {value} is outside {s.name} "
                               f"({low}..{high})")
        return value
    raise WriteRefused("BadTypeMismatch", f"{name}: {s.name} is not writable from the HMI")


@dataclass
class _ImageWrite:
    area: str           # 'Q' or 'M'
    offset: int         # byte
    bit: Optional[int]  # a bit of that byte, or None for a 16-bit word
    value: int


@dataclass
class LinkStats:
    """What the link costs: the scans' time applying writes and publishing (host), and
    the servers' own threads."""

    publishes: int = 0
    busy_ns: int = 0
    writes_applied: int = 0
    writes_refused: int = 0
    server_cpu_ns: int = 0     # the servers' threads, filled in when they stop


class Exchange:
    """Values of the last completed scan for the servers, writes for the next scan."""

    def __init__(self, variables: list[Variable]):
        self.variables = {v.name: v for v in variables}
        self.lock = threading.Lock()
        self.values: dict[str, Any] = {}
        self.image: dict[str, bytes] = {}
        self._pending: list[tuple[Variable, Any]] = []
        self.forced: dict[str, Any] = {}      # name -> value, held at every scan start
        self._io_forced: dict[str, Any] = {}  # address -> value, forced in the image
        self._pending_image: list[_ImageWrite] = []
        self.stats = LinkStats()
        self._program: Any = None

    # ------------------------------------------------------------ the scan side

    def attach(self, program: Any) -> None:
        """Wrap every task's scan of `program` (call before running it)."""
        self._program = program
        for task in program.task_model().tasks:
            task.scan = self._wrapped(task.scan)
        self.publish()

    def _wrapped(self, scan: Callable[[], None]) -> Callable[[], None]:
        def exchanged_scan() -> None:
            if self._pending or self._pending_image or self.forced:
                self.apply()
            scan()
            if self.forced:                 # held at the end of the scan too, as CODESYS
                self._hold_forces()         # forces do, so every reader sees the force
            self.publish()

        return exchanged_scan

    def apply(self) -> None:
        """Apply the queued writes (at a scan start)."""
        started = time.perf_counter_ns()
        with self.lock:
            pending, self._pending = self._pending, []
            image, self._pending_image = self._pending_image, []
        for variable, value in pending:
            variable.write(value)
        self._hold_forces()                 # a force wins over the HMI's write
        if image and self._program is not None:
            task_side = self._program.image
            for w in image:
                data = task_side._areas[w.area].data
                if w.bit is None:
                    data[w.offset:w.offset + 2] = (w.value & 0xFFFF).to_bytes(2, "little")
                else:
                    mask = 1 << w.bit
                    data[w.offset] = data[w.offset] | mask if w.value else data[w.offset] & ~mask
        self.stats.writes_applied += len(pending) + len(image)
        self.stats.busy_ns += time.perf_counter_ns() - started

    def _hold_forces(self) -> None:
        with self.lock:
            forced = list(self.forced.items())
        for name, value in forced:
            self.variables[name].write(value)

    def publish(self) -> None:
        """Copy the variables and the field side of the image (after a scan)."""
        started = time.perf_counter_ns()
        values = {name: v.read() for name, v in self.variables.items()}
        image = {}
        if self._program is not None:
            field_side = self._program.image.field
            image = {area: bytes(field_side._areas[area].data) for area in "IQM"}
        with self.lock:
            self.values = values
            self.image = image
        self.stats.publishes += 1
        self.stats.busy_ns += time.perf_counter_ns() - started

    # ------------------------------------------------------------ the server side

    def read(self, name: str) -> Any:
        """The value of variable `name` after the last completed scan."""
        with self.lock:
            return self.values[name]

    def write(self, name: str, value: Any) -> None:
        """Queue a write of variable `name` for the next scan; WriteRefused if it is not
        acceptable (read-only, wrong type, out of range)."""
        variable = self.variables.get(name)
        try:
            if variable is None:
                raise WriteRefused("BadNodeIdUnknown", f"no HMI variable {name}")
            checked = variable.check(value)
        except WriteRefused:
            self.count_refused()
            raise
        with self.lock:
            self._pending.append((variable, checked))

    def count_refused(self, writes: int = 1) -> None:
        """Count writes refused, for the link's summary: the exchange counts those it
        refuses, a server those its protocol refuses before they reach the exchange
        (a wrong OPC UA variant type, a Modbus address outside the tables)."""
        with self.lock:
            self.stats.writes_refused += writes

    def force(self, name: str, value: Any) -> None:
        """Hold variable `name` at `value` from the next scan on, whatever the program or
        the HMI writes (a programming tool's force; read-only variables too). A name
        that is an address (`%IW0`, `%QX8.1`) forces that I/O point in the image: the
        program sees a forced input, the field a forced output."""
        variable = self.variables.get(name)
        if variable is None:
            raise WriteRefused("BadNodeIdUnknown", f"no HMI variable {name}")
        if variable.write is _read_only and not name.startswith("%"):
            raise WriteRefused("BadNotWritable", f"{name} is a plant signal, not a PLC variable")
        checked = convert(variable.type, value, name)
        with self.lock:
            if name.startswith("%"):
                self._program.image.force(name, checked, getattr(T.strip(variable.type), "name", None))
            else:
                self.forced[name] = checked
            self._io_forced[name] = checked if name.startswith("%") else None

    def unforce(self, name: str) -> None:
        """Release a force (the program, or the field, drives it again)."""
        with self.lock:
            if name.startswith("%") and name in self._io_forced:
                self._program.image.unforce(name)
            elif self.forced.pop(name, None) is None:
                raise WriteRefused("BadInvalidArgument", f"{name} is not forced")
            self._io_forced.pop(name, None)

    def forced_text(self) -> list[str]:
        """The forces in effect, `name = value`, for a monitor."""
        with self.lock:
            io = {name: value for name, value in self._io_forced.items() if value is not None}
            return [f"{name} = {value}" for name, value in sorted({**self.forced, **io}.items())]

    def image_bytes(self, area: str) -> bytes:
        """The published copy of image area 'I', 'Q' or 'M' (field side)."""
        with self.lock:
            return self.image.get(area, b"")

    def write_image(self, area: str, offset: int, bit: Optional[int], value: int) -> None:
        """Queue a write of a word (bit None) or a bit of the output or memory area."""
        if area not in "QM" or offset < 0 or len(self.image_bytes(area)) < offset + (1 if bit is not None else 2):
            self.count_refused()
            raise WriteRefused("BadOutOfRange", f"%{area} offset {offset} is outside the image")
        with self.lock:
            self._pending_image.append(_ImageWrite(area, offset, bit, value))


def hmi_variables(machine: Any, names: list[str], units: dict[str, str],
                  writable: list[str]) -> list[Variable]:
    """The exchange's variables for the names of a project's `[hmi]` table: anything the
    machine can record (program variables, plant signals, engineering values, raw I/O),
    read as the trace reads it, with the unit `units` gives or else the plant declares.
    Only program variables can be writable (ValueError)."""
    out = []
    for name, read in machine.columns(names):
        write: Callable[[Any], None] = _read_only     # plant signals: neither written nor forced
        if machine.is_program_variable(name):
            instance, _, path = name.partition(".")
            view = machine.program.instance(instance)
            write = lambda value, view=view, path=path: view.write(path, value)
        elif name in writable:
            raise ValueError(f"[hmi] writable: {name} is not a program variable; only "
                             "those can be written from the HMI")
        unit = units.get(name) or machine.signal_unit(name)   # else the plant's own
        out.append(Variable(name, machine.signal_type(name), unit, name in writable, read,
                            write, machine.signal_range(name)))
    return out


def _read_only(value: Any) -> None:
    raise WriteRefused("BadNotWritable", "read-only")


def io_variables(program: Any) -> list[Variable]:
    """The program's located I/O points as read-only variables named by their address
    (`%IW0`): an input as the program sees it (latched, forces included), an output as
    the field gets it."""
    seen: dict[str, Variable] = {}
    bindings = [b for name in program.instances for b in program.bindings_of(name)]
    for binding in bindings + program.global_bindings():
        text = binding.slot.text
        if text in seen:
            continue
        side = program.image.field if binding.slot.area == "Q" else program.image
        elementary = T.ELEMENTARY[binding.type_name]
        seen[text] = Variable(text, elementary, "", False,
                              lambda side=side, text=text, t=binding.type_name:
                              side.read_address(text, t),
                              _read_only)
    return list(seen.values())


def all_variables(program: Any) -> list[str]:
    """The names of every elementary variable of every program instance and the globals
    (for `--opcua-all`)."""
    names = []
    for instance, (pou, _) in list(program.instances.items()) + [("GLOBALS", (None, None))]:
        symbols = program.checked.scope.globals.values() if instance == "GLOBALS" \
            else pou.vars.values()
        for v in symbols:
            if getattr(v, "section", None) in ("VAR_TEMP", "VAR_EXTERNAL", "VAR_IN_OUT"):
                continue
            s = T.strip(v.type)
            if isinstance(s, (T.Elementary, T.EnumType, T.StringType)):
                names.append(f"{instance}.{v.name}")
    return names
