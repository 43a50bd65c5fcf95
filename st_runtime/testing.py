"""`stplc test`: collect scenario files and ST unit tests, run them, report.

Collection turns command-line paths into test cases:
- a project directory (or its `stplc.toml`): every `scenarios/*.toml` of the project, and
  the ST unit tests among the project's sources;
- a `*.toml` file: one scenario;
- `.st`/`.EXP` files and directories of them: loaded together as one program, each
  `{attribute 'test'}` POU one test.

A path named twice (or a file also under a named directory) gives its tests once. Every
case has an id (`path::name`) that `-k` selects on, and runs to a `CaseResult`
(picklable, so `-j N` can run cases in worker processes). The report is one line per
case, then `N passed, M failed` (`, K skipped`); `write_junit` writes the JUnit XML
that CI systems read. Both show control characters as ST escapes (`$07`, `$N`): a
terminal then shows what the test saw, and the XML stays well-formed.
"""

from __future__ import annotations

import fnmatch
import os
import signal
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Optional, TypeVar
from xml.etree import ElementTree as ET

from .frontend.literals import escape_controls
from .project import PROJECT_FILE, ProjectError, find_project, load_project
from .st_tests import TEST_WATCHDOG_S

T = TypeVar("T")


class CollectionError(Exception):
    """A path that names no tests, or a file that cannot be read as one."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C stopped `run_cases`; `results` holds the cases that had finished, and
    `not_run` counts the others."""

    def __init__(self, results: list["CaseResult"], not_run: int):
        super().__init__()
        self.results = results
        self.not_run = not_run


@dataclass(frozen=True, slots=True)
class Case:
    """One collected test: a scenario file, or one ST test POU of a group of sources."""

    kind: str                      # "scenario" or "st"
    name: str                      # the scenario's name or the test POU's name
    path: str                      # the scenario file, or the file declaring the POU
    sources: tuple[str, ...] = ()  # for ST tests: every file loaded with it
    trace_name: str = ""           # for scenarios: the file a failing run's trace is saved as
    defines: tuple[tuple[str, Optional[str]], ...] = ()   # for ST tests: the project's defines
    stubs: tuple[tuple[str, str], ...] = ()   # for ST tests: the project's library stubs
    libraries: tuple = ()   # for ST tests: [project] libraries, or (name, where) references
    target: Optional[str] = None              # for ST tests: [project] target (memory layout)

    @property
    def id(self) -> str:
        """`path::name`, what `-k` matches and the reports show."""
        return f"{self.path}::{self.name}"


@dataclass(slots=True)
class CaseResult:
    """The outcome of one case."""

    case: Case
    status: str                                   # "passed", "failed" or "skipped"
    seconds: float = 0.0
    problems: list[str] = field(default_factory=list)
    detail: str = ""                              # e.g. "21 scans" or the trace saved


def select(cases: Iterable[Case], pattern: Optional[str]) -> list[Case]:
    """The cases `-k PATTERN` picks: a glob (`*`, `?`, `[`) on the id, else a
    case-insensitive substring of the id."""
    cases = list(cases)
    if not pattern:
        return cases
    p = pattern.lower()
    if any(ch in p for ch in "*?["):
        return [c for c in cases if fnmatch.fnmatchcase(c.id.lower(), p)
                or fnmatch.fnmatchcase(c.name.lower(), p)]
    return [c for c in cases if p in c.id.lower()]


