"""The windup drive's motor holding brake (`windup_brake = true`, plant/winder.py).

Checked against what the equations give by hand: a closed brake holds the windup at
exactly 0 m/s while the web torque R2·t1 is within T2_hold, and lets it slip above,
where windup and web make a spring-mass system with Coulomb friction whose half swing
is known in closed form; a closed brake on a turning windup decelerates it as (12b)
integrates analytically, and it stops at exactly 0.0; the drive's integral is preset
to R2·t1/K_TM, so the release is without a jolt (and with it missing, there is one).
With the brake released the windup is the brake-less model to the last bit; with the
option off the plant is what it was. Every combination with the friction brake, the
slack web and build-down steps the same on the fast and the general path. Last, the
input brake2 wired from a PLC output in a project, and left unwired.
"""

from __future__ import annotations

import itertools
import math
import re
from dataclasses import replace

import numpy as np
import pytest

from plant.integrators import Integrator
from plant.winder import (DEFAULT_PARAMS_PATH, Winder, load_params, steady_state,
                          windup_brake_slip)

DT = 0.010           # s
T2_HOLD = 3000.0     # N·m at the drum
ROLL = {"h": 1.0e-4, "rho": 800.0, "width": 2.5, "R_core": 0.3}   # winder_params.toml


@pytest.fixture(scope="module")
def paper():
    return load_params()


@pytest.fixture(scope="module")
def braked(paper):
    """The windup brake, with the friction brake on the unwind (which holds it at rest)."""
    return replace(paper, brake_model="friction", static_ratio=1.25, windup_brake=True,
                   T2_hold=T2_HOLD)


def at_rest(prm, t1):
    """Both rolls at rest under tension t1, the unwind brake at the pressure that holds
    it, and the windup drive's integral at 0 A (the preset must set it)."""
    rest = steady_state(prm, 0.0, t1)
    return {**rest.states(), "n": 0.0}, rest.V


def stepped(plant, u, n_steps, dt=DT):
    """States and outputs after each of `n_steps` steps with inputs `u` held."""
    integrator = Integrator(plant, dt)
    states, outputs = [], []
    for _ in range(n_steps):
        states.append(integrator.step(u))
        outputs.append(plant.output(integrator.x, u))
    return np.array(states), outputs


# --- holding, slipping, braking --------------------------------------------------------

@pytest.mark.parametrize("t1", [5000.0, 6000.0])      # R2·t1 = 2500 N·m, and T2_hold exactly
def test_a_closed_brake_holds_the_windup_at_exactly_zero_within_its_torque(braked, t1):
    """v2 stays 0.0 to the last bit, though the drive is commanded forward (it is off
    while the brake is closed); the brake holds −R2·t1; n is preset to R2·t1/K_TM."""
    initial, V = at_rest(braked, t1)
    u = {"V": V, "v2ref": 2.0, "brake2": 0.0}
    states, outputs = stepped(Winder(braked, initial=initial), u, 300)
    assert np.all(states[:, 4] == 0.0) and np.all(states[:, 1] == 0.0)
    assert np.all(states[:, 2] == t1)
    R2, K_TM = braked.R2, braked.K_TM
    np.testing.assert_allclose(states[:, 3], R2 * t1 / K_TM, rtol=1e-15)   # 250 A, 300 A
    assert all(o["brake2_slip"] == 0.0 for o in outputs)
    assert all(o["brake2_torque"] == pytest.approx(-R2 * t1) for o in outputs)
    assert all(o["motor_torque"] == 0.0 and o["motor_command"] == 0.0 for o in outputs)


