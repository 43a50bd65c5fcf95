"""The machine: the winder plant stepped in the timed interrupt, coupled to the ST
program through A/D and D/A channels and the I/O image, and the CSV trace."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from st_runtime.project import load_project
from st_runtime.runtime.program import load
from st_runtime.trace import read_csv

from conftest import ROOT

WINDER = ROOT / "programs" / "winder"


def stplc(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


def test_the_winder_runs_with_its_plant_and_traces_the_design_columns(tmp_path):
    trace = tmp_path / "w.csv"
    r = stplc("run", "programs/winder", "--duration", "2s", "--trace", str(trace))
    assert r.returncode == 0, r.stderr
    header, rows = read_csv(str(trace))
    assert header[:8] == ["time", "plant.p", "plant.v1", "plant.t1", "plant.n", "plant.v2",
                          "plant.v2ref", "plant.V"]
    assert len(rows) == 200 and rows[1][0] == 0.01
    col = {name: i for i, name in enumerate(header)}
    # The regulator starts in emergency stop (its E-stop input is not healthy), at
    # standstill: its first scan moves the brake from 0 V towards the 2 V hold at 1 V/s
    # (hmi.st), 0.05 V in its 50 ms, 164 counts of the D/A's 0..32767 for 0..10 V. The
    # scan (about 11 ms modelled on the paper-plc) is longer than the 10 ms interrupt
    # period: the interrupt at 10 ms preempts it before it writes %QW0, and the plant sees
    # the voltage from the interrupt at 20 ms on.
    first_counts = round(0.05 / 10.0 * 32767)
    assert (rows[1][col["plant.V"]], rows[1][col["%QW0"]]) == (0.0, 0)
    assert rows[2][col["%QW0"]] == first_counts == 164
    assert rows[2][col["plant.V"]] == pytest.approx(first_counts * 10.0 / 32767)
    # The D/A holds what the 50 ms regulator wrote: the E/P voltage only changes at the
    # interrupt after a regulator scan (a zero-order hold, a stair step).
    volts = [row[col["plant.V"]] for row in rows]
    changes = [i for i in range(1, len(volts)) if volts[i] != volts[i - 1]]
    assert changes[:3] == [2, 7, 12] and all(i % 5 == 2 for i in changes)
    # The E/P lag (tau = 3 s) moves the pressure towards K_EP * V.
    assert rows[6][col["plant.p"]] > rows[2][col["plant.p"]] > 0


def test_virtual_runs_give_byte_identical_traces(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    for path in (a, b):
        r = stplc("run", "programs/winder", "--duration", "1s", "--trace", str(path))
        assert r.returncode == 0, r.stderr
    assert a.read_bytes() == b.read_bytes()


def test_the_d_a_holds_between_regulator_writes_and_the_a_d_is_sampled(tmp_path):
    project = tmp_path / "proj"
    shutil.copytree(WINDER, project)
    text = (project / "stplc.toml").read_text()
    # The paper's motor-like brake, whose tension moves in the first second (the friction
    # brake holds the web at 0 N through the power-up E-stop, and nothing would change).
    text = text.replace('brake_model = "friction"', 'brake_model = "motor"')
    (project / "stplc.toml").write_text(text.replace('"GLOBALS.hmiEPVoltage", "GLOBALS.hmiTension", "%IW0"', '"Regulator.aiTensionRaw", "GLOBALS.hmiTension", "%IW0"'))
    trace = tmp_path / "t.csv"
    r = stplc("run", str(project), "--duration", "1s", "--trace", str(trace))
    assert r.returncode == 0, r.stderr
    header, rows = read_csv(str(trace))
    col = {name: i for i, name in enumerate(header)}
    seen = [row[col["Regulator.aiTensionRaw"]] for row in rows]
    raw = [row[col["%IW0"]] for row in rows]
    # The field image follows the plant every 10 ms; the 50 ms Control task latches it
    # every fifth interrupt (N = 5): what the program has seen changes only then (a row is
    # recorded before the scans of its instant, so a latch at 50 ms shows at 60 ms).
    changes = [i for i in range(1, len(seen)) if seen[i] != seen[i - 1]]
    assert changes and all(i % 5 == 1 for i in changes)
    assert sum(1 for i in range(1, len(raw)) if raw[i] != raw[i - 1]) > len(changes)


@pytest.mark.parametrize("edit, message", [
    (('signal = "t1"', 'signal = "tension"'), "unknown signal 'tension'"),
    (('address = "%IW0"', 'address = "%IW4000"'), "outside"),
    (('address = "%QW0"\nsignal = "V"', 'address = "%QW0"\nsignal = "v2"'), "'v2' is not a plant input"),
    (('task = "Interrupt"', 'task = "Nope"'), "task 'Nope' is not a cyclic task"),
    (('model = "winder"', 'model = "mill"'), "[plant] model 'mill' is not a plant model"),
    (('run = "%QX8.0"', 'run = 8'), "[speed_reference] run must be the address"),
    (('estop_when = false', 'estop_when = "no"'), "estop_when must be true or false"),
    (('address = "%IW2"', 'address = "%IW1"'), "%IW1 overlaps %IW0 of [[analog_inputs]] #1"),
    (('signal = "t1"', 'signal = "t1"\nfoo = 1'), "[[analog_inputs]] #1: unknown key 'foo'"),
    (('range = [0.0, 2000.0]', 'range = "0..2000"'), "range must be a pair of numbers [min, max]"),
    (('signal = "v2"  ', 'delay = 2.5\nsignal = "v2"  '), "delay must be a whole number"),
    (('substeps = 1', 'substeps = true'), "[plant] substeps must be a whole number"),
    (('[tasks.Control]', '[tasks.Nope]'), "[tasks.Nope]: the configuration has no task 'Nope'"),
    (('"eng.%IW0", "eng.%QW0"', '"%IW99999"'), "[trace] signals: %IW99999 is outside"),
    (('"]\n# what an HMI connected over OPC UA may write (the rest is read-only)\n'
      'writable = [',
      '", "GLOBALS.TENSION_SP_MAX"]\n# what an HMI may write\nwritable = '
      '["GLOBALS.TENSION_SP_MAX", '),
     "[hmi] writable: 'GLOBALS.TENSION_SP_MAX' is a CONSTANT"),
])
def test_project_mistakes_name_the_file_and_entry(tmp_path, stplc_here, edit, message):
    """Run in this process (`stplc_here`: an exception would fail the test): the one
    error line names the project file and the entry, and nothing runs."""
    project = tmp_path / "proj"
    shutil.copytree(WINDER, project)
    path = project / "stplc.toml"
    old, new = edit
    assert old in path.read_text()
    path.write_text(path.read_text().replace(old, new, 1))
    r = stplc_here("run", str(project), "--duration", "100ms")
    assert r.returncode == 1 and r.stdout == "", r.stderr
    errors = [line for line in r.stderr.splitlines() if ": error: " in line]
    assert len(errors) == 1 and errors[0].startswith(f"{path}: error: "), r.stderr
    assert message in errors[0], errors[0]
    assert "task statistics" not in r.stderr and "Traceback" not in r.stderr


def test_a_plain_program_traces_its_variables_every_scan(tmp_path):
    src = tmp_path / "c.st"
    src.write_text("PROGRAM Main VAR n : INT; r : REAL; s : STRING; END_VAR n := n + 1; "
                   "r := r + 0.5; END_PROGRAM\n")
    trace = tmp_path / "c.csv"
    r = stplc("run", str(src), "--cycles", "3", "--trace", str(trace))
    assert r.returncode == 0, r.stderr
    assert trace.read_text() == "time,Main.n,Main.r\n0.0,1,0.5\n0.01,2,1.0\n0.02,3,1.5\n"


def test_trace_columns_that_name_nothing_are_errors(tmp_path, stplc_here):
    project = tmp_path / "p"
    project.mkdir()
    (project / "c.st").write_text("PROGRAM Main VAR n : INT; END_VAR n := n + 1; END_PROGRAM\n")
    (project / "stplc.toml").write_text('[trace]\nsignals = ["Main.m"]\n')
    r = stplc_here("run", str(project), "--trace", str(tmp_path / "x.csv"))
    assert r.returncode == 1 and r.stdout == ""
    (error,) = [line for line in r.stderr.splitlines() if ": error: " in line]
    assert error.startswith(f"{project / 'stplc.toml'}: error: [trace] signals: ")
    assert "'Main' has no variable 'm'" in error


def test_a_too_long_rk4_step_is_warned_about_at_start_up(tmp_path):
    project = tmp_path / "stiff"
    shutil.copytree(WINDER, project)
    params = (ROOT / "plant" / "winder_params.toml").read_text()
    lines = [("L = 0.01" if line.startswith("L = ") else line) for line in params.splitlines()]
    (project / "stiff.toml").write_text("\n".join(lines) + "\n")
    toml = (project / "stplc.toml").read_text().replace('task = "Interrupt"',
                                                        'task = "Interrupt"\nparams = "stiff.toml"', 1)
    (project / "stplc.toml").write_text(toml)
    r = stplc("run", str(project), "--duration", "50ms")
    assert "warning: [plant] substeps = 1 is too few" in r.stderr and "13 sub-steps" in r.stderr
    (project / "stplc.toml").write_text(toml.replace("substeps = 1", 'substeps = "auto"'))
    r = stplc("run", str(project), "--duration", "50ms")
    assert r.returncode == 0 and "too few" not in r.stderr


def test_the_st_regulator_holds_the_simulated_web_at_its_setpoint():
    """The paper's method end to end: the unchanged ST tension regulator, run in its
    tasks, regulates the simulated winder through the A/D and D/A channels."""
    from st_runtime.machine import Machine
    from st_runtime.project import find_project

    project = load_project(find_project(str(WINDER)))
    program = load(project.sources, timing="virtual", profile=project.cpu,
                   libraries=project.libraries)
    machine = Machine(program, project.coupling(program))
    desk = program.image.field
    desk.set_input("%IX8.0", True)      # AUTO allowed
    desk.set_input("%IX8.2", True)      # E-stop circuit healthy
    machine.run(10_000_000_000)         # leave the power-up E-stop, brake to its hold
    g = program.instance("GLOBALS")
    g.write("hmiRun", True)             # run pressed: the line ramp accelerates the windup
    # To 25 m/s at no more than the roll's inertia allows: 0.9 of the 800 N setpoint from
    # J·a/R² (roll.st), 0.154 m/s² at the full roll's 1.2 m until the radius is measured,
    # 0.25 m/s² at the roll's 0.9 m: over 100 s, and at top speed by about 116 s (the
    # production run's header). Steady state from 125 s: look at 150 s.
    machine.run(140_000_000_000)
    assert g.dump()["hmiMachineState"] == "Running" and g.dump()["hmiRegulatorMode"] == "Auto"
    assert abs(machine.plant_values["v2"] - 25.0) < 0.2
    assert abs(machine.plant_values["t1"] - 800.0) < 10.0      # the setpoint, N
    assert 2.9 < machine.plant_inputs["V"] < 3.2                 # the steady-state E/P voltage


def test_hmi_variables_must_exist_and_a_link_delay_is_a_pure_delay(tmp_path, stplc_here):
    project = tmp_path / "proj"
    shutil.copytree(WINDER, project)
    path = project / "stplc.toml"
    text = path.read_text()
    path.write_text(text.replace('"GLOBALS.hmiTensionSetpoint"', '"GLOBALS.hmiTensionSetpnt"'))
    r = stplc_here("run", str(project), "--duration", "50ms")
    assert r.returncode == 1 and r.stdout == ""
    (error,) = [line for line in r.stderr.splitlines() if ": error: " in line]
    assert error.startswith(f"{path}: error: [hmi] variables") and "hmiTensionSetpnt" in error
    # The E/P command over a link 3 plant steps long: the plant sees it 30 ms later.
    path.write_text(text.replace('signal = "V"              # E/P voltage, V',
                                 'signal = "V"              # E/P voltage, V\ndelay = 3'))
    trace = tmp_path / "d.csv"
    r = stplc_here("run", str(project), "--duration", "200ms", "--trace", str(trace))
    assert r.returncode == 0, r.stderr
    header, rows = read_csv(str(trace))
    volts = [row[header.index("plant.V")] for row in rows]
    # The first scan's 0.05 V of the standstill hold reaches the D/A after the interrupt at
    # 10 ms (the scan is longer than 10 ms), the plant 20 ms after the scan's start, and
    # 30 ms later over the link.
    assert volts[:5] == [0.0] * 5 and volts[5] == pytest.approx(164 * 10.0 / 32767)


def test_memory_stays_bounded_on_long_runs(tmp_path):
    import tracemalloc

    from st_runtime.machine import Machine
    from st_runtime.project import find_project
    from st_runtime.trace import TraceRecorder

    project = load_project(find_project(str(WINDER)))
    program = load(project.sources, timing="virtual", profile=project.cpu,
                   libraries=project.libraries)
    machine = Machine(program, project.coupling(program))
    machine.trace = TraceRecorder(str(tmp_path / "long.csv"), machine.columns(), 10_000_000)
    machine.run(30_000_000_000)                 # warm up: 30 s of virtual time
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    machine.run(120_000_000_000)                # 2 min more: 12,000 interrupts, trace rows
    grown = tracemalloc.get_traced_memory()[0] - before
    tracemalloc.stop()
    assert grown < 2_000_000, grown              # bounded: no per-scan or per-row growth


def test_realtime_run_of_a_plant_project_is_paced_on_the_wall_clock(tmp_path):
    """The plant coupling asks for the tasks before the run does: the task model must
    still be the real-time one (it once stayed virtual, ran 2 s in 0.4 s and reported
    the modelled scan overhead as wall times)."""
    import time

    stats = tmp_path / "stats.json"
    started = time.perf_counter()
    r = stplc("run", "programs/winder", "--realtime", "--duration", "500ms",
              "--stats-json", str(stats))
    elapsed = time.perf_counter() - started
    assert r.returncode == 0, r.stderr
    assert "task statistics (wall times in µs)" in r.stderr
    assert elapsed >= 0.5
    interrupt = next(t for t in json.loads(stats.read_text())["tasks"]
                     if t["name"] == "Interrupt")
    row = next(line for line in r.stderr.splitlines() if line.startswith("Interrupt"))
    assert int(row.split()[3]) == interrupt["cycles"]
    # 50 due times of 10 ms in 0.5 s. On the wall clock a loaded machine may lose some:
    # each overrun skips at least one, and the last may start after the end (see
    # test_tasks.py's real-time test); half of them is the tolerance.
    cycles, overruns = interrupt["cycles"], interrupt["overruns"]
    assert cycles + overruns <= 50 and interrupt["jitter_min_us"] >= 0
    assert cycles >= (49 if overruns == 0 else 25), (cycles, overruns)


def test_the_task_model_refuses_a_second_mode():
    project = load_project(WINDER / "stplc.toml")
    program = load(project.sources, timing="virtual", profile=project.cpu,
                   libraries=project.libraries)
    program.task_model()                                 # built in virtual time
    assert program.task_model(realtime=False) is program.task_model()
    with pytest.raises(ValueError, match="built for virtual time"):
        program.task_model(realtime=True)


def test_writing_a_real_from_python_rounds_it_to_single_precision():
    project = load_project(WINDER / "stplc.toml")
    program = load([str(WINDER / name) for name in (
        "signals.st", "roll.st", "tension_regulator.st", "hmi.st", "machine_control.st",
        "configuration.st")], timing="virtual", libraries=project.libraries)
    g = program.instance("GLOBALS")
    g.write("parTensionKp", 0.1)
    assert g.read("parTensionKp") == 0.10000000149011612       # the REAL nearest 0.1
    regulator = program.instance("Regulator")
    regulator.write("control.tensionPI.kp", 0.3)               # a path into FB instances
    assert regulator.read("control.tensionPI.kp") == pytest.approx(0.3, rel=1e-7)
    assert regulator.read("control.tensionPI.kp") != 0.3
    with pytest.raises(KeyError, match="no member 'nope'"):
        regulator.read("control.nope")


def test_trace_rows_are_stamped_with_the_plant_step_not_the_late_task_start(tmp_path):
    """A statement of a lower-priority task that runs when the plant's interrupt falls
    due delays the interrupt's start by a little; the plant still steps k·Ts, and the
    trace rows say so (they were stamped 0.0100002 s and the like)."""
    project = tmp_path / "pi"
    shutil.copytree(ROOT / "benchmarks" / "closed_loop", project)
    source = project / "minimal_pi.st"
    text = source.read_text().replace("CONFIGURATION MinimalPi", """PROGRAM Busy
