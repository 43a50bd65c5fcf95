"""The task model: cyclic, event and main tasks, scheduled by priority, with preemption at
statement boundaries and measured scan times.

How preemption works. Code compiled for a task model calls `CPU.interrupt()` at a
statement boundary whenever the CPU's time has reached `CPU.due`, the earliest due time
of any task of higher priority than the one running. `interrupt()` runs those tasks'
scans right there, nested on the same Python stack, and returns: the interrupted scan
then goes on with its next statement, seeing whatever the interrupt wrote. That is the
paper's figure 2: the timed interrupt stops the main scan, runs, and the main scan
resumes, so the main scan's measured time includes the interrupts inside it.

Watchdogs in virtual time. The due time also holds the watchdog deadlines of the running
scans (start + watchdog time × sensitivity), so a scan that crosses its own, or that of
a scan it preempted, calls into the scheduler, which raises the task's WatchdogFault
there, in modelled time: an endless loop faults deterministically. Code that nothing
preempts has no statement checks; its loops check the due time once a round instead.

Two clocks. In virtual time `CPU.t` is advanced by the modelled cost of each statement
(`cost.CostProfile`), which makes runs deterministic; idle time jumps to the next due
time. In real time the CPU reads the monotonic clock and the scheduler sleeps until each
deadline (absolute deadlines: sleep, then spin for the last stretch).
"""

from __future__ import annotations

import gc
import math
import threading
import time
from collections import Counter, deque
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

from . import clock as _clock
from .faults import PlcFault, WatchdogFault

INFINITY = math.inf
_perf_counter_ns = time.perf_counter_ns
PACED_FOLD = 16
"""Scans between folds of the statistics in a paced run (a fold of 16 host times takes a
few µs; the default batch of _Spread.FOLD, about a millisecond)."""
REANCHOR_AFTER_NS = 100_000_000
"""A paced run that starts this long (wall) after the previous one ended sets its time
base anew: the gap was a pause, not lateness to catch up on."""


