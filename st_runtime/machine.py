"""A runnable machine: the PLC program in its tasks, its plants each stepped in one of
them (`plant_runner`), the interface channels between the plants and the I/O image, and
the trace.

A task latches the input image at the start of its own scan, so a task running every N
interrupts sees the plant sampled every N·Ts: the discrete-time sampler of the paper,
aligned with plant steps by construction. The trace takes its rows at the steps of the
fastest plant (a slower plant's signals hold their latest step's values in between); a
machine without a plant takes them at the start of its fastest cyclic task.
"""

from __future__ import annotations

from typing import Any, Callable, Optional, Sequence

from .plant_runner import PlantCoupling, PlantRunner, plant_fault
from .runtime.program import Program
from .runtime.reinit import KEPT, Restarter, zero_area
from .semantics import types as T
from .trace import TraceError, TraceRecorder

__all__ = ["Machine", "PlantCoupling", "PlantRunner", "SpeedReference", "plant_fault"]


class SpeedReference:
    """The S-curve generator as a source of a plant input (the paper's v2ref), commanded
    through the I/O image as a drive is: a run bit and an emergency stop bit (read at each
    plant step), and the target speed, a fixed number or an analog channel (an
    `AnalogOutput` the PLC writes its speed setpoint to)."""

    def __init__(self, scurve: Any, signal: str, run_address: str, target: Any,
                 estop_address: Optional[str] = None, estop_when: bool = True):
        self.scurve = scurve
        self.signal = signal
        self.run_address = run_address
        self.target = target
        self.estop_address = estop_address
        self.estop_when = estop_when
        self._field: Any = None
        self._run: Any = None
        self._estop: Any = None

    def update(self, field: Any, dt: float) -> dict[str, float]:
        """Read the commands, advance the S-curve by `dt`, return the reference."""
        return {self.signal: self.value(field, dt)}

    def drive(self, field: Any, dt: float, inputs: dict[str, float]) -> None:
        """`update` into the plant's inputs (what the machine calls at every step)."""
        inputs[self.signal] = self.value(field, dt)

    def value(self, field: Any, dt: float) -> float:
        """Read the commands, advance the S-curve by `dt`; the new reference."""
        if field is not self._field:     # the addresses are checked once per field image
            self._run = field.address_getter(self.run_address)
            self._estop = None if self.estop_address is None else \
                field.address_getter(self.estop_address)
            self._field = field
        run = bool(self._run())
        estop = self._estop is not None and bool(self._estop()) == self.estop_when
        target = self.target if isinstance(self.target, float) else self.target.read(field)
        self.scurve.command(run, target, estop)
        return self.scurve.step(dt)


