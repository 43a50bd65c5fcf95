"""One plant of a machine, stepped in its task: the coupling a project describes, and the
runner that integrates the plant and moves values through its channels.

The paper's arrangement (its figure 7b): the plant's equations are integrated in the
timed interrupt, with the integration step equal to the interrupt period, and the
control software reads the plant through the I/O image. At the start of each scan of
the plant's task, the runner advances the plant from the previous scan's start to this
one with its inputs held (the D/A's zero-order hold: the output image only changes when
a task writes its outputs at the end of its scan), then the A/D channels write the new
values into the field side of the input image. A machine may hold several runners, each
in its own task at its own period (a fast axis in a 2 ms interrupt, a slow process in
100 ms). This module knows nothing of the trace or of how tasks are scheduled.
"""

from __future__ import annotations

import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

from plant.integrators import Integrator
from plant.model import Plant

from .io.adc import NotANumber
from .runtime.faults import PlcFault
from .source import Span


@dataclass
class PlantCoupling:
    """The plant, the task that steps it, and its channels to the image; `name` is the
    plant's in a project of named plants (`[plant.tank]`: "tank"), "" for the one
    unnamed plant."""

    plant: Plant
    task: str
    substeps: int = 1
    inputs: list[Any] = field(default_factory=list)    # A/D, digital in, encoders: plant → %I
    outputs: list[Any] = field(default_factory=list)   # D/A, digital out: %Q → plant inputs
    sources: list[Any] = field(default_factory=list)   # generators of plant inputs (S-curve)
    constant_inputs: dict[str, float] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)   # from the step-size check
    name: str = ""
    origin: Optional[Span] = None    # its table in the project file, to locate its faults