class _Spread:
    """Count, min, max, mean and p99 of a stream of durations in bounded memory: exact
    min/max/mean, the p99 from a histogram with buckets under 1 % wide (deterministic),
    and the latest `keep` values (default KEEP; for inspection, tests and scenario
    checks). A 24 h run of a 1 ms task adds no memory.

    Buckets: a duration below 256 ns has one of its own; a longer one goes with those
    that share its bit length and its top 8 bits, a bucket 1/128..1/255 of its values
    wide.

    Speed: every scan of every task adds three durations, so `add` only appends to a
    list, and the statistics take in what was added when they are read or when the
    owner folds them (TaskStats, every FOLD scans, or fewer): then equal durations
    (most, in virtual time) are bucketed once, and min, max and sum run over the batch
    in C."""

    KEEP = 10_000
    FOLD = 4096

    def __init__(self, keep: int = KEEP) -> None:
        self._count = 0
        self._total = 0
        self._low: Optional[int] = None
        self._high: Optional[int] = None
        self._last: Optional[int] = None
        self._recent: Optional[deque[int]] = deque(maxlen=keep) if keep else None
        self._buckets: dict[int, int] = {}
        self._pending: list[int] = []
        # Add one duration (ns, an int): the list's own append, called without a frame.
        self.add: Callable[[int], None] = self._pending.append

    def fold(self) -> None:
        """Take the added durations into the statistics."""
        values = self._pending
        if not values:
            return
        self._count += len(values)
        self._total += sum(values)
        low, high = min(values), max(values)
        if self._low is None or low < self._low:
            self._low = low
        if self._high is None or high > self._high:
            self._high = high
        if self._recent is not None:
            self._recent.extend(values)
        buckets = self._buckets
        # Counting equal values first pays off in a large batch (virtual time repeats
        # the same durations); a small one is cheaper value by value.
        counted = Counter(values).items() if len(values) > 64 else ((v, 1) for v in values)
        for value, times in counted:
            if value < 256:
                key = value if value >= 0 else -1
            else:
                shift = value.bit_length() - 8
                key = (shift << 8) | (value >> shift)
            buckets[key] = buckets.get(key, 0) + times
        self._last = values[-1]
        values.clear()

    @property
    def count(self) -> int:
        """How many durations were added."""
        return self._count + len(self._pending)

    @property
    def total(self) -> int:
        """Their sum (ns)."""
        self.fold()
        return self._total

    @property
    def low(self) -> Optional[int]:
        """The shortest (None before the first)."""
        self.fold()
        return self._low

    @property
    def high(self) -> Optional[int]:
        """The longest (None before the first)."""
        self.fold()
        return self._high

    @property
    def last(self) -> Optional[int]:
        """The latest (None before the first)."""
        if self._pending:
            return self._pending[-1]
        return self._last if self._count else None

    @property
    def recent(self) -> deque[int]:
        """The latest `keep` durations, oldest first."""
        self.fold()
        return self._recent if self._recent is not None else deque(maxlen=0)

    @property
    def buckets(self) -> dict[int, int]:
        """The histogram: bucket key -> count."""
        self.fold()
        return self._buckets

    @staticmethod
    def _upper_edge(key: int) -> int:
        """The end of a bucket's values (see the class docstring)."""
        if key < 256:
            return max(key, 0)
        return ((key & 255) + 1) << (key >> 8)

    def p99(self) -> Optional[float]:
        """The 99th percentile: the upper edge of its bucket, capped by the maximum."""
        if not self.count:
            return None
        rank = math.ceil(0.99 * self.count)
        seen = 0
        buckets = self.buckets
        for key in sorted(buckets):
            seen += buckets[key]
            if seen >= rank:
                return min(self._upper_edge(key), self.high)
        return self.high

    def summary(self) -> dict[str, Optional[float]]:
        """last/min/max/mean/p99 in µs."""
        if not self.count:
            return {"last": None, "min": None, "max": None, "mean": None, "p99": None}
        return {"last": _us(self.last), "min": _us(self.low), "max": _us(self.high),
                "mean": _us(self.total / self.count), "p99": _us(self.p99())}


@dataclass
class TaskStats:
    """Scan statistics of one task, as the CODESYS task monitor shows them. Times are in
    nanoseconds: execution times modelled (virtual time) or wall (real time), host times
    what the host actually spent. Memory stays bounded however long the run."""

    cycles: int = 0
    overruns: int = 0
    jitter_min_ns: Optional[int] = None
    jitter_max_ns: Optional[int] = None
    exec: _Spread = field(default_factory=_Spread)
    host: _Spread = field(default_factory=_Spread)
    # exec less the scans of the tasks that preempted it (no list of recent values)
    own: _Spread = field(default_factory=lambda: _Spread(keep=0))
    busy_ns: int = 0                                 # total execution time, own only
    # scans recorded between folds into the statistics (see fold); a paced scheduler
    # makes it small: a large batch takes about a millisecond, a task start's delay
    fold_every: int = _Spread.FOLD

    @property
    def exec_ns(self) -> list[int]:
        """The latest execution times (up to _Spread.KEEP of them)."""
        return list(self.exec.recent)

    def record(self, exec_ns: int, host_ns: int, jitter_ns: int,
               own_ns: Optional[int] = None) -> None:
        """Add one completed scan: its execution time (start to end, preemptions
        included), host time, start jitter, and its own time (without the scans of the
        tasks that preempted it; default: all of exec)."""
        own_ns = exec_ns if own_ns is None else own_ns
        self.cycles += 1
        self.exec.add(exec_ns)
        self.host.add(host_ns)
        self.own.add(own_ns)
        if not self.cycles % self.fold_every:
            self.fold()
        self.busy_ns += own_ns
        if self.jitter_min_ns is None or jitter_ns < self.jitter_min_ns:
            self.jitter_min_ns = jitter_ns
        if self.jitter_max_ns is None or jitter_ns > self.jitter_max_ns:
            self.jitter_max_ns = jitter_ns

    def fold(self) -> None:
        """Take the recorded scans into the statistics now. They do that themselves when
        read, and `record` calls this every `fold_every` scans; a paced scheduler also
        calls it when it waits, so that a batch rarely delays a task start."""
        for spread in (self.exec, self.host, self.own):
            spread.fold()

    def summary(self) -> dict[str, Any]:
        """cycles, last/min/max/mean/p99 of the execution times, jitter, overruns."""
        out: dict[str, Any] = {"cycles": self.cycles, "overruns": self.overruns,
                               "jitter_min_us": _us(self.jitter_min_ns),
                               "jitter_max_us": _us(self.jitter_max_ns)}
        for key, spread in (("exec", self.exec), ("own", self.own), ("host", self.host)):
            out.update({f"{key}_{name}_us": value for name, value in spread.summary().items()})
        return out


