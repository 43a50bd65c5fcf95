"""The run of a scenario: its project's machine built and bound (`prepare_scenario`,
`bind_scenario`), the virtual time advanced sample step by sample step with the actions
applied and the signals sampled (`run_bound`), the expectations checked, a failing run's
trace written, and the outcome as a `ScenarioResult`.

Owns the timeline and the sampling. It must not check values itself (that is
`expectations`) nor resolve names or convert values (that is `binding`).
"""

from __future__ import annotations

import csv
import getpass
import math
import os
import re
import tempfile
import time
from dataclasses import dataclass, field
from itertools import islice
from pathlib import Path
from typing import Any, Callable, Optional

import numpy as np

from ..runtime.faults import PlcFault
from ..runtime.program import VariableReader
from ..runtime.scheduler import INFINITY, Observer
from .binding import ScenarioBinding
from .expectations import (Failure, check_expectation, check_golden, check_scans,
                           _record_golden)
from .file import Scenario, ScenarioError, load_scenario
from .text import duration_text, time_text


@dataclass
class ScenarioResult:
    """The outcome of one scenario run."""

    name: str
    path: Path
    passed: bool
    failures: list[Failure]
    duration_s: float                    # virtual time run
    trace_path: Optional[Path] = None    # the recorded signals, written on failure
    host_s: float = 0.0                  # wall time the run took
    times: list[float] = field(default_factory=list)               # the sample times, s
    samples: dict[str, list[float]] = field(default_factory=dict)  # signal -> samples
    fault: Optional[PlcFault] = None     # the run-time fault that ended the run, if any


def run_scenario(path: str | Path, project_dir: Optional[str | Path] = None,
                 trace_dir: Optional[str | Path] = None,
                 update_golden: bool = False,
                 trace_name: Optional[str] = None,
                 record_traced: bool = False) -> ScenarioResult:
    """Run a scenario on its project's machine and check its expectations.

    With `update_golden`, each matches_trace expectation writes the run's samples of its
    signals to its golden trace instead of comparing (the other expectations still
    count).

    The project is `project_dir`, by default `default_project_dir(path)`. On failure the
    recorded signals are written as `<trace_dir>/<trace_name>` (default: a
    `stplc-scenarios-<user>` directory in the system's temporary directory, and the scenario's
    stem + `.csv`). Mistakes raise ScenarioError before anything runs; a PLC fault ends
    the run and is reported as a failure. With `record_traced` (`stplc test`), the
    samples (and a failure's trace) hold every column the project traces besides the
    expectations' signals, so that `stplc plot` draws the whole picture of a failure (at
    the cost of reading them at every sample)."""
    prepared = prepare_scenario(path, project_dir, update_golden, record_traced)
    return run_bound(*prepared, trace_dir, update_golden, trace_name=trace_name)


def default_project_dir(path: str | Path) -> Path:
    """The project a scenario file runs on unless told otherwise: its grand-parent when
    the file is in a `scenarios/` directory, else its own directory."""
    here = Path(path).resolve().parent
    return here.parent if here.name == "scenarios" else here