def test_above_its_torque_the_windup_slips_back_and_sticks_after_a_half_swing(braked):
    """7000 N pulls with 3500 N·m against a 3000 N·m brake. In web units the windup is a
    mass m = J2/R2² on the web's spring k = (EA − t1)/L (the unwind stuck), with the
    Coulomb force F = T2_hold/R2 = 6000 N: from rest at 7000 N it swings about 6000 N,
    by hand to v2 = −(7000 − F)/√(k·m) and back to rest after π·√(m/k), at 2·F − 7000 =
    5000 N, where the brake holds it. (B2 and the change of k are below 1 % here.)"""
    prm, t1 = braked, 7000.0
    initial, V = at_rest(prm, t1)
    u = {"V": V, "v2ref": 0.0, "brake2": 0.0}
    plant = Winder(prm, initial=initial)
    x = plant.begin_step(0.0, plant.initial_state(), u)
    rates = plant.derivatives(0.0, x, u)
    assert rates[4] == pytest.approx((-prm.R2 ** 2 * t1 + prm.R2 * T2_HOLD) / prm.J2,
                                     rel=1e-12)           # −0.2083 m/s², (12b) at rest
    assert rates[3] == 0.0
    states, outputs = stepped(Winder(prm, initial=initial), u, 200)
    v2, tension = states[:, 4], states[:, 2]
    m, k, F = prm.J2 / prm.R2 ** 2, (prm.EA - 6000.0) / prm.L, T2_HOLD / prm.R2
    assert v2.min() == pytest.approx(-(t1 - F) / math.sqrt(k * m), rel=0.02)
    assert np.all(v2 <= 0.0)                               # the brake never drives it
    stuck = int(np.argmax(v2 == 0.0))
    assert stuck * DT == pytest.approx(math.pi * math.sqrt(m / k), abs=2 * DT)
    assert np.all(v2[stuck:] == 0.0) and np.all(tension[stuck:] == tension[stuck])
    assert tension[stuck] == pytest.approx(2 * F - t1, rel=0.01)
    slips = [o["brake2_slip"] for o in outputs]
    assert set(slips[:stuck - 1]) == {-1.0} and set(slips[stuck:]) == {0.0}


def test_a_closed_brake_decelerates_a_turning_windup_as_the_equations_give_by_hand(paper):
    """Slack web (t1 = 0), the unwind at rest: (12b) is dv2/dt = −b·v2 − c with
    b = B2/J2, c = R2·T2_hold/J2, so v2 = (v0 + c/b)·e^(−b·t) − c/b until it stops at
    t* = ln(1 + b·v0/c)/b, having taken up ∫v2 dt of the slack; then exactly 0.0."""
    prm = replace(paper, web_model="slack", windup_brake=True, T2_hold=T2_HOLD)
    v0, slack0 = 5.0, 50.0
    plant = Winder(prm, initial={"v2": v0, "slack": slack0})
    u = {"V": 0.0, "v2ref": v0, "brake2": 0.0}
    states, outputs = stepped(plant, u, 600)
    b, c = prm.B2 / prm.J2, prm.R2 * T2_HOLD / prm.J2
    t_stop = math.log(1.0 + b * v0 / c) / b                                  # 3.98 s
    t = DT * np.arange(1, 601)
    moving = t < t_stop
    analytic = (v0 + c / b) * np.exp(-b * t[moving]) - c / b
    np.testing.assert_allclose(states[moving, 4], analytic, atol=1e-9)
    assert np.all(states[~moving, 4] == 0.0)
    assert int(np.argmax(states[:, 4] == 0.0)) == math.ceil(t_stop / DT) - 1
    travelled = (v0 + c / b) * (1.0 - math.exp(-b * t_stop)) / b - c / b * t_stop
    assert states[-1, 5] == pytest.approx(slack0 - travelled, abs=1e-4)
    assert np.all(states[:, 3] == 0.0)                # no tension: the preset is 0 A
    assert {o["brake2_slip"] for o in outputs} == {1.0, 0.0}
    assert outputs[0]["brake2_torque"] == T2_HOLD and outputs[0]["motor_torque"] == 0.0


