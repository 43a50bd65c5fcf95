"""Real-time start jitter of a 10 ms interrupt task preempting a busy main task.

    python benchmarks/realtime_jitter/run.py [--seconds 30]

Runs busy.st on the wall clock (`stplc run --realtime`) and prints the start jitter of
the interrupt task (actual start − due time): p50, p99 and max, plus its cycle count and
the main task's scan count. Target (issue 4) on the 2-core machine: p99 <= 200 µs,
max <= 1 ms.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from st_runtime.runtime.program import load  # noqa: E402


def percentile(values: list[int], q: float) -> float:
    """The q-quantile (0..1) of `values`, nearest rank."""
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, int(round(q * len(ordered))) - 1))]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=30.0)
    args = ap.parse_args()
    program = load([str(Path(__file__).with_name("busy.st"))], timing="wall")
    scheduler = program.task_model(realtime=True)
    tick, busy = scheduler.tasks
    jitters: list[int] = []
    original = tick.stats.record

    def record(exec_ns: int, host_ns: int, jitter_ns: int, own_ns=None) -> None:
        jitters.append(jitter_ns)
        original(exec_ns, host_ns, jitter_ns, own_ns)

    tick.stats.record = record   # keep every sample, not only min/max
    program.run_tasks(int(args.seconds * 1e9), realtime=True)
    print(f"interrupt task: {tick.stats.cycles} cycles in {args.seconds:g} s "
          f"(expected {int(args.seconds * 100)}), {tick.stats.overruns} overruns")
    print(f"main task: {busy.stats.cycles} scans, mean "
          f"{busy.stats.summary()['exec_mean_us']:.0f} µs including interrupts")
    print(f"start jitter: p50 {percentile(jitters, 0.5) / 1000:.1f} µs, "
          f"p99 {percentile(jitters, 0.99) / 1000:.1f} µs, max {max(jitters) / 1000:.1f} µs")
    ok = percentile(jitters, 0.99) <= 200_000 and max(jitters) <= 1_000_000
    print(f"target p99 <= 200 µs and max <= 1 ms: {'met' if ok else 'NOT met'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
