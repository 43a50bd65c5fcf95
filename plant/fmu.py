"""Plants from FMUs: a Functional Mock-up Unit (the FMI standard, 2.0 or 3.0) run through
fmpy, as a `plant.Plant`.

An FMU is a zip archive: a `modelDescription.xml` naming its variables, and a shared
library per platform behind the FMI functions. It offers one or both of two kinds:

- model exchange ("me"): the FMU gives the derivatives of its continuous states, stplc's
  integrator steps them (RK4, sub-steps, the step-size check: with the FMU's directional
  derivatives when it provides them, else finite differences). The plant's states are
  the FMU's continuous states, named by its state variables; after every (sub-)step the
  FMU's events are handled: a step event (completedIntegratorStep), a time event whose
  time has come, a state event (an event indicator changed sign), each at the end of the
  step in which it happened, as a fixed-step sampler sees it.
- co-simulation ("cs"): the FMU steps itself with its own solver (`doStep` over the
  plant task's period, or each sub-step). The plant's "states" are the FMU's outputs:
  what it gives at each communication point. They cannot be set from outside (a
  scenario's `plant` action on one is an error at the next step).

Inputs, outputs and parameters are the FMU's variables of those causalities (Real,
Integer, Enumeration, Boolean; FMI 3.0's floats and integers of any width), by name, with
units and min/max ranges from the model description; a Boolean reads 1.0/0.0 and is set
TRUE by a nonzero value. Parameters are set before initialization (`load_fmu`), tunable
ones also while running (`set_parameters`).

`load_fmu(path)` checks the archive, extracts it into a temporary folder of its own (two
plants of one FMU never share an instance, nor its library's globals), instantiates and
initializes it; `close()` (or garbage collection, or the interpreter's exit) frees both.
Mistakes raise FmuError (FmuParameterError for a parameter) naming the file and the
variable; an FMI call that fails while the plant runs raises FmuStepError with the FMU's
own log messages.
"""

from __future__ import annotations

import ctypes
import math
import shutil
import tempfile
import weakref
import xml.etree.ElementTree as ElementTree
import zipfile
import zlib
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any, Optional

from plant.model import Plant

KINDS = {"me": "model exchange", "cs": "co-simulation"}

