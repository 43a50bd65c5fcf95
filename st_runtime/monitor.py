"""The terminal scan-time monitor: a live view of a running machine, the equivalent of the
CODESYS task monitor next to the paper's HMI display.

Three layers, each usable alone:

- `take_snapshot` reads a running machine into a `Snapshot`: plain data, no references
  back into the run (task statistics, the HMI variables and their recent trend, virtual
  time, the real-time factor, the scenario step, problems, the last lines of the run's
  log).
- `render(snapshot)` turns a snapshot into a rich renderable, and `render_text` into
  plain text of a given width: pure functions, tested against golden text.
- `Monitor` drives the view while the machine runs: `observe(now_ns, step)` is called
  between slices of the run; about ten times a wall second it takes a snapshot, redraws
  (a full-screen rich Live on a terminal, a plain-text summary every few seconds
  otherwise) and reads the keys: `q` quits (raises `MonitorQuit`), space pauses and
  resumes, `+`/`-` change the pace of virtual time. `Progress` is the small variant for
  runs without `--monitor`: a progress bar on a terminal, nothing otherwise.
"""

from __future__ import annotations

import math
import os
import select
import sys
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, TextIO

from .runtime import run_log

REFRESH_S = 0.1
"""Wall time between redraws (about ten per second)."""

TREND_LENGTH = 24
"""Samples kept for each HMI variable's sparkline (one per redraw)."""

PLAIN_EVERY_S = 2.0
"""Wall time between plain-text summaries when the output is not a terminal."""

LOG_LINES = 4
"""The last lines of the run's log (ADSLOGSTR & co) the screen shows."""

KEPT_LOG_LINES = 1000
"""Lines of the log kept while the screen hides stderr, printed when it closes."""

PACES: tuple[Optional[float], ...] = (0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0,
                                      200.0, 500.0, None)
"""The paces `+`/`-` step through: virtual seconds per wall second; None: as fast as the
host can (unpaced virtual time)."""

_BLOCKS = "▁▂▃▄▅▆▇█"


class MonitorQuit(Exception):
    """The operator pressed `q`: stop the run cleanly at the present virtual time."""


# ==================================================================== snapshot

@dataclass(frozen=True)
class TaskView:
    """One task's row: its settings, state and scan statistics (times in µs)."""

    name: str
    kind: str
    interval_us: Optional[float]
    priority: int
    state: str
    cycles: int
    last_us: Optional[float]
    mean_us: Optional[float]
    min_us: Optional[float]
    max_us: Optional[float]
    p99_us: Optional[float]
    own_max_us: Optional[float]       # without the scans of tasks that preempted it
    own_mean_us: Optional[float]
    jitter_min_us: Optional[float]
    jitter_max_us: Optional[float]
    overruns: int
    watchdog_margin_us: Optional[float]   # watchdog (or the interval) less the longest scan
    load_share: float                 # this task's own execution time / elapsed time


@dataclass(frozen=True)
class HmiView:
    """One HMI variable: its name, value as shown, unit and recent trend."""

    name: str
    value: str
    unit: str
    trend: tuple[float, ...]


@dataclass(frozen=True)
class Snapshot:
    """Everything the monitor shows at one instant."""

    title: str
    now_s: float
    duration_s: Optional[float]
    clock: str                        # "virtual", "virtual ×5 paced", "real time"
    realtime_factor: Optional[float]  # virtual seconds per wall second, lately
    paused: bool
    tasks: tuple[TaskView, ...]
    hmi: tuple[HmiView, ...] = ()
    step: Optional[str] = None        # the scenario's last action, or the verdict at the end
    problems: tuple[str, ...] = ()    # faults, failed expectations (shown in red)
    keys: bool = True                 # whether the key help applies (a terminal)
    forced: tuple[str, ...] = ()      # forces in effect (`name = value`), from the HMI link
    log: tuple[str, ...] = ()         # the last lines of the run's log (ADSLOGSTR & co)
    verdict: Optional[str] = None     # the run's pass/fail line at the end, never cut


