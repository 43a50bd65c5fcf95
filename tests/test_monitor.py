"""The terminal scan-time monitor (st_runtime/monitor.py): the view as a pure function of
a snapshot against golden text at 80 columns, the snapshot of a real run, the live loop
under a pseudo-terminal (keys, clean quit), the plain-text fallback and the progress bar
(off when not a terminal), and the scheduler's own-time statistic it shows."""

from __future__ import annotations

import io
import os
import subprocess
import sys
import time

import pytest

from st_runtime.monitor import (PACES, HmiView, Monitor, Snapshot, TaskView,
                                format_value, hmi_entries, render_text, run_observed,
                                sparkline)

from conftest import ROOT

GOLDEN = ROOT / "tests" / "golden" / "monitor"
WINDER = ROOT / "programs" / "winder"


def default_scenario_s() -> int:
    """The duration of the run `stplc monitor programs/winder` makes, s: its default
    scenario's (the project's [project] scenario)."""
    import tomllib

    project = tomllib.loads((WINDER / "stplc.toml").read_text())["project"]
    scenario = tomllib.loads((WINDER / project["scenario"]).read_text())["scenario"]
    duration = scenario["duration"]
    assert duration.startswith("T#") and duration.endswith("s") and duration[2:-1].isdigit()
    return int(duration[2:-1])


def stplc(*args: str, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", *args], capture_output=True,
                          text=True, cwd=ROOT, **kw)


def task(name, kind="cyclic", interval=10_000.0, priority=0, **stats) -> TaskView:
    fields = dict(state="waiting", cycles=1000, last_us=580.0, mean_us=584.0, min_us=580.0,
                  max_us=600.0, p99_us=600.0, own_max_us=600.0, own_mean_us=584.0,
                  jitter_min_us=0.0, jitter_max_us=0.0, overruns=0,
                  watchdog_margin_us=9400.0, load_share=0.058)
    fields.update(stats)
    return TaskView(name, kind, interval, priority, **fields)


SNAPSHOT = Snapshot(
    title="winder", now_s=123.45, duration_s=200.0, clock="virtual, paced ×5",
    realtime_factor=4.98, paused=False,
    tasks=(task("Interrupt"),
           task("Control", interval=50_000.0, priority=1, cycles=200, last_us=3810.0,
                mean_us=3909.9, min_us=3610.0, max_us=3930.0, p99_us=3930.0,
                own_max_us=3930.0, own_mean_us=3909.9, jitter_min_us=580.0,
                jitter_max_us=580.0, watchdog_margin_us=46070.0, load_share=0.078),
           task("MainTask", interval=20_000.0, priority=2, state="ready", cycles=500,
                last_us=1665.0, mean_us=2300.0, min_us=1665.0, max_us=6250.0, p99_us=6000.0,
                own_max_us=1685.0, own_mean_us=1665.1, jitter_min_us=580.0,
                jitter_max_us=4510.0, overruns=2, watchdog_margin_us=-250.0,
                load_share=0.083)),
    hmi=(HmiView("GLOBALS.hmiTension", "801.5", "N", (790.0, 805.0, 800.0, 801.5)),
         HmiView("GLOBALS.hmiSpeed", "25", "m/s", (24.0, 24.9, 25.0, 25.0)),
         HmiView("GLOBALS.hmiMachineState", "Running", "", (2.0, 2.0, 2.0, 2.0))),
    step="step #3 at 10s: set GLOBALS.hmiRun = True",
    problems=("programs/winder/tension_regulator.st:120:9: fault: division by zero",))


def test_the_view_of_a_snapshot_matches_the_golden_text_at_80_columns():
    text = render_text(SNAPSHOT, width=80)
    golden = GOLDEN / "snapshot_80.txt"
    if os.environ.get("STPLC_UPDATE_GOLDEN"):
        # A recording checks nothing: the review of its diff and the next run do.
        if golden.read_text(encoding="utf-8") != text:
            golden.write_text(text, encoding="utf-8")
            pytest.skip("golden file snapshot_80.txt rewritten: review the diff")
        pytest.skip("golden file snapshot_80.txt unchanged (STPLC_UPDATE_GOLDEN)")
    assert text == golden.read_text(encoding="utf-8")
    lines = text.splitlines()
    assert max(len(line) for line in lines) <= 80 and len(lines) <= 24   # an 80×24 terminal


