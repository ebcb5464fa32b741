#!/usr/bin/env python3
"""Figures, tables and statistics of a `safe-ite experiment` output folder.

Reads DIR/runs.csv (one row per adaptation run) and, when present, DIR/curves.csv
(best safe speed after each trial), and writes into DIR:
  - fig_comparison.png : like the paper's Fig. 2 — upper row best safe speed, lower row
                         unsafe trials, one column per damage, every run a point, medians marked;
  - fig_curves.png     : median best safe speed against trial number, one panel per damage;
  - summary.md         : medians and quartiles per damage x algorithm, and pairwise two-sided
                         Mann-Whitney U p-values (scipy.stats.mannwhitneyu);
  - summary.json       : the same numbers, for tools (null where there is no value).
Usage: report.py DIR [--quiet]
"""
import argparse
import csv
import json
import math
import os
import sys
from collections import OrderedDict, defaultdict

import numpy as np

ALGO_ORDER = ["ite", "moite", "site", "site-delta"]
DAMAGE_ORDER = ["locked_shoulder", "locked_hip", "locked_shoulder_angled_elbow", "combined"]  # the paper's 1-4
ALGO_LABEL = {"ite": "IT&E", "moite": "MO-IT&E", "site": "sIT&E", "site-delta": "sIT&E-δ"}
ALGO_COLOR = {"ite": "#1f77b4", "moite": "#ff7f0e", "site": "#2ca02c", "site-delta": "#9467bd"}
REQUIRED = ["damage", "algorithm", "map", "replicate", "best_safe_speed", "unsafe_trials", "trials"]


def fail(msg):
    print(f"report: error: {msg}", file=sys.stderr)
    sys.exit(1)


def read_runs(path):
    if not os.path.exists(path):
        fail(f"{path}: no such file (is this an experiment output folder?)")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in REQUIRED if c not in (reader.fieldnames or [])]
        if missing:
            fail(f"{path}: missing columns {', '.join(missing)}")
        rows = []
        for i, row in enumerate(reader, start=2):
            try:
                row["best_safe_speed"] = float(row["best_safe_speed"]) if row["best_safe_speed"] != "" else math.nan
                row["unsafe_trials"] = int(row["unsafe_trials"])
                row["trials"] = int(row["trials"])
            except ValueError as e:
                fail(f"{path}: line {i}: {e}")
            rows.append(row)
    if not rows:
        fail(f"{path}: no runs")
    return rows


def ordered(values, order):
    known = [v for v in order if v in values]
    return known + sorted(v for v in values if v not in order)


def quartiles(x):
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    if x.size == 0:
        return (math.nan, math.nan, math.nan)
    q1, med, q3 = np.percentile(x, [25, 50, 75])
    return (float(q1), float(med), float(q3))


def mann_whitney(a, b):
    from scipy.stats import mannwhitneyu
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    a = a[~np.isnan(a)]
    b = b[~np.isnan(b)]
    if a.size == 0 or b.size == 0:
        return math.nan
    if np.all(a == a[0]) and np.all(b == a[0]):
        return 1.0
    return float(mannwhitneyu(a, b, alternative="two-sided").pvalue)


def summarize(rows):
    damages = ordered({r["damage"] for r in rows}, DAMAGE_ORDER)
    algos = ordered({r["algorithm"] for r in rows}, ALGO_ORDER)
    groups = defaultdict(list)
    for r in rows:
        groups[(r["damage"], r["algorithm"])].append(r)
    out = OrderedDict(damages=damages, algorithms=algos, cells=[], tests=[])
    for d in damages:
        for a in algos:
            g = groups.get((d, a), [])
            if not g:
                continue
            speeds = [r["best_safe_speed"] for r in g]
            unsafe = [r["unsafe_trials"] for r in g]
            no_safe = sum(1 for s in speeds if math.isnan(s))
            out["cells"].append(OrderedDict(
                damage=d, algorithm=a, runs=len(g),
                best_safe_speed=quartiles(speeds), unsafe_trials=quartiles(unsafe),
                runs_without_safe_trial=no_safe))
        for i, a in enumerate(algos):
            for b in algos[i + 1:]:
                ga, gb = groups.get((d, a), []), groups.get((d, b), [])
                if not ga or not gb:
                    continue
                out["tests"].append(OrderedDict(
                    damage=d, a=a, b=b,
                    p_best_safe_speed=mann_whitney([r["best_safe_speed"] for r in ga],
                                                   [r["best_safe_speed"] for r in gb]),
                    p_unsafe_trials=mann_whitney([r["unsafe_trials"] for r in ga],
                                                 [r["unsafe_trials"] for r in gb])))
    return out


def fmt_q(q, digits):
    if any(math.isnan(v) for v in q):
        return "n/a"
    return f"{q[1]:.{digits}f} [{q[0]:.{digits}f}, {q[2]:.{digits}f}]"


def fmt_p(p):
    if math.isnan(p):
        return "n/a"
    return f"{p:.1e}" if p < 1e-3 else f"{p:.3f}"


