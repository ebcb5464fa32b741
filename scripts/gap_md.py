#!/usr/bin/python3
"""Tables of a reality-gap experiment (issue 24, docs/reality-gap.md): one row per (gap, algorithm).

Usage: gap_md.py DIR [--also DIR2:ALGO=LABEL ...] [--oracle ALGO] [--compare A:B ...] [--draws N] [--seed S]

DIR is an experiment folder (or its export) with a `gap` column in runs.csv and curves.csv(.gz).
--also adds the runs of ALGO from another folder on the same maps, gaps and seeds as LABEL (e.g. a
rerun of site-multi with other options). Columns, over every run of the cell (damages x maps x
replicates):
  unsafe trials, median [IQR]; runs without a safe trial; best safe speed, median (none: 0);
  re-validated speed (the recommended gait re-run with noise), median; recovered runs;
  with --oracle ALGO (default: the `<algo>-oracle` runs if any): the runs that reached 90% of the
  paired oracle run's best safe speed, and the median trials they needed.
--compare A:B (default site-multi:site and site-multi:<oracle>) adds, per gap, the paired
difference A - B (same damage, map, replicate: the same robot draw and noise) in unsafe trials and
in re-validated speed, its mean with a 95% bootstrap interval over the pairs (--draws resamples,
--seed), and how many pairs each side wins. The pairs share maps: with few maps the interval says
nothing about other maps.
"""
import argparse
import csv
import gzip
import io
import os
import random
import statistics
import sys
from collections import defaultdict


def fail(msg):
    sys.exit("gap_md: " + msg)