def test_forces_from_the_hmi_link_are_shown():
    from dataclasses import replace

    text = render_text(replace(SNAPSHOT, forced=("GLOBALS.hmiEPVoltage = 7.5",)), width=80)
    assert "forced: GLOBALS.hmiEPVoltage = 7.5" in text


def test_a_paused_snapshot_says_so_and_shows_no_key_help_off_a_terminal():
    from dataclasses import replace

    text = render_text(replace(SNAPSHOT, paused=True, keys=False, problems=()), width=80)
    assert "PAUSED" in text.splitlines()[0]
    assert "q quit" not in text and "fault" not in text


@pytest.mark.parametrize("values, expected", [
    ([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0], "▁▂▃▄▅▆▇█"),
    ([5.0, 5.0, 5.0], "▁▁▁"),
    ([], ""),
    ([1.0, float("nan"), 3.0], "▁█"),
])
def test_sparkline(values, expected):
    assert sparkline(values) == expected


def test_sparkline_keeps_the_last_values():
    assert sparkline(list(range(100)), width=4) == "▁▃▆█"


@pytest.mark.parametrize("value, shown", [
    (True, "TRUE"), (False, "FALSE"), (801.4567, "801.5"), (25.0, "25"), (0.0, "0"),
    (3.0396, "3.04"), (float("nan"), "-"), (42, "42")])
def test_format_value(value, shown):
    assert format_value(value) == shown


def winder_machine():
    from st_runtime.machine import Machine
    from st_runtime.project import load_project
    from st_runtime.runtime.program import load

    project = load_project(WINDER / "stplc.toml")
    program = load(project.sources, timing="virtual", profile=project.cpu,
                   libraries=project.libraries)
    program.task_model()
    return project, program, Machine(program, project.coupling(program))


