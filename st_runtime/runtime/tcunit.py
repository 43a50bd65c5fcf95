"""The state of a TcUnit run: its test suites, their tests and what their assertions found.

TcUnit (tcunit/TcUnit, the xUnit framework of TwinCAT) organises tests as FUNCTION_BLOCKs
that extend `FB_TestSuite`; a suite's body calls its test methods, each of which declares
a test with `TEST('name')` (or `TEST_ORDERED`), asserts, and ends it with
`TEST_FINISHED()`. A PROGRAM declares the suite instances and calls `TcUnit.RUN()` every
cycle; RUN calls the body of every suite until all their tests are finished.

stplc's TcUnit library (`st_runtime/libraries/TcUnit/`) is the API in ST; its native FBs
(`compiler/stdlib/tcunit.py`) call into the `TcUnitRun` of the program that runs them,
kept in the generated module's namespace as `TCUNIT__`. The run finds the suites by
walking the program's instances (every instance of an FB derived from FB_TestSuite, in
declaration order, with its instance path), records each test's asserts with the ST
location of the call (not the library's line), and tells `stplc test` (`st_tests.py`) the
result of each test.

TcUnit's rules kept here: a test whose name starts with `disabled_` is skipped; asserts of
a finished or skipped test, or of an ordered test whose turn has not come, are ignored; an
assert that fails in several cycles with the same values at the same place is reported
once; a second `TEST` of the same name in one suite in the same cycle is an error of the
test; a suite without tests is finished after its first cycle; RUN_IN_SEQUENCE runs one
suite after the other (waiting `GVL_Param_TcUnit.TimeBetweenTestSuitesExecution`, here 0).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Iterator, Optional

from ..compiler.code import GENERATED_FILE
from ..source import Span
from ..semantics import types as T
from . import clock
from .assertion_log import AssertionFailure
from .faults import PlcFault

SUITE_BASE = "FB_TESTSUITE"
DISABLED_PREFIX = "DISABLED_"


@dataclass(slots=True)
class TcUnitTest:
    """One TEST of a suite: where it was declared and what happened to it."""

    name: str
    suite: "TcUnitSuite"
    span: Optional[Span]                 # the TEST('...') call
    ordered: bool = False
    skipped: bool = False
    started: bool = False
    finished: bool = False
    asserts: int = 0
    failures: list[AssertionFailure] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)   # e.g. a duplicate name, a fault
    started_ns: int = 0
    finished_ns: Optional[int] = None
    started_cycle: int = 0
    finished_cycle: Optional[int] = None
    declared_in_cycle: int = -1

    @property
    def id(self) -> str:
        """`PRG_TEST.fbSuite@TestName`, TcUnit's name of a test."""
        return f"{self.suite.path}@{self.name}"

    @property
    def failed(self) -> bool:
        """Whether an assert failed or something else went wrong."""
        return bool(self.failures or self.problems)


@dataclass(slots=True)
class TcUnitSuite:
    """One FB_TestSuite instance: its path, the object, its tests in declaration order."""

    path: str
    obj: Any
    tests: dict[str, TcUnitTest] = field(default_factory=dict)   # upper-case name → test
    cycles: int = 0
    finished: bool = False

    def all_finished(self) -> bool:
        """Every test declared so far is finished or skipped (and one cycle has run)."""
        return self.cycles > 0 and all(t.finished or t.skipped for t in self.tests.values())


