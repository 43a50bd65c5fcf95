"""The assertion log of ST unit tests: where their assertions (ASSERT_TRUE, ASSERT_EQUAL,
...) report.

Every loaded program has one `AssertionLog` in its generated module's namespace (`TESTS__`).
A failed assertion records its site (the call's ST location), the expected and actual
values as ST text and the message; the test goes on. `TEST_FINISHED()` sets `finished`.
Outside a test run the assertions still record, but only the first `LIMIT` failures are
kept (a count of all of them is), so a program that asserts every scan stays bounded.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Optional

from ..source import Span


@dataclass(frozen=True, slots=True)
class AssertionFailure:
    """One failed assertion: where, which assertion, the values seen and the message."""

    span: Span
    assertion: str
    expected: str
    actual: str
    message: str

    def describe(self) -> str:
        """`file:line:col: ASSERT_EQUAL failed: expected 3, actual 2 — message`."""
        where = f"{self.span.file}:{self.span.line}:{self.span.column}"
        values = f"expected {self.expected}, actual {self.actual}"
        text = f"{where}: {self.assertion} failed: {values}"
        return f"{text} ({self.message})" if self.message else text


class AssertionLog:
    """The assertion calls of generated code; `sites` resolves their site numbers."""

    LIMIT = 100

    def __init__(self, sites: list[tuple[Span, str]]):
        self.sites = sites
        self.failures: list[AssertionFailure] = []
        self.failed_count = 0
        self.finished = False

    def reset(self) -> None:
        """Forget everything recorded: a new test starts."""
        self.failures = []
        self.failed_count = 0
        self.finished = False

    def _record(self, site: int, expected: str, actual: str, message: str) -> None:
        self.failed_count += 1
        if len(self.failures) < self.LIMIT:
            span, assertion = self.sites[site]
            self.failures.append(AssertionFailure(span, assertion, expected, actual, message))

    def check(self, wanted: bool, condition: bool, site: int, message: str) -> None:
        """ASSERT_TRUE (`wanted` True) or ASSERT_FALSE."""
        if bool(condition) != wanted:
            self._record(site, "TRUE" if wanted else "FALSE", "TRUE" if condition else "FALSE",
                         message)

    def equal(self, expected: Any, actual: Any, site: int, message: str,
              st_text: Callable[[Any], Optional[str]]) -> None:
        """ASSERT_EQUAL: `st_text` writes a value as ST (enum names, T#.., quoted strings)."""
        if expected != actual:
            self._record(site, _shown(st_text, expected), _shown(st_text, actual), message)

    def near(self, expected: float, actual: float, tolerance: float, site: int,
             message: str, st_text: Callable[[Any], Optional[str]]) -> None:
        """ASSERT_NEAR: |expected − actual| ≤ |tolerance| (NaN never is)."""
        if not abs(expected - actual) <= abs(tolerance):
            self._record(site, f"{_shown(st_text, expected)} ± {_shown(st_text, abs(tolerance))}",
                         _shown(st_text, actual), message)

    def finish(self) -> None:
        """TEST_FINISHED(): the test ends after this scan."""
        self.finished = True


def _shown(st_text: Callable[[Any], Optional[str]], value: Any) -> str:
    text = st_text(value)
    return str(value) if text is None else text