@pytest.mark.parametrize("v2", [10.0, -10.0])
def test_the_closed_brakes_rates_on_a_taut_web(braked, v2):
    """(11b), (12b): dn/dt = 0, J2·dv2/dt = −B2·v2 − R2²·t1 − sgn(v2)·R2·T2_hold, and
    the step starts from n = R2·t1/K_TM."""
    prm, t1 = braked, 800.0
    plant = Winder(prm, initial={"v2": v2, "v1": v2, "t1": t1, "n": 7.0})
    u = {"V": 3.0, "v2ref": 25.0, "brake2": 0.0}
    x = plant.begin_step(0.0, plant.initial_state(), u)
    assert x[3] == pytest.approx(prm.R2 * t1 / prm.K_TM, rel=1e-15)            # 40 A
    rates = plant.derivatives(0.0, x, u)
    by_hand = (-prm.B2 * v2 - prm.R2 ** 2 * t1 - math.copysign(prm.R2 * T2_HOLD, v2)) / prm.J2
    assert rates[4] == pytest.approx(by_hand, rel=1e-12) and rates[3] == 0.0
    assert windup_brake_slip(v2, t1, prm.R2, T2_HOLD) == math.copysign(1.0, v2)


def test_the_integral_preset_releases_the_brake_without_a_jolt(braked):
    """Held at 800 N, released with v2ref = 0: the preset n = R2·t1/K_TM (40 A) makes the
    motor torque the web torque, so v2 stays at 0 within rounding. The same release
    from n = 0 A (no preset) jolts the windup backwards at R2²·t1/J2 = 0.17 m/s²."""
    initial, V = at_rest(braked, 800.0)

    def release(preset: bool) -> np.ndarray:
        plant = Winder(braked, initial=initial)
        integrator = Integrator(plant, DT)
        for _ in range(100):
            integrator.step({"V": V, "v2ref": 0.0, "brake2": 0.0})
        assert integrator.x[3] == pytest.approx(40.0, rel=1e-15) and integrator.x[4] == 0.0
        if not preset:
            integrator.x[3] = 0.0
        return np.array([integrator.step({"V": V, "v2ref": 0.0, "brake2": 1.0})[4]
                         for _ in range(300)])

    smooth, jolted = release(True), release(False)
    assert np.abs(smooth).max() < 1e-12
    assert jolted[0] == pytest.approx(-DT * braked.R2 ** 2 * 800.0 / braked.J2, rel=0.02)


# --- with the other options --------------------------------------------------------------

OPTIONS = list(itertools.product((False, True), repeat=3))     # friction, slack, build_down


def with_options(paper, friction, slack, build_down, **changes):
    return replace(paper, brake_model="friction" if friction else "motor", static_ratio=1.25,
                   web_model="slack" if slack else "elastic",
                   **({"build_down": True, **ROLL} if build_down else {}), **changes)


def stop_and_start(prm, fast=True, n_steps=1300):
    """1 m/s at 800 N; the brake closed on the turning windup (0.1 s), released (4 s),
    closed again under the unwind's full brake and weakened to 200 N·m (8 s: a
    break-away), released with v2ref = 0 (10 s). States and the brake's mode per step."""
    top = steady_state(prm, 1.0, 800.0)
    plant = Winder(prm, initial=top.states())
    if not fast:
        plant.scalar_rates = lambda: None
    integrator = Integrator(plant, DT, substeps=2)
    trail = []
    for k in range(n_steps):
        if k == 800:
            plant.set_parameters({"T2_hold": 200.0})
        closed = 100 <= k < 400 or 700 <= k < 1000
        u = {"V": top.V if k < 700 else 10.0, "v2ref": 0.0 if k >= 1000 else 1.0,
             "brake2": 0.0 if closed else 1.0}
        x = integrator.step(u)
        trail.append((list(x), plant.output(x, u)["brake2_slip"], closed))
    return plant, trail


