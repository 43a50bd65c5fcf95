"""The project file `stplc.toml`: what a runnable project directory is made of.

This first part covers the sources and the run-time settings of the task model; the
plant, its I/O bindings, the HMI variables and the scenarios join it with the plant.

    [project]
    name = "winder"
    sources = ["tension_regulator.st", "configuration.st"]   # default: every *.st here
    defines = ["SIMULATION", "VARIANT=B"]   # compiler definitions for {IF defined(...)}
    strict = true             # the strict IEC reading of types (default: CODESYS's)
    stubs = ["stubs/"]        # folders of declarations of libraries stplc lacks
    libraries = ["Tc2_Utilities"]   # vendor libraries stplc has built in (docs/libraries.md)
    target = "x86"            # the memory layout: "x64" (default), "x86" or "arm32" (32-bit)

    [cpu]                     # the CPU cost model of virtual time
    profile = "paper-plc"     # a named profile as the base (default: "default")
    statement_ns = 15000      # any CostProfile field overrides it

    [tasks.Control]           # per task (by name)
    watchdog = "T#40ms"       # fault when a scan takes longer ...
    sensitivity = 2           # ... this many times in a row, or one 2 × as long

Every mistake is reported as `stplc.toml:line:col: error: ...` or names the table and key.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from .loader import source_files
from .plant_models import PlantModelError, check_model, plant_factory
from .runtime.cost import PROFILES, CostProfile
from .source import Span, names_file, names_folder, toml_error_place

PROJECT_FILE = "stplc.toml"


class ProjectError(Exception):
    """A mistake in a project file; `str()` is the located message."""


@dataclass
class TaskSettings:
    """Per-task settings from `[tasks.<name>]`."""

    watchdog_ns: Optional[int] = None
    sensitivity: int = 1
    name: str = ""        # as the project file spells it


@dataclass
class Project:
    """A loaded project file."""

    path: Path
    name: str
    sources: list[str]
    cpu: CostProfile
    tasks: dict[str, TaskSettings] = field(default_factory=dict)
    defines: dict[str, Optional[str]] = field(default_factory=dict)   # name -> value or None
    strict: bool = False      # [project] strict: IEC's implicit conversions only
    stubs: dict[str, str] = field(default_factory=dict)   # [project] stubs: file -> library
    libraries: list[str] = field(default_factory=list)    # [project] libraries: names
    target: str = "x64"       # [project] target: the memory layout (types.TARGETS)
    plants: dict[str, dict[str, Any]] = field(default_factory=dict)   # name -> [plant]
    channels: dict[str, list[dict]] = field(default_factory=dict)
    trace_signals: Optional[list[str]] = None
    trace_period_ns: Optional[int] = None
    speed_reference: dict[str, Any] = field(default_factory=dict)
    hmi_variables: list[str] = field(default_factory=list)
    hmi_units: dict[str, str] = field(default_factory=dict)      # variable -> unit
    hmi_writable: list[str] = field(default_factory=list)        # what the HMI may write
    hmi_opcua: dict[str, Any] = field(default_factory=dict)      # [hmi.opcua], checked
    scenario: Optional[str] = None

    def check_columns(self, machine: Any) -> None:
        """Check that every `[hmi] variables` and `[trace] signals` entry names
        something of the machine (a variable, a plant signal, a channel or an address),
        and that no `[hmi] writable` one is a CONSTANT; ProjectError names the table and
        the entry. Made for every run, whether or not it records a trace."""
        from .trace import TraceError

        for table, names in (("hmi] variables", self.hmi_variables),
                             ("trace] signals", self.trace_signals or [])):
            try:
                machine.columns(names)
            except TraceError as exc:
                raise ProjectError(f"{self.path}: error: [{table}: "
                                   f"{str(exc).split(': ', 1)[1]}") from None
        for name in self.hmi_writable:
            instance, _, path = name.partition(".")
            if machine.is_program_variable(name) and \
                    machine.program.instance(instance).is_constant(path):
                raise ProjectError(f"{self.path}: error: [hmi] writable: '{name}' is a "
                                   "CONSTANT; the program uses the value it was compiled with")

    def apply_tasks(self, tasks: list[Any]) -> None:
        """Give the configuration's tasks their `[tasks.<name>]` watchdogs; ProjectError
        for a table that names no task of the configuration."""
        by_name = {task.name.upper(): task for task in tasks}
        for key, settings in self.tasks.items():
            task = by_name.get(key)
            if task is None:
                raise ProjectError(f"{self.path}: error: [tasks.{settings.name}]: the "
                                   f"configuration has no task '{settings.name}' (tasks: "
                                   f"{', '.join(t.name for t in tasks)})")
            if settings.watchdog_ns is not None:
                task.watchdog_ns = settings.watchdog_ns
                task.watchdog_sensitivity = settings.sensitivity

    @property
    def plant(self) -> dict[str, Any]:
        """The settings of the unnamed plant (`[plant] model = ...`); {} for a project
        without one (none, or named plants only)."""
        return self.plants.get("", {})

    def named_plants(self) -> bool:
        """Whether the plants are named (`[plant.<name>]`), their signals `<name>.<signal>`."""
        return "" not in self.plants and bool(self.plants)

    def couplings(self, program: Any) -> list[Any]:
        """One plant coupling per plant the `[plant]` tables and the channel tables
        describe, in the project file's order ([] without a plant)."""
        return _couplings(self, program) if self.plants else []

    def coupling(self, program: Any) -> Any:
        """The plant coupling of a project of one plant (None without a plant); the list
        of `couplings` for a project of several."""
        couplings = self.couplings(program)
        if len(couplings) > 1:
            return couplings
        return couplings[0] if couplings else None


