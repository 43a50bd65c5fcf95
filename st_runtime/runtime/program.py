"""A loaded, runnable ST program: the public Python API of the engine.

    from st_runtime import load
    prog = load(["counter.st"])            # parse, check, compile (raises LoadError)
    prog.scan()                            # one scan of every program instance
    prog.instance("Main").read("count")    # values in their run-time representation
    prog.instance("Main").write("limit", 10)

Without a CONFIGURATION every PROGRAM is instanced once under its own name; with one, the
instances it declares are created. All run in one cyclic task (tasks come with the PLC
runtime); the virtual clock starts at 0 and advances one interval per scan, so
the timers of scan k (1-based) see (k - 1) × interval.
"""

from __future__ import annotations

import hashlib
import operator
import signal
import sys
import threading
import time
import traceback
from collections import OrderedDict
from functools import lru_cache, partial
from pathlib import Path
from types import CodeType
from typing import Any, Callable, Iterable, Optional

from ..compiler.code import GENERATED_FILE
from ..compiler.codegen import CompileError, ModuleCode, generate, py_name
from ..diagnostics import error
from ..frontend.conditional import Defines
from ..libraries import is_library_source
from ..loader import LoadResult, load_program
from ..semantics.checker import CheckedProgram
from ..semantics import types as T
from ..semantics.index import PouSymbol, VarSymbol, is_direct_address
from . import clock as _clock
from .cost import PROFILES, CostProfile
from .dump import dump_instance, dump_value
from .values import to_real
from ..nesting import (deep_recursion, deepest, generated_code_limit, plc_call_stack,
                       too_deep_message)
from .fault_context import call_path
from .faults import PlcFault, StubFault, WatchdogFault
from .tcunit import TcUnitRun
from .image import Binding, ProcessImage, shared_across
from .image_memory import ImageMemory
from .instance_paths import write_instance_paths
from .scheduler import Scheduler
from .assertion_log import AssertionLog
from .tasks import (MAIN_TASK, TaskError, apply_var_config, build_tasks, located_type_name,
                    unpreemptible_pous)

DEFAULT_WATCHDOG_S = 1.0

# What generated code raises on a fault: its own PlcFaults, and the Python errors of an
# operation gone wrong (a division by zero, a runaway recursion, an engine bug).
_ST_FAULTS = (PlcFault, ArithmeticError, RecursionError, TypeError, AttributeError,
              IndexError, ValueError, KeyError)


class LoadError(Exception):
    """The program could not be loaded; `diagnostics` says why, `result` has the sources."""

    def __init__(self, result: LoadResult):
        super().__init__(f"{len(result.errors)} error(s)")
        self.result = result
        self.diagnostics = result.diagnostics


class VariableReader(partial):
    """`reader()` reads the variable at attribute path `path` of `holder`: a partial of
    the C attrgetter, so no Python frame per read (a trace reads every column at every
    sample); `combined` reads several of one holder in one call."""

    def __new__(cls, holder: Any, path: str) -> "VariableReader":
        reader = super().__new__(cls, operator.attrgetter(path), holder)
        reader.holder, reader.path = holder, path
        return reader

    @staticmethod
    def combined(readers: list["VariableReader"]) -> Callable[[], tuple]:
        """One function giving the values of two or more `readers` of one holder as a
        tuple, in one call."""
        assert len(readers) > 1 and all(r.holder is readers[0].holder for r in readers)
        return partial(operator.attrgetter(*(r.path for r in readers)), readers[0].holder)


