"""Plants from FMUs (`[plant] model = "tank.fmu"`, plant/fmu.py, through fmpy): a real FMU,
the tank of tests/equations_plant compiled from C (tests/fmu/) for FMI 2.0 and 3.0, model
exchange and co-simulation, run under the level control of tests/equations_plant.

The oracle is the same model written independently as equations: model exchange, stepped
by stplc's RK4, gives the equations plant's trace to 1e-9 (the arithmetic is the same
IEEE operations, so in fact to the last bit); co-simulation, the FMU's own RK4 at 1 ms,
gives the equations plant's trace at 100 sub-steps of 1 ms (the same method and steps:
only the order of rounding differs, C against Python). Besides: determinism, units and
ranges, the directional derivatives in the step check, scenarios' `parameters` and
`plant` actions, every mistake's message, and instances that do not share state."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest

from plant.fmu import FmuCoSimulation, FmuError, FmuModelExchange, load_fmu
from plant.integrators import jacobian
from st_runtime.cli import main
from st_runtime.hmi_link.exchange import hmi_variables
from st_runtime.machine import Machine
from st_runtime.monitor import hmi_entries
from st_runtime.project import ProjectError, load_project
from st_runtime.runtime.program import load
from st_runtime.trace import read_csv

from conftest import fmu_builder

ROOT = Path(__file__).resolve().parents[1]
EQUATIONS = ROOT / "tests" / "equations_plant"


BUILD = fmu_builder()


@pytest.fixture(scope="module")
def fmus(tmp_path_factory) -> dict[str, Path]:
    """The tank FMUs, built once: FMI 2.0 and 3.0 with both kinds, and the variants of
    the error tests."""
    if BUILD.find_compiler() is None:
        pytest.skip("no C compiler (cc, gcc or $CC) to build the test FMU")
    folder = tmp_path_factory.mktemp("fmus")
    build = folder / "build"
    made = {"fmi2": BUILD.build_fmu(folder / "fmi2" / "tank.fmu", 2, build_folder=build),
            "fmi3": BUILD.build_fmu(folder / "fmi3" / "tank.fmu", 3, build_folder=build),
            "fd": BUILD.build_fmu(folder / "fd" / "tank.fmu", 2, ("me",),
                                  directional_derivatives=False, build_folder=build),
            "cs_only": BUILD.build_fmu(folder / "cs" / "tank.fmu", 3, ("cs",),
                                       build_folder=build),
            "windows": BUILD.build_fmu(folder / "win" / "tank.fmu", 2, platform="win64",
                                       build_folder=build),
            "fmi1": BUILD.fmi1_fmu(folder / "fmi1.fmu")}
    made["truncated"] = BUILD.truncated_fmu(folder / "truncated.fmu", made["fmi2"])
    made["corrupted"] = BUILD.corrupted_fmu(folder / "corrupted.fmu", made["fmi2"])
    (folder / "text.fmu").write_text("not an archive\n")
    made["text"] = folder / "text.fmu"
    return made


PROJECT = """\
[project]
name = "tank"
sources = ["level.st"]

{plant}

[[analog_inputs]]
address = "%IW0"
signal = "h"
range = [0.0, 2.0]
raw = [0, 32767]

[[digital_outputs]]
address = "%QX0.0"
signal = "pump"

[trace]
signals = ["plant.h", "plant.pump", "plant.q_out", "plant.high", "Control.level", "%IW0"]

