"""ST unit tests: POUs marked `{attribute 'test'}` run in virtual time, with assertions.

A PROGRAM or FUNCTION_BLOCK carrying `{attribute 'test'}` is a test. Each test gets a
fresh instance and is scanned every `interval` (10 ms of virtual time by default, or its
own `{attribute 'test_period' := 'T#100ms'}`) until it calls `TEST_FINISHED()` or has
run `{attribute 'test_cycles' := 'N'}` scans (1 by default). A test may call a PROGRAM
of the code under test and read its variables (`Level(raw := 8192); Level.level`): a
PROGRAM is one instance for all the tests of a run, as on the PLC. The assertions ASSERT_TRUE, ASSERT_FALSE, ASSERT_EQUAL and ASSERT_NEAR record
each failure (file:line, expected, actual, message) and let the test run on; a test with
any failure, or with a run-time fault, is failed. `{attribute 'test_skip'}` (optionally
with a reason: `{attribute 'test_skip' := 'reason'}`) reports the test as skipped.
`{attribute 'test'}` on a FUNCTION (or an INTERFACE) is an error: a test needs an
instance to scan.

The test POUs and the code under test may be spread over any number of files: they are
loaded, checked and compiled together, once for all the tests among them.

TcUnit suites (FBs that EXTEND FB_TestSuite, run by a PROGRAM that calls TcUnit.RUN() or
RUN_IN_SEQUENCE(); see runtime/tcunit.py) run here too: `run_tcunit` scans the programs
that call RUN, every interval of their task (10 ms without one), until every test is
finished or `TCUNIT_TIMEOUT_NS` of virtual time has passed, and gives one outcome per
TEST, named `PRG_TEST.fbSuite@TestName` as TcUnit names it. A test not finished by then
fails ("TEST_FINISHED() was not called"); a run-time fault fails the test that was
running and stops the run, as it stops the PLC.
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass, field
from typing import Iterable, Optional

from .runtime.faults import PlcFault
from .runtime.program import Program, load
from .runtime.assertion_log import AssertionFailure
from .semantics.index import PouSymbol

DEFAULT_INTERVAL_NS = 10_000_000
TCUNIT_TIMEOUT_NS = 60_000_000_000
# The watchdog of a test's scan, in host seconds: a unit test does in one scan what a
# machine spreads over many (a trajectory planned, a table sorted), and the interpreter
# is slower than a PLC, so tests get more than a run's 1 s.
TEST_WATCHDOG_S = 10.0
_ATTRIBUTE = re.compile(r"attribute\s+['\"](\w+)['\"](?:\s*:=\s*['\"]([^'\"]*)['\"])?",
                        re.IGNORECASE)


class StTestError(Exception):
    """A test POU declared wrongly (e.g. a `test_cycles` that is not a positive number, or
    a FUNCTION marked as a test)."""


@dataclass(frozen=True, slots=True)
class StTest:
    """One test POU: its name, where it is declared, and how long it may run."""

    name: str
    file: str
    line: int
    max_cycles: int
    skip: Optional[str] = None   # the reason, when the test is marked test_skip
    period_ns: Optional[int] = None   # {attribute 'test_period'}: its scan period


@dataclass(slots=True)
class StTestOutcome:
    """What running one test gave."""

    test: StTest
    status: str                       # "passed", "failed" or "skipped"
    cycles: int = 0
    finished: bool = False            # TEST_FINISHED() was called
    failures: list[AssertionFailure] = field(default_factory=list)
    failed_assertions: int = 0
    fault: Optional[str] = None       # a run-time fault, located
    seconds: float = 0.0              # host time the test took

    def problems(self) -> list[str]:
        """One line per reason the test failed."""
        lines = [f.describe() for f in self.failures]
        hidden = self.failed_assertions - len(self.failures)
        if hidden > 0:
            lines.append(f"... and {hidden} more failed assertions")
        if self.fault:
            lines += self.fault.splitlines()
        return lines


def _attributes(pou: PouSymbol) -> dict[str, str]:
    found: dict[str, str] = {}
    for pragma in getattr(pou.decl, "pragmas", ()):
        for name, value in _ATTRIBUTE.findall(pragma):
            found[name.lower()] = value
    return found


def discover(program: Program) -> list[StTest]:
    """The test POUs of a loaded program, in source order. Raises StTestError."""
    tests = []
    for pou in program.checked.scope.pous.values():
        if not pou.test:
            continue
        where = f"{pou.span.file}:{pou.span.line}:{pou.span.column}: test {pou.name}"
        if pou.kind not in ("PROGRAM", "FUNCTION_BLOCK"):
            raise StTestError(f"{where}: {{attribute 'test'}} marks a PROGRAM or "
                              f"FUNCTION_BLOCK as a test, not a {pou.kind} (a test runs "
                              "on an instance of its own)")
        attrs = _attributes(pou)
        cycles_text = attrs.get("test_cycles", "1")
        if not cycles_text.isdigit() or int(cycles_text) < 1:
            raise StTestError(f"{where}: test_cycles must be a positive whole number, "
                              f"not '{cycles_text}'")
        skip = attrs.get("test_skip")
        tests.append(StTest(pou.name, pou.span.file, pou.span.line, int(cycles_text),
                            skip=(skip or "skipped") if "test_skip" in attrs else None,
                            period_ns=_period(attrs, where)))
    return sorted(tests, key=lambda t: (t.file, t.line))


def _period(attrs: dict[str, str], where: str) -> Optional[int]:
    """`{attribute 'test_period' := 'T#100ms'}`: the test's scan period (None: the
    runner's); StTestError for one that is not a positive duration."""
    text = attrs.get("test_period")
    if text is None:
        return None
    from .frontend.literals import LiteralError, duration_ns

    try:
        period = duration_ns(text if "#" in text else f"T#{text}")
    except (LiteralError, IndexError):
        period = 0
    if period <= 0:
        raise StTestError(f"{where}: test_period must be a duration longer than zero "
                          f"(T#100ms), not '{text}'")
    return period


