"""Plants a project brings as Python classes (`[plant] model = "tank.py:Tank"` or
`"package.module:Class"`): tests/python_plant is a gravity-drained tank under on/off
level control. Numeric oracles: the analytic steady state h = (q_pump / k)² and one RK4
step computed by hand; besides, every mistake's message, determinism, a scenario with
`plant` and `parameters` actions, and the plant's units on the HMI and the monitor."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys

import pytest

from st_runtime.hmi_link.exchange import hmi_variables
from st_runtime.machine import Machine
from st_runtime.monitor import hmi_entries
from st_runtime.project import ProjectError, load_project
from st_runtime.runtime.program import load
from st_runtime.trace import read_csv

from conftest import ROOT

TANK = ROOT / "tests" / "python_plant"


def stplc(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


def machine_of(project_dir):
    """The project's machine, built in this process (as `stplc run` builds it)."""
    project = load_project(project_dir / "stplc.toml")
    program = load(project.sources, timing="virtual", profile=project.cpu,
                   libraries=project.libraries)
    coupling = project.coupling(program)
    return project, Machine(program, coupling)


@pytest.fixture
def tank_copy(tmp_path):
    """A copy of tests/python_plant to edit."""
    target = tmp_path / "tank"
    shutil.copytree(TANK, target, ignore=shutil.ignore_patterns("__pycache__"))
    return target


def edit(path, old, new):
    text = path.read_text()
    assert old in text, (old, path)
    path.write_text(text.replace(old, new, 1))


def test_the_tank_steps_as_rk4_by_hand_and_settles_at_the_analytic_level(tmp_path):
    trace = tmp_path / "tank.csv"
    r = stplc("run", str(TANK), "--duration", "100s", "--trace", str(trace))
    assert r.returncode == 0, r.stderr
    header, rows = read_csv(str(trace))
    assert header == ["time", "plant.h", "plant.pump", "plant.q_out", "Control.level", "%IW0"]
    col = {name: i for i, name in enumerate(header)}
    # The program switches the pump on in its first scan; the plant sees it from the first
    # step on: one RK4 step of dt = 0.1 s from h = 0.5 m with q_in = 0.01 m3/s.
    area, k, q, dt, h = 0.02, 0.01, 0.01, 0.1, 0.5

    def f(level):
        return (q - k * math.sqrt(level)) / area

    k1 = f(h)
    k2 = f(h + dt / 2 * k1)
    k3 = f(h + dt / 2 * k2)
    k4 = f(h + dt * k3)
    by_hand = h + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    assert rows[1][col["time"]] == 0.1 and rows[1][col["plant.pump"]] == 1.0
    assert rows[1][col["plant.h"]] == pytest.approx(by_hand, rel=1e-14)
    assert by_hand == pytest.approx(0.5143900086, abs=1e-10)
    # The steady state: inflow = outflow, h = (q / k)**2 = 1 m (25 time constants in).
    last = rows[-1]
    assert last[col["plant.h"]] == pytest.approx((q / k) ** 2, abs=1e-9)
    assert last[col["plant.q_out"]] == pytest.approx(k * math.sqrt(last[col["plant.h"]]))
    assert last[col["Control.level"]] == pytest.approx(1.0, abs=1e-4)   # through the A/D


def test_two_runs_give_byte_identical_traces(tmp_path):
    traces = []
    for name in ("one.csv", "two.csv"):
        r = stplc("run", str(TANK), "--duration", "20s", "--trace", str(tmp_path / name))
        assert r.returncode == 0, r.stderr
        traces.append((tmp_path / name).read_bytes())
    assert traces[0] == traces[1] and len(traces[0]) > 1000


def test_the_scenario_with_plant_and_parameters_actions_passes():
    r = stplc("test", str(TANK))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "PASS" in r.stdout and "1 passed, 0 failed" in r.stdout


def test_a_scenario_names_the_python_plants_parameters(tank_copy):
    scenario = tank_copy / "scenarios" / "overfill.toml"
    edit(scenario, "parameters = { k = 0.008 }", "parameters = { area = 1.0 }")
    r = stplc("test", str(tank_copy))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "parameters: the plant has no tunable parameter 'area' (tunable: k, q_pump)" \
        in r.stdout + r.stderr
    edit(scenario, "parameters = { area = 1.0 }", "parameters = { k = 0.008 }")
    edit(scenario, 'duration = "T#120s"', 'duration = "T#120s"\nplant_parameters = { kk = 1 }')
    r = stplc("test", str(tank_copy))
    assert "[scenario] plant_parameters: Tank (tank.py) has no parameter 'kk'" \
        in r.stdout + r.stderr, r.stdout + r.stderr


def test_the_plants_units_reach_the_hmi_and_the_monitor():
    project, machine = machine_of(TANK)
    assert machine.signal_unit("plant.q_out") == "m3/s" and machine.signal_unit("%IW0") == ""
    units = {name: unit for name, unit, _, _ in
             hmi_entries(machine, project.hmi_variables, project.hmi_units)}
    assert units == {"plant.h": "m", "plant.q_out": "m3/s", "Control.level": "m"}
    variables = hmi_variables(machine, project.hmi_variables, project.hmi_units, [])
    assert [v.unit for v in variables] == ["m", "m3/s", "m"]


