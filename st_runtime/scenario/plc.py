"""A scenario's actions on the PLC itself: `plc = "stop"` / `"run"` and `restart`.

Owns their keys' values (checked when the file is loaded), the timeline of the PLC's
state they make (checked when the scenario is bound: a stop of a stopped PLC, a start
of a running one, anything while it is off in a restart, is a located error) and the
writers that carry them out on the machine (`Machine.stop_plc`, `start_plc`,
`restart_plc`). It must not run anything itself.
"""

from __future__ import annotations

from typing import Any, Callable, Optional

from ..runtime.reinit import KEPT
from .text import duration_text

PLC_COMMANDS = ("stop", "run")
RESTART_KINDS = tuple(KEPT)
_RESTART_KEYS = {"kind", "off"}


def parse_plc_keys(entry: dict, action: Any, where: str, fail: Callable,
                   parse_duration: Callable) -> None:
    """`plc` and `restart` of an `[[action]]` table into `action.plc` ("stop"/"run")
    and `action.restart` ({"kind", "off_ns"}); `fail(where, text)` makes the error."""
    if "plc" in entry and "restart" in entry:
        raise fail(where, "give either plc or restart: a restart stops the PLC and starts "
                   "it itself")
    if "plc" in entry:
        command = entry["plc"]
        if command not in PLC_COMMANDS:
            raise fail(where, f"plc = {command!r} is not \"stop\" (the PLC goes to STOP) or "
                       "\"run\" (it starts again with its variables as they are)")
        action.plc = command
    if "restart" in entry:
        given = entry["restart"]
        table = {"kind": given} if isinstance(given, str) else given
        if not isinstance(table, dict):
            raise fail(where, "restart is \"warm\", \"cold\", \"origin\" or a table "
                       "{ kind = \"warm\", off = \"T#5s\" }")
        unknown = sorted(set(table) - _RESTART_KEYS)
        if unknown:
            raise fail(where, f"restart: unknown key '{unknown[0]}' (known: "
                       f"{', '.join(sorted(_RESTART_KEYS))})")
        kind = table.get("kind")
        if kind not in RESTART_KINDS:
            found = "kind is required" if kind is None else f"kind {kind!r} is not one"
            raise fail(where, f"restart: {found} of \"warm\" (RETAIN and PERSISTENT "
                       "variables kept), \"cold\" (PERSISTENT kept), \"origin\" (nothing "
                       "kept)")
        off = parse_duration(table["off"], where, "restart off", fail) if "off" in table else 0
        if off < 0:
            raise fail(where, "restart: off must not be negative")
        action.restart = {"kind": kind, "off_ns": off}


def describe_plc(action: Any) -> list[str]:
    """The PLC part of an action's one-line description."""
    if action.plc is not None:
        return [f"plc {action.plc}"]
    if action.restart is not None:
        off = action.restart["off_ns"]
        return [f"{action.restart['kind']} restart" +
                (f" after {duration_text(off)} off" if off else "")]
    return []


def check_plc_timeline(actions: list[Any], sample_ns: int, fail: Callable) -> None:
    """The PLC's state along the actions, each at the first sample instant at or after
    its `at` (where a run applies it): "run", "stop", or "off" until a restart's time
    off ends (the PLC starts at that instant, before its actions). A located error for
    a stop of a stopped or off PLC, a run of a running or off one, a restart of an off
    one."""
    state, since, until = "run", None, 0
    for action in actions:
        if action.plc is None and action.restart is None:
            continue
        where = f"[[action]] #{action.index}"
        at = -(-action.at_ns // sample_ns) * sample_ns
        if state == "off" and at >= until:
            state = "run"
        if state == "off":
            key = f"plc = \"{action.plc}\"" if action.plc is not None else "restart"
            raise fail(where, f"{key}: the PLC is off until {duration_text(until)}, in the "
                       f"restart of [[action]] #{since} (it starts by itself then)")
        if action.plc == "stop" and state == "stop":
            raise fail(where, f"plc = \"stop\": the PLC is stopped already (by [[action]] "
                       f"#{since})")
        if action.plc == "run" and state == "run":
            began = f" (since [[action]] #{since})" if since is not None else ""
            raise fail(where, f"plc = \"run\": the PLC is running{began}; \"run\" starts a "
                       "stopped PLC")
        since = action.index
        if action.plc is not None:
            state = action.plc
        else:
            until = at + action.restart["off_ns"]
            state = "off" if action.restart["off_ns"] else "run"


def plc_writer(action: Any, machine: Any, where: str,
               fail: Callable) -> Optional[Callable[[], None]]:
    """The step that carries out the action's `plc` or `restart` (None without either);
    a located error for a machine whose program runs without tasks."""
    if action.plc is None and action.restart is None:
        return None
    if machine.program.timing is None:
        key = "plc" if action.plc is not None else "restart"
        raise fail(where, f"{key}: the program runs without tasks (it has no "
                   "CONFIGURATION), so there is no PLC to stop or restart")
    if action.plc == "stop":
        return machine.stop_plc
    if action.plc == "run":
        return machine.start_plc
    kind, off = action.restart["kind"], action.restart["off_ns"]
    return lambda: machine.restart_plc(kind, off)