def task_views(scheduler: Any, now_ns: float) -> tuple[TaskView, ...]:
    """The task rows of a scheduler at `now_ns` (its own time base)."""
    running = {id(t) for t in scheduler.cpu.running}
    views = []
    for task in scheduler.tasks:
        s = task.stats.summary()
        if id(task) in running:
            state = "running"
        elif task.kind == "event":
            state = "armed" if task.next_due == math.inf else "ready"
        else:
            state = "ready" if task.next_due <= now_ns else "waiting"
        limit = task.watchdog_ns or task.interval_ns
        longest = task.stats.exec.high
        margin = None if limit is None or longest is None else (limit - longest) / 1000.0
        load = task.stats.busy_ns / now_ns if now_ns > 0 else 0.0
        views.append(TaskView(
            task.name, task.kind, None if task.interval_ns is None else task.interval_ns / 1000.0,
            task.priority, state, s["cycles"], s["exec_last_us"], s["exec_mean_us"],
            s["exec_min_us"], s["exec_max_us"], s["exec_p99_us"], s["own_max_us"],
            s["own_mean_us"], s["jitter_min_us"], s["jitter_max_us"], s["overruns"], margin,
            load))
    return tuple(views)


def format_value(value: Any) -> str:
    """A variable's value as the HMI shows it: numbers with 4 significant digits at most
    two decimals' worth, booleans as TRUE/FALSE, enums by name."""
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, float):
        if math.isnan(value):
            return "-"
        return f"{value:.1f}" if abs(value) >= 100 else f"{value:.3g}" if value else "0"
    return str(value)


def sparkline(values: tuple[float, ...] | list[float], width: int = TREND_LENGTH) -> str:
    """The last `width` values as block characters, scaled between their min and max."""
    values = [v for v in values[-width:] if not math.isnan(v)]
    if not values:
        return ""
    low, high = min(values), max(values)
    if high - low < 1e-12 * max(1.0, abs(high)):
        return _BLOCKS[0] * len(values)
    scale = (len(_BLOCKS) - 1) / (high - low)
    return "".join(_BLOCKS[int(round((v - low) * scale))] for v in values)


# ==================================================================== view

def _ms(us: Optional[float]) -> str:
    return "-" if us is None else f"{us / 1000.0:.2f}"


def _interval(view: TaskView) -> str:
    if view.interval_us is None:
        return view.kind
    ms = view.interval_us / 1000.0
    return f"{ms:g}ms"


