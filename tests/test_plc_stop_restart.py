"""A PLC stopped, started and restarted by scenario actions (tests/plc_restart_project):
the outputs at their fallbacks while it is not running (a substitute value, "hold", a
de-energised card's raw 0, digital outputs FALSE) with the plant going on; `plc = "run"`
resuming with the variables as they were; warm, cold and origin restarts keeping what
CODESYS and TwinCAT keep (RETAIN and PERSISTENT, PERSISTENT, nothing), inside FB
instances and in the globals too; the first cycle again after a restart; located
mistakes.

The project's task runs every 10 ms, so a scenario's samples are 10 ms apart, stamped
with the latest plant step; an action at t applies at the sample instant t, after the
sample stamped t - 10 ms and before the tasks due at t. Every count below is scans of
10 ms periods worked out from that."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest

from st_runtime.io import AnalogOutput
from st_runtime.machine import Machine
from st_runtime.runtime.program import load
from st_runtime.scenario import ScenarioError, load_scenario
from st_runtime.scenario.run import bind_scenario, prepare_scenario, run_bound

from conftest import ROOT

PROJECT = ROOT / "tests" / "plc_restart_project"
TS = 0.01           # the task period, s
TAU = 0.5           # the plant's lags (stplc.toml)
# What the program writes (its located outputs' initial values) in engineering units.
A_RUN, H_RUN, D_RUN = 8.0, 6.0, 2.0 + (5000 + 10000) * 10.0 / 20000
A_FALLBACK = 2.5                                    # fallback = 2.5
D_RAW_ZERO = 2.0 + (0 + 10000) * 10.0 / 20000       # no fallback: raw 0 on [2, 12]
RECORD = ["plant.ua", "plant.uh", "plant.ud", "plant.en", "plant.a", "plant.pos",
          "plant.clock", "eng.%QW0", "eng.%QW2", "eng.%QW4", "Restart.scans",
          "Restart.setpoint", "Restart.retained", "Restart.persisted", "Restart.starts",
          "Restart.counter.lost", "Restart.counter.kept", "Restart.counter.lifetime",
          "Restart.taskFirstCycle", "Restart.taskCycleCount", "Restart.taskFirstCycles",
          "GLOBALS.gPlain", "GLOBALS.gRetained", "GLOBALS.gPersisted"]


def scenario(tmp_path: Path, actions: str, duration: str = "T#2s") -> Path:
    """A scenario file of these actions on the project, recording RECORD."""
    path = tmp_path / "s.toml"
    record = ", ".join(f'"{name}"' for name in RECORD)
    path.write_text(f'[scenario]\nduration = "{duration}"\nrecord = [{record}]\n\n{actions}\n'
                    '[[expect]]\nkind = "no_fault"\n', encoding="utf-8")
    return path


def run(tmp_path: Path, actions: str, duration: str = "T#2s"):
    """Run the scenario; (its samples by signal at each stamp in ms, the machine)."""
    prepared = prepare_scenario(scenario(tmp_path, actions, duration), PROJECT)
    result = run_bound(*prepared, trace_dir=tmp_path)
    assert result.passed, result.failures
    by_ms = {round(t * 1000): k for k, t in enumerate(result.times)}
    samples = {name: {ms: values[k] for ms, k in by_ms.items()}
               for name, values in result.samples.items()}
    return samples, prepared[1].machine


def window(samples: dict, signal: str, first_ms: int, last_ms: int) -> list[float]:
    """The samples of `signal` stamped first_ms..last_ms (ms, inclusive)."""
    return [samples[signal][ms] for ms in range(first_ms, last_ms + 1, 10)]


# ---------------------------------------------------------------- STOP and RUN

STOP_AND_RUN = """
[[action]]
at = "T#1s"
plc = "stop"
[[action]]
at = "T#1500ms"
set = { "Restart.setpoint" = 4.0 }
[[action]]
at = "T#2s"
plc = "run"
"""


def test_a_stopped_plc_outputs_its_fallbacks_and_the_plant_goes_on(tmp_path):
    """Stopped at 1 s: the plant step at 1 s still integrates the program's outputs of
    the period before; from the next one the cards give their fallbacks (2.5, the held
    6.0, raw 0's 7.0) and the drive enable is FALSE. Started at 2 s: the plant step at
    2 s integrates the stopped period's fallbacks, the next ones the program's outputs."""
    s, _ = run(tmp_path, STOP_AND_RUN, "T#3s")
    for signal, running, stopped in (("plant.ua", A_RUN, A_FALLBACK),
                                     ("plant.uh", H_RUN, H_RUN),
                                     ("plant.ud", D_RUN, D_RAW_ZERO),
                                     ("plant.en", 1.0, 0.0)):
        assert set(window(s, signal, 10, 1000)) == {running}, signal
        assert set(window(s, signal, 1010, 2000)) == {stopped}, signal
        assert set(window(s, signal, 2010, 3000)) == {running}, signal
    # The cards' own values (the trace's eng. columns) from the instant it stopped.
    assert set(window(s, "eng.%QW0", 1000, 2000)) == {A_FALLBACK}
    assert set(window(s, "eng.%QW2", 1000, 2000)) == {H_RUN}
    assert set(window(s, "eng.%QW4", 1000, 2000)) == {D_RAW_ZERO}
    assert set(window(s, "eng.%QW4", 2010, 3000)) == {D_RUN}
    # The plant goes on: its clock, the lag falling to the fallback, the drive at rest.
    for ms in range(0, 3001, 10):
        assert s["plant.clock"][ms] == pytest.approx(ms / 1000, abs=1e-9)
    a_stop = s["plant.a"][1000]
    for ms in range(1000, 2001, 10):
        expected = A_FALLBACK + (a_stop - A_FALLBACK) * math.exp(-(ms - 1000) / 1000 / TAU)
        assert s["plant.a"][ms] == pytest.approx(expected, abs=1e-7)
    assert s["plant.a"][2000] < 3.2                  # most of the way from ~6.9 to 2.5
    # pos = t while enabled (from the step at 10 ms on), still while stopped.
    assert s["plant.pos"][1000] == pytest.approx(1.0, abs=1e-9)
    assert set(window(s, "plant.pos", 1000, 2000)) == {s["plant.pos"][1000]}
    assert s["plant.pos"][3000] == pytest.approx(2.0, abs=1e-9)


def test_no_scans_while_stopped_and_run_resumes_with_the_variables_as_they_were(tmp_path):
    """100 scans (0 to 990 ms) before the stop, none while stopped, 101 (2 s to 3 s)
    after: the counters go on from where they were, an HMI write made while stopped
    stays, nothing is initialised, and the task statistics count only the scans."""
    s, machine = run(tmp_path, STOP_AND_RUN, "T#3s")
    assert s["Restart.scans"][990] == 100
    assert set(window(s, "Restart.scans", 1000, 1990)) == {100}
    assert s["Restart.scans"][2000] == 101
    assert s["Restart.scans"][3000] == 201
    for name in ("Restart.counter.lost", "Restart.retained", "Restart.persisted"):
        assert s[name][3000] == 201, name
    assert s["GLOBALS.gPlain"][3000] == 5 + 201
    assert s["Restart.setpoint"][3000] == 4.0
    assert s["Restart.starts"][3000] == 1 and s["Restart.taskFirstCycles"][3000] == 1
    task = machine.program.scheduler.tasks[0]
    assert task.stats.cycles == 201 and task.stats.overruns == 0
    assert machine.plc_state == "run"


def test_the_machine_api_stops_and_starts_between_runs(tmp_path):
    """Without a scenario: `stop_plc` between two runs (the plant and its clock go on, no
    scan), `start_plc` before a third."""
    from st_runtime.project import load_project
    project = load_project(PROJECT / "stplc.toml")
    program = load(project.sources, timing="virtual", libraries=project.libraries)
    machine = Machine(program, project.couplings(program))
    machine.advance(500_000_000)                 # scans at 0..490 ms
    machine.stop_plc()
    assert machine.plc_state == "stop"
    machine.advance(500_000_000)
    view = program.instance("Restart")
    assert view.read("scans") == 50
    assert machine.plant_values["clock"] == pytest.approx(1.0 - TS, abs=1e-9)
    assert machine.plant_inputs["en"] == 0.0 and machine.plant_inputs["ua"] == A_FALLBACK
    machine.start_plc()
    machine.advance(500_000_000)                 # scans at 1000..1490 ms
    assert view.read("scans") == 100
    assert machine.plant_inputs["ua"] == A_RUN


# ---------------------------------------------------------------- restarts

RESTART = """
[[action]]
at = "T#1s"
set = {{ "Restart.setpoint" = 9.0 }}
restart = {restart}
"""

# After a restart at 1 s (no time off): 100 scans before (0 to 990 ms), 101 after (1 s
# to 2 s); a kept variable has counted them all, another one only those after.
BEFORE, AFTER = 100, 101
KEEPS = {"warm": {"RETAIN", "PERSISTENT"}, "cold": {"PERSISTENT"}, "origin": set()}


@pytest.mark.parametrize("kind", ["warm", "cold", "origin"])
def test_a_restart_keeps_what_codesys_and_twincat_keep(tmp_path, kind):
    """Warm: RETAIN and PERSISTENT kept; cold: PERSISTENT only; origin: nothing. In the
    program, inside the FB instance and in the globals alike; the plain variables start
    from their initial values (the setpoint written just before: 1.5 again)."""
    s, machine = run(tmp_path, RESTART.format(restart=f'"{kind}"'))
    kept = KEEPS[kind]

    def counted(remanence: str, start: int = 0) -> int:
        return start + (BEFORE + AFTER if remanence in kept else AFTER)

    end = 2000
    assert s["Restart.scans"][end] == AFTER
    assert s["Restart.counter.lost"][end] == AFTER
    assert s["GLOBALS.gPlain"][end] == 5 + AFTER
    assert s["Restart.setpoint"][end] == 1.5
    assert s["Restart.retained"][end] == counted("RETAIN")
    assert s["Restart.counter.kept"][end] == counted("RETAIN")
    assert s["GLOBALS.gRetained"][end] == counted("RETAIN", 6)
    assert s["Restart.persisted"][end] == counted("PERSISTENT")
    assert s["Restart.counter.lifetime"][end] == counted("PERSISTENT")
    assert s["GLOBALS.gPersisted"][end] == counted("PERSISTENT", 7)
    # The usual first-cycle flag is a plain variable: TRUE again, so `starts` (RETAIN)
    # counts 2 where it is kept; Tc2_System's FirstCycle counts (PERSISTENT) likewise.
    assert s["Restart.starts"][end] == (2 if "RETAIN" in kept else 1)
    assert s["Restart.taskFirstCycles"][end] == (2 if "PERSISTENT" in kept else 1)
    # Instances in an array follow their FB's declarations; an instance declared RETAIN
    # is kept whole where RETAIN is (its plain `lost` too), else member by member.
    dumped = machine.program.dump()["Restart"]
    for instance in dumped["pair"]:
        assert instance == {"lost": AFTER, "kept": counted("RETAIN"),
                            "lifetime": counted("PERSISTENT")}
    held = dumped["heldCounter"]
    assert held["lost"] == counted("RETAIN")
    assert held["kept"] == counted("RETAIN")
    assert held["lifetime"] == counted("PERSISTENT")


def test_the_first_cycle_comes_again_after_a_restart(tmp_path):
    """Tc2_System's task information after a warm restart at 1 s: the scan at 1 s is a
    first cycle with CycleCount 0 again, the next one is not; the task statistics count
    from the restart."""
    s, machine = run(tmp_path, RESTART.format(restart='"warm"'))
    assert s["Restart.taskFirstCycle"][0] == 1.0 and s["Restart.taskCycleCount"][0] == 0
    assert s["Restart.taskFirstCycle"][990] == 0.0 and s["Restart.taskCycleCount"][990] == 99
    assert s["Restart.taskFirstCycle"][1000] == 1.0 and s["Restart.taskCycleCount"][1000] == 0
    assert s["Restart.taskFirstCycle"][1010] == 0.0 and s["Restart.taskCycleCount"][1010] == 1
    assert machine.program.scheduler.tasks[0].stats.cycles == AFTER


def test_a_restart_with_time_off(tmp_path):
    """A cold restart at 1 s with 500 ms off: the outputs at their fallbacks and no scan
    until 1.5 s, then the tasks start (51 scans to 2 s); a located output the HMI had
    changed (%QW0 to 9.0) comes back with its initial value 8.0 after the first scan."""
    actions = ('[[action]]\nat = "T#500ms"\nset = { "Restart.aOut" = 9000 }\n'
               + RESTART.format(restart='{ kind = "cold", off = "T#500ms" }'))
    s, machine = run(tmp_path, actions)
    assert set(window(s, "plant.ua", 520, 1000)) == {9.0}
    assert set(window(s, "plant.ua", 1010, 1500)) == {A_FALLBACK}
    assert set(window(s, "plant.en", 1010, 1500)) == {0.0}
    assert set(window(s, "plant.ua", 1510, 2000)) == {A_RUN}
    assert set(window(s, "Restart.scans", 1000, 1480)) == {BEFORE}  # no scan, not reset yet
    # The sample at 1.5 s (stamped 1.49 s) comes after the start, before the first scan.
    assert s["Restart.scans"][1490] == 0
    assert s["Restart.scans"][1500] == 1
    assert s["Restart.scans"][2000] == 51
    assert s["Restart.retained"][2000] == 51             # cold: RETAIN lost
    assert s["Restart.persisted"][2000] == BEFORE + 51   # PERSISTENT kept
    assert machine.program.scheduler.tasks[0].stats.cycles == 51


def test_a_stopped_plc_restarts(tmp_path):
    """A restart of a stopped PLC initialises it and starts it."""
    actions = '[[action]]\nat = "T#1s"\nplc = "stop"\n[[action]]\nat = "T#1500ms"\n' \
              'restart = "origin"\n'
    s, _ = run(tmp_path, actions)
    assert s["Restart.scans"][1490] == BEFORE
    assert s["Restart.persisted"][2000] == 51 and s["Restart.scans"][2000] == 51


INSCAN = """\
[project]
name = "inscan"
sources = ["p.st"]
[plant]
model = "equations"
task = "Fast"
[plant.equations]
states = { x = 0.0 }
inputs = { u = 0.0 }
text = "der(x) = u"
[[analog_outputs]]
address = "%QW0"
signal = "u"
range = [0.0, 10.0]
raw = [0, 10000]
fallback = 5.0
"""
INSCAN_ST = """\
PROGRAM Output
VAR out AT %QW0 : INT := 1000; n : DINT; END_VAR
n := n + 1;
END_PROGRAM
PROGRAM Long
VAR i : DINT; k : DINT; m : DINT; END_VAR
FOR i := 1 TO 3000 DO k := k + 1; END_FOR
m := m + 1;
END_PROGRAM
CONFIGURATION C RESOURCE R ON PLC
TASK Fast (INTERVAL := T#10ms, PRIORITY := 0);
PROGRAM F WITH Fast : Output;
PROGRAM L : Long;
END_RESOURCE END_CONFIGURATION
"""


def test_a_stop_inside_a_scan_lets_it_end(tmp_path):
    """A main task whose scans last a few ms (3000 rounds of a loop): the stop at 300 ms
    falls inside one, which ends (its k a whole number of rounds again) without another
    task starting; the plant step due at 300 ms is taken late, still with the program's
    output (x = t while u = 1), and the fallback (u = 5) from the next one."""
    (tmp_path / "stplc.toml").write_text(INSCAN, encoding="utf-8")
    (tmp_path / "p.st").write_text(INSCAN_ST, encoding="utf-8")
    path = tmp_path / "stop.toml"
    path.write_text('[scenario]\nduration = "T#500ms"\nrecord = ["plant.x", "plant.u", '
                    '"F.n", "L.m", "L.k"]\n[[action]]\nat = "T#300ms"\nplc = "stop"\n'
                    '[[expect]]\nkind = "no_fault"\n', encoding="utf-8")
    result = run_bound(*prepare_scenario(path, tmp_path), trace_dir=tmp_path)
    s = {name: dict(zip((round(t * 1000) for t in result.times), values))
         for name, values in result.samples.items()}
    assert s["L.k"][290] % 3000 != 0             # the instant 300 ms is inside a scan
    assert s["L.k"][300] == 3000 * s["L.m"][300] and s["L.m"][300] == s["L.m"][290] + 1
    assert {s["L.m"][ms] for ms in range(300, 501, 10)} == {s["L.m"][300]}
    assert {s["F.n"][ms] for ms in range(290, 501, 10)} == {30}    # scans at 0..290 ms
    assert s["plant.x"][300] == pytest.approx(0.30, abs=1e-9)
    for ms in range(310, 501, 10):
        assert s["plant.x"][ms] == pytest.approx(0.30 + 5.0 * (ms - 300) / 1000, abs=1e-9)


# ---------------------------------------------------------------- fallback settings


def test_an_analog_outputs_fallback_is_a_value_hold_or_raw_zero():
    """The fallback value of each kind, and the mistakes: a word, a value outside the
    range a clamping card outputs (without clamping, any finite value)."""
    card = AnalogOutput("%QW0", "u", 0.0, 10.0, 0, 10000, fallback=2.5)
    assert card.fallback == 2.5
    assert AnalogOutput("%QW0", "u", 4.0, 20.0, 6400, 32000).eng_for(0) == 4.0  # saturates
    assert AnalogOutput("%QW0", "u", 0.0, 10.0, 0, 10000, fallback="hold").fallback == "hold"
    with pytest.raises(ValueError, match=r"%QW0 \(signal 'u'\): fallback is a number .* "
                                         r"or \"hold\", not 'keep'"):
        AnalogOutput("%QW0", "u", 0.0, 10.0, 0, 10000, fallback="keep")
    with pytest.raises(ValueError, match=r"fallback = 12.0 is outside the range"):
        AnalogOutput("%QW0", "u", 0.0, 10.0, 0, 10000, fallback=12.0)
    assert AnalogOutput("%QW0", "u", 0.0, 10.0, 0, 10000, clamp=False,
                        fallback=12.0).fallback == 12.0


def test_a_fallback_mistake_is_located_in_the_project(tmp_path):
    project = tmp_path / "project"
    shutil.copytree(PROJECT, project)
    toml = project / "stplc.toml"
    toml.write_text(toml.read_text(encoding="utf-8").replace('fallback = "hold"',
                                                             'fallback = "last"'),
                    encoding="utf-8")
    with pytest.raises(ScenarioError) as caught:
        prepare_scenario(scenario(tmp_path, '[[action]]\nat = "T#1s"\nplc = "stop"\n'), project)
    assert "stplc.toml: error: [[analog_outputs]] #2: %QW2 (signal 'uh'): fallback is a " \
           "number" in str(caught.value)


# ---------------------------------------------------------------- located mistakes


@pytest.mark.parametrize("actions, message", [
    ('[[action]]\nat = "T#1s"\nplc = "pause"\n',
     '[[action]] #1: plc = \'pause\' is not "stop"'),
    ('[[action]]\nat = "T#1s"\nrestart = "hot"\n',
     "[[action]] #1: restart: kind 'hot' is not one of \"warm\""),
    ('[[action]]\nat = "T#1s"\nrestart = { kind = "warm", of = "T#1s" }\n',
     "[[action]] #1: restart: unknown key 'of' (known: kind, off)"),
    ('[[action]]\nat = "T#1s"\nrestart = { off = "T#1s" }\n',
     "[[action]] #1: restart: kind is required"),
    ('[[action]]\nat = "T#1s"\nrestart = { kind = "cold", off = "soon" }\n',
     "[[action]] #1: restart off = 'soon' is not a duration"),
    ('[[action]]\nat = "T#1s"\nplc = "stop"\nrestart = "warm"\n',
     "[[action]] #1: give either plc or restart"),
])
def test_unknown_values_are_located_when_the_file_loads(tmp_path, actions, message):
    with pytest.raises(ScenarioError) as caught:
        load_scenario(scenario(tmp_path, actions))
    assert f"s.toml: error: {message}" in str(caught.value)


@pytest.mark.parametrize("actions, message", [
    ('[[action]]\nat = "T#1s"\nplc = "run"\n',
     '[[action]] #1: plc = "run": the PLC is running; "run" starts a stopped PLC'),
    ('[[action]]\nat = "T#1s"\nplc = "stop"\n[[action]]\nat = "T#1500ms"\nplc = "stop"\n',
     '[[action]] #2: plc = "stop": the PLC is stopped already (by [[action]] #1)'),
    ('[[action]]\nat = "T#1s"\nrestart = { kind = "warm", off = "T#1s" }\n'
     '[[action]]\nat = "T#1500ms"\nplc = "run"\n',
     '[[action]] #2: plc = "run": the PLC is off until 2s, in the restart of [[action]] #1'),
    ('[[action]]\nat = "T#1s"\nrestart = { kind = "warm", off = "T#1s" }\n'
     '[[action]]\nat = "T#1985ms"\nrestart = "cold"\n',
     '[[action]] #2: restart: the PLC is off until 2s'),
])
def test_a_timeline_the_plc_cannot_follow_is_located_before_the_run(tmp_path, actions,
                                                                     message):
    """Where the actions apply (the sample instant at or after `at`): a run of a running
    PLC, a second stop, anything while a restart keeps it off (1.985 s applies at 1.99 s,
    still off)."""
    with pytest.raises(ScenarioError) as caught:
        prepare_scenario(scenario(tmp_path, actions), PROJECT)
    assert f"s.toml: error: {message}" in str(caught.value)


def test_the_end_of_the_time_off_comes_before_the_actions_of_its_instant(tmp_path):
    """Off from 1 s to 2 s: an action at 1.995 s applies at 2 s, when the PLC has just
    started, so stopping it there is right and starting it is not."""
    off = '[[action]]\nat = "T#1s"\nrestart = { kind = "warm", off = "T#1s" }\n'
    run(tmp_path, off + '[[action]]\nat = "T#1995ms"\nplc = "stop"\n', "T#3s")
    with pytest.raises(ScenarioError, match=r'#2: plc = "run": the PLC is running'):
        prepare_scenario(scenario(tmp_path, off + '[[action]]\nat = "T#1995ms"\n'
                                  'plc = "run"\n'), PROJECT)


def test_a_program_without_tasks_has_no_plc_to_stop(tmp_path):
    source = tmp_path / "plain.st"
    source.write_text("PROGRAM Main\nVAR n : INT; END_VAR\nn := n + 1;\nEND_PROGRAM\n",
                      encoding="utf-8")
    machine = Machine(load([str(source)]))
    path = tmp_path / "plain.toml"
    path.write_text('[scenario]\nduration = "T#1s"\n[[action]]\nat = "T#0s"\nplc = "stop"\n'
                    '[[expect]]\nkind = "no_fault"\n', encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"plain.toml: error: \[\[action\]\] #1: plc: the "
                                            r"program runs without tasks"):
        bind_scenario(load_scenario(path), machine)


def test_twincats_pragmas_and_non_retain_decide_what_is_kept(tmp_path):
    """`{attribute 'TcRetain'}` makes a plain variable RETAIN; `{attribute
    'TcInitOnReset'}` makes a PERSISTENT one RETAIN-like (a cold restart initialises
    it); RETAIN PERSISTENT is PERSISTENT; NON_RETAIN keeps nothing (Beckhoff's pages on
    the two attributes, CODESYS's on VAR PERSISTENT)."""
    from st_runtime.runtime.reinit import remanence
    source = tmp_path / "p.st"
    source.write_text(
        "PROGRAM Main\nVAR\n    {attribute 'TcRetain'}\n    a : INT;\n    b : INT;\nEND_VAR\n"
        "VAR PERSISTENT\n    {attribute 'TcInitOnReset'}\n    c : INT;\n    d : INT;\n"
        "END_VAR\nVAR RETAIN PERSISTENT\n    e : INT;\nEND_VAR\nVAR NON_RETAIN\n"
        "    f : INT;\nEND_VAR\nf := a + b + c + d + e;\nEND_PROGRAM\n", encoding="utf-8")
    program = load([str(source)])
    kinds = remanence(program.checked.units)
    pou = program.instances["Main"][0]
    assert {v.name: kinds.get(id(v.decl)) for v in pou.vars.values()} == {
        "a": "RETAIN", "b": None, "c": "RETAIN", "d": "PERSISTENT", "e": "PERSISTENT",
        "f": None}


def test_the_projects_scenario_passes():
    """tests/plc_restart_project/scenarios/power_cut.toml, as `stplc test` runs it."""
    from st_runtime.scenario import run_scenario
    result = run_scenario(PROJECT / "scenarios" / "power_cut.toml")
    assert result.passed, result.failures


def test_a_retain_parameter_written_with_the_restart_survives_it(tmp_path):
    """`set` comes before `restart` in one action: the RETAIN count written there is
    kept by the warm restart (1000, then the 101 scans after), the plain setpoint is
    not."""
    actions = '[[action]]\nat = "T#1s"\nset = { "Restart.retained" = 1000, ' \
              '"Restart.setpoint" = 9.0 }\nrestart = "warm"\n'
    s, _ = run(tmp_path, actions)
    assert s["Restart.retained"][2000] == 1000 + AFTER
    assert s["Restart.setpoint"][2000] == 1.5
