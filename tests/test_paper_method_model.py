"""The paper's own method in ST (programs/winder/paper_method/winder_model.st) against the
Python plant: FB_WinderModel against plant/winder.py's Winder stepped by
plant/integrators.py's RK4, and FB_SCurve against plant/scurve.py's SCurve.

Numeric oracles, all at dt = 10 ms, the paper's interrupt period:
- open loop (E/P voltage steps, an S-curve up to 25 m/s), 100 s: with its REAL states the
  ST model tracks the double-precision plant to 0.34 N of tension (1.5e-4 of the 2303 N
  peak, 4.5e-4 of the 750-760 N at 25 m/s; it stays at 0.2-0.37 N over 400 s, no drift);
  asserted: 1 N over the run, 0.5 N at 25 m/s;
- the same ST with LREAL states agrees with the plant to the last bit (asserted to 1e-12
  relative): the ST equations are the plant's, operation for operation, and the REAL
  deviation above is rounding alone;
- from plant.winder.steady_state at 25 m/s / 800 N the ST model stays within 0.04 N
  (asserted 0.1 N) for 60 s;
- FB_SCurve reproduces SCurve bit for bit (max |Δv| = 0, asserted 1e-9 m/s) through a
  command sequence covering a run, round-outs, a normal stop, an emergency stop and the
  latch release rule; its mode and latch agree at every step.
"""

from __future__ import annotations

import re
import shutil

import numpy as np
import pytest

from plant.integrators import Integrator
from plant.scurve import Mode, SCurve, SCurveLimits
from plant.winder import PAPER_NUMBERS, Winder, load_params, steady_state
from st_runtime.runtime.program import load

from conftest import ROOT

MODEL_ST = ROOT / "programs" / "winder" / "paper_method" / "winder_model.st"
DT = 0.01            # s, the timed interrupt
STATES = Winder.states

MODEL_HARNESS = """
PROGRAM ModelHarness
VAR
    model    : FB_WinderModel;
    V        : REAL;
    v2ref    : REAL;
    dt       : REAL := 0.01;
    setState : BOOL;
    pInit, v1Init, t1Init, nInit, v2Init : REAL;
    p, v1, t1, n, v2 : REAL;
END_VAR
    model(V := V, v2ref := v2ref, dt := dt, setState := setState, pInit := pInit,
          v1Init := v1Init, t1Init := t1Init, nInit := nInit, v2Init := v2Init,
          p => p, v1 => v1, t1 => t1, n => n, v2 => v2);
END_PROGRAM
"""

# The S-curve limits of the comparison: the stop has a smaller acceleration and jerk than
# the run, so a stop begun while accelerating first brings |a| down to the stop limit,
# and a stop begun during a run's final round-out takes the v >= 0 rescue.
RUN_LIMITS = SCurveLimits(25.0, 0.5, 0.25)
STOP_LIMITS = SCurveLimits(25.0, 0.4, 0.2)
ESTOP_LIMITS = SCurveLimits(25.0, 2.0, 4.0)

SCURVE_HARNESS = """
PROGRAM SCurveHarness
VAR
    generator : FB_SCurve;
    run       : BOOL;
    target    : LREAL;
    estop     : BOOL;
    v, a      : LREAL;
    mode      : E_SCurveMode;
    latched   : BOOL;
    runLimits   : ST_SCurveLimits := {run};
    stopLimits  : ST_SCurveLimits := {stop};
    estopLimits : ST_SCurveLimits := {estop};
END_VAR
    generator(run := run, target := target, estop := estop, dt := {dt!r},
              runLimits := runLimits, stopLimits := stopLimits, estopLimits := estopLimits,
              v => v, a => a, mode => mode, latched => latched);
END_PROGRAM
"""

# E_SCurveMode's values in declaration order, as the runtime reads them (0..3).
SCURVE_MODES = (Mode.IDLE, Mode.RUN, Mode.STOP, Mode.ESTOP)

