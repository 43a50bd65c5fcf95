"""Front-end throughput: parse + check a generated ST file of about 10,000 lines, the
same text through blark (the best existing Python ST parser), and the start-up of
`stplc check` on a one-line file.

    python benchmarks/parse_check.py [--lines N] [--repeat K] [--write FILE]
                                     [--blark-lines N | --no-blark] [--summary-json PATH]

The file is made of function blocks in the style of real CODESYS projects: declaration
blocks with comments, IF/CASE/FOR logic, timers and counters, arithmetic on REAL and DINT,
struct and array access. It prints lines per second for parsing alone and for parse+check
(best of K runs, after one warm-up run that also builds the parser tables).

blark is installed by this benchmark into its own virtual environment
(~/.cache/stplc-benchmarks/blark, from the package registry; never a dependency of
stplc) and parses the first --blark-lines lines of the same text (its Earley parser
takes about 9 s per 1,000 lines); the ratio compares lines per second.

Targets (issue 9): parse+check >= 20,000 lines/s and >= 100x blark's throughput;
`stplc check` of a one-line file <= 0.3 s.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks.summary import Row, write_rows  # noqa: E402
from st_runtime.frontend.parser import parse_text  # noqa: E402
from st_runtime.semantics.checker import check  # noqa: E402

BLARK_VENV = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) \
    / "stplc-benchmarks" / "blark"
BLARK_TIMER = """
import sys, time
from blark.parse import get_parser, parse_source_code
text = open(sys.argv[1], encoding="utf-8").read()
get_parser()                                  # build the grammar outside the timing
started = time.perf_counter()
result = parse_source_code(text)
elapsed = time.perf_counter() - started
if result.exception is not None:
    raise SystemExit(f"blark could not parse the file: {result.exception}")
print(elapsed)
"""

HEADER = """(* Generated benchmark program: a line of conveyor stations. *)
TYPE
    StationState : (Idle, Filling, Running, Draining, Fault);
END_TYPE

TYPE
    StationData : STRUCT
        level    : REAL;     // tank level in %
        flow     : REAL;     // l/min
        count    : DINT;     // parts seen
        alarms   : WORD;
    END_STRUCT
END_TYPE

VAR_GLOBAL
    gEmergencyStop : BOOL;
    gLineSpeed     : REAL := 1.5;
    gShiftCount    : DINT;
END_VAR

FUNCTION Scale : REAL
VAR_INPUT
    raw    : INT;     (* A/D counts *)
    lo, hi : REAL;    (* engineering range *)
END_VAR
    Scale := lo + (hi - lo) * INT_TO_REAL(raw) / 32767.0;
END_FUNCTION
"""

STATION = """
(* ------------------------------------------------------------------
   Station {i}: fills, runs and drains; counts parts; raises alarms.
   ------------------------------------------------------------------ *)
FUNCTION_BLOCK Station{i}
VAR_INPUT
    start       : BOOL;             // operator start
    stop        : BOOL;             // operator stop
    levelRaw    : INT;              // level sensor, 0..32767
    partSensor  : BOOL;
    setpoint    : REAL := 75.0;     // level setpoint in %
END_VAR
VAR_OUTPUT
    valveOpen   : BOOL;
    pumpSpeed   : REAL;
    state       : StationState;
    data        : StationData;
END_VAR
VAR
    fillTimer   : TON;
    drainTimer  : TON;
    partEdge    : R_TRIG;
    history     : ARRAY[0..9] OF REAL;
    idx         : INT;
    err, integ  : REAL;