[hmi]
variables = ["plant.h", "plant.q_out", "Control.level"]
"""

# The tank as equations, written from the model's definition (tests/fmu/tank_model.h's
# comment) with the FMU's start values: the independent oracle.
EQUATIONS_PLANT = '''\
[plant]
model = "equations"
task = "Fast"
substeps = {substeps}
parameters = {parameters}

[plant.equations]
name = "Tank"
states = {{ h = 0.5 }}
inputs = {{ pump = 0.0 }}
parameters = {{ area = 1.0, k = 0.01, q_pump = 0.02, h_high = 1.8 }}
text = """
q_in = pump * q_pump
q_out = k * sqrt(max(h, 0.0))
der(h) = (q_in - q_out) / area
high = h > h_high
"""
'''

# The level cycles between the program's 1.4 and 1.5 m (the pump could hold 4 m), and the
# alarm `high` at 1.45 m toggles twice a cycle: an event of the FMU each time.
CYCLING = {"area": 0.02, "h_high": 1.45}
# tests/equations_plant's tank, which its scenario overfill.toml expects.
OVERFILL = {"area": 0.02, "q_pump": 0.01}


def inline(values: dict) -> str:
    return "{ " + ", ".join(f"{k} = {v!r}" for k, v in values.items()) + " }"


def project(folder: Path, fmu: Path | None = None, kind: str = "", parameters=None,
            substeps: int = 1, extra: str = "") -> Path:
    """A project at `folder`: tests/equations_plant's program and scenario with the FMU
    `fmu` (model "tank.fmu" + `kind`) or, without one, the equations plant."""
    folder.mkdir(parents=True)
    shutil.copy(EQUATIONS / "level.st", folder / "level.st")
    shutil.copytree(EQUATIONS / "scenarios", folder / "scenarios")
    values = inline(parameters or {})
    if fmu is None:
        plant = EQUATIONS_PLANT.format(substeps=substeps, parameters=values)
    else:
        shutil.copy(fmu, folder / "tank.fmu")
        plant = f'[plant]\nmodel = "tank.fmu{kind}"\ntask = "Fast"\nparameters = {values}\n'
    (folder / "stplc.toml").write_text(PROJECT.format(plant=plant + extra))
    return folder


def trace_of(folder: Path, capsys, duration: str = "60s") -> tuple[list[str], list[list]]:
    trace = folder.parent / f"{folder.name}.csv"
    assert main(["run", str(folder), "--duration", duration, "--trace", str(trace)]) == 0, \
        capsys.readouterr().err
    capsys.readouterr()
    return read_csv(str(trace))


def assert_traces_match(got, expected, tolerance: float) -> None:
    (header, rows), (expected_header, expected_rows) = got, expected
    assert header == expected_header and len(rows) == len(expected_rows) == 600
    for row, reference in zip(rows, expected_rows):
        for name, a, b in zip(header, row, reference):
            assert a == pytest.approx(b, rel=0, abs=tolerance), (name, row[0], a, b)
    high = header.index("plant.high")
    toggles = sum(a[high] != b[high] for a, b in zip(rows, rows[1:]))
    assert toggles > 50     # the alarm's events happened, and at the same steps


def machine_of(folder: Path) -> tuple:
    """The project's machine, built in this process as `stplc run` builds it."""
    loaded = load_project(folder / "stplc.toml")
    program = load(loaded.sources, timing="virtual", profile=loaded.cpu,
                   libraries=loaded.libraries)
    return loaded, Machine(program, loaded.coupling(program))


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_model_exchange_traces_as_the_equations_plant(fmus, version, tmp_path, capsys):
    expected = trace_of(project(tmp_path / "eq", parameters=CYCLING), capsys)
    got = trace_of(project(tmp_path / "fmu", fmus[version], ":me", CYCLING), capsys)
    assert_traces_match(got, expected, 1e-9)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_co_simulation_traces_as_the_equations_plant_at_its_inner_step(fmus, version,
                                                                     tmp_path, capsys):
    # The FMU's RK4 takes 1 ms steps inside the 100 ms task period: the equations plant
    # with 100 sub-steps does the same arithmetic in another order of rounding.
    expected = trace_of(project(tmp_path / "eq", parameters=CYCLING, substeps=100), capsys)
    got = trace_of(project(tmp_path / "fmu", fmus[version], ":cs", CYCLING), capsys)
    assert_traces_match(got, expected, 1e-9)


