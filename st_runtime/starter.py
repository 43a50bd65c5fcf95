"""`stplc new NAME`: a starter project that checks, runs and passes as written.

The project is a tank whose level an ST program holds between two levels with a pump
(on/off control, the simplest a controls engineer reads at a glance): `level.st` with its
CONFIGURATION, `stplc.toml` with the plant, its channels, trace and HMI variables, a
scenario (`scenarios/fill.toml`), an ST unit test (`tests/test_level.st`) and a README.
The plant is written as equations (`--plant equations`, the default) or as a Python class
(`--plant python`, `tank.py`): the same model, dh/dt = (pump·q_pump − k·√h) / area, so
either gives the same trace.

`--plant fmu PATH` starts from the user's own FMU instead (copied into the project): the
project wires every output of the FMU to an input of the PLC (an A/D word scaled over the
output's min/max from the model description, a bit for a Boolean) and every input of the
FMU to an output (a D/A word, or a bit), and its program `Control` scales them into
engineering variables and holds each FMU input at its start value: the place for the
user's control logic. Its scenario runs the FMU and expects no fault and every output
with a declared range within it; its unit test checks the scaling functions.
"""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path
from typing import Any, Optional

PLANT_FORMS = ("equations", "python", "fmu")


class StarterError(Exception):
    """A project that cannot be written here (the folder exists, the name is not one)."""


LEVEL_ST = """\
(* Level control of a tank: the pump runs below lowLevel and stops above highLevel.
   The level transmitter gives 0..32767 for 0..2 m at %IW0; the pump is %QX0.0. *)
FUNCTION F_RawToLevel : REAL
VAR_INPUT
    raw : INT;
END_VAR
F_RawToLevel := INT_TO_REAL(raw) * 2.0 / 32767.0;
END_FUNCTION

PROGRAM Level
VAR
    levelRaw AT %IW0 : INT;
    pump AT %QX0.0 : BOOL;
    level : REAL;                   (* m *)
    lowLevel : REAL := 0.9;
    highLevel : REAL := 1.1;
END_VAR
level := F_RawToLevel(levelRaw);
IF level > highLevel THEN
    pump := FALSE;
ELSIF level < lowLevel THEN
    pump := TRUE;
END_IF
END_PROGRAM

CONFIGURATION Plantroom
    RESOURCE Cpu ON PLC
        TASK Fast (INTERVAL := T#100ms, PRIORITY := 0);
        PROGRAM Control WITH Fast : Level;
    END_RESOURCE
END_CONFIGURATION
"""

TEST_ST = """\
(* An ST unit test (`stplc test`): the transmitter's scaling at both ends and mid-range. *)
{attribute 'test'}
FUNCTION_BLOCK TestRawToLevel
ASSERT_NEAR(0.0, F_RawToLevel(0), 0.0001, 'zero counts is 0 m');
ASSERT_NEAR(2.0, F_RawToLevel(32767), 0.0001, 'full scale is 2 m');
ASSERT_NEAR(1.0, F_RawToLevel(16384), 0.001, 'half scale is 1 m');
END_FUNCTION_BLOCK
"""

# The plant, both ways: a tank of 1 m² drained through k·√h, filled at q_pump while the
# pump runs (with the pump always on it would settle at (q_pump / k)² = 4 m).
EQUATIONS_PLANT = '''\
[plant]
model = "equations"
task = "Fast"

[plant.equations]
name = "Tank"
states = { h = { initial = 0.5, unit = "m" } }
inputs = { pump = 0.0 }
parameters = { area = { value = 1.0, unit = "m2" }, k = 0.01, q_pump = 0.02 }
units = { q_out = "m3/s" }
text = """
q_out = k * sqrt(max(h, 0.0))          # the outlet
der(h) = (pump * q_pump - q_out) / area
"""
'''

PYTHON_PLANT = '''\
[plant]
model = "tank.py:Tank"
task = "Fast"
parameters = { area = 1.0, k = 0.01, q_pump = 0.02 }
'''