def render(snapshot: Snapshot, height: Optional[int] = None) -> Any:
    """The monitor's screen for a snapshot: a header line, the task table (settings and
    state), the scan-time table, the HMI variables with trends, the scenario step and the
    problems in red. With `height` (a full screen's rows) the HMI table gets the rows the
    rest leaves, and says how many variables it could not show, so the verdict and the
    keys at the bottom are never cut off."""
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    done = f" / {snapshot.duration_s:g} s" if snapshot.duration_s is not None else ""
    factor = "" if snapshot.realtime_factor is None else f"  ×{snapshot.realtime_factor:.3g} real time"
    header = Text(f"{snapshot.title}  t = {snapshot.now_s:.2f} s{done}{factor}  [{snapshot.clock}]",
                  style="bold")
    if snapshot.paused:
        header.append("  PAUSED", style="bold yellow")

    tasks = Table(title=None, box=None, pad_edge=False, header_style="bold", expand=False,
                  padding=(0, 1, 0, 0))
    for name, justify in (("task", "left"), ("kind", "left"), ("interval", "right"),
                          ("prio", "right"), ("state", "left"), ("cycles", "right"),
                          ("overruns", "right"), ("wd margin", "right"), ("load", "right")):
        tasks.add_column(name, justify=justify, no_wrap=True)
    for v in snapshot.tasks:
        tasks.add_row(v.name, v.kind, _interval(v), str(v.priority), v.state, str(v.cycles),
                      Text(str(v.overruns), style="red" if v.overruns else ""),
                      "-" if v.watchdog_margin_us is None else
                      Text(f"{v.watchdog_margin_us / 1000.0:.2f}ms",
                           style="red" if v.watchdog_margin_us < 0 else ""),
                      f"{100.0 * v.load_share:.1f}%")

    scans = Table(box=None, pad_edge=False, header_style="bold", expand=False,
                  padding=(0, 1, 0, 0),
                  title="scan times, ms (own: without the scans of the tasks that preempted it)",
                  title_justify="left", title_style="")
    for name in ("task", "last", "mean", "min", "max", "p99", "own mean", "own max",
                 "jitter min", "jitter max"):
        scans.add_column(name, justify="left" if name == "task" else "right", no_wrap=True)
    for v in snapshot.tasks:
        scans.add_row(v.name, _ms(v.last_us), _ms(v.mean_us), _ms(v.min_us), _ms(v.max_us),
                      _ms(v.p99_us), _ms(v.own_mean_us), _ms(v.own_max_us),
                      _ms(v.jitter_min_us), _ms(v.jitter_max_us))

    parts: list[Any] = [header, tasks, scans]
    if snapshot.hmi:
        hmi = Table(box=None, pad_edge=False, header_style="bold", expand=False,
                    padding=(0, 1, 0, 0))
        half = (len(snapshot.hmi) + 1) // 2
        for _ in range(2 if len(snapshot.hmi) > 1 else 1):
            hmi.add_column("HMI", no_wrap=True)
            hmi.add_column("value", justify="right", no_wrap=True)
            hmi.add_column("", no_wrap=True)
            hmi.add_column("trend", no_wrap=True, style="cyan")
        rows = list(snapshot.hmi)
        pairs = list(zip(rows[:half], rows[half:] + [None] * (2 * half - len(rows))))
        room = None if height is None else height - _rows_besides_hmi(snapshot) - 1
        if room is not None and room < len(pairs):
            pairs = pairs[:max(room - 1, 0)]
        for left, right in pairs:
            cells = _hmi_cells(left)
            if len(snapshot.hmi) > 1:
                cells += _hmi_cells(right) if right is not None else ["", "", "", ""]
            hmi.add_row(*cells)
        parts.append(hmi)
        shown = sum(1 for pair in pairs for view in pair if view is not None)
        if shown < len(rows):
            parts.append(Text(f"... {len(rows) - shown} more HMI variables (a taller "
                              "terminal shows them)", style="dim"))
    if snapshot.step:
        parts.append(Text(snapshot.step, overflow="ellipsis", no_wrap=True))
    if snapshot.verdict:           # wrapped, not cut: its last word is the verdict
        passed = "): passed" in snapshot.verdict
        parts.append(Text(snapshot.verdict, style="bold green" if passed else "bold red"))
    if snapshot.forced:
        parts.append(Text("forced: " + ", ".join(snapshot.forced), style="bold yellow",
                          overflow="ellipsis", no_wrap=True))
    for line in snapshot.log:
        parts.append(Text(line, style="red" if " error at " in line else "",
                          overflow="ellipsis", no_wrap=True))
    for problem in snapshot.problems:
        parts.append(Text(problem, style="bold red"))
    if snapshot.keys:
        parts.append(Text("q quit   space pause   + faster   - slower", style="dim"))
    return Group(*parts)


def _rows_besides_hmi(snapshot: Snapshot) -> int:
    """The screen rows everything but the HMI table takes: the header, both task tables,
    and the lines below (the verdict counted as two: it wraps on 80 columns)."""
    below = (bool(snapshot.step) + 2 * bool(snapshot.verdict) + bool(snapshot.forced)
             + len(snapshot.log) + len(snapshot.problems) + bool(snapshot.keys))
    return 1 + (1 + len(snapshot.tasks)) + (2 + len(snapshot.tasks)) + below


def _hmi_cells(view: HmiView) -> list[str]:
    name = view.name[len("GLOBALS."):] if view.name.startswith("GLOBALS.") else view.name
    return [name, view.value, view.unit, sparkline(view.trend, 10)]


def render_text(snapshot: Snapshot, width: int = 80) -> str:
    """The view as plain text `width` columns wide (no colours): the form printed when
    the output is not a terminal, and the form tests compare."""
    import io

    from rich.console import Console

    console = Console(file=io.StringIO(), width=width, color_system=None, force_terminal=False,
                      legacy_windows=False, emoji=False, highlight=False)
    console.print(render(snapshot))
    return "\n".join(line.rstrip() for line in console.file.getvalue().splitlines()) + "\n"


# ==================================================================== live loop