# The winder's modelled scan times, derived from the cost model rather than recorded:
# docs/tasks.md's `paper-plc` profile (the project's [cpu]) charges 20 µs a statement,
# 40 µs more for each call in it (standard functions and conversions included; a standard
# FB, or a library's native one, costs its call alone), 5 µs for each located variable
# copied to or from the image and 500 µs a scan. An IF or a CASE is one statement, with
# the calls of all its conditions; the statements of the branch it takes count their own.
# The statements each scan executes are counted by hand in programs/winder/*.st (and the
# Tc2_System library's tasks.st, which F_TaskCycleTime calls), on the path this run
# takes: nothing sets the E-stop circuit input %IX8.2, so the regulator stays in its
# E-stop at standstill, where the brake ramps to its standstill hold; the line ramp is
# at rest on its 0 m/s target. (statements, calls) of each POU body in one scan:
PAPER_PLC_US = {"statement": 20.0, "call": 40.0, "located": 5.0, "scan": 500.0}
CONTROL_SCAN_PATH = {
    "TensionControl: 8 input copies, IF cycleTime, control(...), 5 output copies, "
    "gStatus, F_ShowStatus(...)": (17, 2),
    "F_ShowStatus: 24 assignments": (24, 0),
    "FB_TensionControl: 105 statements at its top level and 11 in the branches taken (IF "
    "NOT moving, IF eStop, the IFs that drop runArmed, arm it and drop running, IF NOT "
    "bRun, CASE EStop's two, IF stopKind = EStop, ELSIF holdActive, ELSE Auto); calls: "
    "26 FBs (4 FB_AnalogIn, the encoder, 3 FB_LowPass, 7 TON, the tension sensor, the "
    "ramp limits, the line ramp, the diameter, 2 FB_RateLimiter, the feed-forward, the "
    "PI, 2 FB_AnalogOut, the alarm word), F_RollInertia, 7 ABS, 5 SEL, 3 MAX and "
    "TIME_TO_REAL": (116, 43),
    "FB_AnalogIn x 4: IF, rawClamped (LIMIT), value (2 DINT_TO_REAL), fault": (4 * 4, 4 * 3),
    "FB_EncoderSpeed, counting: ts (TIME_TO_REAL), IF, delta (2 UINT_TO_DINT), IF wrap, "
    "rawSpeed (DINT_TO_REAL), filter(...), speed, countLast, started": (9, 5),
    "FB_LowPass x 6 (the encoder's, pressureModel, speedModel, lineAccel, the tension "
    "sensor's, the feed-forward's): ts (TIME_TO_REAL), IF, y": (6 * 3, 6 * 1),
    "F_RollInertia: r2, c2, the inertia (MAX)": (3, 1),
    "FB_TensionSensor: sampleGood (ABS), IF sampleGood: lastGood, filter(...), started; "
    "value, implausible (2 ABS, MAX), badTimer, implausibleTimer, fault": (10, 7),
    "FB_RampLimits: torqueMax, damping, perAccel, held (a MAX each but the first), accel, "
    "decel, tripDecel, eStopDecel (a LIMIT each), jerk (LIMIT, MIN), jerkUp (LIMIT, LN, "
    "2 MAX)": (10, 13),
    "FB_LineRamp at rest on its target: ts (TIME_TO_REAL), IF reset, jerk (MAX), step, "
    "IF upwards: towards, bound (MAX); gap, b, reachable (SQRT), b (LIMIT, 2 MIN, MAX), "
    "IF it lands (2 ABS): speed, accel (MAX)": (14, 11),
    "FB_DiameterCalc, not measuring: IF, radius (LIMIT)": (2, 1),
    "FB_RateLimiter setpointRamp, tracking: IF, out": (2, 0),
    "FB_BrakeFeedForward: ts (TIME_TO_REAL), accelFilter(...), accel, gain, perAccel "
    "(MAX), torque, voltage, IF: voltage, accelLast": (10, 3),
    "FB_RateLimiter holdRamp, ramping: IF, maxStep (2 MAX, TIME_TO_REAL), out (LIMIT)":
        (3, 4),
    "FB_TensionPI in track: ts (MAX, TIME_TO_REAL), error, pTerm, IF track: out (LIMIT); "
    "IF track OR manual: integral; manualLast, openLoopLast": (9, 3),
    "FB_AnalogOut x 2: IF, IF value >= engMin: clamped (MIN); raw (REAL_TO_INT, "
    "DINT_TO_REAL)": (2 * 4, 2 * 3),
    "FB_AlarmWord: acked, alarms, IF ack, alarms, acked": (5, 0),
}
# What the first scan does besides: (statements, calls)
FIRST_SCAN_PATH = {
    "TensionControl: cycleTime := F_TaskCycleTime() (the task's period, taken once)": (1, 1),
    "F_TaskCycleTime: the period (UDINT_TO_TIME, GETCURTASKINDEXEX)": (1, 2),
    "Tc2_System: GETCURTASKINDEXEX (STPLC_CURRENT_TASK), STPLC_CURRENT_TASK: fbTask(), "
    "IF, the 5 fields of the task's _TaskInfo, the result": (1 + 8, 1 + 1),
    "FB_TensionControl, IF NOT initDone: pressureModel and speedModel reset (2 FB_LowPass "
    "bodies), initDone": (3 + 2 * 3, 2 + 2 * 1),
    "FB_DiameterCalc's first call: filter reset to the full roll (an FB_LowPass), "
    "measured, started": (3 + 3, 1 + 1),
    "FB_EncoderSpeed's first call, without a count before it: ts, IF, countLast, started, "
    "and no filter": (-5 - 3, -4 - 1),
}
CONTROL_LOCATED = 13       # TensionControl: %IW0 %IW2 %IW4 %IW6 %IW16 %IW20 %IW22 %IX8.2,
                           # %QW0 %QW2 %QX8.0 %QX8.1 %QX8.3