# (time s, run, target m/s, estop): each applies from the step that starts at that time.
SCURVE_COMMANDS = [
    (1.0, True, 30.0, False),     # run; the target is clamped to v_max = 25
    (20.0, True, 15.0, False),    # lower target while accelerating: round out at 15
    (35.0, True, 25.0, False),
    (45.0, False, 25.0, False),   # normal stop while accelerating at a > stop a_max
    (52.0, True, 20.0, False),    # run again while still stopping
    (75.0, True, 0.0, False),     # run to zero with the run limits ...
    (115.5, False, 0.0, False),   # ... stop in its round-out: the stop jerk is too small
    (120.0, True, 25.0, False),
    (150.0, True, 25.0, True),    # emergency stop
    (152.0, True, 25.0, False),   # estop released while moving: stays latched
    (160.0, False, 25.0, False),  # run removed: the latch goes at standstill
    (170.0, True, 10.0, False),
    (180.0, True, 10.0, True),    # an estop pulse with run held TRUE ...
    (180.5, True, 10.0, False),
    (195.0, False, 10.0, False),  # ... holds zero until run is seen FALSE
    (197.0, True, 10.0, False),   # a new run command restarts
]
SCURVE_DURATION = 225.0


def single(x: float) -> float:
    """x rounded to IEEE single precision: what a REAL holds (Instance.write does not round)."""
    return float(np.float32(x))


def load_model(tmp_path, precision: str = "REAL"):
    """The model file with the ModelHarness program; precision "LREAL" swaps every REAL
    of the model and the harness for LREAL."""
    source, harness = MODEL_ST.read_text(), MODEL_HARNESS
    if precision == "LREAL":
        source, harness = (re.sub(r"\bREAL\b", "LREAL", text) for text in (source, harness))
    model_path = tmp_path / f"winder_model_{precision}.st"
    harness_path = tmp_path / f"model_harness_{precision}.st"
    model_path.write_text(source)
    harness_path.write_text(harness)
    prog = load([str(model_path), str(harness_path)])
    return prog, prog.instance("ModelHarness")


def set_state(prog, harness, states: dict[str, float], rounding=single) -> None:
    """Load the ST model's states through setState (one scan)."""
    for name, value in states.items():
        harness.write(f"{name}Init", rounding(value))
    harness.write("setState", True)
    prog.scan()
    harness.write("setState", False)


def open_loop_inputs(n_steps: int, op0, op25):
    """(V, v2ref) per step: an S-curve from rest to 25 m/s from 2 s on (SCurve, 0.5 m/s²,
    0.25 m/s³, there at 54 s), the E/P at the standstill voltage for 800 N, then at 60 s
    the voltage for 800 N at 25 m/s, at 75 s 3.5 V, at 90 s 2.8 V."""
    limits = SCurveLimits(25.0, 0.5, 0.25)
    scurve = SCurve(limits, limits, limits)
    scurve.command(True, 25.0, False)
    for k in range(n_steps):
        t = k * DT
        if t >= 2.0:
            scurve.step(DT)
        if t < 60.0:
            V = op0.V
        elif t < 75.0:
            V = op25.V
        elif t < 90.0:
            V = 3.5
        else:
            V = 2.8
        yield t, V, scurve.v


def run_open_loop(tmp_path, precision: str, n_steps: int):
    """Both models through `open_loop_inputs` from the 800 N standstill; returns the
    times and the (n_steps, 5) state arrays of the plant and of the ST model."""
    params = load_params()
    op0, op25 = steady_state(params, 0.0, 800.0), steady_state(params, 25.0, 800.0)
    rounding = single if precision == "REAL" else float
    prog, harness = load_model(tmp_path, precision)
    set_state(prog, harness, op0.states(), rounding)
    start = {name: rounding(value) for name, value in op0.states().items()}
    integrator = Integrator(Winder(params, initial=start), DT)
    times, plant_states, st_states = [], [], []
    for t, V, v2ref in open_loop_inputs(n_steps, op0, op25):
        # The same inputs to both: the values a REAL input holds.
        V, v2ref = rounding(V), rounding(v2ref)
        plant_states.append(integrator.step({"V": V, "v2ref": v2ref}))
        harness.write("V", V)
        harness.write("v2ref", v2ref)
        prog.scan()
        st_states.append([harness.read(name) for name in STATES])
        times.append(t + DT)
    return np.array(times), np.array(plant_states), np.array(st_states)


def test_model_parameter_defaults_are_the_documented_parameter_set(tmp_path):
    """Every parameter input of FB_WinderModel defaults to plant/winder_params.toml's
    value (as a REAL holds it); v2_max is not a model parameter."""
    prog, _ = load_model(tmp_path)
    defaults = prog.instance("ModelHarness").dump()["model"]
    params = load_params()
    for name in PAPER_NUMBERS:
        if name == "v2_max":
            continue
        assert defaults[name] == single(getattr(params, name)), name