class Instance:
    """A view of one program instance (or of the globals) for reading and writing.

    A name may be a path into the instance's FB instances and structs, as in ST:
    `winder.t1`, `regulator.tensionPI.out`."""

    def __init__(self, obj: Any, variables: dict[str, VarSymbol]):
        self._obj = obj
        self._vars = variables

    def _symbol(self, name: str) -> VarSymbol:
        sym = self._vars.get(name.upper())
        if sym is None:
            raise KeyError(f"no variable '{name}'")
        return sym

    def _resolve(self, path: str) -> tuple[list[str], T.Type, bool]:
        """The Python attribute names along `path`, the type at its end, and whether a
        variable on the way is a CONSTANT."""
        first, *members = path.split(".")
        if members and first.upper() not in self._vars:
            # `GVL_Main.x`: a global of a named list (keyed so when it is qualified_only)
            qualified = f"{first}.{members[0]}".upper()
            sym = self._vars.get(qualified) or self._vars.get(members[0].upper())
            if sym is not None and sym.namespace == first.upper():
                first, members = (qualified if qualified in self._vars else members[0]), \
                    members[1:]
        sym = self._symbol(first)
        attributes, var_type, constant = [py_name(sym.name)], sym.type, sym.constant
        for member in members:
            s = T.strip(var_type)
            if isinstance(s, T.PouInstanceType) and member.upper() in s.pou.vars:
                inner = s.pou.vars[member.upper()]
                name, inner_type = inner.name, inner.type
                constant = constant or inner.constant
            elif isinstance(s, T.StructType) and s.member(member) is not None:
                found = s.member(member)
                name, inner_type = found.name, found.type
            else:
                raise KeyError(f"no variable '{path}' ({var_type.name} has no member '{member}')")
            attributes.append(py_name(name))
            var_type = inner_type
        return attributes, var_type, constant

    def type_of(self, name: str) -> T.Type:
        """The ST type of variable (or path) `name`."""
        return self._resolve(name)[1]

    def is_constant(self, name: str) -> bool:
        """Whether variable (or path) `name` is, or lies in, a CONSTANT: the compiled
        code may have its value written in, so writing it would change nothing but what
        a trace shows."""
        return self._resolve(name)[2]

    def reader(self, name: str) -> Callable[[], Any]:
        """A function that reads variable (or path) `name`, resolved once: what a trace
        column or a monitor calls at every sample."""
        return VariableReader(self._obj, ".".join(self._resolve(name)[0]))

    def read(self, name: str) -> Any:
        """The run-time value of variable (or path) `name` (any case)."""
        return operator.attrgetter(".".join(self._resolve(name)[0]))(self._obj)

    def write(self, name: str, value: Any) -> None:
        """Set variable (or path) `name` as an HMI or a test would (the value must fit the
        type; a number written to a REAL is rounded to single precision, as a REAL store
        is)."""
        attributes, var_type, _ = self._resolve(name)
        holder = self._obj
        for attribute in attributes[:-1]:
            holder = getattr(holder, attribute)
        attribute = attributes[-1]
        s = T.strip(var_type)
        if isinstance(s, T.Elementary) and s.name == "REAL" and isinstance(value, (int, float)) \
                and not isinstance(value, bool):
            value = to_real(float(value))
        setattr(holder, attribute, value)

    def dump(self) -> dict[str, Any]:
        """All variables as JSON-ready data."""
        return {s.name: dump_value(getattr(self._obj, py_name(s.name)), s.type)
                for s in self._vars.values()
                if s.section not in ("VAR_TEMP", "VAR_EXTERNAL", "VAR_IN_OUT")}


class _CyclicTask:
    """The one cyclic task of scans run without the task model (`Program.run`), as the
    task information of Tc2_System reads a task: its name, interval, priority and the
    cycles completed before the running one (`stats.cycles`)."""

    __slots__ = ("_program", "name", "priority")

    def __init__(self, program: "Program"):
        self._program = program
        self.name = MAIN_TASK
        self.priority = 0

    @property
    def interval_ns(self) -> int:
        """The scans' interval."""
        return self._program.interval_ns

    @property
    def stats(self) -> "_CyclicTask":
        """Itself: `cycles` is the one statistic it keeps."""
        return self

    @property
    def cycles(self) -> int:
        """The scans completed."""
        return self._program.cycles


