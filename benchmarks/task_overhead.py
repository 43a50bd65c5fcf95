"""What the task model costs: the execution benchmark's programs compiled plain (no
CONFIGURATION) and as the only, highest-priority task of a CONFIGURATION (virtual time:
every statement accounts its modelled cost; nothing can preempt them, so no checks).

    python benchmarks/task_overhead.py [--scans N] [--summary-json PATH]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks.summary import Row, write_rows  # noqa: E402
from st_runtime.runtime.program import load  # noqa: E402

CONFIG = """CONFIGURATION Bench RESOURCE R ON PLC
  TASK T (INTERVAL := T#10ms, PRIORITY := 0);
  PROGRAM Inst WITH T : Main;
END_RESOURCE END_CONFIGURATION
"""


class _IdleCpu:
    """A CPU no task preempts: what the scheduler looks like to top-priority code."""

    t = 0
    due = float("inf")


def per_scan_us(program, scans: int) -> float:
    """Best of three: µs per scan."""
    program.run(20)
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        program.run(scans)
        best = min(best, (time.perf_counter() - start) / scans * 1e6)
    return best


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scans", type=int, default=300)
    ap.add_argument("--summary-json", metavar="PATH")
    args = ap.parse_args()
    rows = []
    config = Path(tempfile.mkdtemp()) / "config.st"
    config.write_text(CONFIG)
    print(f"{'program':10s} {'plain µs':>10s} {'in a task µs':>13s} {'ratio':>6s}")
    for name in ("pi_loop", "sort", "fb_heavy", "strings"):
        source = str(ROOT / "benchmarks" / "execution" / f"{name}.st")
        plain = load([source])
        tasked = load([source, str(config)], timing="virtual")
        tasked.namespace["CPU"] = _IdleCpu()
        a, b = per_scan_us(plain, args.scans), per_scan_us(tasked, args.scans)
        print(f"{name:10s} {a:10.1f} {b:13.1f} {b / a:6.2f}")
        rows.append(Row("task model", f"{name}: in a task / plain", b / a, "ratio", ""))
    write_rows(args.summary_json, rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
