"""`stplc run`: the CLI contract of DESIGN.md. The tests of the process as a user starts
it (exit status, stdout holding the JSON alone, no traceback) run a separate process;
the variations on them (spellings, options, faults) call the same entry point in the
test's process (the `stplc_here` fixture), which checks the same output and status."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import ROOT

COUNTER = """
VAR_GLOBAL gTotal : DINT; END_VAR
PROGRAM Main
VAR
  count : INT;
  t : TON;
  done : BOOL;
  elapsed : TIME;
  mode : (Idle, Busy) := Idle;
END_VAR
count := count + 1;
gTotal := gTotal + 10;
t(IN := TRUE, PT := T#50ms);
done := t.Q;
elapsed := t.ET;
IF done THEN mode := Busy; END_IF
END_PROGRAM
"""


def stplc(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)


@pytest.fixture
def counter(tmp_path):
    path = tmp_path / "counter.st"
    path.write_text(COUNTER)
    return str(path)


def test_cycles_and_dump_json(counter, stplc_here):
    r = stplc("run", counter, "--cycles", "5", "--dump-json")
    assert r.returncode == 0, r.stderr
    state = json.loads(r.stdout)   # stdout holds the JSON object alone
    assert state["Main"]["count"] == 5
    assert state["Main"]["done"] is False and state["Main"]["elapsed"] == "T#40ms"
    assert state["Main"]["mode"] == "Idle"
    assert state["GLOBALS"] == {"gTotal": 50}
    r = stplc_here("run", counter, "--cycles", "6", "--dump-json")
    state = json.loads(r.stdout)
    assert state["Main"]["done"] is True and state["Main"]["mode"] == "Busy"
    assert state["Main"]["t"] == {"IN": True, "PT": "T#50ms", "Q": True, "ET": "T#50ms"}


@pytest.mark.parametrize("spelling", ["T#30ms", "30ms", "TIME#30ms", "0.03s"])
def test_duration_and_interval_spellings(counter, spelling, stplc_here):
    r = stplc_here("run", counter, "--duration", spelling, "--interval", "T#10ms", "--dump-json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["Main"]["count"] == 3


def test_compile_errors_exit_1_with_located_diagnostics(tmp_path):
    path = tmp_path / "bad.st"
    path.write_text("PROGRAM Main VAR x : INT; END_VAR x := y; END_PROGRAM\n")
    r = stplc("run", str(path), "--cycles", "1")
    assert r.returncode == 1
    assert f"{path}:1:40: error[E010]: unknown identifier 'y'" in r.stderr
    assert "Traceback" not in r.stderr and r.stdout == ""


def test_runtime_fault_exits_2_with_location_and_still_dumps(tmp_path):
    path = tmp_path / "fault.st"
    path.write_text("PROGRAM Main\nVAR i : INT; z : INT; END_VAR\ni := i + 1;\ni := i / z;\nEND_PROGRAM\n")
    r = stplc("run", str(path), "--cycles", "3", "--dump-json")
    assert r.returncode == 2
    assert f"{path}:4:1: fault: division by zero" in r.stderr
    assert json.loads(r.stdout)["Main"]["i"] == 1


def test_emit_python_prints_the_generated_module(counter, stplc_here):
    r = stplc_here("run", counter, "--emit-python")
    assert r.returncode == 0
    assert "class P_Main" in r.stdout and "def body__(self):" in r.stdout
    compile(r.stdout, "generated", "exec")


@pytest.mark.parametrize("args", [["--cycles", "-1"], ["--interval", "10 apples"],
                                  ["--cycles", "2", "--duration", "1s"], ["--interval", "0ms"]])
def test_bad_command_lines_exit_2(counter, args, stplc_here):
    r = stplc_here("run", counter, *args)
    assert r.returncode == 2 and "stplc: error:" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("length", [["--duration", "200ms"], ["--cycles", "20"]])
def test_realtime_without_a_configuration_paces_the_one_cyclic_task(counter, length,
                                                                    stplc_here):
    """No CONFIGURATION: every PROGRAM runs in one cyclic task of --interval, and
    --realtime paces those scans on the wall clock (it ran none before)."""
    done = stplc_here("run", str(counter), *length, "--realtime", "--dump-json")
    assert done.returncode == 0, done.stderr
    state = json.loads(done.stdout)
    assert state["Main"]["count"] == 20
    assert state["Main"]["done"] is True and state["Main"]["elapsed"] == "T#50ms"


def test_stats_json_without_a_configuration_says_there_are_no_tasks(counter, tmp_path,
                                                                    stplc_here):
    done = stplc_here("run", str(counter), "--stats-json", str(tmp_path / "s.json"))
    assert done.returncode == 2
    assert "--stats-json" in done.stderr and "CONFIGURATION" in done.stderr
    assert "Traceback" not in done.stderr


def test_paced_plain_scans_start_on_the_wall_clock(counter):
    """Program.run with a speed starts scan k at k * interval / speed of wall time: 20
    scans of 10 ms at speed 2 last at least 100 ms (the first one starts at once)."""
    import time

    from st_runtime.runtime.program import load

    program = load([str(counter)])
    started = time.perf_counter()
    program.run(20, 10_000_000, speed=2.0)
    assert time.perf_counter() - started >= 0.099
    assert program.instance("Main").dump()["count"] == 20


def test_a_trace_in_an_unknown_format_is_refused(counter, tmp_path, stplc_here):
    """The trace's format follows its name: .csv or .npz; another name is refused rather
    than written as CSV under a misleading name."""
    done = stplc_here("run", counter, "--cycles", "2", "--trace", str(tmp_path / "t.parquet"))
    assert done.returncode == 1 and ".csv or a .npz" in done.stderr
    assert not (tmp_path / "t.parquet").exists()


def test_a_fault_in_a_projects_default_scenario_exits_2_with_the_fault_line(tmp_path,
                                                                             stplc_here):
    """`stplc run DIR` runs the project's scenario; a run-time fault ends it as it ends a
    plain run: the located fault line on stderr and exit status 2 (it was 1, the fault
    only inside the no_fault failure)."""
    import shutil

    project = tmp_path / "pi"
    shutil.copytree(ROOT / "benchmarks" / "closed_loop", project)
    source = project / "minimal_pi.st"
    text = source.read_text()
    source.write_text(text.replace("count := count + 1;",
                                   "count := count + 1;\n    IF count > 5 THEN count := count / (count - count); END_IF"))
    done = stplc_here("run", str(project))
    assert done.returncode == 2, done.stderr
    assert "minimal_pi.st:" in done.stderr and ": fault: division by zero" in done.stderr
    assert "Traceback" not in done.stderr


def test_stats_json_into_a_missing_directory_is_refused_before_the_run(tmp_path, stplc_here):
    done = stplc_here("run", str(ROOT / "benchmarks" / "closed_loop"), "--duration", "100ms",
                 "--stats-json", str(tmp_path / "no" / "such" / "s.json"))
    assert done.returncode == 2 and "--stats-json: cannot write" in done.stderr
    assert "task statistics" not in done.stderr     # nothing ran


def test_realtime_and_speed_together_are_refused(counter, stplc_here):
    done = stplc_here("run", counter, "--realtime", "--speed", "10", "--duration", "100ms")
    assert done.returncode == 2 and "not both" in done.stderr


@pytest.mark.parametrize("interval, reason", [
    ("T#0ms", "must be longer than zero"), ("T#-5ms", "must be longer than zero"),
    ("gPeriod", "must be a constant TIME")])
def test_a_task_interval_that_cannot_schedule_is_a_check_error(tmp_path, interval, reason,
                                                               stplc_here):
    """Said by the checker (stplc check and run exit 1, located), not a traceback."""
    source = tmp_path / "cfg.st"
    source.write_text(f"""VAR_GLOBAL gPeriod : TIME := T#10ms; END_VAR
PROGRAM P VAR n : INT; END_VAR n := n + 1; END_PROGRAM
CONFIGURATION C
    RESOURCE R ON CPU
        TASK T (INTERVAL := {interval}, PRIORITY := 1);
        PROGRAM I WITH T : P;
    END_RESOURCE
END_CONFIGURATION
""")
    for command in (("check", str(source)), ("run", str(source), "--duration", "100ms")):
        done = stplc_here(*command)
        said = done.stdout + done.stderr     # check prints on stdout, run on stderr
        assert done.returncode == 1 and "error[E050]" in said and reason in said
        assert "cfg.st:5:" in said and "Traceback" not in said


ENDLESS_IN_A_TASK = """PROGRAM Tick
VAR_EXTERNAL ticks : DINT; END_VAR
ticks := ticks + 1;
END_PROGRAM
PROGRAM Loop
VAR x : DINT; END_VAR
WHILE TRUE DO
  x := x + 1;
END_WHILE
END_PROGRAM
CONFIGURATION C
  VAR_GLOBAL ticks : DINT; END_VAR
  RESOURCE R ON PLC
    TASK Int (INTERVAL := T#10ms, PRIORITY := 0);
    PROGRAM I WITH Int : Tick;
    TASK Cyc (INTERVAL := T#20ms, PRIORITY := 1);
    PROGRAM L WITH Cyc : Loop;
  END_RESOURCE
END_CONFIGURATION
"""


@pytest.mark.parametrize("limit, fault, ticks", [
    # the task's own watchdog: at 50 ms of the scan, located at the TASK declaration
    (("--task-watchdog", "Cyc=50ms"), ":16:10: fault: watchdog of task Cyc: the scan has run "
     "longer than its 50.000 ms watchdog and is still running", 6),
    # no watchdog of its own: `--watchdog` (200 ms) of modelled time, at the loop's statement
    (("--watchdog", "200ms"), ":8:3: fault: watchdog: the scan of task Cyc has run longer "
     "than 0.2 s of modelled time and is still running", 21),
], ids=["task watchdog", "default limit"])
def test_an_endless_loop_ends_in_modelled_time_the_same_every_run(tmp_path, limit, fault,
                                                                  ticks, stplc_here):
    """In virtual time the watchdog fires in modelled time, not after a second of host
    time (the wall-clock watchdog, which left counters and trace lengths that depended
    on the host's speed): the same state and trace every run."""
    path = tmp_path / "endless.st"
    path.write_text(ENDLESS_IN_A_TASK)
    runs = []
    for k, run in enumerate((stplc, stplc_here)):   # a child process, then this one
        trace = tmp_path / f"t{k}.csv"
        r = run("run", str(path), "--duration", "10s", *limit, "--dump-json",
                  "--trace", str(trace))
        assert r.returncode == 2, r.stderr
        assert f"{path}{fault}" in r.stderr
        runs.append((r.stdout, trace.read_bytes()))
    assert runs[0] == runs[1]
    assert json.loads(runs[0][0])["GLOBALS"]["ticks"] == ticks     # at 0, 10, ... ms


def test_one_scan_longer_than_watchdog_times_sensitivity_faults_at_once(tmp_path, stplc_here):
    """`--task-watchdog Cyc=8ms:3`: a 25 ms scan faults in its first cycle (25 > 24)."""
    path = tmp_path / "long.st"
    path.write_text(ENDLESS_IN_A_TASK.replace("VAR x : DINT; END_VAR", "VAR i, x, n : DINT; END_VAR")
                    .replace("WHILE TRUE DO", "n := n + 1;\nFOR i := 1 TO 50000 DO")
                    .replace("END_WHILE", "END_FOR"))
    r = stplc_here("run", str(path), "--duration", "1s", "--task-watchdog", "Cyc=8ms:3",
              "--dump-json")
    assert r.returncode == 2
    assert "fault: watchdog of task Cyc: the scan has run longer than 24.000 ms (its " \
           "8.000 ms watchdog × 3) and is still running" in r.stderr
    assert json.loads(r.stdout)["L"]["n"] == 1


def test_a_projects_task_watchdog_fires_in_modelled_time(tmp_path, stplc_here):
    (tmp_path / "main.st").write_text(ENDLESS_IN_A_TASK)
    (tmp_path / "stplc.toml").write_text('[project]\nname = "p"\nsources = ["main.st"]\n'
                                         '[tasks.Cyc]\nwatchdog = "T#20ms"\nsensitivity = 2\n')
    r = stplc_here("run", str(tmp_path), "--duration", "10s", "--dump-json")
    assert r.returncode == 2
    assert "main.st:16:10: fault: watchdog of task Cyc: the scan has run longer than 40.000 ms " \
           "(its 20.000 ms watchdog × 2) and is still running" in r.stderr
    assert json.loads(r.stdout)["GLOBALS"]["ticks"] == 5      # at 0, 10, ... 40 ms


def test_direct_addresses_are_image_io_not_globals_of_the_dump(tmp_path, stplc_here):
    source = tmp_path / "direct.st"
    source.write_text("""VAR_GLOBAL gCount : INT; END_VAR
PROGRAM Main
    gCount := gCount + 1;
    %QW2 := INT_TO_WORD(gCount * 10);
END_PROGRAM
CONFIGURATION C RESOURCE R ON PLC
    TASK T (INTERVAL := T#10ms, PRIORITY := 1);
    PROGRAM M WITH T : Main;
END_RESOURCE END_CONFIGURATION
""")
    r = stplc_here("run", str(source), "--duration", "30ms", "--dump-json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["GLOBALS"] == {"gCount": 3}   # %QW2 is no VAR_GLOBAL


def test_a_fault_while_the_instances_are_made_is_a_located_e091(tmp_path):
    """FB_init runs when the instances are made, before the first scan: its fault stops
    the load with a located E091 (exit 1), not a traceback."""
    path = tmp_path / "init.st"
    path.write_text("FUNCTION_BLOCK FB_Buffer\nVAR size : INT; END_VAR\nMETHOD FB_init : BOOL\n"
                    "VAR_INPUT bInitRetains : BOOL; bInCopyCode : BOOL; n : INT; END_VAR\n"
                    "size := 100 / n;\nEND_METHOD\nEND_FUNCTION_BLOCK\n"
                    "PROGRAM Main\nVAR buffer : FB_Buffer(0); END_VAR\nEND_PROGRAM\n")
    for command in (("run", str(path), "--cycles", "1"), ("test", str(path))):
        done = stplc(*command)
        assert done.returncode == 1, done.stderr
        assert f"{path}:5:1: error[E091]: the program's instances cannot be made: division by " \
               "zero" in done.stderr
        assert "Traceback" not in done.stderr


NESTED_FAULT = """\
FUNCTION_BLOCK FB_Inner
VAR_INPUT d : INT; END_VAR
VAR_OUTPUT q : INT; END_VAR
q := 10 / d;
END_FUNCTION_BLOCK
FUNCTION_BLOCK FB_Outer
VAR parts : ARRAY[1..3] OF FB_Inner; k : INT; END_VAR
k := k + 1;
parts[1](d := 1);
parts[2](d := 3 - k);
END_FUNCTION_BLOCK
PROGRAM Ctl
VAR regulator : FB_Outer; END_VAR
regulator();
END_PROGRAM
CONFIGURATION C RESOURCE R ON PLC
TASK Control (INTERVAL := T#50ms, PRIORITY := 1);
PROGRAM Control WITH Control : Ctl;
END_RESOURCE END_CONFIGURATION
"""


def test_a_fault_says_when_and_where_in_the_machine(tmp_path, stplc_here):
    """The third scan of Control (at 100 ms: scans at 0, 50, 100 ms) divides by 3 - 3,
    in the second FB of the array parts (declared 1..3) of the instance regulator."""
    source = tmp_path / "nested.st"
    source.write_text(NESTED_FAULT)
    stats = tmp_path / "stats.json"
    done = stplc_here("run", str(source), "--duration", "1s", "--stats-json", str(stats))
    assert done.returncode == 2
    first, context = done.stderr.splitlines()[:2]
    assert first == f"{source}:4:1: fault: division by zero"
    assert context == "  = at t = 0.100 s, task Control, scan 3, in Control.regulator.parts[2]"
    fault = json.loads(stats.read_text())["fault"]
    assert (fault["task"], fault["scan"], fault["call_path"], fault["line"]) == \
        ("Control", 3, "Control.regulator.parts[2]", 4)
    assert 0.1 <= fault["time_s"] < 0.1001 and fault["message"] == "division by zero"
    done = stplc_here("run", str(source), "--duration", "40ms", "--stats-json", str(stats))
    assert done.returncode == 0 and json.loads(stats.read_text())["fault"] is None