class Program:
    """A compiled program with its instances, globals and virtual clock."""

    def __init__(self, checked: CheckedProgram, module: ModuleCode, sources: dict,
                 watchdog_s: Optional[float] = DEFAULT_WATCHDOG_S,
                 profile: Optional[CostProfile] = None, timing: Optional[str] = None):
        plc_call_stack()
        self.checked = checked
        self.profile = profile or PROFILES["default"]
        self.timing = timing
        self.image = ProcessImage()
        self.scheduler: Optional[Scheduler] = None
        self._var_config: Optional[dict] = None
        self.module = module
        self.sources = sources
        self.watchdog = Watchdog(watchdog_s)
        self.code: CodeType = _compiled(module.source)
        self.namespace: dict[str, Any] = {"__name__": "stplc_program"}
        self.programs: dict[str, Any] = {}
        self.namespace["PROGRAMS__"] = self.programs
        self.test_log = AssertionLog(module.sites)
        self.namespace["TESTS__"] = self.test_log
        self.namespace["LINE_SPANS__"] = module.line_spans
        self.tcunit = TcUnitRun(self)
        self.namespace["TCUNIT__"] = self.tcunit
        # ADR of a located variable: a pointer into the image area it lies in
        self.namespace["IMAGE__"] = ImageMemory(lambda: self.image, self._all_bindings,
                                                self._bindings_made)
        exec(self.code, self.namespace)
        self.globals_obj = self.namespace["G"]
        self.clock = _clock.TaskClock(0)
        self.clock.task = _CyclicTask(self)    # what Tc2_System's task information reads
        self.cycles = 0
        self.interval_ns = 10_000_000
        self.instances: dict[str, tuple[PouSymbol, Any]] = {}   # name → (PROGRAM, object)
        self.namespace["CPU"] = _LoadingCpu()    # the task model's Cpu replaces it
        for name, pou in _program_instances(checked):
            obj = self._guarded(lambda c=module.program_classes[pou.name.upper()]: self.namespace[c]())
            self.instances[name] = (pou, obj)
            # ST code that names a PROGRAM (`Main.x`, `Main()`) reaches its first instance.
            self.programs.setdefault(pou.name.upper(), obj)
        for pou in checked.scope.pous.values():
            # A PROGRAM no task runs still has its one instance, for the POUs that call it.
            if pou.kind == "PROGRAM" and not pou.standard and pou.name.upper() not in self.programs:
                self.programs[pou.name.upper()] = self._guarded(
                    lambda c=module.program_classes[pou.name.upper()]: self.namespace[c]())
        self._bodies = [obj.body__ for _, obj in self.instances.values()]
        write_instance_paths(self)

    # ---------------------------------------------------------------- API

    def instance(self, name: str) -> Instance:
        """The program instance called `name` (or 'GLOBALS')."""
        if name.upper() == "GLOBALS":
            return Instance(self.globals_obj, self.checked.scope.globals)
        for inst_name, (pou, obj) in self.instances.items():
            if inst_name.upper() == name.upper():
                return Instance(obj, pou.vars)
        raise KeyError(f"no program instance '{name}'")

    def new_instance(self, pou_name: str) -> Any:
        """A fresh object of a FUNCTION_BLOCK or PROGRAM type (initial values applied),
        apart from the program's own instances: what an ST unit test runs."""
        cls = self.namespace[self.module.pou_classes[pou_name.upper()]]

        def create() -> Any:
            obj = cls()
            # An FB with an FB_init runs it on creation, as its instances elsewhere do.
            return obj.fb_init__() if hasattr(obj, "fb_init__") else obj

        return self._guarded(create)

    def scan_object(self, *objects: Any) -> None:
        """One scan of the bodies of these POU objects (in order) under the watchdog, then
        the clock advances by one interval (timers in the bodies see virtual time pass)."""
        with self.watchdog:
            self._scan([obj.body__ for obj in objects])

    def scan(self) -> None:
        """One scan of every program instance, in declaration order; then the clock
        advances by one interval. Raises PlcFault with the ST location on a fault."""
        with self.watchdog:
            self._scan(self._bodies)

    def _scan(self, bodies: list) -> None:
        _clock.activate(self.clock)
        watchdog = self.watchdog
        watchdog.started = time.monotonic()
        try:
            for body in bodies:
                self._guarded(body)
        except PlcFault as fault:        # a run without tasks: its scans, on its clock
            if fault.scan is None:
                fault.scan = self.cycles + 1
                fault.time_s = self.clock.now_ns / 1e9
            raise
        finally:
            watchdog.started = None
        if watchdog.expired:       # an attribute read per scan, not a call
            watchdog.check_expired()
        self.cycles += 1
        self.clock.now_ns += self.interval_ns

    def run(self, cycles: int, interval_ns: Optional[int] = None,
            after_scan: Optional[Any] = None, speed: Optional[float] = None) -> None:
        """`cycles` scans at `interval_ns` of virtual time each (calling `after_scan()`
        after each, e.g. to record a trace row); with `speed`, the scans start on the wall
        clock every interval / speed (1.0: real time), as a cyclic task's would."""
        if interval_ns is not None:
            self.interval_ns = interval_ns
        origin = time.perf_counter_ns()
        with self.watchdog:
            for cycle in range(cycles):
                self._scan(self._bodies)
                if after_scan is not None:
                    after_scan()
                if speed:
                    next_start = origin + (cycle + 1) * self.interval_ns / speed
                    remaining = next_start - time.perf_counter_ns()
                    if remaining > 0:
                        time.sleep(remaining / 1e9)

    # ---------------------------------------------------------------- task model

    def run_tasks(self, duration_ns: int, realtime: Optional[bool] = None,
                  speed: Optional[float] = None, then_ns: int = 0) -> Scheduler:
        """Run the CONFIGURATION's tasks for `duration_ns` (virtual time, or paced on the
        wall clock); returns the scheduler, whose tasks hold the scan statistics. The
        program must have been loaded with `timing` ('virtual', or 'wall' for real time).
        `realtime` and `speed` as in `task_model` (None: as the task model was built);
        `then_ns` how much longer the runs that follow at once go on (see
        `Scheduler.run`)."""
        scheduler = self.task_model(realtime, speed)
        with self.watchdog:
            scheduler.run(duration_ns, then_ns)
        return scheduler

    def task_model(self, realtime: Optional[bool] = None,
                   speed: Optional[float] = None) -> Scheduler:
        """The scheduler with the configuration's tasks (set a task's `watchdog_ns` /
        `watchdog_sensitivity` here before running). It is built once, at the first call,
        in virtual time unless `realtime`, paced at `speed` if given; a later call that
        asks for another mode raises ValueError rather than run in the wrong one (build it
        with the run's mode before anything else asks for the tasks)."""
        if self.scheduler is None:
            if self.timing is None:
                raise ValueError("load the program with timing='virtual' or 'wall' to run tasks")
            limit_s = self.watchdog.limit_s
            self.scheduler = Scheduler(build_tasks(self), realtime=bool(realtime), speed=speed,
                                       scan_overhead_ns=0 if realtime else self.profile.scan_overhead_ns,
                                       default_watchdog_ns=None if limit_s is None else
                                       round(limit_s * 1e9))
            self.namespace["CPU"] = self.scheduler.cpu
        elif (realtime is not None and bool(realtime) != self.scheduler.realtime) or \
                (speed is not None and speed != self.scheduler.speed):
            built = "real time" if self.scheduler.realtime else \
                (f"virtual time at speed {self.scheduler.speed:g}" if self.scheduler.speed
                 else "virtual time")
            raise ValueError(f"the task model was built for {built}; ask for the run's mode "
                             "in the first task_model() call")
        return self.scheduler

    def bindings_of(self, instance: str) -> list[Binding]:
        """The located variables of a program instance, bound to the I/O image (those at
        a wildcard address `%I*` get theirs from VAR_CONFIG)."""
        pou, obj = self.instances[instance]
        if self._var_config is None:
            self._var_config = apply_var_config(self)
        own = [Binding(obj, py_name(v.name), v.decl.location, located_type_name(v.type))
               for v in pou.vars.values()
               if v.decl is not None and v.decl.location is not None and not v.decl.location.wildcard]
        return own + self._var_config.get(instance.upper(), [])

    def _all_bindings(self) -> list[Binding]:
        """The located variables of every program instance made so far and the globals
        (none while the module's globals are being made)."""
        if not hasattr(self, "globals_obj"):
            return []
        found = [b for name in list(self.instances) for b in self.bindings_of(name)]
        return found + self.global_bindings()

    def _bindings_made(self) -> tuple[bool, int]:
        """How far the objects that located variables live in have been made."""
        return hasattr(self, "globals_obj"), len(getattr(self, "instances", ()))

    def global_bindings(self) -> list[Binding]:
        """The located VAR_GLOBALs, bound to the I/O image."""
        return [Binding(self.globals_obj, py_name(v.name), v.decl.location,
                        located_type_name(v.type))
                for v in self.checked.scope.globals.values()
                if v.decl is not None and v.decl.location is not None and not v.decl.location.wildcard]

    def io_scan(self, programs: list[tuple[Callable[[], None], list[Binding]]]) -> Any:
        """A task's scan of its programs, each a (step, bindings) pair: latch the inputs
        and load the located variables, run the steps, store the variables the scan
        changed and flush the outputs; faults are located in the ST source, and a scan
        that runs away trips the wall watchdog.

        A %Q or %M variable located at bits that a variable of another of the task's
        programs, or a located global, also covers is handed over at each program too:
        loaded just before the program runs and stored just after, so the programs of a
        task see each other's writes in the same scan, as on a PLC (within one program
        they see them at the next scan: W006)."""
        image = self.image
        groups = [bindings for _, bindings in programs] + [self.global_bindings()]
        bindings = [binding for group in groups for binding in group]
        for binding in bindings:
            try:   # an address outside the image is the program's mistake: say where
                image.read_typed(binding.location, binding.type_name)
            except ValueError as exc:
                raise TaskError(binding.location, str(exc)) from None
        *own_shared, globals_shared = shared_across(groups)
        steps, copies = [], len(bindings)
        for (step, _), shared in zip(programs, own_shared):
            shared = shared + globals_shared
            steps.append(self._handed_over(step, shared) if shared else step)
            copies += len(shared)
        watchdog = self.watchdog
        # Modelled cost of copying the located variables in and out (virtual time only).
        io_cost = self.profile.io_ns * copies if self.timing == "virtual" else 0
        namespace = self.namespace
        begin_io, end_io = image.scan_io(bindings)

        def scan() -> None:
            outermost = watchdog.started is None
            if outermost:
                watchdog.started = time.monotonic()
            if io_cost:
                namespace["CPU"].t += io_cost
            try:
                begin_io()
                for step in steps:
                    step()
                end_io()
            except _ST_FAULTS as exc:
                raise self._as_fault(exc) from None
            finally:
                if outermost:
                    watchdog.started = None
            if outermost and watchdog.expired:     # an attribute read per scan
                watchdog.check_expired()

        return scan

    def _handed_over(self, step: Callable[[], None], shared: list[Binding]) -> Callable[[], None]:
        """`step` with the `shared` variables loaded before it and stored after it."""
        load, store_changed = self.image.loader(shared), self.image.storer(shared)

        def handed_over() -> None:
            load()
            step()
            store_changed()

        return handed_over

    def dump(self) -> dict[str, Any]:
        """Every program instance and the globals, per the `--dump-json` contract."""
        out: dict[str, Any] = {name: dump_instance(obj, pou)
                               for name, (pou, obj) in self.instances.items()}
        out["GLOBALS"] = {v.name: dump_value(getattr(self.globals_obj, py_name(v.name)), v.type)
                          for v in self.checked.scope.globals.values()
                          if not is_direct_address(v) and not is_library_source(v.span.file)}
        return out

    # ---------------------------------------------------------------- faults

    def _guarded(self, fn) -> Any:
        try:
            return fn()
        except _ST_FAULTS as exc:
            raise self._as_fault(exc) from None

    def _as_fault(self, exc: BaseException) -> PlcFault:
        """The PlcFault, located in the ST source, for an exception the generated code
        raised (`_ST_FAULTS`): a fault it raised itself, or a Python error it ran into."""
        if isinstance(exc, PlcFault):
            self._locate(exc, exc.__traceback__)
            return exc
        if isinstance(exc, ZeroDivisionError):
            return self._fault("division by zero", exc)
        if isinstance(exc, RecursionError):
            return self._fault("stack overflow (recursive calls)", exc)
        if isinstance(exc, KeyError) and exc.args and str(exc.args[0]) in \
                {n for n, pou in self.checked.scope.pous.items() if pou.kind == "PROGRAM"}:
            # `PLC_PRG.x` read by an FB_init while the instances are made, before PLC_PRG's.
            return self._fault(f"the PROGRAM {exc.args[0]} is used before its instance is "
                               "made (by code that runs while the instances are made, such "
                               "as an FB_init)", exc)
        if isinstance(exc, AttributeError) and getattr(exc, "obj", ...) is None:
            # A method or property reached through an interface (or pointer) that holds
            # no instance: the generated code calls it directly, and Python says so here.
            return self._fault("null reference: the interface or pointer holds no "
                               "instance", exc)
        return self._fault(f"internal error of the engine: {type(exc).__name__}: {exc}", exc)

    def _fault(self, message: str, exc: BaseException) -> PlcFault:
        fault = PlcFault(message)
        self._locate(fault, exc.__traceback__)
        return fault

    def _locate(self, fault: PlcFault, tb: Any) -> None:
        if fault.call_path is None:
            fault.call_path = call_path(tb, self)
        if isinstance(fault, StubFault) and fault.span is None:
            self._locate_stub_call(fault, tb)
        site = getattr(fault, "site", None)
        if site is not None and fault.span is None:
            span, what = self.module.sites[site]
            fault.span = span
            fault.message = fault.message.replace("{what}", what)
            return
        if fault.span is None:
            # The innermost generated line an ST statement made (a helper's, such as a
            # struct's copy, has none: its caller's statement is the place).
            spans = self.module.line_spans
            for frame, line in reversed(list(traceback.walk_tb(tb))):
                if frame.f_code.co_filename == GENERATED_FILE and 0 < line <= len(spans) \
                        and spans[line - 1] is not None:
                    fault.span = spans[line - 1]
                    break


    def _locate_stub_call(self, fault: StubFault, tb: Any) -> None:
        """A stub's fault is shown at its call: the statement of the generated frame
        that called the stub's body (the innermost one is the body), at the callee's
        name in it; at the stub's declaration when a task runs it (no caller)."""
        from ..stubs import call_column

        lines = [line for frame, line in traceback.walk_tb(tb)
                 if frame.f_code.co_filename == GENERATED_FILE]
        for line in reversed(lines[:-1] or lines):
            if 0 < line <= len(self.module.line_spans):
                span = self.module.line_spans[line - 1]
                fault.span = call_column(span, fault.callee, self.sources) \
                    if len(lines) > 1 else span
                return