@pytest.mark.parametrize("friction, slack, build_down", OPTIONS)
def test_the_brake_combines_with_every_option_on_the_fast_and_the_general_path(
        paper, friction, slack, build_down):
    """The same states to the last bit through the scalar step and through
    `derivatives`, with two sub-steps; while closed n is R2·t1/K_TM at every step end
    and a windup at rest stays at exactly 0.0 until it breaks away."""
    prm = with_options(paper, friction, slack, build_down, windup_brake=True, T2_hold=T2_HOLD)
    plant, fast = stop_and_start(prm)
    assert (plant.scalar_rates() is None) == build_down and plant.hybrid
    _, general = stop_and_start(prm, fast=False)
    assert [x for x, *_ in fast] == [x for x, *_ in general]
    for (x, slip, closed), (previous, *_) in zip(fast[1:], fast):
        if closed:
            assert x[3] == pytest.approx(prm.R2 * x[2] / prm.K_TM, rel=1e-15, abs=1e-300)
            if previous[4] == 0.0 and slip == 0.0:
                assert x[4] == 0.0
    assert {slip for _, slip, closed in fast if closed} >= ({1.0, 0.0} if slack
                                                            else {1.0, 0.0, -1.0})


@pytest.mark.parametrize("friction, slack, build_down", OPTIONS)
def test_released_it_is_the_brake_less_model_and_off_it_is_the_model_as_before(
        paper, friction, slack, build_down):
    """Released all the time: the states of the model without the brake, bit for bit.
    Off (windup_brake = false, even with T2_hold given): the plant's signals and every
    state of the plant without the option, bit for bit."""
    without = with_options(paper, friction, slack, build_down)
    off = with_options(paper, friction, slack, build_down, T2_hold=T2_HOLD)
    on = with_options(paper, friction, slack, build_down, windup_brake=True, T2_hold=T2_HOLD)
    top = steady_state(paper, 25.0, 800.0)
    runs = {}
    for name, prm in (("without", without), ("off", off), ("on", on)):
        plant = Winder(prm, initial=top.states())
        integrator = Integrator(plant, DT)
        trail = []
        for k in range(3000):
            u = {"V": 10.0 if k < 1500 else 0.5, "v2ref": 25.0 if k < 500 else 0.0}
            if name == "on":
                u["brake2"] = 1.0
            trail.append(integrator.step(u))
        runs[name] = (plant, trail)
    (plain, plain_trail), (off_plant, off_trail) = runs["without"], runs["off"]
    assert off_trail == plain_trail and runs["on"][1] == plain_trail
    assert off_plant.inputs == plain.inputs == Winder.inputs
    assert off_plant.outputs == plain.outputs and off_plant.states == plain.states
    assert off_plant.hybrid == (friction or slack)
    assert runs["on"][0].inputs == Winder.inputs + ("brake2",)
    assert off.paper_model == without.paper_model and not on.paper_model


# --- parameters -------------------------------------------------------------------------

def test_the_options_defaults_and_the_documented_example(paper, tmp_path):
    assert (paper.windup_brake, paper.T2_hold) == (False, None) and paper.paper_model
    text = DEFAULT_PARAMS_PATH.read_text()
    head, marker, tail = text.partition("# --- The paper's future work")
    path = tmp_path / "future.toml"
    path.write_text(head + marker + re.sub(r"(?m)^# (\w+ = )", r"\1", tail))
    prm = load_params(path)
    assert (prm.windup_brake, prm.T2_hold) == (True, T2_HOLD)
    plant = Winder(prm)
    assert plant.inputs[-1] == "brake2" and plant.outputs[-2:] == ("brake2_torque", "brake2_slip")
    assert "T2_hold" in plant.tunable_parameters()
    assert "windup_brake" not in plant.tunable_parameters()


@pytest.mark.parametrize("edit, message", [
    ("windup_brake = 1", "'windup_brake' must be true or false"),
    ("windup_brake = true", "windup_brake needs winder parameter 'T2_hold'"),
    ("windup_brake = true\nT2_hold = -5.0", "T2_hold must be a torque >= 0 N·m, got -5.0"),
    ("T2_hold = inf", "T2_hold must be a torque >= 0"),
    ('T2_hold = "3 kNm"', "'T2_hold' must be a number"),
])
def test_the_brakes_parameters_are_checked_and_the_file_named(tmp_path, edit, message):
    path = tmp_path / "params.toml"
    path.write_text(DEFAULT_PARAMS_PATH.read_text() + "\n" + edit + "\n")
    with pytest.raises(ValueError, match=re.escape(message)) as info:
        load_params(path)
    assert str(info.value).startswith(str(path))