def prepare_scenario(path: str | Path, project_dir: Optional[str | Path] = None,
                     update_golden: bool = False, record_traced: bool = False) -> tuple:
    """Load a scenario, its project's program and machine, and resolve every name it
    uses: what `run_scenario` runs, and how `stplc test` finds every mistake before it
    runs anything (`record_traced`: see `run_scenario`). Raises ScenarioError."""
    from ..machine import Machine
    from ..project import ProjectError, find_project, load_project
    from ..diagnostics import render_all
    from ..runtime.program import LoadError, load
    from ..runtime.tasks import TaskError

    scenario = load_scenario(path)
    path = scenario.path
    if project_dir is None:
        project_dir = default_project_dir(path)
    project_file = find_project(str(project_dir))
    if project_file is None:
        raise ScenarioError(f"{path}: error: no stplc.toml in {project_dir} (the project the "
                            "scenario runs on)")
    try:
        project = load_project(project_file)
        scenario.apply_to_project(project)
        program = load(project.sources, timing="virtual", profile=project.cpu,
                       defines=project.defines, strict=project.strict, stubs=project.stubs,
                       libraries=project.libraries, target=project.target)
        machine = Machine(program, project.couplings(program))
    except ProjectError as exc:
        raise ScenarioError(scenario.located_project_error(str(exc))) from None
    except LoadError as exc:
        # The compiler's own located messages (errors only: a warning is no reason).
        errors = [d for d in exc.result.diagnostics if d.is_error]
        raise ScenarioError(render_all(errors, exc.result.sources) + "\n  = note: the "
                            f"program of the project that {path} runs on") from None
    except TaskError as exc:        # a task's declaration, which only a run reads
        raise ScenarioError(f"{exc.span}: error: {exc.message}") from None
    except PlcFault as fault:       # the plant fails at its initial state
        raise ScenarioError(fault.render()) from None
    except ValueError as exc:
        raise ScenarioError(f"{project_file}: error: {exc}") from None
    try:
        project.apply_tasks(program.task_model().tasks)
        project.check_columns(machine)
    except ProjectError as exc:
        raise ScenarioError(str(exc)) from None
    if record_traced:
        traced = project.trace_signals or [name for name, _ in machine.columns()]
        scenario.record = list(dict.fromkeys([*scenario.record, *traced]))

    return bind_scenario(scenario, machine, update_golden)


def bind_scenario(scenario: Scenario, machine: Any, update_golden: bool = False) -> tuple:
    """Resolve a loaded scenario's names against a machine (which `stplc run` builds
    with its own trace); `run_bound(*bind_scenario(...))` runs it. Raises ScenarioError."""
    def fail(where: str, message: str) -> ScenarioError:
        return ScenarioError(f"{scenario.path}: error: {where}: {message}")

    plant_ns = machine.sample_period_ns
    if plant_ns is None:
        raise fail("[scenario]", "the program has no periodic task to sample the run")
    sample = scenario.sample_ns or plant_ns
    if sample % plant_ns:
        raise fail("[scenario]", f"sample = {duration_text(sample)} is not a multiple of the plant "
                   f"task's period ({duration_text(plant_ns)})")
    binding = ScenarioBinding(scenario, machine, fail, update_golden)
    return scenario, binding, sample, plant_ns


def run_bound(scenario: Scenario, binding: ScenarioBinding, sample: int, plant_ns: int,
              trace_dir: Optional[str | Path] = None, update_golden: bool = False,
              observer: Optional[Callable[[int, Optional[str]], None]] = None,
              trace_name: Optional[str] = None) -> ScenarioResult:
    """Run a bound scenario (see bind_scenario); the machine's trace is closed at the end,
    also when a fault or Ctrl-C ends the run. `observer(now_ns, step)`, if given, is
    called after every sample step with the virtual time and the last action applied (a
    monitor's hook: it may pause, or raise to stop the run). A failing run's trace is
    saved as in run_scenario."""
    try:
        # One watchdog for the whole run rather than one per sample step: arming it is
        # two system calls, which at every 10 ms step cost a tenth of the run.
        with binding.machine.program.watchdog:
            return _run(scenario, binding, sample, plant_ns, trace_dir, update_golden,
                        observer, trace_name)
    finally:
        binding.machine.close()