def collect(paths: Iterable[str], update_golden: bool = False) -> list[Case]:
    """The test cases the paths name (see the module docstring). Every scenario is bound
    to its machine here, so a mistake in any of them (an unknown variable, a signal never
    recorded, a missing golden trace unless `update_golden`) stops the session before
    anything runs. Raises CollectionError, ProjectError, ScenarioError, LoadError (ST
    that does not compile) or StTestError."""
    from .loader import is_source, source_files
    scenario_files: list[str] = []
    # sources, defines, stubs, libraries, target
    st_groups: list[tuple[list[str], dict, dict, list, Optional[str]]] = []
    loose_st: list[str] = []
    for raw in _unique(paths, _resolved):
        project_file = find_project(raw)
        p = Path(raw)
        if project_file is not None:
            project = load_project(project_file)
            scenario_dir = project_file.parent / "scenarios"
            scenario_files += sorted(str(f) for f in scenario_dir.glob("*.toml"))
            st_groups.append((list(project.sources), project.defines, project.stubs,
                              project.libraries, project.target))
        elif p.is_file() and p.suffix.lower() == ".toml":
            scenario_files.append(raw)
        elif p.is_file() and (is_source(p) or p.suffix.lower() == ".plcproj"):
            loose_st.append(raw)
        elif p.is_dir():
            if not source_files(p):
                raise CollectionError(f"{raw}: error: the directory holds no {PROJECT_FILE} "
                                      "and no ST files")
            loose_st.append(raw)
        elif not p.exists():
            raise CollectionError(f"{raw}: error: no such file or directory")
        else:
            raise CollectionError(f"{raw}: error: not a scenario (.toml), an ST source "
                                  "(.st, .EXP, a TwinCAT or CODESYS object file, PLCopen "
                                  "XML) or a project directory")
    if loose_st:
        # Loaded as named (the loader reads their TwinCAT project files: the libraries
        # they reference, the library projects among them).
        st_groups.append((_unique(loose_st, _resolved), {}, {}, [], None))
    scenario_files = _unique(scenario_files, _resolved)
    cases = [_scenario_case(f, trace, update_golden)
             for f, trace in zip(scenario_files, _trace_names(scenario_files))]
    for group, defines, stubs, libraries, target in st_groups:
        cases += _st_cases(group, defines, stubs, libraries, target)
    return _unique(cases, lambda c: (c.kind, _resolved(c.path), c.name))


def _unique(items: Iterable[T], key: Callable[[T], object]) -> list[T]:
    """The items in order, without those whose key an earlier one had."""
    seen: set = set()
    kept = []
    for item in items:
        k = key(item)
        if k not in seen:
            seen.add(k)
            kept.append(item)
    return kept


def _resolved(path: str) -> Path:
    return Path(path).resolve()


def _trace_names(scenario_files: list[str]) -> list[str]:
    """The names the traces of these scenarios are saved under when they fail, decided
    before anything runs so that no two are the same: `<stem>.csv`, or
    `<project>.<stem>.csv` where scenarios of several projects share a stem, with `-2`,
    `-3`... added where even that is taken (compared ignoring case, as some file systems
    do)."""
    from .scenario import default_project_dir
    stems = Counter(Path(f).stem.lower() for f in scenario_files)
    taken: set[str] = set()
    names = []
    for f in scenario_files:
        name = Path(f).stem
        if stems[name.lower()] > 1:
            name = f"{default_project_dir(f).name}.{name}"
        unique, n = name, 1
        while unique.lower() in taken:
            n += 1
            unique = f"{name}-{n}"
        taken.add(unique.lower())
        names.append(f"{unique}.csv")
    return names


def _scenario_case(path: str, trace_name: str, update_golden: bool) -> Case:
    from .scenario import prepare_scenario
    scenario = prepare_scenario(path, update_golden=update_golden)[0]
    return Case("scenario", scenario.name, path, trace_name=trace_name)


def _st_cases(sources: list[str], defines: dict, stubs: dict, libraries: list,
              target: Optional[str]) -> list[Case]:
    from .runtime.program import load
    from .st_tests import discover
    program = load(sources, defines=defines, stubs=stubs, libraries=libraries,
                   builtin_tcunit=True, watchdog_s=TEST_WATCHDOG_S, target=target)
    group = {"sources": tuple(sources), "defines": tuple(defines.items()),
             "stubs": tuple(stubs.items()), "libraries": tuple(libraries), "target": target}
    cases = [Case("st", t.name, t.file, **group) for t in discover(program)]
    # TcUnit declares its tests as they run: its cases are known by running it.
    cases += [Case("tcunit", o.test.name, o.test.file, **group)
              for o in _tcunit_outcomes(**group, program=program)]
    return cases


_TCUNIT_RUNS: dict[tuple, list] = {}