# SimulationTick: 4 statements, and the `phase := 0` of every fifth interrupt.
INTERRUPT_STATEMENTS = (4, 5)


def modelled_us(statements: int, calls: int = 0, located: int = 0) -> float:
    """One scan's modelled time in the paper-plc profile, µs."""
    return (PAPER_PLC_US["scan"] + statements * PAPER_PLC_US["statement"]
            + calls * PAPER_PLC_US["call"] + located * PAPER_PLC_US["located"])


def test_the_snapshot_of_a_virtual_run_shows_tasks_hmi_units_and_enum_names():
    project, program, machine = winder_machine()
    out = io.StringIO()                        # not a terminal: plain-text summaries
    hmi = hmi_entries(machine, project.hmi_variables, project.hmi_units)
    with Monitor(machine, "winder", 2_000_000_000, hmi, out=out) as monitor:
        run_observed(machine, 2_000_000_000, monitor.observe)
        monitor.finish("done")
    shot = monitor.snapshot()
    assert shot.now_s == 2.0 and [t.name for t in shot.tasks] == ["Interrupt", "Control", "MainTask"]
    interrupt, control, main = shot.tasks
    # 2 s of 10, 50 and 20 ms periods
    assert (interrupt.cycles, control.cycles, main.cycles) == (200, 40, 100)
    statements = sum(s for s, _ in CONTROL_SCAN_PATH.values())
    calls = sum(c for _, c in CONTROL_SCAN_PATH.values())
    more_statements = sum(s for s, _ in FIRST_SCAN_PATH.values())
    more_calls = sum(c for _, c in FIRST_SCAN_PATH.values())
    steady = modelled_us(statements, calls, CONTROL_LOCATED)
    first = modelled_us(statements + more_statements, calls + more_calls, CONTROL_LOCATED)
    assert (statements, calls, steady, first) == (276, 117, 10765.0, 11365.0)
    quiet, resetting = (modelled_us(n) for n in INTERRUPT_STATEMENTS)
    assert (interrupt.min_us, interrupt.max_us) == (quiet, resetting) == (580.0, 600.0)
    # The Control scans (10.8 ms and more) are longer than the interrupt's 10 ms period:
    # the interrupt 10 ms after each scan's start (not a fifth one: 4 statements)
    # preempts it once, and its scan time is its own and that interrupt's.
    assert (control.min_us, control.max_us, control.own_max_us) == \
        (steady + quiet, first + quiet, first)
    assert control.watchdog_margin_us == 50_000 - (first + quiet)   # [tasks.Control] watchdog
    # Control falls due with an interrupt (phase 0, 4 statements) and starts after it.
    assert control.jitter_min_us == control.jitter_max_us == quiet
    # Its own time over the 2 s: the first scan and 39 more.
    assert control.load_share == pytest.approx((first + 39 * steady) / 2e6)
    hmi_by_name = {h.name: h for h in shot.hmi}
    assert hmi_by_name["GLOBALS.hmiTension"].unit == "N"
    assert hmi_by_name["GLOBALS.hmiMachineState"].value == "EStop"   # an enum by its name
    assert hmi_by_name["GLOBALS.hmiModeRequest"].value == "Auto"
    text = out.getvalue()
    assert text.count("winder  t = ") >= 2             # the first and the final summary
    assert "t = 2.00 s / 2 s" in text and "\ndone\n" in text


def test_pace_keys_step_through_the_paces():
    project, program, machine = winder_machine()
    monitor = Monitor(machine, "winder", None, out=io.StringIO())
    scheduler = program.task_model()
    assert scheduler.speed is None                       # unpaced virtual time
    monitor._change_pace(-1)
    assert scheduler.speed == PACES[-2]
    monitor._change_pace(+1)
    assert scheduler.speed is None
    scheduler.speed = 1.0
    monitor._change_pace(+1)
    assert scheduler.speed == 2.0
    for _ in range(len(PACES)):
        monitor._change_pace(-1)
    assert scheduler.speed == PACES[0]