class _LoadingCpu:
    """The Cpu that code compiled for the task model sees while the instances are made
    (an FB_init counting its modelled cost, before any task runs): nothing is due."""

    __slots__ = ("t", "due")

    def __init__(self) -> None:
        self.t = 0
        self.due = float("inf")

    def interrupt(self) -> None:
        """No task runs yet: nothing to let in."""


class Watchdog:
    """Ends a scan that runs longer than its limit with a WatchdogFault, so an endless
    loop faults instead of hanging. A repeating SIGALRM tick (a tenth of the limit)
    checks the running scan's start time; a scan itself only stores that time, so the
    guard costs no system call per scan. SIGALRM exists only in the main thread: in
    other threads the watchdog is inactive.

    The fault is raised only where the tick finds the ST code itself running (a frame of
    the generated module), so it ends the scan at an ST statement, located there. A tick
    that finds other code running (a garbage-collector callback, the plant, the trace,
    a library written in Python) leaves it alone: an exception raised there would be
    swallowed or break that code. The ST frame below it then faults at its next line,
    when that code returns to it; a scan that ends first is faulted when it ends."""

    def __init__(self, limit_s: Optional[float]):
        self.limit_s = limit_s
        self.started: Optional[float] = None   # monotonic start of the running scan
        self.expired = False    # a tick found the scan too long outside the ST code
        self._traced: Any = None   # the ST frame whose line trace waits to fault it
        self._previous_trace: Any = None
        self.armed = False
        self.depth = 0

    def __enter__(self) -> "Watchdog":
        self.depth += 1
        if self.depth == 1 and (self.limit_s is not None and hasattr(signal, "setitimer")
                and threading.current_thread() is threading.main_thread()):
            self.previous = signal.signal(signal.SIGALRM, self._tick)
            tick = max(self.limit_s / 10, 0.001)
            signal.setitimer(signal.ITIMER_REAL, tick, tick)
            self.armed = True
        return self

    def __exit__(self, *exc: Any) -> None:
        self.depth -= 1
        if self.depth == 0:
            self._stop_tracing()
            self.expired = False
        if self.armed and self.depth == 0:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self.previous)
            self.armed = False

    def _tick(self, signum: int, frame: Any) -> None:
        started = self.started
        if started is None or time.monotonic() - started <= self.limit_s:
            return
        if frame is not None and frame.f_code.co_filename == GENERATED_FILE:
            self._stop_tracing()    # a trace an earlier tick set must not fault again
            self.started = None
            self.expired = False
            raise self.fault()
        # Not in the ST code: fault the ST frame below, at its next line, when the code
        # running now returns to it (a line trace on that one frame; the global trace
        # function only lets it run, and both end with the fault).
        self.expired = True
        below = frame
        while below is not None and below.f_code.co_filename != GENERATED_FILE:
            below = below.f_back
        if below is not None and self._traced is None:
            self._traced = below
            self._previous_trace = sys.gettrace()     # a debugger's or coverage's, kept
            sys.settrace(self._previous_trace or _no_trace)
            below.f_trace_lines = True
            below.f_trace = self._fault_at_line

    def _fault_at_line(self, frame: Any, event: str, arg: Any) -> None:
        """The line trace of the ST frame a tick found below other code: the fault,
        raised in the ST code at its next line."""
        self._stop_tracing()
        self.started = None
        self.expired = False
        raise self.fault()

    def _stop_tracing(self) -> None:
        """End the line trace of the waiting ST frame, if there is one."""
        if self._traced is not None:
            self._traced.f_trace = None
            self._traced = None
            sys.settrace(self._previous_trace)

    def check_expired(self) -> None:
        """Raise the fault of a scan that a tick found too long outside the ST code and
        that ended before a later tick found it in the ST code (its line trace, if one
        was set, goes with it)."""
        if self.expired:
            self._stop_tracing()
            self.expired = False
            raise self.fault()

    def fault(self) -> WatchdogFault:
        """The fault of a scan that ran longer than the limit."""
        return WatchdogFault(f"watchdog: the scan ran longer than {self.limit_s:g} s")