def _run(scenario: Scenario, binding: ScenarioBinding, sample: int, plant_ns: int,
         trace_dir: Optional[str | Path], update_golden: bool = False,
         observer: Optional[Callable[[int, Optional[str]], None]] = None,
         trace_name: Optional[str] = None) -> ScenarioResult:
    machine = binding.machine
    forced = binding.forced
    plant_step = machine.plant_step

    def forcing_plant_step(now_ns: int, runners: Optional[tuple] = None) -> None:
        # Outputs forced before the plant reads them; inputs after the A/D sampled them.
        for write in forced.values():
            write()
        plant_step(now_ns, runners)
        for write in forced.values():
            write()

    if binding.may_force:
        machine.plant_step = forcing_plant_step  # looked up on the machine at each interrupt
    advance = machine.advancer()

    scan_tasks = {e.task.upper(): binding._task(e.task)
                  for e in scenario.expectations if e.kind == "max_scan_time"}
    seen_cycles = {name: 0 for name in scan_tasks}
    seen_stats = {name: task.stats for name, task in scan_tasks.items()}   # a restart's anew
    scans: dict[str, list[tuple[int, int]]] = {name: [] for name in scan_tasks}  # (t, exec)

    times: list[float] = []
    # The values as read (BOOL, integers, REAL), made floats once after the run; the
    # variables of one instance are read together, a tuple of them per sample.
    groups = _column_groups(binding.columns)
    read_values: list[list[Any]] = [[] for _ in groups]
    columns = [(read, samples.append) for (read, _), samples in zip(groups, read_values)]
    pending = list(zip(scenario.actions, binding.writes))
    ramps: list[dict[str, Any]] = []
    fault: Optional[PlcFault] = None
    step: Optional[str] = None
    steps = scenario.duration_ns // sample + 1
    end = steps * sample
    reached = 0           # the last sample instant passed: where a fault is reported

    def act(now: int) -> None:
        """The actions due at `now`, and the ramps' values then."""
        nonlocal step, ramps
        while pending and pending[0][0].at_ns <= now:
            action, writes = pending.pop(0)
            step = action.describe()
            for write in writes:
                write()
            if action.ramp is not None:
                ramp = dict(action.ramp, start_ns=now, start=float(action.ramp["read"]()))
                ramps = [r for r in ramps if r["target"] != ramp["target"]] + [ramp]
        if ramps:
            for ramp in ramps:
                share = min(1.0, (now - ramp["start_ns"]) / ramp["over_ns"])
                ramp["write"](ramp["start"] + (ramp["to"] - ramp["start"]) * share)
            ramps = [r for r in ramps if now - r["start_ns"] < r["over_ns"]]

    def record(at: int) -> None:
        """The sample of the step that ends at `at` (the machine as it is then)."""
        stamp = at - plant_ns               # the latest plant step of this sample step
        times.append(stamp / 1e9)
        for read, append in columns:
            append(read())
        for name, task in scan_tasks.items():
            if task.stats is not seen_stats[name]:      # restarted: statistics from zero
                seen_stats[name], seen_cycles[name] = task.stats, 0
            new = task.stats.cycles - seen_cycles[name]
            seen_cycles[name] = task.stats.cycles
            recent = task.stats.exec.recent
            for value in islice(recent, max(0, len(recent) - new), None):
                scans[name].append((stamp, value))   # scan start within this step

    def boundary(at: int) -> float:
        """Between two sample steps: record the one that ended, let the observer see it,
        act for the next; the next boundary."""
        nonlocal reached
        reached = at
        record(at)
        if observer is not None:
            observer(at, step)
        act(at)
        return at + sample if at + sample < end else INFINITY

    scheduler = machine.program.scheduler if machine.program.timing is not None else None
    started = time.perf_counter()
    act(0)
    try:
        if scheduler is not None:
            # One run, the scheduler calling at each sample instant, inside a scan that
            # lasts across it too (in slices, the scan would finish first and the sample
            # and the actions would come late).
            base = scheduler.position_ns     # where the machine's time stands now
            scheduler.observe(Observer(base + sample, lambda at: base + boundary(at - base))
                              if end > sample else None)
            try:
                advance(end, 0)
            finally:
                scheduler.observe(None)
        else:
            for at in range(sample, end, sample):
                advance(sample, 0)
                boundary(at)
            advance(sample, 0)
        reached = end
        record(end)
        if observer is not None:
            observer(end, step)
    except PlcFault as exc:
        fault = exc
    fault_ns = reached
    host_s = time.perf_counter() - started
    values = _column_values(binding.columns, groups, read_values)

    failures: list[Failure] = []
    arrays: dict[str, np.ndarray] = {}      # each checked signal's samples, made once
    time_array = np.array(times)
    for e in scenario.expectations:
        if e.kind == "no_fault":
            continue
        if e.kind == "max_scan_time":
            failure = check_scans(e, scans[e.task.upper()])
        elif e.kind == "matches_trace":
            failure = _record_golden(e, times, values) if update_golden else \
                check_golden(e, times, values)
        else:
            if e.signal not in arrays:
                arrays[e.signal] = np.array(values[e.signal])
            failure = check_expectation(e, time_array, arrays[e.signal])
        if failure is not None:
            failures.append(failure)
    if fault is not None:
        declared = any(e.kind == "no_fault" for e in scenario.expectations)
        label = "no_fault" if declared else "fault"
        failures.append(Failure(label, fault_ns / 1e9, fault.render(context=False),
                                f"{label}: the run ended at t = {time_text(fault_ns / 1e9)} s with "
                                f"{fault.render_line()}"))
    result = ScenarioResult(scenario.name, scenario.path, not failures, failures,
                            (times[-1] if times else 0.0), host_s=host_s, times=times,
                            samples=values, fault=fault)
    if failures:
        result.trace_path = _write_trace(trace_dir, trace_name or f"{scenario.path.stem}.csv",
                                         times, values)
    return result


