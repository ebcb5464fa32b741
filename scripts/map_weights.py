#!/usr/bin/python3
"""site-multi's map weights in an experiment folder's logs (docs/reality-gap.md): one CSV row per
run of a multi-map algorithm, with the run's gap and damage, its trials, each map's weight after the
last trial, the most likely map then, and how many of the tried elites came from each map.

Usage: map_weights.py DIR [--out DIR/map_weights.csv] [--summary]

The maps are named as the logs' headers name them: "nominal" for the run's own map, then the
experiment's maps.gap_profiles. --summary prints, per gap, how often each map was the most likely at
the end (the figures docs/reality-gap.md quotes).
"""
import argparse
import collections
import csv
import glob
import json
import os
import sys


def fail(msg):
    sys.exit("map_weights: " + msg)


def read_log(path):
    header, trials = None, []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                j = json.loads(line)
            except ValueError:
                continue  # a torn last line of an interrupted run
            if j.get("type") == "header":
                header = j
            elif j.get("type") == "trial":
                trials.append(j)
    return header, trials


def rows_of(dir_):
    rows = []
    for path in sorted(glob.glob(os.path.join(dir_, "logs", "*", "*", "*.jsonl"))):
        header, trials = read_log(path)
        if not header or not trials or "map_weights" not in trials[-1]:
            continue
        names = ["nominal"] + list((header.get("extra") or {}).get("map_profiles") or [])
        weights = trials[-1]["map_weights"]
        if len(names) != len(weights):
            names = ["map%d" % (k + 1) for k in range(len(weights))]
        condition, algorithm = path.split(os.sep)[-3:-1]
        damage, _, gap = condition.partition("+")
        tried = collections.Counter(names[t["extra"]["map"]] for t in trials)
        best = max(range(len(weights)), key=lambda k: weights[k])
        row = {"gap": gap or "nominal", "damage": damage, "algorithm": algorithm,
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
    if not os.path.isdir(os.path.join(args.dir, "logs")):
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