def _no_trace(frame: Any, event: str, arg: Any) -> None:
    """The global trace function while the watchdog waits for an ST frame: no tracing of
    any other frame."""
    return None


@lru_cache(maxsize=16)
def _compiled(source: str) -> CodeType:
    """The code object of a generated module (loading the same program again, as the
    tests and the scenario runner do, compiles it once)."""
    return compile(source, GENERATED_FILE, "exec")


def _program_instances(checked: CheckedProgram) -> list[tuple[str, PouSymbol]]:
    """The program instances to run: those a CONFIGURATION declares (PROGRAM inst WITH
    task : Type), or else every PROGRAM once under its own name. Until the task model
    exists they all run in one cyclic task, in declaration order."""
    pous = checked.scope.pous
    declared = [(prog.name, pous[prog.type_name.upper()])
                for cfg in checked.scope.configurations
                for group in ([cfg.programs] + [r.programs for r in cfg.resources])
                for prog in group]
    if declared:
        return declared
    return [(p.name, p) for p in pous.values() if p.kind == "PROGRAM" and not p.standard]


def load(targets: Iterable[str], watchdog_s: Optional[float] = DEFAULT_WATCHDOG_S,
         timing: Optional[str] = None, profile: Optional[CostProfile] = None,
         defines: Optional[Defines] = None, strict: bool = False,
         stubs: Optional[dict[str, str]] = None, libraries: Iterable[str] = (),
         builtin_tcunit: bool = False, target: Optional[str] = None) -> Program:
    """Parse, check and compile ST files (or directories); raises LoadError.

    `timing` None compiles plain code (scans with `scan()`/`run()`); 'virtual' or 'wall'
    compiles code with statement-boundary checks for the task model (`run_tasks()`), whose
    virtual time follows `profile` (default: cost.PROFILES['default']); 'auto' picks
    'virtual' when the program has a CONFIGURATION, else None; 'auto-wall' likewise
    'wall' or None (a program without tasks paces its plain scans: see `run`).
    `defines` are the compiler definitions of the conditional pragmas ({IF defined(X)});
    `strict` checks types the strict IEC way (`[project] strict = true`); `stubs` are
    library stubs (`[project] stubs`: file -> library); `libraries` the vendor libraries
    of `[project] libraries` (see `st_runtime.libraries`); `builtin_tcunit` runs TcUnit
    suites on stplc's TcUnit even where the project carries TcUnit's source; `target` the
    memory layout (`[project] target`: "x64" by default, "x86" or "arm32" for a 32-bit
    PLC: 4-byte pointers; ValueError for another name)."""
    targets = list(targets)
    profile = profile or PROFILES["default"]
    key = repr((targets, _contents(targets + list(stubs or {})), defines, strict, stubs,
                list(libraries), builtin_tcunit, target, timing, profile))
    if key in _BUILDS:
        _BUILDS.move_to_end(key)
        result, module, timing = _BUILDS[key]
        return _program(result, module, watchdog_s, profile, timing)
    result = load_program(targets, defines, strict=strict, stubs=stubs,
                          libraries=libraries, builtin_tcunit=builtin_tcunit, target=target)
    if result.program is None:
        raise LoadError(result)
    if timing in ("auto", "auto-wall"):
        # The task model where a CONFIGURATION declares tasks; plain scans otherwise.
        tasks = "virtual" if timing == "auto" else "wall"
        timing = tasks if result.program.scope.configurations else None
    quiet = unpreemptible_pous(result.program) if timing is not None else frozenset()
    try:
        with deep_recursion():
            module = generate(result.program, timing=timing, profile=profile,
                              unpreemptible=quiet)
            _compiled(module.source)
    except CompileError as exc:
        result.diagnostics.append(error("E090", exc.span, exc.message))
        raise LoadError(result) from None
    except RecursionError:
        depth, where = deepest(list(result.program.units))
        result.diagnostics.append(error("E090", where, too_deep_message(depth)))
        raise LoadError(result) from None
    except SyntaxError as exc:         # past one of Python's own limits (IndentationError)
        spans = [s for s in module.line_spans[:exc.lineno or 0] if s is not None]
        where = spans[-1] if spans else next(iter(result.program.units)).items[0].span
        result.diagnostics.append(error("E090", where, generated_code_limit(exc)))
        raise LoadError(result) from None
    program = _program(result, module, watchdog_s, profile, timing)
    _BUILDS[key] = (result, module, timing)      # kept once its instances could be made
    if len(_BUILDS) > _BUILDS_KEPT:
        _BUILDS.popitem(last=False)
    return program


