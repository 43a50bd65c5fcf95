"""`stplc plot`: the paper-style figures from a trace.

The paper shows its verification runs as stacked strips against time: brake pressure,
speed reference and speeds, web tension (and the E/P voltage the regulator writes). A
figure here has one strip per group of signals the trace holds, sharing the time axis;
`signals` chooses other columns (each its own strip, or `a+b` to share one), labelled
with their units when a project gives them (`units`: `[hmi.units]`, the plants' own, a
channel's engineering value in its signal's unit, raw I/O in counts). BOOL and integer
signals are drawn as steps, as a PLC holds them between scans; lines sharing a strip
are drawn in different widths and dashes, so one that lies on another still shows.
Needs the `plot` extra (matplotlib), imported only when a figure is drawn.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Optional

from .trace import TraceError, read_trace

# The paper's strips: (title, unit, scale, columns); a strip is drawn when the trace has
# at least one of its columns.
PAPER_STRIPS = [
    ("Brake pressure", "kPa", 1e-3, ["plant.p"]),
    ("Speed", "m/s", 1.0, ["plant.v2ref", "plant.v2", "plant.v1"]),
    ("Web tension", "N", 1.0, ["plant.t1"]),
    ("E/P voltage", "V", 1.0, ["plant.V"]),
]


class PlotError(Exception):
    """A trace that cannot be plotted as asked (missing column, empty window)."""


def strips_for(columns: dict[str, list[float]],
               signals: Optional[list[str]] = None,
               units: Optional[Mapping[str, str]] = None
               ) -> list[tuple[str, str, float, list[str]]]:
    """The strips to draw: the paper's that the trace has, or one per `signals` item,
    titled by its signal (or the signals it joins) and with their unit, from `units` or
    the signal's name, when they share one."""
    if signals:
        strips = []
        for item in signals:
            names = item.split("+")
            missing = [n for n in names if n not in columns]
            if missing:
                raise PlotError(f"the trace has no column '{missing[0]}' (it has "
                                f"{', '.join(c for c in columns if c != 'time')})")
            found = {unit_of(name, units or {}) for name in names}
            strips.append((_title(names), found.pop() if len(found) == 1 else "", 1.0,
                           names))
        return strips
    strips = [(title, unit, scale, [c for c in names if c in columns])
              for title, unit, scale, names in PAPER_STRIPS]
    strips = [s for s in strips if s[3]]
    if not strips:
        raise PlotError("the trace has none of the winder's plant columns (plant.p, "
                        "plant.v2, plant.t1, plant.V); name the columns with --signals")
    return strips


def plot_trace(trace_path: str, output: str, signals: Optional[list[str]] = None,
               start: Optional[float] = None, end: Optional[float] = None,
               title: Optional[str] = None,
               units: Optional[Mapping[str, str]] = None) -> int:
    """Draw the figure of a trace (between `start` and `end` seconds) into `output`
    (PNG, or any format matplotlib knows by the suffix), the columns' `units` from
    `project_units`; the number of strips drawn."""
    if start is not None and end is not None and start > end:
        raise PlotError(f"the time window is inverted: --from {start:g} s is after --to "
                        f"{end:g} s")
    columns = read_trace(trace_path)
    strips = strips_for(columns, signals, units)
    times = columns["time"]
    keep = [i for i, t in enumerate(times) if (start is None or t >= start)
            and (end is None or t <= end)]
    if not keep:
        raise PlotError("no samples in the chosen time window")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise PlotError("plots need matplotlib: python -m pip install -e '.[plot]'") from None
    t = [times[i] for i in keep]
    figure, axes = plt.subplots(len(strips), 1, sharex=True, squeeze=False,
                                figsize=(8.0, 1.9 * len(strips) + 0.8))
    for axis, (name, unit, scale, names) in zip(axes[:, 0], strips):
        for k, column in enumerate(names):
            values = [columns[column][i] * scale for i in keep]
            width, dashes = _LINE_STYLES[k % len(_LINE_STYLES)]
            axis.plot(t, values, linewidth=width, linestyle=dashes, label=_short(column),
                      drawstyle="steps-post" if _held(values) else "default")
        axis.set_ylabel(f"{name} ({unit})" if unit else name, fontsize=8)
        axis.grid(True, linewidth=0.3)
        if len(names) > 1:
            axis.legend(fontsize=7, loc="best")
    axes[-1, 0].set_xlabel("time (s)")
    figure.suptitle(title or trace_path, fontsize=9)
    figure.tight_layout()
    try:
        figure.savefig(output, dpi=110)
    except (OSError, ValueError) as exc:
        raise PlotError(f"cannot write {output}: {exc}") from None
    finally:
        plt.close(figure)
    return len(strips)


# (width, dash) of the 1st, 2nd, ... line of a strip: each one visible on top of another.
_LINE_STYLES = [(2.2, "-"), (1.3, "--"), (1.1, ":"), (1.0, "-.")]


def _held(values: list[float]) -> bool:
    """Whether a signal holds whole numbers only (a BOOL's 0/1, an INT, a state number):
    drawn as steps, held between scans, not as ramps between samples."""
    return all(v == int(v) for v in values if v == v and abs(v) != float("inf"))


def _short(name: str) -> str:
    """A column's name as a legend shows it (`GLOBALS.hmiTension` as `hmiTension`)."""
    return name[len("GLOBALS."):] if name.startswith("GLOBALS.") else name


def _title(names: list[str]) -> str:
    """A strip's title: its signal, or the signals it joins, cut short if long (the
    legend names each)."""
    text = " + ".join(_short(n) for n in names)
    return text if len(text) <= 32 else f"{_short(names[0])} + {len(names) - 1} more"


def unit_of(name: str, units: Mapping[str, str]) -> str:
    """The unit of a trace column: the project's (`units`), else what its name says (raw
    I/O words are counts); "" when unknown."""
    if name in units:
        return units[name]
    if name.startswith("%") and name[2:3] in "BWDL":
        return "counts"
    return ""


def project_units(project_file: str | Path) -> dict[str, str]:
    """The units a project gives its trace columns: `[hmi.units]`, each plant's signal
    units (`plant.t1`, `plant.tank.h`), and a channel's engineering value (`eng.%IW0`)
    in the unit of its signal. A plant that cannot be built gives none (PlotError for a
    project file that cannot be read)."""
    from .plant_models import PlantModelError, plant_factory
    from .project import ProjectError, load_project

    path = Path(project_file)
    try:
        project = load_project(path)
    except ProjectError as exc:
        raise PlotError(str(exc)) from None
    units: dict[str, str] = {}
    for name, settings in project.plants.items():
        try:
            plant: Any = plant_factory(settings["model"], path.parent, path)(settings).plant
        except (PlantModelError, ValueError):
            continue
        prefix = f"plant.{name}." if name else "plant."
        units.update({prefix + signal: str(unit) for signal, unit in plant.units.items()})
    for entries in project.channels.values():
        for entry in entries:
            signal, address = entry.get("signal"), entry.get("address")
            if isinstance(signal, str) and isinstance(address, str) and \
                    f"plant.{signal}" in units:
                units[f"eng.{address}"] = units[f"plant.{signal}"]
    units.update(project.hmi_units)
    return units


__all__ = ["PAPER_STRIPS", "PlotError", "TraceError", "plot_trace", "project_units",
           "strips_for", "unit_of"]