TANK_PY = '''\
"""The tank as a Python plant: dh/dt = (pump * q_pump - k * sqrt(h)) / area."""

import math

from plant.model import Plant


class Tank(Plant):
    """State h (m), input pump (0 or 1), outputs the level h and q_out (m3/s)."""

    states = ("h",)
    inputs = ("pump",)
    outputs = ("h", "q_out")
    units = {"h": "m", "q_out": "m3/s", "area": "m2"}
    tunable = ("area", "k", "q_pump")

    def __init__(self, area, k, q_pump, h0=0.5):
        self.area, self.k, self.q_pump, self.h0 = area, k, q_pump, h0

    def outflow(self, h):
        """What the outlet drains at level h (m3/s)."""
        return self.k * math.sqrt(max(h, 0.0))

    def initial_state(self):
        """The level at time zero."""
        return [float(self.h0)]

    def derivatives(self, t, x, u):
        """dh/dt: what the pump brings less what the outlet drains, over the area."""
        return [(u["pump"] * self.q_pump - self.outflow(x[0])) / self.area]

    def output(self, x, u):
        """The level and the outlet flow."""
        return {"h": x[0], "q_out": self.outflow(x[0])}
'''

PROJECT_TOML = """\
# {name}: a tank whose level the ST program Level holds between 0.9 and 1.1 m.
[project]
name = "{name}"
sources = ["level.st", "tests/test_level.st"]

{plant}
[[analog_inputs]]                      # the level transmitter
address = "%IW0"
signal = "h"
range = [0.0, 2.0]
raw = [0, 32767]

[[digital_outputs]]                    # the pump contactor
address = "%QX0.0"
signal = "pump"

[trace]
signals = ["plant.h", "plant.pump", "Control.level"]

[hmi]
variables = ["Control.level", "Control.pump", "Control.lowLevel", "Control.highLevel"]
units = {{ "Control.level" = "m", "Control.lowLevel" = "m", "Control.highLevel" = "m" }}
"""

SCENARIO_TOML = """\
# The tank fills from 0.5 m with the pump (about a minute), then the level stays between
# the switching levels 0.9 and 1.1 m (with room for the 100 ms task and the transmitter).
[scenario]
name = "fill"
duration = "T#300s"

[[expect]]
kind = "eventually"
signal = "Control.level"
low = 0.9
from = "T#0s"
to = "T#100s"

[[expect]]
kind = "within"
signal = "plant.h"
low = 0.85
high = 1.15
from = "T#100s"

[[expect]]
kind = "no_fault"
"""

README_MD = """\
# {name}

A starter stplc project: a tank whose level the ST program `Level` (`level.st`) holds
between 0.9 and 1.1 m, switching a pump; the plant is {plant_form}.

    stplc check .          # the ST, checked
    stplc run . --duration 300s --trace level.csv
    stplc test .           # the scenario (scenarios/fill.toml) and the unit test

Change the switching levels in `level.st`, the tank in `stplc.toml`{tank_py}, and see
what the scenario says.
"""


def write_starter(name: str, plant: str = "equations", fmu: Optional[str] = None) -> Path:
    """Write the starter project in a new folder `name`; its path. `plant` is the plant's
    form, `fmu` the FMU's path for the form "fmu". StarterError when the folder exists,
    the name is no project name, or the FMU cannot be a plant (the reason)."""
    if plant not in PLANT_FORMS:
        raise StarterError(f"--plant must be one of {', '.join(PLANT_FORMS)}, not {plant!r}")
    if plant == "fmu" and fmu is None:
        raise StarterError("--plant fmu needs the FMU's path: stplc new NAME --plant fmu PATH")
    if plant != "fmu" and fmu is not None:
        raise StarterError(f"a PATH follows only --plant fmu (not --plant {plant})")
    folder = Path(name)
    project = folder.name
    if not re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9_.-]*", project):
        raise StarterError(f"'{name}': a project's name is letters, digits, '_', '-' and '.'")
    if folder.exists():
        raise StarterError(f"'{name}' exists already: stplc new writes a new folder")
    if plant == "fmu":
        return _write(folder, fmu_starter(project, Path(fmu)), {Path(fmu).name: Path(fmu)})
    files = {
        "level.st": LEVEL_ST,
        "tests/test_level.st": TEST_ST,
        "scenarios/fill.toml": SCENARIO_TOML,
        "stplc.toml": PROJECT_TOML.format(
            name=project, plant=EQUATIONS_PLANT if plant == "equations" else PYTHON_PLANT),
        "README.md": README_MD.format(
            name=project, plant_form="written as equations in `stplc.toml`"
            if plant == "equations" else "the Python class `Tank` in `tank.py`",
            tank_py="" if plant == "equations" else " and `tank.py`"),
    }
    if plant == "python":
        files["tank.py"] = TANK_PY
    return _write(folder, files)


