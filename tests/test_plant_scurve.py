"""The S-curve speed reference generator (plant/scurve.py)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings, strategies as st

from plant.scurve import Mode, SCurve, SCurveLimits, braking_speed, plan, profile

DT = 0.01
REL = 1e-9


def analytic_time(v: float, a: float, j: float) -> float:
    """Duration of a full S-curve from rest to rest-at-speed v."""
    if v >= a * a / j:
        return v / a + a / j
    return 2.0 * math.sqrt(v / j)


def make(run=(10.0, 1.0, 2.0), stop=None, estop=(10.0, 3.0, 10.0)) -> SCurve:
    run_l = SCurveLimits(*run)
    stop_l = SCurveLimits(*stop) if stop is not None else run_l
    return SCurve(run_l, stop_l, SCurveLimits(*estop))


def step_until(sc: SCurve, done, max_steps: int, dt: float = DT) -> int:
    """Step until done(sc); the number of steps taken (fails after max_steps)."""
    for n in range(1, max_steps + 1):
        sc.step(dt)
        if done(sc):
            return n
    raise AssertionError(f"not done after {max_steps} steps: v={sc.v} a={sc.a} mode={sc.mode}")


def at(v):
    return lambda sc: sc.v == v and sc.a == 0.0


# --- full profiles from rest -------------------------------------------------------------

@pytest.mark.parametrize("V, a, j, dt", [
    (5.0, 1.0, 2.0, 0.01),     # long: cruise at a_max
    (0.3, 1.0, 2.0, 0.01),     # short: a_max never reached, peak a = sqrt(V*j)
    (0.5, 1.0, 2.0, 0.01),     # the boundary V = a^2/j
    (12.7, 0.83, 0.61, 0.02),
    (1.234, 2.5, 40.0, 0.005),
    (0.05, 3.0, 1.0, 0.01),
])
def test_full_scurve_reaches_target_in_analytic_time(V, a, j, dt):
    sc = make(run=(20.0, a, j), estop=(20.0, 2 * a, 2 * j))
    T = analytic_time(V, a, j)
    samples = profile(sc, [(0.0, True, V, False)], dt, T + 1.0)
    reached = next(t for t, v, _ in samples if v == V)
    assert T - 1e-9 <= reached <= T + 2 * dt
    vs = [v for _, v, _ in samples]
    accs = [acc for _, _, acc in samples]
    assert all(v2 >= v1 for v1, v2 in zip(vs, vs[1:])), "monotone rise"
    assert max(vs) == V, "no overshoot"
    peak = max(accs)
    assert peak <= a * (1 + REL)
    expected_peak = min(a, math.sqrt(V * j))
    assert peak >= expected_peak - j * dt  # the true peak lies within one step of a sample
    for (_, _, a1), (_, _, a2) in zip(samples, samples[1:]):
        assert abs(a2 - a1) <= j * dt * (1 + REL) + 1e-12
    after = [(v, acc) for t, v, acc in samples if t >= reached - 1e-12]
    assert all(v == V and acc == 0.0 for v, acc in after)


def test_full_scurve_shape_is_the_analytic_one():
    """Sampled v(t) equals the closed-form piecewise-quadratic S-curve (exact integration)."""
    V, A, J = 5.0, 1.0, 2.0
    t1 = A / J
    tc = V / A - A / J
    T = 2 * t1 + tc

    def v_exact(t):
        if t <= t1:
            return J * t ** 2 / 2
        if t <= t1 + tc:
            return A * t1 / 2 + A * (t - t1)
        if t <= T:
            r = T - t
            return V - J * r ** 2 / 2
        return V

    sc = make(run=(10.0, A, J))
    for t, v, _ in profile(sc, [(0.0, True, V, False)], DT, 7.0):
        assert v == pytest.approx(v_exact(t), abs=1e-9)


def test_stays_exactly_at_target():
    sc = make()
    sc.command(True, 3.3, False)
    step_until(sc, at(3.3), 2000)
    for _ in range(2000):
        assert sc.step(DT) == 3.3
        assert sc.a == 0.0
        assert sc.mode is Mode.RUN


@settings(max_examples=300, deadline=None)
@given(v=st.floats(0.0, 1e4), a_max=st.floats(1e-3, 1e3), j_max=st.floats(1e-3, 1e4))
def test_at_rest_on_the_goal_the_plan_is_empty(v, a_max, j_max):
    """What `step` takes for granted when it skips the plan at rest on its goal."""
    assert plan(v, 0.0, v, a_max, j_max) == ((), v)


def test_zero_target_from_standstill_does_nothing():
    sc = make()
    for run in (True, False):
        sc.command(run, 0.0, False)
        for _ in range(200):
            assert sc.step(DT) == 0.0
            assert sc.a == 0.0
        assert sc.mode is (Mode.RUN if run else Mode.IDLE)
    sc.command(True, -4.0, False)  # negative targets are clamped to zero
    for _ in range(50):
        assert sc.step(DT) == 0.0 and sc.a == 0.0


def test_target_above_v_max_is_clamped():
    sc = make(run=(2.0, 1.0, 2.0))
    sc.command(True, 50.0, False)
    n = step_until(sc, at(2.0), 1000)
    assert n * DT <= analytic_time(2.0, 1.0, 2.0) + 2 * DT
    for _ in range(100):
        assert sc.step(DT) == 2.0


# --- target changes ----------------------------------------------------------------------

def test_reversal_mid_ramp_overshoots_only_to_the_braking_speed():
    A, J = 1.0, 2.0
    sc = make(run=(20.0, A, J))
    sc.command(True, 10.0, False)
    step_until(sc, lambda s: s.v >= 3.0, 1000)
    assert sc.a == pytest.approx(A)  # cruising at a_max
    vb = braking_speed(sc.v, sc.a, J)
    sc.command(True, 2.0, False)
    vs = [sc.v]
    prev_a = sc.a
    for _ in range(2000):
        sc.step(DT)
        assert abs(sc.a) <= A * (1 + REL)
        assert abs(sc.a - prev_a) <= J * DT * (1 + REL)
        prev_a = sc.a
        vs.append(sc.v)
    assert max(vs) == pytest.approx(vb, abs=1e-9)
    assert max(vs) <= vb + 1e-9
    assert min(vs) == 2.0 and vs[-1] == 2.0 and sc.a == 0.0
    peak = vs.index(max(vs))
    assert all(v2 <= v1 for v1, v2 in zip(vs[peak:], vs[peak + 1:])), "monotone after the peak"


def test_target_raised_mid_ramp_no_overshoot():
    sc = make()
    sc.command(True, 2.0, False)
    step_until(sc, lambda s: s.v >= 1.0, 1000)
    sc.command(True, 4.0, False)
    vs = [sc.v]
    for _ in range(1500):
        vs.append(sc.step(DT))
    assert max(vs) == 4.0 and vs[-1] == 4.0
    assert all(v2 >= v1 for v1, v2 in zip(vs, vs[1:]))


def test_target_lowered_during_round_out_no_overshoot():
    sc = make()
    sc.command(True, 4.0, False)
    # in the round-out the braking speed equals the target: lowering it a little is reachable
    step_until(sc, lambda s: s.v >= 3.8, 1000)
    assert 0 < sc.a < 1.0
    vb = braking_speed(sc.v, sc.a, 2.0)
    sc.command(True, 3.9, False)
    vs = [sc.step(DT) for _ in range(1000)]
    assert max(vs) <= max(vb, 3.9) + 1e-9
    assert vs[-1] == 3.9


def test_target_below_current_speed():
    V0, V1, A, J = 5.0, 2.0, 1.0, 2.0
    sc = make(run=(10.0, A, J))
    sc.command(True, V0, False)
    step_until(sc, at(V0), 1000)
    sc.command(True, V1, False)
    vs = [sc.v]
    n = step_until(sc, at(V1), 1000)
    assert abs(n * DT - analytic_time(V0 - V1, A, J)) <= 2 * DT
    sc2 = make(run=(10.0, A, J))
    sc2.v = V0
    sc2.command(True, V1, False)
    for _ in range(n + 100):
        vs.append(sc2.step(DT))
        assert sc2.a <= 0.0
    assert all(v2 <= v1 for v1, v2 in zip(vs, vs[1:]))
    assert min(vs) == V1 and vs[-1] == V1


# --- stops -------------------------------------------------------------------------------

def test_normal_stop_mirrors_the_acceleration():
    V, A, J = 4.0, 0.8, 1.5
    sc = make(run=(10.0, A, J), stop=(10.0, A, J))
    up = profile(sc, [(0.0, True, V, False)], DT, analytic_time(V, A, J) + 0.5)
    assert sc.v == V and sc.a == 0.0
    down = profile(sc, [(0.0, False, 0.0, False)], DT, analytic_time(V, A, J) + 0.5)
    assert len(up) == len(down)
    for (t, vu, au), (_, vd, ad) in zip(up, down):
        assert vd == pytest.approx(V - vu, abs=1e-9), t
        assert ad == pytest.approx(-au, abs=1e-9), t
    assert sc.v == 0.0 and sc.a == 0.0 and sc.mode is Mode.IDLE


def test_stop_with_its_own_limits_and_run_resumes():
    sc = make(run=(10.0, 1.0, 2.0), stop=(10.0, 0.5, 1.0))
    sc.command(True, 3.0, False)
    step_until(sc, at(3.0), 1000)
    sc.command(False, 3.0, False)
    prev = sc.a
    for _ in range(100):
        sc.step(DT)
        assert sc.mode is Mode.STOP
        assert -0.5 * (1 + REL) <= sc.a <= 0.0
        assert abs(sc.a - prev) <= 1.0 * DT * (1 + REL)
        prev = sc.a
    sc.command(True, 3.0, False)  # a run command during a normal stop resumes the run
    step_until(sc, at(3.0), 1000)
    assert sc.mode is Mode.RUN


def stop_time(sc: SCurve, run: bool, estop: bool) -> float:
    sc.command(run, 5.0, estop)
    return step_until(sc, lambda s: s.standstill, 5000) * DT


def test_estop_decelerates_faster_and_within_its_limits():
    limits = dict(run=(10.0, 1.0, 2.0), stop=(10.0, 1.0, 2.0), estop=(10.0, 4.0, 20.0))
    normal = make(**limits)
    emergency = make(**limits)
    for sc in (normal, emergency):
        sc.command(True, 5.0, False)
        step_until(sc, at(5.0), 1000)
    t_normal = stop_time(normal, False, False)
    emergency.command(True, 5.0, True)
    prev, peak = 0.0, 0.0
    n = 0
    while not emergency.standstill:
        emergency.step(DT)
        n += 1
        assert emergency.mode is Mode.ESTOP
        assert abs(emergency.a) <= 4.0 * (1 + REL)
        assert abs(emergency.a - prev) <= 20.0 * DT * (1 + REL)
        assert emergency.v >= 0.0
        prev = emergency.a
        peak = max(peak, -emergency.a)
    t_estop = n * DT
    assert peak == pytest.approx(4.0)
    assert t_estop < t_normal / 2
    assert abs(t_estop - analytic_time(5.0, 4.0, 20.0)) <= 2 * DT


def test_estop_latches_until_released_at_standstill_and_run_recommanded():
    sc = make()
    sc.command(True, 5.0, False)
    step_until(sc, at(5.0), 1000)
    sc.command(True, 5.0, True)
    for _ in range(10):
        sc.step(DT)
    assert sc.mode is Mode.ESTOP and sc.latched and sc.v < 5.0
    # estop released while still moving, run still held: keeps stopping with the estop limits
    sc.command(True, 5.0, False)
    v_prev = sc.v
    while not sc.standstill:
        sc.step(DT)
        assert sc.mode is Mode.ESTOP
        assert sc.v <= v_prev
        v_prev = sc.v
    # at standstill with run still held: no restart
    for _ in range(300):
        assert sc.step(DT) == 0.0
    assert sc.mode is Mode.ESTOP and sc.latched
    # run dropped but estop asserted again: still latched
    sc.command(False, 5.0, True)
    sc.step(DT)
    assert sc.latched and sc.v == 0.0
    # released + run dropped at standstill: the latch clears
    sc.command(False, 5.0, False)
    sc.step(DT)
    assert not sc.latched and sc.mode is Mode.IDLE and sc.v == 0.0
    # a new run command starts the machine again
    sc.command(True, 5.0, False)
    sc.step(DT)
    assert sc.mode is Mode.RUN and sc.v > 0.0
    step_until(sc, at(5.0), 1000)


def test_estop_overrides_a_normal_stop_in_progress():
    sc = make(stop=(10.0, 0.5, 1.0), estop=(10.0, 3.0, 10.0))
    sc.command(True, 5.0, False)
    step_until(sc, at(5.0), 1000)
    sc.command(False, 5.0, False)
    for _ in range(100):
        sc.step(DT)
    assert sc.mode is Mode.STOP
    sc.command(False, 5.0, True)
    sc.step(DT)
    assert sc.mode is Mode.ESTOP
    step_until(sc, lambda s: s.standstill, 1000)
    assert sc.v == 0.0 and sc.a == 0.0


def test_rounding_out_near_zero_with_a_smaller_jerk_never_goes_negative():
    """Stop with a large jerk, then re-command run with a small run jerk near standstill."""
    sc = make(run=(10.0, 2.0, 0.5), stop=(10.0, 2.0, 50.0))
    sc.v = 0.2
    sc.command(False, 0.0, False)
    step_until(sc, lambda s: s.a <= -1.0, 100)
    assert braking_speed(sc.v, sc.a, 0.5) < 0.0  # a run-jerk round-out would undershoot zero
    sc.command(True, 1.0, False)
    n = 0
    while sc.v > 0.0 or sc.a < 0.0:
        sc.step(DT)
        assert sc.v >= 0.0
        n += 1
        assert n < 1000
    assert sc.v == 0.0 and sc.a == 0.0
    step_until(sc, at(1.0), 2000)


# --- random limits and commands ----------------------------------------------------------

limits_st = st.tuples(
    st.floats(0.2, 4.0),    # run v_max
    st.floats(0.3, 3.0),    # run a_max
    st.floats(1.0, 30.0),   # run j_max
    st.floats(0.5, 2.0), st.floats(0.5, 2.0),  # stop a, j factors
    st.floats(1.0, 3.0), st.floats(1.0, 3.0),  # estop a, j factors
)
command_st = st.tuples(
    st.integers(1, 250),                 # steps the command is held
    st.booleans(),                       # run
    st.floats(-0.1, 1.2),                # target as a fraction of v_max
    st.sampled_from([False] * 7 + [True]),  # estop, rarely
)


def check_step(sc: SCurve, v0: float, a0: float, dt: float) -> None:
    lim = sc.limits
    A, J = lim.a_max, lim.j_max
    assert sc.v >= 0.0
    if sc.stop_limits.j_max >= sc.run_limits.j_max:
        # (a gentler stop jerk may round out above v_max: bounded by the overshoot check)
        assert sc.v <= sc.run_limits.v_max * (1 + 1e-12)
    # |a| <= a_max, or non-increasing if the limits just tightened under it
    assert abs(sc.a) <= max(A, abs(a0)) * (1 + REL) + 1e-12
    j_allowed = J
    if a0 < 0.0 and v0 - a0 * a0 / (2 * J) < 0.0:  # documented rescue near zero
        j_allowed = max(J, a0 * a0 / (2 * v0)) if v0 > 0 else math.inf
    assert abs(sc.a - a0) <= j_allowed * dt * (1 + 1e-7) + 1e-12


@settings(max_examples=100, deadline=None)
@given(limits=limits_st, commands=st.lists(command_st, min_size=1, max_size=6),
       final=st.floats(0.0, 1.0), dt=st.sampled_from([0.005, 0.01, 0.02]))
def test_random_commands_respect_limits_and_settle_exactly(limits, commands, final, dt):
    vmax, A, J, sa, sj, ea, ej = limits
    run_l = SCurveLimits(vmax, A, J)
    sc = SCurve(run_l, SCurveLimits(vmax, A * sa, J * sj), SCurveLimits(vmax, A * ea, J * ej))

    key = None
    lo = hi = 0.0
    for steps, run, frac, estop in commands:
        sc.command(run, frac * vmax, estop)
        for _ in range(steps):
            v0, a0 = sc.v, sc.a
            sc.step(dt)
            check_step(sc, v0, a0, dt)
            # no overshoot: while the mode and goal hold, v stays between the start, the
            # braking speed at the start (least possible overshoot) and the goal
            if (sc.mode, sc.goal) != key:
                key = (sc.mode, sc.goal)
                vb = braking_speed(v0, a0, sc.limits.j_max)
                lo = min(v0, vb, sc.goal) - 1e-9
                hi = max(v0, vb, sc.goal) + 1e-9
            assert lo <= sc.v <= hi

    # settle: a normal stop (which also clears any estop latch at standstill) ...
    a_big = max(A * sa, A * ea, A)
    j_min = min(J, J * sj)
    a_min = min(A, A * sa)
    bound = 2 * a_big / j_min + (vmax + a_big ** 2 / j_min) / a_min + 2 * a_min / j_min + 1.0
    max_steps = int(bound / dt) + 10
    sc.command(False, 0.0, False)
    for _ in range(max_steps):
        v0, a0 = sc.v, sc.a
        sc.step(dt)
        check_step(sc, v0, a0, dt)
        if sc.standstill and not sc.latched:
            break
    assert sc.v == 0.0 and sc.a == 0.0 and sc.mode is Mode.IDLE and not sc.latched

    # ... then a run to the final target in the analytic time, landing exactly
    V = final * vmax
    sc.command(True, V, False)
    if V == 0.0:
        for _ in range(20):
            assert sc.step(dt) == 0.0 and sc.a == 0.0
        return
    T = analytic_time(V, A, J)
    n = 0
    prev_v = 0.0
    while not (sc.v == V and sc.a == 0.0):
        v0, a0 = sc.v, sc.a
        sc.step(dt)
        check_step(sc, v0, a0, dt)
        assert prev_v <= sc.v <= V
        prev_v = sc.v
        n += 1
        assert n * dt <= T + 2 * dt, "too slow"
    assert n * dt >= T - 2 * dt, "too fast"
    for _ in range(20):
        assert sc.step(dt) == V and sc.a == 0.0


# --- helper and validation ---------------------------------------------------------------

def test_profile_samples_and_timed_commands():
    sc = make()
    samples = profile(sc, [(0.5, True, 1.0, False), (0.0, False, 0.0, False)], DT, 2.0)
    assert len(samples) == 201
    assert samples[0] == (0.0, 0.0, 0.0)
    assert samples[-1][0] == pytest.approx(2.0)
    assert all(v == 0.0 for t, v, _ in samples if t <= 0.5 + 1e-9)
    assert samples[-1][1] > 0.0


@pytest.mark.parametrize("bad", [(0.0, 1.0, 1.0), (1.0, -1.0, 1.0), (1.0, 1.0, math.inf),
                                 (1.0, math.nan, 1.0)])
def test_invalid_limits_rejected(bad):
    with pytest.raises(ValueError):
        SCurveLimits(*bad)


def test_invalid_dt_and_target_rejected():
    sc = make()
    with pytest.raises(ValueError):
        sc.step(0.0)
    sc.command(True, math.nan, False)
    with pytest.raises(ValueError):
        sc.step(DT)