def find_project(target: str) -> Optional[Path]:
    """The project file a run target names: a `stplc.toml`, or a directory holding one."""
    p = Path(target)
    if p.name == PROJECT_FILE and names_file(p):
        return p
    if names_folder(p) and names_file(p / PROJECT_FILE):
        return p / PROJECT_FILE
    return None


def line_of(path: Path, table: str, key: Optional[str] = None) -> int:
    """The line of `key` in `[table]` of a TOML file (of the table's header without a
    key), to locate a message; 1 where it is not found."""
    try:
        current = ""
        for n, text in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            header = re.match(r"\s*\[\s*([^\]]+?)\s*\]", text)
            if header:
                current = header.group(1)
                if key is None and current == table:
                    return n
            elif key is not None and current == table and \
                    re.match(rf"\s*{re.escape(key)}\s*=", text):
                return n
    except (OSError, UnicodeDecodeError):
        pass
    return 1


def _target(path: Path, value: Any) -> str:
    """[project] target: the name of a memory layout (`types.TARGETS`), checked; the
    error points at the key's line."""
    from .semantics.types import TARGETS
    if isinstance(value, str) and value.strip().lower() in TARGETS:
        return value.strip().lower()
    line = line_of(path, "project", "target")
    choices = ", ".join(f'"{name}"' for name in TARGETS)
    raise ProjectError(f"{path}:{line}:1: error: [project] target must be one of {choices} "
                       f"(x64: 64-bit TwinCAT 3 / CODESYS; x86, arm32: 32-bit, 4-byte "
                       f"pointers), not {value!r}")