def test_two_runs_give_byte_identical_traces(fmus, tmp_path, capsys):
    for kind in (":me", ":cs"):
        traces = []
        for name in ("one", "two"):
            folder = project(tmp_path / f"{name}{kind[1:]}", fmus["fmi3"], kind, CYCLING)
            trace = tmp_path / f"{name}{kind[1:]}.csv"
            assert main(["run", str(folder), "--duration", "20s", "--trace", str(trace)]) == 0
            traces.append(trace.read_bytes())
        capsys.readouterr()
        assert traces[0] == traces[1] and len(traces[0]) > 5000


def test_the_default_kind_is_co_simulation_when_the_fmu_has_it(fmus, tmp_path):
    _, machine = machine_of(project(tmp_path / "both", fmus["fmi2"]))
    assert isinstance(machine.coupling.plant, FmuCoSimulation)
    _, machine = machine_of(project(tmp_path / "me_only", fmus["fd"]))
    assert isinstance(machine.coupling.plant, FmuModelExchange)


def test_units_and_ranges_come_from_the_model_description(fmus, tmp_path):
    loaded, machine = machine_of(project(tmp_path / "tank", fmus["fmi3"], ":me"))
    plant = machine.coupling.plant
    assert (plant.states, plant.inputs, plant.outputs) == \
        (("h",), ("pump",), ("h", "q_out", "q_in", "high"))
    assert plant.tunable_parameters() == ("k", "q_pump", "h_high")
    assert machine.signal_unit("plant.h") == "m" and machine.signal_unit("plant.q_out") == "m3/s"
    assert plant.ranges["h"] == (0.0, 2.0) and plant.ranges["pump"] == (0.0, 1.0)
    assert plant.ranges["k"] == (0.0, None) and "high" not in plant.ranges
    variables = hmi_variables(machine, loaded.hmi_variables, loaded.hmi_units, [])
    assert [v.unit for v in variables] == ["m", "m3/s", ""]
    assert [v.range for v in variables] == [(0.0, 2.0), None, None]     # OPC UA's EURange
    shown = {name: unit for name, unit, _, _ in
             hmi_entries(machine, loaded.hmi_variables, loaded.hmi_units)}
    assert shown == {"plant.h": "m 0..2", "plant.q_out": "m3/s", "Control.level": ""}


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_the_step_check_uses_the_directional_derivatives(fmus, version):
    # der(h) = (pump·q_pump − k·√h)/area, so ∂der(h)/∂h = −k / (2·area·√h).
    plant = load_fmu(fmus[version], "me", {"area": 0.02})
    exact = -0.01 / (2 * 0.02 * math.sqrt(0.7))
    given = plant.jacobian(0.0, [0.7], {"pump": 1.0})
    assert given[0][0] == pytest.approx(exact, rel=1e-15)
    assert jacobian(plant, [0.7], {"pump": 1.0})[0, 0] == given[0][0]
    plant.close()
    # Without directional derivatives: central differences, good to about 1e-9.
    plant = load_fmu(fmus["fd"], "me", {"area": 0.02})
    assert plant.jacobian(0.0, [0.7], {"pump": 1.0}) is None
    estimate = jacobian(plant, [0.7], {"pump": 1.0})[0, 0]
    assert estimate == pytest.approx(exact, rel=1e-8) and estimate != exact
    plant.close()


def test_auto_substeps_follow_the_fastest_mode(fmus, tmp_path):
    # area 1e-4 m²: |λ| = k / (2·area·√0.5) = 70.7 1/s, |λ|·dt = 7.07 at 100 ms, so
    # RK4's margin of 2 needs ceil(7.07 / 2) = 4 sub-steps.
    folder = project(tmp_path / "fast", fmus["fmi2"], ":me", {"area": 1e-4},
                     extra='substeps = "auto"\n')
    _, machine = machine_of(folder)
    assert machine.coupling.substeps == 4
    folder = project(tmp_path / "cs", fmus["fmi2"], ":cs", {"area": 1e-4},
                     extra='substeps = "auto"\n')
    _, machine = machine_of(folder)
    assert machine.coupling.substeps == 1     # its own solver chooses its steps