def _us(ns: Optional[float]) -> Optional[float]:
    return None if ns is None else round(ns / 1000.0, 3)


@dataclass
class Task:
    """A task: a priority (0 is highest), an interval (cyclic) or a trigger (event), or
    neither (the main task, which runs again as soon as it has finished), and the scan
    function that runs its programs once."""

    name: str
    priority: int
    interval_ns: Optional[int]
    scan: Callable[[], None]
    trigger: Optional[Callable[[], bool]] = None
    watchdog_ns: Optional[int] = None
    watchdog_sensitivity: int = 1
    span: Any = None   # where the task is declared (a watchdog fault points there)
    stats: TaskStats = field(default_factory=TaskStats)
    # What the task's slot does while the PLC is stopped (a cyclic task only): the plant
    # it steps and the trace it samples go on, its programs do not run.
    idle: Optional[Callable[[], None]] = None
    next_due: float = 0
    clock: _clock.TaskClock = field(default_factory=_clock.TaskClock)
    _trigger_memory: bool = False
    _too_long_in_a_row: int = 0
    _deadline: float = INFINITY   # while a scan runs (virtual time): when its watchdog fires
    _scan_start: float = 0       # while a scan runs: when it started

    def __post_init__(self) -> None:
        self.clock.task = self        # what the task-information library functions read

    @property
    def kind(self) -> str:
        """'cyclic', 'event' or 'main'."""
        if self.trigger is not None:
            return "event"
        return "cyclic" if self.interval_ns is not None else "main"

    def poll_trigger(self, now: float) -> None:
        """An event task falls due on a rising edge of its SINGLE variable."""
        value = bool(self.trigger())
        if value and not self._trigger_memory and self.next_due == INFINITY:
            self.next_due = now
        self._trigger_memory = value


@dataclass
class Observer:
    """What the scheduler calls at chosen instants of its time (`Scheduler.observe`):
    `call(at_ns)` at `next_ns`, returning the next instant (INFINITY: no more)."""

    next_ns: float
    call: Callable[[int], float]


class Cpu:
    """The processor all tasks share: its clock, the priority now running, and the due
    time at which the running scan must let a higher-priority task in."""

    # Compiled code reads and writes `t` and reads `due` at every statement boundary.
    __slots__ = ("scheduler", "t", "due", "running", "nested_ns")

    def __init__(self, scheduler: "Scheduler"):
        self.scheduler = scheduler
        self.t = 0                       # virtual time, ns (virtual clock only)
        self.due = INFINITY              # read by compiled code at each statement boundary
        self.running: list[Task] = []
        self.nested_ns: list[int] = []   # per running scan: time taken by scans inside it

    def clock(self) -> int:
        """Wall-clock time in ns since the run started (real time only)."""
        return time.perf_counter_ns() - self.scheduler.origin_ns

    def interrupt(self) -> None:
        """Run every task of higher priority than the running one that is due now."""
        self.scheduler.run_due(self.running[-1].priority if self.running else math.inf)