def test_model_tracks_the_python_plant_open_loop(tmp_path):
    """REAL FB_WinderModel against Winder + RK4 in double, 100 s of voltage steps and an
    S-curve to 25 m/s, the same (REAL-valued) inputs to both."""
    times, plant, st = run_open_loop(tmp_path, "REAL", 10_000)
    error = np.abs(st - plant)
    peak = np.abs(plant).max(axis=0)
    worst = dict(zip(STATES, error.max(axis=0)))
    t1 = STATES.index("t1")
    # The run really goes somewhere: tension swings with the acceleration and the voltage.
    assert plant[:, t1].max() > 2000.0 and plant[:, STATES.index("v2")].max() > 24.9
    # Measured: p 0.13 Pa, v1 5.9e-5 m/s, t1 0.34 N, n 3.0e-3 A, v2 5.1e-5 m/s.
    assert worst["t1"] <= 1.0
    assert worst["t1"] / peak[t1] <= 5e-4
    assert worst["p"] <= 1.0
    assert worst["v1"] <= 2e-4 and worst["v2"] <= 2e-4
    assert worst["n"] <= 1e-2
    # At 25 m/s near 800 N (65-75 s: the voltage for 800 N from 60 s, the tension at
    # 757-762 N and still settling) the paper's PLC precision, REAL, is good for far
    # better than the 1 % of tension that would call for LREAL.
    at_speed = (times >= 65.0) & (times < 75.0)
    assert np.all(np.abs(plant[at_speed, t1] - 800.0) < 80.0)
    assert error[at_speed, t1].max() <= 0.5


def test_lreal_model_is_the_python_plant_to_the_last_bit(tmp_path):
    """With LREAL states the ST equations and RK4 give the plant's own numbers: the REAL
    model's deviation is rounding, not a difference in the equations."""
    _, plant, st = run_open_loop(tmp_path, "LREAL", 3_000)
    np.testing.assert_allclose(st, plant, rtol=1e-12, atol=0.0)


def test_model_stays_at_the_steady_state_at_25_m_per_s(tmp_path):
    """Loaded with steady_state(25 m/s, 800 N) and held by its inputs, the model stays
    there for 60 s."""
    op = steady_state(load_params(), 25.0, 800.0)
    prog, harness = load_model(tmp_path)
    set_state(prog, harness, op.states())
    loaded = {name: harness.read(name) for name in STATES}
    assert loaded == {name: single(value) for name, value in op.states().items()}
    harness.write("V", single(op.V))
    harness.write("v2ref", single(op.v2ref))
    worst = dict.fromkeys(STATES, 0.0)
    for _ in range(6_000):
        prog.scan()
        for name in STATES:
            worst[name] = max(worst[name], abs(harness.read(name) - getattr(op, name)))
    # Measured: t1 0.037 N (v1 = 24.984 m/s as a REAL is 7.5e-7 m/s off, which is
    # EA·7.5e-7/v2 = 0.037 N of tension), p 0.0035 Pa, v1 7.5e-7 m/s, n and v2 exactly.
    assert worst["t1"] <= 0.1
    assert worst["p"] <= 0.05
    assert worst["v1"] <= 4e-6 and worst["v2"] <= 4e-6
    assert worst["n"] <= 1e-4


def test_set_state_loads_and_holds_the_states(tmp_path):
    """While setState is TRUE the outputs are the initial states, whatever V and v2ref
    say; the first call without it integrates from there."""
    prog, harness = load_model(tmp_path)
    initial = {"p": 1.0e5, "v1": 10.0, "t1": 500.0, "n": 20.0, "v2": 10.5}
    harness.write("V", 10.0)
    harness.write("v2ref", 20.0)
    for name, value in initial.items():
        harness.write(f"{name}Init", value)
    harness.write("setState", True)
    for _ in range(3):
        prog.scan()
        assert {name: harness.read(name) for name in STATES} == initial
    harness.write("setState", False)
    prog.scan()
    assert harness.read("p") > initial["p"] and harness.read("n") > initial["n"]


