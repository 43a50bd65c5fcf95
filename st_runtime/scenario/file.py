"""The scenario file: its data types (`Scenario`, `Action`, `Expectation`), loading and
validation, the format the package's docstring describes.

Owns the TOML keys, the value kinds and the time literals of a scenario file, and
`ScenarioError`. It checks a file on its own: it must not look at a machine or a program
(the names a scenario uses are resolved by `binding`), nor run anything.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

from ..frontend.literals import LiteralError, duration_ns
from ..runtime.image import parse_address
from ..source import toml_error_place
from .plc import describe_plc, parse_plc_keys
from .text import number_text, duration_text


class ScenarioError(Exception):
    """A mistake in a scenario file (or a project it cannot run on); `str()` locates it."""


@dataclass
class Action:
    """One `[[action]]`: its time and what it does."""

    index: int
    at_ns: int
    set: dict[str, Any] = field(default_factory=dict)
    ramp: Optional[dict[str, Any]] = None       # target, to, over_ns
    force: dict[str, Any] = field(default_factory=dict)
    unforce: list[str] = field(default_factory=list)
    plant: dict[str, float] = field(default_factory=dict)
    parameters: dict[str, float] = field(default_factory=dict)
    channel: dict[str, dict[str, Any]] = field(default_factory=dict)   # address → faults
    plc: Optional[str] = None                   # "stop" or "run"
    restart: Optional[dict[str, Any]] = None    # kind, off_ns

    def describe(self) -> str:
        """One line for a monitor: `#3 at 10s: set GLOBALS.hmiRun = True`."""
        parts = [f"set {k} = {v}" for k, v in self.set.items()]
        if self.ramp is not None:
            parts.append(f"ramp {self.ramp['target']} to {self.ramp['to']}")
        parts += [f"force {k} = {v}" for k, v in self.force.items()]
        parts += [f"unforce {k}" for k in self.unforce]
        parts += [f"plant {k} = {v}" for k, v in self.plant.items()]
        parts += [f"parameter {k} = {v}" for k, v in self.parameters.items()]
        parts += [f"channel {k} {v}" for k, v in self.channel.items()]
        parts += describe_plc(self)
        return f"#{self.index} at {duration_text(self.at_ns)}: " + ", ".join(parts)


@dataclass
class Expectation:
    """One `[[expect]]`."""

    index: int
    kind: str
    signal: Optional[str] = None
    low: Optional[float] = None
    high: Optional[float] = None
    equals: Any = None
    from_ns: int = 0
    to_ns: Optional[int] = None
    after_ns: Optional[int] = None
    within_ns: Optional[int] = None
    limit: Optional[float] = None      # max_step: signal units; max_scan_time: ns
    task: Optional[str] = None
    equals_text: Optional[str] = None   # `equals` as written (an enum value's name)
    trace: Optional[Path] = None        # matches_trace: the golden trace file
    signals: list[str] = field(default_factory=list)          # matches_trace: compared
    tolerance: dict[str, float] = field(default_factory=dict)  # per signal ("*": others)
    golden: Any = None                  # matches_trace: (times, columns) read from `trace`

    def describe(self) -> str:
        """`within plant.t1 [780, 820] from 80s to 100s`."""
        parts = [self.kind]
        if self.kind == "max_scan_time":
            parts.append(f"{self.task} <= {duration_text(self.limit)}")
        elif self.kind == "matches_trace":
            parts.append(str(self.trace.name))
        elif self.signal is not None:
            parts.append(self.signal)
        if self.equals is not None:
            parts.append(f"= {self.equals_text or number_text(self.equals)}")
        elif self.kind in ("within", "settles") or (self.low is not None and self.high is not None):
            parts.append(f"[{number_text(self.low)}, {number_text(self.high)}]")
        elif self.low is not None:
            parts.append(f">= {number_text(self.low)}")
        elif self.high is not None:
            parts.append(f"<= {number_text(self.high)}")
        if self.kind == "max_step":
            parts.append(f"|step| <= {number_text(self.limit)}")
        if self.kind == "settles":
            parts.append(f"within {duration_text(self.within_ns)} after {duration_text(self.after_ns)}")
        if self.kind != "no_fault":
            parts.append(f"from {duration_text(self.from_ns)} to {duration_text(self.to_ns)}")
        return " ".join(parts)


@dataclass
class Scenario:
    """A validated scenario file."""

    path: Path
    name: str
    duration_ns: int
    sample_ns: Optional[int]
    actions: list[Action]
    expectations: list[Expectation]
    record: list[str] = field(default_factory=list)
    plant_parameters: dict[str, Any] = field(default_factory=dict)   # this trial's plant

    def apply_to_project(self, project: Any) -> None:
        """Make `project` build its plant for this trial (call before `project.coupling`):
        `plant_parameters` are merged over the project's `[plant] parameters`; with named
        plants, they are tables by plant (`plant_parameters = { tank = { area = 2.0 } }`).
        ScenarioError for a plant the project lacks."""
        if not self.plant_parameters:
            return
        if not project.plants:
            raise ScenarioError(f"{self.path}: error: [scenario] plant_parameters: the "
                                f"project {project.path} has no plant")
        if not project.named_plants():
            project.plant["parameters"] = {**project.plant.get("parameters", {}),
                                           **self.plant_parameters}
            return
        for name, changes in self.plant_parameters.items():
            if name not in project.plants or not isinstance(changes, dict):
                raise ScenarioError(
                    f"{self.path}: error: [scenario] plant_parameters: the project's plants "
                    f"are named ({', '.join(project.plants)}); give each one's changes as "
                    f"{{ <plant> = {{ parameter = value }} }}, not {name!r}")
            settings = project.plants[name]
            settings["parameters"] = {**settings.get("parameters", {}), **changes}

    def located_project_error(self, message: str) -> str:
        """A project's error `message`, put on this scenario's file when it is about the
        plant parameters this scenario gave (`[scenario] plant_parameters: ...`)."""
        found = re.search(r": error: \[plant(\.\w+)?\] parameters: ", message)
        if self.plant_parameters and found:
            return (f"{self.path}: error: [scenario] plant_parameters: "
                    f"{message[found.end():]}")
        return message

    def signals(self) -> list[str]:
        """Every signal the expectations need (then the extra `record` ones), once each."""
        names = [e.signal for e in self.expectations if e.signal is not None]
        names += [s for e in self.expectations for s in e.signals]
        return list(dict.fromkeys([*names, *self.record]))


# ==================================================================== loading

MAX_CHANNEL_DELAY_NS = 60 * 10**9
"""The longest delay a scenario gives a channel: the delay line holds a sample per plant
step, and a measurement a minute late is no measurement."""

MAX_DURATION_NS = 7 * 86_400 * 10**9
"""The longest scenario (7 days of virtual time: a week's soak test, hours of host time
at the winder's pace)."""

_SCENARIO_KEYS = {"name", "duration", "sample", "record", "plant_parameters"}
_ACTION_KEYS = {"at", "set", "ramp", "force", "unforce", "plant", "parameters", "channel",
                "plc", "restart"}
_CHANNEL_FAULTS = {"noise_std", "delay", "lost", "wire_break", "card_fault"}
_KIND_KEYS = {
    "within": ({"signal", "low", "high"}, {"from", "to", "equals"}),
    "never": ({"signal"}, {"low", "high", "from", "to", "equals"}),
    "settles": ({"signal", "within"}, {"low", "high", "after", "from", "to", "equals"}),
    "eventually": ({"signal"}, {"low", "high", "from", "to", "equals"}),
    "max_step": ({"signal", "limit"}, {"from", "to"}),
    "max_scan_time": ({"task", "limit"}, {"from", "to"}),
    "no_fault": (set(), set()),
    "matches_trace": ({"trace"}, {"signals", "tolerance", "from", "to"}),
}


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file (its syntax, keys, times and value kinds; the
    names it uses are checked against the machine by `run_scenario`)."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        line, col, reason = toml_error_place(exc)
        raise ScenarioError(f"{path}:{line}:{col}: error: invalid TOML: {reason}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{path}: error: cannot read the scenario: {exc}") from None

    def fail(where: str, message: str) -> ScenarioError:
        return ScenarioError(f"{path}: error: {where}: {message}")

    _only(data, {"scenario", "action", "expect"}, "the file", fail)
    head = data.get("scenario")
    if not isinstance(head, dict):
        raise fail("[scenario]", "the table is missing (it needs at least `duration`)")
    _only(head, _SCENARIO_KEYS, "[scenario]", fail)
    name = head.get("name", path.stem)
    if not isinstance(name, str):
        raise fail("[scenario]", "name must be a string")
    if "duration" not in head:
        raise fail("[scenario]", "duration is required (e.g. \"T#100s\")")
    duration = parse_duration(head["duration"], "[scenario]", "duration", fail)
    if duration <= 0:
        raise fail("[scenario]", "duration must be positive")
    if duration > MAX_DURATION_NS:
        raise fail("[scenario]", f"duration {duration_text(duration)} is longer than a "
                   f"scenario may run ({duration_text(MAX_DURATION_NS)} of virtual time)")
    sample = None
    if "sample" in head:
        sample = parse_duration(head["sample"], "[scenario]", "sample", fail)
        if sample <= 0:
            raise fail("[scenario]", "sample must be positive")
        if sample > duration:
            raise fail("[scenario]", f"sample = {duration_text(sample)} is longer than the "
                       f"duration ({duration_text(duration)}): no sample after t = 0")
    record = head.get("record", [])
    if not isinstance(record, list) or not all(isinstance(r, str) for r in record):
        raise fail("[scenario]", "record must be a list of signal names")

    plant_parameters = head.get("plant_parameters", {})
    if not isinstance(plant_parameters, dict):
        raise fail("[scenario]", "plant_parameters must be a table of parameter = value")

    actions = [_action(i, entry, duration, fail)
               for i, entry in enumerate(_entries(data, "action", fail), start=1)]
    for previous, action in zip(actions, actions[1:]):
        if action.at_ns < previous.at_ns:
            raise fail(f"[[action]] #{action.index}", f"at = {duration_text(action.at_ns)} is "
                       f"before the previous action's {duration_text(previous.at_ns)} (list the "
                       "actions in time order)")
    expectations = [_expectation(i, entry, duration, fail, path.parent)
                    for i, entry in enumerate(_entries(data, "expect", fail), start=1)]
    if not expectations:
        raise fail("[[expect]]", "the scenario has no expectations")
    return Scenario(path, name, duration, sample, actions, expectations, list(record),
                    dict(plant_parameters))


def _dotted(table: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A table of tables flattened to dotted names: { tank = { level = 1 } } → tank.level."""
    out: dict[str, Any] = {}
    for key, value in table.items():
        if isinstance(value, dict) and value:
            out.update(_dotted(value, f"{prefix}{key}."))
        else:
            out[prefix + key] = value
    return out


def _entries(data: dict, key: str, fail: Callable) -> list[dict]:
    entries = data.get(key, [])
    if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
        raise fail(f"[[{key}]]", f"'{key}' must be a list of tables (write [[{key}]])")
    return entries


def _action(index: int, entry: dict, duration: int, fail: Callable) -> Action:
    where = f"[[action]] #{index}"
    _only(entry, _ACTION_KEYS, where, fail)
    if "at" not in entry:
        raise fail(where, "at is required (the time of the action, e.g. \"T#2s\")")
    action = Action(index, parse_duration(entry["at"], where, "at", fail))
    if action.at_ns < 0 or action.at_ns > duration:
        raise fail(where, f"at = {duration_text(action.at_ns)} is outside the run (0 to "
                   f"{duration_text(duration)})")
    if not set(entry) & (_ACTION_KEYS - {"at"}):
        raise fail(where, "nothing to do: give set, ramp, force, unforce, plant, parameters, "
                   "channel, plc or restart")
    parse_plc_keys(entry, action, where, fail, parse_duration)
    for key in ("set", "force", "plant", "parameters", "channel"):
        if key in entry:
            if not isinstance(entry[key], dict) or not entry[key]:
                raise fail(where, f"{key} must be a non-empty inline table "
                           f"(e.g. {key} = {{ \"%IX8.1\" = true }})")
            setattr(action, key, dict(entry[key]))
    # A named plant's states and parameters, as TOML's dotted keys write them
    # (`plant = { tank.level = 0.5 }` is { tank = { level = 0.5 } }): `tank.level`.
    action.plant = _dotted(action.plant)
    action.parameters = _dotted(action.parameters)
    for address in action.force:
        _address(address, where, "force", fail)
    for state, value in action.plant.items():
        if not is_number(value):
            raise fail(where, f"plant.{state}: a plant state takes a number, not {value!r}")
        action.plant[state] = float(value)
    for address, faults in action.channel.items():
        what = f"channel {address}"
        _address(address, where, "channel", fail)
        if not isinstance(faults, dict) or not faults:
            raise fail(where, f"{what}: give a table of faults, e.g. {{ noise_std = 20.0 }}, "
                       "{ delay = \"T#30ms\" }, { lost = \"hold\" }")
        _only(faults, _CHANNEL_FAULTS, f"{where} {what}", fail)
        if "noise_std" in faults and (not is_number(faults["noise_std"])
                                      or faults["noise_std"] < 0):
            raise fail(where, f"{what}: noise_std must be a number >= 0 (engineering units)")
        if "delay" in faults:
            faults["delay"] = parse_duration(faults["delay"], where, f"{what} delay", fail)
            if faults["delay"] < 0:
                raise fail(where, f"{what}: delay must not be negative")
            if faults["delay"] > MAX_CHANNEL_DELAY_NS:
                raise fail(where, f"{what}: delay is at most "
                           f"{duration_text(MAX_CHANNEL_DELAY_NS)} (a transport or bus delay "
                           "of a measurement), not "
                           f"{duration_text(faults['delay'])}")
        if "lost" in faults and faults["lost"] not in ("hold", "zero", False):
            raise fail(where, f"{what}: lost is \"hold\" (keep the last value), \"zero\" "
                       "or false (restored)")
        for key in ("wire_break", "card_fault"):
            if key in faults and not isinstance(faults[key], bool):
                raise fail(where, f"{what}: {key} is true (the fault) or false (mended), "
                           f"not {faults[key]!r}")
    for name, value in action.parameters.items():
        if not is_number(value):
            raise fail(where, f"parameters.{name}: a plant parameter takes a number, not "
                       f"{value!r}")
    if "unforce" in entry:
        unforce = entry["unforce"]
        unforce = [unforce] if isinstance(unforce, str) else unforce
        if not isinstance(unforce, list) or not all(isinstance(a, str) for a in unforce):
            raise fail(where, "unforce must be an address or a list of addresses")
        for address in unforce:
            _address(address, where, "unforce", fail)
        action.unforce = list(unforce)
    if "ramp" in entry:
        ramp = entry["ramp"]
        if not isinstance(ramp, dict):
            raise fail(where, "ramp must be a table { target = ..., to = ..., over = ... }")
        _only(ramp, {"target", "to", "over"}, f"{where} ramp", fail)
        for key in ("target", "to", "over"):
            if key not in ramp:
                raise fail(where, f"ramp needs `{key}`")
        if not isinstance(ramp["target"], str):
            raise fail(where, "ramp target must be a variable or address name")
        if not is_number(ramp["to"]):
            raise fail(where, f"ramp to must be a number, not {ramp['to']!r}")
        over = parse_duration(ramp["over"], where, "ramp over", fail)
        if over <= 0:
            raise fail(where, "ramp over must be positive")
        action.ramp = {"target": ramp["target"], "to": float(ramp["to"]), "over_ns": over}
    return action


def _expectation(index: int, entry: dict, duration: int, fail: Callable,
                 base: Path) -> Expectation:
    where = f"[[expect]] #{index}"
    kind = entry.get("kind")
    if not isinstance(kind, str) or kind not in _KIND_KEYS:
        raise fail(where, f"kind {kind!r} is not one of {', '.join(_KIND_KEYS)}"
                   if "kind" in entry else f"kind is required ({', '.join(_KIND_KEYS)})")
    where = f"[[expect]] #{index} ({kind})"
    required, optional = _KIND_KEYS[kind]
    _only(entry, required | optional | {"kind"}, where, fail)
    uses_equals = "equals" in entry
    if uses_equals:
        for key in ("low", "high"):
            if key in entry:
                raise fail(where, f"give either equals or low/high, not both ({key})")
        required = required - {"low", "high"}
    missing = sorted(required - set(entry))
    if missing:
        raise fail(where, f"{missing[0]} is required")
    e = Expectation(index, kind)
    if "signal" in entry:
        if not isinstance(entry["signal"], str) or not entry["signal"]:
            raise fail(where, "signal must be a signal name (e.g. \"plant.t1\")")
        e.signal = entry["signal"]
    for key in ("low", "high"):
        if key in entry:
            if not is_number(entry[key]) or entry[key] != entry[key]:
                raise fail(where, f"{key} must be a number, not {entry[key]!r}")
            setattr(e, key, float(entry[key]))
    if uses_equals:
        value = entry["equals"]
        if not isinstance(value, (bool, int, float, str)):
            raise fail(where, "equals must be a number, true/false or an enum value name")
        e.equals = value
        e.equals_text = value if isinstance(value, str) else None
    if kind in ("never", "eventually") and not uses_equals and e.low is None and e.high is None:
        raise fail(where, "give low and/or high (or equals)")
    if e.low is not None and e.high is not None and e.low > e.high:
        raise fail(where, f"low {number_text(e.low)} is above high {number_text(e.high)}")
    if kind == "settles" and not uses_equals and (e.low is None or e.high is None):
        raise fail(where, "settles needs low and high (or equals)")
    if kind == "max_step":
        if not is_number(entry["limit"]) or entry["limit"] < 0:
            raise fail(where, f"limit must be a number >= 0, not {entry['limit']!r}")
        e.limit = float(entry["limit"])
    if kind == "max_scan_time":
        if not isinstance(entry["task"], str):
            raise fail(where, "task must be a task name")
        e.task = entry["task"]
        e.limit = parse_duration(entry["limit"], where, "limit", fail)
    if kind == "matches_trace":
        _golden_keys(e, entry, where, fail, base)
    if kind != "no_fault":
        e.from_ns = parse_duration(entry["from"], where, "from", fail) if "from" in entry else 0
        e.to_ns = parse_duration(entry["to"], where, "to", fail) if "to" in entry else duration
        if e.from_ns < 0 or e.to_ns > duration:
            raise fail(where, f"the window {duration_text(e.from_ns)} to {duration_text(e.to_ns)} is "
                       f"not inside the run (0 to {duration_text(duration)}): the signal is never "
                       "recorded there")
        if e.from_ns > e.to_ns:
            raise fail(where, f"from {duration_text(e.from_ns)} is after to {duration_text(e.to_ns)}")
    if kind == "settles":
        e.after_ns = parse_duration(entry["after"], where, "after", fail) if "after" in entry else e.from_ns
        e.within_ns = parse_duration(entry["within"], where, "within", fail)
        if e.after_ns + e.within_ns > e.to_ns:
            raise fail(where, f"after + within = {duration_text(e.after_ns + e.within_ns)} is past "
                       f"the end of the window ({duration_text(e.to_ns)})")
    return e


def _golden_keys(e: Expectation, entry: dict, where: str, fail: Callable, base: Path) -> None:
    """`trace` (relative to the scenario file), `signals`, `tolerance` of matches_trace."""
    if not isinstance(entry["trace"], str) or not entry["trace"]:
        raise fail(where, "trace must be the path of a golden trace CSV")
    e.trace = base / entry["trace"]
    signals = entry.get("signals", [])
    if not isinstance(signals, list) or not all(isinstance(x, str) and x for x in signals):
        raise fail(where, "signals must be a list of signal names")
    e.signals = list(signals)
    tolerance = entry.get("tolerance", 0.0)
    if is_number(tolerance):
        tolerance = {"*": tolerance}
    if not isinstance(tolerance, dict):
        raise fail(where, "tolerance must be a number or a table { signal = number }")
    for name, value in tolerance.items():
        if not is_number(value) or value < 0:
            raise fail(where, f"tolerance {name}: must be a number >= 0, not {value!r}")
    e.tolerance = {name: float(v) for name, v in tolerance.items()}
    unknown = sorted(set(e.tolerance) - set(e.signals) - {"*"}) if e.signals else []
    if unknown:
        raise fail(where, f"tolerance {unknown[0]}: not one of the signals compared")

def _only(table: dict, allowed: set[str], where: str, fail: Callable) -> None:
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise fail(where, f"unknown key '{unknown[0]}' (known: {', '.join(sorted(allowed))})")


def parse_duration(value: Any, where: str, key: str, fail: Callable) -> int:
    """Nanoseconds of a duration written "T#2s", "2s" or "500ms"; `fail(where, text)`
    makes the error for anything else."""
    if isinstance(value, str) and value.strip():
        text = value.strip()
        try:
            return duration_ns(text if "#" in text else f"T#{text}")
        except (LiteralError, IndexError, ValueError):
            pass
    raise fail(where, f"{key} = {value!r} is not a duration (write e.g. \"T#2s\" or \"500ms\")")


def _address(text: str, where: str, key: str, fail: Callable) -> None:
    try:
        area = parse_address(text)[0]
    except ValueError as exc:
        raise fail(where, f"{key}: {exc}") from None
    if area not in ("I", "Q"):
        raise fail(where, f"{key}: '{text}' is not an input (%I) or output (%Q) address")


def is_number(value: Any) -> bool:
    """An int or float of TOML, not a bool (which Python counts as an int)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)