class Scheduler:
    """Runs tasks by priority on one Cpu, in virtual time (`realtime=False`) or paced on
    the wall clock."""

    def __init__(self, tasks: list[Task], realtime: bool = False, speed: Optional[float] = None,
                 scan_overhead_ns: int = 0, default_watchdog_ns: Optional[int] = None):
        for number, task in enumerate(tasks, 1):     # the task index, in declaration order
            task.clock.index = number
        self.tasks = sorted(tasks, key=lambda t: t.priority)
        # Virtual time: the longest a scan of a task without a watchdog of its own may run,
        # in modelled time, so that an endless loop faults at the same point every run
        # (the wall-clock watchdog, which fires wherever the host has got to, stays behind).
        self.default_watchdog_ns = None if realtime else default_watchdog_ns
        self.realtime = realtime
        self.speed = speed
        self.scan_overhead_ns = scan_overhead_ns
        self.cpu = Cpu(self)
        self.origin_ns = time.perf_counter_ns()
        # Tasks due at or after this do not start, not even to preempt a scan in
        # progress: the end of the run, or of the runs that follow it at once (see run).
        self.horizon: float = INFINITY
        self.position_ns = 0   # where the previous run ended, in this scheduler's time
        self._wall_end_ns: Optional[int] = None      # when (wall) the previous run ended
        self._anchored_speed: Optional[float] = None  # the speed origin_ns was set for
        self.want_fifo = False  # real time: ask for SCHED_FIFO (opt-in: it can starve the host)
        self.fifo = False       # whether it was granted
        for task in self.tasks:
            task.next_due = INFINITY if task.trigger is not None else 0
            if realtime or speed:
                task.stats.fold_every = PACED_FOLD
        self._event_tasks = [t for t in self.tasks if t.trigger is not None]
        self._higher: dict[float, list[Task]] = {}   # priority -> the tasks above it
        # The earliest watchdog deadline of the running scans (virtual time only; see
        # _run_task): part of every due time, whatever the horizon.
        self.watchdog_limit: float = INFINITY
        self.observer: Optional[Observer] = None   # see observe
        self.instant: Optional[float] = None   # the instant of the observer's call under way
        # The PLC's operating state (see stop): in STOP no task starts.
        self.stopped = False
        self._on_stopped: Optional[Callable[[], None]] = None   # when the last scan ends
        self._stopped_at: float = 0                              # when it was stopped
        self._start_at: float = INFINITY                         # a timed start (restart)
        self._on_start: Optional[Callable[[], None]] = None
        self._run_horizon: float = INFINITY     # the horizon of the run under way

    # ---------------------------------------------------------------- time

    def now(self) -> float:
        """The scheduler's 'now' in ns: virtual time, or wall time since the start."""
        return self.cpu.t if not self.realtime else self.cpu.clock()

    def _update_due(self, priority: float) -> None:
        # Tasks due at or after the horizon do not start (at the end of the last run, a
        # scan in progress completes without further interrupts); a watchdog deadline
        # counts there too (an endless loop must still fault).
        higher = self._higher.get(priority)
        if higher is None:
            higher = self._higher[priority] = [t for t in self.tasks if t.priority < priority]
        due = INFINITY
        for task in higher:
            if task.next_due < due:
                due = task.next_due
        if due >= self.horizon:
            due = INFINITY
        limit = self.watchdog_limit
        if self.observer is not None and self.observer.next_ns < limit:
            limit = self.observer.next_ns
        self.cpu.due = due if due < limit else limit

    def hold_pace(self, paused_ns: int) -> None:
        """A paced run was held `paused_ns` of wall time (a monitor's pause inside the
        run): its time base moves on by as much, so the run resumes at its pace where it
        stopped instead of catching up the pause."""
        self.origin_ns += paused_ns

    def observe(self, observer: Optional["Observer"]) -> None:
        """Call `observer` at its instants from now on (None: no more): above every task,
        also inside a scan in progress, at its first statement boundary at or after the
        instant, as an interrupt would come, but taking no time and no statistics (a
        scenario samples and acts there; a scan that lasts across its instants is seen
        as it is then, not when it ends)."""
        self.observer = observer

    def _observe_due(self, now: float) -> None:
        observer = self.observer
        while observer is not None and observer.next_ns <= now:
            self.instant = observer.next_ns
            try:
                observer.next_ns = observer.call(observer.next_ns)
            finally:
                self.instant = None
            observer = self.observer

    # ---------------------------------------------------------------- STOP and RUN

    def stop(self, on_stopped: Optional[Callable[[], None]] = None) -> None:
        """Put the PLC in STOP: from now on no task starts, and a scan in progress (the
        call came from inside it) completes without letting another one in, as a
        PLC's STOP waits for the cycle to end. `on_stopped()` runs once no scan runs.
        While stopped, each cyclic task's `idle` runs at the task's due instants (the
        plant and the trace go on); no scan, no statistics. A stop of a stopped PLC
        changes nothing but a pending timed start, which it cancels."""
        self._start_at, self._on_start = INFINITY, None
        if self.stopped:
            return
        self.stopped = True
        self._on_stopped = on_stopped
        self._stopped_at = self.instant if self.instant is not None else self.now()
        self.horizon = -INFINITY
        if self.cpu.running:
            self._update_due(self.cpu.running[-1].priority)

    @property
    def timed_start(self) -> float:
        """When a stopped PLC starts by itself (`start_at`; INFINITY: it does not)."""
        return self._start_at

    def start_at(self, at_ns: float, on_start: Callable[[], None]) -> None:
        """A stopped PLC calls `on_start()` at `at_ns` (before the observer's call of that
        instant), which is to `start` it: the end of a restart's time off."""
        self._start_at, self._on_start = at_ns, on_start

    def start(self, fresh: bool = False) -> None:
        """RUN again: each task from its first due instant at or after now, cyclic tasks
        on their grid (multiples of the interval, so that the plants they step keep
        their steps), the main task at once, an event task at its next rising edge.
        `fresh` (a restart): the statistics start anew, so the first scan of each task
        is its first cycle again."""
        self.stopped = False
        self._on_stopped = None
        self._start_at, self._on_start = INFINITY, None
        self.horizon = self._run_horizon
        now = self.now()
        for task in self.tasks:
            if fresh:
                task.stats = TaskStats(fold_every=task.stats.fold_every)
                task._too_long_in_a_row = 0
                task._trigger_memory = False
            if task.trigger is not None:
                task.next_due = INFINITY
            elif task.interval_ns is None:
                task.next_due = now
            else:
                task.next_due = _grid_at_or_after(now, task.interval_ns)

    def _run_stopped(self, end: float) -> None:
        """The PLC in STOP until `end` or until it starts: at each instant, a timed start
        first, then the observer, then the `idle` of the cyclic tasks due (in priority
        order, as their scans would run). Returns at `end` (virtual time: the clock
        there) or once started.

        The stop's `on_stopped` (the outputs to their fallbacks) comes after the plant
        steps of the instant the PLC stopped at (late, after the scan that was running
        then): those integrate the period before it, when the outputs were still the
        program's."""
        idle = [t for t in self.tasks if t.idle is not None and t.interval_ns is not None]
        since = self._stopped_at if self._on_stopped is not None else self.now()
        due = [_grid_at_or_after(since, t.interval_ns) for t in idle]
        while True:
            now = self.now()
            if now >= end:
                break
            if now >= self._start_at:
                self._on_start()
                if not self.stopped:
                    return
            if self.observer is not None:
                self._observe_due(now)
                if not self.stopped:
                    return
                if self._start_at <= now:
                    continue          # a restart without time off: it starts at once
            upcoming = min(end, self._start_at)
            if self.observer is not None and self.observer.next_ns < upcoming:
                upcoming = self.observer.next_ns
            for k, task in enumerate(idle):
                if due[k] <= now:
                    task.clock.now_ns = due[k]
                    task.idle()
                    due[k] = _grid_at_or_after(now + 1, task.interval_ns)
                if due[k] < upcoming:
                    upcoming = due[k]
            self._stopped_now()
            self._idle_until(upcoming)
        self._stopped_now()

    def _stopped_now(self) -> None:
        """Run the stop's `on_stopped`, once."""
        if self._on_stopped is not None:
            stopped, self._on_stopped = self._on_stopped, None
            stopped()

    # ---------------------------------------------------------------- running

    def run(self, duration_ns: int, then_ns: int = 0) -> None:
        """Run all tasks for `duration_ns` of (virtual or wall) time.

        `then_ns`: how much longer the runs that follow at once go on (a scenario's
        sample steps, a monitor's refreshes), so that together they behave as one run:
        a scan still in progress at this run's end is preempted by the tasks that fall
        due after it, up to the end of them all. There a scan in progress completes
        without interrupts, and the tasks due then have not started."""
        gc_was_enabled = gc.isenabled()
        # From where the previous run was to end, not from where its last scan ended:
        # a scan that ran past that end must not shift every later run's end (a
        # scenario's sample instants would drift off the task periods).
        start = self.position_ns
        if self.realtime or self.speed:
            # Runs in slices (a scenario's sample steps, a monitor's refreshes) keep one
            # time base, so that the pace holds across them; it is set anew only at the
            # first run, after a change of speed, and after a pause between runs (the
            # clock then goes on where the previous run stopped, with no catching up).
            wall = time.perf_counter_ns()
            paused = self._wall_end_ns is None or wall - self._wall_end_ns > REANCHOR_AFTER_NS
            if paused or self.speed != self._anchored_speed:
                self.origin_ns = wall - int(start / (self.speed or 1.0))
                self._anchored_speed = self.speed
        end = start + int(duration_ns)   # times stay ints (ns)
        self.horizon = self._run_horizon = end + int(then_ns)
        if self.stopped:
            self.horizon = -INFINITY       # no task starts, not even a preempting one
        if self.realtime:
            gc.disable()   # no collector pauses inside deadlines; collected when idle
            if self.want_fifo and not self.fifo:
                self.fifo = _try_fifo()
        try:
            tasks, events, cpu = self.tasks, self._event_tasks, self.cpu
            paced = self.realtime or bool(self.speed)
            if self.stopped:
                self._run_stopped(end)
            while True:
                now = cpu.clock() if self.realtime else cpu.t
                if now >= end:
                    break
                if self.observer is not None:
                    self._observe_due(now)
                    # Only an observer (a scenario's action) stops the PLC during a run:
                    # a run without one tests nothing more per scan.
                    if self.stopped:
                        self._run_stopped(end)
                        continue
                if events:
                    self._poll_events(now)
                upcoming = INFINITY if self.observer is None else self.observer.next_ns
                for task in tasks:            # by priority: the first due one runs
                    if task.next_due <= now:
                        break
                    if task.next_due < upcoming:
                        upcoming = task.next_due
                else:
                    task = None
                if task is not None:
                    self._run_task(task)
                    continue
                if upcoming >= end:
                    if paced:
                        self._idle_until(end)      # a paced run lasts its whole duration
                    break
                if paced:
                    self._idle_until(upcoming)
                else:
                    cpu.t = upcoming               # virtual time jumps over idle time
        finally:
            if self.realtime and gc_was_enabled:
                gc.enable()
        if not self.realtime:
            self.cpu.t = max(self.cpu.t, end)
        self.position_ns = end
        # For the pace of the next run (a virtual one has none: the next paced run then
        # takes a new time base, as after a pause).
        self._wall_end_ns = time.perf_counter_ns() if paced else None

    def run_due(self, below_priority: float) -> None:
        """Run the due tasks of higher priority (lower number) than `below_priority`;
        raise the WatchdogFault of a running scan that has passed its watchdog deadline
        (also one that passes it while a task preempts it)."""
        while True:
            now = self.now()
            if now >= self.watchdog_limit:
                self._watchdog_expired(now)
            if self.observer is not None:
                self._observe_due(now)
            self._poll_events(now)
            due = [t for t in self.tasks if t.priority < below_priority
                   and t.next_due <= now and t.next_due < self.horizon]
            if not due:
                break
            self._run_task(due[0])
        self._update_due(below_priority)

    def _poll_events(self, now: float) -> None:
        for task in self._event_tasks:
            task.poll_trigger(now)

    def _idle_until(self, when: float) -> None:
        if not self.realtime:
            self.cpu.t = when
            if self.speed is None:
                return
        # Pace on the wall clock: real time, or virtual time at `speed` × real time.
        target = self.origin_ns + when / (self.speed or 1.0)
        remaining = target - time.perf_counter_ns()
        if remaining > 2_000_000:
            gc.collect(0)   # young objects only: a cheap pass while there is time
            for task in self.tasks:
                task.stats.fold()   # the statistics' batch, here rather than after a scan
            remaining = target - time.perf_counter_ns()
        if remaining > 1_000_000:
            time.sleep((remaining - 1_000_000) / 1e9)   # sleep, then spin the last stretch
        if threading.active_count() > 1:
            # Other threads (the HMI servers) need the interpreter while this one waits:
            # a plain spin would hold it for the whole switch interval (5 ms).
            while time.perf_counter_ns() < target:
                time.sleep(0)
        else:
            while time.perf_counter_ns() < target:
                pass

    def _run_task(self, task: Task) -> None:
        # Runs for every scan of every task: the clock reads and the clock switch are
        # written out rather than called. Times are ints (ns) throughout.
        cpu = self.cpu
        realtime = self.realtime
        due = task.next_due
        start = cpu.clock() if realtime else cpu.t
        host_start = _perf_counter_ns()
        task.clock.now_ns = start
        task._scan_start = start
        cpu.running.append(task)
        cpu.nested_ns.append(0)
        outer_limit = self.watchdog_limit
        if not realtime:
            # The first time at which the scan is longer than watchdog × sensitivity.
            if task.watchdog_ns is not None:
                task._deadline = start + task.watchdog_ns * task.watchdog_sensitivity + 1
            elif self.default_watchdog_ns is not None:
                task._deadline = start + self.default_watchdog_ns + 1
            if task._deadline < outer_limit:
                self.watchdog_limit = task._deadline
        self._update_due(task.priority)
        previous_clock = _clock.ACTIVE
        _clock.ACTIVE = task.clock
        try:
            if not realtime:
                cpu.t += self.scan_overhead_ns
            task.scan()
        except PlcFault as fault:
            if fault.task is None:      # the innermost task it ended (it passes outer ones)
                fault.task = task.name
                fault.scan = task.stats.cycles + 1
                fault.time_s = (cpu.clock() if realtime else cpu.t) / 1e9
            raise
        finally:
            cpu.running.pop()
            nested = cpu.nested_ns.pop()
            _clock.ACTIVE = previous_clock
            self.watchdog_limit = outer_limit
        end = cpu.clock() if realtime else cpu.t
        exec_ns = end - start
        if cpu.nested_ns:
            cpu.nested_ns[-1] += exec_ns      # the scan this one preempted loses that time
        task.stats.record(exec_ns, _perf_counter_ns() - host_start, start - due,
                          exec_ns - nested)
        following = due + task.interval_ns if task.interval_ns is not None else None
        if following is not None and end <= following and task.trigger is None:
            task.next_due = following      # the common case of _next_due, written out
        else:
            self._next_due(task, due, end)
        if task.watchdog_ns is not None and (exec_ns > task.watchdog_ns or
                                             task._too_long_in_a_row):
            self._check_watchdog(task, exec_ns)
        if cpu.running:
            self._update_due(cpu.running[-1].priority)
        else:
            cpu.due = INFINITY   # no scan to preempt; the next one sets the due time it runs under

    def _next_due(self, task: Task, due: float, end: float) -> None:
        if task.trigger is not None:
            task.next_due = INFINITY
            return
        if task.interval_ns is None:
            task.next_due = end   # the main task runs again at once
            return
        following = due + task.interval_ns
        if end > following:
            # Still running at its next due time: an overrun. The missed cycles are
            # skipped, as PLCs do: the task runs next at the first due time after now.
            task.stats.overruns += 1
            missed = math.ceil((end - following) / task.interval_ns)
            following += missed * task.interval_ns
        task.next_due = following

    def _check_watchdog(self, task: Task, exec_ns: int) -> None:
        """CODESYS-style watchdog, after a scan: a fault when the scan exceeds the
        watchdog time in `watchdog_sensitivity` consecutive cycles, or when this one scan
        took longer than watchdog time × sensitivity (in virtual time that one usually
        faulted inside the scan already: see _watchdog_expired)."""
        if task.watchdog_ns is None:
            return
        if exec_ns <= task.watchdog_ns:
            task._too_long_in_a_row = 0
            return
        task._too_long_in_a_row += 1
        if task._too_long_in_a_row >= task.watchdog_sensitivity:
            raise WatchdogFault(f"watchdog of task {task.name}: the scan took "
                                f"{exec_ns / 1e6:.3f} ms, longer than its "
                                f"{task.watchdog_ns / 1e6:.3f} ms, "
                                f"{task._too_long_in_a_row} time(s) in a row", task.span)
        if exec_ns > task.watchdog_ns * task.watchdog_sensitivity:
            raise WatchdogFault(f"watchdog of task {task.name}: the scan took "
                                f"{exec_ns / 1e6:.3f} ms, longer than {_limit_text(task)}",
                                task.span)

    def _watchdog_expired(self, now: float) -> None:
        """Raise the WatchdogFault of the running scan whose watchdog deadline `now` has
        passed (the earliest, if several have): the scan has run longer than watchdog
        time × sensitivity and is still running (an endless loop, usually)."""
        expired = [t for t in self.cpu.running if t._deadline <= now]
        task = min(expired, key=lambda t: t._deadline)
        # The statement the fault stops at is the innermost running task's: when that is
        # not the expired one, it is what has held the expired scan up.
        top = self.cpu.running[-1]
        held = "" if top is task else \
            (f", held up by task {top.name}, whose scan has run "
             f"{(now - top._scan_start) / 1e9:.4g} s and is running here")
        if task.watchdog_ns is None:
            raise WatchdogFault(f"watchdog: the scan of task {task.name} has run longer than "
                                f"{self.default_watchdog_ns / 1e9:g} s of modelled time and is "
                                f"still running{held} (the limit of a task without a watchdog "
                                "of its own: --watchdog)")  # located at the statement it stopped
        raise WatchdogFault(f"watchdog of task {task.name}: the scan has run longer than "
                            f"{_limit_text(task)} and is still running{held}",
                            task.span if top is task else None)


def _grid_at_or_after(now: float, interval_ns: int) -> int:
    """The first multiple of `interval_ns` at or after `now`."""
    return -(-int(now) // interval_ns) * interval_ns


def _limit_text(task: Task) -> str:
    """The longest scan a task's watchdog lets end: 'its 50.000 ms watchdog', or with a
    sensitivity of 3 '24.000 ms (its 8.000 ms watchdog × 3)'."""
    text = f"its {task.watchdog_ns / 1e6:.3f} ms watchdog"
    if task.watchdog_sensitivity == 1:
        return text
    limit = task.watchdog_ns * task.watchdog_sensitivity
    return f"{limit / 1e6:.3f} ms ({text} × {task.watchdog_sensitivity})"


def _try_fifo() -> bool:
    """Ask for the SCHED_FIFO real-time policy, where the OS permits it (root or
    CAP_SYS_NICE on Linux); True if granted. Without it the run still works, with the
    jitter the normal scheduler gives."""
    import os

    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(10))
        return True
    except (AttributeError, PermissionError, OSError):
        return False