class TcUnitRun:
    """The TcUnit state of one loaded program (see the module docstring). `program` is
    the runtime.program.Program whose instances hold the suites."""

    def __init__(self, program: Any):
        self.program = program
        self.suites: Optional[list[TcUnitSuite]] = None
        self.current_suite: Optional[TcUnitSuite] = None
        self.current_test: Optional[TcUnitTest] = None
        self.faulted_test: Optional[TcUnitTest] = None   # the one running at a fault
        self.cycle = 0
        self.done = False
        self.driven = False          # stplc test runs it (no summary in the ADS log)

    # ------------------------------------------------------------ RUN

    def run_cycle(self, in_sequence: bool) -> None:
        """One call of TcUnit.RUN() (or RUN_IN_SEQUENCE()): call the body of every
        unfinished suite (only the first one, in sequence)."""
        if self.suites is None:
            self.suites = list(find_suites(self.program))
        if self.done:
            return
        self.cycle += 1
        for suite in self.suites:
            if suite.finished:
                continue
            self.current_suite, self.current_test = suite, None
            try:
                suite.obj.body__()
            except BaseException:
                self.faulted_test = self.current_test
                raise
            finally:
                self.current_suite = self.current_test = None
            suite.cycles += 1
            if suite.all_finished():
                suite.finished = True
            if in_sequence:
                break
        if all(s.finished for s in self.suites):
            self.done = True
            if not self.driven:
                self._log_summary()

    def tests(self) -> list[TcUnitTest]:
        """Every test declared, suite by suite, in declaration order."""
        return [t for s in self.suites or () for t in s.tests.values()]

    def fail_running(self, fault: PlcFault) -> None:
        """A run-time fault stopped the run: the test that was running fails with it."""
        test = self.faulted_test
        if test is not None:
            test.problems.append(fault.render(context=False))

    # ------------------------------------------------------------ TEST & co

    def _suite(self, what: str) -> TcUnitSuite:
        if self.current_suite is None:
            raise PlcFault(f"{what} is called outside a TcUnit test suite: a test is a "
                           "method of an FB that EXTENDS FB_TestSuite, run by TcUnit.RUN()",
                           user_site())
        return self.current_suite

    def declare(self, name: str, ordered: bool) -> bool:
        """TEST(name) / TEST_ORDERED(name): the test becomes the current one (declared on
        its first call). Whether it runs now: not finished, not skipped, and for an
        ordered test, every ordered test declared before it finished."""
        suite = self._suite("TEST_ORDERED" if ordered else "TEST")
        key = name.upper()
        test = suite.tests.get(key)
        if test is None:
            test = TcUnitTest(name, suite, user_site(), ordered=ordered,
                              skipped=key.startswith(DISABLED_PREFIX))
            suite.tests[key] = test
        elif test.declared_in_cycle == self.cycle:
            where = user_site()
            at = f" at {where.file}:{where.line}:{where.column}" if where else ""
            problem = (f"a second TEST('{name}') in suite {suite.path} in the same cycle{at}: "
                       "test names must be unique in a suite")
            if problem not in test.problems:
                test.problems.append(problem)
        test.declared_in_cycle = self.cycle
        self.current_test = test
        runs = self._may_run(test)
        if runs and not test.started:
            # An ordered test starts when its turn comes, not when it is declared.
            test.started = True
            test.started_ns, test.started_cycle = clock.ACTIVE.now_ns, self.cycle
        return runs

    def _may_run(self, test: TcUnitTest) -> bool:
        if test.finished or test.skipped:
            return False
        if test.ordered:
            for other in test.suite.tests.values():
                if other is test:
                    break
                if other.ordered and not (other.finished or other.skipped):
                    return False
        return True

    def finish(self, name: Optional[str] = None) -> bool:
        """TEST_FINISHED() (the current test) or TEST_FINISHED_NAMED(name)."""
        suite = self._suite("TEST_FINISHED" if name is None else "TEST_FINISHED_NAMED")
        test = self.current_test if name is None else suite.tests.get(name.upper())
        if test is None:
            running = self.current_test
            if name is not None and running is not None and not running.finished:
                # TcUnit aborts the run here; the test that asked fails and ends.
                where = user_site()
                at = f"{where.file}:{where.line}:{where.column}: " if where else ""
                running.problems.append(f"{at}TEST_FINISHED_NAMED('{name}'): suite "
                                        f"{suite.path} has no test of that name")
                running.finished = True
                running.finished_ns, running.finished_cycle = clock.ACTIVE.now_ns, self.cycle
            return False
        if not test.finished and not test.skipped and self._may_run(test):
            test.finished = True
            test.finished_ns = clock.ACTIVE.now_ns
            test.finished_cycle = self.cycle
        return True

    def is_finished(self, name: str) -> bool:
        """IS_TEST_FINISHED(name): in the current suite."""
        test = self._suite("IS_TEST_FINISHED").tests.get(name.upper())
        return test is not None and test.finished

    # ------------------------------------------------------------ asserts

    def record(self, assertion: str, failed: bool, expected: str, actual: str,
               message: str) -> None:
        """One assert of the current test; ignored where TcUnit ignores it."""
        test = self.current_test
        if test is None or not self._may_run(test):
            return
        test.asserts += 1
        if not failed:
            return
        span = user_site()
        failure = AssertionFailure(span or Span("<unknown>", 1, 1, 1, 1), assertion,
                                   expected, actual, message)
        if failure not in test.failures:
            test.failures.append(failure)

    # ------------------------------------------------------------ summary

    def _log_summary(self) -> None:
        """The summary in the run's ADS log (`stplc run`), as TcUnit writes it there:
        errors for the failures, hints for the rest."""
        from ..compiler.stdlib.system import log_line
        from .run_log import emit

        for text in self.summary():
            failed = text.startswith(("FAILED TEST", "SOME TESTS FAILED"))
            emit(log_line(0x04 if failed else 0x01, f"| {text}"))

    def summary(self) -> list[str]:
        """TcUnit's summary of a finished run, as it writes it to the ADS log."""
        tests = self.tests()
        failed = [t for t in tests if t.failed]
        skipped = [t for t in tests if t.skipped]
        lines = ["==========TESTS FINISHED RUNNING==========",
                 f"Test suites: {len(self.suites or ())}",
                 f"Tests: {len(tests)}",
                 f"Successful tests: {len(tests) - len(failed) - len(skipped)}",
                 f"Failed tests: {len(failed)}",
                 f"Disabled tests: {len(skipped)}"]
        for t in failed:
            for f in t.failures:
                lines.append(f"FAILED TEST '{t.id}', {f.describe()}")
            lines += [f"FAILED TEST '{t.id}', {p}" for p in t.problems]
        lines.append("SOME TESTS FAILED" if failed else "ALL TESTS SUCCESSFUL")
        return lines