def run_test(program: Program, test: StTest,
             interval_ns: int = DEFAULT_INTERVAL_NS) -> StTestOutcome:
    """Run one test POU on a fresh instance, from virtual time zero, scanned every
    `interval_ns` (or the test's own `test_period`)."""
    if test.skip is not None:
        return StTestOutcome(test, "skipped")
    log = program.test_log
    log.reset()
    program.clock.now_ns = 0
    program.interval_ns = test.period_ns or interval_ns
    outcome = StTestOutcome(test, "failed")
    started = time.perf_counter()
    try:
        obj = program.new_instance(test.name)
        while outcome.cycles < test.max_cycles and not log.finished:
            program.scan_object(obj)
            outcome.cycles += 1
    except PlcFault as fault:
        outcome.fault = fault.render(context=False)   # the outcome counts its own scans
    outcome.seconds = time.perf_counter() - started
    outcome.finished = log.finished
    outcome.failures = list(log.failures)
    outcome.failed_assertions = log.failed_count
    if outcome.fault is None and log.failed_count == 0:
        outcome.status = "passed"
    return outcome


def run_files(paths: Iterable[str], interval_ns: int = DEFAULT_INTERVAL_NS,
              select=None) -> list[StTestOutcome]:
    """Load the ST files together and run every test among them that `select` (a
    predicate on the test's name, default all) accepts. Raises LoadError/StTestError."""
    program = load(list(paths))
    return [run_test(program, t, interval_ns) for t in discover(program)
            if select is None or select(t.name)]


