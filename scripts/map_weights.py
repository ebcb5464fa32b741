#!/usr/bin/python3
"""site-multi's map weights in an experiment folder's logs (docs/reality-gap.md): one CSV row per
run of a multi-map algorithm, with the run's gap and damage, its trials, each map's weight after the
last trial, the most likely map then, and how many of the tried elites came from each map.

Usage: map_weights.py DIR [--out DIR/map_weights.csv] [--summary]

The maps are named as the logs' headers name them: "nominal" for the run's own map, then the
experiment's maps.gap_profiles. --summary prints, per gap, how often each map was the most likely at
the end (the figures docs/reality-gap.md quotes).

The logs are the runs' logs of the folder (scripts/experiment_layout.py), read with
scripts/trial_log.py: the cut last line of an interrupted run is ignored, and any other line that
does not read stops the script with the file and line.
"""
import argparse
import collections
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from experiment_layout import ExperimentLayout  # noqa: E402  (same folder: the experiment folder's paths)
import trial_log  # noqa: E402  (same folder: the trial log reader)


def fail(msg):
    sys.exit("map_weights: " + msg)


def read_log(path):
    """The header and trials of one run's log (scripts/trial_log.py: a cut last line of an
    interrupted run is ignored; any other line that does not read is an error naming file and line)."""
    try:
        log = trial_log.read(path)
    except trial_log.TrialLogError as e:
        fail(str(e))
    return log.header, log.trials


def rows_of(dir_):
    rows = []
    for run in ExperimentLayout(dir_).run_logs():
        header, trials = read_log(run.path)
        if not trials or "map_weights" not in trials[-1]:
            continue
        names = ["nominal"] + list((header.get("extra") or {}).get("map_profiles") or [])
        weights = trials[-1]["map_weights"]
        if len(names) != len(weights):
            names = ["map%d" % (k + 1) for k in range(len(weights))]
        tried = collections.Counter(names[t["extra"]["map"]] for t in trials)
        best = max(range(len(weights)), key=lambda k: weights[k])
        row = {"gap": run.gap or "nominal", "damage": run.damage, "algorithm": run.algorithm,
               "map": (header.get("extra") or {}).get("map"), "replicate": (header.get("extra") or {}).get("replicate"),
               "trials": len(trials), "most_likely": names[best]}
        row.update({"weight_" + n: "%.6g" % w for n, w in zip(names, weights)})
        row.update({"tried_from_" + n: tried.get(n, 0) for n in names})
        rows.append(row)
    return rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("dir")
    p.add_argument("--out")
    p.add_argument("--summary", action="store_true")
    args = p.parse_args(argv)
    if not os.path.isdir(ExperimentLayout(args.dir).logs_dir()):
        fail(f"{args.dir}: no logs/ folder (an experiment output folder?)")
    rows = rows_of(args.dir)
    if not rows:
        fail(f"{args.dir}: no run logged map weights (no site-multi runs?)")
    out = args.out or os.path.join(args.dir, "map_weights.csv")
    columns = list(dict.fromkeys(k for r in rows for k in r))
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, columns)
        w.writeheader()
        w.writerows(rows)
    print(f"map_weights: {len(rows)} runs in {out}")
    if args.summary:
        for gap in dict.fromkeys(r["gap"] for r in rows):
            rs = [r for r in rows if r["gap"] == gap]
            counts = collections.Counter(r["most_likely"] for r in rs)
            print(f"{gap}: most likely at the end " + ", ".join(f"{n} {c}" for n, c in counts.most_common()) +
                  f" (of {len(rs)}); own profile's map {counts.get(gap, 0)} of {len(rs)}")


if __name__ == "__main__":
    main()