END_VAR

    data.level := Scale(levelRaw, 0.0, 100.0);
    partEdge(CLK := partSensor);
    IF partEdge.Q THEN
        data.count := data.count + 1;
        gShiftCount := gShiftCount + 1;
    END_IF

    CASE state OF
        Idle:
            valveOpen := FALSE;
            pumpSpeed := 0.0;
            IF start AND NOT gEmergencyStop THEN
                state := Filling;
            END_IF
        Filling:
            valveOpen := TRUE;
            fillTimer(IN := TRUE, PT := T#30s);
            IF data.level >= setpoint THEN
                fillTimer(IN := FALSE);
                state := Running;
            ELSIF fillTimer.Q THEN
                data.alarms := data.alarms OR 16#0001;
                state := Fault;
            END_IF
        Running:
            valveOpen := FALSE;
            // PI level hold with anti-windup
            err := setpoint - data.level;
            integ := LIMIT(-50.0, integ + 0.01 * err, 50.0);
            pumpSpeed := LIMIT(0.0, 2.0 * err + integ, 100.0) * gLineSpeed;
            IF stop THEN
                state := Draining;
            END_IF
        Draining:
            drainTimer(IN := TRUE, PT := T#1m);
            IF drainTimer.Q OR data.level < 5.0 THEN
                drainTimer(IN := FALSE);
                state := Idle;
            END_IF
    ELSE
        pumpSpeed := 0.0;
        IF NOT start THEN
            data.alarms := 0;
            state := Idle;
        END_IF
    END_CASE

    (* moving average of the flow over the last ten scans *)
    history[idx] := pumpSpeed * 0.8;
    idx := (idx + 1) MOD 10;
    data.flow := 0.0;
    FOR idx := 0 TO 9 DO
        data.flow := data.flow + history[idx] / 10.0;
    END_FOR
    idx := 0;
END_FUNCTION_BLOCK
"""


def generate(lines: int) -> str:
    """ST source of at least `lines` lines."""
    parts = [HEADER]
    total = HEADER.count("\n")
    i = 0
    while total < lines:
        block = STATION.format(i=i)
        parts.append(block)
        total += block.count("\n")
        i += 1
    return "".join(parts)


def best_of(repeat: int, fn) -> float:
    """The shortest of `repeat` timed calls of `fn`."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def blark_python() -> Path:
    """The interpreter of blark's virtual environment, created on first use."""
    python = BLARK_VENV / "bin" / "python"
    if not python.exists():
        print(f"installing blark into {BLARK_VENV} ...", flush=True)
        subprocess.run([sys.executable, "-m", "venv", str(BLARK_VENV)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "-q", "blark"], check=True)
    return python


def blark_seconds(text: str) -> float:
    """blark's parse time of `text` (s)."""
    with tempfile.TemporaryDirectory() as tmp:
        source, timer = Path(tmp) / "bench.st", Path(tmp) / "timer.py"
        source.write_text(text, encoding="utf-8")
        timer.write_text(BLARK_TIMER, encoding="utf-8")
        done = subprocess.run([str(blark_python()), str(timer), str(source)],
                              capture_output=True, text=True, check=True)
        return float(done.stdout.strip().splitlines()[-1])


def check_startup(repeat: int) -> float:
    """Best wall time of `stplc check` on a one-line file, from a new process."""
    with tempfile.TemporaryDirectory() as tmp:
        one = Path(tmp) / "one.st"
        one.write_text("PROGRAM P VAR x : INT; END_VAR x := x + 1; END_PROGRAM\n")
        return best_of(repeat, lambda: subprocess.run(
            [sys.executable, "-m", "st_runtime", "check", str(one)], cwd=ROOT,
            capture_output=True, check=True))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lines", type=int, default=10_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--write", metavar="FILE", help="also write the generated source here")
    group = ap.add_mutually_exclusive_group()
    group.add_argument("--blark-lines", type=int, default=1_000)
    group.add_argument("--no-blark", action="store_true")
    ap.add_argument("--summary-json", metavar="PATH")
    args = ap.parse_args(argv)

    text = generate(args.lines)
    n = text.count("\n")
    if args.write:
        Path(args.write).write_text(text, encoding="utf-8")

    t0 = time.perf_counter()
    unit, diags = parse_text(text, "bench.st")
    _, check_diags = check([unit])
    first = time.perf_counter() - t0
    errors = [d for d in diags + check_diags if d.is_error]
    if errors:
        print(f"benchmark program has errors: {errors[:3]}", file=sys.stderr)
        return 1

    parse_only = best_of(args.repeat, lambda: parse_text(text, "bench.st"))
    both = best_of(args.repeat, lambda: check([parse_text(text, "bench.st")[0]]))
    startup = check_startup(args.repeat)
    print(f"source: {n} lines, {len(text)} bytes")
    print(f"first run (builds parser tables): {first * 1000:8.1f} ms")
    print(f"parse:          {parse_only * 1000:8.1f} ms  {n / parse_only:10,.0f} lines/s")
    print(f"parse + check:  {both * 1000:8.1f} ms  {n / both:10,.0f} lines/s")
    print(f"stplc check of a one-line file: {startup * 1000:.0f} ms (best of {args.repeat})")
    rows = [Row("parse+check", f"lines/s, {n}-line file", n / both, "lines/s", ">= 20000"),
            Row("parse+check", "stplc check start-up, one-line file", startup, "s", "<= 0.3")]
    if not args.no_blark:
        part = generate(args.blark_lines)
        m = part.count("\n")
        ours = best_of(args.repeat, lambda: check([parse_text(part, "bench.st")[0]]))
        theirs = blark_seconds(part)
        print(f"blark, parse only: {m} lines in {theirs:.2f} s, {m / theirs:,.0f} lines/s; "
              f"stplc parse+check of the same: {m / ours:,.0f} lines/s, "
              f"{theirs / ours:,.0f}x blark")
        rows.append(Row("parse+check", f"throughput / blark's ({m} lines)", theirs / ours,
                        "x", ">= 100"))
    write_rows(args.summary_json, rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
