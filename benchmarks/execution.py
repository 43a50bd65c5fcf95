"""Execution speed: compiled ST against hand-written Python twins.

    python benchmarks/execution.py [--scans N] [--only NAME] [--warmup K] [--blocks B]

For each program of benchmarks/execution/ (a REAL PI regulator loop, an array sort with
wrapping DINT arithmetic, an FB-heavy station array, a string-heavy message builder) the
script loads the ST file with `st_runtime.load`, runs K warm-up scans of the compiled
program and of its twin (benchmarks/execution/twins.py), then times N scans of each,
interleaved in B blocks (compiled first in even blocks, twin first in odd ones) so that
drifts of the machine hit both alike. Without --scans, N is chosen so that each side's
measurement takes at least 0.5 s. The compared state of both must be identical after the
warm-up and after the timed scans (same number of scans on both sides); otherwise the
script prints the first difference and exits 1.

It prints µs per scan of the compiled program (through `Program.run`, so the runtime's
per-scan bookkeeping is included) and of the twin, their ratio, and the worst ratio
against the target (issue 9: ratio <= 1.5 for every program). A program whose `load` fails
(e.g. a standard function module not there yet) is reported as skipped.
"""

from __future__ import annotations

import argparse
import gc
import math
import sys
import time
from pathlib import Path
from typing import Any, Callable, Optional

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE / "execution"))

import twins  # noqa: E402

from benchmarks.summary import Row, write_rows  # noqa: E402
from st_runtime.runtime.program import LoadError, Program, load  # noqa: E402

TARGET = 1.5              # issue 9 (issue 3 asked for 2.0)
MIN_SECONDS = 0.5          # each side's timed measurement lasts at least this long
INTERVAL_MS = 10           # the task interval of both sides (the Program's default)


# ---------------------------------------------------------------- compiled-side state


def _pi_state(prog: Program) -> dict:
    main = prog.instance("Main")
    pi = main.read("Pi")
    return {"Y": main.read("Y"), "U": main.read("U"), "Sp": main.read("Sp"),
            "Scan": main.read("Scan"), "SatSteps": main.read("SatSteps"),
            "SumAbsE": main.read("SumAbsE"), "Pi.Integrator": pi.Integrator,
            "Pi.Out": pi.Out, "Pi.Saturated": pi.Saturated, "Pi.Error": pi.Error}


def _sort_state(prog: Program) -> dict:
    main = prog.instance("Main")
    return {"Data": list(main.read("Data")), "Seed": main.read("Seed"),
            "Checksum": main.read("Checksum"), "Swaps": main.read("Swaps"),
            "Scan": main.read("Scan")}


def _fb_state(prog: Program) -> dict:
    main = prog.instance("Main")
    out = {name: main.read(name) for name in ("Scan", "NHeating", "NFaults", "NValves", "Total")}
    out["Stations"] = [
        (s.State, s.Batches, s.Valve, s.Heater, s.Steps, s.StartEdge.Q,
         s.Done.CV, s.Done.Q, s.HeatTimer.Q, s.HeatTimer.ET)
        for s in main.read("Stations")]
    return out


def _strings_state(prog: Program) -> dict:
    main = prog.instance("Main")
    return {"Msg": list(main.read("Msg")), "Line": main.read("Line"),
            "Field": main.read("Field"), "Tag": main.read("Tag"), "Scan": main.read("Scan"),
            "Pos": main.read("Pos"), "TotalLen": main.read("TotalLen"),
            "PosSum": main.read("PosSum")}


# name, ST file, twin class, compiled-side state
PROGRAMS: list[tuple[str, str, type, Callable[[Program], dict]]] = [
    ("pi_loop", "pi_loop.st", twins.PiLoop, _pi_state),
    ("sort", "sort.st", twins.Sort, _sort_state),
    ("fb_heavy", "fb_heavy.st", twins.FbHeavy, _fb_state),
    ("strings", "strings.st", twins.Strings, _strings_state),
]


# ---------------------------------------------------------------- helpers


def _load(path: Path) -> tuple[Optional[Program], str]:
    """The loaded program, or None and why it could not be loaded."""
    try:
        return load([str(path)]), ""
    except LoadError as exc:
        first = next((d for d in exc.diagnostics if d.is_error), None)
        return None, f"load failed: {first.message if first else exc}"
    except Exception as exc:   # e.g. ImportError of a stdlib module not written yet
        return None, f"load failed: {type(exc).__name__}: {exc}"


def _difference(compiled: dict, twin: dict) -> Optional[str]:
    """The first difference between the two states (repr: -0.0 != 0.0, 1 != True), or None."""
    for key in sorted(set(compiled) | set(twin)):
        a, b = compiled.get(key, "<missing>"), twin.get(key, "<missing>")
        if repr(a) != repr(b):
            if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
                for i, (x, y) in enumerate(zip(a, b)):
                    if repr(x) != repr(y):
                        return f"{key}[{i}]: compiled {x!r}, twin {y!r}"
            return f"{key}: compiled {a!r}, twin {b!r}"
    return None


