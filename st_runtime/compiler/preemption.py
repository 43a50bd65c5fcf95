"""Preemption accounting: what generated code does between statements and loop rounds.

The task model (DESIGN.md, "Time and tasks"): in virtual time every statement adds its
modelled cost (the CPU profile's cost per statement and per call) to `CPU.t`, and an
interrupt task that has fallen due runs at the next statement boundary
(`CPU.interrupt()`); in wall time the same check reads the clock. Code that only the
highest-priority task runs cannot be preempted and only accounts its cost. A run of
straight-line statements is accounted at once when no interrupt can fall due inside it,
which is exactly the per-statement accounting at a fraction of its cost.

Emits accounting lines only, never a statement's own code.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

from ..frontend import ast as A
from ..semantics import stdlib as SL
from ..semantics.checker import Conversion
from ..semantics.index import PropertySymbol
from .code import Scope
from .facts import own_parts, walk


class PreemptionMixin:
    """Generator methods that account modelled time and let due interrupts run."""

    def _straight_run(self, stmts: tuple, i: int) -> int:
        """How many statements from `stmts[i]` on form a run of assignments and calls
        whose cost can be accounted at once (virtual time only): in code nothing
        preempts, any; in preemptible code, those that run no accounted code (no call of
        a user POU, no property), so that the run's cost is known before it starts."""
        if self.timing != "virtual":
            return 0
        preemptible = self._pou_name not in self.unpreemptible
        run = 0
        while i + run < len(stmts) and isinstance(stmts[i + run], (A.Assign, A.CallStmt)) \
                and not (preemptible and self._runs_accounted_code(stmts[i + run])):
            run += 1
        return run

    def _checked_run(self, run: tuple, total: int, scope: Scope, indent: int) -> None:
        """A run of straight-line statements in preemptible code: when no interrupt can
        fall due before the run's end, its cost is added once and it runs without the
        per-statement checks; otherwise it runs checked at every statement, as any code
        does. Both are exactly the per-statement accounting (costs are never negative,
        and nothing in the run changes the due time), the first at a fraction of its
        cost; the price is the run's code twice."""
        self.emit(indent, f"if CPU.t + {total} < CPU.due:", run[0].span)
        self.emit(indent + 1, f"CPU.t += {total}")
        self._statements(run, scope, indent + 1, accounted_all=True)
        self.emit(indent, "else:")
        self._statements(run, scope, indent + 1, fold_runs=False)

    def _runs_accounted_code(self, s: A.Stmt) -> bool:
        """Whether statement `s` calls code that accounts its own cost: a user FUNCTION,
        FB, method or property (standard functions, conversions and standard FBs do not)."""
        for node in walk((s,)):
            if isinstance(node, A.Call):
                callee = self.program.symbol_of(node.callee)
                if isinstance(callee, (SL.StdFunction, Conversion)):
                    continue
                instance = self._instance_called(node)
                if instance is None or not instance.pou.standard:
                    return True
            elif isinstance(node, (A.Name, A.Member)) and \
                    isinstance(self.program.symbol_of(node), PropertySymbol):
                return True
        return False

    def _statement_boundary(self, s: A.Stmt, indent: int) -> None:
        """Before a statement: account its modelled cost, and let an interrupt task that
        has fallen due run here (preemption happens only at statement boundaries)."""
        preemptible = self._pou_name not in self.unpreemptible
        if self.timing == "virtual":
            self.emit(indent, f"CPU.t += {self._statement_cost(s)}")
            if preemptible:
                self.emit(indent, "if CPU.t >= CPU.due: CPU.interrupt()")
        elif preemptible:
            self.emit(indent, "if CPU.clock() >= CPU.due: CPU.interrupt()")

    @contextmanager
    def _loop_rounds(self, body: tuple, indent: int, bounded: bool = False) -> Iterator[None]:
        """Emit what the top of each round of a loop adds (virtual time), then the body
        (in the `with`). A body without statements costs one statement a round (the
        loop's test): else such a loop, a busy wait or an endless one, would take no
        modelled time at all. In code nothing preempts, which has no statement checks,
        the round checks the due time, which holds the running scans' watchdog deadlines:
        so a watchdog ends an endless loop there too, at the price of one test a round
        rather than one a statement. A `bounded` loop (FOR over a range: it ends) inside
        a loop that checks leaves the checks to that one: an inner loop's rounds are the
        many, and the outer round ends soon enough."""
        checks = False
        if self.timing == "virtual":
            preemptible = self._pou_name not in self.unpreemptible
            if not body:
                self.emit(indent, f"CPU.t += {self.profile.statement_ns}")
            checks = (not body) if preemptible else not (bounded and self._checked_loops)
            if checks:
                self.emit(indent, "if CPU.t >= CPU.due: CPU.interrupt()")
        self._checked_loops += checks
        try:
            yield
        finally:
            self._checked_loops -= checks

    def _statement_cost(self, s: A.Stmt) -> int:
        """The modelled cost of a statement itself: the profile's cost per statement and
        per call it makes (nested statements count their own)."""
        calls = sum(1 for node in walk(own_parts(s)) if isinstance(node, A.Call))
        return self.profile.statement_ns + calls * self.profile.call_ns