def _write(folder: Path, files: dict[str, str], copies: Optional[dict[str, Path]] = None
           ) -> Path:
    """Write the project's files (and copy `copies`: name in the project -> source)."""
    try:
        for relative, text in files.items():
            path = folder / relative
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
        for relative, source in (copies or {}).items():
            shutil.copyfile(source, folder / relative)
    except OSError as exc:
        raise StarterError(f"cannot write '{folder}': {exc.strerror or exc}") from None
    return folder


# --------------------------------------------------------------------------- from an FMU

MAX_SIGNALS = 32          # of each direction: the image's first 64 bytes of words
DEFAULT_RANGE = (0.0, 100.0)

FMU_ST = """\
(* {project}: the PLC side of the FMU {fmu} ({model}). Each FMU output reaches the PLC
   through an input (an A/D word scaled over the output's range, or a bit), each FMU
   input is driven by an output (a D/A word, or a bit). Control logic goes in Control:
   it holds each FMU input at its start value until you write your own. *)
FUNCTION F_Scale : REAL
VAR_INPUT
    raw : INT;              (* 0..32767 *)
    low : REAL;
    high : REAL;
END_VAR
F_Scale := low + INT_TO_REAL(raw) * (high - low) / 32767.0;
END_FUNCTION

FUNCTION F_Unscale : INT
VAR_INPUT
    value : REAL;
    low : REAL;
    high : REAL;
END_VAR
F_Unscale := REAL_TO_INT(LIMIT(0.0, (value - low) / (high - low), 1.0) * 32767.0);
END_FUNCTION

PROGRAM PlantInterface
VAR
{declarations}
END_VAR
{body}
END_PROGRAM

CONFIGURATION Machine
    RESOURCE Cpu ON PLC
        TASK Fast (INTERVAL := T#{period_ms}ms, PRIORITY := 0);
        PROGRAM Control WITH Fast : PlantInterface;
    END_RESOURCE
END_CONFIGURATION
"""

FMU_TEST_ST = """\
(* An ST unit test (`stplc test`): the scaling of the A/D and D/A words. *)
{attribute 'test'}
FUNCTION_BLOCK TestScaling
ASSERT_NEAR(-5.0, F_Scale(0, -5.0, 5.0), 0.0001, 'zero counts is the range low');
ASSERT_NEAR(5.0, F_Scale(32767, -5.0, 5.0), 0.0001, 'full scale is the range high');
ASSERT_EQUAL(16384, F_Unscale(0.0, -5.0, 5.0), 'mid-range is half scale');
ASSERT_EQUAL(32767, F_Unscale(9.0, -5.0, 5.0), 'above the range saturates');
END_FUNCTION_BLOCK
"""

FMU_README = """\
# {project}

A starter stplc project around the FMU `{fmu}` ({model}, FMI {version}, run as
{kind}). `stplc.toml` wires each FMU output to a PLC input and each FMU input to a PLC
output; `control.st` scales them (`Control.<signal>` in engineering units) and holds the
FMU's inputs at their start values: write your control logic there.

    stplc check .
    stplc run . --duration {duration}s --trace run.csv
    stplc test .           # the scenario (scenarios/run.toml) and the unit test

The ranges of the channels come from the FMU's min/max; a signal without them got
{default_low:g}..{default_high:g}: set its real range in `stplc.toml` and `control.st`.{omitted}
"""