def load_project(path: Path) -> Project:
    """Read and validate a project file."""
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        line, col, reason = toml_error_place(exc)
        raise ProjectError(f"{path}:{line}:{col}: error: invalid TOML: {reason}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ProjectError(f"{path}: error: cannot read the project file: {exc}") from None
    _only(path, data, "", {"project", "cpu", "tasks", "plant", "trace", "speed_reference",
                           "hmi", *CHANNEL_TABLES})
    project = _table(path, data, "project")
    _only(path, project, "project", {"name", "sources", "scenario", "defines", "strict", "stubs",
                                          "libraries", "target"})
    name = project.get("name", path.parent.name)
    if not isinstance(name, str):
        raise ProjectError(f"{path}: error: [project] name must be a string")
    sources = _sources(path, project.get("sources"))
    result = Project(path, name, sources, _cpu(path, _table(path, data, "cpu")),
                     _tasks(path, _table(path, data, "tasks")))
    result.defines = _defines(path, project.get("defines", []))
    result.strict = project.get("strict", False)
    if not isinstance(result.strict, bool):
        raise ProjectError(f"{path}: error: [project] strict must be true or false")
    result.target = _target(path, project.get("target", "x64"))
    result.stubs = _stubs(path, project.get("stubs", []))
    result.libraries = project.get("libraries", [])
    if not isinstance(result.libraries, list) or \
            not all(isinstance(n, str) and n.strip() for n in result.libraries):
        raise ProjectError(f"{path}: error: [project] libraries must be a list of library "
                           "names (\"Tc2_Utilities\", ...)")
    # A stub folder inside the project is not among its sources (the default: every file).
    stubbed = {Path(f).resolve() for f in result.stubs}
    result.sources = [f for f in result.sources if Path(f).resolve() not in stubbed]
    result.plants = _plants(path, _table(path, data, "plant"))
    for table in CHANNEL_TABLES:
        entries = data.get(table, [])
        if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
            raise ProjectError(f"{path}: error: '{table}' must be a list of tables ([[{table}]])")
        result.channels[table] = entries
    result.speed_reference = _table(path, data, "speed_reference")
    _only(path, result.speed_reference, "speed_reference",
          {"signal", "run", "estop", "estop_when", "target", "run_limits", "stop_limits",
           "estop_limits"})
    hmi = _table(path, data, "hmi")
    _only(path, hmi, "hmi", {"variables", "units", "writable", "opcua"})
    result.hmi_opcua = _opcua_settings(path, hmi.get("opcua", {}))
    units = hmi.get("units", {})
    if not isinstance(units, dict) or not all(isinstance(u, str) for u in units.values()):
        raise ProjectError(f"{path}: error: [hmi] units must be a table of variable = \"unit\"")
    variables = hmi.get("variables", [])
    if not isinstance(variables, list) or not all(isinstance(v, str) for v in variables):
        raise ProjectError(f"{path}: error: [hmi] variables must be a list of names")
    result.hmi_variables = variables
    unknown = sorted(set(units) - set(variables))
    if unknown:
        raise ProjectError(f"{path}: error: [hmi] units: '{unknown[0]}' is not one of the "
                           "[hmi] variables")
    result.hmi_units = dict(units)
    writable = hmi.get("writable", [])
    if not isinstance(writable, list) or not all(isinstance(w, str) for w in writable):
        raise ProjectError(f"{path}: error: [hmi] writable must be a list of variable names")
    unknown = sorted(set(writable) - set(variables))
    if unknown:
        raise ProjectError(f"{path}: error: [hmi] writable: '{unknown[0]}' is not one of the "
                           "[hmi] variables")
    result.hmi_writable = list(writable)
    scenario = project.get("scenario")
    if scenario is not None:
        if not isinstance(scenario, str) or not names_file(path.parent / scenario):
            raise ProjectError(f"{path}: error: [project] scenario: no file '{scenario}' in "
                               f"{path.parent}")
        result.scenario = str(path.parent / scenario)
    trace = _table(path, data, "trace")
    _only(path, trace, "trace", {"signals", "period"})
    if "signals" in trace:
        if not isinstance(trace["signals"], list) or not all(isinstance(s, str) for s in trace["signals"]):
            raise ProjectError(f"{path}: error: [trace] signals must be a list of names")
        result.trace_signals = trace["signals"]
    if "period" in trace:
        result.trace_period_ns = _duration(path, "trace", "period", trace["period"])
    return result


MAX_SUBSTEPS = 10_000
"""The most RK4 sub-steps a plant period may take (a plant that needs more is stiffer
than a fixed-step integrator serves: shorten the plant task's period)."""

CHANNEL_TABLES = ("analog_inputs", "analog_outputs", "digital_inputs", "digital_outputs", "encoders")


def _duration(path: Path, table: str, key: str, text: Any) -> int:
    from .frontend.literals import LiteralError, duration_ns

    try:
        if isinstance(text, bool) or not isinstance(text, (str, int, float)):
            raise TypeError(text)
        value = duration_ns(text if "#" in str(text) else f"T#{text}")
    except (LiteralError, IndexError, TypeError):
        raise ProjectError(f"{path}: error: [{table}] {key} '{text}' is not a duration "
                           "(write e.g. \"T#10ms\")") from None
    if value <= 0:
        raise ProjectError(f"{path}: error: [{table}] {key} must be longer than zero, not "
                           f"{text!r}")
    return value


def _plants(path: Path, table: dict) -> dict[str, dict[str, Any]]:
    """The `[plant]` tables: one unnamed plant (`[plant] model = ...`, its own sub-tables
    such as `[plant.equations]`), or named plants, each a sub-table with its own `model`
    (`[plant.tank]`, `[plant.axis]`), in the file's order."""
    if not table:
        return {}
    if "model" in table or not all(isinstance(value, dict) for value in table.values()):
        return {"": _plant(path, table, "plant")}
    plants = {}
    for name, settings in table.items():
        if not name.isidentifier():
            raise ProjectError(f"{path}: error: [plant.{name}]: a plant's name must be an "
                               "identifier (letters, digits, _), as its signals are "
                               f"'{name}.<signal>'")
        plants[name] = _plant(path, settings, f"plant.{name}")
    return plants


def _plant(path: Path, table: dict, where: str) -> dict[str, Any]:
    """One plant's settings, checked; `where` names its table (`plant`, `plant.tank`)."""
    _only(path, table, where, {"model", "params", "parameters", "task", "substeps", "initial",
                               "inputs", "equations"})
    if not isinstance(table.get("parameters", {}), dict):
        raise ProjectError(f"{path}: error: [{where}] parameters must be a table of "
                           "parameter = value (changes to the params file's set)")
    if "model" not in table:
        raise ProjectError(f"{path}: error: [{where}] model must name the plant model "
                           "(\"winder\", \"equations\", \"file.py:Class\", ...)")
    try:
        check_model(table.get("model"), path.parent)
    except PlantModelError as exc:
        raise ProjectError(f"{path}: error: {_relabel(str(exc), where)}") from None
    if not isinstance(table.get("task"), str):
        raise ProjectError(f"{path}: error: [{where}] task must name the task that steps "
                           "the plant")
    substeps = table.get("substeps", 1)
    if not (substeps == "auto" or (_whole(substeps) and 1 <= substeps <= MAX_SUBSTEPS)):
        raise ProjectError(f"{path}: error: [{where}] substeps must be a whole number from 1 "
                           f"to {MAX_SUBSTEPS:,} or \"auto\", not {substeps!r}")
    out = dict(table)
    if "params" in out:
        params = path.parent / str(out["params"])
        if not names_file(params):
            raise ProjectError(f"{path}: error: [{where}] params: no file '{out['params']}' "
                               f"in {path.parent}")
        out["params"] = params
    for key in ("initial", "inputs"):
        values = out.get(key, {})
        if not isinstance(values, dict) or \
                not all(isinstance(v, (int, float)) for v in values.values()):
            raise ProjectError(f"{path}: error: [{where}] {key} must be a table of numbers")
    return out


def _relabel(message: str, where: str) -> str:
    """A plant model's message, worded after `[plant] ...`, for the table `where` names
    (`[plant.tank] parameters: ...`)."""
    return re.sub(r"^\[plant(?=[\].])", f"[{where}", message)


def _couplings(project: Project, program: Any) -> list[Any]:
    """Build every plant, its integrator settings and its channels; every mistake names
    the project file and the entry."""
    from .plant_runner import PlantCoupling

    path = project.path
    named = project.named_plants()
    built = {name: _built_plant(project, name, settings)
             for name, settings in project.plants.items()}
    channels = _channels(project, program, {name: b.plant for name, b in built.items()})
    couplings = []
    for name, settings in project.plants.items():
        where = f"plant.{name}" if name else "plant"
        plant = built[name].plant
        if program.timing is None:         # no CONFIGURATION: nothing but plain scans
            raise ProjectError(f"{path}:{line_of(path, where, 'task')}:1: error: [{where}] "
                               f"task '{settings['task']}': the program declares no "
                               "CONFIGURATION, so no task steps the plant (are its "
                               "[project] sources all there?)")
        task = next((t for t in program.task_model().tasks
                     if t.name.upper() == settings["task"].upper()), None)
        if task is None or task.interval_ns is None:
            raise ProjectError(f"{path}: error: [{where}] task '{settings['task']}' is not a "
                               "cyclic task of the configuration")
        substeps, warnings = _checked_substeps(project, where, settings, built[name],
                                               task.interval_ns / 1e9)
        inputs, outputs = channels[name]
        table_line = line_of(path, where)
        coupling = PlantCoupling(plant, settings["task"], substeps, inputs, outputs,
                                 constant_inputs={k: float(v) for k, v in
                                                  settings.get("inputs", {}).items()},
                                 name=name, origin=Span(str(path), table_line, 1,
                                                        table_line, 1))
        coupling.warnings = warnings
        couplings.append(coupling)
    if project.speed_reference:
        signal = project.speed_reference.get("signal", "v2ref")
        name, _, signal = signal.partition(".") if named else ("", "", signal)
        if name not in built:
            raise ProjectError(f"{path}: error: [speed_reference] signal "
                               f"'{project.speed_reference.get('signal')}' names no plant "
                               f"(write <plant>.<input>; plants: {', '.join(built)})")
        params = built[name].params
        if params is None or not hasattr(params, "v2_max"):
            raise ProjectError(f"{path}: error: [speed_reference] drives the winder's v2ref; "
                               f"the plant {project.plants[name]['model']!r} has no top "
                               "speed v2_max")
        coupling = couplings[list(built).index(name)]
        coupling.sources.append(_speed_reference(project, coupling.plant, params, program,
                                                 signal))
    return couplings


def _built_plant(project: Project, name: str, settings: dict[str, Any]) -> Any:
    """A plant built from its settings, its `initial` states and `inputs` checked."""
    path, where = project.path, f"plant.{name}" if name else "plant"
    try:
        built = plant_factory(settings["model"], path.parent, path)(settings)
    except PlantModelError as exc:
        raise ProjectError(f"{path}: error: {_relabel(str(exc), where)}") from None
    plant = built.plant
    x0 = plant.initial_state()
    if settings.get("initial") and getattr(plant, "steps_itself", False):
        label = getattr(plant, "label", "model.fmu")
        raise ProjectError(f"{path}: error: [{where}] initial: {label} steps itself (a "
                           "co-simulation FMU) and its states, the FMU's outputs, cannot be "
                           "set; give its start values as parameters, or run it as model "
                           f"exchange (\"{label}:me\")")
    for state, value in settings.get("initial", {}).items():
        if state not in plant.states:
            raise ProjectError(f"{path}: error: [{where}] initial: the plant has no state "
                               f"'{state}' (states: {', '.join(plant.states)})")
        x0[plant.states.index(state)] = float(value)
    plant.initial_state = lambda x0=x0: list(x0)
    for signal in settings.get("inputs", {}):
        if signal not in plant.inputs:
            raise ProjectError(f"{path}: error: [{where}] inputs: the plant has no input "
                               f"'{signal}' (inputs: {', '.join(plant.inputs)})")
    return built


def _channels(project: Project, program: Any,
              plants: dict[str, Any]) -> dict[str, tuple[list[Any], list[Any]]]:
    """The channel tables' channels, (inputs, outputs) per plant: a channel's `signal` is
    one of the unnamed plant's, or `<plant>.<signal>` of a named one."""
    from .io import (AnalogInput, AnalogOutput, DelayedInput, DelayedOutput, DigitalInput,
                     DigitalOutput, Encoder)

    path = project.path
    named = project.named_plants()
    signals = {f"{name}.{s}" if named else s: (name, s) for name, plant in plants.items()
               for s in (*plant.states, *plant.inputs, *plant.outputs)}
    known = ", ".join(sorted(signals))
    kinds = {"analog_inputs": AnalogInput, "analog_outputs": AnalogOutput,
             "digital_inputs": DigitalInput, "digital_outputs": DigitalOutput,
             "encoders": Encoder}
    out: dict[str, tuple[list[Any], list[Any]]] = {name: ([], []) for name in plants}
    used: list[tuple[str, Any, str]] = []     # (entry, channel, signal) so far
    for table, entries in project.channels.items():
        for i, entry in enumerate(entries):
            where = f"[[{table}]] #{i + 1}"
            given = entry.get("signal")
            if given is None:
                raise ProjectError(f"{path}: error: {where}: missing key 'signal' (signals: "
                                   f"{known})")
            if not isinstance(given, str):
                raise ProjectError(f"{path}: error: {where}: signal must be the name of a "
                                   f"plant signal (\"t1\"), not {given!r}")
            if given not in signals:
                raise ProjectError(f"{path}: error: {where}: unknown signal '{given}' "
                                   f"(signals: {known})")
            name, signal = signals[given]
            is_output = table in ("analog_outputs", "digital_outputs")
            if is_output and signal not in plants[name].inputs:
                raise ProjectError(f"{path}: error: {where}: '{given}' is not a plant input")
            try:
                arguments = _channel_arguments({**entry, "signal": signal}, kinds[table],
                                               extra=("delay",))
                delay = entry.get("delay", 0)
                if not _whole(delay) or delay < 0:
                    raise ValueError(f"delay must be a whole number of plant steps >= 0, "
                                     f"not {delay!r}")
                channel = kinds[table](**arguments)
                for address in channel.addresses:     # its own, and a card's status word
                    program.image.field.read_address(address)
                if delay:
                    # A communications link: a pure delay of `delay` plant steps.
                    channel = DelayedOutput(channel, delay, 0.0) if is_output \
                        else DelayedInput(channel, delay)     # (nothing sent yet)
            except (TypeError, ValueError, KeyError) as exc:
                raise ProjectError(f"{path}: error: {where}: {exc}") from None
            # Two channels on one address, or on overlapping bytes, would overwrite each
            # other (an input) or drive two signals from one output.
            for other_where, other, other_signal in used:
                clash = next(((mine, theirs) for mine in channel.addresses
                              for theirs in other.addresses if _overlap(mine, theirs)), None)
                if clash is not None:
                    verb = "drives" if channel.direction == "out" else "carries"
                    mine, theirs = (f"status {a}" if a == getattr(c, "status", None) else a
                                    for a, c in zip(clash, (channel, other)))
                    raise ProjectError(f"{path}: error: {where}: {mine} overlaps "
                                       f"{theirs} of {other_where}, which already "
                                       f"{verb} '{other_signal}'")
            used.append((where, channel, given))
            out[name][1 if is_output else 0].append(channel)
    return out


def _checked_substeps(project: Project, where: str, settings: dict[str, Any], built: Any,
                      dt: float) -> tuple[int, list[str]]:
    """The step-size check at start-up: RK4 at the task period `dt` against the plant's
    fastest mode at its initial state and at the model's operating points (the winder's:
    top speed). The sub-steps to use (`substeps = "auto"`: as many as the check asks),
    and a warning when the given number is too few."""
    from plant.integrators import stability_report

    from .plant_runner import plant_fault

    path, plant = project.path, built.plant
    substeps = settings.get("substeps", 1)
    u = {name: 0.0 for name in plant.inputs} | dict(settings.get("inputs", {}))
    points = [(plant.initial_state(), u)]
    for states, point_inputs in built.operating_points:
        # States a point does not give (the winder's radius, with build-down) keep their
        # initial values, inputs their held ones.
        try:
            at = plant.state_vector({**dict(zip(plant.states, plant.initial_state())),
                                     **states})
        except ValueError as exc:
            raise ProjectError(f"{path}: error: [{where}] model: operating point: "
                               f"{exc}") from None
        points.append((at, {**u, **point_inputs}))
    try:
        reports = [stability_report(plant, x, point_u, dt) for x, point_u in points]
    except Exception as exc:     # a project's own derivative failed
        fault = plant_fault(plant, 0.0, exc)
        raise ProjectError(f"{path}: error: [{where}] model: the step-size check at the "
                           f"initial state and operating points failed: "
                           f"{fault.message.split(': ', 1)[1]}"
                           + (f" ({Path(fault.span.file).name}:{fault.span.line})"
                              if fault.span else "")) from None
    needed = max(r.suggested_substeps for r in reports)
    if substeps == "auto":
        if needed > MAX_SUBSTEPS:
            worst = max(reports, key=lambda r: r.lambda_dt)
            raise ProjectError(f"{path}: error: [{where}] substeps = \"auto\" would take "
                               f"{needed:,} sub-steps, more than {MAX_SUBSTEPS:,}: {worst}; "
                               "step the plant in a faster task")
        return needed, []
    if substeps < needed:
        worst = max(reports, key=lambda r: r.lambda_dt)
        return substeps, [f"{path}: warning: [{where}] substeps = {substeps} is too few: "
                          f"{worst}"]
    return substeps, []


def _speed_reference(project: Project, plant: Any, params: Any, program: Any,
                     signal: str) -> Any:
    """The S-curve generator of `[speed_reference]`, driving the plant input `signal`."""
    from plant.scurve import SCurve, SCurveLimits

    from .machine import SpeedReference

    path = project.path
    table = project.speed_reference
    if signal not in plant.inputs:
        raise ProjectError(f"{path}: error: [speed_reference] signal '{signal}' is not a plant "
                           f"input (inputs: {', '.join(plant.inputs)})")
    limits = []
    for key in ("run_limits", "stop_limits", "estop_limits"):
        given = table.get(key)
        if not isinstance(given, dict) or set(given) - {"a_max", "j_max"} or len(given) != 2:
            raise ProjectError(f"{path}: error: [speed_reference] {key} must be "
                               "{ a_max = ..., j_max = ... } (m/s², m/s³)")
        try:
            limits.append(SCurveLimits(params.v2_max, float(given["a_max"]), float(given["j_max"])))
        except (TypeError, ValueError) as exc:
            raise ProjectError(f"{path}: error: [speed_reference] {key}: {exc}") from None
    target = table.get("target", params.v2_max)
    if isinstance(target, dict):
        # The drive's speed setpoint input, written by the PLC through an analog output.
        from .io import AnalogOutput

        try:
            target = AnalogOutput(signal="target", **_channel_arguments(
                target, AnalogOutput, given=("signal", "clamp")))
            program.image.field.read_address(target.address)
        except (TypeError, ValueError, KeyError) as exc:
            raise ProjectError(f"{path}: error: [speed_reference] target: {exc}") from None
    elif isinstance(target, bool) or not isinstance(target, (int, float)) \
            or not 0 <= target <= params.v2_max:
        raise ProjectError(f"{path}: error: [speed_reference] target must be a speed between 0 "
                           f"and v2_max = {params.v2_max} m/s, or the analog output of the "
                           "speed setpoint: { address = \"%QW2\", range = [0.0, 50.0], "
                           "raw = [0, 32767] }")
    else:
        target = float(target)
    for key in ("run", "estop"):
        if key in table:
            if not isinstance(table[key], str):
                raise ProjectError(f"{path}: error: [speed_reference] {key} must be the "
                                   f"address of a command bit such as \"%QX8.0\", not "
                                   f"{table[key]!r}")
            try:
                program.image.field.read_address(table[key])
            except (ValueError, TypeError) as exc:
                raise ProjectError(f"{path}: error: [speed_reference] {key}: {exc}") from None
    if "run" not in table:
        raise ProjectError(f"{path}: error: [speed_reference] run must give the address of "
                           "the run command bit (e.g. \"%IX0.1\")")
    estop_when = table.get("estop_when", True)
    if not isinstance(estop_when, bool):
        raise ProjectError(f"{path}: error: [speed_reference] estop_when must be true or "
                           f"false (the value of the estop bit that stops), not {estop_when!r}")
    return SpeedReference(SCurve(*limits), signal, table["run"], target,
                          table.get("estop"), estop_when)


def _opcua_settings(path: Path, table: Any) -> dict[str, Any]:
    """`[hmi.opcua]`: security = "None" | "Basic256Sha256", certificate and private_key
    (paths relative to the project; made self-signed if missing), users = { name =
    "ENVIRONMENT_VARIABLE" } (each user's password is read from that variable, so it is
    never written in the project). Paths are resolved; passwords are not read here."""
    if not isinstance(table, dict):
        raise ProjectError(f"{path}: error: [hmi.opcua] must be a table")
    _only(path, table, "hmi.opcua", {"security", "certificate", "private_key", "users"})
    out: dict[str, Any] = {"security": table.get("security", "None")}
    if out["security"] not in ("None", "Basic256Sha256"):
        raise ProjectError(f"{path}: error: [hmi.opcua] security must be \"None\" or "
                           "\"Basic256Sha256\"")
    for key, default in (("certificate", "opcua_server_cert.der"),
                         ("private_key", "opcua_server_key.pem")):
        value = table.get(key, default)
        if not isinstance(value, str):
            raise ProjectError(f"{path}: error: [hmi.opcua] {key} must be a file path")
        out[key] = path.parent / value
    users = table.get("users", {})
    if not isinstance(users, dict) or not all(isinstance(v, str) for v in users.values()):
        raise ProjectError(f"{path}: error: [hmi.opcua] users must be a table of user = "
                           "\"ENVIRONMENT_VARIABLE\" (the variable holds the password)")
    out["users"] = dict(users)
    return out


# A channel entry's TOML keys that are not the channel class's own argument names.
_RENAMED = {"type": ("type_name",), "noise": ("noise_std",), "filter": ("filter_tau",),
            "range": ("eng_min", "eng_max"), "raw": ("raw_min", "raw_max")}


def _channel_arguments(entry: dict, kind: type, given: tuple[str, ...] = (),
                       extra: tuple[str, ...] = ()) -> dict:
    """TOML keys of a channel entry → the keyword arguments of the channel class `kind`
    (`given`: arguments the caller supplies itself; `extra`: keys it takes out itself,
    such as a link's delay). ValueError names an unknown or missing key and a range
    that is not a pair."""
    import inspect

    parameters = {name: p for name, p in inspect.signature(kind).parameters.items()
                  if name not in given and name != "rng"}
    keys = {toml for toml, names in _RENAMED.items() if names[0] in parameters}
    keys |= {name for name in parameters if not any(name in n for n in _RENAMED.values())}
    keys |= set(extra)
    unknown = sorted(set(entry) - keys)
    if unknown:
        raise ValueError(f"unknown key '{unknown[0]}' (known: {', '.join(sorted(keys))})")
    args = {key: value for key, value in entry.items() if key not in extra}
    for toml, names in _RENAMED.items():
        if toml not in args:
            continue
        value = args.pop(toml)
        if len(names) == 2:
            if not isinstance(value, list) or len(value) != 2 or \
                    not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                            for v in value):
                raise ValueError(f"{toml} must be a pair of numbers [min, max], not {value!r}")
            args.update(zip(names, value))
        else:
            args[names[0]] = value
    for name, p in parameters.items():
        if p.default is inspect.Parameter.empty and name not in args:
            toml = next((t for t, names in _RENAMED.items() if name in names), name)
            raise ValueError(f"missing key '{toml}'")
    return args