def tcunit_programs(program: Program) -> list[str]:
    """The program instances that run TcUnit: those whose body calls RUN or
    RUN_IN_SEQUENCE of the TcUnit library; none when the program has no test suite."""
    from .compiler.facts import walk
    from .frontend import ast as A
    from .runtime.tcunit import find_suites

    pous = program.checked.scope.pous
    suite = pous.get("FB_TESTSUITE")
    # With TcUnit's own source in the project, its FB_TestSuite is the project's: that
    # runs as the project wrote it, without per-test results.
    if suite is None or not _is_library(suite) or next(find_suites(program), None) is None:
        return []
    names = []
    for name, (pou, _) in program.instances.items():
        for node in walk((pou.decl.body,)):
            if isinstance(node, A.Call) and _callee_name(node.callee) in \
                    ("RUN", "RUN_IN_SEQUENCE"):
                names.append(name)
                break
    return names


def _is_library(pou: PouSymbol) -> bool:
    from .libraries import is_library_source

    return is_library_source(pou.span.file)


def _callee_name(callee) -> str:
    from .frontend import ast as A

    if isinstance(callee, A.Name):
        return callee.name.upper()
    if isinstance(callee, A.Member) and isinstance(callee.base, A.Name) \
            and callee.base.name.upper() == "TCUNIT":
        return callee.name.upper()
    return ""


def _task_interval(program: Program, instance: str) -> int:
    """The INTERVAL of the task a CONFIGURATION gives the instance, when it is a TIME
    literal; DEFAULT_INTERVAL_NS otherwise."""
    from .frontend import ast as A
    from .frontend import literals as L

    for cfg in program.checked.scope.configurations:
        tasks = list(cfg.tasks) + [t for r in cfg.resources for t in r.tasks]
        programs = list(cfg.programs) + [p for r in cfg.resources for p in r.programs]
        for prog in programs:
            if prog.name.upper() != instance.upper() or prog.task is None:
                continue
            for task in tasks:
                interval = task.setting("INTERVAL")
                if task.name.upper() == prog.task.upper() and \
                        isinstance(interval, A.DurationLiteral):
                    return L.duration_ns(interval.text) or DEFAULT_INTERVAL_NS
    return DEFAULT_INTERVAL_NS


def run_tcunit(program: Program, instances: list[str],
               timeout_ns: int = TCUNIT_TIMEOUT_NS) -> list[StTestOutcome]:
    """Run the TcUnit suites of the program (see the module docstring): one outcome per
    TEST, in the order the suites and their tests were declared."""
    run = program.tcunit
    run.driven = True
    objects = [program.instances[name][1] for name in instances]
    program.clock.now_ns = 0
    program.interval_ns = min((_task_interval(program, n) for n in instances),
                              default=DEFAULT_INTERVAL_NS)
    fault: Optional[str] = None
    started = time.perf_counter()
    try:
        while not run.done and program.clock.now_ns < timeout_ns:
            program.scan_object(*objects)
    except PlcFault as stop:
        run.fail_running(stop)
        fault = stop.render_line()
    seconds = time.perf_counter() - started
    outcomes = []
    for t in run.tests():
        span = t.span
        test = StTest(t.id, span.file if span else "<unknown>", span.line if span else 1,
                      max_cycles=0, skip="disabled" if t.skipped else None)
        cycles = (t.finished_cycle or run.cycle) - t.started_cycle + 1 if t.started else 0
        outcome = StTestOutcome(test, "skipped" if t.skipped else "failed", cycles=cycles,
                                finished=t.finished, failures=list(t.failures),
                                failed_assertions=len(t.failures), seconds=seconds)
        if not t.skipped:
            problems = list(t.problems)
            if not t.finished and t is not run.faulted_test:
                where = f"{span.file}:{span.line}:{span.column}: " if span else ""
                problems.append(
                    f"{where}not finished: the run stopped at the fault above" if fault else
                    f"{where}not finished: TEST_FINISHED() was not called within "
                    f"{timeout_ns / 1e9:g} s of virtual time")
            outcome.fault = "\n".join(problems) or None
            if not t.failures and not problems:
                outcome.status = "passed"
        outcomes.append(outcome)
    return outcomes