class PlantRunner:
    """A coupled plant in motion: its integrator at the task's period, its held inputs,
    and the readers of its signals for the channels and the trace. `field` is the field
    side of the I/O image, `dt_ns` the plant task's period."""

    def __init__(self, coupling: PlantCoupling, field: Any, dt_ns: int):
        self.coupling = coupling
        self.name = coupling.name
        self.plant = coupling.plant
        self.field = field
        self.dt_ns = dt_ns
        self.integrator = Integrator(coupling.plant, dt_ns / 1e9, coupling.substeps)
        # Inputs start at the plant's own start values (an FMU's, an equations plant's
        # initial inputs), else 0, until a channel or source drives them.
        start = getattr(coupling.plant, "default_inputs", {})
        self.inputs: dict[str, float] = {name: float(start.get(name, 0.0))
                                         for name in coupling.plant.inputs}
        self.inputs.update(coupling.constant_inputs)
        self._values: dict[str, float] = {}
        self._values_at = -1    # the integrator's step count `_values` was computed at
        self.last_ns: Optional[int] = None
        # By position: a scenario's channel fault replaces a channel of the list with a
        # wrapper of the same signal.
        self._feeds = [self.signal_reader(channel.signal, channel.value_of)
                       for channel in coupling.inputs]
        self._publish(0.0)
        self._one_step = self._stepper()

    def advance_to(self, now_ns: int) -> int:
        """Advance the plant to its step nearest `now_ns`, its task's start (whole task
        periods, inputs held), and sample it into the input image; the step's own time
        k·Ts (a start the running statement delayed is a few µs late; the plant is not)."""
        last = self.last_ns
        if last is None:      # the first scan: step 0 of the task's grid
            step_ns = round(now_ns / self.dt_ns) * self.dt_ns
        elif now_ns - last == self.dt_ns:     # the plant task on time: one step
            self._one_step()
            step_ns = now_ns
        else:
            steps = max(0, round((now_ns - last) / self.dt_ns))
            for _ in range(steps):
                self._one_step()
            step_ns = last + steps * self.dt_ns
        self.last_ns = step_ns
        return step_ns

    def catch_up(self, now_ns: int) -> None:
        """Take the steps whose time k·Ts has come by `now_ns` (a faster plant's step),
        so that every plant is at its latest step when the trace samples them; the
        plant's own task then finds its step taken."""
        last = self.last_ns
        if last is not None and now_ns - last >= self.dt_ns:
            steps = (now_ns - last) // self.dt_ns
            for _ in range(steps):
                self._one_step()
            self.last_ns = last + steps * self.dt_ns

    @property
    def values(self) -> dict[str, float]:
        """The plant's output signals (`Plant.output`) at the present state, computed
        when first asked after a step: the channels read states and inputs directly, so
        a step that nobody reads the derived outputs of does not compute them."""
        integrator = self.integrator
        if self._values_at != integrator.steps:
            self._values = self.plant.output(integrator.x, self.inputs)
            self._values_at = integrator.steps
        return self._values

    def set_states(self, states: dict[int, float]) -> None:
        """Set states by index (a scenario's `plant` action); the outputs follow."""
        for index, value in states.items():
            self.integrator.x[index] = value
        self._values = self.plant.output(self.integrator.x, self.inputs)
        self._values_at = self.integrator.steps

    def signals(self) -> set[str]:
        """Every signal name the plant gives: its inputs, states and outputs."""
        return set(self.values) | set(self.inputs) | set(self.plant.states)

    def signal_reader(self, signal: str, missing: Optional[Callable[[dict], Any]] = None
                      ) -> Callable[[], Any]:
        """A function reading plant signal `signal` at each step: a plant input, a state
        or a derived output (computed then), inputs first. A name the plant lacks reads
        through `missing(signals)` (a channel's value_of, which says what it misses)."""
        plant = self.plant
        if signal in self.inputs:
            inputs = self.inputs
            return lambda: inputs[signal]
        if signal in plant.states:
            index = list(plant.states).index(signal)
            return lambda: self.integrator.x[index]
        if missing is None or signal in self.values:
            return lambda: self.values[signal]
        return lambda: missing({**self.values, **self.inputs})

    def channel(self, address: str) -> Optional[Any]:
        """The channel (input or output) at `address`, or None."""
        key = address.upper()
        return next((c for c in self.coupling.inputs + self.coupling.outputs
                     if c.address.upper() == key), None)

    def _stepper(self) -> Callable[[], None]:
        """One plant step: the outputs and sources give the held inputs, the integrator
        steps, the input channels follow and sample. A function made once with all it
        touches in locals: it runs at every interrupt."""
        coupling, field = self.coupling, self.field
        outputs, sources, publish = coupling.outputs, coupling.sources, self._publish
        step, inputs, dt = self.integrator.step, self.inputs, self.dt_ns / 1e9

        def one_step() -> None:
            for channel in outputs:
                channel.drive(field, inputs)
            for source in sources:
                source.drive(field, dt, inputs)
            try:      # free unless it raises (Python 3.11's zero-cost exceptions)
                step(inputs)
            except Exception as exc:
                raise plant_fault(self.plant, self.integrator.t, exc) from None
            try:
                publish(dt)
            except NotANumber as exc:
                raise self._diverged(exc) from None

        return one_step

    def _diverged(self, exc: "NotANumber") -> PlcFault:
        """The fault of a plant whose signal became NaN: its state diverged."""
        name = getattr(self.plant, "label", None) or type(self.plant).__name__
        return PlcFault(f"the plant {name} gave {exc.where} = {exc.value} at t = "
                        f"{self.integrator.t:g} s: its state diverged (a step too long "
                        "for the model, or parameters, ranges or inputs it cannot "
                        "compute with)", self.coupling.origin)

    def _publish(self, dt: float) -> None:
        """The input channels follow the plant through a step of `dt` and sample it."""
        field = self.field
        for channel, feed in zip(self.coupling.inputs, self._feeds):
            channel.plant_step(feed(), dt)
            channel.sample(field)


def plant_fault(plant: Plant, t: float, exc: BaseException) -> PlcFault:
    """A fault for an exception a plant's own code raised while stepping from time `t`
    (a Python plant's derivative on a bad value), located at the line of the plant's
    file that raised it, as a PLC fault ends the run (exit status 2 under `stplc run`).
    An exception that names its own file (`path`: an FMU's error) is located there; a
    plant with a `label` (an FMU's file) is named by it."""
    frames = traceback.extract_tb(exc.__traceback__)
    where = frames[-1] if frames else None
    name = getattr(plant, "label", None) or type(plant).__name__
    message = (f"the plant {name} failed in the step from t = {t:g} s: "
               f"{type(exc).__name__}: {exc}")
    own_file = getattr(exc, "path", None)
    file, line = (Path(own_file), 1) if own_file is not None else \
        (Path(where.filename), where.lineno or 1) if where is not None else (None, 1)
    span = None
    if file is not None:
        shown = file.relative_to(Path.cwd()) if file.is_relative_to(Path.cwd()) else file
        span = Span(str(shown), line, 1, line, 1)
    return PlcFault(message, span)