def _overlap(first: str, second: str) -> bool:
    """Whether two channel addresses share a bit of the image (two bits of one byte do
    not: each is its own)."""
    from .runtime.image import address_bits

    (area_a, bits_a), (area_b, bits_b) = address_bits(first), address_bits(second)
    return area_a == area_b and bits_a.start < bits_b.stop and bits_b.start < bits_a.stop


def _whole(value: Any) -> bool:
    """An integer written as one (TOML's true and false are not numbers here)."""
    return isinstance(value, int) and not isinstance(value, bool)


def _only(path: Path, table: dict, where: str, allowed: set[str]) -> None:
    unknown = sorted(set(table) - allowed)
    if unknown:
        place = f"[{where}] " if where else ""
        raise ProjectError(f"{path}: error: {place}unknown key '{unknown[0]}' "
                           f"(known: {', '.join(sorted(allowed))})")


def _table(path: Path, data: dict, key: str) -> dict:
    value = data.get(key, {})
    if not isinstance(value, dict):
        raise ProjectError(f"{path}: error: '{key}' must be a table ([{key}])")
    return value


def _stubs(path: Path, value: Any) -> dict[str, str]:
    """`[project] stubs`: folders of library declarations (see `stubs`), each file with
    the library it is a stub of."""
    from .stubs import stub_sources

    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ProjectError(f"{path}: error: [project] stubs must be a list of folder names")
    folders = []
    for name in value:
        folder = path.parent / name
        if not names_folder(folder):
            raise ProjectError(f"{path}: error: [project] stubs: no folder '{name}' in "
                               f"{path.parent}")
        folders.append(folder)
    return stub_sources(folders, source_files)


