"""A scenario bound to a machine: every name it uses resolved before the run, into
writers for the actions (variables, inputs, forces, ramps, plant states and parameters,
I/O channel faults) and readers for the signals the expectations need.

Owns the conversion of a scenario's values to the variables' types and the channel
faults. It builds the writers and readers but must not run them: the run (`run`) calls
them at their times, and the checks (`expectations`) judge what was read.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Optional

from ..runtime.faults import PlcFault
from ..runtime.image import SIZE_TYPES, parse_address
from ..semantics import types as T
from .expectations import read_golden
from .file import Action, Expectation, Scenario, is_number, parse_duration
from .plc import check_plc_timeline, plc_writer
from .text import duration_text


class ScenarioBinding:
    """A scenario bound to a machine: writers for the action targets, readers for the
    signals. Built before the run, so every unknown name fails before anything runs."""

    def __init__(self, scenario: Scenario, machine: Any, fail: Callable,
                 update_golden: bool = False):
        self.scenario = scenario
        self.machine = machine
        self.program = machine.program
        self.fail = fail
        self.writes: list[list[Callable[[float], None]]] = []   # per action, in order
        self.forced: dict[str, Callable[[], None]] = {}
        self.may_force = False   # whether some action forces an address
        self.channel_faults: dict[str, dict[str, Any]] = {}   # address → delay, lost
        for action in scenario.actions:
            self.writes.append(self._action(action))
        # The actions apply at sample instants (run.py): the scenario's sample step.
        check_plc_timeline(scenario.actions, scenario.sample_ns or machine.sample_period_ns,
                           fail)
        from ..trace import TraceError

        self.columns: list[tuple[str, Callable[[], Any]]] = []
        for e in scenario.expectations:
            where = f"[[expect]] #{e.index} ({e.kind})"
            if e.signal is not None:
                try:
                    self.columns.extend(machine.columns([e.signal]))
                except TraceError as exc:
                    raise fail(where, f"signal: {exc}") from None
                if e.equals is not None:
                    e.equals = self._comparable(e.signal, e.equals, where)
            if e.kind == "matches_trace":
                self._golden(e, where, update_golden)
                try:
                    self.columns.extend(machine.columns(e.signals))
                except TraceError as exc:
                    raise fail(where, f"signals: {exc}") from None
            if e.kind == "max_scan_time":
                if self._task(e.task) is None:
                    names = ", ".join(t.name for t in self.program.task_model().tasks)
                    raise fail(where, f"task: no task '{e.task}' (tasks: {names})")
        for name in scenario.record:
            try:
                self.columns.extend(machine.columns([name]))
            except TraceError as exc:
                raise fail("[scenario]", f"record: {exc}") from None
        self.columns = list({name: c for name, c in self.columns}.items())

    def _golden(self, e: Expectation, where: str, update: bool) -> None:
        """Read the golden trace and settle which signals are compared."""
        if update and not e.trace.exists():
            if not e.signals:
                raise self.fail(where, f"signals: {e.trace} does not exist yet, so name the "
                                "signals to record into it")
            return
        if not e.trace.exists():
            raise self.fail(where, f"trace: the golden trace {e.trace} does not exist (record "
                            "it with `stplc test --update-golden`)")
        try:
            e.golden = read_golden(e.trace)
        except ValueError as exc:
            raise self.fail(where, f"trace: {exc}") from None
        recorded = list(e.golden[1])
        if not e.signals:
            e.signals = recorded
        missing = [name for name in e.signals if name not in recorded]
        if missing and not update:
            raise self.fail(where, f"signals: '{missing[0]}' is not in the golden trace "
                            f"{e.trace.name} (it has {', '.join(recorded)})")

    def _task(self, name: Optional[str]) -> Any:
        if self.program.timing is None or name is None:
            return None
        return next((t for t in self.program.task_model().tasks
                     if t.name.upper() == name.upper()), None)

    # ------------------------------------------------------------ actions

    def _action(self, action: Action) -> list[Callable[[], None]]:
        where = f"[[action]] #{action.index}"
        steps: list[Callable[..., None]] = []
        for target, value in action.set.items():
            steps.append(self._setter(target, value, where, "set"))
        for address, value in action.force.items():
            steps.append(self._forcer(address, value, where))
        for address in action.unforce:
            steps.append(lambda a=address.upper(): self.forced.pop(a, None))
        if action.plant:
            steps.append(self._plant_setter(action.plant, where))
        if action.parameters:
            steps.append(self._parameter_setter(action.parameters, where))
        for address, faults in action.channel.items():
            steps.append(self._channel_fault(address, faults, where))
        if action.ramp is not None:
            self._ramp_target(action, where)   # validate now; the ramp starts at `at`
        plc = plc_writer(action, self.machine, where, self.fail)
        if plc is not None:
            steps.append(plc)                  # last: a `set` of the action comes first
        return steps

    def _setter(self, target: str, value: Any, where: str, key: str) -> Callable[[], None]:
        if target.startswith("%"):
            try:
                area, size, _ = parse_address(target)
            except ValueError as exc:
                raise self.fail(where, f"{key}: {exc}") from None
            if area != "I":
                raise self.fail(where, f"{key}: '{target}' is not an input address; an output "
                                "is the program's to write (force it instead)")
            raw, type_name = self._address_value(target, size, value, where, key)
            field_side = self.program.image.field
            return lambda: field_side.set_input(target, raw, type_name)
        view, name, var_type = self._variable(target, where, key, written=True)
        converted = self._convert(var_type, value, f"{key}: {target}", where)
        return lambda: view.write(name, converted)

    def _forcer(self, address: str, value: Any, where: str) -> Callable[[], None]:
        area, size, _ = parse_address(address)
        raw, type_name = self._address_value(address, size, value, where, "force")
        writer = self._address_writer(address, area, type_name)
        key = address.upper()
        self.may_force = True

        def force() -> None:
            self.forced[key] = lambda: writer(raw)
            writer(raw)

        return force

    def _address_writer(self, address: str, area: str, type_name: Optional[str]) -> Callable:
        field_side = self.program.image.field
        if area == "I":
            return lambda v: field_side.set_input(address, v, type_name)
        return lambda v: field_side.write_address(address, v, type_name)

    _SIZE_TYPES = SIZE_TYPES

    def _address_value(self, address: str, size: str, value: Any, where: str,
                       key: str) -> tuple[Any, Optional[str]]:
        self._check_in_image(address, where, key)
        type_name = self._SIZE_TYPES[size]
        converted = self._convert(T.ELEMENTARY[type_name], value, f"{key}: {address}", where)
        return converted, (None if size == "X" else type_name)

    def _check_in_image(self, address: str, where: str, key: str) -> None:
        """A located failure now for an address outside the image, rather than a fault
        when the action comes."""
        try:
            self.program.image.field.read_address(address)
        except ValueError as exc:
            raise self.fail(where, f"{key}: {exc}") from None

    def _variable(self, target: str, where: str, key: str,
                  written: bool = False) -> tuple[Any, str, Any]:
        instance, _, name = target.partition(".")
        if not name:
            raise self.fail(where, f"{key}: '{target}' is not a variable (write "
                            "Instance.variable or GLOBALS.variable) or an address (%IX8.1)")
        try:
            view = self.program.instance(instance)
        except KeyError:
            raise self.fail(where, f"{key}: no program instance '{instance}' (instances: "
                            f"{', '.join(self.program.instances)}, GLOBALS)") from None
        try:
            var_type = view.type_of(name)
        except KeyError:
            raise self.fail(where, f"{key}: '{instance}' has no variable '{name}'") from None
        if written and view.is_constant(name):
            raise self.fail(where, f"{key}: '{target}' is a CONSTANT; the program uses the "
                            "value it was compiled with")
        return view, name, var_type

    def _convert(self, var_type: Any, value: Any, what: str, where: str) -> Any:
        s = T.strip(var_type)
        if isinstance(s, T.EnumType):
            if isinstance(value, str):
                found = s.values.get(value.split("#")[-1].upper())
                if found is not None:
                    return found[1]
            names = ", ".join(spelling for spelling, _ in s.values.values())
            raise self.fail(where, f"{what}: {value!r} is not a value of {s.name} ({names})")
        if isinstance(s, T.StringType):
            if not isinstance(value, str):
                raise self.fail(where, f"{what}: a STRING takes a string, not {value!r}")
            return value
        if not isinstance(s, T.Elementary):
            raise self.fail(where, f"{what}: a variable of type {getattr(s, 'name', s)} "
                            "cannot be set from a scenario")
        c = s.category
        if c == "bool":
            if not isinstance(value, bool):
                raise self.fail(where, f"{what}: a BOOL takes true or false, not {value!r}")
            return value
        if c == "real":
            if not is_number(value):
                raise self.fail(where, f"{what}: a {s.name} takes a number, not {value!r}")
            from ..runtime.values import to_real
            stored = float(value) if s.long or s.bits == 64 else to_real(float(value))
            if math.isfinite(value) and not math.isfinite(stored):
                # (inf and nan themselves may be set: a test of how the program copes)
                raise self.fail(where, f"{what}: {value!r} is beyond the range of {s.name}")
            return stored
        if c in ("signed", "unsigned", "bits"):
            if not is_number(value) or float(value) != int(value):
                raise self.fail(where, f"{what}: a {s.name} takes a whole number, not {value!r}")
            low, high = ((-(1 << (s.bits - 1)), (1 << (s.bits - 1)) - 1) if c == "signed"
                         else (0, (1 << s.bits) - 1))
            if isinstance(var_type, T.SubrangeType):
                low, high = var_type.low, var_type.high
            if not low <= int(value) <= high:
                raise self.fail(where, f"{what}: {int(value)} is out of the range of "
                                f"{s.name} ({low}..{high})")
            return int(value)
        if c == "time":
            ns = parse_duration(value, where, what, self.fail)
            return ns if s.long else ns // 1_000_000
        raise self.fail(where, f"{what}: a {s.name} cannot be set from a scenario")

    def _plant_signal(self, qualified: str, where: str, key: str) -> tuple[Any, str]:
        """The plant runner and the signal a scenario names (`t1`, `tank.level`)."""
        try:
            return self.machine.plant_signal(qualified)
        except ValueError as exc:
            raise self.fail(where, f"{key}: {exc}") from None

    def _plant_setter(self, states: dict[str, float], where: str) -> Callable[[], None]:
        by_runner: dict[Any, dict[int, float]] = {}
        for qualified, value in states.items():
            runner, state = self._plant_signal(qualified, where, "plant")
            if getattr(runner.plant, "steps_itself", False):
                label = getattr(runner.plant, "label", "model.fmu")
                raise self.fail(where, f"plant: {qualified}: {label} steps itself (a "
                                "co-simulation FMU) and its states, the FMU's outputs, "
                                "cannot be set; run it as model exchange "
                                f"(\"{label}:me\")")
            names = list(runner.plant.states)
            if state not in names:
                raise self.fail(where, f"plant: the plant{_named(runner)} has no state "
                                f"'{state}' (states: {', '.join(names)})")
            by_runner.setdefault(runner, {})[names.index(state)] = value

        def apply() -> None:
            for runner, indexed in by_runner.items():
                runner.set_states(indexed)

        return apply

    def _parameter_setter(self, changes: dict[str, float], where: str) -> Callable[[], None]:
        by_plant: dict[Any, dict[str, float]] = {}
        for qualified, value in changes.items():
            runner, name = self._plant_signal(qualified, where, "parameters")
            by_plant.setdefault(runner.plant, {})[name] = value
        for plant, plant_changes in by_plant.items():
            tunable = plant.tunable_parameters()
            for name in plant_changes:
                if name not in tunable:
                    raise self.fail(where, f"parameters: the plant has no tunable parameter "
                                    f"'{name}' (tunable: {', '.join(tunable) or 'none'})")
            try:
                plant.check_parameters(plant_changes)
            except ValueError as exc:
                raise self.fail(where, f"parameters: {exc}") from None

        def apply() -> None:
            for plant, plant_changes in by_plant.items():
                try:
                    plant.set_parameters(plant_changes)
                except Exception as exc:    # refused by the plant itself (an FMU's call)
                    raise PlcFault(f"{self.scenario.path}: {where}: parameters: "
                                   f"{exc}") from None

        return apply

    def _channel_fault(self, address: str, faults: dict[str, Any],
                       where: str) -> Callable[[], None]:
        """A fault of an I/O channel: noise, a broken wire or a failed card on an A/D, a
        delay on any channel's link, a lost output. The channel is rebuilt from its base
        each time, so a later action can change or clear one fault and keep the others."""
        from ..io import AnalogInput, DelayedInput, DelayedOutput, LostOutput
        runners = self.machine.runners
        if not runners:
            raise self.fail(where, "channel: the project has no plant")
        key = address.upper()
        found = [(runner, channels, wrap, i) for runner in runners
                 for channels, wrap in ((runner.coupling.inputs, DelayedInput),
                                        (runner.coupling.outputs, DelayedOutput))
                 for i, c in enumerate(channels) if c.address.upper() == key]
        if not found:
            known = ", ".join(c.address for r in runners
                              for c in r.coupling.inputs + r.coupling.outputs)
            raise self.fail(where, f"channel: no channel at {address} (channels: {known})")
        runner, channels, delayed, index = found[0]
        base = channels[index]
        while hasattr(base, "channel"):
            base = base.channel
        for fault in ("noise_std", "wire_break", "card_fault"):
            if fault in faults and not isinstance(base, AnalogInput):
                raise self.fail(where, f"channel {address}: {fault} is for an analog input")
        if "lost" in faults and base.direction != "out":
            raise self.fail(where, f"channel {address}: lost is for an output channel")
        step_ns = runner.dt_ns
        if "delay" in faults and faults["delay"] % step_ns:
            raise self.fail(where, f"channel {address}: delay {duration_text(faults['delay'])} is "
                            f"not a whole number of plant steps ({duration_text(step_ns)})")
        state = self.channel_faults.setdefault(key, {"delay": 0, "lost": False})

        def apply() -> None:
            if "noise_std" in faults:
                base.noise_std = float(faults["noise_std"])
            card = {k: faults[k] for k in ("wire_break", "card_fault") if k in faults}
            if card:
                base.set_faults(**card)     # the card's own state, kept across rebuilds
            state.update({k: v for k, v in faults.items()
                          if k not in ("noise_std", "wire_break", "card_fault")})
            channel = base
            if state["delay"]:
                channel = delayed(channel, state["delay"] // step_ns,
                                  initial=getattr(base, "value", None))
            if state["lost"]:
                channel = LostOutput(channel, state["lost"])
            channels[index] = channel

        return apply

    def _ramp_target(self, action: Action, where: str) -> None:
        """Validate the ramp target; store a reader and a writer on the ramp."""
        ramp = action.ramp
        target = ramp["target"]
        if target.startswith("%"):
            try:
                area, size, _ = parse_address(target)
            except ValueError as exc:
                raise self.fail(where, f"ramp target: {exc}") from None
            if area != "I" or size == "X":
                raise self.fail(where, f"ramp target: '{target}' is not an analog input "
                                "(%IW, %ID) or a REAL variable")
            type_name = self._SIZE_TYPES[size]
            self._check_in_image(target, where, "ramp target")
            # Its start is what the input holds then; its end must fit the word too.
            self._convert(T.ELEMENTARY[type_name], int(round(ramp["to"])),
                          f"ramp to ({target})", where)
            writer = self._address_writer(target, area, type_name)
            field_side = self.program.image.field
            key = target.upper()
            self.may_force = True

            def write(v: float) -> None:
                raw = int(round(v))
                self.forced[key] = lambda: writer(raw)
                writer(raw)

            ramp["read"] = lambda: field_side.read_address(target, type_name)
            ramp["write"] = write
            return
        view, name, var_type = self._variable(target, where, "ramp target", written=True)
        s = T.strip(var_type)
        if not isinstance(s, T.Elementary) or s.category not in ("real", "signed", "unsigned"):
            raise self.fail(where, f"ramp target: '{target}' is not numeric "
                            f"({getattr(s, 'name', s)})")
        from ..runtime.values import to_real
        if s.category == "real":
            convert = float if s.long or s.bits == 64 else to_real
        else:
            self._convert(var_type, int(round(ramp["to"])), f"ramp to ({target})", where)
            convert = lambda v: int(round(v))
        ramp["read"] = lambda: view.read(name)
        ramp["write"] = lambda v: view.write(name, convert(v))

    def _comparable(self, signal: str, value: Any, where: str) -> Any:
        """`equals` as the recorded value looks: enum names → their integer, a number for
        a REAL variable rounded to REAL (`equals = 0.1` means the REAL nearest 0.1)."""
        variable = "." in signal and not signal.startswith(("plant.", "eng.", "%"))
        if isinstance(value, str):
            if variable:
                view, name, var_type = self._variable(signal, where, "equals")
                return self._convert(var_type, value, f"equals ({signal})", where)
            raise self.fail(where, f"equals: {value!r} is a name, but {signal} is not an "
                            "enum variable")
        if variable and not isinstance(value, bool):
            view, name, var_type = self._variable(signal, where, "equals")
            s = T.strip(var_type)
            if isinstance(s, T.Elementary) and s.category == "real":
                return float(self._convert(var_type, value, f"equals ({signal})", where))
        return float(value)


def _named(runner: Any) -> str:
    """` 'tank'` for a named plant's runner, "" for the unnamed plant's (in messages)."""
    return f" '{runner.name}'" if runner.name else ""
