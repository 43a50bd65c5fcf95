"""The paper's future work in the winder plant: a friction brake, unwind build-down and a
web that goes slack instead of carrying compression.

The friction brake is checked where the paper's motor-like model failed, at zero speed:
it holds a roll at rest below its static capacity (v1 exactly 0.0 over many steps, no
sign change, no chatter) and slips above it, where the motor model winds the roll back
against the web; while the roll runs forward it is the motor model to the last bit, and
it never delivers power. Build-down is checked against the analytic radius of a roll
unwound at constant speed, against scipy, and in closed loop with a Python PI tension
regulator: the pressure that holds the tension falls in proportion to R1 (the paper's
figure 10), where the constant-R1 model holds it constant (figure 11). The slack web is
checked against the kinematics of a span between rolls of constant speed (slack grows at
the speed difference, the web goes taut when it is taken up and then follows the elastic
law's analytic solution), for the sign of its force and the energy it can hold, and in
the project's production run. With every option off, the parameters and the plant are
the paper's model exactly.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from plant.integrators import Integrator, rk4_step, stability_report
from plant.model import Plant
from plant.winder import (DEFAULT_PARAMS_PATH, Winder, WinderBatch, build_down_pressure,
                          friction_slip, load_params, params_from_mapping, radius_at,
                          radius_rate, steady_state, unwind_inertia, web_tension, winder_rates)

DT = 0.010          # s, the paper's interrupt period
SETPOINT = 800.0    # N
ROLL = {"h": 1.0e-4, "rho": 800.0, "width": 2.5, "R_core": 0.3}   # winder_params.toml


@pytest.fixture(scope="module")
def paper():
    return load_params()


@pytest.fixture(scope="module")
def friction(paper):
    return replace(paper, brake_model="friction", static_ratio=1.25)


@pytest.fixture(scope="module")
def rolling(paper):
    """Build-down with the documented roll; J_core derived from J1 at R1."""
    return replace(paper, build_down=True, **ROLL)


@pytest.fixture(scope="module")
def at_rest(paper):
    """Standstill holding 800 N: V = 3.33 V puts K_TB·p = R1·t1 = 720 N·m on the brake."""
    return steady_state(paper, 0.0, SETPOINT)


def simulate(params, initial, u, n_steps, dt=DT):
    """States and outputs after each of `n_steps` steps with inputs `u` held."""
    plant = Winder(params, initial=initial)
    integrator = Integrator(plant, dt)
    states, outputs = [], []
    for _ in range(n_steps):
        integrator.step(u)
        states.append(integrator.x)
        outputs.append(plant.output(integrator.x, u))
    return np.array(states), outputs


def sign_changes(values) -> int:
    signs = np.sign(values)
    signs = signs[signs != 0]
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


# --- friction brake -----------------------------------------------------------------

def test_friction_holds_the_roll_at_rest_below_capacity_where_the_motor_model_reverses(
        paper, friction, at_rest):
    # 1.5 × the holding pressure: 1080 N·m of brake against 720 N·m of web torque
    start = dict(at_rest.states(), p=1.5 * at_rest.p)
    u = {"V": 1.5 * at_rest.V, "v2ref": 0.0}
    held, outputs = simulate(friction, start, u, 2000)            # 20 s
    assert np.all(held[:, 1] == 0.0)                              # exactly, every step
    assert all(out["brake_slip"] == 0.0 for out in outputs)       # stuck throughout
    assert held[-1, 2] == pytest.approx(SETPOINT, abs=0.01)       # tension still held
    assert outputs[-1]["brake_torque"] == pytest.approx(paper.R1 * held[-1, 2])

    # the paper's model: the "brake" drives the roll backwards, winding the web back on
    reversed_, _ = simulate(paper, start, u, 2000)
    assert np.all(reversed_[:, 1] < 0.0)
    assert reversed_[:, 1].min() < -0.05
    assert reversed_[-1, 2] > 1.3 * SETPOINT                      # and overstretches it


def test_static_friction_holds_what_kinetic_friction_cannot(paper, friction, at_rest):
    # 0.9 × the holding pressure: kinetic 648 N·m < 720 N·m < static 810 N·m
    start = dict(at_rest.states(), p=0.9 * at_rest.p)
    u = {"V": 0.9 * at_rest.V, "v2ref": 0.0}
    held, _ = simulate(friction, start, u, 1000)
    assert np.all(held[:, 1] == 0.0)
    moving, _ = simulate(paper, start, u, 1000)                   # the motor model runs
    assert np.all(moving[:, 1] > 0.0)


def test_friction_slips_above_capacity_as_the_motor_model_does(paper, friction, at_rest):
    # 0.5 × the holding pressure: static capacity 450 N·m < 720 N·m: the roll breaks away
    start = dict(at_rest.states(), p=0.5 * at_rest.p)
    u = {"V": 0.5 * at_rest.V, "v2ref": 0.0}
    slipping, outputs = simulate(friction, start, u, 3000)
    assert np.all(slipping[:, 1] > 0.0)                           # from the first step on
    assert all(out["brake_slip"] == 1.0 for out in outputs)
    assert outputs[-1]["brake_torque"] == pytest.approx(friction.K_TB * slipping[-1, 0])
    # moving forward at positive pressure the torque is the paper's, to the last bit
    motor, _ = simulate(paper, start, u, 3000)
    assert np.array_equal(slipping, motor)


def test_a_stuck_roll_breaks_away_when_the_web_torque_passes_the_static_capacity(
        friction, at_rest):
    # held at 3.33 V (kinetic 720 N·m, static 900 N·m): the windup pulls the web tight
    plant = Winder(friction, initial=at_rest.states())
    integrator = Integrator(plant, DT)
    u = {"V": at_rest.V, "v2ref": 0.05}
    breakaway = friction.static_ratio * friction.K_TB * at_rest.p / friction.R1   # 1000 N
    modes, starts = [], []
    for _ in range(3000):                                        # 30 s
        starts.append(integrator.x[2])
        integrator.step(u)
        modes.append(plant.slip)                   # the mode the step was taken in
    first_slip = modes.index(1.0)
    assert set(modes[:first_slip]) == {0.0} and set(modes[first_slip:]) == {1.0}
    assert max(starts[:first_slip]) <= breakaway < starts[first_slip]   # at the first step
    assert starts[first_slip] - breakaway < 20.0                        # one step late at most
    assert integrator.x[1] > 0.0
    # slipping, the brake holds its kinetic 720 N·m plus the damping torque B1·ω1
    slipping = (friction.K_TB * at_rest.p + friction.B1 * integrator.x[1] / friction.R1)
    assert integrator.x[2] == pytest.approx(slipping / friction.R1, abs=1.0)


def test_an_emergency_stop_ends_at_exactly_zero_speed_without_chatter(paper, friction):
    # E-stop from 2 m/s: full pressure (10 V) and the windup reference to zero
    running = steady_state(paper, 2.0, SETPOINT)
    u = {"V": 10.0, "v2ref": 0.0}
    states, outputs = simulate(friction, running.states(), u, 3000)   # 30 s
    v1 = states[:, 1]
    stop = int(np.argmax(v1 == 0.0))
    assert 0 < stop < 1000                                       # stopped within 10 s
    assert np.all(v1[:stop] > 0.0) and np.all(v1[stop:] == 0.0)  # and stays stopped
    assert sign_changes(v1) == 0
    slips = [out["brake_slip"] for out in outputs]
    assert slips[:stop] == [1.0] * stop and set(slips[stop:]) == {0.0}
    # a brake only dissipates: its power T_B·ω1 is never negative
    assert min(out["brake_torque"] * out["w1"] for out in outputs) >= 0.0

    motor, motor_out = simulate(paper, running.states(), u, 3000)
    assert motor[:, 1].min() < -0.1                              # the roll runs backwards
    assert min(out["brake_torque"] * out["w1"] for out in motor_out) < 0.0   # motoring


def test_friction_equals_the_motor_model_at_steady_running(paper, friction):
    running = steady_state(paper, paper.v2_max, SETPOINT)
    start = dict(running.states(), t1=running.t1 + 100.0)        # disturbed: every mode
    u = {"V": running.V + 1.0, "v2ref": running.v2ref - 2.0}
    with_friction, friction_out = simulate(friction, start, u, 500)
    motor, motor_out = simulate(paper, start, u, 500)
    assert np.all(motor[:, 1] > 20.0)
    assert np.array_equal(with_friction, motor)
    assert [o["brake_torque"] for o in friction_out] == [o["brake_torque"] for o in motor_out]


def test_friction_slip_decision():
    K_TB, ratio, R1 = 3.6e-3, 1.25, 0.9
    p = 200e3                                                     # 720 N·m, static 900 N·m
    assert friction_slip(0.3, 800.0, p, R1, K_TB, ratio) == 1.0
    assert friction_slip(-1e-9, 800.0, p, R1, K_TB, ratio) == -1.0
    assert friction_slip(0.0, 999.99, p, R1, K_TB, ratio) == 0.0  # within capacity: holds
    assert friction_slip(0.0, 1000.1, p, R1, K_TB, ratio) == 1.0
    assert friction_slip(0.0, -1000.1, p, R1, K_TB, ratio) == -1.0
    assert friction_slip(0.0, 1.0, -5e3, R1, K_TB, ratio) == 1.0  # no pressure, no hold


# --- build-down ---------------------------------------------------------------------

class UnwindingRoll(Plant):
    """Equation (13) alone: a roll unwound at a constant surface speed v1 (input)."""

    states = ("R1",)
    inputs = ("v1",)
    outputs = states

    def __init__(self, R1, h, R_core):
        self.R1, self.h, self.R_core = R1, h, R_core

    def initial_state(self):
        return [self.R1]

    def derivatives(self, t, x, u):
        return [radius_rate(x[0], u["v1"], self.h, self.R_core)]


def test_radius_builds_down_as_the_analytic_solution():
    h, v1, R1_0 = 1.0e-4, 25.0, 0.9
    integrator = Integrator(UnwindingRoll(R1_0, h, 0.3), 1.0)      # 1 s steps
    for _ in range(600):                                           # 10 min: 0.9 -> 0.53 m
        (R1,) = integrator.step({"v1": v1})
        assert R1 == pytest.approx(radius_at(R1_0, v1, h, integrator.t), rel=1e-12)
    assert R1 == pytest.approx(math.sqrt(0.81 - h * v1 * 600.0 / math.pi))
    assert radius_rate(0.3, 25.0, h, 0.3) == 0.0                   # an empty roll stays empty


def test_build_down_plant_states_outputs_and_inertia(rolling, paper):
    plant = Winder(rolling, initial=steady_state(rolling, 25.0, SETPOINT).states())
    assert plant.states == Winder.states + ("R1",)
    assert plant.initial_state()[-1] == rolling.R1                 # R1 starts at params.R1
    u = {"V": 3.0, "v2ref": 25.0}
    out = plant.output(plant.initial_state(), u)
    assert set(out) == set(plant.outputs) and {"R1", "J1"} <= set(out)
    assert out["J1"] == pytest.approx(paper.J1)                    # J_core derived from J1
    assert rolling.spool_inertia == pytest.approx(264.25, abs=0.01)
    assert unwind_inertia(rolling, 0.3) == pytest.approx(rolling.spool_inertia)
    assert unwind_inertia(rolling, 0.6) == pytest.approx(
        rolling.spool_inertia + math.pi / 2 * 800.0 * 2.5 * (0.6 ** 4 - 0.3 ** 4))
    assert stability_report(plant, plant.initial_state(), u, DT).ok


def test_build_down_rates_follow_the_derivation(rolling):
    # (9'): dv1/dt = R1·dω1/dt + ω1·dR1/dt with J1(R1)·dω1/dt = R1·t1 − B1·ω1 − K_TB·p
    p, v1, t1, n, v2, R1 = 150e3, 20.0, 900.0, 50.0, 20.01, 0.7
    rates = Winder(rolling).derivatives(0.0, [p, v1, t1, n, v2, R1], {"V": 2.0, "v2ref": 20.0})
    J1 = unwind_inertia(rolling, R1)
    w1 = v1 / R1
    dR1 = -rolling.h * v1 / (2.0 * math.pi * R1)
    dw1 = (R1 * t1 - rolling.B1 * w1 - rolling.K_TB * p) / J1
    assert rates[5] == pytest.approx(dR1, rel=1e-14)
    assert rates[1] == pytest.approx(R1 * dw1 + w1 * dR1, rel=1e-12)
    # dJ1/dt·ω1 is the angular momentum the web carries off, ρ·w·h·R1·v1²
    dJ1 = 2.0 * math.pi * rolling.rho * rolling.width * R1 ** 3 * dR1
    assert -dJ1 * w1 == pytest.approx(rolling.rho * rolling.width * rolling.h * R1 * v1 ** 2)


def test_build_down_rk4_matches_dop853(rolling):
    running = steady_state(rolling, 25.0, SETPOINT)
    plant = Winder(rolling, initial=dict(running.states(), t1=900.0, R1=0.8))
    u = {"V": running.V + 0.5, "v2ref": 23.0}
    x0 = plant.initial_state()
    sol = solve_ivp(lambda t, y: plant.derivatives(t, list(y), u), (0.0, 3.0), x0,
                    method="DOP853", rtol=1e-11, atol=1e-10)
    integrator = Integrator(plant, DT)
    integrator.run(u, 300)
    np.testing.assert_allclose(integrator.x, sol.y[:, -1], rtol=1e-6)
    assert integrator.x[5] < 0.8


def test_build_down_with_a_vanishing_caliper_is_the_paper_model(paper, rolling):
    running = steady_state(paper, paper.v2_max, SETPOINT)
    start = dict(running.states(), t1=running.t1 + 100.0)
    u = {"V": running.V + 1.0, "v2ref": running.v2ref - 2.0}
    thin, _ = simulate(replace(rolling, h=1e-12), start, u, 500)
    constant, _ = simulate(paper, start, u, 500)
    scale = np.abs(constant).max(axis=0)                          # per state: t1 crosses 0
    assert np.all(np.abs(thin[:, :5] - constant) <= 1e-9 * scale)
    assert thin[-1, 5] == pytest.approx(paper.R1, abs=1e-9)


def tension_loop(params, t_end, dt=DT, every=1000):
    """Closed loop with a Python PI regulator on V holding t1 at SETPOINT at 25 m/s.

    Returns (time, p, v1, t1, R1) sampled every `every` steps.
    """
    kp, ki = 0.005, 0.01                       # V/N, V/(N·s)
    start = steady_state(params, 25.0, SETPOINT)
    plant = Winder(params, initial=start.states())
    integrator = Integrator(plant, dt)
    integral = start.V
    samples = []
    for k in range(1, round(t_end / dt) + 1):
        error = SETPOINT - integrator.x[2]
        integral += ki * error * dt
        integrator.step({"V": kp * error + integral, "v2ref": 25.0})
        if k % every == 0:
            x = integrator.x
            samples.append((integrator.t, x[0], x[1], x[2],
                            x[5] if params.build_down else params.R1))
    return np.array(samples)


def test_brake_pressure_falls_with_the_radius_in_closed_loop(rolling, paper):
    # negligible damping (B1 = 0), so the steady brake torque is R1·t1 less the spin-up
    undamped = replace(rolling, B1=0.0)
    t, p, v1, t1, R1 = tension_loop(undamped, 300.0).T[:, 3:].copy()   # from 40 s on
    assert R1[0] / R1[-1] > 1.14                                  # 0.88 m -> 0.77 m
    np.testing.assert_allclose(t1, SETPOINT, atol=0.5)            # the regulator holds t1
    assert np.all(np.diff(p) < 0.0)                               # the figure-10 trend
    np.testing.assert_allclose(p / R1, p[0] / R1[0], rtol=0.005)  # p ∝ R1
    expected = [build_down_pressure(undamped, r, v, tension) for r, v, tension in zip(R1, v1, t1)]
    np.testing.assert_allclose(p, expected, rtol=1e-4)
    # R1 follows (13) for the (nearly constant) speed
    np.testing.assert_allclose(R1, [radius_at(rolling.R1, v1.mean(), rolling.h, time)
                                    for time in t], rtol=1e-5)

    # the paper's constant-R1 model holds the pressure constant (its figure 11)
    _, p_const, _, _, _ = tension_loop(replace(paper, B1=0.0), 100.0).T[:, 3:]
    np.testing.assert_allclose(p_const, p_const[0], rtol=1e-5)


# --- options and consistency ----------------------------------------------------------

def test_with_the_options_off_the_model_is_the_papers_exactly(paper):
    explicit = replace(paper, brake_model="motor", build_down=False, static_ratio=1.5, **ROLL)
    plant = Winder(explicit)
    assert plant.states == Winder.states and plant.outputs == Winder.outputs
    running = steady_state(paper, paper.v2_max, SETPOINT)
    x = [*running.states().values()]
    x[2] += 100.0
    u = {"V": running.V + 1.0, "v2ref": running.v2ref - 2.0}
    integrator = Integrator(plant, DT, x=x)

    def equations_8_to_12(t, state, inputs):
        return list(winder_rates(plant.coefficients, *state, inputs["V"], inputs["v2ref"]))

    for k in range(300):
        x = rk4_step(equations_8_to_12, k * DT, x, DT, u)
        assert integrator.step(u) == x                            # bit for bit


def future_toml() -> str:
    """The documented parameter file with its commented future-work example switched on."""
    text = DEFAULT_PARAMS_PATH.read_text()
    head, marker, tail = text.partition("# --- The paper's future work")
    assert marker
    return head + marker + re.sub(r"(?m)^# (\w+ = )", r"\1", tail)


def test_load_params_reads_the_documented_future_work_example(tmp_path):
    path = tmp_path / "future.toml"
    path.write_text(future_toml())
    prm = load_params(path)
    assert (prm.brake_model, prm.build_down, prm.static_ratio) == ("friction", True, 1.25)
    assert prm.web_model == "slack"
    assert (prm.h, prm.rho, prm.width, prm.R_core, prm.J_core) == (1e-4, 800.0, 2.5, 0.3, 264.0)
    assert prm.h * prm.width == pytest.approx(prm.A)              # the web's own caliper
    assert load_params().paper_model                              # commented out: the paper
    plant = Winder(prm)
    assert plant.states[-2:] == ("R1", "slack") and "brake_slip" in plant.outputs


@pytest.mark.parametrize("edit, message", [
    ('brake_model = "friction"', None),
    ('brake_model = "disc"', "brake_model"),
    ("brake_model = 1.0", "'brake_model' must be a string"),
    ('web_model = "rope"', "web_model must be one of 'elastic', 'slack'"),
    ("web_model = true", "'web_model' must be a string"),
    ("build_down = 1", "'build_down' must be true or false"),
    ("static_ratio = 0.9", "static_ratio must be at least 1"),
    ("h = true", "'h' must be a number"),
    ("build_down = true", "build_down needs winder parameter"),
    ('build_down = true\nh = 1e-4\nrho = 800.0\nwidth = 2.5\nR_core = 1.0', "R_core"),
    ('build_down = true\nh = 1e-4\nrho = 800.0\nwidth = 2.5\nR_core = 0.3\nJ_core = 500.0',
     "J_core"),
    ('build_down = true\nh = 1e-4\nrho = 2000.0\nwidth = 2.5\nR_core = 0.3', "J1"),
    ("brake = 1.0", "unknown winder parameter 'brake'"),
])
def test_load_params_checks_the_options(tmp_path, edit, message):
    path = tmp_path / "params.toml"
    path.write_text(DEFAULT_PARAMS_PATH.read_text() + "\n" + edit + "\n")
    if message is None:
        assert load_params(path).brake_model == "friction"
    else:
        with pytest.raises(ValueError, match=message):
            load_params(path)


def test_the_batch_integrator_refuses_the_options(paper, friction, rolling):
    WinderBatch([paper])
    for prm in (friction, rolling, replace(paper, web_model="slack")):
        with pytest.raises(ValueError, match="paper's model only"):
            WinderBatch([paper, prm])
    data = tomllib.loads(future_toml())
    assert params_from_mapping(data).build_down


def test_the_scalar_form_covers_the_paper_the_friction_brake_and_the_slack_web(
        paper, friction, rolling):
    """The integrator's fast step is for the paper's model, the friction brake and the
    slack web (hybrid plants: their hooks frame each fast step); build-down takes the
    general path."""
    assert Winder(paper).scalar_rates() is not None and not Winder(paper).hybrid
    assert Winder(friction).scalar_rates() is not None and Winder(friction).hybrid
    for brake in (paper, friction):
        slack_web = Winder(replace(brake, web_model="slack"))
        assert slack_web.scalar_rates() is not None and slack_web.hybrid
    assert Winder(rolling).scalar_rates() is None
    assert Winder(replace(rolling, web_model="slack")).scalar_rates() is None


def test_the_friction_brakes_fast_step_is_its_general_step_bit_for_bit(friction):
    """Forward slip, a stop at zero, stick, a break-away backwards and a backward slip
    at negative gauge pressure, through the scalar step and through `derivatives`: the
    same states to the last bit, with two sub-steps."""
    top = steady_state(friction, 25.0, SETPOINT)

    def run(fast):
        plant = Winder(friction, initial=top.states())
        if not fast:
            plant.scalar_rates = lambda: None
        integrator = Integrator(plant, DT, substeps=2)
        trail = []
        for k in range(30000):
            V = 10.0 if k < 6000 else (0.5 if k < 15000 else (3.0 if k < 25000 else -1.0))
            v2ref = 25.0 if k < 2000 else (0.0 if k < 20000 else -0.5)
            trail.append((*integrator.step({"V": V, "v2ref": v2ref}), plant.slip))
        return trail

    fast = run(True)
    assert fast == run(False)
    assert {slip for *_, slip in fast} == {-1.0, 0.0, 1.0}


# --- slack web ----------------------------------------------------------------------

def steady_rolls(paper, **changes):
    """A slack-web winder whose rolls keep their speeds: no brake pressure, no damping,
    no windup torque (K_P = K_I = 0 and n = 0), and inertias so large that the web
    changes no speed by a bit. The span alone moves, so (10) and (10s) have closed forms."""
    return replace(paper, web_model="slack", B1=0.0, B2=0.0, K_P=0.0, K_I=0.0,
                   J1=1e30, J2=1e30, **changes)


def test_the_web_tension_is_that_of_the_web_length_and_never_negative():
    compliance = 4.0 / 1.25e6                                     # L/EA, m/N
    assert web_tension(500.0, 0.0, False, compliance) == 500.0    # taut: t1 itself
    assert web_tension(-3.0, 0.0, False, compliance) == 0.0       # gone slack in the step
    assert web_tension(0.0, 0.2, True, compliance) == 0.0         # slack
    assert web_tension(0.0, -1e-3, True, compliance) == pytest.approx(312.5, rel=1e-12)


def stepped(plant, u, n_steps, dt=DT, substeps=1):
    """The state after each of `n_steps` steps of `plant` with inputs `u` held."""
    integrator = Integrator(plant, dt, substeps=substeps)
    return np.array([integrator.step(u) for _ in range(n_steps)])


@pytest.mark.parametrize("t0", [0.0, 2500.0])
def test_a_slack_span_takes_up_the_difference_of_the_surface_speeds(paper, t0):
    """Unwind 2.0 m/s, windup 1.5 m/s, 0.25 m of slack: the slack grows by what enters
    less what leaves, v1·(1 − t0/EA) − v2 (0.5 m/s, with t0 = 2500 N 0.496 m/s), and the
    span carries no tension at all."""
    prm = steady_rolls(paper, t0=t0)
    plant = Winder(prm, initial={"v1": 2.0, "v2": 1.5, "slack": 0.25})
    assert plant.states[-1] == "slack"
    x = stepped(plant, {"V": 0.0, "v2ref": 1.5}, 500)            # 5 s
    rate = 2.0 * (1.0 - t0 / (prm.E * prm.A)) - 1.5
    assert rate == pytest.approx(0.5 if t0 == 0.0 else 0.496, rel=1e-12)
    t = DT * np.arange(1, 501)
    np.testing.assert_allclose(x[:, -1], 0.25 + rate * t, rtol=0, atol=1e-12)
    assert np.all(x[:, 2] == 0.0)                                 # exactly, every step
    assert np.all(x[:, 1] == 2.0) and np.all(x[:, 4] == 1.5)      # the rolls' speeds held


def test_a_taken_up_slack_span_goes_taut_and_follows_the_elastic_law(paper):
    """Unwind 1.5 m/s, windup 2.0 m/s, 0.1234 m of slack: taken up at T = 0.1234/0.5 =
    0.2468 s, inside the 25th step. From then on (10) with constant speeds has the closed
    form t1 = t_ss·(1 − exp(−v2·(t − T)/L)), t_ss = EA·(1 − v1/v2). The switch, at the end
    of the step, turns the overshoot of slack into tension by the linearisation (the taut
    span's L·(1 − t1/EA) of web), which misses the relaxation term −(v2/L)·t1 for the
    rest of that step: an error of at most t_ss·(v2·Δt/L)²/2."""
    prm = steady_rolls(paper)
    EA, L, v1, v2 = prm.E * prm.A, prm.L, 1.5, 2.0
    x = stepped(Winder(prm, initial={"v1": v1, "v2": v2, "slack": 0.1234}),
                {"V": 0.0, "v2ref": v2}, 1000)                    # 10 s
    t = DT * np.arange(1, 1001)
    T = 0.1234 / (v2 - v1)
    slack_steps = t < T
    assert np.count_nonzero(slack_steps) == 24
    np.testing.assert_allclose(x[slack_steps, -1], 0.1234 - (v2 - v1) * t[slack_steps],
                               rtol=0, atol=1e-12)
    assert np.all(x[slack_steps, 2] == 0.0)
    assert np.all(x[~slack_steps, -1] == 0.0) and np.all(x[~slack_steps, 2] > 0.0)
    t_ss = EA * (1.0 - v1 / v2)
    elastic = t_ss * (1.0 - np.exp(-v2 * (t[~slack_steps] - T) / L))
    bound = t_ss * (v2 * DT / L) ** 2 / 2.0                      # 3.9 N of 312.5 kN
    assert np.max(np.abs(x[~slack_steps, 2] - elastic)) <= bound
    assert x[-1, 2] == pytest.approx(t_ss * (1.0 - math.exp(-v2 * (10.0 - T) / L)), rel=1e-4)


def test_a_taut_span_driven_below_zero_tension_goes_slack(paper):
    """Unwind 2.0 m/s, windup 1.5 m/s, 5000 N: by (10) the tension would fall through
    zero at T0 = (L/v2)·ln(1 + t1(0)/|t_ss|), t_ss = EA·(1 − v1/v2) < 0, towards
    compression. The slack web goes slack there instead: t1 = 0 from then on and the
    slack grows as (v1 − v2)·(t − T0), to within (v1 − v2)·v2·Δt²/(2L) (the switch's
    linearisation, as above)."""
    prm = steady_rolls(paper)
    EA, L, v1, v2, start = prm.E * prm.A, prm.L, 2.0, 1.5, 5000.0
    x = stepped(Winder(prm, initial={"v1": v1, "v2": v2, "t1": start}),
                {"V": 0.0, "v2ref": v2}, 300)
    t = DT * np.arange(1, 301)
    t_ss = EA * (1.0 - v1 / v2)
    T0 = L / v2 * math.log(1.0 + start / -t_ss)                  # 0.0318 s
    taut = t < T0
    assert np.count_nonzero(taut) == 3
    elastic = t_ss + (start - t_ss) * np.exp(-v2 * t[taut] / L)
    np.testing.assert_allclose(x[taut, 2], elastic, rtol=1e-9)
    assert np.all(x[taut, -1] == 0.0)
    assert np.all(x[~taut, 2] == 0.0)
    bound = (v1 - v2) * v2 * DT ** 2 / (2.0 * L)
    assert np.max(np.abs(x[~taut, -1] - (v1 - v2) * (t[~taut] - T0))) <= bound
    # the elastic span, the paper's, goes into compression instead
    elastic_x = stepped(Winder(replace(prm, web_model="elastic"),
                               initial={"v1": v1, "v2": v2, "t1": start}),
                        {"V": 0.0, "v2ref": v2}, 300)
    assert elastic_x[-1, 2] < -0.9 * -t_ss * (1.0 - math.exp(-v2 * 2.9 / L))


def test_a_slack_web_cannot_push_the_resting_roll_backwards(paper, friction):
    """The production run's stop in miniature: the unwind stuck by the friction brake at
    the 2 V hold (static 540 N·m), 500 N in the web (450 N·m), and the windup's drive
    backing off at 0.2 m/s. The paper's elastic span goes into compression, whose web
    torque R1·t1 breaks the roll away backwards; a slack web goes slack, the roll stays
    at exactly 0 m/s, and the slack is the web the windup let out, the integral of −v2."""
    u = {"V": 2.0, "v2ref": -0.2}
    start = dict(steady_state(paper, 0.0, 500.0).states(), p=2.0 * paper.K_EP)
    elastic, _ = simulate(friction, start, u, 3000)               # 30 s
    assert elastic[:, 2].min() < -700.0 and elastic[:, 1].min() < -0.05
    slack_web = replace(friction, web_model="slack")
    slack, outputs = simulate(slack_web, start, u, 3000)
    assert np.all(slack[:, 1] == 0.0)                             # exactly, every step
    assert np.all(slack[:, 2] >= 0.0) and slack[-1, 2] == 0.0
    assert set(o["brake_slip"] for o in outputs) == {0.0}
    let_out = -np.sum(slack[:, 4]) * DT                           # ∫ −v2 dt, rectangles
    assert slack[-1, -1] == pytest.approx(let_out, rel=1e-2)
    assert slack[-1, -1] > 3.0


def test_a_slack_web_bounces_the_rolls_apart_as_a_spring_that_only_pulls(paper):
    """Both rolls coast (no brake, no damping, no windup torque), the windup 0.2 m/s
    faster, with 0.05 m of slack: it is taken up, the web acts as a spring between the
    roll masses m_j = J_j/R_j² (k = EA/L, reduced mass μ: ω = sqrt(k/μ) = 13.2 1/s) and,
    with (10)'s own loss term −(v2/L)·t1 (σ = v2/L), as a damped one: contact for half a
    period, π/ω_d with ω_d = sqrt(ω² − σ²/4); the web goes slack again as the tension
    returns to zero, which an elastic span would not (it would push), and the rolls part
    at e·0.2 m/s, e = exp(−(σ/2)·π/ω_d). The web forces are internal, so m1·v1 + m2·v2
    is conserved through every switch, and the rolls' kinetic energy plus the web's
    strain energy L·t1²/(2EA) never rises by more than a take-up step's strain energy,
    (EA/2L)·(|v2 − v1|·Δt)²."""
    prm = replace(paper, web_model="slack", B1=0.0, B2=0.0, K_P=0.0, K_I=0.0)
    x = stepped(Winder(prm, initial={"v1": 5.0, "v2": 5.2, "slack": 0.05}),
                {"V": 0.0, "v2ref": 0.0}, 200)                    # 2 s
    EA, L = prm.E * prm.A, prm.L
    m1, m2 = prm.J1 / prm.R1 ** 2, prm.J2 / prm.R2 ** 2
    momentum = m1 * x[:, 1] + m2 * x[:, 4]
    np.testing.assert_allclose(momentum, m1 * 5.0 + m2 * 5.2, rtol=1e-12)
    assert np.all(x[:, 2] >= 0.0)
    taut = np.flatnonzero(x[:, -1] == 0.0)
    assert np.array_equal(taut, np.arange(taut[0], taut[-1] + 1))     # one contact
    assert taut[0] == 24 and taut[-1] < 199                            # 0.05/0.2 = 0.25 s
    omega = math.sqrt(EA / L * (m1 + m2) / (m1 * m2))
    sigma = 5.1 / L                                                     # v2 ≈ 5.1 m/s
    omega_d = math.sqrt(omega ** 2 - sigma ** 2 / 4.0)
    assert abs(len(taut) * DT - math.pi / omega_d) <= 2 * DT           # 0.237 s
    restitution = math.exp(-sigma / 2.0 * math.pi / omega_d)           # 0.86
    assert x[-1, 1] - x[-1, 4] == pytest.approx(0.2 * restitution, rel=0.01)
    assert np.all(x[taut[-1] + 1:, 2] == 0.0)                          # parted for good
    energy = (0.5 * m1 * x[:, 1] ** 2 + 0.5 * m2 * x[:, 4] ** 2
              + L * x[:, 2] ** 2 / (2.0 * EA))
    take_up = EA / (2.0 * L) * (np.abs(x[1:, 4] - x[1:, 1]) * DT) ** 2
    assert np.all(np.diff(energy) <= take_up + 1e-12 * energy[0])


def test_the_slack_web_is_the_elastic_one_while_the_web_is_taut(paper, friction):
    """At top speed with disturbed tension and speed reference, the tension stays well
    above zero: the slack web's states are the elastic web's, bit for bit, and its slack
    stays exactly 0.0."""
    running = steady_state(paper, paper.v2_max, SETPOINT)
    start = dict(running.states(), t1=running.t1 + 100.0)
    u = {"V": running.V + 1.0, "v2ref": running.v2ref}
    for brake in (paper, friction):
        elastic, _ = simulate(brake, start, u, 2000)
        slack, _ = simulate(replace(brake, web_model="slack"), start, u, 2000)
        assert elastic[:, 2].min() > 700.0 and elastic[:, 2].max() > 1000.0
        assert np.array_equal(slack[:, :5], elastic) and np.all(slack[:, 5] == 0.0)


def test_the_slack_webs_fast_step_is_its_general_step_bit_for_bit(friction):
    """With the friction brake: a stop at top speed under full brake (the web goes slack
    as the windup stops first), a long standstill, restarts and a backward drive (which
    a slack web cannot pass on to the unwind: it never slips backwards); then a roll
    started backwards; through the scalar step and through `derivatives`, with two
    sub-steps: the same states to the last bit, every span and brake mode visited; with
    build-down too."""
    slack_web = replace(friction, web_model="slack")
    top = steady_state(slack_web, 25.0, SETPOINT).states()

    def run(params, fast, n_steps=20000, initial=top):
        plant = Winder(params, initial=initial)
        if not fast:
            plant.scalar_rates = lambda: None
        integrator = Integrator(plant, DT, substeps=2)
        trail = []
        for k in range(n_steps):
            V = 10.0 if k < 6000 else (0.5 if k < 12000 else (3.0 if k < 16000 else -1.0))
            v2ref = 25.0 if k < 1000 else (0.0 if k < 12000 else (2.0 if k < 16000 else -0.5))
            trail.append((*integrator.step({"V": V, "v2ref": v2ref}), plant.slip,
                          plant.span_slack))
        return trail

    fast = run(slack_web, True)
    assert fast == run(slack_web, False)
    assert {slip for *_, slip, _ in fast} == {0.0, 1.0}
    assert {slack for *_, slack in fast} == {False, True}
    assert min(state[2] for state in fast) >= 0.0 and min(state[1] for state in fast) >= 0.0
    backwards = {"v1": -0.5, "slack": 0.3, "p": 60e3}
    fast = run(slack_web, True, 3000, backwards)
    assert fast == run(slack_web, False, 3000, backwards)
    slips = [slip for *_, slip, _ in fast]
    forward = slips.index(1.0)                # stopped at zero, then pulled forward
    assert forward > 10 and set(slips[:forward]) == {-1.0} and -1.0 not in slips[forward:]
    assert min(state[2] for state in fast) >= 0.0
    rolling = replace(slack_web, build_down=True, **ROLL)
    assert run(rolling, True, 5000)[-1][-3] == run(rolling, False, 5000)[-1][-3]


@pytest.mark.parametrize("initial, message", [
    ({"t1": -1.0}, "t1 = -1.0 N"),
    ({"slack": -0.01}, "slack = -0.01 m"),
    ({"t1": 10.0, "slack": 0.01}, "t1 = 10.0 N, slack = 0.01 m"),
])
def test_a_slack_web_refuses_a_start_that_is_neither_taut_nor_slack(paper, initial, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        Winder(replace(paper, web_model="slack"), initial=initial)
    Winder(paper, initial={"t1": -1.0})                          # the elastic web: compression


def test_the_web_model_is_not_a_tunable_parameter(paper):
    plant = Winder(replace(paper, web_model="slack"))
    assert "web_model" not in plant.tunable_parameters()
    with pytest.raises(ValueError, match="web_model"):
        plant.check_parameters({"web_model": 1.0})


def test_the_production_run_turns_no_roll_backwards_and_never_slackens_the_web(tmp_path):
    """The project's default run (friction brake, slack web, the windup's holding brake):
    no roll ever turns backwards, the span never carries compression nor goes slack, and
    after the stop the windup stands at exactly 0 m/s on its holding brake while the
    unwind's brake holds the web's tension with at most a creep of millimetres per
    second (the E/P ramping to its hold voltage lets it slip; docs/winder.md)."""
    from st_runtime.scenario import run_scenario

    winder = Path(__file__).resolve().parent.parent / "programs" / "winder"
    text = (winder / "scenarios" / "production_run.toml").read_text(encoding="utf-8")
    assert text.count("[scenario]\n") == 1
    scenario = tmp_path / "production_run.toml"
    assert text.count("\nrecord = [") == 1
    scenario.write_text(text.replace(
        "\nrecord = [", '\nrecord = ["plant.v1", "plant.v2", "plant.t1", "plant.slack", '),
        encoding="utf-8")
    result = run_scenario(scenario, project_dir=winder)
    assert result.passed, [str(f) for f in result.failures]
    times = np.array(result.times)
    v1, v2, t1, slack = (np.array(result.samples[f"plant.{name}"], dtype=float)
                         for name in ("v1", "v2", "t1", "slack"))
    assert v1.min() == 0.0 and v2.min() == 0.0 and t1.min() == 0.0
    assert np.all(slack == 0.0)
    at_rest = times > 246.0           # the stop from 170 s ends at about 244 s
    assert np.all(v2[at_rest] == 0.0) and np.all(v1[at_rest] < 0.01)
    assert np.all(t1[at_rest] > 400.0)
