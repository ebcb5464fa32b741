#!/usr/bin/python3
"""QD-score and coverage against evaluations per algorithm (mean over seeds, band = min..max),
from the CSV of build/bench/qd/qd_emitter_curves (plain or gzipped), for docs/performance.md.

    /usr/bin/python3 scripts/plot_emitter_curves.py CURVES.csv[.gz] --out FIG.png \
        [--at 50000,200000,1000000] [--title "10-DoF arm, 64x64"] [--summary summary.json]

Prints a markdown table of mean +- standard deviation (and min..max) at the --at counts."""
import argparse
import gzip
import json

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = {"map_elites": "MAP-Elites (iso+line)", "cma_me": "CMA-ME", "cma_mae": "CMA-MAE"}


def read(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    data = {}
    for row in rows:
        r = dict(zip(header, row))
        key = (r["algorithm"], int(r["seed"]))
        data.setdefault(key, []).append((int(r["evaluations"]), float(r["qd_score_normalised"]),
                                         100 * float(r["coverage"])))
    return data


def curves(data, algorithm):
    """evaluations, and per metric an array seeds x points (runs share the recording points)."""
    runs = [np.array(v) for (a, _), v in sorted(data.items()) if a == algorithm]
    n = min(len(r) for r in runs)
    return runs[0][:n, 0], np.stack([r[:n, 1] for r in runs]), np.stack([r[:n, 2] for r in runs])


def value_at(evals, values, at):
    i = int(np.searchsorted(evals, at, side="right")) - 1
    return values[:, max(i, 0)], int(evals[max(i, 0)])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("--out", required=True)
    ap.add_argument("--at", default="50000,200000,1000000")
    ap.add_argument("--title", default="")
    ap.add_argument("--summary")
    args = ap.parse_args()
    data = read(args.csv)
    algorithms = [a for a in NAMES if any(k[0] == a for k in data)]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    summary = {}
    for a in algorithms:
        evals, qd, cov = curves(data, a)
        for ax, values in zip(axes, (qd, cov)):
            ax.plot(evals, values.mean(axis=0), label=f"{NAMES[a]} ({values.shape[0]} seeds)")
            ax.fill_between(evals, values.min(axis=0), values.max(axis=0), alpha=0.25)
        summary[a] = {}
        for at in map(int, args.at.split(",")):
            q, e = value_at(evals, qd, at)
            c, _ = value_at(evals, cov, at)
            summary[a][str(at)] = {"evaluations": e, "qd_score_mean": q.mean(), "qd_score_std": q.std(ddof=1),
                                   "qd_score_min": q.min(), "qd_score_max": q.max(),
                                   "coverage_mean": c.mean(), "coverage_std": c.std(ddof=1),
                                   "coverage_min": c.min(), "coverage_max": c.max(), "seeds": len(q)}
    for ax, label in zip(axes, ("QD-score (normalised, 0-100)", "coverage (%)")):
        ax.set_xlabel("evaluations")
        ax.set_ylabel(label)
        ax.set_xscale("log")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="lower right", fontsize=8)
    if args.title:
        fig.suptitle(args.title + " (mean over seeds, band: min to max)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("| algorithm | evaluations | QD-score mean +- sd (min..max) | coverage % mean +- sd (min..max) |")
    print("|---|---|---|---|")
    for a, points in summary.items():
        for p in points.values():
            print(f"| {NAMES[a]} | {p['evaluations']:,} | {p['qd_score_mean']:.2f} +- {p['qd_score_std']:.2f} "
                  f"({p['qd_score_min']:.2f}..{p['qd_score_max']:.2f}) | {p['coverage_mean']:.2f} +- "
                  f"{p['coverage_std']:.2f} ({p['coverage_min']:.2f}..{p['coverage_max']:.2f}) |")
    if args.summary:
        with open(args.summary, "w") as f:
            json.dump(summary, f, indent=1, sort_keys=True)
            f.write("\n")


if __name__ == "__main__":
    main()
