#!/usr/bin/python3
"""Figures, tables and statistics of a `safe-ite experiment` output folder.

Reads DIR/runs.csv (one row per adaptation run) and, when present, DIR/curves.csv
(best safe speed after each trial), and writes into DIR:
  - fig_comparison.png : like the paper's Fig. 2 — upper row best safe speed, lower row
                         unsafe trials, one column per damage, every run a point, medians marked;
  - fig_curves.png     : median best safe speed against trial number, one panel per damage;
  - summary.md         : medians and quartiles per damage x algorithm (best safe speed both with
                         runs without a safe trial as 0 and over the runs with one), and pairwise
                         two-sided Wilcoxon signed-rank tests paired on (map, replicate), with
                         Holm-corrected p-values and Vargha-Delaney A12 (scripts/pairwise_stats.py);
                         with re-validation columns in runs.csv, the re-validated gaits' table (runs
                         recovered, re-validated speed, safe share of the re-runs);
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

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pairwise_stats  # noqa: E402  (same folder)

ALGO_ORDER = ["ite", "moite", "site", "site-delta", "site-budget", "safeopt"]
DAMAGE_ORDER = ["locked_shoulder", "locked_hip", "locked_shoulder_angled_elbow", "combined"]  # the paper's 1-4
ALGO_LABEL = {"ite": "IT&E", "moite": "MO-IT&E", "site": "sIT&E", "site-delta": "sIT&E-δ", "site-budget": "sIT&E-B",
              "safeopt": "SafeOpt"}
ALGO_COLOR = {"ite": "#1f77b4", "moite": "#ff7f0e", "site": "#2ca02c", "site-delta": "#9467bd",
              "site-budget": "#8c564b", "safeopt": "#e377c2"}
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
                row["map"] = int(row["map"])  # with replicate, the key that pairs runs across algorithms
                row["replicate"] = int(row["replicate"])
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


# The metrics of the paired tests: every run has a value (no safe trial: speed 0, nothing usable).
PAIRED_METRICS = ("best_safe_speed_no_safe_as_0", "unsafe_trials")
STATISTICS = OrderedDict(
    pairing="runs of two algorithms with the same damage, map and replicate (same map, same replicate "
            "seed, so the same noise draw in every trial)",
    test="two-sided Wilcoxon signed-rank on the paired differences, exact up to 500 pairs (the permutation "
         "distribution of the signed ranks given the |differences|; beyond, the normal approximation), "
         "mid-ranks for ties, Pratt's method for zero differences; all differences zero: p = 1",
    holm_family="per damage and metric: the tests of all algorithm pairs",
    a12="Vargha-Delaney A12 = P(a > b) + P(a = b)/2 over all runs of a and b (a is the pair's first algorithm)",
    legacy="p_best_safe_speed, p_unsafe_trials: two-sided Mann-Whitney U, unpaired, uncorrected; "
           "p_best_safe_speed and a12_best_safe_speed use only the runs with a safe trial",
)


def speed_or_0(r):
    return 0.0 if math.isnan(r["best_safe_speed"]) else r["best_safe_speed"]


def metric_value(r, metric):
    return speed_or_0(r) if metric == "best_safe_speed_no_safe_as_0" else float(r[metric])


def pair_key(r):
    return (int(r["map"]), int(r["replicate"]))


def pair_test(ga, gb):
    """The statistics of one pair of algorithms on one damage (Holm's p added by summarize)."""
    t = OrderedDict()
    safe_a = [r["best_safe_speed"] for r in ga if not math.isnan(r["best_safe_speed"])]
    safe_b = [r["best_safe_speed"] for r in gb if not math.isnan(r["best_safe_speed"])]
    t["p_best_safe_speed"] = mann_whitney(safe_a, safe_b)
    t["p_unsafe_trials"] = mann_whitney([r["unsafe_trials"] for r in ga], [r["unsafe_trials"] for r in gb])
    t["a12_best_safe_speed"] = pairwise_stats.a12(safe_a, safe_b)
    for metric in PAIRED_METRICS:
        x, y = pairwise_stats.pair_by_key(ga, gb, pair_key, lambda r: metric_value(r, metric))
        t["pairs"] = int(x.size)
        t[f"p_wilcoxon_{metric}"] = pairwise_stats.wilcoxon_p(x, y)
        t[f"a12_{metric}"] = pairwise_stats.a12([metric_value(r, metric) for r in ga],
                                                [metric_value(r, metric) for r in gb])
        t[f"zero_differences_{metric}"] = int(np.sum(x == y))
    return t


def revalidation_cell(g):
    """The second view of a cell: each run's recommended gait run again after its trials (re-validation,
    docs/adaptation.md): runs recovered (gait safe on re-test) of the runs with a verdict, and the
    quartiles of the re-validated speed and of the share of safe noisy re-runs over the runs re-run."""
    def numbers(key):
        return [float(r[key]) for r in g if r.get(key, "") != ""]
    verdicts = [r["recovered"] for r in g if r.get("recovered", "") != ""]
    return OrderedDict(runs_recovered=sum(1 for v in verdicts if v == "1"), runs_with_verdict=len(verdicts),
                       reval_speed=quartiles(numbers("reval_speed")),
                       reval_safe_share=quartiles(numbers("reval_safe_share")))


def summarize(rows):
    damages = ordered({r["damage"] for r in rows}, DAMAGE_ORDER)
    algos = ordered({r["algorithm"] for r in rows}, ALGO_ORDER)
    groups = defaultdict(list)
    for r in rows:
        groups[(r["damage"], r["algorithm"])].append(r)
    out = OrderedDict(damages=damages, algorithms=algos, cells=[], tests=[], statistics=STATISTICS)
    for d in damages:
        for a in algos:
            g = groups.get((d, a), [])
            if not g:
                continue
            speeds = [r["best_safe_speed"] for r in g]
            out["cells"].append(OrderedDict(
                damage=d, algorithm=a, runs=len(g),
                best_safe_speed=quartiles(speeds), unsafe_trials=quartiles([r["unsafe_trials"] for r in g]),
                runs_without_safe_trial=sum(1 for s in speeds if math.isnan(s)),
                best_safe_speed_no_safe_as_0=quartiles([speed_or_0(r) for r in g])))
            if "recovered" in g[0]:  # runs.csv of a version with re-validation
                out["cells"][-1].update(revalidation_cell(g))
        family = []
        for i, a in enumerate(algos):
            for b in algos[i + 1:]:
                ga, gb = groups.get((d, a), []), groups.get((d, b), [])
                if not ga or not gb:
                    continue
                try:
                    t = pair_test(ga, gb)
                except ValueError as e:
                    fail(f"runs.csv: damage {d}, {a} vs {b}: {e}")
                family.append(OrderedDict([("damage", d), ("a", a), ("b", b)] + list(t.items())))
        for metric in PAIRED_METRICS:  # Holm within each family: this damage, this metric
            adjusted = pairwise_stats.holm([t[f"p_wilcoxon_{metric}"] for t in family])
            for t, p in zip(family, adjusted):
                t[f"p_holm_{metric}"] = p
        out["tests"] += family
    return out


def fmt_q(q, digits):
    if any(math.isnan(v) for v in q):
        return "n/a"
    return f"{q[1]:.{digits}f} [{q[0]:.{digits}f}, {q[2]:.{digits}f}]"


def fmt_p(p):
    if math.isnan(p):
        return "n/a"
    return f"{p:.1e}" if p < 1e-3 else f"{p:.3f}"


def fmt_a12(x):
    return "n/a" if math.isnan(x) else f"{x:.2f}"


MEDIANS_HEADER = ("best safe speed (m/s), no safe trial as 0", "best safe speed (m/s), runs with a safe trial",
                  "unsafe trials", "runs without a safe trial")


def revalidation_markdown(summary):
    """The re-validated gaits' table, if runs.csv has the columns (none for folders made before)."""
    cells = [c for c in summary["cells"] if "runs_recovered" in c]
    if not cells:
        return []
    lines = ["", "## Re-validated gaits: the recommended gait run again after the trials", "",
             "Recovered: the gait is safe on re-test (every noise-free re-run and at least 80% of the noisy "
             "ones safe); a run without a safe trial is not recovered. Re-validated speed: mean speed of "
             "a run's noisy re-runs.", "",
             "| damage | algorithm | runs recovered | re-validated speed (m/s) | safe share of noisy re-runs |",
             "|---" * 5 + "|"]
    for c in cells:
        lines.append(f"| {c['damage']} | {ALGO_LABEL.get(c['algorithm'], c['algorithm'])} | "
                     f"{c['runs_recovered']} of {c['runs_with_verdict']} | {fmt_q(c['reval_speed'], 3)} | "
                     f"{fmt_q(c['reval_safe_share'], 2)} |")
    return lines


def markdown(summary):
    lines = ["## Medians [first quartile, third quartile]", "",
             "| damage | algorithm | runs | " + " | ".join(MEDIANS_HEADER) + " |", "|---" * 7 + "|"]
    for c in summary["cells"]:
        lines.append(f"| {c['damage']} | {ALGO_LABEL.get(c['algorithm'], c['algorithm'])} | {c['runs']} | "
                     f"{fmt_q(c['best_safe_speed_no_safe_as_0'], 3)} | {fmt_q(c['best_safe_speed'], 3)} | "
                     f"{fmt_q(c['unsafe_trials'], 1)} | {c['runs_without_safe_trial']} |")
    lines += revalidation_markdown(summary)
    lines += ["", "## Pairwise tests: two-sided Wilcoxon signed-rank, paired on (map, replicate)", "",
              "p: the test's p-value; Holm p: corrected within each damage and metric (all algorithm pairs); "
              "A12: Vargha-Delaney P(first > second) + P(equal)/2 over all runs (0.5: no difference). "
              "Best safe speed counts a run without a safe trial as 0.", "",
              "| damage | pair | pairs | speed p | speed Holm p | speed A12 | unsafe p | unsafe Holm p | unsafe A12 |",
              "|---" * 9 + "|"]
    for t in summary["tests"]:
        pair = f"{ALGO_LABEL.get(t['a'], t['a'])} vs {ALGO_LABEL.get(t['b'], t['b'])}"
        cols = [str(t["pairs"])]
        for metric in PAIRED_METRICS:
            cols += [fmt_p(t[f"p_wilcoxon_{metric}"]), fmt_p(t[f"p_holm_{metric}"]), fmt_a12(t[f"a12_{metric}"])]
        lines.append(f"| {t['damage']} | {pair} | " + " | ".join(cols) + " |")
    lines += ["", "summary.json also keeps the unpaired, uncorrected Mann-Whitney U p-values of earlier versions "
              "(`p_best_safe_speed`: runs with a safe trial only; `p_unsafe_trials`), for comparison only."]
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
                if vals.size == 0:
                    continue
                color = ALGO_COLOR.get(a, "gray")
                none = np.isnan(vals)  # runs without a safe trial: crosses at 0, and the dashed median
                if none.any():
                    x = i + rng.uniform(-0.18, 0.18, size=int(none.sum()))
                    ax.scatter(x, np.zeros(x.size), s=12, marker="x", linewidths=0.7, alpha=0.7, color=color)
                    ax.hlines(np.median(np.where(none, 0.0, vals)), i - 0.3, i + 0.3, colors="black",
                              linewidth=1.2, linestyles="dashed")
                vals = vals[~none]
                if vals.size == 0:
                    continue
                x = i + rng.uniform(-0.18, 0.18, size=vals.size)
                ax.scatter(x, vals, s=9, alpha=0.55, color=color, edgecolors="none")
                ax.hlines(np.median(vals), i - 0.3, i + 0.3, colors="black", linewidth=2)
            ax.set_xticks(range(len(algos)))
            ax.set_xticklabels([ALGO_LABEL.get(a, a) for a in algos], rotation=30, fontsize=8)
            ax.grid(axis="y", alpha=0.3)
            if row == 0:
                ax.set_title(f"damage: {d}", fontsize=10)
                top = ax.get_ylim()[1]
                ax.set_ylim(-0.03 * top, 1.03 * top)  # 0 m/s in view: no safe trial
            else:
                ax.set_ylim(-0.5, max_trials + 0.5)
            if j == 0:
                ax.set_ylabel(ylabel)
    fig.suptitle("Best safe speed (upper; crosses at 0: runs without a safe trial) and unsafe trials (lower)\n"
                 "black lines: medians (dashed: with the runs without a safe trial counted as 0)", fontsize=9)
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