def limits_literal(limits: SCurveLimits) -> str:
    """An ST_SCurveLimits structure literal."""
    return f"(vMax := {limits.v_max!r}, aMax := {limits.a_max!r}, jMax := {limits.j_max!r})"


def test_scurve_reproduces_the_python_generator(tmp_path):
    """FB_SCurve and SCurve through SCURVE_COMMANDS: v, a, mode and latch at every step."""
    harness_path = tmp_path / "scurve_harness.st"
    harness_path.write_text(SCURVE_HARNESS.format(
        dt=DT, run=limits_literal(RUN_LIMITS), stop=limits_literal(STOP_LIMITS),
        estop=limits_literal(ESTOP_LIMITS)))
    prog = load([str(MODEL_ST), str(harness_path)])
    harness = prog.instance("SCurveHarness")
    reference = SCurve(RUN_LIMITS, STOP_LIMITS, ESTOP_LIMITS)
    pending = list(SCURVE_COMMANDS)
    dv_max = da_max = 0.0
    modes_seen, rescue_jerk = set(), 0.0
    for k in range(int(round(SCURVE_DURATION / DT))):
        while pending and pending[0][0] <= k * DT + 1e-9:
            _, run, target, estop = pending.pop(0)
            reference.command(run, target, estop)
            harness.write("run", run)
            harness.write("target", target)
            harness.write("estop", estop)
        a_before = reference.a
        reference.step(DT)
        prog.scan()
        dv_max = max(dv_max, abs(harness.read("v") - reference.v))
        da_max = max(da_max, abs(harness.read("a") - reference.a))
        mode = SCURVE_MODES[harness.read("mode")]
        assert (mode, harness.read("latched")) == (reference.mode, reference.latched), k * DT
        modes_seen.add(mode)
        if mode is Mode.STOP:
            rescue_jerk = max(rescue_jerk, abs(reference.a - a_before) / DT)
    assert not pending and modes_seen == set(Mode)
    # The sequence reached the rescue: a stop rounding out faster than its jerk limit.
    assert rescue_jerk > STOP_LIMITS.j_max * 1.1
    # Measured: 0.0 for both (the same operations in the same order, in LREAL).
    assert dv_max <= 1e-9 and da_max <= 1e-9
    assert reference.v == pytest.approx(10.0)


# ----------------------------------------------------------------------------------------
# Closed loop: the paper's figure 7b configuration against the Python plant

WINDER = ROOT / "programs" / "winder"
PRODUCTION_RUN = WINDER / "scenarios" / "production_run.toml"


def replaced(path, old: str, new: str) -> None:
    """`old`, which must be in the file once, replaced by `new`."""
    text = path.read_text(encoding="utf-8")
    assert text.count(old) == 1, (path, old)
    path.write_text(text.replace(old, new), encoding="utf-8")


@pytest.fixture(scope="module")
def both_configurations(tmp_path_factory):
    """The default production run (its signals are all HMI variables) on the machine's
    configuration (Python plant, regulator in its 50 ms task) and on the paper's (plant
    in ST in the 10 ms interrupt, the regulator in its own 50 ms task), like with like:
    the ST plant is the paper's model, so the Python plant runs the paper's motor-like
    brake and elastic web here, and neither the windup's holding brake nor the load
    cell card's input filter, which the ST simulation does not have. Both run on the
    `default` CPU profile: on the paper-plc the paper method's Control scan ends within
    a fraction of a millisecond of the interrupt 20 ms after its start (behind the
    sampling interrupt's 4.8 ms, over 10 ms of its own and one 3.9 ms interrupt), and
    some of its outputs reach the plant one interrupt later than the machine
    configuration's: that would compare the task timing, not the plants."""
    from st_runtime.scenario import run_scenario

    copy = tmp_path_factory.mktemp("like_with_like") / "winder"
    shutil.copytree(WINDER, copy)
    project, paper = copy / "stplc.toml", copy / "paper_method" / "stplc.toml"
    replaced(project, "windup_brake = true", "windup_brake = false")
    replaced(project, '[[digital_outputs]]\naddress = "%QX8.3"\nsignal = "brake2"\n', "")
    replaced(project, "filter = 0.02", "filter = 0.0")
    for path in (project, paper):
        replaced(path, 'profile = "paper-plc"', 'profile = "default"')
    scenario = copy / "scenarios" / PRODUCTION_RUN.name
    text = scenario.read_text(encoding="utf-8")
    assert text.count("[scenario]\n") == 1
    paper_brake = copy / "paper_brake.toml"
    paper_brake.write_text(text.replace(
        "[scenario]\n", '[scenario]\nplant_parameters = { brake_model = "motor", '
        'web_model = "elastic" }\n'), encoding="utf-8")
    python_plant = run_scenario(paper_brake, project_dir=copy)
    st_plant = run_scenario(scenario, project_dir=copy / "paper_method")
    return python_plant, st_plant