class Machine:
    """A Program with its plants (none, one, or several in their own tasks) and a trace,
    run for a duration. `coupling` is a PlantCoupling, a list of them, or None."""

    def __init__(self, program: Program,
                 coupling: PlantCoupling | Sequence[PlantCoupling] | None = None):
        self.program = program
        self.trace: Optional[TraceRecorder] = None
        self.runners: list[PlantRunner] = []
        self.sample_period_ns = program.interval_ns
        self._sampled: tuple[PlantRunner, ...] = ()   # the runners of the trace's task
        self._others: tuple[PlantRunner, ...] = ()    # the slower tasks' runners
        self._plant_tasks: list[tuple[Any, tuple[PlantRunner, ...]]] = []
        self._first_scans: dict[int, tuple[Any, Callable[[], None]]] = {}   # see start_plc
        self._restarter: Optional[Restarter] = None
        couplings = [] if coupling is None else \
            [coupling] if isinstance(coupling, PlantCoupling) else list(coupling)
        if couplings:
            self._couple(couplings)
        elif program.timing is not None:
            self._hook_fastest_task()

    # ---------------------------------------------------------------- plants

    @property
    def coupling(self) -> Optional[PlantCoupling]:
        """The first plant's coupling (the only one of a project of one plant), or None."""
        return self.runners[0].coupling if self.runners else None

    @property
    def integrator(self) -> Any:
        """The first plant's integrator, or None without a plant."""
        return self.runners[0].integrator if self.runners else None

    @property
    def plant_inputs(self) -> dict[str, float]:
        """The first plant's held inputs ({} without a plant)."""
        return self.runners[0].inputs if self.runners else {}

    @property
    def plant_values(self) -> dict[str, float]:
        """The first plant's output signals at its present state ({} without a plant)."""
        return self.runners[0].values if self.runners else {}

    @property
    def dt_ns(self) -> Optional[int]:
        """The first plant's step (its task's period), or None without a plant."""
        return self.runners[0].dt_ns if self.runners else None

    def runner(self, name: str) -> PlantRunner:
        """The runner of the plant named `name` ("" for the unnamed plant); KeyError."""
        for runner in self.runners:
            if runner.name == name:
                return runner
        raise KeyError(name)

    def plant_signal(self, qualified: str) -> tuple[PlantRunner, str]:
        """The runner and the signal a plant signal's name gives: the unnamed plant's
        `t1`, or `<plant>.<signal>` of a named one. ValueError says what is wrong."""
        if not self.runners:
            raise ValueError("the project has no plant")
        if self.runners[0].name == "":
            return self.runners[0], qualified
        name, _, signal = qualified.partition(".")
        try:
            runner = self.runner(name)
        except KeyError:
            raise ValueError(f"'{qualified}' names no plant (write <plant>.<signal>; "
                             f"plants: {', '.join(r.name for r in self.runners)})") from None
        return runner, signal

    def _couple(self, couplings: list[PlantCoupling]) -> None:
        tasks = self.program.task_model().tasks
        groups: dict[str, list[PlantRunner]] = {}     # by task, in the couplings' order
        by_task = {}
        for coupling in couplings:
            task = next((t for t in tasks if t.name.upper() == coupling.task.upper()), None)
            if task is None or task.interval_ns is None:
                names = ", ".join(t.name for t in tasks if t.interval_ns is not None)
                raise ValueError(f"the plant task '{coupling.task}' is not a cyclic task of "
                                 f"the configuration (cyclic tasks: {names or 'none'})")
            runner = PlantRunner(coupling, self.program.image.field, task.interval_ns)
            self.runners.append(runner)
            groups.setdefault(task.name.upper(), []).append(runner)
            by_task[task.name.upper()] = task
        fastest = min(groups, key=lambda key: by_task[key].interval_ns)
        self.sample_period_ns = by_task[fastest].interval_ns
        for key, runners in groups.items():
            group = tuple(runners)
            if key == fastest:
                self._sampled = group
            else:
                self._others += group
            self._wrap_scan(by_task[key], group)
            self._plant_tasks.append((by_task[key], group))

    def _wrap_scan(self, task: Any, runners: tuple[PlantRunner, ...]) -> None:
        """Step `runners` at the start of each of `task`'s scans, and while the PLC is
        stopped at the instants they would start (`Task.idle`)."""
        scan = task.scan

        def plant_then_scan() -> None:
            self.plant_step(task.clock.now_ns, runners)
            scan()

        def plant_only() -> None:
            self.plant_step(task.clock.now_ns, runners)

        task.scan = plant_then_scan
        task.idle = plant_only

    def _hook_fastest_task(self) -> None:
        """Without a plant, trace rows are taken at the start of the fastest cyclic task;
        without a cyclic task, at the start of the main task's scans (at most one row per
        trace period)."""
        tasks = self.program.task_model().tasks
        cyclic = [t for t in tasks if t.interval_ns is not None]
        main = [t for t in tasks if t.interval_ns is None and t.trigger is None]
        if cyclic:
            task = min(cyclic, key=lambda t: t.interval_ns)
            self.sample_period_ns = task.interval_ns
        elif main:
            task = main[0]
        else:
            return
        scan = task.scan

        def sample_then_scan() -> None:
            if self.trace is not None:
                self.trace.sample(task.clock.now_ns)
            scan()

        def sample_only() -> None:
            if self.trace is not None:
                self.trace.sample(task.clock.now_ns)

        task.scan = sample_then_scan
        if task.interval_ns is not None:
            task.idle = sample_only

    def plant_step(self, now_ns: int,
                   runners: Optional[tuple[PlantRunner, ...]] = None) -> None:
        """Advance the plants of one task (`runners`; by default the fastest task's) to
        their steps nearest `now_ns`, the task's start, and sample them into the input
        image. The fastest task's steps also take the slower plants' steps that are due
        (at a common instant every plant steps before any task's scan, with the outputs
        held before it) and sample the trace, stamped with the step's own time k·Ts."""
        if runners is None:
            runners = self._sampled
        step_ns = now_ns
        for runner in runners:
            step_ns = runner.advance_to(now_ns)
        if runners is self._sampled:
            for runner in self._others:
                runner.catch_up(step_ns)
            if self.trace is not None:
                self.trace.sample(step_ns)

    # ---------------------------------------------------------------- STOP, RUN, restart

    @property
    def plc_state(self) -> str:
        """'run', 'stop' (after `stop_plc`) or 'off' (in a restart's time off)."""
        scheduler = self.program.scheduler
        if scheduler is None or not scheduler.stopped:
            return "run"
        return "off" if scheduler.timed_start != float("inf") else "stop"

    def stop_plc(self) -> None:
        """The PLC goes to STOP (CODESYS's "Stop"): no task starts from now on (a scan in
        progress completes), and once none runs the outputs go to their fallbacks: the
        field side of %Q is all zero (what a PLC in STOP outputs: the digital outputs
        FALSE) and each analog output card gives its `fallback`. The plants, the A/D
        sampling and the trace go on. ValueError for a program without tasks."""
        self._task_model().stop(self._outputs_fail_safe)

    def start_plc(self) -> None:
        """The stopped PLC starts again with its variables as they are (CODESYS's
        "Start"): each task at its next due instant; the analog outputs follow the image
        again from the end of the first scan of their plant's task."""
        self._task_model().start()
        self._release_after_first_scans()

    def restart_plc(self, kind: str, off_ns: int = 0) -> None:
        """A restart of kind 'warm' (a power cycle: RETAIN and PERSISTENT variables kept),
        'cold' (PERSISTENT kept) or 'origin' (nothing kept): the PLC stops now, stays
        off for `off_ns` (outputs at their fallbacks, no scan), then its variables are
        initialised again but for those kept (`runtime.reinit`) and the tasks start
        anew, from their first cycle. The plants go on throughout. ValueError for an
        unknown kind or a program without tasks."""
        if kind not in KEPT:
            raise ValueError(f"a restart is {', '.join(KEPT)}, not {kind!r}")
        scheduler = self._task_model()
        at = scheduler.instant if scheduler.instant is not None else scheduler.now()
        scheduler.stop(self._outputs_fail_safe)

        def power_on() -> None:
            if self._restarter is None:
                self._restarter = Restarter(self.program)
            self._restarter.restart(kind)
            scheduler.start(fresh=True)
            self._release_after_first_scans()

        scheduler.start_at(at + int(off_ns), power_on)

    def _task_model(self) -> Any:
        if self.program.timing is None:
            raise ValueError("the program runs without tasks (it has no CONFIGURATION): "
                             "there is no PLC task model to stop or restart")
        return self.program.task_model()

    def _analog_outputs(self, runners: Sequence[PlantRunner]) -> list[Any]:
        """The output cards with a fallback (`AnalogOutput`s) that drive `runners`'
        plants: their output channels (inside a delay's or a fault's wrapper too) and
        the speed reference's target."""
        found = []
        for runner in runners:
            for channel in runner.coupling.outputs:
                while hasattr(channel, "channel"):
                    channel = channel.channel
                found.append(channel)
            found += [getattr(s, "target", None) for s in runner.coupling.sources]
        return [c for c in found if hasattr(c, "fail_safe")]

    def _outputs_fail_safe(self) -> None:
        """The PLC has stopped: the outputs at their fallbacks (see `stop_plc`)."""
        for task, scan in self._first_scans.values():
            task.scan = scan           # a start whose first scan did not come
        self._first_scans.clear()
        field = self.program.image.field
        for channel in self._analog_outputs(self.runners):
            channel.fail_safe(field)   # ("hold" takes the image's value, before it goes)
        zero_area(field, "Q")

    def _release_after_first_scans(self) -> None:
        """After the next scan of each plant's task, its analog outputs follow the image
        again (that scan has written the outputs; the plant step at its start still saw
        the fallbacks, as the card gave them until then)."""
        for task, runners in self._plant_tasks:
            cards = [c for c in self._analog_outputs(runners) if c.failed_safe]
            if not cards or id(task) in self._first_scans:
                continue
            scan = task.scan

            def first_scan(task: Any = task, scan: Callable[[], None] = scan,
                           cards: list[Any] = cards) -> None:
                task.scan = scan
                self._first_scans.pop(id(task), None)
                scan()
                for card in cards:
                    card.release()

            self._first_scans[id(task)] = (task, scan)
            task.scan = first_scan

    # ---------------------------------------------------------------- trace

    def columns(self, names: Optional[list[str]] = None) -> list[tuple[str, Callable[[], Any]]]:
        """Trace columns by name (`plant.t1`, `plant.tank.level` of a named plant,
        `Regulator.setpoint`, `%IW0` raw, `eng.%IW0` in engineering units); by default
        the plants' states and inputs, else every elementary variable of every instance."""
        if names is None:
            if self.runners:
                names = [self._column(runner, s) for runner in self.runners
                         for s in (*runner.plant.states, *runner.plant.inputs)]
            else:
                names = [f"{inst}.{v.name}" for inst, (pou, _) in self.program.instances.items()
                         for v in pou.vars.values()
                         if v.section not in ("VAR_TEMP", "VAR_EXTERNAL", "VAR_IN_OUT")
                         and _plottable(v.type)]
        return [(name, self._reader(name)) for name in names]

    @staticmethod
    def _column(runner: PlantRunner, signal: str) -> str:
        """The trace column of a plant signal: `plant.t1`, `plant.tank.level`."""
        return f"plant.{runner.name}.{signal}" if runner.name else f"plant.{signal}"

    @staticmethod
    def is_program_variable(name: str) -> bool:
        """Whether a column name names a program variable (`Inst.var`, `GLOBALS.var`)
        rather than a plant signal, a channel's engineering value or a raw address."""
        return not name.startswith(("plant.", "eng.", "%"))

    def signal_unit(self, name: str) -> str:
        """The unit the plant declares for a `plant.<signal>` column (`Plant.units`);
        "" for any other column and for a signal the plant gives no unit."""
        if not self.runners or not name.startswith("plant."):
            return ""
        try:
            runner, signal = self.plant_signal(name[len("plant."):])
        except ValueError:
            return ""
        return str(runner.plant.units.get(signal, ""))

    def signal_range(self, name: str) -> Optional[tuple[Optional[float], Optional[float]]]:
        """The (min, max) the plant declares for a `plant.<signal>` column
        (`Plant.ranges`, an FMU's model description), either None where unbounded; None
        for any other column and for a signal the plant gives no range."""
        if not self.runners or not name.startswith("plant."):
            return None
        try:
            runner, signal = self.plant_signal(name[len("plant."):])
        except ValueError:
            return None
        bounds = getattr(runner.plant, "ranges", {}).get(signal)
        return None if bounds is None or bounds == (None, None) else tuple(bounds)

    def signal_type(self, name: str) -> T.Type:
        """The ST type of a column's values: a program variable's own, LREAL for plant
        signals and engineering values, the address size's type for raw I/O (check the
        name with `columns` first)."""
        from .runtime.image import SIZE_TYPES, parse_address

        if name.startswith(("plant.", "eng.")):
            return T.ELEMENTARY["LREAL"]
        if name.startswith("%"):
            return T.ELEMENTARY[SIZE_TYPES[parse_address(name)[1]]]
        instance, _, path = name.partition(".")
        return self.program.instance(instance).type_of(path)

    def _reader(self, name: str) -> Callable[[], Any]:
        if name.startswith("plant."):
            try:
                runner, signal = self.plant_signal(name[len("plant."):])
            except ValueError:
                runner, signal = None, ""
            if runner is None or signal not in runner.signals():
                known = sorted(self._column(r, s) for r in self.runners for s in r.signals())
                raise TraceError(f"trace column '{name}': the plant has no signal "
                                 f"'{name[len('plant.'):]}' (signals: "
                                 f"{', '.join(known) or 'none, no plant'})")
            return runner.signal_reader(signal)
        if name.startswith("eng.%"):
            # A channel's value in engineering units: what an A/D sampled (quantised,
            # noisy, filtered) or what a D/A holds.
            address = name[len("eng."):].upper()
            channel = next((c for c in map(lambda r: r.channel(address), self.runners)
                            if c is not None), None)
            if channel is None:
                raise TraceError(f"trace column '{name}': no channel at {address}")
            attribute = "reading" if channel.direction == "in" else "value"

            def engineering() -> float:
                value = getattr(channel, attribute)
                return float("nan") if value is None else value   # nothing sampled yet

            return engineering
        if name.startswith("%"):
            side = self.program.image.field
            try:
                side.read_address(name)       # the address, checked against the image
            except ValueError as exc:
                raise TraceError(f"trace column '{name}': {exc}") from None
            return lambda: side.read_address(name)
        instance, _, path = name.partition(".")
        try:
            view = self.program.instance(instance)
        except KeyError:
            raise TraceError(f"trace column '{name}': no program instance '{instance}' "
                             f"(instances: {', '.join(self.program.instances)}, GLOBALS)") from None
        try:
            return view.reader(path)
        except KeyError:
            raise TraceError(f"trace column '{name}': '{instance}' has no variable '{path}'") from None

    # ---------------------------------------------------------------- running

    def run(self, duration_ns: int, realtime: Optional[bool] = None,
            speed: Optional[float] = None) -> None:
        """Run the tasks (and the plant) for `duration_ns`; the trace is closed even when a
        fault or Ctrl-C ends the run."""
        try:
            self.advance(duration_ns, realtime, speed)
        finally:
            self.close()

    def advance(self, duration_ns: int, realtime: Optional[bool] = None,
                speed: Optional[float] = None, then_ns: int = 0) -> None:
        """Run the tasks (and the plant) for `duration_ns` more, continuing where the
        previous call ended; the trace stays open (a scenario advances step by step).
        `then_ns`: how much longer the calls that follow at once go on; together they
        run the tasks as one run would (see `Scheduler.run`)."""
        if self.program.timing is not None:
            self.program.run_tasks(duration_ns, realtime=realtime, speed=speed,
                                   then_ns=then_ns)
        else:
            cycles = -(-duration_ns // self.program.interval_ns)
            self.program.run(cycles, after_scan=self._after_plain_scan,
                             speed=speed or (1.0 if realtime else None))

    def advancer(self) -> Callable[[int, int], None]:
        """`advance(duration_ns, then_ns)` for a caller that runs many short slices inside
        its own `with program.watchdog` (a scenario's sample steps): the scheduler's run
        itself in virtual time, without the layers that check the mode and arm the
        watchdog at every call."""
        scheduler = self.program.scheduler
        if self.program.timing is not None and scheduler is not None and \
                not scheduler.realtime and not scheduler.speed:
            return scheduler.run
        return lambda duration_ns, then_ns: self.advance(duration_ns, then_ns=then_ns)

    def close(self) -> None:
        """Flush and close the trace (safe to call twice)."""
        if self.trace is not None:
            self.trace.close()

    def _after_plain_scan(self) -> None:
        if self.trace is not None:
            self.trace.sample(self.program.clock.now_ns - self.program.interval_ns)


def _plottable(t: T.Type) -> bool:
    """Elementary values and enums can be a trace column (not strings, arrays, FBs)."""
    s = T.strip(t)
    if isinstance(s, T.Elementary):
        return s.category != "char"
    return isinstance(s, T.EnumType)