def fmu_starter(project: str, fmu: Path) -> dict[str, str]:
    """The files of a starter project around the FMU at `fmu` (by name in the project);
    StarterError if it cannot be a plant."""
    from plant.fmu import FmuError, read_fmu

    try:
        info = read_fmu(fmu, fmu.name)
    except FmuError as exc:
        raise StarterError(str(exc)) from None
    kind = "cs" if "cs" in info.kinds else "me"
    outputs = info.of_causality("output")
    inputs = info.of_causality("input")
    if kind == "me":
        outputs = [*(s for s in info.states if s not in outputs), *outputs]
    if not outputs:
        raise StarterError(f"{fmu.name} has no outputs for the PLC to read")
    omitted = max(0, len(outputs) - MAX_SIGNALS) + max(0, len(inputs) - MAX_SIGNALS)
    outputs, inputs = outputs[:MAX_SIGNALS], inputs[:MAX_SIGNALS]
    names = _st_names([v.name for v in (*outputs, *inputs)])
    period_ms, duration = _timing(info)
    declarations, body, channels, expects = [], [], [], []
    for direction, variables in (("in", outputs), ("out", inputs)):
        words = bits = 0
        for variable in variables:
            st = names[variable.name]
            unit = f"  (* {variable.unit} *)" if variable.unit else ""
            if variable.type == "Boolean":
                address = f"%{'I' if direction == 'in' else 'Q'}X{64 + bits // 8}.{bits % 8}"
                bits += 1
                start = " := TRUE" if direction == "out" and variable.start in ("true", "1") \
                    else ""
                declarations.append(f"    {st} AT {address} : BOOL{start};")
                channels.append(_channel("digital_" + ("inputs" if direction == "in"
                                                       else "outputs"), address, variable))
                continue
            address = f"%{'I' if direction == 'in' else 'Q'}W{2 * words}"
            words += 1
            low, high = _range(variable)
            declarations.append(f"    {st}Raw AT {address} : INT;")
            start = f" := {_st_real(float(variable.start))}" \
                if direction == "out" and _is_number(variable.start) else ""
            declarations.append(f"    {st} : REAL{start};{unit}")
            if direction == "in":
                body.append(f"{st} := F_Scale({st}Raw, {_st_real(low)}, {_st_real(high)});")
            else:
                body.append(f"{st}Raw := F_Unscale({st}, {_st_real(low)}, {_st_real(high)});")
            table = "analog_inputs" if direction == "in" else "analog_outputs"
            channels.append(_channel(table, address, variable, (low, high)))
            if direction == "in" and variable.low is not None and variable.high is not None:
                expects.append(_within(variable))
    signals = [f"plant.{v.name}" for v in (*outputs, *inputs)]
    shown = [f"Control.{names[v.name]}" for v in (*outputs, *inputs)]
    units = {f"Control.{names[v.name]}": v.unit for v in (*outputs, *inputs) if v.unit}
    toml = (f"# {project}: the ST program Control around the FMU {fmu.name}.\n"
            f"[project]\nname = {_toml(project)}\n"
            'sources = ["control.st", "tests/test_scaling.st"]\n\n'
            f"[plant]\nmodel = {_toml(fmu.name)}     # its {KIND_NAMES[kind]}\n"
            'task = "Fast"\nsubsteps = "auto"\n\n' + "".join(channels) +
            f"[trace]\nsignals = [{', '.join(_toml(s) for s in signals)}]\n\n"
            f"[hmi]\nvariables = [{', '.join(_toml(s) for s in shown)}]\n"
            f"units = {{ {', '.join(f'{_toml(k)} = {_toml(v)}' for k, v in units.items())} }}\n")
    scenario = (f"# {fmu.name} runs for {duration} s with its inputs at their start values.\n"
                f'[scenario]\nname = "run"\nduration = "T#{duration}s"\n\n'
                + "".join(expects) + '[[expect]]\nkind = "no_fault"\n')
    note = f"\n\n{omitted} further signals of the FMU are not wired (at most {MAX_SIGNALS} " \
           "a direction)." if omitted else ""
    return {
        "control.st": FMU_ST.format(project=project, fmu=fmu.name, model=info.model_name,
                                    declarations="\n".join(declarations),
                                    body="\n".join(body) or "(* nothing to scale *)",
                                    period_ms=period_ms),
        "tests/test_scaling.st": FMU_TEST_ST,
        "scenarios/run.toml": scenario,
        "stplc.toml": toml,
        "README.md": FMU_README.format(project=project, fmu=fmu.name, model=info.model_name,
                                       version=f"{info.fmi_version}.0", kind=KIND_NAMES[kind],
                                       duration=duration, default_low=DEFAULT_RANGE[0],
                                       default_high=DEFAULT_RANGE[1], omitted=note),
    }