def test_an_installed_module_is_a_plant_model(tank_copy, tmp_path, monkeypatch):
    package = tmp_path / "site" / "tank_plants"
    package.mkdir(parents=True)
    (package / "__init__.py").write_text("")
    shutil.copy(tank_copy / "tank.py", package / "vessel.py")
    monkeypatch.syspath_prepend(str(tmp_path / "site"))
    edit(tank_copy / "stplc.toml", 'model = "tank.py:Tank"', 'model = "tank_plants.vessel:Tank"')
    _, machine = machine_of(tank_copy)
    assert type(machine.coupling.plant).__module__ == "tank_plants.vessel"
    machine.advance(1_000_000_000)
    assert 0.5 < machine.integrator.x[0] < 1.0


def test_the_step_check_uses_the_plants_operating_points(tank_copy):
    # At 5 s a step is stable at the initial 0.5 m (|λ|·dt = 1.8) but not at the 10 cm
    # operating point the class declares (|λ|·dt = 4.0).
    edit(tank_copy / "level.st", "INTERVAL := T#100ms", "INTERVAL := T#5s")
    _, machine = machine_of(tank_copy)
    assert any("[plant] substeps = 1 is too few" in w for w in machine.coupling.warnings)


@pytest.mark.parametrize("file, old, new, message", [
    ("stplc.toml", '"tank.py:Tank"', '"tanks.py:Tank"', "[plant] model 'tanks.py:Tank': no file 'tanks.py'"),
    ("stplc.toml", '"tank.py:Tank"', '"tank.py"', "[plant] model 'tank.py' is not a plant model"),
    ("stplc.toml", '"tank.py:Tank"', '"tank.py:Tonk"', "tank.py has no class 'Tonk' (plant classes there: Tank)"),
    ("stplc.toml", '"tank.py:Tank"', '"tank.py:NotAPlant"', "'NotAPlant' in tank.py is not a subclass of plant.Plant"),
    ("stplc.toml", '"tank.py:Tank"', '"no_such_package.tank:Tank"', "cannot import 'no_such_package.tank'"),
    ("stplc.toml", "{ q_pump = 0.01 }", "{ q_pmp = 0.01 }", "[plant] parameters: Tank (tank.py) has no parameter 'q_pmp' (parameters: area, h0, k, q_pump)"),
    ("stplc.toml", "{ q_pump = 0.01 }", "{ q_pump = 0.01, area = -1.0 }", "[plant] parameters: Tank (tank.py) rejected the parameters"),
    ("stplc.toml", "{ q_pump = 0.01 }", "{ q_pump = 0.01, area = -1.0 }", "ValueError: area must be positive, not -1.0 (tank.py:26)"),
    ("stplc.toml", '"tank_params.toml"', '"tank.toml"', "[plant] params: no file 'tank.toml'"),
    ("tank_params.toml", "k = 0.01 ", "kk = 0.01 ", "tank_params.toml: Tank (tank.py) has no parameter 'kk'"),
    ("tank_params.toml", "k = 0.01 ", "# k = 0.01 ", "Tank (tank.py) needs the parameter 'k'"),
    ("tank_params.toml", "area = 0.02", "area = 0.02,", "tank_params.toml:2:12: invalid TOML"),
    ("tank.py", "import math", "import math +", "tank.py failed to load: SyntaxError: invalid syntax (tank.py:9)"),
    ("tank.py", "import math", "import maths", "tank.py failed to load: ModuleNotFoundError: No module named 'maths' (tank.py:9)"),
])
def test_mistakes_name_the_file_and_the_parameter(tank_copy, file, old, new, message):
    edit(tank_copy / file, old, new)
    with pytest.raises(ProjectError) as caught:
        machine_of(tank_copy)
    text = str(caught.value)
    assert text.startswith(f"{tank_copy / 'stplc.toml'}: error: ") and message in text, text


def test_a_mistake_ends_the_run_with_its_message_and_no_traceback(tank_copy):
    edit(tank_copy / "stplc.toml", "{ q_pump = 0.01 }", "{ q_pump = 0.01, area = 0 }")
    r = stplc("run", str(tank_copy), "--duration", "1s")
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "rejected the parameters (area = 0, k = 0.01, q_pump = 0.01)" in r.stderr, r.stderr


def test_a_plant_that_fails_while_running_is_a_located_fault(tank_copy):
    # The level passes 0.7 m after half a second: sqrt of a negative number.
    edit(tank_copy / "tank.py", "math.sqrt(max(x[0], 0.0))) / self.area]",
         "math.sqrt(0.7 - x[0])) / self.area]")
    edit(tank_copy / "tank.py", 'return [({"h": 0.1}, {"pump": 1.0})]', "return []")
    r = stplc("run", str(tank_copy), "--duration", "10s")
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert "tank.py:35:1: fault: the plant Tank failed in the step from t = 0.5 s: " \
           "ValueError: math domain error" in r.stderr, r.stderr
    # At start-up, in the step-size check: a located project error.
    edit(tank_copy / "tank.py", "math.sqrt(0.7 - x[0])", "math.sqrt(0.4 - x[0])")
    r = stplc("run", str(tank_copy), "--duration", "10s")
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr
    assert "[plant] model: the step-size check at the initial state and operating points " \
           "failed: ValueError: math domain error (tank.py:35)" in r.stderr, r.stderr
