"""The paper winder: unwind brake, web span and PI-regulated windup, equations (8)-(12).

States, inputs and units (SI):

    p   Pa     unwind brake airbag pressure            V      V    E/P input (the regulator's D/A)
    v1  m/s    unwind surface speed                    v2ref  m/s  windup speed reference
    t1  N      web tension in the span
    n   A      windup speed regulator integral term
    v2  m/s    windup surface speed

The model, exactly as the paper writes it:

    (8)  E/P and airbags   dp/dt  = (K_EP/τ_EP)·V − p/τ_EP
    (9)  unwind roll       dv1/dt = −(B1/J1)·v1 + (R1²/J1)·t1 − (R1/J1)·K_TB·p
    (10) web span          dt1/dt = (v2/L)·(EA − t1) − (v1/L)·(EA − t0)
    (11) PI integral       dn/dt  = K_I·(v2ref − v2)
    (12) windup roll       dv2/dt = −(B2/J2)·v2 − (R2²/J2)·t1
                                    + (R2/J2)·K_TM·(K_P·(v2ref − v2) + n)

Speeds are surface speeds, so B_j is the viscous damping of the roll's rotation
(N·m·s/rad) and J_j its inertia (kg·m²); the brake torque is K_TB·p and the motor torque
K_TM·(K_P·(v2ref − v2) + n), the regulator output being a torque-producing current (A).
t0 is the tension of the web entering the span from the parent roll (the wound-in
tension), a parameter that defaults to 0.

By default R1 and J1 are operating-point parameters, as in the paper: the parent roll's
radius and inertia change far more slowly than any time constant of the model, so they
are entered per trial and held constant during it instead of being extra states. The
default brake is the paper's motor-like model (torque proportional to pressure whatever
the direction of motion), which the paper notes is inaccurate near zero speed, and the
default span (10) carries compression too. All can be switched (see "The paper's future
work" below; docs/winder.md says which model is for what).

Steady state. With constant inputs, every derivative is zero when
    (11)  v2 = v2ref;
    (10)  v2·(EA − t1) = v1·(EA − t0), so v1 = v2·(EA − t1)/(EA − t0): the unwind runs
          slower than the windup by the web strain; with t0 = 0, t1 = EA·(1 − v1/v2);
    (12)  n = (B2·v2 + R2²·t1)/(R2·K_TM), the motor current that carries the tension and
          damping torques (the proportional term is zero);
    (9)   p = (R1²·t1 − B1·v1)/(R1·K_TB), the brake carries the tension torque R1·t1 less
          the damping torque B1·v1/R1;
    (8)   V = p/K_EP, the E/P voltage the tension regulator must settle at.
`steady_state` evaluates these for a speed and a tension.

The paper's future work (options of WinderParams; the defaults are the paper's model)
-------------------------------------------------------------------------------------
Unwind build-down, `build_down = True`: R1 is a sixth state and J1 a function of it.
The web, of thickness h, leaves the roll at the surface speed v1, so the roll's end face
π·(R1² − R_core²) loses h·v1 of area per second:

    (13) dR1/dt = −h·v1/(2π·R1)         for constant v1: R1(t) = sqrt(R1(0)² − h·v1·t/π)

The roll is a hollow cylinder of paper (density ρ, width w) on a spool of inertia J_core:

         J1(R1) = J_core + (π/2)·ρ·w·(R1⁴ − R_core⁴)

The paper's (9) is Newton's law for a constant J1. With J1 varying, the roll is an open
system: the rate of change of its angular momentum J1·ω1 is the torque on it less the
angular momentum the leaving web carries away, which leaves at radius R1 with speed v1
at the mass rate ṁ = ρ·w·h·v1:

    d(J1·ω1)/dt = J1·dω1/dt + ω1·dJ1/dt = R1·t1 − B1·ω1 − T_B − ṁ·R1·v1

From J1(R1) and (13), dJ1/dt = 2π·ρ·w·R1³·dR1/dt = −ṁ·R1², so ω1·dJ1/dt = −ṁ·R1·v1.
The dJ1/dt term is therefore included, and it cancels the outflow term exactly:

         J1(R1)·dω1/dt = R1·t1 − B1·ω1 − T_B

the leaving paper takes its own angular momentum with it and does not speed up or slow
down the rest of the roll. (Writing d(J1·ω1)/dt = torque for the roll alone, without the
outflow, is a common slip and not a small one: ω1·|dJ1/dt| = ρ·w·h·R1·v1² is 112 N·m at
top speed for the documented roll, 17 % of the brake torque, and would spin the roll up
as it loses mass.) The state is the surface speed v1 = R1·ω1, both factors varying:

    dv1/dt = R1·dω1/dt + ω1·dR1/dt, with ω1 = v1/R1 and (13):
    (9')  dv1/dt = −(B1/J1)·v1 + (R1²/J1)·t1 − (R1/J1)·T_B − h·v1²/(2π·R1²),  J1 = J1(R1)

The last, kinematic term is the one that is tiny (0.012 m/s² at top speed): at constant
spin the surface slows as the radius shrinks. To hold v1 the net torque must spin the
roll up by J1·h·v1²/(2π·R1³), so the brake pressure that holds tension t1 at radius R1 is

    p = (R1·t1 − B1·v1/R1 − J1(R1)·h·v1²/(2π·R1³))/K_TB          (`build_down_pressure`)

nearly proportional to R1: the slowly decreasing pressure of the paper's figure 10 that
its constant-R1 model (figure 11) could not show. An empty roll (R1 at R_core) stays at
R_core: the web's tail leaving the spool is not modelled.

Friction brake, `brake_model = "friction"`: the pads on the drum make a torque of
magnitude K_TB·p⁺ (p⁺ = max(p, 0): a negative gauge pressure presses nothing) that can
only oppose motion. With the web torque at rest R1·t1 (the damping torque is zero there):

    slipping, v1 ≠ 0:  T_B = sgn(v1)·K_TB·p⁺                    in (9) or (9')
    at rest,  v1 = 0:  stick (v1 = 0, dv1/dt = 0, the brake carries T_B = R1·t1)
                       while |R1·t1| ≤ static_ratio·K_TB·p⁺, else slip toward sgn(R1·t1)

While v1 > 0 and p ≥ 0 this is the paper's torque K_TB·p to the last bit.

Integration: a stick/slip state machine at step boundaries, not a smooth law. The
integrator calls `begin_step` at the start of every (sub-)step: v1 > 0 slips forward,
v1 < 0 backward, v1 == 0.0 (exactly) sticks or breaks away by the test above. All four
RK4 stages of the step use that mode, so RK4 never integrates across a switch; in stick
dv1/dt and dR1/dt are 0.0, so v1 stays exactly 0.0. `end_step` looks at the state at the
end of the step: a slip that carried v1 through zero (v1 now against the slip direction),
which the friction would have stopped at zero, sets v1 = 0.0, and the next step start
decides again. The stop is placed at the end of the step in which it happens (a velocity
error of at most |dv1/dt|·Δt, never a reversal), a stuck roll breaks away at the first
step start at which the web torque exceeds the capacity (at most one step late), and a
zero crossing is always followed by a stick decision, never by a reversed kinetic torque:
no chatter. The mode is a function of the state alone (v1 == 0.0 means at rest), so an
integrator may start from any state. Derivatives called outside an `Integrator` (a
Jacobian, scipy) use the mode last decided.

Why not a smooth sgn (tanh) or the Karnopp band: docs/winder.md, "Hybrid modes".

Slack web, `web_model = "slack"`: (10) is the linearised mass balance of a span holding
L·(1 − t1/EA) of unstretched web, and it holds in compression too: with the unwind
stuck and the windup backing off, t1 goes negative and the web pushes both rolls, which
paper cannot. A slack span carries no tension; the state slack (m), the unstretched web
in it beyond a taut span's L, grows by what enters less what leaves:

    taut,  slack = 0:   dt1/dt by (10),            d(slack)/dt = 0
    slack, slack > 0:   dt1/dt = 0 (t1 = 0),  (10s) d(slack)/dt = v1·(1 − t0/EA) − v2

One length q = t1 − slack·EA/L covers both, dq/dt = (10) at the tension max(q, 0):
continuous in the state, with a kink, not a switch, where the web goes slack or taut.
So the mode only says which state carries q. `begin_step` takes the span as slack when
slack > 0.0, else taut, for all four RK4 stages; each stage puts dq/dt into that state
and gives the rolls `web_tension`, max(q, 0) of the stage's state (t1 in a stage that
overshot into compression is 0; slack in a stage that overshot into the take-up is its
tension); `end_step` turns a t1 below zero into slack = −t1·L/EA, t1 = 0.0, and a slack
below zero into t1 = −slack·EA/L, slack = 0.0. So t1 ≥ 0 at every step end, and while
t1 stays > 0 the slack web is the elastic one to the last bit. (Switching at step ends
alone, the stages feeling no tension until the step after the take-up, placed each
snap a step late: 4.7 kN off a 46 kN snap at 10 ms against 45 N this way.)

Windup holding brake, `windup_brake = True` (a drive's motor holding brake, not in the
paper): one more input, brake2, the PLC's brake output (1 releases the brake; 0, or a PLC
in STOP, closes it: a holding brake is closed when de-energised; released at brake2 ≥
0.5). Released, the windup is (11)-(12) to the last bit. Closed, the drive is off (OFF1:
brake closed, pulses off, no motor torque) and the brake's torque T2_hold at the drum
opposes motion; the only other load is the web torque R2·t1 (the slack web's max(q, 0)):

    turning, v2 ≠ 0:  (12b) dv2/dt = −(B2/J2)·v2 − (R2²/J2)·t1 − sgn(v2)·(R2/J2)·T2_hold
    at rest,  v2 = 0:  stick (dv2/dt = 0, the brake holding −R2·t1)
                       while |R2·t1| ≤ T2_hold, else slip toward −sgn(t1)
    (11b) n = R2·t1/K_TM (0 if K_TM = 0): the drive presets its speed integral to the
          current that holds the present web torque at standstill (the load-torque preset
          for a bumpless brake release); dn/dt = 0 within a step, n is set at its ends.

At the release the motor takes the load over with no jolt: at rest with v2ref = 0,
(12) is (R2/J2)·(K_TM·n − R2·t1) = 0. Integrated as the friction brake is: `begin_step`
reads brake2 and, if closed, decides stick or slip from the state and presets n;
`end_step` stops at exactly 0.0 a windup that slipped through zero and presets n again.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields, replace

import numpy as np

from plant.model import Plant
from plant.winder_parameters import (BRAKE_MODELS, DEFAULT_PARAMS_PATH,  # noqa: F401
                                     FIELD_KINDS, J1_TOLERANCE, PAPER_NUMBERS,
                                     ROLL_GEOMETRY, WEB_MODELS, WinderParams, load_params,
                                     params_from_mapping, params_mapping)


BRAKE2_RELEASED = 0.5
"""The input brake2 at and above which the windup brake is released (a PLC's digital
output gives 1.0 or 0.0)."""


def span_tension_rate(t1, v1, v2, L, EA, t0):
    """dt1/dt of a web span, equation (10): (v2/L)·(EA − t1) − (v1/L)·(EA − t0), in N/s.

    Mass flow: web enters at v1 with tension t0 and leaves at v2 with tension t1. Works on
    floats and, element by element, on numpy arrays.
    """
    return v2 / L * (EA - t1) - v1 / L * (EA - t0)


def web_tension(t1: float, slack: float, span_slack: bool, compliance: float) -> float:
    """The tension (N) of a slack web at a stage of an RK4 step: max(q, 0) of the web
    length's elastic tension q, which is t1 in a step that started taut (slack = 0) and
    −slack/compliance in one that started slack (t1 = 0); `compliance` is L/EA (m/N).

    Continuous in the state: where the stage has taken the span through zero, the
    tension is 0 (gone slack) or the take-up's own (taut again), not a switch.
    """
    if span_slack:
        return -slack / compliance if slack < 0.0 else 0.0
    return t1 if t1 > 0.0 else 0.0


def radius_rate(R1: float, v1: float, h: float, R_core: float) -> float:
    """dR1/dt of the unwinding parent roll, equation (13): −h·v1/(2π·R1), in m/s.

    Web of thickness `h` (m) leaving at surface speed `v1` (m/s) takes h·v1 of area off
    the roll's end face per second. An empty roll (R1 at or below `R_core`) loses no more
    radius; a roll turning backwards (v1 < 0) winds the web back on.
    """
    if v1 > 0.0 and R1 <= R_core:
        return 0.0
    return -h * v1 / (2.0 * math.pi * R1)


def radius_at(R1_start: float, v1: float, h: float, t: float) -> float:
    """R1 (m) after `t` s of unwinding at constant surface speed `v1`: the solution of (13),
    R1(t) = sqrt(R1(0)² − h·v1·t/π) (the end-face area falls linearly)."""
    return math.sqrt(R1_start ** 2 - h * v1 * t / math.pi)


def unwind_inertia(params: WinderParams, R1: float) -> float:
    """J1(R1) = J_core + (π/2)·ρ·w·(R1⁴ − R_core⁴), in kg·m² (needs the roll geometry).

    Below R_core the roll is the empty spool, J_core.
    """
    return params.spool_inertia + params.paper_inertia(max(R1, params.R_core))


def build_down_pressure(params: WinderParams, R1: float, v1: float, t1: float) -> float:
    """The brake pressure (Pa) that holds tension `t1` (N) and surface speed `v1` (m/s)
    while the roll builds down through radius `R1` (m):

        p = (R1·t1 − B1·v1/R1 − J1(R1)·h·v1²/(2π·R1³))/K_TB

    from (9') with dv1/dt = 0: the brake carries the web torque less the damping torque
    and less the torque that spins the shrinking roll up to keep its surface speed. With
    negligible damping and spin-up it is R1·t1/K_TB, proportional to R1.
    """
    prm = params
    spin_up = unwind_inertia(prm, R1) * prm.h * v1 ** 2 / (2.0 * math.pi * R1 ** 3)
    return (R1 * t1 - prm.B1 * v1 / R1 - spin_up) / prm.K_TB


def windup_brake_slip(v2: float, t1: float, R2: float, T2_hold: float) -> float:
    """The closed windup brake's mode for a step that starts at (v2, t1).

    Returns +1.0 (slipping forward), −1.0 (slipping backward) or 0.0 (stuck). A turning
    windup slips in its direction of motion; one at rest (v2 exactly 0.0) sticks while
    the web torque R2·t1 is within T2_hold, and otherwise slips the way the web pulls
    (backwards under tension).
    """
    if v2 > 0.0:
        return 1.0
    if v2 < 0.0:
        return -1.0
    web_torque = R2 * t1
    if abs(web_torque) <= T2_hold:
        return 0.0
    return -1.0 if web_torque > 0.0 else 1.0


def friction_slip(v1: float, t1: float, p: float, R1: float, K_TB: float,
                  static_ratio: float) -> float:
    """The friction brake's mode for a step that starts at (v1, t1, p, R1).

    Returns +1.0 (slipping forward), −1.0 (slipping backward) or 0.0 (stuck). A moving
    roll slips in its direction of motion; a roll at rest (v1 exactly 0.0) sticks while
    the web torque R1·t1 is within the static capacity static_ratio·K_TB·max(p, 0), and
    otherwise breaks away in the direction the web pulls.
    """
    if v1 > 0.0:
        return 1.0
    if v1 < 0.0:
        return -1.0
    web_torque = R1 * t1
    if abs(web_torque) <= static_ratio * K_TB * max(p, 0.0):
        return 0.0
    return 1.0 if web_torque > 0.0 else -1.0


@dataclass(frozen=True, slots=True)
class WinderCoefficients:
    """The parameter groups of equations (8)-(12), computed once per parameter set.

    Speed: the derivative runs four times per RK4 step, so the ratios are divided out
    once here instead of on every call. Each field is a float, or for a batch
    (`stacked`) an array of shape (n_sets,).
    """

    kep_over_tau: float    # K_EP/τ_EP     Pa/(V·s)
    inv_tau: float         # 1/τ_EP        1/s
    b1_over_j1: float      # B1/J1         1/s
    r1sq_over_j1: float    # R1²/J1        m/(N·s²)
    r1ktb_over_j1: float   # R1·K_TB/J1    m/(Pa·s²)
    L: float               # L             m
    EA: float              # E·A           N
    t0: float              # t0            N
    K_I: float             # K_I           A/m
    K_P: float             # K_P           A·s/m
    b2_over_j2: float      # B2/J2         1/s
    r2sq_over_j2: float    # R2²/J2        m/(N·s²)
    r2ktm_over_j2: float   # R2·K_TM/J2    m/(A·s²)
    compliance: float      # L/(E·A)       m/N
    r2hold_over_j2: float  # R2·T2_hold/J2 m/s²  (0.0 without the windup brake)
    r2_over_ktm: float     # R2/K_TM       A/N   (0.0 for a motor without torque)

    @classmethod
    def of(cls, prm: WinderParams) -> WinderCoefficients:
        """The coefficients of one parameter set."""
        hold = prm.T2_hold or 0.0
        return cls(r2hold_over_j2=prm.R2 * hold / prm.J2,
                   r2_over_ktm=prm.R2 / prm.K_TM if prm.K_TM else 0.0,
                   kep_over_tau=prm.K_EP / prm.tau_EP, inv_tau=1.0 / prm.tau_EP,
                   b1_over_j1=prm.B1 / prm.J1, r1sq_over_j1=prm.R1 ** 2 / prm.J1,
                   r1ktb_over_j1=prm.R1 / prm.J1 * prm.K_TB, L=prm.L, EA=prm.EA, t0=prm.t0,
                   K_I=prm.K_I, K_P=prm.K_P, b2_over_j2=prm.B2 / prm.J2,
                   r2sq_over_j2=prm.R2 ** 2 / prm.J2, r2ktm_over_j2=prm.R2 / prm.J2 * prm.K_TM,
                   compliance=prm.L / prm.EA)

    @classmethod
    def stacked(cls, sets: Sequence[WinderParams]) -> WinderCoefficients:
        """The coefficients of several parameter sets, each field an array over the sets."""
        each = [cls.of(prm) for prm in sets]
        return cls(**{f.name: np.array([getattr(c, f.name) for c in each])
                      for f in fields(cls)})


def winder_rates(c: WinderCoefficients, p, v1, t1, n, v2, V, v2ref):
    """(dp/dt, dv1/dt, dt1/dt, dn/dt, dv2/dt), equations (8)-(12).

    Works on floats (one machine) and on numpy arrays of shape (n_sets,) (a batch), so
    the equations are written once for both.
    """
    error = v2ref - v2
    motor_command = c.K_P * error + n
    # Speed: (10) written out as span_tension_rate computes it, operation for operation,
    # which saves a call in each of the four RK4 stages.
    return (c.kep_over_tau * V - c.inv_tau * p,                                   # (8)
            -c.b1_over_j1 * v1 + c.r1sq_over_j1 * t1 - c.r1ktb_over_j1 * p,       # (9)
            v2 / c.L * (c.EA - t1) - v1 / c.L * (c.EA - c.t0),                    # (10)
            c.K_I * error,                                                        # (11)
            -c.b2_over_j2 * v2 - c.r2sq_over_j2 * t1 + c.r2ktm_over_j2 * motor_command)  # (12)


class Winder(Plant):
    """The simplified winder of the paper's figure 6 as a plant, equations (8)-(12).

    `initial` maps state names to their values at time zero (unnamed states start at
    0, i.e. the machine at rest with a slack-free web); `steady_state(...).states()`
    gives a running start.

    With the paper's options (the defaults) the states and outputs are the class
    attributes below. `params.build_down` adds the state R1 (its initial value defaults
    to params.R1) and the output J1; `params.brake_model == "friction"` makes the plant
    hybrid (stick/slip decided in `begin_step`) and adds the output brake_slip (+1, −1
    slipping forward/backward, 0 stuck); `params.web_model == "slack"` makes it hybrid
    too (taut or slack decided in `begin_step`) and adds the last state, slack (m);
    `params.windup_brake` adds the input brake2 and the outputs brake2_torque and
    brake2_slip (hybrid: closed or released, stick or slip decided in `begin_step`). See
    the module docstring for the equations.
    """

    states = ("p", "v1", "t1", "n", "v2")
    inputs = ("V", "v2ref")
    outputs = states + ("brake_torque", "motor_command", "motor_torque", "w1", "w2")

    def __init__(self, params: WinderParams, initial: Mapping[str, float] | None = None):
        self.params = params
        self.coefficients = WinderCoefficients.of(params)
        self._scalar = None    # see scalar_rates
        self.friction = params.brake_model == "friction"
        self.build_down = params.build_down
        self.slack_web = params.web_model == "slack"
        self.windup_brake = params.windup_brake
        # The integrator frames the scalar fast step (see scalar_rates) with begin_step
        # and end_step: the friction brake's stick/slip decision and its stop at zero, the
        # span's taut/slack decision and its switch when t1 or the slack reaches zero, the
        # windup brake's the same and the drive's integrator preset.
        self.hybrid = self.friction or self.slack_web or self.windup_brake
        # The windup brake for the present step: closed or released (derivatives called
        # outside an integrator see it released until a step decides), and while closed
        # its mode (see `windup_brake_slip`).
        self.brake2_closed = False
        self.slip2 = 0.0
        extra_outputs = ()
        if self.build_down:
            self.states = Winder.states + ("R1",)
            extra_outputs += ("J1",)
            initial = {"R1": params.R1, **(initial or {})}
        if self.slack_web:
            self.states = self.states + ("slack",)
        if self.friction:
            extra_outputs += ("brake_slip",)
        if self.windup_brake:
            self.inputs = Winder.inputs + ("brake2",)
            extra_outputs += ("brake2_torque", "brake2_slip")
            # The brake-less model's scalar form, which the windup brake's wraps.
            self._drive_rates = self._friction_rates if self.friction else winder_rates
        if not params.paper_model:
            self.outputs = self.states + Winder.outputs[len(Winder.states):] + extra_outputs
            # Chosen once here, not tested on every call: the paper's model keeps its own
            # derivative untouched (and as fast as it was).
            self.derivatives = self._future_derivatives
        self._initial = self.state_vector(initial or {})
        # The friction brake's mode for the present step (see `friction_slip`); always
        # 0.0 with the motor model.
        self.slip = self._slip_of(self._initial)
        self.span_slack = False     # the span's mode for the present step: slack or taut
        if self.slack_web:
            t1, slack = self._initial[2], self._initial[-1]
            if t1 < 0.0 or slack < 0.0 or (t1 > 0.0 and slack > 0.0):
                raise ValueError(f"a slack web starts taut (t1 >= 0, slack = 0) or slack "
                                 f"(t1 = 0, slack > 0), not t1 = {t1} N, slack = {slack} m")
            self.span_slack = slack > 0.0

    def initial_state(self) -> list[float]:
        """The state at time zero, ordered as `states`."""
        return list(self._initial)

    def tunable_parameters(self) -> tuple[str, ...]:
        """Every numeric parameter; not brake_model, web_model, build_down and
        windup_brake, which choose the model's states and equations when it is built."""
        return tuple(f.name for f in fields(self.params) if f.name not in FIELD_KINDS)

    def check_parameters(self, changes: Mapping[str, float]) -> None:
        """Unknown names and values the parameter set refuses raise ValueError."""
        self._changed(changes)

    def set_parameters(self, changes: Mapping[str, float]) -> None:
        """New parameter values (e.g. a lower E/P gain, a heavier roll) from now on."""
        self.params = self._changed(changes)
        self.coefficients = WinderCoefficients.of(self.params)

    def _changed(self, changes: Mapping[str, float]) -> WinderParams:
        super().check_parameters(changes)
        return replace(self.params, **{k: float(v) for k, v in changes.items()})

    def scalar_rates(self):
        """`winder_rates` with the present coefficients for the paper's model,
        `_friction_rates` for the friction brake, `_slack_web_rates` for the slack web,
        wrapped by `_windup_brake_rates` (or its slack web form) for the windup brake
        (hybrid plants: the integrator calls begin_step and end_step around each step);
        None with build-down, which takes the general path."""
        # The pair made when the coefficients change, not at every integrator step; the
        # options that decide the model are fixed when the plant is built.
        if self.build_down:
            return None
        if self._scalar is None or self._scalar[1] is not self.coefficients:
            rates = (self._slack_web_rates if self.slack_web else
                     self._friction_rates if self.friction else winder_rates)
            if self.windup_brake:
                rates = (self._windup_brake_slack_web_rates if self.slack_web
                         else self._windup_brake_rates)
            self._scalar = (rates, self.coefficients)
        return self._scalar

    def _slack_web_rates(self, c: WinderCoefficients, p, v1, t1, n, v2, slack, V, v2ref):
        """The brake model's rates at the slack web's tension, with the span's length in
        the state `begin_step` chose: the same numbers, bit for bit, as
        `_future_derivatives` without build-down."""
        span_slack = self.span_slack
        tension = web_tension(t1, slack, span_slack, c.compliance)
        rates = winder_rates(c, p, v1, tension, n, v2, V, v2ref)
        if (self.slip != 1.0 or p < 0.0) and self.friction:     # not slipping forward
            rates = (rates[0], self._friction_v1_rate(c, v1, tension, p), *rates[2:])
        if span_slack:                                 # (10s): t1 stays 0, slack moves
            return (rates[0], rates[1], 0.0, rates[3], rates[4], -c.compliance * rates[2])
        return rates + (0.0,)                          # (10), slack stays 0

    def _friction_rates(self, c: WinderCoefficients, p, v1, t1, n, v2, V, v2ref):
        """`winder_rates` with the friction brake in the mode `begin_step` fixed: the
        same numbers, bit for bit, as `_future_derivatives` without build-down."""
        rates = winder_rates(c, p, v1, t1, n, v2, V, v2ref)
        if self.slip == 1.0 and p >= 0.0:
            return rates          # slipping forward: the paper's torque K_TB·p exactly
        return (rates[0], self._friction_v1_rate(c, v1, t1, p), rates[2], rates[3], rates[4])

    def _friction_v1_rate(self, c: WinderCoefficients, v1, t1, p):
        """dv1/dt by (9) with the friction brake in the present mode, for every mode but
        slipping forward at p >= 0 (where it is winder_rates' own)."""
        slip = self.slip
        if slip:
            return (-c.b1_over_j1 * v1 + c.r1sq_over_j1 * t1                          # (9)
                    - c.r1ktb_over_j1 * (slip * max(p, 0.0)))
        return 0.0                                                   # stuck: v1 stays 0

    def _windup_brake_rates(self, c: WinderCoefficients, p, v1, t1, n, v2, V, v2ref,
                            brake2):
        """The brake-less model's rates with the windup brake as `begin_step` decided
        (brake2 is read there): the same numbers, bit for bit, as `_future_derivatives`
        without build-down."""
        rates = self._drive_rates(c, p, v1, t1, n, v2, V, v2ref)
        if self.brake2_closed:                         # (11b), (12b)
            return (rates[0], rates[1], rates[2], 0.0, self._braked_v2_rate(c, v2, t1))
        return rates

    def _windup_brake_slack_web_rates(self, c: WinderCoefficients, p, v1, t1, n, v2,
                                      slack, V, v2ref, brake2):
        """`_slack_web_rates` with the windup brake as `begin_step` decided: the same
        numbers, bit for bit, as `_future_derivatives` without build-down."""
        rates = self._slack_web_rates(c, p, v1, t1, n, v2, slack, V, v2ref)
        if self.brake2_closed:                         # (11b), (12b)
            tension = web_tension(t1, slack, self.span_slack, c.compliance)
            return (rates[0], rates[1], rates[2], 0.0,
                    self._braked_v2_rate(c, v2, tension), rates[5])
        return rates

    def _braked_v2_rate(self, c: WinderCoefficients, v2, tension):
        """dv2/dt with the windup brake closed, (12b): no motor torque, the brake's
        T2_hold against the motion, or 0.0 while it holds the windup at rest."""
        slip = self.slip2
        if slip:
            return -c.b2_over_j2 * v2 - c.r2sq_over_j2 * tension - slip * c.r2hold_over_j2
        return 0.0                                                   # stuck: v2 stays 0

    def derivatives(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """dx/dt of equations (8)-(12); `u` holds V (V) and v2ref (m/s)."""
        p, v1, t1, n, v2 = x
        return list(winder_rates(self.coefficients, p, v1, t1, n, v2, u["V"], u["v2ref"]))

    def output(self, x: list[float], u: Mapping[str, float]) -> dict[str, float]:
        """The states plus brake torque (N·m), windup motor command (A) and torque (N·m),
        and the roll angular speeds w1, w2 (rad/s); with build-down also J1 (kg·m²), with
        the friction brake also brake_slip (the slack web's slack is a state), with the
        windup brake also brake2_torque (N·m) and brake2_slip.

        The brake torque is positive when it retards forward motion; a stuck friction
        brake reports the torque it holds, R1·t1. The windup brake's likewise: 0 released,
        ±T2_hold slipping, −R2·t1 holding the windup against the web (brake2_slip is +1,
        −1 while the closed brake slips, 0 while it holds or is released); while it is
        closed the drive is off, so the motor command and torque are 0.
        """
        prm = self.params
        p, v1, t1, n, v2 = x[:5]
        R1 = x[5] if self.build_down else prm.R1
        command = prm.K_P * (u["v2ref"] - v2) + n
        brake_torque = prm.K_TB * p
        out = {"p": p, "v1": v1, "t1": t1, "n": n, "v2": v2}
        if self.build_down:
            out["R1"] = R1
        if self.slack_web:
            out["slack"] = x[-1]
        if self.friction:
            slip = self._slip_of(x)
            brake_torque = slip * prm.K_TB * max(p, 0.0) if slip else R1 * t1
        out.update({"brake_torque": brake_torque, "motor_command": command,
                    "motor_torque": prm.K_TM * command, "w1": v1 / R1, "w2": v2 / prm.R2})
        if self.build_down:
            out["J1"] = unwind_inertia(prm, R1)
        if self.friction:
            out["brake_slip"] = slip
        if self.windup_brake:
            slip2, torque2 = 0.0, 0.0
            if u["brake2"] < BRAKE2_RELEASED:
                out["motor_command"] = out["motor_torque"] = 0.0
                slip2 = windup_brake_slip(v2, t1, prm.R2, prm.T2_hold)
                torque2 = slip2 * prm.T2_hold if slip2 else -prm.R2 * t1
            out["brake2_torque"], out["brake2_slip"] = torque2, slip2
        return out

    def _slip_of(self, x: Sequence[float]) -> float:
        """The friction brake's mode for a step starting at state `x` (0.0 for the motor)."""
        if not self.friction:
            return 0.0
        prm = self.params
        R1 = x[5] if self.build_down else prm.R1
        return friction_slip(x[1], x[2], x[0], R1, prm.K_TB, prm.static_ratio)

    def begin_step(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """Fix the friction brake's stick/slip mode and the span's taut/slack mode for
        the step starting at `x`."""
        if self.friction:
            # Speed: a roll turning forward (nearly every step) slips forward without the
            # call; `_slip_of` decides the rest.
            self.slip = 1.0 if x[1] > 0.0 else self._slip_of(x)
        if self.slack_web:
            self.span_slack = x[-1] > 0.0
        if self.windup_brake:
            self.brake2_closed = u["brake2"] < BRAKE2_RELEASED
            if self.brake2_closed:
                self.slip2 = windup_brake_slip(x[4], x[2], self.params.R2,
                                               self.params.T2_hold)
                x = self._preset_integral(x)
        return x

    def _preset_integral(self, x: list[float]) -> list[float]:
        """`x` with the drive's integral n preset to R2·t1/K_TM, (11b)."""
        x = list(x)
        x[3] = self.coefficients.r2_over_ktm * x[2]
        return x

    def end_step(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """Stop the unwind at exactly zero speed if it slipped through zero in the step;
        move the span's length q to the other state if t1 or the slack passed zero.

        The friction torque reverses with the motion, so it cannot carry the roll past
        zero: the roll stopped inside the step. A t1 below zero is −t1·L/EA of slack, a
        slack below zero −slack·EA/L of tension (the same q). A closed windup brake
        stops a windup that slipped through zero, and the drive's integral is preset to
        the tension at the step's end. The next `begin_step` decides the modes.
        """
        if self.slip and x[1] * self.slip < 0.0:
            x = list(x)
            x[1] = 0.0
        if self.slack_web:
            if self.span_slack:
                if x[-1] < 0.0:
                    x = list(x)
                    x[2], x[-1] = -x[-1] / self.coefficients.compliance, 0.0
            elif x[2] < 0.0:
                x = list(x)
                x[2], x[-1] = 0.0, -x[2] * self.coefficients.compliance
        if self.brake2_closed:
            x = self._preset_integral(x)
            if x[4] * self.slip2 < 0.0:
                x[4] = 0.0
        return x

    def _future_derivatives(self, t: float, x: list[float], u: Mapping[str, float]
                            ) -> list[float]:
        """dx/dt with the build-down state, the friction brake, the slack web and/or
        the windup brake, (8)-(13), (9'), (10s), (11b) and (12b).

        (8), (11), (12) are the paper's; the unwind equation (9) takes the brake torque
        of the selected model and, with build-down, J1(R1) and the kinematic term
        ω1·dR1/dt of (9'); the span is (10) while taut and (10s) while slack; the
        windup is (11b) and (12b) while its brake is closed.
        """
        c, prm = self.coefficients, self.params
        p, v1, t1, n, v2 = x[:5]
        if self.slack_web:
            t1 = web_tension(t1, x[-1], self.span_slack, c.compliance)
        rates = list(winder_rates(c, p, v1, t1, n, v2, u["V"], u["v2ref"]))
        if self.friction:
            slip = self.slip
            # slip·max(p, 0) is p itself when slipping forward at p ≥ 0: the paper's
            # torque, to the last bit.
            brake_pressure = slip * max(p, 0.0)
        else:
            slip = 1.0
            brake_pressure = p
        if not slip:
            rates[1] = 0.0                                           # stuck: v1 stays 0,
            if self.build_down:
                rates.append(0.0)                                    # so does R1
        elif not self.build_down:
            rates[1] = (-c.b1_over_j1 * v1 + c.r1sq_over_j1 * t1                      # (9)
                        - c.r1ktb_over_j1 * brake_pressure)
        else:
            R1 = x[5]
            dR1 = radius_rate(R1, v1, prm.h, prm.R_core)                            # (13)
            J1 = unwind_inertia(prm, R1)
            rates[1] = ((R1 * (R1 * t1 - prm.K_TB * brake_pressure) - prm.B1 * v1) / J1  # (9')
                        + v1 / R1 * dR1)
            rates.append(dR1)
        if self.slack_web:
            if self.span_slack:                                 # t1 stays 0, slack moves
                rates.append(-c.compliance * rates[2])                             # (10s)
                rates[2] = 0.0
            else:
                rates.append(0.0)                               # (10), slack stays 0
        if self.brake2_closed:
            rates[3] = 0.0                                                         # (11b)
            rates[4] = self._braked_v2_rate(c, v2, t1)                             # (12b)
        return rates


class WinderBatch:
    """Equations (8)-(12) vectorised over parameter sets, for `rk4_batch` sweeps.

    Row i of a state array X (shape (n_sets, 5), columns ordered as `Winder.states`)
    belongs to `sets[i]`. Inputs are floats or arrays of shape (n_sets,).
    """

    states = Winder.states
    inputs = Winder.inputs

    def __init__(self, sets: Sequence[WinderParams]):
        self.sets = tuple(sets)
        for prm in self.sets:
            if not prm.paper_model:
                raise ValueError("WinderBatch integrates the paper's model only: "
                                 "brake_model 'motor', web_model 'elastic', build_down "
                                 "and windup_brake false")
        self.coefficients = WinderCoefficients.stacked(self.sets)

    def derivatives(self, t: float, X: np.ndarray, U: Mapping[str, object]) -> np.ndarray:
        """dX/dt, shape (n_sets, 5)."""
        rates = winder_rates(self.coefficients, *X.T, U["V"], U["v2ref"])
        return np.stack(rates, axis=1)


@dataclass(frozen=True)
class OperatingPoint:
    """A steady state of the winder: the states and the inputs that hold them."""

    p: float       # Pa
    v1: float      # m/s
    t1: float      # N
    n: float       # A
    v2: float      # m/s
    V: float       # V
    v2ref: float   # m/s

    def states(self) -> dict[str, float]:
        """The states, by name (for `Winder(params, initial=...)`)."""
        return {"p": self.p, "v1": self.v1, "t1": self.t1, "n": self.n, "v2": self.v2}

    def inputs(self) -> dict[str, float]:
        """The inputs that hold this steady state."""
        return {"V": self.V, "v2ref": self.v2ref}


def steady_state(params: WinderParams, v2: float, t1: float) -> OperatingPoint:
    """The equilibrium at windup speed `v2` (m/s) and web tension `t1` (N).

        v1 = v2·(EA − t1)/(EA − t0)              from (10)
        n  = (B2·v2 + R2²·t1)/(R2·K_TM)          from (12), with v2ref = v2 by (11)
        p  = (R1²·t1 − B1·v1)/(R1·K_TB)          from (9)
        V  = p/K_EP                              from (8)

    Also valid at standstill (v2 = 0), where the brake and the motor hold the tension.
    ValueError when a gain is 0 (an E/P without supply, a brake or a motor that makes no
    torque: a fault a scenario may inject, but no machine that holds a tension).
    """
    prm = params
    dead = [name for name in ("K_EP", "K_TB", "K_TM") if getattr(prm, name) == 0.0]
    if dead:
        raise ValueError(f"winder parameter {dead[0]} = 0 leaves the winder no operating "
                         f"point: it cannot hold {t1:g} N at {v2:g} m/s")
    v1 = v2 * (prm.EA - t1) / (prm.EA - prm.t0)
    n = (prm.B2 * v2 + prm.R2 ** 2 * t1) / (prm.R2 * prm.K_TM)
    p = (prm.R1 ** 2 * t1 - prm.B1 * v1) / (prm.R1 * prm.K_TB)
    return OperatingPoint(p=p, v1=v1, t1=t1, n=n, v2=v2, V=p / prm.K_EP, v2ref=v2)


def windup_speed_loop_poles(params: WinderParams) -> tuple[complex, complex]:
    """Closed-loop poles (fast, slow) in 1/s of the windup speed loop alone, t1 frozen.

    From (11) and (12) with t1 constant: s² + (B2/J2 + g·K_P)·s + g·K_I = 0, with
    g = R2·K_TM/J2. Both real means the loop is overdamped. The loop's zero −K_I/K_P
    lies next to the slow pole and nearly cancels it in the response to v2ref, so that
    response is first-order-like with the time constant 1/|fast| (≈ 1 s, the paper's
    tuning) plus a small, slow integral tail that removes the remaining speed error.
    """
    prm = params
    g = prm.R2 * prm.K_TM / prm.J2
    roots = np.roots([1.0, prm.B2 / prm.J2 + g * prm.K_P, g * prm.K_I])
    fast, slow = sorted((complex(r) for r in roots), key=abs, reverse=True)
    return fast, slow