def _check(name: str, prog: Program, state: Callable[[Program], dict], twin: Any,
           when: str) -> None:
    diff = _difference(state(prog), twin.state())
    if diff is not None:
        print(f"\n{name}: compiled program and twin differ after {prog.cycles} scans "
              f"({when}): {diff}", file=sys.stderr)
        sys.exit(1)


def _time_compiled(prog: Program, n: int) -> float:
    t0 = time.perf_counter()
    prog.run(n)
    return time.perf_counter() - t0


def _time_twin(twin: Any, n: int) -> float:
    scan = twin.scan
    t0 = time.perf_counter()
    for _ in range(n):
        scan()
    return time.perf_counter() - t0


def _warm_up(prog: Program, twin: Any, k: int) -> tuple[int, float, float]:
    """K scans of both, then more (as many on both sides) until each side has run at least
    0.05 s; returns the scans run and the seconds each side took."""
    done, tc, tt = 0, 0.0, 0.0
    batch = max(1, k)
    while True:
        tc += _time_compiled(prog, batch)
        tt += _time_twin(twin, batch)
        done += batch
        if done >= k and tc >= 0.05 and tt >= 0.05:
            return done, tc, tt
        batch = done


def _measure(prog: Program, twin: Any, n: int, blocks: int) -> tuple[float, float]:
    """Seconds for `n` scans of each side, interleaved in `blocks` blocks."""
    per = [n // blocks + (1 if i < n % blocks else 0) for i in range(blocks)]
    tc = tt = 0.0
    gc.collect()
    gc.disable()
    try:
        for i, count in enumerate(per):
            if not count:
                continue
            if i % 2 == 0:
                tc += _time_compiled(prog, count)
                tt += _time_twin(twin, count)
            else:
                tt += _time_twin(twin, count)
                tc += _time_compiled(prog, count)
    finally:
        gc.enable()
    return tc, tt


# ---------------------------------------------------------------- main


def main(argv: Optional[list[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scans", type=int, default=None,
                        help="timed scans per side (default: enough for >= 0.5 s each)")
    parser.add_argument("--only", choices=[p[0] for p in PROGRAMS], default=None,
                        help="run one program only")
    parser.add_argument("--warmup", type=int, default=20, help="warm-up scans (default 20)")
    parser.add_argument("--blocks", type=int, default=10,
                        help="interleaved blocks per measurement (default 10)")
    parser.add_argument("--summary-json", metavar="PATH",
                        help="write the ratios for `python -m benchmarks`")
    args = parser.parse_args(argv)
    if args.scans is not None and args.scans < 1:
        parser.error("--scans must be at least 1")
    blocks = max(1, args.blocks)

    rows: list[tuple[str, Optional[float], Optional[float], Optional[float], int, str]] = []
    print(f"{'program':<10} {'us/scan compiled':>17} {'us/scan twin':>13} {'ratio':>7} "
          f"{'scans':>7}")
    for name, file, twin_cls, state in PROGRAMS:
        if args.only and name != args.only:
            continue
        prog, why = _load(HERE / "execution" / file)
        if prog is None:
            print(f"{name:<10} skipped: {why}")
            rows.append((name, None, None, None, 0, why))
            continue
        prog.interval_ns = INTERVAL_MS * 1_000_000
        twin = twin_cls(INTERVAL_MS)
        warm, wc, wt = _warm_up(prog, twin, args.warmup)
        _check(name, prog, state, twin, "warm-up")
        if args.scans is not None:
            n = args.scans
        else:
            fastest = min(wc, wt) / warm
            n = max(blocks, math.ceil(MIN_SECONDS * 1.1 / fastest))
        tc, tt = _measure(prog, twin, n, blocks)
        _check(name, prog, state, twin, "timed scans")
        us_c, us_t = tc / n * 1e6, tt / n * 1e6
        ratio = tc / tt
        print(f"{name:<10} {us_c:>17.1f} {us_t:>13.1f} {ratio:>7.2f} {n:>7}", flush=True)
        rows.append((name, us_c, us_t, ratio, n, ""))

    measured = [r for r in rows if r[3] is not None]
    skipped = [r[0] for r in rows if r[3] is None]
    note = f" ({', '.join(skipped)} skipped)" if skipped else ""
    if not measured:
        print(f"no program measured{note}")
        return 0
    worst = max(measured, key=lambda r: r[3])
    verdict = "meets" if worst[3] <= TARGET else "does NOT meet"
    print(f"worst ratio: {worst[3]:.2f} ({worst[0]}): {verdict} the target ratio <= "
          f"{TARGET:.1f}{note}")
    write_rows(args.summary_json, [Row("execution", f"{r[0]}: compiled / hand-written twin",
                                       r[3], "ratio", f"<= {TARGET}") for r in measured])
    return 0


if __name__ == "__main__":
    sys.exit(main())
