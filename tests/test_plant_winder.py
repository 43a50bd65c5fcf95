"""Numeric oracles for the winder plant and its RK4 integrator.

RK4 is checked against scipy's DOP853 at tight tolerance, against the span equation's
analytic solution, and for fourth-order convergence; the documented parameter set
against the paper's statements and its derived steady state; the batch integrator
against the scalar one; the stability report against a deliberately stiff web.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from plant.integrators import (RK4_MARGIN, Integrator, checked_integrator, jacobian,
                               rk4_batch, rk4_step, scalar_rk4, stability_report)
from plant.model import Plant
from plant.winder import (DEFAULT_PARAMS_PATH, Winder, WinderBatch, WinderParams, load_params,
                          span_tension_rate, steady_state, windup_speed_loop_poles)

DT = 0.010          # s, the paper's interrupt period
SETPOINT = 800.0    # N


@pytest.fixture(scope="module")
def params() -> WinderParams:
    return load_params()


@pytest.fixture(scope="module")
def running(params):
    """The documented operating point: top speed, 800 N."""
    return steady_state(params, params.v2_max, SETPOINT)


def disturbed_start(params, running):
    """A winder at the operating point with 100 N extra tension, and stepped inputs:
    +1 V on the E/P and a speed reference 2 m/s lower. Excites every mode."""
    start = dict(running.states(), t1=running.t1 + 100.0)
    u = {"V": running.V + 1.0, "v2ref": running.v2ref - 2.0}
    return Winder(params, initial=start), u


def reference(plant: Plant, x0, u, t_end):
    """The state at t_end by DOP853 at rtol 1e-10, inputs held."""
    sol = solve_ivp(lambda t, y: plant.derivatives(t, list(y), u), (0.0, t_end), x0,
                    method="DOP853", rtol=1e-10, atol=1e-9)
    assert sol.success
    return sol.y[:, -1]


def integrate(plant: Plant, u, t_end, dt, substeps=1):
    """The state at t_end by the fixed-step integrator."""
    integrator = Integrator(plant, dt, substeps=substeps)
    integrator.run(u, round(t_end / dt))
    assert integrator.t == pytest.approx(t_end)
    return np.array(integrator.x)


class SpanOnly(Plant):
    """A web span between two rolls held at constant speeds v1, v2 (inputs)."""

    states = ("t1",)
    inputs = ("v1", "v2")
    outputs = states

    def __init__(self, L, EA, t0, t1_start):
        self.params = (L, EA, t0)
        self.t1_start = t1_start

    def initial_state(self):
        return [self.t1_start]

    def derivatives(self, t, x, u):
        L, EA, t0 = self.params
        return [span_tension_rate(x[0], u["v1"], u["v2"], L, EA, t0)]


def test_rk4_step_is_the_papers_fourth_order_polynomial():
    # For dx/dt = λx, equations (3)-(7) give x1 = (1 + z + z²/2 + z³/6 + z⁴/24)·x0, z = λΔt.
    lam, dt = -3.0, 0.2
    z = lam * dt
    x1 = rk4_step(lambda t, x, u: [lam * x[0]], 0.0, [2.0], dt, {})
    assert x1[0] == pytest.approx(2.0 * (1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24), rel=1e-15)


def test_rk4_matches_dop853_on_the_winder(params, running):
    plant, u = disturbed_start(params, running)
    x0 = plant.initial_state()
    expected = reference(plant, x0, u, 3.0)
    got = integrate(plant, u, 3.0, DT)
    np.testing.assert_allclose(got, expected, rtol=1e-6)
    # the run did move: the tension is far from where it started
    assert abs(got[2] - x0[2]) > 10.0


def test_span_matches_its_analytic_solution():
    L, EA, t0 = 4.0, 1.25e6, 150.0
    v1, v2 = 24.98, 25.0
    t_inf = EA - v1 * (EA - t0) / v2
    span = SpanOnly(L, EA, t0, t1_start=0.0)
    integrator = Integrator(span, DT)
    u = {"v1": v1, "v2": v2}
    for _ in range(150):
        (t1,) = integrator.step(u)
        exact = t_inf + (0.0 - t_inf) * math.exp(-v2 * integrator.t / L)
        assert t1 == pytest.approx(exact, abs=1e-7 * t_inf)
    assert t1 == pytest.approx(t_inf, rel=0.01)      # 1.5 s is 9.4 time constants


def test_rk4_converges_at_fourth_order(params, running):
    plant, u = disturbed_start(params, running)
    t_end = 2.0
    expected = reference(plant, plant.initial_state(), u, t_end)
    scale = np.maximum(np.abs(expected), 1.0)
    errors = [np.max(np.abs(integrate(plant, u, t_end, dt) - expected) / scale)
              for dt in (0.04, 0.02, 0.01)]
    for coarse, fine in zip(errors, errors[1:]):
        assert 12.0 <= coarse / fine <= 20.0, errors


def test_documented_parameters_match_the_paper(params):
    assert params.tau_EP == 3.0
    assert params.L / params.v2_max == pytest.approx(0.160)       # span time constant at top speed
    assert params.J1 / params.B1 > 5 * 60.0                       # unwind time constant in minutes
    fast, slow = windup_speed_loop_poles(params)
    assert fast.imag == 0.0 and slow.imag == 0.0                  # overdamped
    assert -1.0 / fast.real == pytest.approx(1.0, rel=0.05)       # ≈ 1 s
    assert slow.real == pytest.approx(-params.K_I / params.K_P, rel=0.1)  # zero cancels it


def test_steady_state_is_an_equilibrium(params, running):
    # the numbers in winder_params.toml
    assert running.v1 == pytest.approx(24.984)
    assert running.n == pytest.approx(52.0)
    assert running.p == pytest.approx(180.722e3, rel=1e-5)
    assert running.V == pytest.approx(3.012, rel=1e-3)
    assert 1.0 < running.V < 5.0                                  # a few volts of 0..10 V
    with_t0 = replace(params, t0=120.0)
    for prm, v2, t1 in [(params, params.v2_max, SETPOINT), (params, 7.5, 1500.0),
                        (params, 0.0, SETPOINT), (with_t0, 12.0, 600.0)]:
        op = steady_state(prm, v2, t1)
        plant = Winder(prm, initial=op.states())
        rates = plant.derivatives(0.0, plant.initial_state(), op.inputs())
        assert rates == pytest.approx([0.0] * 5, abs=1e-6)
    # and it stays there
    plant = Winder(params, initial=running.states())
    x = integrate(plant, running.inputs(), 5.0, DT)
    np.testing.assert_allclose(x, plant.initial_state(), rtol=1e-10)


def test_batch_integrator_equals_scalar(params):
    sets = [params,
            replace(params, R1=0.6, J1=900.0),                   # a smaller parent roll
            replace(params, L=2.0, K_P=150.0, K_I=5.0),
            replace(params, t0=80.0, E=3.5e9, tau_EP=1.5)]
    ops = [steady_state(prm, speed, tension)
           for prm, speed, tension in zip(sets, (25.0, 10.0, 18.0, 3.0),
                                          (800.0, 600.0, 1000.0, 400.0))]
    X = np.array([[*op.states().values()] for op in ops])
    X[:, 2] += 50.0                                              # disturb every tension
    U = {"V": np.array([op.V + 0.5 for op in ops]), "v2ref": np.array([op.v2 + 1.0 for op in ops])}
    batch = WinderBatch(sets)
    scalars = [Integrator(Winder(prm), DT, x=list(row)) for prm, row in zip(sets, X)]
    for k in range(100):
        X = rk4_batch(batch.derivatives, k * DT, X, DT, U)
        for i, integrator in enumerate(scalars):
            integrator.step({"V": U["V"][i], "v2ref": U["v2ref"][i]})
    np.testing.assert_allclose(X, [integrator.x for integrator in scalars], rtol=1e-13)


def test_scalar_rk4_is_rk4_step_bit_for_bit(params):
    """The integrator's fast step (generated from the scalar derivative) gives exactly
    the numbers of the paper's RK4 through `derivatives`, over a run with changing
    inputs, also after a parameter change and with sub-steps."""
    plant = Winder(params)
    step = scalar_rk4(len(plant.states), plant.inputs)
    x = plant.initial_state()
    for k in range(3000):
        if k == 1500:
            plant.set_parameters({"K_EP": params.K_EP * 0.7, "J1": params.J1 * 1.3})
        u = {"V": 3.0 + math.sin(k / 40.0), "v2ref": min(25.0, 0.02 * k)}
        fast = step(*plant.scalar_rates(), x, u, DT)
        assert fast == rk4_step(plant.derivatives, 0.0, x, DT, u), k
        x = fast
    assert abs(x[2]) > 1.0                                        # the web is under tension
    fast, slow = Integrator(plant, DT, substeps=3, x=x), Integrator(plant, DT, substeps=3, x=x)
    slow_plant = Winder(plant.params)
    slow_plant.scalar_rates = lambda: None                        # the general path
    slow.plant = slow_plant
    for _ in range(50):
        assert fast.step({"V": 4.0, "v2ref": 20.0}) == slow.step({"V": 4.0, "v2ref": 20.0})


def test_jacobian_recovers_linear_terms(params, running):
    plant = Winder(params)
    J = jacobian(plant, list(running.states().values()), running.inputs())
    assert J[0, 0] == pytest.approx(-1.0 / params.tau_EP)
    assert J[2, 2] == pytest.approx(-running.v2 / params.L)      # the span's v2/L
    assert J[4, 4] == pytest.approx(-params.B2 / params.J2
                                    - params.R2 * params.K_TM * params.K_P / params.J2)


def test_stability_report_passes_the_documented_set(params, running):
    plant = Winder(params)
    report = stability_report(plant, list(running.states().values()), running.inputs(), DT)
    assert report.ok and report.suggested_substeps == 1
    assert report.lambda_dt < 0.2
    assert report.fastest > running.v2 / params.L                # the web mode beats L/v2


def test_stability_report_flags_a_stiff_web_and_substeps_fix_it(params, running):
    stiff = replace(params, L=0.01)                              # 1 cm of web: v2/L = 2500 1/s
    plant = Winder(stiff, initial=dict(running.states(), t1=running.t1 + 20.0))
    x0, u = plant.initial_state(), running.inputs()
    report = stability_report(plant, x0, u, DT)
    assert not report.ok and report.lambda_dt > RK4_MARGIN
    k = report.suggested_substeps
    assert report.lambda_dt / k <= RK4_MARGIN < report.lambda_dt / (k - 1)

    with pytest.warns(RuntimeWarning, match="sub-steps"):
        integrator, _ = checked_integrator(plant, DT, x0, u)
    assert integrator.substeps == k
    integrator.run(u, 20)
    expected = reference(plant, x0, u, 0.2)
    np.testing.assert_allclose(integrator.x, expected, rtol=1e-6)

    with np.errstate(all="ignore"):
        blown = integrate(plant, u, 0.2, DT)                     # no sub-steps: RK4 diverges
    assert not np.allclose(blown, expected, rtol=1e-3)          # (nan or far off)


def test_load_params_rejects_unknown_and_missing_keys(tmp_path):
    text = DEFAULT_PARAMS_PATH.read_text()
    unknown = tmp_path / "unknown.toml"
    unknown.write_text(text + "\nK_XY = 1.0\n")
    with pytest.raises(ValueError, match="K_XY"):
        load_params(unknown)
    missing = tmp_path / "missing.toml"
    missing.write_text("\n".join(line for line in text.splitlines()
                                 if not line.startswith("J2 ")))
    with pytest.raises(ValueError, match="J2"):
        load_params(missing)
    no_t0 = tmp_path / "no_t0.toml"
    no_t0.write_text("\n".join(line for line in text.splitlines() if not line.startswith("t0 ")))
    assert load_params(no_t0).t0 == 0.0
    wrong = tmp_path / "wrong.toml"
    wrong.write_text(text.replace("L = 4.0", 'L = "4 m"'))
    with pytest.raises(ValueError, match="'L'"):
        load_params(wrong)


def test_winder_outputs(params, running):
    plant = Winder(params, initial=running.states())
    out = plant.output(plant.initial_state(), running.inputs())
    assert set(out) == set(Winder.outputs)
    unwind_torque = params.R1 * SETPOINT - params.B1 * running.v1 / params.R1
    assert out["brake_torque"] == pytest.approx(unwind_torque)
    assert out["motor_command"] == pytest.approx(running.n)
    assert out["w2"] == pytest.approx(running.v2 / params.R2)
    with pytest.raises(ValueError, match="'x9'"):
        Winder(params, initial={"x9": 1.0})