def test_the_monitored_run_steps_the_tasks_as_the_plain_run(tmp_path):
    """The monitor runs in 10 ms refreshes, which end inside the 35 ms main scan of the
    preemption example: its interrupt runs 100 times a second, as in the plain run."""
    from st_runtime.machine import Machine
    from st_runtime.runtime.program import load

    example = str(ROOT / "programs" / "examples" / "preemption.st")
    plain = load([example], timing="virtual")
    plain.run_tasks(1_000_000_000)
    machine = Machine(load([example], timing="virtual"))
    seen = []
    run_observed(machine, 1_000_000_000, lambda now, step=None: seen.append(now), 10_000_000)
    assert len(seen) == 100
    observed = [[(t.name, t.stats.cycles, t.stats.exec_ns, t.stats.jitter_max_ns)
                 for t in prog.scheduler.tasks] for prog in (plain, machine.program)]
    assert observed[0] == observed[1] and observed[0][0][1] == 100


def test_own_scan_time_leaves_out_the_preempting_scans(tmp_path):
    """A 20 ms task whose scan (4 ms modelled) is preempted by a 1 ms interrupt: its scan
    time counts the interrupt scans inside it, its own time does not."""
    from st_runtime.runtime.cost import CostProfile
    from st_runtime.runtime.program import load

    source = """
PROGRAM Fast
VAR n : INT; END_VAR
n := n + 1;
END_PROGRAM
PROGRAM Slow
VAR i, s : INT; END_VAR
FOR i := 1 TO 40 DO
    s := s + i;
END_FOR
END_PROGRAM
CONFIGURATION C
    TASK Tick (INTERVAL := T#1ms, PRIORITY := 0);
    TASK Work (INTERVAL := T#20ms, PRIORITY := 1);
    PROGRAM F WITH Tick : Fast;
    PROGRAM S WITH Work : Slow;
END_CONFIGURATION
"""
    profile = CostProfile("test", statement_ns=50_000, call_ns=0, io_ns=0, scan_overhead_ns=0)
    path = tmp_path / "preempted.st"
    path.write_text(source)
    program = load([str(path)], timing="virtual", profile=profile)
    scheduler = program.run_tasks(100_000_000)
    tick, work = scheduler.tasks
    s = work.stats.summary()
    assert s["exec_max_us"] > s["own_max_us"]                      # interrupted
    interrupts_inside = (s["exec_max_us"] - s["own_max_us"]) / tick.stats.summary()["exec_max_us"]
    assert interrupts_inside == pytest.approx(round(interrupts_inside))   # whole tick scans
    assert tick.stats.summary()["own_max_us"] == tick.stats.summary()["exec_max_us"]


def test_monitor_and_dump_json_do_not_mix(stplc_here):
    r = stplc_here("run", "programs/winder", "--monitor", "--dump-json", "--duration", "1s")
    assert (r.returncode, r.stdout) == (2, "")          # a usage error: nothing ran
    assert r.stderr.splitlines() == ["stplc: error: --monitor draws on stdout, where "
                                     "--dump-json writes; use one"]


def test_monitor_needs_a_configuration(tmp_path, stplc_here):
    plain = tmp_path / "p.st"
    plain.write_text("PROGRAM P\nVAR x : INT; END_VAR\nx := x + 1;\nEND_PROGRAM\n")
    r = stplc_here("monitor", str(plain))
    assert (r.returncode, r.stdout) == (2, "")
    assert r.stderr.splitlines() == ["stplc: error: --monitor watches the tasks of a "
                                     "CONFIGURATION; the program has none"]


def test_monitor_off_a_terminal_prints_plain_summaries_and_the_task_table():
    r = stplc("monitor", "programs/winder", "--duration", "3s")
    assert r.returncode == 0, r.stderr
    assert "winder  t = 3.00 s / 3 s" in r.stdout and "hmiTension" in r.stdout
    assert "\x1b[" not in r.stdout                    # no terminal control codes
    assert "task statistics" in r.stderr