def test_a_scenario_cannot_set_a_negative_holding_torque(braked):
    plant = Winder(braked)
    plant.set_parameters({"T2_hold": 0.0})                  # a worn-out brake: allowed
    assert plant.coefficients.r2hold_over_j2 == 0.0
    with pytest.raises(ValueError, match="T2_hold"):
        plant.set_parameters({"T2_hold": -1.0})


# --- in a project: brake2 from a PLC output ---------------------------------------------

BRAKE_PROGRAM = """
PROGRAM BrakeControl
VAR
    release AT %QX0.0 : BOOL;
    delay : TON;
END_VAR
    delay(IN := TRUE, PT := T#1s);
    release := delay.Q;
END_PROGRAM
CONFIGURATION C RESOURCE R ON PLC
    TASK Fast (INTERVAL := T#10ms, PRIORITY := 0);
    PROGRAM Brake WITH Fast : BrakeControl;
END_RESOURCE END_CONFIGURATION
"""

WIRE = '\n[[digital_outputs]]\naddress = "%QX0.0"\nsignal = "brake2"\n'


def brake_project(tmp_path, parameters: str, extra: str = "") -> str:
    (tmp_path / "brake.st").write_text(BRAKE_PROGRAM)
    (tmp_path / "stplc.toml").write_text(
        '[plant]\nmodel = "winder"\ntask = "Fast"\n'
        f"parameters = {{ {parameters} }}\n"
        'inputs = { v2ref = 1.0 }\n' + extra)
    return str(tmp_path)


def traced(stplc_here, project: str, tmp_path) -> dict[str, np.ndarray]:
    trace = tmp_path / "trace.csv"
    run = stplc_here("run", project, "--duration", "2s", "--trace", str(trace))
    assert run.returncode == 0, run.stderr
    header = trace.read_text().splitlines()[0].split(",")
    data = np.loadtxt(trace, delimiter=",", skiprows=1)
    return {name: data[:, i] for i, name in enumerate(header)}


BRAKE = "windup_brake = true, T2_hold = 3000.0"


def test_brake2_from_a_digital_output_holds_the_windup_until_the_plc_releases_it(
        stplc_here, tmp_path):
    trace = traced(stplc_here, brake_project(tmp_path, BRAKE, WIRE), tmp_path)
    t, v2, brake2 = trace["time"], trace["plant.v2"], trace["plant.brake2"]
    assert set(brake2[t < 0.99]) == {0.0} and set(brake2[t > 1.02]) == {1.0}
    assert np.all(v2[t <= 1.0] == 0.0)           # the drive wants 1 m/s: the brake holds
    assert v2[-1] > 0.5


def test_an_unwired_brake2_is_held_at_0_as_every_plant_input_is(stplc_here, tmp_path):
    """No channel: the input keeps its start value, 0.0, as an unwired V keeps 0 V: the
    brake is closed (as it is de-energised) and the windup never turns; a constant
    input releases it for good."""
    trace = traced(stplc_here, brake_project(tmp_path, BRAKE), tmp_path)
    assert np.all(trace["plant.v2"] == 0.0) and np.all(trace["plant.brake2"] == 0.0)
    project = brake_project(tmp_path, BRAKE)
    toml = tmp_path / "stplc.toml"
    toml.write_text(toml.read_text().replace("{ v2ref = 1.0 }", "{ v2ref = 1.0, brake2 = 1.0 }"))
    assert traced(stplc_here, project, tmp_path)["plant.v2"][-1] > 0.5


def test_brake2_without_the_option_is_a_located_error(stplc_here, tmp_path):
    run = stplc_here("run", brake_project(tmp_path, 'brake_model = "friction"', WIRE),
                     "--duration", "100ms")
    assert run.returncode == 1 and "Traceback" not in run.stderr
    assert "stplc.toml: error: [[digital_outputs]] #1: unknown signal 'brake2'" in run.stderr
