"""Run-time faults: what stops a task like a PLC major fault, located in the ST source."""

from __future__ import annotations

from typing import Optional

from ..source import Span


class PlcFault(Exception):
    """A run-time fault of the ST program (division by zero, index out of range, null
    dereference, subrange violation, watchdog). `span` is filled in by the runtime."""

    def __init__(self, message: str, span: Optional[Span] = None):
        super().__init__(message)
        self.message = message
        self.span = span
        # Where in the machine, filled in as the fault leaves the scan and the task:
        self.time_s: Optional[float] = None     # the (virtual or real) time of the fault
        self.task: Optional[str] = None         # the task whose scan it ended
        self.scan: Optional[int] = None         # that task's scan, counted from 1
        self.call_path: Optional[str] = None    # the running instance: Control.Regulator.fbPI

    def render(self, context: bool = True) -> str:
        """`path:line:col: fault: message`, and with `context` a second line saying when
        and where in the machine: `  = at t = 12.340 s, task Control, scan 247, in
        Control.Regulator.fbPI` (the parts that are known)."""
        where = f"{self.span.file}:{self.span.line}:{self.span.column}" if self.span else "<unknown>"
        line = f"{where}: fault: {self.message}"
        place = self.context_text() if context else ""
        return f"{line}\n  = {place}" if place else line

    def render_line(self) -> str:
        """The fault on one line, its context in parentheses (a scenario's failure)."""
        place = self.context_text()
        return self.render(context=False) + (f" ({place})" if place else "")

    def context_text(self) -> str:
        """`at t = 12.340 s, task Control, scan 247, in Control.Regulator.fbPI`, or ""."""
        parts = []
        if self.time_s is not None:
            parts.append(f"at t = {self.time_s:.3f} s")
        if self.task is not None:
            parts.append(f"task {self.task}")
        if self.scan is not None:
            parts.append(f"scan {self.scan}")
        if self.call_path is not None:
            parts.append(f"in {self.call_path}")
        return ", ".join(parts)

    def context(self) -> dict:
        """The fault as data (`--stats-json`): message, location and context."""
        return {"message": self.message,
                "file": self.span.file if self.span else None,
                "line": self.span.line if self.span else None,
                "column": self.span.column if self.span else None,
                "time_s": self.time_s, "task": self.task, "scan": self.scan,
                "call_path": self.call_path}


class StubFault(PlcFault):
    """A library stub (`[project] stubs`) was called: it has no implementation. Raised in
    the stub's body; the runtime locates it at the call of `callee`, in its caller."""

    def __init__(self, message: str, callee: str):
        super().__init__(message)
        self.callee = callee


class WatchdogFault(PlcFault):
    """A scan ran longer than its watchdog limit (an endless loop, usually)."""