def read_csv(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        return list(csv.DictReader(io.StringIO(f.read())))


def curves_path(d):
    for name in ("curves.csv", "curves.csv.gz"):
        if os.path.exists(os.path.join(d, name)):
            return os.path.join(d, name)
    fail(f"{d}: no curves.csv or curves.csv.gz")


def load(d, only=None, label=None):
    runs_csv = os.path.join(d, "runs.csv")
    if not os.path.exists(runs_csv):
        fail(f"{runs_csv}: no such file (an experiment folder or its export?)")
    runs = read_csv(runs_csv)
    if runs and "gap" not in runs[0]:
        fail(f"{runs_csv}: no gap column (an experiment without `gaps:`)")
    curves = read_csv(curves_path(d))
    keep = (lambda a: a == only) if only else (lambda a: True)
    rename = (lambda a: label) if label else (lambda a: a)
    runs = [dict(r, algorithm=rename(r["algorithm"])) for r in runs if keep(r["algorithm"])]
    curves = [dict(c, algorithm=rename(c["algorithm"])) for c in curves if keep(c["algorithm"])]
    if only and not runs:
        fail(f"{d}: no run of {only}")
    return runs, curves


def number(x):
    return float(x) if x not in ("", None, "nan") else None


def pair_key(r):
    return (r["gap"], r["damage"], r["map"], r["replicate"])


def median_iqr(values):
    if not values:
        return "-"
    q = statistics.quantiles(values, n=4, method="inclusive") if len(values) > 1 else [values[0]] * 3
    return f"{statistics.median(values):g} [{q[0]:g}, {q[2]:g}]"


def speed(r):
    s = number(r["best_safe_speed"])
    return s if s is not None else 0.0


def reval(r):
    s = number(r.get("reval_speed"))
    return s if s is not None else 0.0


def trials_to(curve, target):
    """First trial whose best safe speed reaches target (to rounding), None if never."""
    for t, best in curve:
        if best is not None and best >= target * (1 - 1e-9):
            return t
    return None


def bootstrap(diffs, draws, seed):
    rng = random.Random(seed)
    means = sorted(statistics.fmean(rng.choices(diffs, k=len(diffs))) for _ in range(draws))
    return means[int(0.025 * draws)], means[min(draws - 1, int(0.975 * draws))]


def table(runs, curves, oracle):
    by_run = defaultdict(list)
    for c in curves:
        by_run[(c["algorithm"],) + pair_key(c)].append((int(c["trial"]), number(c["best_safe_speed"])))
    oracle_best = {pair_key(r): speed(r) for r in runs if r["algorithm"] == oracle} if oracle else {}
    cells = defaultdict(list)
    for r in runs:
        cells[(r["gap"], r["algorithm"])].append(r)
    gaps = list(dict.fromkeys(r["gap"] for r in runs))
    algos = list(dict.fromkeys(r["algorithm"] for r in runs))
    head = ["gap", "algorithm", "runs", "unsafe trials, median [IQR]", "runs without a safe trial",
            "best safe speed m/s, median", "re-validated speed m/s, median", "recovered"]
    if oracle:
        head += [f"reached 90% of {oracle}", "trials to 90%, median"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for g in gaps:
        for a in algos:
            rs = cells.get((g, a))
            if not rs:
                continue
            row = [g, a, str(len(rs)), median_iqr([int(r["unsafe_trials"]) for r in rs]),
                   f"{sum(1 for r in rs if number(r['best_safe_speed']) is None)} of {len(rs)}",
                   f"{statistics.median(speed(r) for r in rs):.3f}",
                   f"{statistics.median(reval(r) for r in rs):.3f}",
                   f"{sum(1 for r in rs if r.get('recovered') == '1')} of {len(rs)}"]
            if oracle:
                needed = []
                for r in rs:
                    target = oracle_best.get(pair_key(r))
                    if target is None or target <= 0:
                        continue
                    t = trials_to(sorted(by_run[(a,) + pair_key(r)]), 0.9 * target)
                    if t is not None:
                        needed.append(t)
                paired = sum(1 for r in rs if oracle_best.get(pair_key(r), 0) > 0)
                row += [f"{len(needed)} of {paired}", f"{statistics.median(needed):g}" if needed else "-"]
            lines.append("| " + " | ".join(row) + " |")
    return lines


def comparisons(runs, pairs, draws, seed):
    index = {(r["algorithm"],) + pair_key(r): r for r in runs}
    gaps = list(dict.fromkeys(r["gap"] for r in runs))
    head = ["gap", "A - B", "pairs", "unsafe trials: mean difference [95% CI]", "A fewer / B fewer",
            "re-validated speed m/s: mean difference [95% CI]", "A faster / B faster"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for a, b in pairs:
        for g in gaps:
            keys = [k[1:] for k in index if k[0] == a and k[1] == g and (b,) + k[1:] in index]
            if not keys:
                continue
            du = [int(index[(a,) + k]["unsafe_trials"]) - int(index[(b,) + k]["unsafe_trials"]) for k in keys]
            ds = [reval(index[(a,) + k]) - reval(index[(b,) + k]) for k in keys]
            lu, hu = bootstrap(du, draws, seed)
            ls, hs = bootstrap(ds, draws, seed)
            lines.append(f"| {g} | {a} - {b} | {len(keys)} | {statistics.fmean(du):+.2f} [{lu:+.2f}, {hu:+.2f}] | "
                         f"{sum(d < 0 for d in du)} / {sum(d > 0 for d in du)} | "
                         f"{statistics.fmean(ds):+.4f} [{ls:+.4f}, {hs:+.4f}] | "
                         f"{sum(d > 0 for d in ds)} / {sum(d < 0 for d in ds)} |")
    return lines


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("dir")
    p.add_argument("--also", action="append", default=[], metavar="DIR:ALGO=LABEL")
    p.add_argument("--oracle", help="the oracle runs' algorithm (default: the one ending in -oracle)")
    p.add_argument("--compare", action="append", default=[], metavar="A:B")
    p.add_argument("--draws", type=int, default=10000)
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args(argv)
    runs, curves = load(args.dir)
    for spec in args.also:
        try:
            d, rest = spec.rsplit(":", 1)
            algo, label = rest.split("=", 1)
        except ValueError:
            fail(f"--also {spec}: expected DIR:ALGO=LABEL")
        more_runs, more_curves = load(d, algo, label)
        runs += more_runs
        curves += more_curves
    algos = list(dict.fromkeys(r["algorithm"] for r in runs))
    oracle = args.oracle or next((a for a in algos if a.endswith("-oracle")), None)
    if oracle and oracle not in algos:
        fail(f"--oracle {oracle}: no such runs (algorithms: {', '.join(algos)})")
    pairs = [tuple(c.split(":", 1)) for c in args.compare] if args.compare else \
        [(a, b) for a, b in (("site-multi", "site"), ("site-multi", oracle)) if a in algos and b in algos]
    for a, b in pairs:
        for x in (a, b):
            if x not in algos:
                fail(f"--compare {a}:{b}: no runs of {x} (algorithms: {', '.join(algos)})")
    out = table(runs, curves, oracle)
    if pairs:
        out += [""] + comparisons(runs, pairs, args.draws, args.seed)
    print("\n".join(out))


if __name__ == "__main__":
    main()