def markdown(summary):
    lines = ["## Medians [first quartile, third quartile]", "",
             "| damage | algorithm | runs | best safe speed (m/s) | unsafe trials | runs without a safe trial |",
             "|---|---|---|---|---|---|"]
    for c in summary["cells"]:
        lines.append(f"| {c['damage']} | {ALGO_LABEL.get(c['algorithm'], c['algorithm'])} | {c['runs']} | "
                     f"{fmt_q(c['best_safe_speed'], 3)} | {fmt_q(c['unsafe_trials'], 1)} | "
                     f"{c['runs_without_safe_trial']} |")
    lines += ["", "## Pairwise two-sided Mann-Whitney U tests (p-values)", "",
              "| damage | pair | best safe speed | unsafe trials |", "|---|---|---|---|"]
    for t in summary["tests"]:
        pair = f"{ALGO_LABEL.get(t['a'], t['a'])} vs {ALGO_LABEL.get(t['b'], t['b'])}"
        lines.append(f"| {t['damage']} | {pair} | {fmt_p(t['p_best_safe_speed'])} | {fmt_p(t['p_unsafe_trials'])} |")
    return "\n".join(lines) + "\n"


def plot_comparison(rows, summary, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    damages, algos = summary["damages"], summary["algorithms"]
    fig, axes = plt.subplots(2, len(damages), figsize=(3.2 * len(damages) + 0.6, 6.4), squeeze=False)
    rng = np.random.default_rng(0)  # jitter only, so points do not hide each other
    max_trials = max(r["trials"] for r in rows)
    for j, d in enumerate(damages):
        for row, key, ylabel in ((0, "best_safe_speed", "best safe speed (m/s)"),
                                 (1, "unsafe_trials", "unsafe trials")):
            ax = axes[row][j]
            for i, a in enumerate(algos):
                vals = np.array([r[key] for r in rows if r["damage"] == d and r["algorithm"] == a], dtype=float)
                if key == "best_safe_speed":
                    vals = vals[~np.isnan(vals)]
                if vals.size == 0:
                    continue
                x = i + rng.uniform(-0.18, 0.18, size=vals.size)
                ax.scatter(x, vals, s=9, alpha=0.55, color=ALGO_COLOR.get(a, "gray"), edgecolors="none")
                ax.hlines(np.median(vals), i - 0.3, i + 0.3, colors="black", linewidth=2)
            ax.set_xticks(range(len(algos)))
            ax.set_xticklabels([ALGO_LABEL.get(a, a) for a in algos], rotation=30, fontsize=8)
            ax.grid(axis="y", alpha=0.3)
            if row == 0:
                ax.set_title(f"damage: {d}", fontsize=10)
            else:
                ax.set_ylim(-0.5, max_trials + 0.5)
            if j == 0:
                ax.set_ylabel(ylabel)
    fig.suptitle("Best safe speed (upper) and unsafe trials (lower); black lines are medians", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def plot_curves(curves_path, summary, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    data = defaultdict(lambda: defaultdict(list))
    with open(curves_path, newline="") as f:
        for row in csv.DictReader(f):
            v = float(row["best_safe_speed"]) if row["best_safe_speed"] != "" else math.nan
            data[(row["damage"], row["algorithm"])][int(row["trial"])].append(v)
    damages, algos = summary["damages"], summary["algorithms"]
    fig, axes = plt.subplots(1, len(damages), figsize=(3.2 * len(damages) + 0.6, 3.4), squeeze=False)
    for j, d in enumerate(damages):
        ax = axes[0][j]
        for a in algos:
            per_trial = data.get((d, a))
            if not per_trial:
                continue
            trials = sorted(per_trial)
            # a run with no safe trial yet counts as speed 0 (nothing usable found)
            med = [np.median(np.nan_to_num(per_trial[t], nan=0.0)) for t in trials]
            ax.plot(trials, med, label=ALGO_LABEL.get(a, a), color=ALGO_COLOR.get(a, "gray"))
        ax.set_title(f"damage: {d}", fontsize=10)
        ax.set_xlabel("trial")
        if j == 0:
            ax.set_ylabel("median best safe speed (m/s)")
        ax.grid(alpha=0.3)
    axes[0][-1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def json_safe(x):
    """NaN (no value: no safe trial, no test) as null, so that summary.json is strict JSON."""
    if isinstance(x, float) and math.isnan(x):
        return None
    if isinstance(x, dict):
        return OrderedDict((k, json_safe(v)) for k, v in x.items())
    if isinstance(x, (list, tuple)):
        return [json_safe(v) for v in x]
    return x


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="experiment output folder (holds runs.csv)")
    ap.add_argument("--quiet", action="store_true", help="do not print the table")
    args = ap.parse_args()
    rows = read_runs(os.path.join(args.dir, "runs.csv"))
    summary = summarize(rows)
    md = markdown(summary)
    with open(os.path.join(args.dir, "summary.md"), "w") as f:
        f.write(md)
    with open(os.path.join(args.dir, "summary.json"), "w") as f:
        json.dump(json_safe(summary), f, indent=1, allow_nan=False)
    plot_comparison(rows, summary, os.path.join(args.dir, "fig_comparison.png"))
    curves = os.path.join(args.dir, "curves.csv")
    if os.path.exists(curves):
        plot_curves(curves, summary, os.path.join(args.dir, "fig_curves.png"))
    if not args.quiet:
        print(md)
        print(f"figure: {os.path.join(args.dir, 'fig_comparison.png')}")


if __name__ == "__main__":
    main()