VAR i : INT; x : REAL; END_VAR
    FOR i := 1 TO 2000 DO
        x := x + 1.5;
    END_FOR
END_PROGRAM

CONFIGURATION MinimalPi""").replace("PROGRAM PI WITH Control : Regulator;", """PROGRAM PI WITH Control : Regulator;
        TASK Slow (INTERVAL := T#25ms, PRIORITY := 2);
        PROGRAM B WITH Slow : Busy;""")
    source.write_text(text)
    # Statements of 3.333 µs do not end on the 10 ms grid.
    (project / "stplc.toml").write_text((project / "stplc.toml").read_text()
                                        + "\n[cpu]\nstatement_ns = 3333\n")
    trace = tmp_path / "t.csv"
    r = stplc("run", str(project), "--duration", "1s", "--trace", str(trace),
              "--stats-json", str(tmp_path / "s.json"))
    assert r.returncode == 0, r.stderr
    stats = {t["name"]: t for t in json.loads((tmp_path / "s.json").read_text())["tasks"]}
    assert stats["Interrupt"]["jitter_max_us"] > 0      # the interrupt did start late
    header, rows = read_csv(str(trace))
    assert len(rows) == 100
    assert [row[0] for row in rows] == [k / 100 for k in range(100)]


def test_a_configuration_with_only_a_main_task_is_traced_at_its_scans(tmp_path):
    """No cyclic task to sample at: the rows come from the main task's scans, at most one
    per trace period (the trace was a header and no rows)."""
    source = tmp_path / "m.st"
    source.write_text("PROGRAM P VAR n : DINT; END_VAR n := n + 1; END_PROGRAM\n"
                      "CONFIGURATION C PROGRAM A : P; END_CONFIGURATION\n")
    trace = tmp_path / "m.csv"
    r = stplc("run", str(source), "--duration", "100ms", "--trace", str(trace))
    assert r.returncode == 0, r.stderr
    header, rows = read_csv(str(trace))
    assert header == ["time", "A.n"] and len(rows) == 10
    assert all(b[1] > a[1] for a, b in zip(rows, rows[1:]))
