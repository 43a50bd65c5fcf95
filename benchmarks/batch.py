"""Batch: N operating points of the winder plant (equations (8)-(12), RK4 at 10 ms,
E/P voltage and speed reference held per point) integrated together as numpy arrays
(`WinderBatch` + `rk4_batch`), against the same N points each integrated alone by the
scalar plant (`Winder` + `Integrator`), side by side. The separate runs of all N points
would take minutes, so `--sample` of them are timed and the total scaled by N/sample.
Both must give the same states (checked on the sampled points).

    python benchmarks/batch.py [--points N] [--seconds S] [--sample K] [--summary-json PATH]

Target: a speed-up >= 20 for 1,000 operating points.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks.summary import Row, write_rows  # noqa: E402
from plant.integrators import Integrator, rk4_batch  # noqa: E402
from plant.winder import Winder, WinderBatch, load_params, steady_state  # noqa: E402

DT = 0.01


def operating_points(n: int) -> list:
    """n parameter sets: parent rolls from R1 = 0.4 to 1.1 m with their inertia."""
    base = load_params()
    sets = []
    for r1 in np.linspace(0.4, 1.1, n):
        j1 = 264.0 + 0.5 * np.pi * 800.0 * 2.5 * (r1 ** 4 - 0.3 ** 4)
        sets.append(dataclasses.replace(base, R1=float(r1), J1=float(j1)))
    return sets


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1000)
    ap.add_argument("--seconds", type=float, default=10.0, help="virtual seconds per point")
    ap.add_argument("--sample", type=int, default=20, help="separate runs timed")
    ap.add_argument("--summary-json", metavar="PATH")
    args = ap.parse_args(argv)
    sets = operating_points(args.points)
    steps = int(round(args.seconds / DT))
    # Each point starts at its steady state at 25 m/s and 800 N, with its E/P voltage
    # stepped up by 0.5 V: the tension transient of a brake step.
    starts = [steady_state(prm, 25.0, 800.0) for prm in sets]
    x0 = np.array([[st.states()[name] for name in Winder.states] for st in starts])
    volts = np.array([st.inputs()["V"] + 0.5 for st in starts])
    inputs = {"V": volts, "v2ref": 25.0}

    batch = WinderBatch(sets)
    started = time.perf_counter()
    X = x0.copy()
    for k in range(steps):
        X = rk4_batch(batch.derivatives, k * DT, X, DT, inputs)
    batched = time.perf_counter() - started

    picked = np.linspace(0, args.points - 1, min(args.sample, args.points)).astype(int)
    started = time.perf_counter()
    finals = {}
    for i in picked:
        integrator = Integrator(Winder(sets[i]), DT, 1, list(x0[i]))
        u = {"V": float(volts[i]), "v2ref": 25.0}
        for _ in range(steps):
            integrator.step(u)
        finals[i] = integrator.x
    separate = (time.perf_counter() - started) * args.points / len(picked)
    worst = max(float(np.max(np.abs(np.array(finals[i]) - X[i]))) for i in picked)
    if worst > 1e-6 * max(1.0, float(np.max(np.abs(X)))):
        print(f"batched and separate runs differ by {worst}", file=sys.stderr)
        return 1
    speedup = separate / batched
    print(f"{args.points} operating points x {args.seconds:g} s ({steps} RK4 steps): "
          f"batched {batched:.2f} s, separate {separate:.1f} s (scaled from {len(picked)}); "
          f"speed-up {speedup:.0f}x; largest state difference {worst:.2e}")
    write_rows(args.summary_json, [
        Row("batch", f"speed-up, {args.points} operating points together", speedup, "x",
            ">= 20" if args.points >= 1000 else ""),
    ])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
