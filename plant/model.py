"""The plant interface: named states, inputs and outputs around a derivative function.

A plant is a system of first-order ordinary differential equations, dx/dt = f(t, x, u),
as in equation (1) of the paper. The model only says what the derivatives are; stepping
it in time is the integrator's job (`plant.integrators`), so one model can be integrated
with any step, with or without sub-steps, or in batches.

Conventions, shared by every plant:

- SI units throughout (s, m, m/s, N, Pa, kg·m², V, A).
- A state vector `x` is a plain list of Python floats, ordered as `states`. Derivatives
  are computed on floats, never on numpy arrays, because one machine steps one plant
  every few milliseconds and numpy's per-call overhead would dominate.
- The inputs `u` map input names to floats. They are held constant over a step (and over
  all of its sub-steps): the zero-order hold of the D/A converter in the paper's
  figure 4, where the control software writes its outputs once per scan and the model
  reads the held values in between.
- `outputs` names every signal that other parts of the machine may read (A/D channels,
  traces, the monitor): the states themselves followed by derived values.
- `units` maps signal (and parameter) names to their units ("m", "m3/s", "1"); the
  monitor and the HMI link show them. A name it leaves out has no unit shown.
- `tunable` names the attributes a running plant's `set_parameters` may change (a
  scenario's `parameters` action); a plant that derives coefficients from its
  parameters overrides `set_parameters` (and `tunable_parameters`) instead.
- `operating_points` gives the states and inputs where the RK4 step is checked besides
  the initial state (the fastest point the run will visit).
- `ranges` maps signal (and parameter) names to their (min, max), either None where the
  model gives no bound (an FMU's modelDescription does); the HMI may show them.
- `jacobian` may give ∂f/∂x itself (analytic, or an FMU's directional derivatives) for
  the step check; the default None lets the integrator take finite differences.
- A plant that steps itself with its own solver (a co-simulation FMU) sets
  `steps_itself` and implements `advance`; the integrator then calls it instead of RK4.
- `close` frees what a plant holds outside Python (an FMU's instance and files); the
  default does nothing.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from types import MappingProxyType
from typing import Any, Optional


class Plant(ABC):
    """A dynamic plant: named states, inputs and outputs, and its derivative function.

    Subclasses set the class attributes `states`, `inputs` and `outputs`, hold their
    parameters (a dataclass) in `params` or as attributes, and implement `initial_state`
    and `derivatives`. The default `output` returns the states only. `units` and
    `tunable` are optional (see the module docstring).
    """

    states: tuple[str, ...] = ()
    inputs: tuple[str, ...] = ()
    outputs: tuple[str, ...] = ()
    params: Any = None
    units: Mapping[str, str] = MappingProxyType({})
    ranges: Mapping[str, tuple[Optional[float], Optional[float]]] = MappingProxyType({})
    tunable: tuple[str, ...] = ()
    steps_itself: bool = False

    @abstractmethod
    def initial_state(self) -> list[float]:
        """The state vector at time zero, ordered as `states`."""

    @abstractmethod
    def derivatives(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """dx/dt at time `t` (s) for state `x` and held inputs `u`, ordered as `states`."""

    def output(self, x: list[float], u: Mapping[str, float]) -> dict[str, float]:
        """The signals named by `outputs` for state `x` and inputs `u`."""
        return dict(zip(self.states, x))

    def scalar_rates(self) -> Optional[tuple[Callable[..., Sequence[float]], Any]]:
        """The derivative in scalar form, for the integrator's fast step: `(f, c)` with
        `f(c, x_0, ..., x_n-1, u_0, ..., u_m-1)` returning dx/dt in `states` order (the
        inputs in `inputs` order), equal to `derivatives`. Only for a plant that is
        time-invariant and purely continuous (its `begin_step` and `end_step` do
        nothing). The default: None, the integrator calls `derivatives`."""
        return None

    def begin_step(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """Called by the integrator at the start of every (sub-)step; returns the state to
        step from.

        A hybrid plant (one with discrete modes, like a friction brake that sticks or
        slips) decides its mode here, once per step, from the state at the step start;
        every derivative evaluation inside the step then uses that mode, so RK4 never sees
        a derivative that switches between its four stages. The default does nothing.
        """
        return x

    def end_step(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """Called by the integrator with the state at the end of every (sub-)step, at time
        `t`; returns the state to keep.

        A hybrid plant resolves here an event that happened inside the step (a velocity
        that passed through zero against a friction brake is set to exactly zero). The
        default does nothing.
        """
        return x

    def tunable_parameters(self) -> tuple[str, ...]:
        """The parameters `set_parameters` may change while the plant runs (a scenario's
        fault injection or a changed operating point). The default: the attributes
        named by `tunable` (none unless the class names some)."""
        return tuple(self.tunable)

    def check_parameters(self, changes: Mapping[str, float]) -> None:
        """Raise ValueError (with the reason) if `set_parameters(changes)` would fail."""
        unknown = sorted(set(changes) - set(self.tunable_parameters()))
        if unknown:
            raise ValueError(f"{type(self).__name__} has no tunable parameter '{unknown[0]}'")

    def set_parameters(self, changes: Mapping[str, float]) -> None:
        """Change tunable parameters; the next derivative evaluation uses them. The
        default sets the attributes of that name (the ones `tunable` names)."""
        self.check_parameters(changes)
        for name, value in changes.items():
            setattr(self, name, value)

    def operating_points(self) -> list[tuple[Mapping[str, float], Mapping[str, float]]]:
        """(states, inputs) by name where the RK4 step is checked against the plant's
        fastest mode, besides the initial state; states not named keep their initial
        values, inputs not named their held values. The default: none."""
        return []

    def jacobian(self, t: float, x: list[float], u: Mapping[str, float]
                 ) -> Optional[Sequence[Sequence[float]]]:
        """∂f/∂x at (`t`, `x`, `u`), rows and columns in `states` order, if the plant can
        give it (analytic, or an FMU's directional derivatives); None (the default): the
        step check estimates it by finite differences."""
        return None

    def advance(self, t: float, dt: float, x: list[float], u: Mapping[str, float]
                ) -> list[float]:
        """For a plant with `steps_itself`: the state at `t + dt` from state `x` at `t`,
        inputs `u` held, by the plant's own solver (the integrator calls this instead of
        its RK4 step). Other plants do not implement it."""
        raise NotImplementedError(f"{type(self).__name__} is stepped by the integrator")

    def close(self) -> None:
        """Free what the plant holds outside Python (an FMU's instance and its extracted
        files) when the run ends; safe to call twice. The default does nothing."""

    def state_vector(self, values: Mapping[str, float], default: float = 0.0) -> list[float]:
        """A state vector from a mapping of state names; states not named get `default`.

        Raises ValueError for a name that is not a state of this plant.
        """
        unknown = [name for name in values if name not in self.states]
        if unknown:
            raise ValueError(f"{type(self).__name__} has no state {unknown[0]!r} "
                             f"(states: {', '.join(self.states)})")
        return [float(values.get(name, default)) for name in self.states]
