"""Memory: the peak resident set size of a long virtual-time run of the winder with
tracing on (CSV, every 10 ms, the project's trace columns), and how it grew after the
first virtual hour: bounded memory means a flat curve.

    python benchmarks/memory.py [--hours H] [--summary-json PATH]

Runs `stplc run programs/winder --duration <H>h --trace <tmp>.csv` in a child process and
samples its RSS (from /proc) every second; prints the peak, the RSS at the end of the
first virtual hour and at the end, and the trace's size (target: <= 200 MB peak for 24 h,
flat).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks.summary import Row, write_rows  # noqa: E402


def rss_mb(pid: int) -> float:
    """The resident set size of process `pid`, MB (0 once it has ended)."""
    try:
        with open(f"/proc/{pid}/status", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return 0.0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hours", type=float, default=24.0, help="virtual hours (default 24)")
    ap.add_argument("--summary-json", metavar="PATH")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        trace = Path(tmp) / "long.csv"
        seconds = int(args.hours * 3600)
        started = time.perf_counter()
        proc = subprocess.Popen([sys.executable, "-m", "st_runtime", "run", "programs/winder",
                                 "--duration", f"{seconds}s", "--trace", str(trace)],
                                cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        samples: list[tuple[float, float, int]] = []     # (wall s, RSS MB, trace bytes)
        while proc.poll() is None:
            samples.append((time.perf_counter() - started, rss_mb(proc.pid),
                            trace.stat().st_size if trace.exists() else 0))
            time.sleep(1.0)
        _, err = proc.communicate()
        wall = time.perf_counter() - started
        if proc.returncode != 0:
            print(err.decode(errors="replace"), file=sys.stderr)
            return 1
        size = trace.stat().st_size
    peak = max(s[1] for s in samples)
    # The RSS when the trace held the first virtual hour, against the end.
    hour_bytes = size / args.hours
    first_hour = next((s[1] for s in samples if s[2] >= hour_bytes), samples[-1][1])
    last = [s[1] for s in samples if s[1] > 0][-1]
    print(f"{args.hours:g} h of virtual time in {wall:.0f} s ({args.hours * 3600 / wall:,.0f}x "
          f"real time), trace {size / 1e6:.0f} MB")
    print(f"RSS: after the first virtual hour {first_hour:.1f} MB, at the end {last:.1f} MB, "
          f"peak {peak:.1f} MB")
    write_rows(args.summary_json, [
        Row("memory", f"peak RSS, {args.hours:g} h virtual run with trace", peak, "MB", "<= 200"),
        Row("memory", "RSS growth after the first virtual hour", last - first_hour, "MB", "",
            "flat: the run keeps no per-scan or per-row state"),
    ])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