def _tcunit_outcomes(sources: tuple, defines: tuple, stubs: tuple, libraries: tuple,
                     target: Optional[str] = None, program=None) -> list:
    """The outcomes of the TcUnit run of a group of sources, run once per process (the
    run at collection serves the cases, which pick their test from it)."""
    from .runtime.program import load
    from .st_tests import run_tcunit, tcunit_programs
    key = (sources, defines, stubs, libraries, target)
    if key not in _TCUNIT_RUNS:
        if program is None:
            program = load(list(sources), defines=dict(defines), stubs=dict(stubs),
                           libraries=libraries, builtin_tcunit=True,
                           watchdog_s=TEST_WATCHDOG_S, target=target)
        instances = tcunit_programs(program)
        _TCUNIT_RUNS[key] = run_tcunit(program, instances) if instances else []
    return _TCUNIT_RUNS[key]


def run_case(case: Case, artifacts: Optional[str] = None,
             update_golden: bool = False) -> CaseResult:
    """Run one case in this process. A scenario's failing trace is saved under
    `artifacts` (default: see scenario.run_scenario); `update_golden` records the golden
    traces of matches_trace expectations instead of comparing."""
    started = time.perf_counter()
    if case.kind == "st":
        result = _run_st_case(case)
    elif case.kind == "tcunit":
        result = _run_tcunit_case(case)
    else:
        result = _run_scenario_case(case, artifacts, update_golden)
    result.seconds = time.perf_counter() - started
    return result


def _run_st_case(case: Case) -> CaseResult:
    from .runtime.program import load
    from .st_tests import discover, run_test
    program = load(list(case.sources), defines=dict(case.defines), stubs=dict(case.stubs),
                   libraries=case.libraries, builtin_tcunit=True, watchdog_s=TEST_WATCHDOG_S,
                   target=case.target)
    test = next(t for t in discover(program) if t.name == case.name)
    outcome = run_test(program, test)
    if outcome.status == "skipped":
        return CaseResult(case, "skipped", detail=test.skip or "")
    scans = f"{outcome.cycles} scan{'s' if outcome.cycles != 1 else ''}"
    problems = outcome.problems()
    if outcome.status == "passed" and not outcome.finished and test.max_cycles > 1:
        scans += ", ended by test_cycles"
    return CaseResult(case, outcome.status, problems=problems, detail=scans)


def _run_tcunit_case(case: Case) -> CaseResult:
    outcomes = _tcunit_outcomes(case.sources, case.defines, case.stubs, case.libraries,
                                case.target)
    outcome = next((o for o in outcomes if o.test.name == case.name), None)
    if outcome is None:    # the sources changed since collection
        return CaseResult(case, "failed", problems=[f"TcUnit ran no test {case.name}"])
    if outcome.status == "skipped":
        return CaseResult(case, "skipped", detail="disabled (TEST('disabled_...'))")
    cycles = f"{outcome.cycles} cycle{'s' if outcome.cycles != 1 else ''}"
    return CaseResult(case, outcome.status, problems=outcome.problems(), detail=cycles)


def _run_scenario_case(case: Case, artifacts: Optional[str], update_golden: bool) -> CaseResult:
    from .scenario import ScenarioError, run_scenario
    try:
        result = run_scenario(case.path, trace_dir=artifacts, update_golden=update_golden,
                              trace_name=case.trace_name or None, record_traced=True)
    except ScenarioError as exc:    # e.g. the file changed since it was collected
        return CaseResult(case, "failed", problems=[str(exc)])
    problems = [str(f) for f in result.failures]
    detail = f"trace saved to {result.trace_path}" if result.trace_path else ""
    return CaseResult(case, "passed" if result.passed else "failed", problems=problems,
                      detail=detail)


def run_cases(cases: list[Case], jobs: int = 1, artifacts: Optional[str] = None,
              on_result=None, update_golden: bool = False) -> list[CaseResult]:
    """Run the cases, `jobs` at a time in worker processes when jobs > 1; results come
    back in collection order, and `on_result` sees each one as soon as it is known in
    that order. Ctrl-C stops the cases still running and raises Interrupted; before
    that, `on_result` also sees the cases that had finished after one still running."""
    results: list[CaseResult] = []

    def report(result: CaseResult) -> None:
        results.append(result)
        if on_result:
            on_result(result)

    if jobs <= 1 or len(cases) <= 1:
        try:
            for case in cases:
                report(run_case(case, artifacts, update_golden))
        except KeyboardInterrupt:
            raise Interrupted(results, len(cases) - len(results)) from None
        return results
    workers = min(jobs, len(cases), os.cpu_count() or 1)
    with ProcessPoolExecutor(workers, initializer=_leave_interrupts_to_parent) as pool:
        futures = [pool.submit(run_case, case, artifacts, update_golden) for case in cases]
        try:
            for future in futures:
                report(future.result())
        except KeyboardInterrupt:
            for future in futures[len(results):]:
                if future.done() and not future.cancelled() and future.exception() is None:
                    report(future.result())
            _stop_workers(pool)
            raise Interrupted(results, len(cases) - len(results)) from None
    return results