def test_the_overfill_scenario_passes_with_model_exchange(fmus, tmp_path, capsys):
    # tests/equations_plant's scenario: a plant action (h = 1.8 m) and a parameters
    # action (k = 0.008), its expectations from the equations tank's analytic levels.
    folder = project(tmp_path / "tank", fmus["fmi3"], ":me", OVERFILL)
    assert main(["test", str(folder)]) == 0
    assert "1 passed, 0 failed" in capsys.readouterr().out


def test_co_simulation_takes_parameters_but_not_states(fmus, tmp_path, capsys):
    folder = project(tmp_path / "tank", fmus["fmi2"], ":cs", OVERFILL)
    # Refused when the scenario is bound, before anything runs.
    assert main(["test", str(folder)]) == 1
    captured = capsys.readouterr()
    out = captured.out + captured.err
    assert "plant: h: tank.fmu steps itself (a co-simulation FMU) and its states, the " \
        "FMU's outputs, cannot be set; run it as model exchange (\"tank.fmu:me\")" in out
    # Without the plant action: h settles at (q_pump / k)² = 1 m, then with k = 0.0125
    # (a wider outlet) at 0.64 m, the pump running all the time below the band.
    (folder / "scenarios" / "overfill.toml").write_text(CS_SCENARIO)
    assert main(["test", str(folder)]) == 0, capsys.readouterr().out
    assert "1 passed" in capsys.readouterr().out


CS_SCENARIO = """\
[scenario]
name = "wider_outlet"
duration = "T#60s"

[[action]]
at = "T#30s"
parameters = { k = 0.0125 }

[[expect]]
kind = "settles"
signal = "plant.h"
low = 0.999
high = 1.001
after = "T#0s"
within = "T#29s"
to = "T#29s"

[[expect]]
kind = "settles"
signal = "plant.h"
low = 0.639
high = 0.641
after = "T#30s"
within = "T#29s"
"""


@pytest.mark.parametrize("action, message", [
    ("{ area = 1.0 }", "parameters: the plant has no tunable parameter 'area' "
                       "(tunable: k, q_pump, h_high)"),
    ("{ k = -0.5 }", "parameters: tank.fmu: k = -0.5 is below its minimum 0"),
])
def test_a_scenario_names_the_fmus_tunable_parameters(fmus, tmp_path, capsys, action, message):
    folder = project(tmp_path / "tank", fmus["fmi2"], ":me", OVERFILL)
    scenario = folder / "scenarios" / "overfill.toml"
    scenario.write_text(scenario.read_text().replace("{ k = 0.008 }", action))
    assert main(["test", str(folder)]) == 1
    captured = capsys.readouterr()
    assert message in captured.out + captured.err


