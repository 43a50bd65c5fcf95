"""Expectations checked on a run's recorded samples: bands, settling, steps between
samples and scan times, and golden traces (read, compared, or recorded by
`--update-golden`); each failure as a `Failure` that names the time and the value seen.

Owns the checks and their messages. It works on samples already recorded: it must not
touch a machine, run anything or resolve names (that is `binding` and `run`).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

import numpy as np

from .file import Expectation
from .text import number_text, duration_text, time_text


@dataclass
class Failure:
    """A failed expectation (or a fault): what, when, and the value seen."""

    expectation: str
    time_s: Optional[float]
    value: Any
    message: str

    def __str__(self) -> str:
        return self.message


def check_expectation(e: Expectation, times: np.ndarray, xs: np.ndarray) -> Optional[Failure]:
    """One expectation on a signal's samples (`times` ascending, both arrays): a run
    records every 10 ms, so a long one has hundreds of thousands, checked as arrays."""
    lo = int(np.searchsorted(times, e.from_ns / 1e9 - 1e-12, "left"))
    hi = int(np.searchsorted(times, e.to_ns / 1e9 + 1e-12, "right"))
    ts, vs = times[lo:hi], xs[lo:hi]
    known = ~np.isnan(vs)        # NaN: not available yet (a D/A before its first write)
    if not known.all():
        ts, vs = ts[known], vs[known]
    what = e.describe()
    if not len(vs):
        return Failure(what, None, None, f"{what}: no sample was recorded in the window "
                       "(the run ended early)")
    with np.errstate(invalid="ignore"):
        if e.equals is not None:
            inside = vs == e.equals
            distance = np.abs(vs - e.equals)
        else:
            inside = np.ones(len(vs), dtype=bool)
            distance = np.zeros(len(vs))
            if e.low is not None:
                inside &= vs >= e.low
                distance = np.maximum(distance, e.low - vs)
            if e.high is not None:
                inside &= vs <= e.high
                distance = np.maximum(distance, vs - e.high)

    def sample(i: int) -> tuple[float, float]:
        return float(ts[i]), float(vs[i])

    if e.kind in ("within", "never"):
        bad = np.flatnonzero(~inside)
        if not len(bad):
            return None
        t, x = sample(bad[0])
        worst = bad[int(np.argmax(distance[bad]))]
        extra = "" if worst == bad[0] else \
            f" (worst {number_text(sample(worst)[1])} at t = {time_text(sample(worst)[0])} s)"
        return Failure(what, t, x, f"{what}: at t = {time_text(t)} s the value was {number_text(x)}"
                       f"{extra}; {len(bad)} of {len(vs)} samples outside")
    if e.kind == "settles":
        due = (e.after_ns + e.within_ns) / 1e9
        bad = np.flatnonzero(~inside & (ts >= e.after_ns / 1e9 - 1e-12))
        late = bad[ts[bad] >= due - 1e-12]
        if not len(late):
            return None
        t, x = sample(late[0])
        last_t, last_x = sample(bad[-1])
        settled = (f"it settled only after t = {time_text(last_t)} s" if last_t < e.to_ns / 1e9 - 1e-9
                   else f"at the end (t = {time_text(last_t)} s) it was {number_text(last_x)}")
        return Failure(what, t, x, f"{what}: at t = {time_text(t)} s the value was {number_text(x)} "
                       f"(it had to stay in the band from t = {time_text(due)} s); {settled}")
    if e.kind == "eventually":
        if inside.any():
            return None
        t, x = sample(int(np.argmin(distance)))
        return Failure(what, t, x, f"{what}: the value never reached the band; closest at "
                       f"t = {time_text(t)} s the value was {number_text(x)}")
    if e.kind == "max_step":
        with np.errstate(invalid="ignore"):
            steps = np.diff(vs)
            size = np.abs(steps)
        bad = np.flatnonzero(~(size <= e.limit))
        if not len(bad):
            return None
        first = bad[0]
        t, x1 = sample(first + 1)
        worst = bad[int(np.argmax(np.where(np.isnan(size[bad]), np.inf, size[bad])))]
        extra = "" if worst == first else \
            f" (worst {number_text(float(steps[worst]))} at t = {time_text(float(ts[worst + 1]))} s)"
        return Failure(what, t, x1, f"{what}: at t = {time_text(t)} s the value was {number_text(x1)}, a "
                       f"step of {number_text(float(steps[first]))} from {number_text(float(vs[first]))}{extra}")
    raise AssertionError(e.kind)


def _in_window(e: Expectation, t: float) -> bool:
    return e.from_ns / 1e9 - 1e-12 <= t <= e.to_ns / 1e9 + 1e-12


def _window(e: Expectation, times: list[float]) -> list[int]:
    return [i for i, t in enumerate(times) if _in_window(e, t)]


def read_golden(path: Path) -> tuple[list[float], dict[str, list[float]]]:
    """A golden trace as its times and signal columns; raises ValueError with the reason."""
    from ..trace import TraceError, read_trace
    try:
        columns = read_trace(str(path))
    except TraceError as exc:
        raise ValueError(str(exc).replace(": error:", ":", 1)) from None
    return columns.pop("time"), columns


def _record_golden(e: Expectation, times: list[float],
                   values: dict[str, list[float]]) -> Optional[Failure]:
    """--update-golden: the window's samples of the signals become the golden trace."""
    rows = _window(e, times)
    try:
        e.trace.parent.mkdir(parents=True, exist_ok=True)
        with open(e.trace, "w", newline="", encoding="utf-8") as f:
            writer = csv.writer(f, lineterminator="\n")
            writer.writerow(["time", *e.signals])
            for i in rows:
                writer.writerow([repr(times[i]), *(repr(values[n][i]) for n in e.signals)])
    except OSError as exc:
        what = e.describe()
        return Failure(what, None, None, f"{what}: cannot write the golden trace: {exc}")
    return None