class _Keys:
    """Single key presses from a terminal's stdin, without waiting (cbreak mode while
    active, restored on exit). On anything but a terminal it reads nothing."""

    def __init__(self, stream: TextIO):
        self.stream = stream
        self.saved: Any = None
        self.active = False

    def __enter__(self) -> "_Keys":
        try:
            fd = self.stream.fileno()
            self.active = os.isatty(fd)
        except (AttributeError, ValueError, OSError):
            self.active = False
        if self.active:
            import termios
            import tty

            self.saved = termios.tcgetattr(fd)
            tty.setcbreak(fd)
        return self

    def __exit__(self, *exc: Any) -> None:
        if self.active and self.saved is not None:
            import termios

            termios.tcsetattr(self.stream.fileno(), termios.TCSADRAIN, self.saved)

    def read(self) -> str:
        """The keys pressed since the last call ('' if none)."""
        if not self.active:
            return ""
        fd = self.stream.fileno()
        keys = ""
        while select.select([fd], [], [], 0)[0]:
            chunk = os.read(fd, 64)
            if not chunk:
                break
            keys += chunk.decode(errors="ignore")
        return keys


def _full_screen(out: TextIO) -> Any:
    """A rich Live on the alternate screen of terminal `out`, redrawn only when told."""
    from rich.console import Console
    from rich.live import Live

    return Live(console=Console(file=out), screen=True, auto_refresh=False,
                redirect_stdout=False, redirect_stderr=False)


def _draw_screen(out: TextIO, snapshots: Any) -> None:
    """The full-screen view, redrawn for every snapshot received until None arrives."""
    import signal

    # Ctrl-C reaches the whole process group; the run's process handles it and then
    # closes this view, which must not die half-way through a frame.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    with _full_screen(out) as live:
        while True:
            snapshot = snapshots.recv()
            if snapshot is None:
                break
            live.update(render(snapshot, live.console.size.height), refresh=True)


class _Screen:
    """Where the live view is drawn. Laying out and writing a frame costs about 8 ms of
    Python, which at ten frames a second would take 8 % from the run; so where the
    platform can fork, a child process draws the snapshots (plain data, cheap to send)
    on the second core, and the run only builds them. Elsewhere it draws in-process."""

    def __init__(self, out: TextIO):
        import multiprocessing

        self.out = out
        self.process: Any = None
        if "fork" in multiprocessing.get_all_start_methods():
            context = multiprocessing.get_context("fork")
            receive, self.send = context.Pipe(duplex=False)
            self.process = context.Process(target=_draw_screen, args=(out, receive),
                                           daemon=True)
            self.process.start()
            receive.close()
        else:
            self.live = _full_screen(out)
            self.live.__enter__()

    def show(self, snapshot: Snapshot) -> None:
        """Draw this snapshot."""
        if self.process is not None:
            self.send.send(snapshot)
        else:
            self.live.update(render(snapshot, self.live.console.size.height), refresh=True)

    def close(self) -> None:
        """Leave the full-screen view (the terminal is as it was)."""
        if self.process is not None:
            try:
                self.send.send(None)
                self.send.close()
            except (BrokenPipeError, OSError):
                pass
            self.process.join(timeout=5)
            if self.process.is_alive():
                self.process.terminate()
            self.process = None
        else:
            self.live.__exit__(None, None, None)


@dataclass
class _Hmi:
    name: str
    unit: str
    read: Callable[[], Any]
    names: dict[int, str] = field(default_factory=dict)   # an enum's value -> its name
    trend: deque = field(default_factory=lambda: deque(maxlen=TREND_LENGTH))

    def shown(self, value: Any) -> str:
        """`value` (read from this variable) as the view shows it."""
        if self.names and isinstance(value, int) and not isinstance(value, bool):
            return self.names.get(value, str(value))
        return format_value(value)


def hmi_entries(machine: Any, names: list[str], units: dict[str, str]
                ) -> list[tuple[str, str, Callable[[], Any], dict[int, str]]]:
    """(name, unit, reader, enum value names) for each HMI variable or signal of a
    machine: what `Monitor` takes as `hmi`. The unit is the one `units` gives, else the
    one the plant declares for a plant signal, followed by the range the plant declares
    (`m 0..2`)."""
    from .semantics import types as T

    entries = []
    for name, read in machine.columns(names):
        var_type = T.strip(machine.signal_type(name))
        labels = {value: spelling for spelling, value in var_type.values.values()} \
            if isinstance(var_type, T.EnumType) else {}
        unit = units.get(name) or machine.signal_unit(name)
        bounds = machine.signal_range(name)
        if bounds is not None:
            low, high = ("" if b is None else f"{b:g}" for b in bounds)
            unit = f"{unit} {low}..{high}".strip()
        entries.append((name, unit, read, labels))
    return entries