def _leave_interrupts_to_parent() -> None:
    """A worker ignores Ctrl-C (a terminal sends it to every process of the group): the
    parent reports what finished, then stops the workers."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _stop_workers(pool: ProcessPoolExecutor) -> None:
    """End the workers now, with the cases they are running, which `shutdown` would wait
    for. The executor has no public way to do it before Python 3.14's terminate_workers,
    hence its process table."""
    processes = list((pool._processes or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        process.terminate()


def summary_line(results: list[CaseResult], not_run: Optional[int] = None) -> str:
    """`N passed, M failed`, with `, K skipped` where some were; after an interrupted run
    (`not_run` given) `, L not run (interrupted)` follows."""
    counts = {s: sum(1 for r in results if r.status == s) for s in ("passed", "failed", "skipped")}
    line = f"{counts['passed']} passed, {counts['failed']} failed"
    if counts["skipped"]:
        line += f", {counts['skipped']} skipped"
    if not_run is not None:
        line += f", {not_run} not run (interrupted)"
    return line


def result_line(result: CaseResult) -> str:
    """One report line: status, id, host time and detail; then the problems indented."""
    tag = {"passed": "PASS", "failed": "FAIL", "skipped": "SKIP"}[result.status]
    extra = f", {result.detail}" if result.detail else ""
    lines = [f"{tag}  {result.case.id}  ({result.seconds:.3f} s{extra})"]
    lines += [f"      {p}" for p in result.problems]
    return "\n".join(escape_controls(line) for line in lines)


def write_junit(results: list[CaseResult], path: str, suite_name: str = "stplc") -> None:
    """JUnit XML: one <testsuite> per file, one <testcase> per case, with <failure> (the
    problems) or <skipped/>; the form Jenkins, GitLab and GitHub reporters read. Every
    text has its control characters as ST escapes, which XML 1.0 requires of most."""
    esc = escape_controls
    root = ET.Element("testsuites", name=esc(suite_name))
    by_file: dict[str, list[CaseResult]] = {}
    for r in results:
        by_file.setdefault(r.case.path, []).append(r)
    totals = {"tests": 0, "failures": 0, "skipped": 0, "time": 0.0}
    for file, group in by_file.items():
        failures = sum(1 for r in group if r.status == "failed")
        skipped = sum(1 for r in group if r.status == "skipped")
        seconds = sum(r.seconds for r in group)
        suite = ET.SubElement(root, "testsuite", name=esc(file), tests=str(len(group)),
                              failures=str(failures), errors="0", skipped=str(skipped),
                              time=f"{seconds:.6f}")
        for r in group:
            tc = ET.SubElement(suite, "testcase", name=esc(r.case.name),
                               classname=esc(f"{r.case.kind}.{Path(file).stem}"),
                               file=esc(file), time=f"{r.seconds:.6f}")
            if r.status == "failed":
                first = r.problems[0] if r.problems else "failed"
                failure = ET.SubElement(tc, "failure", message=esc(first), type=r.case.kind)
                failure.text = "\n".join(esc(p) for p in r.problems)
            elif r.status == "skipped":
                ET.SubElement(tc, "skipped", message=esc(r.detail))
            if r.detail and r.status != "skipped":
                ET.SubElement(tc, "system-out").text = esc(r.detail)
        totals["tests"] += len(group)
        totals["failures"] += failures
        totals["skipped"] += skipped
        totals["time"] += seconds
    root.set("tests", str(totals["tests"]))
    root.set("failures", str(totals["failures"]))
    root.set("errors", "0")
    root.set("skipped", str(totals["skipped"]))
    root.set("time", f"{totals['time']:.6f}")
    ET.indent(root)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)


__all__ = ["Case", "CaseResult", "CollectionError", "Interrupted", "ProjectError", "collect",
           "run_case", "run_cases", "select", "summary_line", "result_line", "write_junit"]