def test_no_progress_bar_when_stderr_is_not_a_terminal():
    r = stplc("run", "programs/winder", "--duration", "2s")
    assert r.returncode == 0 and "virtual time" not in r.stderr and "\x1b[" not in r.stderr


PTY_DEADLINE_S = 30.0       # how long a screen may take to appear on a loaded machine
# The live view has run 2 s of virtual time or more (over 100 trace rows at 10 ms).
SHOWS_2_S = r"t = (?:[2-9]|\d\d+)\.\d\d s /"


def _plain(screen: str) -> str:
    """A terminal's output without its escape sequences."""
    import re

    return re.sub(r"\x1b\[[0-9;?]*[A-Za-z]|\x1b[()][A-Z0-9]", "", screen)


def _run_in_pty(args: list[str], steps: list, rows=24, cols=80):
    """Run stplc under a pseudo-terminal of rows×cols and take `steps` in turn, each
    (condition, key): wait until the output written since the previous key, escape
    sequences removed, matches `condition` (a regular expression, or a function of that
    text), for at most PTY_DEADLINE_S, or, where `condition` is a number, hold that many
    seconds; then send `key`. Then wait (as long) for the program to end. Returns (exit
    status, everything it wrote, the monotonic time at which each key was sent). A screen
    that does not come fails the test with the end of what was shown."""
    import fcntl
    import pty
    import re
    import select
    import signal
    import struct
    import termios

    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", rows, cols, 0, 0))
    env = dict(os.environ, TERM="xterm-256color", COLUMNS=str(cols), LINES=str(rows))
    def controlling_terminal() -> None:      # in the child: the pty is its terminal, so
        os.setsid()                          # Ctrl-C there sends it SIGINT
        fcntl.ioctl(0, termios.TIOCSCTTY, 0)
        # A test session started in the background by a shell without job control
        # ignores SIGINT, and so would the child: Ctrl-C must reach it as on a terminal.
        signal.signal(signal.SIGINT, signal.SIG_DFL)

    proc = subprocess.Popen([sys.executable, "-m", "st_runtime", *args], stdin=slave,
                            stdout=slave, stderr=slave, env=env, cwd=ROOT, close_fds=True,
                            preexec_fn=controlling_terminal)
    os.close(slave)
    out = b""
    sent: list[float] = []

    def read_for(seconds: float, done=lambda: False) -> bool:
        """Read the output for up to `seconds`, or until `done()`; whether it was."""
        nonlocal out
        end = time.monotonic() + seconds
        while not done():
            if time.monotonic() >= end:
                return False
            if select.select([master], [], [], 0.05)[0]:
                try:
                    out += os.read(master, 65536)
                except OSError:          # the program has closed the terminal
                    return done()
        return True

    try:
        for condition, key in steps:
            if isinstance(condition, (int, float)):
                read_for(condition)
            else:
                since = len(out)
                test = condition if callable(condition) else \
                    (lambda text, pattern=re.compile(condition): pattern.search(text))
                shown = lambda: bool(test(_plain(out[since:].decode(errors="replace"))))
                if not read_for(PTY_DEADLINE_S, shown):
                    raise AssertionError(f"no {condition!r} on the screen within "
                                         f"{PTY_DEADLINE_S:g} s:\n"
                                         + _plain(out.decode(errors="replace"))[-2000:])
            os.write(master, key)
            sent.append(time.monotonic())
        read_for(PTY_DEADLINE_S, lambda: proc.poll() is not None)
        status = proc.wait(timeout=5)
        read_for(0.2)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        os.close(master)
    return status, out.decode(errors="replace"), sent


@pytest.mark.skipif(sys.platform == "win32", reason="needs a pseudo-terminal")
def test_the_live_monitor_under_a_terminal_pauses_and_quits_cleanly_on_q(tmp_path):
    trace = tmp_path / "t.csv"
    status, screen, _ = _run_in_pty(["monitor", "programs/winder", "--duration", "600s",
                                     "--speed", "20", "--trace", str(trace)],
                                    [(SHOWS_2_S, b" "), ("PAUSED", b"q")])
    assert status == 0, screen[-2000:]
    assert "Interrupt" in screen and "Control" in screen and "MainTask" in screen
    assert "hmiTension" in screen and "PAUSED" in screen
    assert "stopped by the operator at t = " in screen
    assert "task statistics" in screen                 # the summary after the live view
    rows = trace.read_text().splitlines()
    assert rows[0].startswith("time,") and len(rows) > 100   # the trace was flushed


