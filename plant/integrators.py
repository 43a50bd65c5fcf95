"""Fixed-step fourth-order Runge-Kutta integration, and a stability check for its step.

The method is the paper's, equations (3)-(7): four estimates of the change of the state
over the step Δt, taken at the start, twice at the trial midpoint and at the trial
endpoint, averaged with the weights 1, 2, 2, 1:

    Δx1 = Δt·f(t, x)                                  (3)
    Δx2 = Δt·f(t + Δt/2, x + Δx1/2)                   (4)
    Δx3 = Δt·f(t + Δt/2, x + Δx2/2)                   (5)
    Δx4 = Δt·f(t + Δt, x + Δx3)                       (6)
    x_k = x_{k-1} + (Δx1 + 2·(Δx2 + Δx3) + Δx4)/6     (7)

The inputs u are held over the whole step (the D/A's zero-order hold).

Fixed-step RK4 is only stable while every eigenvalue λ of the plant's Jacobian keeps
λ·Δt inside its stability region. On the negative real axis that region ends at
λ·Δt ≈ −2.785 (RK4_REAL_AXIS_LIMIT), on the imaginary axis at ±2√2 ≈ ±2.83, and its
smallest radius in the left half-plane is about 2.62 (near 123°). `stability_report`
compares the fastest |λ|·Δt with the smaller RK4_MARGIN = 2.0, below the limit in every
direction, so a step that is merely stable but badly inaccurate is flagged too: at
λ·Δt = −2 a real mode decays by 1/3 per step instead of e⁻² ≈ 0.14, and a little past
that the computed tension would ring or run away while looking plausible.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Optional

import numpy as np

from plant.model import Plant

Derivative = Callable[[float, list[float], Mapping[str, float]], list[float]]
BatchDerivative = Callable[[float, np.ndarray, Mapping[str, object]], np.ndarray]

RK4_REAL_AXIS_LIMIT = 2.785
"""|λ|·Δt where RK4's stability region crosses the negative real axis: the real root of
z³ − 4z² + 12z − 24 = 0, i.e. |1 − z + z²/2 − z³/6 + z⁴/24| = 1, z ≈ 2.7853."""

RK4_MARGIN = 2.0
"""The |λ|·Δt above which `stability_report` warns: about 72 % of the real-axis limit
and 76 % of the region's smallest radius (≈ 2.62), leaving room for the Jacobian changing
with the operating point (the span's v2/L grows with speed)."""


def rk4_step(f: Derivative, t: float, x: list[float], dt: float,
             u: Mapping[str, float]) -> list[float]:
    """One RK4 step of size `dt` (s) from state `x` at time `t`, inputs `u` held.

    `f(t, x, u)` returns dx/dt as a list of floats. Returns the new state; `x` is not
    modified. The lines follow the paper's equations (3)-(7).
    """
    half = 0.5 * dt
    dx1 = [dt * d for d in f(t, x, u)]                                                # (3)
    dx2 = [dt * d for d in f(t + half, [a + 0.5 * b for a, b in zip(x, dx1)], u)]     # (4)
    dx3 = [dt * d for d in f(t + half, [a + 0.5 * b for a, b in zip(x, dx2)], u)]     # (5)
    dx4 = [dt * d for d in f(t + dt, [a + b for a, b in zip(x, dx3)], u)]             # (6)
    return [a + (d1 + 2.0 * (d2 + d3) + d4) * (1.0 / 6.0)                              # (7)
            for a, d1, d2, d3, d4 in zip(x, dx1, dx2, dx3, dx4)]


def rk4_batch(f_batch: BatchDerivative, t: float, X: np.ndarray, dt: float,
              U: Mapping[str, object]) -> np.ndarray:
    """One RK4 step for many independent systems at once: the array form of `rk4_step`.

    `X` has shape (n_sets, n_states), one row per parameter set or scenario; `U` maps
    input names to floats or arrays of shape (n_sets,). `f_batch(t, X, U)` returns dX/dt
    with the shape of `X`. Same equations, same order of operations as `rk4_step`, so a
    row of the result equals the scalar step of that row.
    """
    half = 0.5 * dt
    dX1 = dt * f_batch(t, X, U)                                                        # (3)
    dX2 = dt * f_batch(t + half, X + 0.5 * dX1, U)                                     # (4)
    dX3 = dt * f_batch(t + half, X + 0.5 * dX2, U)                                     # (5)
    dX4 = dt * f_batch(t + dt, X + dX3, U)                                             # (6)
    return X + (dX1 + 2.0 * (dX2 + dX3) + dX4) * (1.0 / 6.0)                           # (7)


@lru_cache(maxsize=64)
def scalar_rk4(n_states: int, inputs: tuple[str, ...]) -> Callable:
    """`rk4_step` written out for a plant of `n_states` states whose derivative has a
    scalar form (`Plant.scalar_rates`): `step(f, c, x, u, dt)` returns the same list,
    bit for bit, as `rk4_step` with `f(c, x_0, ..., x_n-1, u[inputs[0]], ...)`.

    A deliberate speed trick: the general step builds eleven lists per step and calls
    the derivative through a list interface; this one keeps every number in a local.
    It is generated, not written out per plant, so there is one RK4 in the code: the
    generated lines perform the operations of `rk4_step`, in its order.
    """
    xs = [f"x{i}" for i in range(n_states)]
    us = [f"u{i}" for i in range(len(inputs))]

    def stage(scale: str, deltas: Optional[str]) -> str:
        if deltas is None:
            args = xs
        else:
            args = [f"x{i} + {scale}{deltas}{i}" for i in range(n_states)]
        return f"f(c, {', '.join(args + us)})"

    lines = ["def step(f, c, x, u, dt):",
             f"    {', '.join(xs)}, = x"]
    lines += [f"    u{i} = u[{name!r}]" for i, name in enumerate(inputs)]
    for k, (scale, deltas) in enumerate([("", None), ("0.5 * ", "a"), ("0.5 * ", "b"),
                                         ("", "e")]):
        name = "abeg"[k]
        lines.append(f"    d = {stage(scale, deltas)}")
        lines += [f"    {name}{i} = dt * d[{i}]" for i in range(n_states)]
    lines.append("    return [" + ", ".join(
        f"x{i} + (a{i} + 2.0 * (b{i} + e{i}) + g{i}) * (1.0 / 6.0)"
        for i in range(n_states)) + "]")
    namespace: dict = {}
    exec(compile("\n".join(lines), f"<scalar rk4, {n_states} states>", "exec"), namespace)
    return namespace["step"]


class Integrator:
    """Steps one plant by a fixed `dt` (s), as `substeps` RK4 steps of dt/substeps each.

    The integrator owns the plant's present state `x` and counts its steps; the time is
    `t0 + steps·dt`, computed from the count so it never accumulates rounding. The
    inputs passed to `step` are held over the whole step, sub-steps included.
    """

    def __init__(self, plant: Plant, dt: float, substeps: int = 1,
                 x: list[float] | None = None, t0: float = 0.0) -> None:
        if not dt > 0.0:
            raise ValueError(f"integration step must be positive, got {dt!r} s")
        if int(substeps) != substeps or substeps < 1:
            raise ValueError(f"substeps must be a positive integer, got {substeps!r}")
        self.plant = plant
        self.dt = float(dt)
        self.substeps = int(substeps)
        self.t0 = float(t0)
        self.steps = 0
        self.x = list(plant.initial_state() if x is None else x)
        if len(self.x) != len(plant.states):
            raise ValueError(f"state vector has {len(self.x)} values, "
                             f"{type(plant).__name__} has {len(plant.states)} states")
        # A plant with its own solver (a co-simulation FMU) is advanced, not integrated.
        self._advance = plant.advance if getattr(plant, "steps_itself", False) else None
        self._scalar_step = scalar_rk4(len(self.x), tuple(plant.inputs))
        # A hybrid plant with a scalar form (`hybrid = True`: the winder's friction brake)
        # keeps the fast step, framed by its begin_step/end_step hooks.
        self._hybrid = bool(getattr(plant, "hybrid", False))

    @property
    def t(self) -> float:
        """The present time (s)."""
        return self.t0 + self.steps * self.dt

    def step(self, u: Mapping[str, float]) -> list[float]:
        """Advance the state by one `dt` with inputs `u` held; returns the new state.

        Each sub-step is framed by the plant's `begin_step` and `end_step` hooks, where a
        hybrid plant fixes its discrete mode for the sub-step and resolves events inside
        it; for a purely continuous plant both return the state unchanged.
        """
        h = self.dt / self.substeps
        plant = self.plant
        if self._advance is not None:
            t, x = self.t, self.x
            for i in range(self.substeps):
                x = self._advance(t + i * h, h, x, u)
            self.x = x
            self.steps += 1
            return x
        scalar = plant.scalar_rates()
        if scalar is not None:
            rates, coefficients = scalar
            step, x = self._scalar_step, self.x
            if self._hybrid:
                t = self.t
                for i in range(self.substeps):
                    start = t + i * h
                    x = plant.begin_step(start, x, u)
                    x = step(rates, coefficients, x, u, h)
                    x = plant.end_step(start + h, x, u)
            else:
                for _ in range(self.substeps):
                    x = step(rates, coefficients, x, u, h)
            self.x = x
            self.steps += 1
            return x
        t, x, f = self.t, self.x, plant.derivatives
        for i in range(self.substeps):
            start = t + i * h
            x = plant.begin_step(start, x, u)
            x = rk4_step(f, start, x, h, u)
            x = plant.end_step(start + h, x, u)
        self.x = x
        self.steps += 1
        return x

    def run(self, u: Mapping[str, float], n_steps: int) -> list[list[float]]:
        """Take `n_steps` steps with constant inputs `u`; returns the state after each."""
        return [self.step(u) for _ in range(n_steps)]

    def output(self, u: Mapping[str, float]) -> dict[str, float]:
        """The plant's output signals at the present state."""
        return self.plant.output(self.x, u)


def jacobian(plant: Plant, x: list[float], u: Mapping[str, float], eps: float = 1e-6,
             t: float = 0.0) -> np.ndarray:
    """∂f/∂x at state `x`, inputs `u`: the plant's own (`Plant.jacobian`: analytic, or
    an FMU's directional derivatives) when it gives one, else by central differences;
    shape (n_states, n_states).

    Each state is perturbed by ±eps·max(1, |x_j|), so states of very different size
    (pressure in Pa next to speed in m/s) are all perturbed relative to their own scale.
    """
    own = getattr(plant, "jacobian", None)
    given = own(t, list(x), u) if own is not None else None
    if given is not None:
        return np.array(given, dtype=float).reshape(len(x), len(x))
    n = len(x)
    J = np.empty((n, n))
    for j in range(n):
        h = eps * max(1.0, abs(x[j]))
        up, down = list(x), list(x)
        up[j] += h
        down[j] -= h
        f_up = plant.derivatives(t, up, u)
        f_down = plant.derivatives(t, down, u)
        J[:, j] = [(a - b) / (2.0 * h) for a, b in zip(f_up, f_down)]
    return J


@dataclass(frozen=True)
class StabilityReport:
    """Whether RK4 with step `dt` resolves the plant's fastest mode at an operating point.

    `fastest` is the largest |λ| (1/s) among the Jacobian's `eigenvalues`; `lambda_dt` is
    fastest·dt. `ok` is False when lambda_dt exceeds `margin`; `suggested_substeps` is the
    smallest k with lambda_dt/k not above the margin (1 when ok).
    """

    eigenvalues: tuple[complex, ...]
    fastest: float
    dt: float
    lambda_dt: float
    margin: float
    ok: bool
    suggested_substeps: int

    def __str__(self) -> str:
        verdict = "ok" if self.ok else f"too long: use {self.suggested_substeps} sub-steps"
        return (f"RK4 step {self.dt * 1e3:g} ms: fastest mode |λ| = {self.fastest:.4g} 1/s, "
                f"|λ|·Δt = {self.lambda_dt:.3g} (margin {self.margin:g}, real-axis limit "
                f"{RK4_REAL_AXIS_LIMIT}) - {verdict}")


def stability_report(plant: Plant, x: list[float], u: Mapping[str, float], dt: float,
                     margin: float = RK4_MARGIN) -> StabilityReport:
    """Check the RK4 step `dt` (s) against the Jacobian eigenvalues at (`x`, `u`)."""
    eigenvalues = np.linalg.eigvals(jacobian(plant, x, u))
    fastest = float(np.max(np.abs(eigenvalues))) if len(eigenvalues) else 0.0
    lambda_dt = fastest * dt
    substeps = max(1, math.ceil(lambda_dt / margin))
    return StabilityReport(eigenvalues=tuple(complex(e) for e in eigenvalues),
                           fastest=fastest, dt=dt, lambda_dt=lambda_dt, margin=margin,
                           ok=lambda_dt <= margin, suggested_substeps=substeps)


def checked_integrator(plant: Plant, dt: float, x: list[float],
                       u: Mapping[str, float]) -> tuple[Integrator, StabilityReport]:
    """An integrator for `plant` at step `dt`, sub-stepped as the stability check asks.

    The check is made at the operating point (`x`, `u`), which should be the fastest one
    the run will visit (for the winder: top speed). If sub-steps are needed a
    RuntimeWarning says so; the tension is never returned silently wrong.
    """
    report = stability_report(plant, x, u, dt)
    if not report.ok:
        warnings.warn(str(report), RuntimeWarning, stacklevel=2)
    return Integrator(plant, dt, substeps=report.suggested_substeps, x=x), report