def default_artifacts() -> Path:
    """Where failing scenarios' traces go without `--artifacts`: a folder of the user's
    own in the system's temporary directory (`stplc-scenarios-<user>`), so that users of
    one machine neither share nor overwrite each other's traces."""
    try:
        user = getpass.getuser()
    except (KeyError, OSError):       # no user name (a container's bare uid)
        user = str(os.getuid()) if hasattr(os, "getuid") else "user"
    return Path(tempfile.gettempdir()) / f"stplc-scenarios-{re.sub(r'[^A-Za-z0-9_.-]', '_', user)}"


def _write_trace(trace_dir: Optional[str | Path], name: str, times: list[float],
                 values: dict[str, list[float]]) -> Optional[Path]:
    directory = Path(trace_dir) if trace_dir is not None else default_artifacts()
    target = directory / name
    try:
        directory.mkdir(parents=True, exist_ok=True)
        with open(target, "w", newline="", encoding="utf-8") as f:
            writer = csv.writer(f, lineterminator="\n")
            names = list(values)
            writer.writerow(["time", *names])
            for i, t in enumerate(times):
                writer.writerow([repr(t), *(repr(values[n][i]) for n in names)])
    except OSError:
        return None
    return target


# ==================================================================== sampling

def _column_groups(columns: list[tuple[str, Callable[[], Any]]]
                   ) -> list[tuple[Callable[[], Any], list[str]]]:
    """The sampled columns as (reader, names): the variables of one holder (a program
    instance, the globals) read by one call giving a tuple of them; each other column
    alone, its reader giving its value."""
    by_holder: dict[int, tuple[list[str], list[VariableReader]]] = {}
    groups: list[Any] = []
    for name, read in columns:
        if isinstance(read, VariableReader):
            known = by_holder.get(id(read.holder))
            if known is not None:
                known[0].append(name)
                known[1].append(read)
                continue
            by_holder[id(read.holder)] = entry = ([name], [read])
            groups.append(entry)
        else:
            groups.append(([name], read))
    out = []
    for names, how in groups:
        if isinstance(how, list):
            how = how[0] if len(how) == 1 else VariableReader.combined(how)
        out.append((how, names))
    return out


def _column_values(columns: list[tuple[str, Callable[[], Any]]],
                   groups: list[tuple[Callable[[], Any], list[str]]],
                   read_values: list[list[Any]]) -> dict[str, list[float]]:
    """Each column's samples as floats, in the columns' order, from what each group of
    `_column_groups` read (a value per sample, or a tuple for a group of several)."""
    found: dict[str, list[float]] = {}
    for (_, names), samples in zip(groups, read_values):
        if len(names) == 1:
            found[names[0]] = _floats(samples)
        else:
            for name, column in zip(names, zip(*samples) if samples else [()] * len(names)):
                found[name] = _floats(list(column))
    return {name: found[name] for name, _ in columns}


def _floats(column: list[Any]) -> list[float]:
    """A column of sampled values as floats (see `_float`)."""
    try:
        return list(map(float, column))
    except (TypeError, ValueError):
        return [_float(value) for value in column]


def _float(value: Any) -> float:
    if isinstance(value, bool):
        return 1.0 if value else 0.0
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan
