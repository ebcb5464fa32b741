#!/usr/bin/python3
"""Overhead per adaptation trial from Python, beyond the C++ Adapter (docs/performance.md).

A synthetic map of 1,500 elites on the crawler's grid (5 x 5 x 5 x 5 x 12 cells, 37 parameters,
speed/safety like a real map's) is adapted with each algorithm for 30 trials; per trial, the
wall time of adapter.ask() + adapter.tell() from Python minus the time spent inside the C++
ask()/tell() (Adapter.native_seconds) is the binding's overhead: argument checks, the Proposal
and TrialRecord copies and their conversion to Python objects. The robot is not timed.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/adapter_overhead.py [--cells 1500] [--runs 5]
"""

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

import safeite


def synthetic_map(cells: int, folder: Path) -> safeite.Map:
    rng = np.random.default_rng(1)
    grid = [{"name": n, "bins": 5, "lower": 0.0, "upper": 1.0}
            for n in ("left_arm", "right_arm", "left_leg", "right_leg")]
    grid.append({"name": "safety", "bins": 12, "lower": 1.0, "upper": 2.2})
    bins = np.array([d["bins"] for d in grid])
    lower = np.array([d["lower"] for d in grid])
    width = (np.array([d["upper"] for d in grid]) - lower) / bins
    chosen = rng.choice(int(bins.prod()), size=cells, replace=False)
    coords = np.stack(np.unravel_index(chosen, tuple(bins)), axis=1)
    desc = lower + (coords + 0.5) * width  # cell centres: one elite per chosen cell
    safety = desc[:, 4]
    speed = 0.3 * rng.random(cells) + 0.1 * (safety - 1.0)
    m = safeite.Map.from_arrays(grid, rng.random((cells, 37)), speed, desc, np.stack([speed, safety], 1),
                                ["speed", "safety"], threshold=float(np.median(safety)))
    path = folder / "synthetic.h5"
    m.save(str(path))
    return safeite.Map.load(str(path))


def run(m: safeite.Map, algorithm: str, trials: int):
    ad = safeite.Adapter(m, algorithm=algorithm, trials=trials)
    rng = np.random.default_rng(2)
    overhead, total = [], []
    while not ad.done:
        native0 = ad.native_seconds
        t0 = time.perf_counter()
        p = ad.ask()
        t1 = time.perf_counter()
        speed, safety = float(p.predictions["speed"].mean), [float(1.0 + rng.random())]  # "the robot", untimed
        t2 = time.perf_counter()
        ad.tell(speed=speed, safety=safety)
        t3 = time.perf_counter()
        wall = (t1 - t0) + (t3 - t2)
        total.append(wall)
        overhead.append(wall - (ad.native_seconds - native0))
    return overhead, total


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cells", type=int, default=1500)
    ap.add_argument("--trials", type=int, default=30)
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        m = synthetic_map(args.cells, Path(tmp))
        print(f"{len(m)} cells, {args.trials} trials, {args.runs} runs per algorithm")
        print(f"{'algorithm':<11} {'overhead/trial':>15} {'p90':>9} {'ask+tell/trial':>15}")
        for algorithm in ("ite", "moite", "site", "site-delta"):
            over, tot = [], []
            for _ in range(args.runs):
                o, t = run(m, algorithm, args.trials)
                over += o
                tot += t
            p90 = sorted(over)[int(0.9 * len(over))]
            print(f"{algorithm:<11} {1e3 * statistics.median(over):12.4f} ms {1e3 * p90:6.4f} ms "
                  f"{1e3 * statistics.median(tot):12.4f} ms")


if __name__ == "__main__":
    main()