@pytest.mark.skipif(sys.platform == "win32", reason="needs a pseudo-terminal")
def test_a_progress_bar_on_a_terminal_for_a_run_without_the_monitor():
    status, screen, _ = _run_in_pty(["run", "programs/winder", "--duration", "60s",
                                     "--speed", "30"], [])
    assert status == 0
    assert "virtual time" in screen and "/ 60 s" in screen


@pytest.mark.skipif(sys.platform == "win32", reason="needs a pseudo-terminal")
def test_ctrl_c_under_the_monitor_ends_cleanly(tmp_path):
    trace = tmp_path / "t.csv"
    status, screen, _ = _run_in_pty(["monitor", "programs/winder", "--duration", "600s",
                                     "--speed", "20", "--trace", str(trace)],
                                    [(SHOWS_2_S, b"\x03")])
    assert status == 130, screen[-2000:]
    assert "stplc: interrupted" in screen and "Traceback" not in screen
    assert len(trace.read_text().splitlines()) > 100


@pytest.mark.skipif(sys.platform == "win32", reason="needs a pseudo-terminal")
def test_a_pause_does_not_catch_up_and_q_reports_the_time_shown(tmp_path):
    """Paced at 10x, paused 3 s: the run resumes where it stopped (without the fix it
    caught up 30 s of virtual time at once), and `q` reports the time the monitor
    showed (it reported 0 s for a scenario's run)."""
    import re

    duration = default_scenario_s()
    header = re.compile(rf"t = ([\d.]+) s / {duration} s")
    paused_at: list[float] = []

    def paused(text: str) -> bool:
        found = re.search(rf"t = ([\d.]+) s / {duration} s[^\n]*PAUSED", text)
        if found:
            paused_at.append(float(found.group(1)))
        return bool(found)

    def resumed(text: str) -> bool:       # a screen after the pause, later than it
        return any(float(t) > paused_at[-1] for t in header.findall(text))

    status, screen, sent = _run_in_pty(["monitor", "programs/winder", "--speed", "10"],
                                       [("q quit", b" "), (paused, b""), (3.0, b" "),
                                        (resumed, b""), (1.0, b"q")], cols=100)
    text = _plain(screen)
    assert status == 1, text[-2000:]          # the scenario stopped: not checked
    stopped = re.search(r"stopped by the operator at t = ([\d.]+) s", text)
    assert stopped, text[-2000:]
    quit_at = float(stopped.group(1))
    # 10 s of virtual time a second of wall time from the resume to the q (a loaded
    # machine only paces slower), one more second for the q to be read: the 3 s of the
    # pause caught up would add 30 s.
    unpaused_s = sent[-1] - sent[2]
    assert paused_at[-1] <= quit_at < paused_at[-1] + 10.0 * (unpaused_s + 1.0), \
        (paused_at[-1], quit_at, unpaused_s)
    assert f"stopped at {quit_at:g} s of its {duration} s, not checked" in text


@pytest.mark.parametrize("cols", [80, 100])
@pytest.mark.skipif(sys.platform == "win32", reason="needs a pseudo-terminal")
def test_the_final_screen_shows_the_whole_verdict(cols):
    import re

    status, screen, _ = _run_in_pty(["monitor", "programs/winder"],
                                    [("press any key", b"x")], cols=cols)
    text = _plain(screen)
    assert status == 0, text[-2000:]
    final = text[:text.rfind("the run has ended")]
    assert re.search(rf"\):\s+passed,\s+{default_scenario_s()}\s+s\s+of\s+virtual\s+time",
                     final), final[-1500:]