def _sources(path: Path, value: Any) -> list[str]:
    base = path.parent
    if value is None:
        found = source_files(base)
        if not found:
            raise ProjectError(f"{path}: error: no [project] sources given and no .st files "
                               f"in {base}")
        return found
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value) or not value:
        raise ProjectError(f"{path}: error: [project] sources must be a list of file names")
    out = []
    for name in value:
        source = base / name
        if not names_file(source) and not names_folder(source):
            raise ProjectError(f"{path}: error: [project] sources: no file '{name}' in {base}")
        out.append(str(source))
    return out


def _defines(path: Path, value: Any) -> dict[str, Optional[str]]:
    from .frontend.conditional import define_from_text

    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ProjectError(f"{path}: error: [project] defines must be a list of names "
                           "(\"SIMULATION\", or \"NAME=VALUE\" for hasvalue)")
    out: dict[str, Optional[str]] = {}
    for entry in value:
        try:
            name, given = define_from_text(entry)
        except ValueError as exc:
            raise ProjectError(f"{path}: error: [project] defines: {exc}") from None
        if name in out:
            raise ProjectError(f"{path}: error: [project] defines: '{entry}' defines "
                               f"{name} a second time")
        out[name] = given
    return out


def _cpu(path: Path, table: dict) -> CostProfile:
    settings = dict(table)
    base_name = settings.pop("profile", "default")
    if not isinstance(base_name, str) or base_name not in PROFILES:
        raise ProjectError(f"{path}: error: [cpu] profile '{base_name}' is not one of "
                           f"{', '.join(PROFILES)}")
    if not settings:
        return PROFILES[base_name]
    try:
        return CostProfile.from_mapping(f"{base_name} (project)", settings, PROFILES[base_name])
    except ValueError as exc:
        raise ProjectError(f"{path}: error: [cpu] {exc}") from None


def _tasks(path: Path, table: dict) -> dict[str, TaskSettings]:
    out: dict[str, TaskSettings] = {}
    for name, settings in table.items():
        if not isinstance(settings, dict):
            raise ProjectError(f"{path}: error: [tasks.{name}] must be a table")
        _only(path, settings, f"tasks.{name}", {"watchdog", "sensitivity"})
        task = TaskSettings(name=name)
        if "watchdog" in settings:
            task.watchdog_ns = _duration(path, f"tasks.{name}", "watchdog", settings["watchdog"])
        sensitivity = settings.get("sensitivity", 1)
        if not _whole(sensitivity) or sensitivity < 1:
            raise ProjectError(f"{path}: error: [tasks.{name}] sensitivity must be a whole "
                               "number >= 1")
        task.sensitivity = sensitivity
        out[name.upper()] = task
    return out
