"""ST unit tests: POUs marked `{attribute 'test'}` run in virtual time, with assertions.

A PROGRAM or FUNCTION_BLOCK carrying `{attribute 'test'}` is a test. Each test gets a
fresh instance and is scanned every `interval` (10 ms of virtual time by default) until
it calls `TEST_FINISHED()` or has run `{attribute 'test_cycles' := 'N'}` scans (1 by
default). The assertions ASSERT_TRUE, ASSERT_FALSE, ASSERT_EQUAL and ASSERT_NEAR record
each failure (file:line, expected, actual, message) and let the test run on; a test with
any failure, or with a run-time fault, is failed. `{attribute 'test_skip'}` (optionally
with a reason: `{attribute 'test_skip' := 'reason'}`) reports the test as skipped.
`{attribute 'test'}` on a FUNCTION (or an INTERFACE) is an error: a test needs an
instance to scan.

The test POUs and the code under test may be spread over any number of files: they are
loaded, checked and compiled together, once for all the tests among them.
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
            lines.append(self.fault)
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
                            skip=(skip or "skipped") if "test_skip" in attrs else None))
    return sorted(tests, key=lambda t: (t.file, t.line))


def run_test(program: Program, test: StTest,
             interval_ns: int = DEFAULT_INTERVAL_NS) -> StTestOutcome:
    """Run one test POU on a fresh instance, from virtual time zero."""
    if test.skip is not None:
        return StTestOutcome(test, "skipped")
    log = program.test_log
    log.reset()
    program.clock.now_ns = 0
    program.interval_ns = interval_ns
    outcome = StTestOutcome(test, "failed")
    started = time.perf_counter()
    try:
        obj = program.new_instance(test.name)
        while outcome.cycles < test.max_cycles and not log.finished:
            program.scan_object(obj)
            outcome.cycles += 1
    except PlcFault as fault:
        outcome.fault = fault.render()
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
