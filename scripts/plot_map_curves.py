#!/usr/bin/python3
"""QD-score, coverage and best speed against evaluations for the maps of experiment folders
(each map's MAP.stats.jsonl), one curve per folder: the mean over its maps (seeds), the band from
the lowest to the highest, for docs/performance.md.

    /usr/bin/python3 scripts/plot_map_curves.py LABEL=DIR [LABEL=DIR ...] --out FIG.png \
        [--at 15000,30000] [--title "crawler, map seeds 51-53"] [--summary curves.json]

DIR is an experiment folder (its maps/ holds map1.stats.jsonl ...) or a maps folder. A resumed
map's lines continue its evaluation count, so they are sorted and read as one curve. The maps of a
folder are compared at the same evaluation counts: each curve is interpolated linearly between its
recorded lines, and only up to the shortest map's last line. Prints a markdown table at --at."""
import argparse
import glob
import json
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METRICS = (("qd_score", "QD-score"), ("coverage", "coverage (%)"), ("best_objective", "best elite (m/s)"))
FORMATS = {"qd_score": ",.0f", "coverage": ".1f", "best_objective": ".3f"}


def fail(msg):
    sys.exit("plot_map_curves: " + msg)


def read_stats(path):
    """evaluations and per metric its values, sorted by evaluations (one line per count kept)."""
    by_count = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                r = json.loads(line)
                by_count[int(r["evaluations"])] = [float(r[m]) for m, _ in METRICS]
            except (ValueError, KeyError, TypeError) as e:
                fail(f"{path}:{n}: not a stats line ({e})")
    if len(by_count) < 2:
        fail(f"{path}: fewer than 2 stats lines")
    counts = np.array(sorted(by_count))
    values = np.array([by_count[c] for c in counts])
    values[:, 1] *= 100.0
    return counts, values


def read_folder(folder):
    maps = folder if glob.glob(os.path.join(folder, "*.stats.jsonl")) else os.path.join(folder, "maps")
    paths = sorted(glob.glob(os.path.join(maps, "*.stats.jsonl")))
    if not paths:
        fail(f"{folder}: no maps/*.stats.jsonl")
    runs = [read_stats(p) for p in paths]
    last = min(c[-1] for c, _ in runs)
    first = max(c[0] for c, _ in runs)
    grid = np.unique(np.concatenate([c[(c >= first) & (c <= last)] for c, _ in runs]))
    stacked = np.stack([np.stack([np.interp(grid, c, v[:, m]) for m in range(len(METRICS))]) for c, v in runs])
    return grid, stacked  # stacked: maps x metrics x points


def summarise(grid, stacked, at):
    """The maps at each count of `at`; past the last common line, at that line (its count is given:
    the last line is the last multiple of stats_every reached, not the budget)."""
    out = {}
    for wanted in at:
        if wanted < grid[0]:
            continue
        point = int(min(wanted, grid[-1]))
        row = {"evaluations": point, "maps": stacked.shape[0]}
        for m, (name, _) in enumerate(METRICS):
            v = np.array([np.interp(point, grid, s[m]) for s in stacked])
            row.update({f"{name}_mean": v.mean(), f"{name}_min": v.min(), f"{name}_max": v.max()})
        out[str(point)] = row
    return out


def cell(point, name):
    f = FORMATS[name]
    return f"{point[name + '_mean']:{f}} ({point[name + '_min']:{f}}..{point[name + '_max']:{f}})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sources", nargs="+", metavar="LABEL=DIR")
    ap.add_argument("--out", required=True, help="the figure (PNG)")
    ap.add_argument("--at", default="", help="evaluation counts for the table (comma-separated)")
    ap.add_argument("--title", default="")
    ap.add_argument("--summary", help="the table's numbers as JSON")
    args = ap.parse_args()
    try:
        at = [int(x) for x in args.at.split(",") if x]
    except ValueError:
        fail(f"--at {args.at!r}: expected comma-separated evaluation counts")
    fig, axes = plt.subplots(1, len(METRICS), figsize=(14, 3.8))
    summary = {}
    for item in args.sources:
        label, sep, folder = item.partition("=")
        if not sep or not label or not folder:
            fail(f"source {item!r}: expected LABEL=DIR")
        grid, stacked = read_folder(folder)
        for m, ax in enumerate(axes):
            ax.plot(grid, stacked[:, m].mean(axis=0), label=f"{label} ({stacked.shape[0]} maps)")
            ax.fill_between(grid, stacked[:, m].min(axis=0), stacked[:, m].max(axis=0), alpha=0.2)
        summary[label] = summarise(grid, stacked, at)
    for ax, (_, name) in zip(axes, METRICS):
        ax.set_xlabel("evaluations")
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="lower right", fontsize=8)
    if args.title:
        fig.suptitle(args.title + " (mean over maps, band: lowest to highest)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("Mean over maps (lowest..highest):\n")
    print("| maps | evaluations | QD-score | coverage % | best elite m/s |")
    print("|---|---|---|---|---|")
    for label, points in summary.items():
        for p in points.values():
            cells = " | ".join(cell(p, n) for n, _ in METRICS)
            print(f"| {label} | {p['evaluations']:,} | {cells} |")
    if args.summary:
        with open(args.summary, "w") as f:
            json.dump(summary, f, indent=1, sort_keys=True)
            f.write("\n")


if __name__ == "__main__":
    main()