class Monitor:
    """Watches a running machine (see the module docstring). Use as a context manager
    around the run and pass `observe` as the run's observer; `problem(text)` adds a fault
    or failed expectation to the screen."""

    def __init__(self, machine: Any, title: str, duration_ns: Optional[int],
                 hmi: list[tuple[str, str, Callable[[], Any], dict[int, str]]] = (),
                 out: TextIO = sys.stdout, keys_from: TextIO = sys.stdin,
                 realtime: bool = False, forced: Callable[[], list[str]] = list):
        self.machine = machine
        self.scheduler = machine.program.task_model()
        self.title = title
        self.duration_ns = duration_ns
        self.hmi = [_Hmi(name, unit, read, labels) for name, unit, read, labels in hmi]
        self.out = out
        self.terminal = hasattr(out, "isatty") and out.isatty()
        self.keys = _Keys(keys_from) if self.terminal else None
        self.realtime = realtime
        self.forced = forced
        self.paused = False
        self.step: Optional[str] = None
        self.verdict: Optional[str] = None
        self.problems: list[str] = []
        self.screen: Optional[_Screen] = None
        self._last_draw = 0.0
        self._last_plain = 0.0
        self._rate_mark: Optional[tuple[float, float]] = None   # (wall s, virtual s)
        self.realtime_factor: Optional[float] = None
        self.now_ns = 0
        self.log: deque[str] = deque(maxlen=LOG_LINES)
        self.logged: list[str] = []      # the session's log, printed when the screen closes

    # ------------------------------------------------------------ context

    def __enter__(self) -> "Monitor":
        run_log.listen(self._logged)
        if self.terminal:
            self.keys.__enter__()
            self.screen = _Screen(self.out)
            run_log.echo(False)          # stderr would tear the screen: shown on it instead
        self._rate_mark = (time.perf_counter(), 0.0)
        self.draw(force=True)
        return self

    def __exit__(self, *exc: Any) -> None:
        run_log.unlisten(self._logged)
        if self.screen is not None:
            self.screen.close()
            self.screen = None
            run_log.restore_echo()
            for line in self.logged:     # the log, which the screen only showed the end of
                print(line, file=sys.stderr)
        if self.keys is not None:
            self.keys.__exit__(*exc)

    def _logged(self, line: str) -> None:
        self.log.append(line)
        if self.screen is not None and len(self.logged) < KEPT_LOG_LINES:
            self.logged.append(line)

    # ------------------------------------------------------------ the run's hook

    def observe(self, now_ns: int, step: Optional[str] = None) -> None:
        """Called between slices of the run: redraw when due, act on keys, wait while
        paused. Raises MonitorQuit when `q` is pressed."""
        self.now_ns = now_ns
        if step is not None:
            self.step = f"step {step}"
        if time.perf_counter() - self._last_draw < REFRESH_S:
            return          # called after every sample step: only a clock read until due
        self._handle_keys()
        self.draw()
        if not self.paused:
            return
        began = time.perf_counter_ns()
        while self.paused:
            time.sleep(REFRESH_S / 2)
            self._handle_keys()
            self.draw()
        # Resumed: the paced clock goes on where it stopped, without catching up.
        self.scheduler.hold_pace(time.perf_counter_ns() - began)
        self._rate_mark = (time.perf_counter(), now_ns / 1e9)   # no rate across a pause

    def finish(self, verdict: Optional[str] = None) -> None:
        """The run is over: show the final screen (with `verdict`, e.g. the scenario's
        pass/fail line, and any problems). On a terminal it stays until a key is pressed,
        so a fault can be read."""
        self.verdict = verdict
        self.draw(force=True)
        if self.screen is not None and self.keys is not None and self.keys.active:
            self.problems.append("the run has ended: press any key")
            self.draw(force=True)
            while not self.keys.read():
                time.sleep(REFRESH_S / 2)

    def problem(self, text: str) -> None:
        """Show a fault or failed expectation (in red) from now on."""
        self.problems.append(text)
        self.draw(force=True)

    # ------------------------------------------------------------ drawing

    def snapshot(self) -> Snapshot:
        """The present state as a Snapshot (samples the HMI trends)."""
        now_s = self.now_ns / 1e9
        shown = []
        for item in self.hmi:
            value = item.read()
            if isinstance(value, (int, float)):
                item.trend.append(float(value))
            shown.append(HmiView(item.name, item.shown(value), item.unit, tuple(item.trend)))
        return Snapshot(
            self.title, now_s, None if self.duration_ns is None else self.duration_ns / 1e9,
            self._clock_text(), self.realtime_factor, self.paused,
            task_views(self.scheduler, self.scheduler.now()),
            tuple(shown),
            self.step, tuple(self.problems), keys=self.terminal, forced=tuple(self.forced()),
            log=tuple(self.log), verdict=self.verdict)

    def draw(self, force: bool = False) -> None:
        """Redraw if a refresh is due (or `force`)."""
        wall = time.perf_counter()
        if not force and wall - self._last_draw < REFRESH_S:
            return
        self._last_draw = wall
        self._update_rate(wall)
        if self.screen is not None:
            self.screen.show(self.snapshot())
        elif force or wall - self._last_plain >= PLAIN_EVERY_S:
            self._last_plain = wall
            self.out.write(render_text(self.snapshot()) + "\n")
            self.out.flush()

    def _update_rate(self, wall: float) -> None:
        mark_wall, mark_virtual = self._rate_mark or (wall, 0.0)
        if wall - mark_wall >= 0.5:
            self.realtime_factor = (self.now_ns / 1e9 - mark_virtual) / (wall - mark_wall)
            self._rate_mark = (wall, self.now_ns / 1e9)

    def _clock_text(self) -> str:
        if self.realtime:
            return "real time"
        speed = self.scheduler.speed
        return "virtual, unpaced" if not speed else f"virtual, paced ×{speed:g}"

    # ------------------------------------------------------------ keys

    def _handle_keys(self) -> None:
        if self.keys is None:
            return
        for key in self.keys.read():
            if key in "qQ":
                raise MonitorQuit()
            if key == " ":
                self.paused = not self.paused
                self.draw(force=True)
            elif key in "+=-_" and not self.realtime:
                self._change_pace(+1 if key in "+=" else -1)

    def _change_pace(self, direction: int) -> None:
        speed = self.scheduler.speed
        index = PACES.index(None) if not speed else \
            min(range(len(PACES) - 1), key=lambda i: abs(PACES[i] - speed))
        index = max(0, min(len(PACES) - 1, index + direction))
        self.scheduler.speed = PACES[index]
        self.draw(force=True)