def test_both_configurations_pass_the_production_run(both_configurations):
    for result in both_configurations:
        assert result.passed, "\n".join(map(str, result.failures))


def test_the_paper_method_as_shipped_passes_the_production_run():
    """`stplc run programs/winder/paper_method`: the project's own CPU profile and
    scenario."""
    from st_runtime.scenario import run_scenario

    result = run_scenario(PRODUCTION_RUN, project_dir=WINDER / "paper_method")
    assert result.passed, "\n".join(map(str, result.failures))


@pytest.mark.parametrize("signal, tolerance", [
    # The ST plant computes in REAL, the Python plant in double (0.34 N apart in open loop
    # over 100 s): the A/D counts they give the regulator differ by one count now and
    # then, and the regulator carries that on. Bounds: 0.1 % of the 2000 N load cell's
    # range, a few counts of the speed (30 m/s in 32767) and pressure (1000 kPa in 27648)
    # channels, 5 mV of E/P command (16 counts of the D/A).
    ("GLOBALS.hmiTension", 2.0),          # N
    ("GLOBALS.hmiSpeed", 0.005),          # m/s
    ("GLOBALS.hmiEPVoltage", 0.005),      # V
    ("GLOBALS.hmiPressure", 0.2),         # kPa
])
def test_the_st_plant_in_the_interrupt_tracks_the_python_plant(both_configurations, signal,
                                                               tolerance):
    python_plant, st_plant = both_configurations
    assert python_plant.times == st_plant.times
    deviation = [abs(a - b) for a, b in zip(python_plant.samples[signal], st_plant.samples[signal])]
    worst = max(range(len(deviation)), key=deviation.__getitem__)
    assert deviation[worst] <= tolerance, (
        f"{signal}: {deviation[worst]:.4g} apart at t = {python_plant.times[worst]} s")


def test_the_interrupt_scan_time_is_reported_as_the_paper_did(tmp_path):
    """The paper's PLC needed 5 ms of the 10 ms interrupt for the simulation. With the
    paper-plc cost profile the ST simulation alone runs in the interrupt (the S-curve and
    one RK4 step, about 3.9 ms at standstill; the interrupts that also take the
    regulator's sample convert the A/D counts as well), about the paper's 5 ms; the
    regulator, over 10 ms of its own, no longer fits next to it and runs in its own 50 ms
    Control task, preempted by the interrupt as in the paper's figure 2; the task table
    shows all three tasks."""
    import json
    import subprocess
    import sys

    stats = tmp_path / "stats.json"
    r = subprocess.run([sys.executable, "-m", "st_runtime", "run", str(WINDER / "paper_method"),
                        "--duration", "2s", "--stats-json", str(stats)],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "Interrupt" in r.stderr and "Control" in r.stderr and "MainTask" in r.stderr
    tasks = {t["name"]: t for t in json.loads(stats.read_text())["tasks"]}
    interrupt, control = tasks["Interrupt"], tasks["Control"]
    assert interrupt["overruns"] == 0 and control["overruns"] == 0
    assert interrupt["cycles"] == 200 and control["cycles"] == 40
    # The simulation, every interrupt but the first (which only takes the first sample):
    # about the paper's 5 ms, and never the regulator's 10 ms and more on top of it (the
    # interrupt keeps 5 % of its period free, programs/winder/paper_method/scenarios).
    assert 3000 <= interrupt["exec_mean_us"] <= 5000
    assert interrupt["exec_max_us"] <= 9500
    # The regulator starts after the sampling interrupt it falls due with; its scan time
    # is its own and that of the interrupt that preempts it, within its period.
    assert control["jitter_max_us"] <= interrupt["exec_max_us"]
    inside = control["exec_max_us"] - control["own_max_us"]
    assert interrupt["exec_min_us"] <= inside and control["exec_max_us"] < 50_000
