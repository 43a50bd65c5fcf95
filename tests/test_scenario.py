"""Scenario files: the shipped winder scenarios pass, failures name the expectation, the
time and the value, and mistakes in a file are reported before anything runs."""

from __future__ import annotations

import csv
import os
import re
from pathlib import Path

import numpy as np
import pytest

from st_runtime.scenario import ScenarioError, load_scenario, run_scenario

from conftest import ROOT

WINDER = ROOT / "programs" / "winder"
SHIPPED = sorted((WINDER / "scenarios").glob("*.toml")) \
    + sorted((WINDER / "paper_method" / "scenarios").glob("*.toml"))


def write(tmp_path: Path, text: str, name: str = "s.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_the_winder_ships_its_verification_scenarios():
    """One scenario per verification run of the paper, and its future work."""
    names = {p.stem for p in SHIPPED}
    assert {"production_run", "accelerate", "scurve_round_out", "steady_state", "normal_stop",
            "normal_stop_without_feed_forward", "emergency_stop", "restart_interlock",
            "tension_change", "auto_manual_bumpless", "hmi_interface", "scan_times",
            "interrupt_scan_time", "low_speed_friction_brake", "operating_point_small_roll",
            "build_down"} <= names


def test_the_winders_st_unit_tests_pass():
    """The unit tests of its signal, roll, regulator and supervision blocks
    (programs/winder/tests), loaded with the project's sources and libraries, as `stplc
    test programs/winder` runs them: all pass, and they are every FUNCTION_BLOCK the test
    files mark {attribute 'test'} (read from the files' text, not from the discovery)."""
    from st_runtime.project import load_project
    from st_runtime.runtime.program import load
    from st_runtime.st_tests import discover, run_test

    project = load_project(WINDER / "stplc.toml")
    program = load(project.sources, libraries=project.libraries)
    outcomes = [run_test(program, test) for test in discover(program)]
    assert [(o.test.name, o.status, o.failures) for o in outcomes if o.status != "passed"] == []
    marked_test = re.compile(r"\{attribute 'test'\}\s*(?:\{[^}]*\}\s*)*FUNCTION_BLOCK\s+(\w+)")
    marked = set()
    for path in (WINDER / "tests").glob("*.st"):
        marked |= set(marked_test.findall(path.read_text(encoding="utf-8")))
    assert {o.test.name for o in outcomes} == marked
    assert {"TestAnalogInScalesCountsToTheRange", "TestAnalogInFaultsBelowTheMarginAndAtTheTopCode",
            "TestAnalogOutScalesAndClamps", "TestRateLimiterRampsAtItsRateAndStopsOnTarget",
            "TestRateLimiterHoldsWithANegativeRate", "TestTensionPIProportionalAndIntegralSteps",
            "TestTensionPIAntiWindupLeavesTheLimitAtOnce",
            "TestTensionPIManualTransferIsBumpless"} <= marked


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_each_shipped_scenario_passes(path, shipped_results):
    passed, failures, trace_path, duration_s = shipped_results[path]
    assert passed, "\n".join(failures)
    assert failures == [] and trace_path is None
    scenario = load_scenario(path)
    # the time of the last sample: the end of the run, within one sample period
    assert duration_s == pytest.approx(scenario.duration_ns / 1e9,
                                       abs=(scenario.sample_ns or 10_000_000) / 1e9)


def _run_shipped(path: Path, trace_dir: Path) -> tuple[bool, list[str], object, float]:
    """One shipped scenario's outcome, as plain data a worker process can send back."""
    result = run_scenario(path, trace_dir=trace_dir)
    return result.passed, list(map(str, result.failures)), result.trace_path, result.duration_s


@pytest.fixture(scope="module")
def shipped_results(tmp_path_factory) -> dict[Path, tuple]:
    """Every shipped scenario run once, two at a time in worker processes: they are the
    suite's longest runs (about 100 s of CPU), and the rest of the suite runs on one
    core."""
    from concurrent.futures import ProcessPoolExecutor
    import multiprocessing

    trace_dir = tmp_path_factory.mktemp("shipped")
    workers = min(2, os.cpu_count() or 1)
    if workers < 2 or "fork" not in multiprocessing.get_all_start_methods():
        # one core, or a platform without fork (a worker could not import this module)
        return {path: _run_shipped(path, trace_dir) for path in SHIPPED}
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork")) as pool:
        futures = {path: pool.submit(_run_shipped, path, trace_dir) for path in SHIPPED}
        return {path: future.result() for path, future in futures.items()}


VIOLATED = """
[scenario]
name = "everything wrong"
duration = "T#5s"
# the E-stop circuit is never made healthy: the line stays in its power-up E-stop at
# standstill, where the brake ramps from 0 V to its 2 V hold at 1 V/s

[[expect]]
kind = "within"
signal = "plant.V"
low = 0.0
high = 1.5
from = "T#3s"

[[expect]]
kind = "never"
signal = "eng.%QW0"
high = 1.9
from = "T#2500ms"

[[expect]]
kind = "settles"
signal = "GLOBALS.hmiMachineState"
equals = "Running"
after = "T#1s"
within = "T#1s"

[[expect]]
kind = "eventually"
signal = "plant.v2"
low = 1.0

[[expect]]
kind = "max_step"
signal = "plant.V"
limit = 0.04

[[expect]]
kind = "max_scan_time"
task = "Control"
limit = "T#1ms"
"""
# The standstill hold of the E/P (hmi.st: parStandstillVoltage 2 V, parHoldRampRate 1 V/s)
# through the D/A (stplc.toml: 0..10 V in 0..32767 counts): the Control task (50 ms)
# moves it 0.05 V a scan, and it holds 2 V from 2 s on.
DA_V = 10.0 / 32767
HOLD_V = round(2.0 / DA_V) * DA_V
FIRST_STEP_V = round(0.05 / DA_V) * DA_V


def _checked(samples: list[float], **expectation):
    """The failure `check_expectation` gives for samples at 0, 10, 20 ... ms (None: it holds)."""
    import numpy as np

    from st_runtime.scenario import Expectation, check_expectation

    e = Expectation(index=1, signal="s", **expectation)
    times = np.array([i / 100 for i in range(len(samples))])
    return check_expectation(e, times, np.array(samples, dtype=float))


NAN = float("nan")


def test_the_checks_name_the_first_and_the_worst_sample_and_skip_missing_ones():
    """The window is inclusive at both ends; NaN samples (nothing there yet) are left out,
    of the check and of the counts."""
    band = dict(kind="within", low=0.0, high=1.0, from_ns=10_000_000, to_ns=40_000_000)
    assert _checked([5.0, 0.5, NAN, 1.0, 0.0, 9.0], **band) is None
    failure = _checked([5.0, 0.5, 1.5, NAN, 3.0, 9.0], **band)
    assert (failure.time_s, failure.value) == (0.02, 1.5)
    assert failure.message.endswith("at t = 0.02 s the value was 1.5 (worst 3 at t = 0.04 s);"
                                    " 2 of 3 samples outside")
    equal = _checked([2.0, 1.0, 1.0, 2.0], kind="never", equals=1.0, to_ns=30_000_000)
    assert equal.message.endswith("at t = 0.00 s the value was 2; 2 of 4 samples outside")
    assert "no sample was recorded" in _checked([NAN, NAN], **band).message


def test_settles_eventually_and_max_step_say_where_they_failed():
    settles = dict(kind="settles", low=0.0, high=1.0, after_ns=10_000_000,
                   within_ns=20_000_000, to_ns=60_000_000)
    assert _checked([9.0, 9.0, 9.0, 0.5, 0.5, 0.5, 0.5], **settles) is None
    late = _checked([9.0, 9.0, 9.0, 5.0, 0.5, 0.5, 0.5], **settles)
    assert (late.time_s, late.value) == (0.03, 5.0)
    assert late.message.endswith("(it had to stay in the band from t = 0.03 s); it settled "
                                 "only after t = 0.03 s")
    never = _checked([9.0, 9.0, 9.0, 5.0, 0.5, 0.5, 7.0], **settles)
    assert never.message.endswith("at the end (t = 0.06 s) it was 7")
    closest = _checked([9.0, 3.0, -0.5, 4.0], kind="eventually", low=0.0, high=1.0,
                       to_ns=30_000_000)
    assert (closest.time_s, closest.value) == (0.02, -0.5)
    assert closest.message.endswith("never reached the band; closest at t = 0.02 s the value "
                                    "was -0.5")
    steps = _checked([0.0, 0.5, 2.0, NAN, 2.5, 6.0], kind="max_step", limit=1.0,
                     to_ns=50_000_000)
    assert (steps.time_s, steps.value) == (0.02, 2.0)
    assert steps.message.endswith("at t = 0.02 s the value was 2, a step of 1.5 from 0.5 "
                                  "(worst 3.5 at t = 0.05 s)")


def test_a_scenario_steps_the_tasks_as_one_run(tmp_path):
    """The scenario samples every 10 ms, inside the example's 35 ms main scan: the 10 ms
    interrupt still runs on time, 101 times in the 1.01 s the samples span, with no
    start jitter, as `stplc run` runs it."""
    from st_runtime.scenario import prepare_scenario, run_bound

    (tmp_path / "preemption.st").write_text(
        (ROOT / "programs" / "examples" / "preemption.st").read_text())
    (tmp_path / "stplc.toml").write_text('[project]\nname = "p"\nsources = ["preemption.st"]\n')
    path = write(tmp_path, """
[scenario]
name = "preempted main scan"
duration = "T#1s"

[[expect]]
kind = "eventually"
signal = "GLOBALS.ticks"
equals = 101
""")
    scenario, binding, *rest = prepare_scenario(path, tmp_path)
    result = run_bound(scenario, binding, *rest)
    assert result.passed, result.failures
    tick = binding.machine.program.scheduler.tasks[0]
    assert (tick.stats.cycles, tick.stats.jitter_max_ns, tick.stats.overruns) == (101, 0, 0)


def test_columns_of_one_instance_read_together_give_what_each_read_alone_gives(
        tmp_path, monkeypatch):
    """The variables of one instance are sampled by one call; the samples, their order
    and the columns' order are those of reading each column by itself."""
    import st_runtime.scenario.run as scenario

    path = write(tmp_path, """
[scenario]
name = "mixed columns"
duration = "T#3s"
record = ["GLOBALS.hmiTension", "plant.t1", "Regulator.control.tensionPI.out",
          "GLOBALS.hmiMachineState", "eng.%IW0", "Regulator.aiTensionRaw",
          "GLOBALS.hmiParameterAlarm"]

[[action]]
at = "T#0s"
set = { "%IX8.0" = true, "%IX8.2" = true }

[[action]]
at = "T#1s"
set = { "GLOBALS.hmiRun" = true }

[[expect]]
kind = "no_fault"
""")
    columns = scenario.prepare_scenario(path, WINDER, record_traced=True)[1].columns
    # GLOBALS' three (and the project's traced hmiEPVoltage), plant.t1, Regulator's two,
    # eng.%IW0, then the rest of the project's [trace] signals, each once.
    assert [names for _, names in scenario._column_groups(columns)] == [
        ["GLOBALS.hmiTension", "GLOBALS.hmiMachineState", "GLOBALS.hmiParameterAlarm",
         "GLOBALS.hmiEPVoltage"], ["plant.t1"],
        ["Regulator.control.tensionPI.out", "Regulator.aiTensionRaw"], ["eng.%IW0"],
        ["plant.p"], ["plant.v1"], ["plant.n"], ["plant.v2"], ["plant.v2ref"], ["plant.V"],
        ["eng.%QW0"], ["%IW0"], ["%QW0"]]
    together = run_scenario(path, project_dir=WINDER)
    monkeypatch.setattr(scenario, "_column_groups",
                        lambda columns: [(read, [name]) for name, read in columns])
    alone = run_scenario(path, project_dir=WINDER)
    assert list(together.samples) == list(alone.samples)
    assert list(together.samples)[:3] == ["GLOBALS.hmiTension", "plant.t1",
                                          "Regulator.control.tensionPI.out"]
    for name in together.samples:     # (eng.%QW0 is NaN before the first write)
        np.testing.assert_array_equal(together.samples[name], alone.samples[name])
    assert together.times == alone.times
    # A BOOL, as a float: the parameter alarm MachineControl raises in its first scan
    # (hmi.st: parSignature is 0 until commissioned, "the parameters are at their
    # defaults"), held until acknowledged.
    alarm = together.samples["GLOBALS.hmiParameterAlarm"]
    assert set(alarm[1:]) == {1.0} and alarm[0] in (0.0, 1.0)


def test_every_violated_expectation_is_reported_with_its_time_and_value(tmp_path):
    path = write(tmp_path, VIOLATED)
    result = run_scenario(path, project_dir=WINDER, trace_dir=tmp_path / "out",
                          record_traced=True)
    assert not result.passed and len(result.failures) == 6
    by_kind = {f.expectation.split()[0]: f for f in result.failures}
    within = by_kind["within"]
    assert within.time_s == 3.0 and within.value == pytest.approx(HOLD_V, abs=1e-9)
    assert str(within).startswith("within plant.V [0, 1.5] from 3s to 5s: at t = 3.00 s "
                                  f"the value was {HOLD_V:g}")
    never = by_kind["never"]
    assert never.time_s == 2.5 and never.value == pytest.approx(HOLD_V, abs=1e-9)
    assert "never eng.%QW0 <= 1.9" in str(never)
    settles = by_kind["settles"]
    assert settles.time_s == 2.0 and settles.value == 4       # EStop, 2 s = after + within
    assert "GLOBALS.hmiMachineState = Running" in str(settles)
    eventually = by_kind["eventually"]
    assert eventually.value < 1.0 and "never reached the band" in str(eventually)
    # The first scan's 0.05 V, seen from the interrupt after the scan that wrote it
    step = by_kind["max_step"]
    assert round(step.time_s, 2) in (0.01, 0.02) and step.value == pytest.approx(FIRST_STEP_V)
    assert f"a step of {FIRST_STEP_V:g} from 0" in str(step)
    scan = by_kind["max_scan_time"]
    # the first scan, reported by the sample after it ended (about 12 ms modelled)
    assert scan.time_s in (0.0, 0.01) and 0.001 < scan.value < 0.05
    assert "max_scan_time Control <= 1ms" in str(scan)
    # The recorded signals of the failed run, as CSV.
    assert result.trace_path == tmp_path / "out" / "s.csv"
    with open(result.trace_path, newline="") as f:
        rows = list(csv.reader(f))
    # The expectations' signals first, then every other column the project traces.
    assert rows[0] == ["time", "plant.V", "eng.%QW0", "GLOBALS.hmiMachineState", "plant.v2",
                       "plant.p", "plant.v1", "plant.t1", "plant.n", "plant.v2ref", "eng.%IW0",
                       "GLOBALS.hmiEPVoltage", "GLOBALS.hmiTension", "%IW0", "%QW0"]
    assert len(rows) == 1 + 501 and float(rows[-1][0]) == 5.0


@pytest.fixture
def no_run(monkeypatch):
    """A mistake must be reported before the machine runs at all."""
    from st_runtime.machine import Machine

    def refuse(*args, **kwargs):
        raise AssertionError("the machine ran")

    monkeypatch.setattr(Machine, "run", refuse)


HEAD = '[scenario]\nduration = "T#1s"\n'
GOOD_EXPECT = '[[expect]]\nkind = "no_fault"\n'


@pytest.mark.parametrize("body, where, reason", [
    ('[[action]]\nat = "T#0s"\nset = { "GLOBALS.hmiTensionSetpnt" = 1.0 }\n' + GOOD_EXPECT,
     "[[action]] #1", "'GLOBALS' has no variable 'hmiTensionSetpnt'"),
    ('[[action]]\nat = "T#0s"\nset = { "GLOBALS.hmiModeRequest" = "Automatic" }\n' + GOOD_EXPECT,
     "[[action]] #1", "'Automatic' is not a value of E_RegulatorMode"),
    ('[[action]]\nat = "T#2x"\nset = { "GLOBALS.hmiRun" = true }\n' + GOOD_EXPECT,
     "[[action]] #1", "at = 'T#2x' is not a duration"),
    (GOOD_EXPECT + '[[expect]]\nkind = "within"\nsignal = "plant.t1"\nlow = 0.0\nhigh = 1.0\n'
     'form = "T#0s"\n', "[[expect]] #2 (within)", "unknown key 'form'"),
    (GOOD_EXPECT + '[[expect]]\nkind = "never"\nsignal = "plant.tension"\nhigh = 1.0\n',
     "[[expect]] #2 (never)", "the plant has no signal 'tension'"),
    (GOOD_EXPECT + '[[expect]]\nkind = "never"\nsignal = "plant.t1"\nhigh = 1.0\n'
     'from = "T#2s"\nto = "T#3s"\n', "[[expect]] #2 (never)", "never recorded there"),
    (GOOD_EXPECT + '[[expect]]\nkind = "max_scan_time"\ntask = "Ctrl"\nlimit = "T#1ms"\n',
     "[[expect]] #2 (max_scan_time)", "no task 'Ctrl'"),
    (GOOD_EXPECT + '[[expect]]\nkind = "steady"\n', "[[expect]] #2", "kind 'steady'"),
    # Found at run time before, as tracebacks or silent nonsense:
    ('[[action]]\nat = "T#0s"\nramp = { target = "%IW10", to = 40000.0, over = "T#1s" }\n'
     + GOOD_EXPECT, "[[action]] #1", "40000 is out of the range of INT"),
    ('[[action]]\nat = "T#0s"\nset = { "%IW99999" = 5 }\n' + GOOD_EXPECT,
     "[[action]] #1", "%IW99999 is outside the 1024-byte input area"),
    ('[[action]]\nat = "T#0s"\nset = { "GLOBALS.TENSION_SP_MAX" = 5.0 }\n' + GOOD_EXPECT,
     "[[action]] #1", "'GLOBALS.TENSION_SP_MAX' is a CONSTANT"),
    ('[[action]]\nat = "T#0s"\nset = { "GLOBALS.hmiTensionSetpoint" = 1e40 }\n' + GOOD_EXPECT,
     "[[action]] #1", "1e+40 is beyond the range of REAL"),
    (GOOD_EXPECT + '[[expect]]\nkind = "within"\nsignal = "plant.t1"\nlow = 0.0\n'
     'high = nan\n', "[[expect]] #2 (within)", "high must be a number, not nan"),
])
def test_a_mistake_is_reported_with_file_key_and_reason_before_running(
        tmp_path, no_run, body, where, reason):
    path = write(tmp_path, HEAD + body)
    with pytest.raises(ScenarioError) as info:
        run_scenario(path, project_dir=WINDER)
    message = str(info.value)
    assert message.startswith(f"{path}: error: {where}: "), message
    assert reason in message, message


def test_the_project_defaults_to_the_grand_parent_of_a_scenarios_directory(tmp_path, no_run):
    # A scenario outside any project: its own directory has no stplc.toml.
    path = write(tmp_path, HEAD + GOOD_EXPECT)
    with pytest.raises(ScenarioError, match="no stplc.toml"):
        run_scenario(path)


def test_force_holds_a_stuck_sensor_and_plant_states_can_be_set(tmp_path):
    path = write(tmp_path, HEAD.replace("1s", "500ms") + '''
[[action]]
at = "T#100ms"
force = { "%IW0" = 16384 }       # the load cell sticks at half scale (1000 N)
plant = { t1 = 0.0 }             # and the web breaks
[[action]]
at = "T#300ms"
unforce = ["%IW0"]
[[expect]]
kind = "within"
signal = "GLOBALS.hmiTension"
low = 999.0
high = 1001.0
from = "T#150ms"
to = "T#250ms"                   # the Control scans at 150, 200, 250 ms read it
[[expect]]
kind = "within"
signal = "%IW0"                # the A/D again: the tension rebuilds from 0 N
low = 0.0
high = 8000.0
from = "T#310ms"
[[expect]]
kind = "no_fault"
''')
    result = run_scenario(path, project_dir=WINDER, trace_dir=tmp_path)
    assert result.passed, "\n".join(map(str, result.failures))


LONG_SCANS = """VAR_GLOBAL ticks : DINT; cmd : DINT; firstTick : DINT := -1; END_VAR
PROGRAM Interrupt
ticks := ticks + 1;
IF cmd <> 0 AND firstTick < 0 THEN firstTick := ticks; END_IF
END_PROGRAM
PROGRAM MainLoop
VAR i : DINT; x : DINT; END_VAR
FOR i := 1 TO 70000 DO
  x := x + 1;
END_FOR
END_PROGRAM
CONFIGURATION C RESOURCE R ON PLC
  TASK Tick (INTERVAL := T#10ms, PRIORITY := 0);
  PROGRAM I WITH Tick : Interrupt;
  PROGRAM M : MainLoop;
END_RESOURCE END_CONFIGURATION
"""


def test_samples_and_actions_come_on_time_inside_a_scan_that_lasts_across_them(tmp_path):
    """The main task's scans take about 35 ms (70,000 rounds) under a 10 ms interrupt: a
    sample every 10 ms sees the interrupt counter as it is then (1, 2, 3, ...; it read
    4, 4, 4, 8 ... when the runner waited for the scan to end), and an action at 15 ms
    reaches the program at the 20 ms interrupt, its third (it came at the fifth)."""
    (tmp_path / "main.st").write_text(LONG_SCANS)
    (tmp_path / "stplc.toml").write_text('[project]\nsources = ["main.st"]\n')
    path = write(tmp_path, '''[scenario]
duration = "T#200ms"
record = ["GLOBALS.ticks", "GLOBALS.firstTick"]
[[action]]
at = "T#15ms"
set = { "GLOBALS.cmd" = 1 }
[[expect]]
kind = "no_fault"
''')
    result = run_scenario(path, project_dir=tmp_path)
    assert result.passed, result.failures
    assert result.samples["GLOBALS.ticks"] == [float(k) for k in range(1, 22)]
    assert result.samples["GLOBALS.firstTick"][-1] == 3.0


def test_failing_traces_go_to_a_folder_of_the_users_own_by_default(monkeypatch):
    import getpass
    import tempfile
    from pathlib import Path

    from st_runtime.scenario.run import default_artifacts

    monkeypatch.setattr(getpass, "getuser", lambda: "ann lee")
    assert default_artifacts() == Path(tempfile.gettempdir()) / "stplc-scenarios-ann_lee"

    def no_name():
        raise KeyError("getpwuid(): uid not found: 1234")

    monkeypatch.setattr(getpass, "getuser", no_name)
    assert default_artifacts().name == f"stplc-scenarios-{os.getuid()}"


def test_a_project_without_a_plant_runs_scenarios_on_its_fastest_task(tmp_path):
    """No [plant]: samples at the 20 ms task's starts; the scenario sets an input word
    and checks the program's variable, and a plant action is refused by name."""
    folder = tmp_path / "noplant"
    (folder / "scenarios").mkdir(parents=True)
    (folder / "p.st").write_text(
        "PROGRAM Scale VAR raw AT %IW0 : INT; level : REAL; END_VAR\n"
        "level := INT_TO_REAL(raw) * 2.0 / 32767.0; END_PROGRAM\n"
        "CONFIGURATION C RESOURCE R ON PLC TASK Fast (INTERVAL := T#20ms, PRIORITY := 1);\n"
        "TASK Slow (INTERVAL := T#100ms, PRIORITY := 2);\n"
        "PROGRAM Control WITH Fast : Scale; END_RESOURCE END_CONFIGURATION\n")
    (folder / "stplc.toml").write_text('[project]\nname = "noplant"\n')
    scenario = folder / "scenarios" / "scale.toml"
    scenario.write_text('[scenario]\nduration = "T#1s"\n[[action]]\nat = "T#500ms"\n'
                        'set = { "%IW0" = 8192 }\n[[expect]]\nkind = "within"\n'
                        'signal = "Control.level"\nlow = 0.4999\nhigh = 0.5001\n'
                        'from = "T#520ms"\n')
    result = run_scenario(scenario)
    assert result.passed, [str(f) for f in result.failures]
    assert result.times[:3] == [0.0, 0.02, 0.04]          # the fastest task's period
    scenario.write_text(scenario.read_text().replace('set = { "%IW0" = 8192 }',
                                                     'plant = { h = 1.0 }'))
    with pytest.raises(ScenarioError, match="plant: the project has no plant"):
        run_scenario(scenario)