@pytest.mark.parametrize("fmu, model, parameters, message", [
    ("fmi2", "nope.fmu", {}, "[plant] model 'nope.fmu': no file 'nope.fmu' in"),
    ("fmi2", "tank.fmu:xx", {}, "':xx' is no kind of FMU"),
    ("text", "tank.fmu", {}, "tank.fmu is not an FMU: it is not a zip archive"),
    ("truncated", "tank.fmu", {}, "tank.fmu is a broken archive: a zip without its central"),
    ("corrupted", "tank.fmu", {}, "tank.fmu is a broken archive: 'binaries/linux64/tank.so' "
                                  "fails its checksum"),
    ("windows", "tank.fmu", {}, "tank.fmu has no binary for this platform, linux64 "
                                "(binaries/linux64/tank.so): it has binaries for win64"),
    ("fmi1", "tank.fmu", {}, "tank.fmu is an FMI 1.0 FMU: stplc runs FMI 2.0 and 3.0 FMUs"),
    ("cs_only", "tank.fmu:me", {}, "[plant] model 'tank.fmu:me': tank.fmu offers no model "
                                   "exchange (it offers co-simulation)"),
    ("fmi3", "tank.fmu", {"hmax": 1.0}, "[plant] parameters: tank.fmu has no parameter "
                                        "'hmax' (parameters: area, k, q_pump, h0, h_high, "
                                        "h_max)"),
    ("fmi3", "tank.fmu", {"h": 1.0}, "[plant] parameters: 'h' is an output of tank.fmu, "
                                     "not a parameter"),
    ("fmi3", "tank.fmu", {"area": 0.0}, "[plant] parameters: tank.fmu: area = 0.0 is below "
                                        "its minimum 1e-06"),
    ("fmi3", "tank.fmu", {"k": "big"}, "the parameter 'k' takes a number, not 'big'"),
])
def test_mistakes_name_the_file_and_the_variable(fmus, tmp_path, fmu, model, parameters,
                                                 message):
    folder = project(tmp_path / "tank", fmus[fmu], parameters=parameters)
    toml = folder / "stplc.toml"
    toml.write_text(toml.read_text().replace('"tank.fmu"', f'"{model}"'))
    with pytest.raises(ProjectError) as caught:
        machine_of(folder)
    text = str(caught.value)
    assert text.startswith(f"{toml}: error: ") and message in text, text


def test_a_channel_on_a_signal_the_fmu_lacks_is_named(fmus, tmp_path):
    folder = project(tmp_path / "tank", fmus["fmi2"], ":me")
    toml = folder / "stplc.toml"
    toml.write_text(toml.read_text().replace('signal = "h"', 'signal = "level"'))
    with pytest.raises(ProjectError, match=r"unknown signal 'level' \(signals: h, high, pump, "
                                           r"q_in, q_out\)"):
        machine_of(folder)


@pytest.mark.parametrize("kind, call", [(":me", "fmi2GetDerivatives"), (":cs", "fmi2DoStep")])
def test_an_fmi_error_while_stepping_is_a_fault_naming_the_fmu(fmus, tmp_path, capsys,
                                                               kind, call):
    # h_max = 0.8 m: the level passes it after about 3.3 s; the model reports an error.
    folder = project(tmp_path / "tank", fmus["fmi2"], kind, {**OVERFILL, "h_max": 0.8})
    assert main(["run", str(folder), "--duration", "10s"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and "tank.fmu:1:1: fault: the plant tank.fmu failed" in err, err
    assert f"tank.fmu ({'model exchange' if kind == ':me' else 'co-simulation'}, FMI 2.0) " \
           f"at t = 3.3" in err and f"{call} failed with status 3 (error)" in err, err
    assert "the FMU logged: [error] the tank overflows: h = 0.80" in err, err


def test_two_plants_of_one_fmu_share_nothing(fmus):
    one = load_fmu(fmus["fmi2"], "cs")
    two = load_fmu(fmus["fmi2"], "cs")
    assert one._instance.folder != two._instance.folder
    x = one.initial_state()
    for i in range(10):
        x = one.advance(0.1 * i, 0.1, x, {"pump": 1.0})
    # 1 s of a full pump into 1 m²: +(0.02 − 0.01·√0.5) m, about 13 mm; the other stays.
    assert 0.512 < x[0] < 0.513 and two.initial_state()[0] == 0.5
    assert two.advance(0.0, 0.1, two.initial_state(), {"pump": 0.0})[0] < 0.5
    folder = Path(one._instance.folder)
    one.close()
    one.close()
    assert not folder.exists()
    with pytest.raises(FmuError, match="the plant is closed"):
        one.advance(1.0, 0.1, x, {"pump": 1.0})
    two.close()