# The builds of this process, newest last: the same sources (by content) and options
# build the same checked program and generated module, and a scenario runner, a test
# suite or a sweep loads one project many times; a build costs a second or more for a
# project of the winder's size, its instances a few milliseconds.
# The key reads the files and folders `load` is given; a file a project reads from
# elsewhere (a `.plcproj`'s reference outside its folder) is not part of it.
_BUILDS: "OrderedDict[str, tuple[LoadResult, ModuleCode, Optional[str]]]" = OrderedDict()
_BUILDS_KEPT = 8


def _contents(paths: Iterable[str]) -> str:
    """A digest of what the files named, and every file under the folders named, hold
    now (their paths and bytes; a path that is neither is named as missing)."""
    digest = hashlib.blake2b(digest_size=16)
    for name in paths:
        path = Path(name)
        files = sorted(f for f in path.rglob("*") if f.is_file()) if path.is_dir() else [path]
        for file in files:
            digest.update(str(file).encode() + b"\0")
            try:
                digest.update(file.read_bytes())
            except OSError:
                digest.update(b"\0missing\0")
    return digest.hexdigest()


def _program(result: LoadResult, module: ModuleCode, watchdog_s: Optional[float],
             profile: CostProfile, timing: Optional[str]) -> Program:
    """A fresh program (its own instances and memory) of a build; LoadError when its
    instances cannot be made (initial values, FB_init)."""
    try:
        return Program(result.program, module, result.sources, watchdog_s, profile, timing)
    except PlcFault as fault:
        # While the instances are made (initial values, FB_init): before any scan.
        where = fault.span or next(iter(result.program.units)).items[0].span
        result.diagnostics.append(error("E091", where, f"the program's instances cannot be "
                                        f"made: {fault.message}"))
        raise LoadError(result) from None
