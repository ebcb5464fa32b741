#!/usr/bin/python3
"""Merges the runs of experiments that differ only in their maps into one folder for report.py.

Usage: merge_runs.py --out DIR LABEL=SRC [LABEL=SRC ...] [--title LABEL=TEXT ...] [--algorithms A,B]

Each SRC is an experiment folder (or its export: runs.csv, experiment.yaml). Its algorithm A becomes
`A@LABEL` in DIR/runs.csv, so `report.py DIR --compare site@cma-mae-15k:site@map-elites-30k` compares
the same algorithm on two kinds of maps. The runs pair across folders by (damage, map, replicate), so
the folders must share their damages, map seeds, replicates, seed, trials and adapt block (checked:
every key of experiment.yaml but `maps.config` and `maps.evaluations` must agree; the maps themselves
differ by design). With --algorithms, only those algorithms' runs are merged and the folders may run
different algorithms otherwise (each must have run every listed one): a small experiment set beside
a larger one, as experiments/emitters/heldout-cma-mae-15k.yaml beside the benchmark. DIR also gets
experiment.yaml (the merged order), algorithms.json (titles) and merged_from.json (the sources).
"""
import argparse
import csv
import json
import os
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import algorithm_info  # noqa: E402  (same folder)

SHARED_MAP_KEYS_THAT_MAY_DIFFER = ("config", "evaluations", "paths")


def fail(msg):
    sys.exit("merge_runs: " + msg)


def read_experiment(src):
    path = os.path.join(src, "experiment.yaml")
    if not os.path.exists(path):
        fail(f"{path}: no such file (is {src} an experiment folder?)")
    with open(path) as f:
        return yaml.safe_load(f) or {}


def comparable(exp, subset):
    """experiment.yaml without what may differ between the merged folders."""
    out = dict(exp)
    if subset:
        out.pop("algorithms", None)
    out["maps"] = {k: v for k, v in (exp.get("maps") or {}).items() if k not in SHARED_MAP_KEYS_THAT_MAY_DIFFER}
    return out


def parse_pairs(items, what):
    out = []
    for item in items:
        label, sep, value = item.partition("=")
        if not sep or not label or not value:
            fail(f"{what} {item!r}: expected LABEL=VALUE")
        out.append((label, value))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="the merged folder (created)")
    ap.add_argument("--title", action="append", default=[], metavar="LABEL=TEXT",
                    help="how the report names a source's maps (default: the label)")
    ap.add_argument("--safe-ite", default=None, help="the safe-ite binary for the algorithms' titles "
                    "(default: PATH, then the build tree; 'none': the names); SRC/algorithms.json wins")
    ap.add_argument("--algorithms", default=None, metavar="A,B",
                    help="merge only these algorithms (comma-separated); every folder must have run them")
    ap.add_argument("sources", nargs="+", metavar="LABEL=SRC")
    args = ap.parse_args()
    subset = [a for a in (args.algorithms or "").split(",") if a]
    if args.algorithms is not None and not subset:
        fail("--algorithms: expected a comma-separated list of algorithm names")
    sources = parse_pairs(args.sources, "source")
    titles = dict(parse_pairs(args.title, "--title"))
    if len({label for label, _ in sources}) != len(sources):
        fail("each source needs its own label")
    first_label, first_src = sources[0]
    reference = comparable(read_experiment(first_src), subset)
    rows, order, columns, merged_from, algo_titles = [], [], None, [], {}
    for label, src in sources:
        exp = read_experiment(src)
        mine = comparable(exp, subset)
        if mine != reference:
            diff = sorted(k for k in set(reference) | set(mine) if reference.get(k) != mine.get(k))
            fail(f"{src} and {first_src} differ in more than their maps: {', '.join(diff)}")
        missing = [a for a in subset if a not in exp.get("algorithms", [])]
        if missing:
            fail(f"--algorithms: {src} did not run {', '.join(missing)}")
        algorithms = subset or exp.get("algorithms", [])
        with open(os.path.join(src, "runs.csv"), newline="") as f:
            reader = csv.DictReader(f)
            if columns is None:
                columns = reader.fieldnames
            elif reader.fieldnames != columns:
                fail(f"{src}/runs.csv: columns differ from {first_src}/runs.csv")
            rows += [dict(r, algorithm=f"{r['algorithm']}@{label}") for r in reader if r["algorithm"] in algorithms]
        order += [f"{a}@{label}" for a in algorithms]
        registry, _ = algorithm_info.read_registry(src, args.safe_ite)
        for a in (registry or {}).get("algorithms", []):
            algo_titles.setdefault(a["name"], a.get("title") or a["name"])
        merged_from.append({"label": label, "source": src, "maps": exp.get("maps")})
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "experiment.yaml"), "w") as f:
        f.write("# Merged by scripts/merge_runs.py (merged_from.json names the sources)\n")
        yaml.safe_dump({"damages": reference.get("damages", []), "algorithms": order}, f, default_flow_style=None)
    algos = []
    for a in order:
        name, label = a.split("@", 1)
        algos.append({"name": a, "title": f"{algo_titles.get(name, name)}, {titles.get(label, label)} maps"})
    with open(os.path.join(args.out, "algorithms.json"), "w") as f:
        json.dump({"algorithms": algos}, f, indent=1)
    with open(os.path.join(args.out, "merged_from.json"), "w") as f:
        json.dump(merged_from, f, indent=1)
    print(f"merge_runs: {len(rows)} runs of {len(sources)} folders in {args.out}")


if __name__ == "__main__":
    main()
