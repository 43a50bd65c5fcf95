"""S-curve speed reference generator for the windup (jerk- and acceleration-limited ramp).

The paper's winder model takes the windup speed reference ``v2ref`` from "an S-curve
generator in the simulation software"; its results show accelerating up to speed, the
rounding out of the S-curve, a normal stop and an emergency stop.  This module is that
generator.  It is stepped at the fixed period of the timed interrupt (e.g. 10 ms) and uses
plain floats only, so one step costs a few microseconds.

Commands
--------
The generator is driven the way a PLC output would drive it, by three signals:

``run``     True: ramp to ``target`` with the *run* limits.  False: normal stop to zero with
            the *stop* limits.
``target``  the speed set point in m/s, clamped to ``[0, run.v_max]``.
``estop``   True: emergency stop to zero with the *estop* limits (usually a larger
            deceleration and jerk); it overrides everything else.

Set them with :meth:`SCurve.command` or as attributes, then call :meth:`SCurve.step`.

Emergency-stop latching rule
----------------------------
``estop = True`` latches.  While latched the generator decelerates to zero with the estop
limits whatever ``run`` and ``target`` say, even after ``estop`` has gone False again.  The
latch is released only at a step where all three hold: ``estop`` is False, the reference is
at standstill (``v == 0`` and ``a == 0``), and ``run`` is False.  So after an emergency stop
the machine never restarts by itself: the operator has to release the emergency stop, wait
for standstill, and then give a *new* run command (run must be seen False, then True).
A ``run`` that was held True throughout keeps the reference at zero.

Modes: ``IDLE`` (at standstill, not running), ``RUN``, ``STOP`` (normal stop in progress)
and ``ESTOP`` (latched).  ``mode`` is the mode the last step ran in, except that a normal
stop that has reached standstill reports ``IDLE`` at once.

Method
------
The state is the reference speed ``v`` and its acceleration ``a``.  The jerk ``j = da/dt``
is the control, with ``|j| <= j_max`` and ``|a| <= a_max``.

At every step the generator plans, from the present ``(v, a)``, the time-optimal
continuous-time profile that ends exactly at ``(goal, 0)``.  For a double-integrator-with-
jerk this profile has at most three pieces: jerk ``+-j_max`` until the peak acceleration,
a cruise at ``+-a_max`` (only when the peak would exceed it), and jerk ``-+j_max`` back to
zero acceleration.  The direction comes from the *braking speed*
``vb = v + a*|a|/(2*j_max)``: the speed reached if the acceleration is brought to zero
right now at full jerk (the speed change needed to bring ``a`` to 0 at jerk ``j`` is
``a**2/(2j)``).  If ``goal > vb`` the profile accelerates, if ``goal < vb`` it decelerates,
and if ``goal == vb`` it is a pure round-out.  With ``dv`` the speed change and ``a0`` the
acceleration (both taken in the direction of motion), the peak acceleration without a cruise
solves ``ap**2 = j*dv + a0**2/2``; if ``ap > a_max`` the peak is ``a_max`` and the cruise
lasts ``(dv - dv1 - a_max**2/(2j)) / a_max``, ``dv1`` being the speed gained in the first
piece.

The step then advances the state along that plan for ``dt``, integrating each
constant-jerk piece exactly (``a`` linear, ``v`` quadratic in time), including jerk switches
that fall inside the step.  So ``a`` is piecewise linear and ``v`` piecewise quadratic
between *and within* steps, and the limits hold exactly, not just at the sample points:
``|a| <= a_max`` and ``|a(k+1) - a(k)| <= j_max*dt``.  Because the state moves along its own
plan, replanning at the next step gives the same plan again (up to rounding), so the
per-step replanning costs nothing in optimality but reacts at once to a new target, a stop
or an emergency stop, including a reversal from accelerating to decelerating.

The reference never overshoots a reachable goal: the deceleration starts exactly when the
braking speed reaches the goal.  When the plan ends inside a step the state is set to
``(goal, 0.0)`` exactly and the rest of the step is spent at rest, so the reference lands
on the target in one step with no chattering and then stays there bit for bit.  A target
change that is not reachable without overshoot (say the target is lowered below ``vb``
while accelerating) overshoots by the least possible amount, to ``vb``, and comes back.
From rest, a full profile to ``V`` takes the analytic time ``V/a + a/j`` when
``V >= a**2/j`` and ``2*sqrt(V/j)`` otherwise; the generator lands on ``V`` at the first
step boundary at or after it.

Two edge cases of changing limits (run, stop and estop each have their own):

* If ``|a|`` is above the new ``a_max`` (say a normal stop with a smaller ``a_max`` than the
  run), ``|a|`` is brought down at the new ``j_max``; it is never increased meanwhile.
* A stop begun while still accelerating rounds the acceleration out with the *stop* jerk;
  if that is smaller than the run jerk, ``v`` rises a little further than the run would
  have let it, to ``braking_speed(v, a, stop.j_max)`` (the least possible with that jerk),
  possibly just above ``run.v_max``.  With ``stop.j_max >= run.j_max`` (and estop likewise)
  ``v <= run.v_max`` always holds.
* If the reference is decelerating so close to zero that the new ``j_max`` could not round
  out before ``v`` went negative (``v - a**2/(2*j_max) < 0``), the generator rounds out to
  exactly ``(0, 0)`` with the smallest jerk that does so, ``a**2/(2*v)``, which is then
  above ``j_max``: ``v >= 0`` takes priority over the jerk limit.  This cannot happen when
  the limits never change mid-motion or when the new ``j_max`` is at least the old one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

__all__ = ["Mode", "SCurve", "SCurveLimits", "braking_speed", "plan", "profile"]


@dataclass(frozen=True)
class SCurveLimits:
    """Limits for one kind of motion: speed (m/s), acceleration (m/s^2), jerk (m/s^3).

    All three must be finite and positive; for an essentially acceleration-only ramp give a
    large ``j_max``.  Only the run limits' ``v_max`` clamps the target; the stop and estop
    ``v_max`` are kept for symmetry and are not used.
    """

    v_max: float
    a_max: float
    j_max: float

    def __post_init__(self) -> None:
        for name in ("v_max", "a_max", "j_max"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"SCurveLimits.{name} must be a finite positive number, got {value!r}")


class Mode(str, Enum):
    IDLE = "idle"
    RUN = "run"
    STOP = "stop"
    ESTOP = "estop"


# The modes as module constants: reading an Enum member off its class costs about 0.1 µs
# in CPython 3.11, and a step compares the mode several times (the S-curve steps at every
# plant step).
_IDLE, _RUN, _STOP, _ESTOP = Mode.IDLE, Mode.RUN, Mode.STOP, Mode.ESTOP


def braking_speed(v: float, a: float, j_max: float) -> float:
    """The speed reached if the acceleration ``a`` is brought to zero now at jerk ``j_max``."""
    return v + a * abs(a) / (2.0 * j_max)


Segment = tuple[float, float]  # (duration s, jerk m/s^3)


def plan(v: float, a: float, goal: float, a_max: float, j_max: float) -> tuple[tuple[Segment, ...], float]:
    """The time-optimal constant-jerk pieces from ``(v, a)`` to ``(goal, 0)``.

    Returns ``(segments, v_end)``.  ``v_end`` is ``goal``, except for the rescue case
    described in the module docstring (rounding out to zero with a raised jerk), where it
    is ``0.0``.  An empty segment tuple means "already there".
    """
    J = j_max
    if a < 0.0 and v - a * a / (2.0 * J) < 0.0:
        # Cannot round out at j_max before v would go negative: land on (0, 0) with the
        # smallest jerk that does (v >= 0 takes priority over the jerk limit).
        if v <= 0.0:
            return (), 0.0
        je = a * a / (2.0 * v)
        return ((-a / je, je),), 0.0

    vb = v + a * abs(a) / (2.0 * J)
    d = goal - vb
    if abs(d) <= 1e-12 * max(1.0, abs(v), abs(goal)):
        if a == 0.0:
            return (), goal
        return ((abs(a) / J, -math.copysign(J, a)),), goal

    s = 1.0 if d > 0.0 else -1.0
    a0 = s * a           # acceleration in the direction of motion
    dv = s * (goal - v)  # speed change in the direction of motion
    A = a_max
    ap2 = J * dv + 0.5 * a0 * a0
    ap = math.sqrt(ap2) if ap2 > 0.0 else 0.0
    if ap <= A:
        t1 = max(0.0, (ap - a0) / J)
        j1 = J
        tc = 0.0
        t3 = ap / J
    else:
        if a0 <= A:
            t1 = (A - a0) / J
            j1 = J
            dv1 = (A * A - a0 * a0) / (2.0 * J)
        else:  # above the limit (the limits changed): come down to it first
            t1 = (a0 - A) / J
            j1 = -J
            dv1 = (a0 * a0 - A * A) / (2.0 * J)
        t3 = A / J
        tc = max(0.0, (dv - dv1 - A * A / (2.0 * J)) / A)
    return ((t1, s * j1), (tc, 0.0), (t3, -s * J)), goal


class SCurve:
    """Jerk- and acceleration-limited speed reference, stepped at a fixed ``dt``.

    ``v`` is the reference speed (m/s), ``a`` its acceleration (m/s^2), ``mode`` a
    :class:`Mode`.  See the module docstring for the commands, the estop latching rule and
    the method.
    """

    def __init__(self, run: SCurveLimits, stop: SCurveLimits, estop: SCurveLimits) -> None:
        self.run_limits = run
        self.stop_limits = stop
        self.estop_limits = estop
        # commands
        self.run = False
        self.target = 0.0
        self.estop = False
        self.reset()

    def reset(self) -> None:
        """Back to standstill, idle, estop latch cleared (commands are kept)."""
        self.v = 0.0
        self.a = 0.0
        self.mode = _IDLE
        self._latched = False

    def command(self, run: bool, target: float, estop: bool) -> None:
        """Set the three command signals; they take effect at the next :meth:`step`."""
        self.run = bool(run)
        self.target = float(target)
        self.estop = bool(estop)

    @property
    def latched(self) -> bool:
        """True while an emergency stop is latched (see the latching rule)."""
        return self._latched

    @property
    def standstill(self) -> bool:
        return self.v == 0.0 and self.a == 0.0

    @property
    def limits(self) -> SCurveLimits:
        """The limits of the current mode (run, or stop for STOP/IDLE, or estop)."""
        if self.mode is _RUN:
            return self.run_limits
        if self.mode is _ESTOP:
            return self.estop_limits
        return self.stop_limits

    @property
    def goal(self) -> float:
        """The speed the current mode is heading for."""
        if self.mode is _RUN:
            return self._clamped_target()
        return 0.0

    def _clamped_target(self) -> float:
        t = self.target
        if t != t:
            raise ValueError("S-curve target is NaN")
        # min(max(t, 0.0), v_max) written out (it runs at every plant step)
        v_max = self.run_limits.v_max
        return 0.0 if 0.0 > t else v_max if v_max < t else t

    def _update_mode(self) -> None:
        if self.estop:
            self._latched = True
            self.mode = _ESTOP
            return
        if self._latched:
            if self.standstill and not self.run:
                self._latched = False
            else:
                self.mode = _ESTOP
                return
        if self.run:
            self.mode = _RUN
        elif self.standstill:
            self.mode = _IDLE
        else:
            self.mode = _STOP

    def step(self, dt: float) -> float:
        """Advance by ``dt`` seconds with the present commands; returns the new ``v``."""
        if not dt > 0.0:
            raise ValueError(f"dt must be positive, got {dt!r}")
        self._update_mode()
        goal = self._clamped_target() if self.mode is _RUN else 0.0    # self.goal, inlined
        v, a = self.v, self.a
        if a == 0.0 and v == goal:
            # At rest on the goal (standstill, or steady at the target speed), where a long
            # run spends most of its steps: the plan would be empty and the state stays.
            pass
        else:
            lim = self.limits
            a_bound = max(lim.a_max, abs(a))
            segments, v_end = plan(v, a, goal, lim.a_max, lim.j_max)
            rest = dt
            for dur, j in segments:
                if dur <= 0.0:
                    continue
                if dur > rest:
                    v += a * rest + 0.5 * j * rest * rest
                    a += j * rest
                    break
                v += a * dur + 0.5 * j * dur * dur
                a += j * dur
                rest -= dur
            else:
                # the plan ends within this step: land exactly, stay at rest for the rest
                v, a = v_end, 0.0
            if a > a_bound:
                a = a_bound
            elif a < -a_bound:
                a = -a_bound
            if v < 0.0:
                v = 0.0
            self.v, self.a = v, a
        if self.mode is _STOP and self.standstill:
            self.mode = _IDLE
        return v


def profile(scurve: SCurve, commands: list[tuple[float, bool, float, bool]], dt: float,
            duration: float) -> list[tuple[float, float, float]]:
    """Run ``scurve`` for ``duration`` seconds at ``dt``, giving it timed commands.

    ``commands`` are ``(t, run, target, estop)``; a command applies from the first step that
    starts at or after ``t``.  Returns ``(t, v, a)`` samples at ``t = 0, dt, 2*dt, ...``,
    the first being the state before the first step.
    """
    pending = sorted(commands, key=lambda c: c[0])
    n = int(round(duration / dt))
    out = [(0.0, scurve.v, scurve.a)]
    i = 0
    for k in range(n):
        t = k * dt
        while i < len(pending) and pending[i][0] <= t + 1e-9 * dt:
            _, run, target, estop = pending[i]
            scurve.command(run, target, estop)
            i += 1
        scurve.step(dt)
        out.append(((k + 1) * dt, scurve.v, scurve.a))
    return out