class Progress:
    """A progress bar of virtual time for a long run without --monitor: on a terminal
    only (rich), removed at the end. Use as a context manager; `observe` is the hook."""

    def __init__(self, duration_ns: int, out: TextIO = sys.stderr):
        self.duration_ns = duration_ns
        self.out = out
        self.bar: Any = None
        self.task: Any = None
        self._last = 0.0

    def __enter__(self) -> "Progress":
        if hasattr(self.out, "isatty") and self.out.isatty():
            from rich.console import Console
            from rich.progress import BarColumn, Progress as RichProgress, TextColumn, TimeRemainingColumn

            self.bar = RichProgress(TextColumn("virtual time"), BarColumn(),
                                    TextColumn("{task.completed:.1f} / {task.total:g} s"),
                                    TimeRemainingColumn(), console=Console(file=self.out),
                                    transient=True)
            self.bar.__enter__()
            self.task = self.bar.add_task("run", total=self.duration_ns / 1e9)
        return self

    def __exit__(self, *exc: Any) -> None:
        if self.bar is not None:
            self.bar.__exit__(*exc)
            self.bar = None

    def observe(self, now_ns: int, step: Optional[str] = None) -> None:
        """Advance the bar (at most ten updates a wall second)."""
        if self.bar is None:
            return
        wall = time.perf_counter()
        if wall - self._last >= REFRESH_S:
            self._last = wall
            self.bar.update(self.task, completed=min(now_ns, self.duration_ns) / 1e9)


def run_observed(machine: Any, duration_ns: int, observer: Callable[[int, Optional[str]], None],
                 slice_ns: Optional[int] = None) -> None:
    """Run the machine for `duration_ns` in slices (default: its sample period, at least
    10 ms), calling `observer(now_ns)` after each; the trace is closed at the end, also
    when the observer or a fault stops the run."""
    step = slice_ns or max(machine.sample_period_ns or 10_000_000, 10_000_000)
    done = 0
    try:
        with machine.program.watchdog:        # armed once, not per slice
            while done < duration_ns:
                chunk = min(step, duration_ns - done)
                machine.advance(chunk, then_ns=duration_ns - done - chunk)   # as one run
                done += chunk
                observer(done)
    finally:
        machine.close()