def check_golden(e: Expectation, times: list[float],
                  values: dict[str, list[float]]) -> Optional[Failure]:
    """Every golden sample in the window against the run's sample at the same time:
    |run - golden| <= the signal's tolerance (NaN matches only NaN)."""
    what = e.describe()
    golden_times, golden = e.golden
    at = {t: i for i, t in enumerate(times)}
    off: list[tuple[float, str, float, float, float]] = []   # (t, signal, run, golden, |d|)
    compared = 0
    for k, t in enumerate(golden_times):
        if not _in_window(e, t):
            continue
        i = at.get(t)
        if i is None:
            return Failure(what, t, None, f"{what}: the run has no sample at t = {t!r} s "
                           "where the golden trace has one (another sample period?)")
        compared += 1
        for name in e.signals:
            run, want = values[name][i], golden[name][k]
            if math.isnan(run) and math.isnan(want):
                continue
            tolerance = e.tolerance.get(name, e.tolerance.get("*", 0.0))
            deviation = abs(run - want)
            if not deviation <= tolerance:
                off.append((t, name, run, want, deviation))
    if compared == 0:
        return Failure(what, None, None, f"{what}: the golden trace has no samples in the "
                       "window")
    if not off:
        return None
    t, name, run, want, deviation = off[0]
    worst = max(off, key=lambda o: o[4] if not math.isnan(o[4]) else math.inf)
    tolerance = e.tolerance.get(name, e.tolerance.get("*", 0.0))
    return Failure(what, t, run,
                   f"{what}: at t = {time_text(t)} s {name} was {number_text(run)}, the golden trace has "
                   f"{number_text(want)} (tolerance {number_text(tolerance)}); {len(off)} samples off, the "
                   f"worst {worst[1]} by {number_text(worst[4])} at t = {time_text(worst[0])} s")


def check_scans(e: Expectation, scans: list[tuple[int, int]]) -> Optional[Failure]:
    what = e.describe()
    window = [(t, x) for t, x in scans if e.from_ns <= t <= e.to_ns]
    bad = [(t, x) for t, x in window if x > e.limit]
    if not bad:
        return None
    t, x = bad[0]
    worst = max(bad, key=lambda p: p[1])
    return Failure(what, t / 1e9, x / 1e9,
                   f"{what}: at t = {time_text(t / 1e9)} s a scan took {duration_text(x)} (the longest "
                   f"{duration_text(worst[1])}; {len(bad)} of {len(window)} scans over)")