KIND_NAMES = {"cs": "co-simulation", "me": "model exchange"}


def _channel(table: str, address: str, variable: Any,
             scale: Optional[tuple[float, float]] = None) -> str:
    """A channel table of stplc.toml for an FMU variable."""
    text = f"{'[[' + table + ']]':<26} # {variable.name}" + \
        (f" ({variable.unit})" if variable.unit else "") + \
        f"\naddress = {_toml(address)}\nsignal = {_toml(variable.name)}\n"
    if scale is not None:
        text += f"range = [{scale[0]!r}, {scale[1]!r}]\nraw = [0, 32767]\n"
    return text + "\n"


def _within(variable: Any) -> str:
    """An expectation that an output stays within its declared range."""
    return (f'[[expect]]\nkind = "within"\nsignal = {_toml("plant." + variable.name)}\n'
            f"low = {variable.low!r}\nhigh = {variable.high!r}\n" 'from = "T#0s"\n\n')


def _range(variable: Any) -> tuple[float, float]:
    """The engineering range of a channel: the variable's min/max, else the default."""
    low = variable.low if variable.low is not None else DEFAULT_RANGE[0]
    high = variable.high if variable.high is not None else max(DEFAULT_RANGE[1], low + 1.0)
    return (low, high) if high > low else (low, low + 1.0)


def _timing(info: Any) -> tuple[int, int]:
    """The plant task's period (ms: the FMU's default step, its fixed internal step, or
    10 ms) and the scenario's duration (s: its default stop time up to a minute, or 10)."""
    experiment = info.description.defaultExperiment
    fixed = getattr(info.description.coSimulation, "fixedInternalStepSize", None)
    step = next((float(v) for v in (experiment and experiment.stepSize, fixed)
                 if _is_number(v)), 0.01)
    stop = float(experiment.stopTime) if experiment and _is_number(experiment.stopTime) \
        else 10.0
    return max(1, round(step * 1000)), max(1, min(60, round(stop)))


def _st_names(names: list[str]) -> dict[str, str]:
    """An ST identifier for each FMU variable name, none twice, none an ST keyword."""
    from .frontend.parser import parse_text

    out: dict[str, str] = {}
    taken: set[str] = set()
    for name in names:
        st = re.sub(r"_+", "_", re.sub(r"\W", "_", name)).strip("_") or "signal"
        if st[0].isdigit():
            st = "s" + st
        unit, errors = parse_text(f"PROGRAM P VAR {st} : REAL; END_VAR END_PROGRAM")
        if unit is None or errors:
            st += "Value"
        candidate, n = st, 2
        while candidate.upper() in taken:
            candidate, n = f"{st}{n}", n + 1
        taken.add(candidate.upper())
        out[name] = candidate
    return out


def _st_real(value: float) -> str:
    """A REAL literal of ST."""
    text = repr(float(value))
    return text if ("." in text or "e" in text) else text + ".0"


def _toml(value: str) -> str:
    """A TOML basic string."""
    return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _is_number(text: Any) -> bool:
    try:
        return text is not None and math.isfinite(float(text))
    except (TypeError, ValueError):
        return False
