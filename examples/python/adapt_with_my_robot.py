#!/usr/bin/python3
"""Adapt to a damage with a robot written in Python: ask the adapter for a controller, run it on
"my robot" (here a Python function), tell the adapter what was measured, and keep the same
durable trial log as `safe-ite adapt`.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/adapt_with_my_robot.py --map maps/map1.h5

The stand-in robot below runs the controller on the simulated crawler with a locked hip; replace
`my_robot` with the code that drives your robot (it gets the controller parameters, it returns
the measured speed in m/s and safety values, one per safety measure of the map).
"""

import argparse
import sys
from typing import Dict, List

import safeite


def make_my_robot(robot: safeite.RobotModel, duration: float):
    def my_robot(params: List[float]) -> Dict[str, object]:
        result = robot.evaluate(params, damage="locked_hip", duration=duration)
        if not result.valid:  # it fell: a trial that ran and was harmful
            return {"speed": 0.0, "safety": [10.0], "message": "fell: " + result.reason}
        return {"speed": result.speed, "safety": [result.safety]}

    return my_robot


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--map", required=True, help="a map from `safe-ite map build`")
    ap.add_argument("--algorithm", default="site", choices=["ite", "moite", "site", "site-delta"])
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--log", help="trial log to write (JSON lines, as `safe-ite adapt --log`)")
    args = ap.parse_args()

    the_map = safeite.Map.load(args.map)
    adapter = safeite.Adapter(the_map, algorithm=args.algorithm, trials=args.trials)
    if args.log:
        adapter.log_to(args.log, robot={"mode": "python", "script": "adapt_with_my_robot.py"})
    my_robot = make_my_robot(safeite.RobotModel(the_map.robot_path or None), the_map.episode_duration or 5.0)

    print(f"{adapter.algorithm} over {adapter.num_candidates} cells, threshold {adapter.thresholds[0]:.3f}")
    print(f"{'trial':>5} {'cell':>6} {'pred m/s':>9} {'speed':>8} {'safety':>7} safe")
    while not adapter.done:
        proposal = adapter.ask()
        outcome = my_robot(list(proposal.params))
        record = adapter.tell(**outcome)  # type: ignore[arg-type]
        print(f"{record.trial:5d} {record.cell:6d} {proposal.predictions['speed'].mean:9.3f} "
              f"{record.speed:8.3f} {record.safety[0]:7.3f} {'yes' if record.safe else 'NO'}")
    best = adapter.best_safe
    print("best safe trial:", f"{best.speed:.3f} m/s (trial {best.trial}, cell {best.cell})" if best else "none")
    return 0


if __name__ == "__main__":
    sys.exit(main())