def find_suites(program: Any) -> Iterator[TcUnitSuite]:
    """Every FB_TestSuite instance of the program, in declaration order: in its program
    instances, then in its global variables; inside FB instances and arrays of them."""
    from ..compiler.codegen import py_name

    seen: set[int] = set()

    def walk(path: str, value: Any, t: T.Type) -> Iterator[TcUnitSuite]:
        s = T.strip(t)
        if isinstance(s, T.ArrayType):
            inner = T.ArrayType(s.dims[1:], s.element) if len(s.dims) > 1 else s.element
            low = s.dims[0][0] or 0
            for i, item in enumerate(value if isinstance(value, list) else ()):
                yield from walk(f"{path}[{low + i}]", item, inner)
        elif isinstance(s, T.PouInstanceType) and s.pou.kind == "FUNCTION_BLOCK" \
                and value is not None and id(value) not in seen:
            seen.add(id(value))
            if _extends_suite(s.pou):
                yield TcUnitSuite(path, value)
            yield from members(path, value, s.pou)

    def members(path: str, obj: Any, pou: Any) -> Iterator[TcUnitSuite]:
        chain = []
        while pou is not None:
            chain.append(pou)
            pou = pou.base
        for q in reversed(chain):
            for v in q.vars.values():
                if v.section in ("VAR_TEMP", "VAR_EXTERNAL", "VAR_IN_OUT"):
                    continue
                yield from walk(f"{path}.{v.name}", getattr(obj, py_name(v.name), None),
                                v.type)

    for name, (pou, obj) in program.instances.items():
        yield from members(name, obj, pou)
    for v in program.checked.scope.globals.values():
        prefix = f"{v.namespace}." if getattr(v, "namespace", None) else ""
        yield from walk(f"{prefix}{v.name}",
                        getattr(program.globals_obj, py_name(v.name), None), v.type)


def _extends_suite(pou: Any) -> bool:
    while pou is not None:
        if pou.name.upper() == SUITE_BASE:
            return True
        pou = pou.base
    return False


def user_site() -> Optional[Span]:
    """The ST location of the innermost statement of the running program that is not in
    one of stplc's library sources: where a test called TEST or an assert."""
    frame = sys._getframe(1)
    while frame is not None:
        if frame.f_code.co_filename == GENERATED_FILE:
            spans = frame.f_globals.get("LINE_SPANS__")
            line = frame.f_lineno
            if spans and 0 < line <= len(spans):
                span = spans[line - 1]
                if span is not None and not _in_library(span.file):
                    return span
        frame = frame.f_back
    return None


@lru_cache(maxsize=None)
def _in_library(path: str) -> bool:
    from ..libraries import is_library_source

    return is_library_source(path)
