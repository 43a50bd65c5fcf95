"""What the live monitor costs a run: `stplc run programs/winder` (the default scenario,
200 s of virtual time, unpaced) against `stplc monitor programs/winder` under a
pseudo-terminal of 80×24, side by side, several times; prints the wall times and their
ratio (the median of the repetitions).

    python benchmarks/monitor_overhead.py [--repeat N] [--summary-json PATH]
"""

from __future__ import annotations

import argparse
import fcntl
import os
import pty
import select
import statistics
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks.summary import Row, write_rows  # noqa: E402

ENDED = b"the run has ended"


def timed_in_terminal(args: list[str], until: bytes | None) -> float:
    """Wall seconds from start until the process ends, or until it writes `until` (then
    a key is sent, which ends the monitor's final screen)."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))
    started = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "st_runtime", *args], stdin=slave,
                            stdout=slave, stderr=slave, cwd=ROOT,
                            env=dict(os.environ, TERM="xterm-256color"))
    os.close(slave)
    seen, elapsed = b"", None
    while proc.poll() is None:
        if select.select([master], [], [], 0.05)[0]:
            try:
                seen = (seen + os.read(master, 65536))[-4096:]
            except OSError:
                break
        if until is not None and elapsed is None and until in seen:
            elapsed = time.perf_counter() - started
            os.write(master, b"x")
    proc.wait()
    os.close(master)
    return elapsed if elapsed is not None else time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--summary-json", metavar="PATH")
    args = parser.parse_args()
    ratios = []
    for _ in range(args.repeat):
        plain = timed_in_terminal(["run", "programs/winder"], None)
        watched = timed_in_terminal(["monitor", "programs/winder"], ENDED)
        ratios.append(watched / plain)
        print(f"run {plain:.2f} s   monitor {watched:.2f} s   ratio {watched / plain:.3f}")
    print(f"median ratio monitor/run: {statistics.median(ratios):.3f}")
    write_rows(args.summary_json, [Row("monitor", "monitored / plain run, wall time",
                                       statistics.median(ratios), "ratio", "")])


if __name__ == "__main__":
    main()
