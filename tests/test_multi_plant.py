"""Several plants in one project (tests/multi_plant): a velocity axis stepped in a 2 ms
task and a tank in a 100 ms task, each by its own task at its own period, their signals
named plant.<name>.<signal>. Expected values come from the plants' equations solved
independently (the axis's exact zero-order-hold recursion, the tank by scipy)."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys

import pytest

from st_runtime.machine import Machine
from st_runtime.project import ProjectError, load_project
from st_runtime.runtime.program import load
from st_runtime.trace import TraceRecorder, read_csv

from conftest import ROOT

PROJECT = ROOT / "tests" / "multi_plant"
K, TAU, KP, SETPOINT = 2.0, 0.05, 0.6, 15.0          # axis.st, stplc.toml
AREA, K_OUT, Q_PUMP, H0 = 0.02, 0.01, 0.01, 0.5     # stplc.toml


def stplc(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


def machine_of(folder=PROJECT):
    project = load_project(folder / "stplc.toml")
    program = load(project.sources, timing="virtual", profile=project.cpu,
                   libraries=project.libraries)
    return project, Machine(program, project.couplings(program))


def test_each_plant_is_stepped_by_its_own_task_at_its_own_period():
    _, machine = machine_of()
    machine.run(1_000_000_000)
    axis, tank = machine.runner("axis"), machine.runner("tank")
    assert (axis.dt_ns, tank.dt_ns) == (2_000_000, 100_000_000)
    # Scans at 0, 2, ..., 998 ms and 0, 100, ..., 900 ms; the first scan of each starts
    # from the initial state, each later one steps once.
    assert (axis.integrator.steps, tank.integrator.steps) == (499, 9)
    assert machine.sample_period_ns == 2_000_000          # the trace follows the fastest


def test_the_trace_names_each_plants_signals_and_matches_independent_solutions(tmp_path):
    from scipy.integrate import solve_ivp

    _, machine = machine_of()
    columns = machine.columns()
    assert [name for name, _ in columns] == ["plant.axis.pos", "plant.axis.vel",
                                             "plant.axis.u", "plant.tank.h",
                                             "plant.tank.pump"]
    machine.trace = TraceRecorder(str(tmp_path / "t.csv"), columns, machine.sample_period_ns)
    machine.run(2_000_000_000)
    header, rows = read_csv(str(tmp_path / "t.csv"))
    at = {name: header.index(name) for name in header}
    assert len(rows) == 1000 and rows[1][0] == pytest.approx(0.002)

    # The axis under P control, sampled every 2 ms: the exact step of the first-order
    # lag with the command held (zero-order hold), the command computed by the scan
    # from the sample the step before; A/D and D/A quantisation within the tolerance.
    a = math.exp(-0.002 / TAU)
    vel, u = 0.0, KP * SETPOINT
    for row in rows[1:]:
        vel = a * vel + K * (1.0 - a) * u
        assert row[at["plant.axis.vel"]] == pytest.approx(vel, abs=0.01)
        u = KP * (SETPOINT - vel)
    assert rows[-1][at["plant.axis.vel"]] == pytest.approx(K * KP * SETPOINT / (1 + K * KP),
                                                           abs=0.01)

    # The tank, stepped every 100 ms: the pump on from the first scan (level < 1.8 m);
    # between its steps the trace holds the latest step's value.
    exact = solve_ivp(lambda t, h: [(Q_PUMP - K_OUT * math.sqrt(h[0])) / AREA], (0.0, 2.0),
                      [H0], t_eval=[0.1 * k for k in range(20)], rtol=1e-11, atol=1e-12)
    levels = [row[at["plant.tank.h"]] for row in rows]
    for k, expected in enumerate(exact.y[0]):
        assert levels[50 * k] == pytest.approx(expected, abs=1e-6)
        assert set(levels[50 * k:50 * k + 50]) == {levels[50 * k]}
    assert {row[at["plant.tank.pump"]] for row in rows[50:]} == {1.0}


def test_units_of_named_plants_reach_the_monitor_and_the_hmi_link():
    from st_runtime.hmi_link.exchange import hmi_variables
    from st_runtime.monitor import hmi_entries

    project, machine = machine_of()
    assert machine.signal_unit("plant.axis.vel") == "rad/s"
    assert machine.signal_unit("plant.tank.q_out") == "m3/s"
    assert machine.signal_unit("plant.vel") == "" and machine.signal_unit("plant.x.h") == ""
    shown = {name: unit for name, unit, _, _ in hmi_entries(machine, project.hmi_variables, {})}
    assert shown["plant.tank.h"] == "m" and shown["plant.axis.vel"] == "rad/s"
    served = {v.name: v.unit for v in hmi_variables(machine, project.hmi_variables, {}, [])}
    assert served["plant.tank.q_out"] == "m3/s"


def test_a_scenario_acts_on_each_plant_by_name():
    r = stplc("test", str(PROJECT))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "1 passed, 0 failed" in r.stdout


def test_a_scenarios_plant_parameters_are_given_by_plant(tmp_path):
    from st_runtime.scenario.file import ScenarioError, load_scenario

    project, _ = machine_of()
    path = tmp_path / "s.toml"
    path.write_text('[scenario]\nduration = "T#1s"\nplant_parameters = { tank = { q_pump = 0.02 } }\n'
                    '[[expect]]\nkind = "no_fault"\n')
    load_scenario(path).apply_to_project(project)
    assert project.plants["tank"]["parameters"] == {"q_pump": 0.02}
    path.write_text('[scenario]\nduration = "T#1s"\nplant_parameters = { q_pump = 0.02 }\n'
                    '[[expect]]\nkind = "no_fault"\n')
    with pytest.raises(ScenarioError, match="plants are named"):
        load_scenario(path).apply_to_project(project)


def test_runs_of_two_plants_are_deterministic(tmp_path):
    traces = []
    for n in range(2):
        trace = tmp_path / f"run{n}.csv"
        r = stplc("run", str(PROJECT), "--duration", "1s", "--trace", str(trace))
        assert r.returncode == 0, r.stderr
        traces.append(trace.read_bytes())
    assert traces[0] == traces[1] and traces[0].count(b"\n") == 501


def project_with(tmp_path, old: str, new: str):
    folder = tmp_path / "proj"
    shutil.copytree(PROJECT, folder)
    toml = folder / "stplc.toml"
    text = toml.read_text()
    assert old in text
    toml.write_text(text.replace(old, new, 1))
    return folder


@pytest.mark.parametrize("old, new, message", [
    ('signal = "axis.vel"', 'signal = "vel"',
     "[[analog_inputs]] #1: unknown signal 'vel' (signals: axis.pos, axis.u"),
    ('signal = "tank.h"', 'signal = "mixer.h"', "unknown signal 'mixer.h'"),
    ('signal = "axis.u"', 'signal = "axis.vel"', "'axis.vel' is not a plant input"),
    ('task = "Process"', 'task = "Slow"', "[plant.tank] task 'Slow' is not a cyclic task"),
    ('model = "equations"\ntask = "Motion"', 'task = "Motion"', "[plant.axis] model must name"),
    ("[plant.tank]\n", '[plant."my-tank"]\n', "[plant.my-tank]: a plant's name must be an "
     "identifier"),
    ("[plant.tank]\n", "[plant.tank]\nsubsteps = 0\n", "[plant.tank] substeps must be"),
    ('task = "Process"', 'task = "Process"\ninitial = { level = 1.0 }',
     "[plant.tank] initial: the plant has no state 'level'"),
    ('"plant.tank.h"', '"plant.h"', "[hmi] variables: the plant has "
     "no signal 'h' (signals: plant.axis.pos"),
])
def test_mistakes_in_named_plants_are_located(tmp_path, old, new, message):
    folder = project_with(tmp_path, old, new)
    r = stplc("run", str(folder), "--duration", "10ms")
    assert r.returncode == 1 and message in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


def test_a_scenario_naming_a_plant_the_project_lacks_is_located(tmp_path):
    from st_runtime.scenario import ScenarioError, run_scenario

    path = tmp_path / "s.toml"
    for action, message in [
            ('plant = { mixer.h = 1.0 }', "plant: 'mixer.h' names no plant"),
            ('plant = { tank.level = 1.0 }', "plant: the plant 'tank' has no state 'level'"),
            ('parameters = { axis.J = 1.0 }', "no tunable parameter 'J'"),
            ('channel = { "%IW2" = { delay = "T#2ms" } }',
             "delay 2ms is not a whole number of plant steps (100ms)")]:
        path.write_text(f'[scenario]\nduration = "T#1s"\n[[action]]\nat = "T#0s"\n{action}\n'
                        '[[expect]]\nkind = "no_fault"\n')
        with pytest.raises(ScenarioError, match=message.replace("(", r"\(").replace(")", r"\)")):
            run_scenario(path, project_dir=PROJECT)


def test_one_unnamed_plant_keeps_its_signal_names():
    project = load_project(ROOT / "tests" / "equations_plant" / "stplc.toml")
    assert list(project.plants) == [""] and not project.named_plants()
    program = load(project.sources, timing="virtual", profile=project.cpu,
                   libraries=project.libraries)
    machine = Machine(program, project.coupling(program))
    assert [name for name, _ in machine.columns()] == ["plant.h", "plant.pump"]
    with pytest.raises(ProjectError):
        load_project(PROJECT / "missing.toml")


def test_a_plants_ranges_reach_the_monitor_and_the_opcua_server():
    """The bounds a plant declares (`Plant.ranges`: an FMU's min and max) shown after
    the unit in the monitor, and as the EURange property of the OPC UA node."""
    import asyncio

    from asyncua import Client

    from st_runtime.hmi_link.exchange import Exchange, hmi_variables
    from st_runtime.hmi_link.opcua import OpcUaServer
    from st_runtime.monitor import hmi_entries

    project, machine = machine_of()
    machine.runner("tank").plant.ranges = {"h": (0.0, 2.0), "q_out": (0.0, None)}
    assert machine.signal_range("plant.tank.h") == (0.0, 2.0)
    assert machine.signal_range("plant.axis.vel") is None
    shown = {name: unit for name, unit, _, _ in hmi_entries(machine, project.hmi_variables, {})}
    assert shown["plant.tank.h"] == "m 0..2" and shown["plant.tank.q_out"] == "m3/s 0.."
    assert shown["plant.axis.vel"] == "rad/s"
    exchange = Exchange(hmi_variables(machine, project.hmi_variables, {}, []))
    exchange.attach(machine.program)
    server = OpcUaServer(exchange, port=0, name="cell")      # the port the OS chooses
    server.start()
    try:
        async def session() -> tuple:
            async with Client(server.endpoint) as client:
                level = client.get_node("ns=2;s=plant.tank.h")
                bounds = await (await level.get_child(["2:EURange"])).read_value()
                unit = await (await level.get_child(["2:EngineeringUnits"])).read_value()
                open_ended = await client.get_node("ns=2;s=plant.tank.q_out").get_children()
                return bounds, unit, len(open_ended)

        bounds, unit, children = asyncio.run(session())
    finally:
        server.stop()
    assert (bounds.Low, bounds.High) == (0.0, 2.0) and unit.DisplayName.Text == "m"
    assert children == 1          # q_out: its unit only, no EURange for a half-open range


def test_the_winder_as_a_named_plant_gets_its_speed_reference_by_name(tmp_path):
    """The winder project with its plant named `line`: the channels, the speed
    reference and the trace name `line.<signal>`; the run is the unnamed plant's."""
    import re

    folder = tmp_path / "named"
    shutil.copytree(ROOT / "programs" / "winder", folder)
    toml = folder / "stplc.toml"
    text = toml.read_text()
    text = text.replace("[plant]\n", "[plant.line]\n", 1)
    text = re.sub(r'^signal = "(\w+)"', r'signal = "line.\1"', text, flags=re.M)
    text = re.sub(r'"plant\.(\w+)"', r'"plant.line.\1"', text)
    toml.write_text(text)
    runs = {}
    for name, project in (("named", folder), ("unnamed", ROOT / "programs" / "winder")):
        trace = tmp_path / f"{name}.csv"
        r = stplc("run", str(project), "--duration", "5s", "--trace", str(trace))
        assert r.returncode == 0, r.stderr
        runs[name] = read_csv(str(trace))
    assert runs["named"][0] == [n.replace("plant.", "plant.line.") for n in runs["unnamed"][0]]
    # The same machine, the same trace, byte for byte (eng.%QW0 is NaN before the first
    # write, which == does not see as equal).
    assert (tmp_path / "named.csv").read_text().splitlines()[1:] == \
        (tmp_path / "unnamed.csv").read_text().splitlines()[1:]