# The variable types a plant signal or parameter may have, and the fmpy accessor
# (`get<name>`, `set<name>`) of each, per FMI version.
_ACCESSORS = {
    2: {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean"},
    3: {**{t: t for t in ("Float64", "Float32", "Int8", "UInt8", "Int16", "UInt16", "Int32",
                          "UInt32", "Int64", "UInt64", "Boolean")}, "Enumeration": "Int64"},
}
_NATIVE_FOLDER = {2: "linux64", 3: "x86_64-linux"}     # replaced by fmpy's at import


class FmuError(ValueError):
    """An FMU that cannot be a plant, or a use of it that it does not allow; the message
    names the file (and the variable)."""


class FmuParameterError(FmuError):
    """A parameter an FMU does not have, cannot take, or rejected."""


class FmuStepError(RuntimeError):
    """An FMI call that failed while the plant ran (the message names the FMU, the call,
    the time and what the FMU logged); `path` is the FMU's file."""

    def __init__(self, message: str, path: Path):
        super().__init__(message)
        self.path = path


@dataclass(frozen=True)
class FmuVariable:
    """A variable of an FMU that stplc can read or write: its name, value reference, type
    (the model description's: Real, Float64, Boolean, ...), causality, variability, unit
    and range (None where the model description gives none), and start value."""

    name: str
    vr: int
    type: str
    causality: str
    variability: str
    unit: str = ""
    low: Optional[float] = None
    high: Optional[float] = None
    start: Optional[str] = None


@dataclass
class FmuInfo:
    """What an FMU's archive says, read without running it: `label` names it in
    messages (the path as the user wrote it), `kinds` the kinds it offers ("me", "cs"),
    `identifiers` each kind's model identifier (its library's name), `variables` the
    usable ones by name, `states` the model-exchange states in the FMU's order (with
    `derivatives`, their derivatives' variables), `event_indicators` their number, and
    `directional` the kinds that provide directional derivatives."""

    path: Path
    label: str
    fmi_version: int
    model_name: str
    token: str
    kinds: tuple[str, ...]
    identifiers: dict[str, str]
    variables: dict[str, FmuVariable]
    states: tuple[FmuVariable, ...]
    derivatives: tuple[FmuVariable, ...]
    event_indicators: int
    directional: frozenset[str]
    needs_completed_step: bool
    description: Any = field(default=None, repr=False)    # fmpy's ModelDescription

    def of_causality(self, *causalities: str) -> list[FmuVariable]:
        """The usable variables of these causalities, in the model description's order."""
        return [v for v in self.variables.values() if v.causality in causalities]


def read_fmu(path: Path | str, label: Optional[str] = None) -> FmuInfo:
    """Check an FMU's archive and read its model description (FmuError naming the file:
    missing, not a zip, a broken archive, no or a bad model description, FMI 1.0, no
    binary for this platform, which lists the platforms it has)."""
    path = Path(path)
    label = label or str(path)
    if not path.is_file():
        raise FmuError(f"{label}: no such file")
    if not zipfile.is_zipfile(path):
        with open(path, "rb") as file:
            zip_start = file.read(4) == b"PK\x03\x04"
        if zip_start:
            raise FmuError(f"{label} is a broken archive: a zip without its central "
                           "directory (truncated?)")
        raise FmuError(f"{label} is not an FMU: it is not a zip archive")
    try:
        with zipfile.ZipFile(path) as archive:
            bad = archive.testzip()
            names = archive.namelist()
            xml = archive.read("modelDescription.xml") if "modelDescription.xml" in names \
                else None
    except (zipfile.BadZipFile, zlib.error, OSError, EOFError, ValueError) as exc:
        raise FmuError(f"{label} is a broken archive: {exc}") from None
    if bad is not None:
        raise FmuError(f"{label} is a broken archive: '{bad}' fails its checksum")
    if xml is None:
        raise FmuError(f"{label} is not an FMU: it has no modelDescription.xml")
    try:
        root = ElementTree.fromstring(xml)
    except ElementTree.ParseError as exc:
        raise FmuError(f"{label}: modelDescription.xml is not XML: {exc}") from None
    version = root.get("fmiVersion", "")
    if version.startswith("1."):
        raise FmuError(f"{label} is an FMI {version} FMU: stplc runs FMI 2.0 and 3.0 FMUs "
                       "(export it again for FMI 2.0 or 3.0)")
    if version != "2.0" and not version.startswith("3."):
        raise FmuError(f"{label}: modelDescription.xml has fmiVersion {version!r}, not 2.0 "
                       "or 3.0")
    fmpy = _fmpy(label)
    try:
        description = fmpy.read_model_description(str(path))
    except Exception as exc:     # fmpy's validation, lxml's parser: the reason as it says
        raise FmuError(f"{label}: modelDescription.xml: {exc}") from None
    major = description.fmiMajorVersion
    kinds, identifiers = [], {}
    for kind, interface in (("cs", description.coSimulation),
                            ("me", description.modelExchange)):
        if interface is not None:
            kinds.append(kind)
            identifiers[kind] = interface.modelIdentifier
    if not kinds:
        raise FmuError(f"{label} offers neither co-simulation nor model exchange")
    _check_binaries(label, names, major, set(identifiers.values()))
    variables = _usable_variables(description, major)
    states, derivatives = [], []
    for unknown in description.derivatives:
        state = unknown.variable.derivative
        if state is None or state.name not in variables:
            raise FmuError(f"{label}: the derivative '{unknown.variable.name}' names no state "
                           "variable stplc can set (a Real or Float64)")
        states.append(variables[state.name])
        derivatives.append(_variable(unknown.variable, major))
    directional = frozenset(kind for kind in kinds
                            if _provides_directional(root, kind, major))
    me = description.modelExchange
    return FmuInfo(path=path, label=label, fmi_version=major,
                   model_name=description.modelName or path.stem,
                   token=description.guid, kinds=tuple(kinds), identifiers=identifiers,
                   variables=variables, states=tuple(states), derivatives=tuple(derivatives),
                   event_indicators=(description.numberOfEventIndicators if major == 2
                                     else len(description.eventIndicators)),
                   directional=directional,
                   needs_completed_step=bool(me and me.needsCompletedIntegratorStep),
                   description=description)


def load_fmu(path: Path | str, kind: Optional[str] = None,
             parameters: Optional[Mapping[str, Any]] = None,
             label: Optional[str] = None) -> "FmuPlant":
    """The plant of the FMU at `path`, instantiated and initialized: `kind` "cs"
    (co-simulation, the default when the FMU offers it) or "me" (model exchange),
    `parameters` set before initialization. `label` names the FMU in messages (default:
    the path)."""
    info = read_fmu(path, label)
    if kind is None:
        kind = "cs" if "cs" in info.kinds else "me"
    if kind not in KINDS:
        raise FmuError(f"{info.label}: the kind must be \"cs\" (co-simulation) or \"me\" "
                       f"(model exchange), not {kind!r}")
    if kind not in info.kinds:
        offered = " and ".join(KINDS[k] for k in info.kinds)
        raise FmuError(f"{info.label} offers no {KINDS[kind]} (it offers {offered})")
    cls = FmuModelExchange if kind == "me" else FmuCoSimulation
    return cls(info, dict(parameters or {}))


class FmuPlant(Plant):
    """An FMU as a plant (see the module docstring); `FmuModelExchange` and
    `FmuCoSimulation` are its two kinds. `label` names the FMU in messages, `info` is
    what its archive says, `kind` "me" or "cs"."""

    kind = ""

    def __init__(self, info: FmuInfo, parameters: Mapping[str, Any]):
        self.info = info
        self.label = info.label
        self.fmi_version = info.fmi_version
        self._parameters = {v.name: v for v in info.of_causality("parameter")}
        self.tunable = tuple(name for name, v in self._parameters.items()
                             if v.variability == "tunable")
        inputs = info.of_causality("input")
        self.inputs = tuple(v.name for v in inputs)
        self.default_inputs = {v.name: _start(v) for v in inputs}    # the FMU's start values
        self._declare_signals()
        named = [*self._parameters.values(), *inputs, *info.states,
                 *info.of_causality("output")]
        self.units = {v.name: v.unit for v in named if v.unit}
        self.ranges = {v.name: (v.low, v.high) for v in named
                       if v.low is not None or v.high is not None}
        self._check_parameters(parameters, "")
        self._instance = _Instance(info, self.kind)
        self._finalizer = weakref.finalize(self, self._instance.release)
        self.fmu = self._instance.fmu
        self._input_values = _Values(self.fmu, info.fmi_version, inputs)
        self._last_inputs: Optional[list[float]] = None
        try:
            if parameters:
                _Values(self.fmu, info.fmi_version,
                        [self._parameters[n] for n in parameters]).set(parameters.values())
        except Exception as exc:
            self.close()
            raise FmuParameterError(f"{self.label} rejected the parameters "
                                    f"{_listing(parameters)}: {self._instance.reason(exc)}") \
                from None
        try:
            self._initialize()
        except Exception as exc:
            self.close()
            raise FmuError(f"{self.label}: the initialization failed: "
                           f"{self._instance.reason(exc)}") from None

    def _declare_signals(self) -> None:
        """Set `states` and `outputs` (the kinds differ)."""
        raise NotImplementedError

    def _initialize(self) -> None:
        """Initialize the instantiated FMU (its parameters set) and read its state."""
        raise NotImplementedError

    def close(self) -> None:
        """Free the FMU's instance and remove its extracted files (safe to call twice)."""
        self._finalizer()

    # -------------------------------------------------------------- parameters

    def tunable_parameters(self) -> tuple[str, ...]:
        """The FMU's parameters of variability tunable."""
        return self.tunable

    def check_parameters(self, changes: Mapping[str, float]) -> None:
        """ValueError for a change that is no tunable parameter or is out of its range."""
        self._check_parameters(changes, "tunable ")

    def set_parameters(self, changes: Mapping[str, float]) -> None:
        """Set tunable parameters of the running FMU; the next step uses them."""
        self.check_parameters(changes)
        values = _Values(self.fmu, self.fmi_version, [self._parameters[n] for n in changes])
        try:
            self._instance.check_open()
            self._set_while_running(values, list(changes.values()))
        except Exception as exc:
            raise FmuStepError(f"{self.label} rejected the parameters {_listing(changes)}: "
                               f"{self._instance.reason(exc)}", self.info.path) from None

    def _set_while_running(self, values: "_Values", given: list[Any]) -> None:
        values.set(given)

    def _check_parameters(self, changes: Mapping[str, Any], which: str) -> None:
        """FmuParameterError for a name that is no parameter (or no tunable one, `which`
        "tunable "), a value of the wrong type, or one outside the parameter's range."""
        known = self.tunable if which else tuple(self._parameters)
        for name, value in changes.items():
            if name not in known:
                variable = self.info.variables.get(name)
                if variable is not None and variable.causality == "parameter":
                    reason = f"'{name}' is a {variable.variability} parameter of " \
                             f"{self.label}: it can be set only before the run " \
                             "([plant] parameters)"
                elif variable is not None:
                    reason = f"'{name}' is {_article(variable.causality)} of " \
                             f"{self.label}, not a parameter"
                else:
                    reason = f"{self.label} has no {which}parameter '{name}'"
                raise FmuParameterError(f"{reason} ({which}parameters: "
                                        f"{', '.join(known) or 'none'})")
            variable = self._parameters[name]
            if isinstance(value, bool) != (variable.type == "Boolean") or \
                    not isinstance(value, (int, float)):
                wanted = "true or false" if variable.type == "Boolean" else "a number"
                raise FmuParameterError(f"{self.label}: the parameter '{name}' takes "
                                        f"{wanted}, not {value!r}")
            if variable.low is not None and value < variable.low:
                raise FmuParameterError(f"{self.label}: {name} = {value!r} is below its "
                                        f"minimum {variable.low:g}")
            if variable.high is not None and value > variable.high:
                raise FmuParameterError(f"{self.label}: {name} = {value!r} is above its "
                                        f"maximum {variable.high:g}")

    # -------------------------------------------------------------- calls

    def _set_inputs(self, u: Mapping[str, float]) -> None:
        """Set the inputs, when they differ from the ones set last (held over a step)."""
        values = [u[name] for name in self.inputs]
        if values != self._last_inputs:
            self._input_values.set(values)
            self._last_inputs = values

    def _failure(self, exc: BaseException, t: float) -> Exception:
        """An FMI call's exception as the plant's failure at time `t`."""
        if isinstance(exc, (FmuStepError, FmuError)):
            return exc
        return FmuStepError(f"{self.label} ({KINDS[self.kind]}, FMI {self.fmi_version}.0) "
                            f"at t = {t:g} s: {self._instance.reason(exc)}", self.info.path)


class FmuModelExchange(FmuPlant):
    """A model-exchange FMU: stplc's integrator steps its continuous states."""

    kind = "me"

    def _declare_signals(self) -> None:
        info = self.info
        if not info.states:
            raise FmuError(f"{self.label} (model exchange) has no continuous states: there "
                           "is nothing for stplc to integrate (use its co-simulation, or a "
                           "model with states)")
        self.states = tuple(v.name for v in info.states)
        self._output_variables = [v for v in info.of_causality("output")
                                  if v.name not in self.states]
        self.outputs = (*self.states, *(v.name for v in self._output_variables))

    def _initialize(self) -> None:
        fmu, n = self.fmu, len(self.states)
        self._output_values = _Values(fmu, self.fmi_version, self._output_variables)
        self._x = (ctypes.c_double * n)()
        self._dx = (ctypes.c_double * n)()
        self._z = (ctypes.c_double * self.info.event_indicators)()
        self._state_vrs = [v.vr for v in self.info.states]
        self._derivative_vrs = [v.vr for v in self.info.derivatives]
        self._directional = "me" in self.info.directional
        two = self.fmi_version == 2
        self._set_states = fmu.setContinuousStates
        self._get_derivatives = fmu.getDerivatives if two else fmu.getContinuousStateDerivatives
        self._update = fmu.newDiscreteStates if two else fmu.updateDiscreteStates
        self._t = 0.0
        self._t_set: Optional[float] = None     # the time and states the FMU was given
        self._x_set: Optional[list[float]] = None
        self._next_event: Optional[float] = None
        self._instance.initialize(self.fmi_version)
        self._update_discrete_states(0.0)     # in event mode after initialization
        fmu.enterContinuousTimeMode()
        fmu.getContinuousStates(self._x, n)
        self._initial = list(self._x)
        self._indicators = self._event_indicators()

    def initial_state(self) -> list[float]:
        """The FMU's continuous states after its initialization."""
        return list(self._initial)

    def _at(self, t: float, x: Sequence[float], u: Mapping[str, float]) -> None:
        """Give the FMU the time, the state and the inputs (each only when it differs
        from what the FMU has: a step's end is the next one's start)."""
        self._instance.check_open()
        if t != self._t_set:
            self.fmu.setTime(t)
            self._t_set = t
        if x != self._x_set:
            self._x[:] = x
            self._set_states(self._x, len(self._x))
            self._x_set = list(x)
        self._set_inputs(u)

    def derivatives(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """The FMU's state derivatives at `t`, `x`, `u`."""
        try:
            self._at(t, x, u)
            self._get_derivatives(self._dx, len(self._dx))
        except Exception as exc:
            raise self._failure(exc, t) from None
        return list(self._dx)

    def end_step(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """The step to `t` completed: handle a step, time or state event that happened
        in it (the FMU's discrete states update; its continuous states may jump)."""
        fmu = self.fmu
        self._t = t
        try:
            self._at(t, x, u)
            event = False
            if self.info.needs_completed_step:
                event, terminate = fmu.completedIntegratorStep()
                if terminate:
                    raise self._terminated(t)
            before, now = self._indicators, self._event_indicators()
            event = event or any((a > 0.0) != (b > 0.0) for a, b in zip(before, now))
            event = event or (self._next_event is not None and t >= self._next_event)
            if event:
                fmu.enterEventMode()
                if self._update_discrete_states(t):
                    fmu.enterContinuousTimeMode()
                    fmu.getContinuousStates(self._x, len(self._x))
                    x, self._x_set = list(self._x), list(self._x)     # the integrator's own
                else:
                    fmu.enterContinuousTimeMode()
                now = self._event_indicators()
            self._indicators = now
        except Exception as exc:
            raise self._failure(exc, t) from None
        return x

    def output(self, x: list[float], u: Mapping[str, float]) -> dict[str, float]:
        """The states and the FMU's outputs at state `x` and inputs `u`."""
        try:
            self._at(self._t, x, u)
            values = self._output_values.get()
        except Exception as exc:
            raise self._failure(exc, self._t) from None
        return {**dict(zip(self.states, x)),
                **dict(zip((v.name for v in self._output_variables), values))}

    def jacobian(self, t: float, x: list[float], u: Mapping[str, float]
                 ) -> Optional[list[list[float]]]:
        """∂(dx/dt)/∂x from the FMU's directional derivatives, one column per state
        (None when the FMU does not provide them: finite differences instead)."""
        if not self._directional:
            return None
        n = len(x)
        try:
            self._at(t, x, u)
            columns = [self.fmu.getDirectionalDerivative(
                self._derivative_vrs, self._state_vrs, [1.0 if i == j else 0.0
                                                        for i in range(n)])
                for j in range(n)]
        except Exception as exc:
            raise self._failure(exc, t) from None
        return [[columns[j][i] for j in range(n)] for i in range(n)]

    def _set_while_running(self, values: "_Values", given: list[Any]) -> None:
        # Tunable parameters change in event mode; the discrete states follow at once.
        self.fmu.enterEventMode()
        values.set(given)
        self._update_discrete_states(self._t)
        self.fmu.enterContinuousTimeMode()
        self._indicators = self._event_indicators()

    def _event_indicators(self) -> list[float]:
        if not len(self._z):
            return []
        self.fmu.getEventIndicators(self._z, len(self._z))
        return list(self._z)

    def _update_discrete_states(self, t: float) -> bool:
        """The event iteration, in event mode: whether the continuous states changed."""
        changed = False
        while True:
            needed, terminate, _, values_changed, next_defined, next_time = self._update()
            if terminate:
                raise self._terminated(t)
            changed = changed or bool(values_changed)
            if not needed:
                break
        self._next_event = float(next_time) if next_defined else None
        return changed

    def _terminated(self, t: float) -> FmuStepError:
        return FmuStepError(f"{self.label} (model exchange) asked to end the simulation at "
                            f"t = {t:g} s{self._instance.logged()}", self.info.path)


class FmuCoSimulation(FmuPlant):
    """A co-simulation FMU: it steps itself (`advance`); its outputs are the plant's
    states, which cannot be set from outside."""

    kind = "cs"
    steps_itself = True

    def _declare_signals(self) -> None:
        self._output_variables = self.info.of_causality("output")
        if not self._output_variables:
            raise FmuError(f"{self.label} (co-simulation) has no outputs stplc can read")
        self.states = tuple(v.name for v in self._output_variables)
        self.outputs = self.states

    def _initialize(self) -> None:
        self._output_values = _Values(self.fmu, self.fmi_version, self._output_variables)
        self._instance.initialize(self.fmi_version)
        self._now = tuple(self._output_values.get())

    def initial_state(self) -> list[float]:
        """The FMU's outputs after its initialization."""
        return list(self._now)

    def derivatives(self, t: float, x: list[float], u: Mapping[str, float]) -> list[float]:
        """Not defined: a co-simulation FMU integrates itself (see `advance`)."""
        raise FmuError(f"{self.label} is run as co-simulation: it gives no derivatives "
                       "(its own solver steps it)")

    def jacobian(self, t: float, x: list[float], u: Mapping[str, float]) -> list[list[float]]:
        """Zero: stplc's RK4 does not step a co-simulation FMU, so its step check has
        nothing to check (the FMU's own solver chooses its steps)."""
        return [[0.0] * len(x) for _ in x]

    def advance(self, t: float, dt: float, x: list[float], u: Mapping[str, float]
                ) -> list[float]:
        """`doStep` from `t` over `dt` with inputs `u`; the outputs at `t + dt`. `x`
        must be the outputs the previous step gave (FmuStepError if something set
        them: a co-simulation FMU's outputs are its own)."""
        if tuple(x) != self._now:
            changed = next(i for i, (a, b) in enumerate(zip(x, self._now)) if a != b)
            offer = (f"; run it as model exchange (\"{self.label}:me\") to set its states"
                     if "me" in self.info.kinds else "")
            raise FmuStepError(
                f"{self.label} (co-simulation) at t = {t:g} s: its output "
                f"'{self.states[changed]}' was set to {x[changed]:g} (a scenario's plant "
                "action or [plant] initial), but a co-simulation FMU's outputs are its "
                f"own and cannot be set{offer}", self.info.path)
        try:
            self._instance.check_open()
            self._set_inputs(u)
            done = self.fmu.doStep(t, dt)
            if done is not None and (done[1] or done[2]):     # FMI 3.0: terminate, early
                raise FmuStepError(f"{self.label} (co-simulation) ended its step from "
                                   f"t = {t:g} s early or asked to end the simulation"
                                   f"{self._instance.logged()}", self.info.path)
            self._now = tuple(self._output_values.get())
        except Exception as exc:
            raise self._failure(exc, t) from None
        return list(self._now)

    def output(self, x: list[float], u: Mapping[str, float]) -> dict[str, float]:
        """The outputs: the states."""
        return dict(zip(self.states, x))


# --------------------------------------------------------------------------- internals

class _Instance:
    """One instantiated FMU: its extracted files, fmpy's object, the callbacks that
    must outlive it, and the last messages it logged. `release` frees all (once)."""

    def __init__(self, info: FmuInfo, kind: str):
        fmpy = _fmpy(info.label)
        self.label = info.label
        self.log: deque[str] = deque(maxlen=6)
        self.folder: Optional[str] = tempfile.mkdtemp(prefix="stplc-fmu-")
        self.fmu: Any = None
        try:
            fmpy.extract(str(info.path), self.folder)
            self.fmu = self._instantiate(info, kind)
        except Exception as exc:
            self.release()
            raise FmuError(f"{info.label}: cannot instantiate its {KINDS[kind]}: "
                           f"{self.reason(exc)}") from None

    def _instantiate(self, info: FmuInfo, kind: str) -> Any:
        arguments = dict(guid=info.token, unzipDirectory=self.folder,
                         modelIdentifier=info.identifiers[kind], instanceName=info.model_name)
        if info.fmi_version == 2:
            from fmpy import calloc, free
            from fmpy import fmi2

            fmu = (fmi2.FMU2Model if kind == "me" else fmi2.FMU2Slave)(**arguments)
            callbacks = fmi2.fmi2CallbackFunctions()
            callbacks.logger = fmi2.fmi2CallbackLoggerTYPE(self._log2)
            callbacks.allocateMemory = fmi2.fmi2CallbackAllocateMemoryTYPE(calloc)
            callbacks.freeMemory = fmi2.fmi2CallbackFreeMemoryTYPE(free)
            try:
                from fmpy.logging import addLoggerProxy     # formats printf-style messages

                addLoggerProxy(ctypes.byref(callbacks))
            except Exception:    # without the proxy the messages arrive unformatted
                pass
            self.callbacks = callbacks
            fmu.instantiate(callbacks=callbacks)
        else:
            from fmpy import fmi3

            fmu = (fmi3.FMU3Model if kind == "me" else fmi3.FMU3Slave)(**arguments)
            fmu.instantiate(logMessage=self._log3)
        return fmu

    def check_open(self) -> None:
        """FmuError once the instance is released (its library is unloaded: a call into
        it would crash the process)."""
        if self.fmu is None:
            raise FmuError(f"{self.label}: the plant is closed (its FMU instance is freed)")

    def initialize(self, fmi_version: int) -> None:
        """Initialize at time zero (after the parameters are set)."""
        if fmi_version == 2:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()

    def _log2(self, environment, instance, status, category, message) -> None:
        self._keep(status, message)

    def _log3(self, environment, status, category, message) -> None:
        self._keep(status, message)

    def _keep(self, status: int, message: bytes) -> None:
        # A ctypes callback: it must not raise into the FMU's C code.
        try:
            label = ("ok", "warning", "discard", "error", "fatal", "pending")[status]
            self.log.append(f"[{label}] {message.decode('utf-8', 'replace')}")
        except Exception:
            pass

    def logged(self) -> str:
        """What the FMU logged lately, as the tail of a message ("" if nothing)."""
        return f"; the FMU logged: {' '.join(self.log)}" if self.log else ""

    def reason(self, exc: BaseException) -> str:
        """An exception from fmpy or the FMU as the reason in a message."""
        text = str(exc) or type(exc).__name__
        text = text[:-1] if text.endswith(".") else text
        logged, self.log = self.logged(), deque(maxlen=6)
        return text + logged

    def release(self) -> None:
        """Terminate and free the instance (unloading its library), remove the files."""
        fmu, self.fmu = self.fmu, None
        if fmu is not None and getattr(fmu, "component", None):
            for call in (fmu.terminate, fmu.freeInstance):
                try:
                    call()
                except Exception:     # a failing FMU is released all the same
                    pass
        folder, self.folder = self.folder, None
        if folder is not None:
            shutil.rmtree(folder, ignore_errors=True)


class _Values:
    """Reads and writes a fixed list of variables, one FMI call per variable type."""

    def __init__(self, fmu: Any, fmi_version: int, variables: Sequence[FmuVariable]):
        accessors = _ACCESSORS[fmi_version]
        groups: dict[str, list[tuple[int, FmuVariable]]] = {}
        for position, variable in enumerate(variables):
            groups.setdefault(accessors[variable.type], []).append((position, variable))
        self.size = len(variables)
        self.groups = [(getattr(fmu, f"get{name}"), getattr(fmu, f"set{name}"),
                        [v.vr for _, v in members], [p for p, _ in members],
                        _to_fmu(name)) for name, members in groups.items()]

    def get(self) -> list[float]:
        """The values as floats (a Boolean as 1.0 or 0.0), in the variables' order."""
        out = [0.0] * self.size
        for getter, _, vrs, positions, _ in self.groups:
            for position, value in zip(positions, getter(vrs)):
                out[position] = float(value)
        return out

    def set(self, values: Sequence[Any] | Any) -> None:
        """Set the values, given in the variables' order."""
        values = list(values)
        for _, setter, vrs, positions, convert in self.groups:
            setter(vrs, [convert(values[p]) for p in positions])


def _to_fmu(accessor: str) -> Any:
    """How a float becomes a value of an accessor's type."""
    if accessor == "Boolean":
        return lambda value: bool(value)
    if accessor.startswith(("Int", "UInt")) or accessor == "Integer":
        return lambda value: int(round(value))
    return float


def _fmpy(label: str) -> Any:
    """fmpy, imported when an FMU is first read (FmuError without it)."""
    try:
        import fmpy
    except ImportError:
        raise FmuError(f"{label}: running an FMU needs fmpy (pip install 'stplc[fmu]')") \
            from None
    _NATIVE_FOLDER.update({2: fmpy.platform, 3: fmpy.platform_tuple})
    return fmpy


def _check_binaries(label: str, names: list[str], fmi_version: int,
                    identifiers: set[str]) -> None:
    """FmuError unless the archive has this platform's library for every identifier;
    the message lists the platforms it has."""
    import fmpy

    folder = _NATIVE_FOLDER[fmi_version]
    for identifier in sorted(identifiers):
        wanted = f"binaries/{folder}/{identifier}{fmpy.sharedLibraryExtension}"
        if wanted in names:
            continue
        platforms = sorted({name.split("/")[1] for name in names
                            if name.startswith("binaries/") and name.count("/") >= 2
                            and name.split("/")[2]})
        has_sources = any(name.startswith("sources/") for name in names)
        found = f"it has binaries for {', '.join(platforms)}" if platforms else \
            "it has no binaries" + (", only sources (compile them for this platform, e.g. "
                                    "with fmpy's `compile_platform_binary`)"
                                    if has_sources else "")
        raise FmuError(f"{label} has no binary for this platform, {folder} ({wanted}): "
                       f"{found}")


def _usable_variables(description: Any, fmi_version: int) -> dict[str, FmuVariable]:
    """The scalar variables of the types stplc reads and writes, by name."""
    accessors = _ACCESSORS[fmi_version]
    return {v.name: _variable(v, fmi_version) for v in description.modelVariables
            if v.type in accessors and not v.dimensions}


def _variable(v: Any, fmi_version: int) -> FmuVariable:
    """fmpy's model variable as an FmuVariable (the declared type fills in the unit and
    the range a variable does not give itself)."""
    declared = v.declaredType or SimpleNamespace(unit=None, min=None, max=None)
    return FmuVariable(name=v.name, vr=v.valueReference, type=v.type,
                       causality=v.causality or "local",
                       variability=v.variability or "continuous",
                       unit=v.unit or declared.unit or "",
                       low=_number(v.min if v.min is not None else declared.min),
                       high=_number(v.max if v.max is not None else declared.max),
                       start=v.start)


def _number(text: Optional[str]) -> Optional[float]:
    """A finite number from the model description's text, else None."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def _start(variable: FmuVariable) -> float:
    """A variable's start value as a float (a Boolean's 1.0 or 0.0; 0.0 without one)."""
    boolean = {"true": 1.0, "1": 1.0, "false": 0.0, "0": 0.0}.get(variable.start or "")
    return boolean if boolean is not None else (_number(variable.start) or 0.0)


def _provides_directional(root: ElementTree.Element, kind: str, fmi_version: int) -> bool:
    """Whether the model description says the kind gives directional derivatives
    (FMI 2.0: providesDirectionalDerivative; FMI 3.0: providesDirectionalDerivatives)."""
    element = root.find("ModelExchange" if kind == "me" else "CoSimulation")
    name = "providesDirectionalDerivative" + ("" if fmi_version == 2 else "s")
    return element is not None and element.get(name) in ("true", "1")


def _listing(values: Mapping[str, Any]) -> str:
    return "(" + ", ".join(f"{k} = {v!r}" for k, v in values.items()) + ")"


def _article(causality: str) -> str:
    return ("an " if causality[0] in "aeiou" else "a ") + causality
