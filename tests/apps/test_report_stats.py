#!/usr/bin/env python3
"""report.py's and results_md.py's statistics against direct computations on a small runs.csv.

Checks the quartiles, the paired Wilcoxon signed-rank p-values (against a brute-force enumeration of
the sign patterns, and scipy), Vargha-Delaney A12 (against the O(n^2)
count), Holm's correction (against a hand-computed example, and statsmodels if installed), that a
run without a safe trial counts as speed 0, and the new columns of summary.md and the results page.

Usage: test_report_stats.py PATH/TO/report.py   (results_md.py is taken from the same folder;
exit 0 when every check passes)
"""
import csv
import itertools
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import warnings

import numpy as np
from scipy.stats import mannwhitneyu, wilcoxon

# 2 damages x 3 algorithms x 8 runs; run i is map 1 + i // 4, replicate 1 + i % 4, so index i pairs
# the algorithms. Runs without a safe trial (""), on locked_hip's replicate 4 of map 1 for IT&E and
# MO-IT&E (a zero difference when counted as 0); ties; a group whose values are all equal.
SPEEDS = {
    ("locked_hip", "ite"): [0.10, 0.12, 0.09, "", 0.15, 0.11, 0.10, 0.13],
    ("locked_hip", "site"): [0.21, 0.19, 0.25, 0.22, 0.18, 0.24, 0.20, 0.23],
    ("locked_hip", "moite"): [0.14, 0.16, 0.12, "", 0.15, 0.13, 0.17, 0.14],
    ("combined", "ite"): [0.05, 0.06, 0.05, 0.07, 0.04, 0.06, 0.05, 0.08],
    ("combined", "site"): [0.09, 0.07, 0.08, 0.10, 0.06, 0.09, 0.11, 0.08],
    ("combined", "moite"): [0.06, 0.06, 0.06, 0.06, 0.06, 0.06, 0.06, 0.06],
}
UNSAFE = {
    ("locked_hip", "ite"): [29, 30, 28, 30, 29, 27, 30, 29],
    ("locked_hip", "site"): [4, 6, 3, 8, 5, 5, 7, 2],
    ("locked_hip", "moite"): [22, 25, 24, 23, 26, 22, 21, 24],
    ("combined", "ite"): [30, 30, 30, 30, 30, 30, 30, 30],
    ("combined", "site"): [12, 14, 15, 13, 16, 14, 11, 14],
    ("combined", "moite"): [30, 30, 30, 30, 30, 30, 30, 30],
}
TITLES = {"ite": "IT&E", "moite": "MO-IT&E", "site": "sIT&E", "site-budget": "sIT&E-B"}
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def write_inputs(d, rows_order_seed=3):
    """runs.csv in a shuffled order (pairing must go by (map, replicate), not by position) and a
    curves.csv of 3 trials per run."""
    rows = []
    for (dmg, alg), speeds in SPEEDS.items():
        for i, (s, u) in enumerate(zip(speeds, UNSAFE[(dmg, alg)])):
            rows.append([dmg, alg, 1 + i // 4, 1 + i % 4, s, u, 30])
    random.Random(rows_order_seed).shuffle(rows)
    with open(os.path.join(d, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["damage", "algorithm", "map", "replicate", "best_safe_speed", "unsafe_trials", "trials"])
        w.writerows(rows)
    with open(os.path.join(d, "curves.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["damage", "algorithm", "map", "replicate", "trial", "best_safe_speed"])
        for dmg, alg, k, r, s, _, _ in rows:
            for t in (1, 2, 3):
                w.writerow([dmg, alg, k, r, t, s if t == 3 or s == "" else ""])
    # The titles as an exported folder keeps them (scripts/export_results.py), so that the pages do
    # not depend on the binary at hand.
    with open(os.path.join(d, "algorithms.json"), "w") as f:
        json.dump({"algorithms": [{"name": a, "title": t} for a, t in TITLES.items()]}, f)
    return rows


def speeds(key, zero=False):
    return np.array([(0.0 if zero else math.nan) if s == "" else s for s in SPEEDS[key]], dtype=float)


def values(key, metric):
    return speeds(key, zero=True) if metric == "best_safe_speed_no_safe_as_0" else np.array(UNSAFE[key], float)


def a12_direct(a, b):
    wins = sum((x > y) + 0.5 * (x == y) for x in a for y in b)
    return wins / (len(a) * len(b))


def midranks(v):
    order = sorted(range(len(v)), key=lambda i: v[i])
    ranks = [0.0] * len(v)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and v[order[j + 1]] == v[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return ranks


def signed_rank_reference(x, y):
    """Two-sided p of the signed-rank test with mid-ranks and Pratt's zeros, by enumerating all 2^n
    sign patterns of the nonzero differences (independent of scipy and of report.py)."""
    d = [a - b for a, b in zip(x, y)]
    if all(v == 0 for v in d):
        return 1.0
    r = midranks([abs(v) for v in d])
    nz = [ri for ri, v in zip(r, d) if v != 0]
    t_plus = sum(ri for ri, v in zip(r, d) if v > 0)
    sums = [sum(ri for ri, s in zip(nz, signs) if s) for signs in itertools.product((0, 1), repeat=len(nz))]
    lo = sum(1 for s in sums if s <= t_plus + 1e-9) / len(sums)
    hi = sum(1 for s in sums if s >= t_plus - 1e-9) / len(sums)
    return min(1.0, 2 * min(lo, hi))


def check_pairwise_stats(scripts):
    sys.path.insert(0, scripts)
    import pairwise_stats
    # Holm by hand: sorted 0.005, 0.01, 0.03, 0.04 -> 4 x 0.005 = 0.02, 3 x 0.01 = 0.03, 2 x 0.03 = 0.06,
    # max(0.06, 1 x 0.04) = 0.06; the NaN is not a test.
    got = pairwise_stats.holm([0.01, math.nan, 0.04, 0.03, 0.005])
    expected = [0.03, math.nan, 0.06, 0.06, 0.02]
    check(all((math.isnan(e) and math.isnan(g)) or math.isclose(g, e, rel_tol=1e-12) for g, e in zip(got, expected)),
          f"holm {got} != {expected}")
    check(pairwise_stats.holm([0.5, 0.6]) == [1.0, 1.0], "holm caps at 1")
    try:
        from statsmodels.stats.multitest import multipletests
        rng = np.random.default_rng(1)
        p = rng.uniform(0, 0.1, 9)
        check(np.allclose(pairwise_stats.holm(p), multipletests(p, method="holm")[1], rtol=1e-12, atol=0),
              "holm vs statsmodels")
    except ImportError:
        print("note: statsmodels not installed; Holm checked against the hand-computed example only")
    rng = np.random.default_rng(2)
    for _ in range(20):
        a, b = rng.integers(0, 6, rng.integers(1, 12)), rng.integers(0, 6, rng.integers(1, 12))
        check(math.isclose(pairwise_stats.a12(a, b), a12_direct(a, b), rel_tol=1e-12), f"a12 {a} {b}")
    # Against scipy: without zero or tied differences its exact p (any n); with them, for many pairs,
    # its normal approximation (Pratt, tie correction) must be close to the exact p.
    for n in (5, 12, 30, 80):
        x, y = rng.normal(size=n), rng.normal(size=n) + 0.4
        ref = wilcoxon(x, y, method="exact").pvalue
        check(math.isclose(pairwise_stats.wilcoxon_p(x, y), ref, rel_tol=1e-9), f"n={n}: exact p vs scipy {ref}")
    x, y = rng.integers(0, 10, 80), rng.integers(1, 11, 80)
    got, ref = pairwise_stats.wilcoxon_p(x, y), wilcoxon(x, y, zero_method="pratt", method="approx").pvalue
    check(0.01 < got < 0.5 and abs(math.log(got / ref)) < 0.2, f"80 tied pairs: p {got} vs scipy's approximation {ref}")
    for _ in range(10):  # zero and tied differences of both signs: against the enumeration
        x, y = rng.integers(0, 5, 12), rng.integers(0, 5, 12)
        ref = signed_rank_reference(x, y)
        check(math.isclose(pairwise_stats.wilcoxon_p(x, y), ref, rel_tol=1e-9), f"{x} {y}: p vs enumeration {ref}")
    # Above EXACT_MAX_PAIRS, scipy's normal approximation itself; at the limit it agrees with the exact p.
    n = pairwise_stats.EXACT_MAX_PAIRS
    x = rng.integers(0, 10, n + 1)
    y = x + rng.choice([-1.5, -0.5, 0.5, 1.5], n + 1, p=[0.25, 0.2, 0.3, 0.25])  # no zeros, ties
    ref = wilcoxon(x, y, zero_method="pratt", method="approx").pvalue
    check(1e-4 < ref and math.isclose(pairwise_stats.wilcoxon_p(x, y), ref, rel_tol=1e-12),
          f"{n + 1} pairs: p vs scipy {ref}")
    x, y = rng.integers(0, 10, n), rng.integers(0, 10, n) + 0.5 * (rng.random(n) < 0.3)  # ties and zeros
    got = pairwise_stats.wilcoxon_p(x, y)
    check(abs(got - wilcoxon(x, y, zero_method="pratt", method="approx").pvalue) < 0.01, f"{n} pairs: exact p {got}")
    # Exact anchor: 8 distinct positive differences, two-sided p = 2 / 2^8.
    check(math.isclose(pairwise_stats.wilcoxon_p(np.arange(8) + 1.5, np.zeros(8)), 2 / 256, rel_tol=1e-12),
          "exact signed-rank anchor")
    check(pairwise_stats.wilcoxon_p([], []) != pairwise_stats.wilcoxon_p([], []), "no pairs: NaN")


def check_summary(summary):
    check(summary["damages"] == ["locked_hip", "combined"], f"damage order {summary['damages']}")
    check(summary["algorithms"] == ["ite", "moite", "site"], f"algorithm order {summary['algorithms']}")
    for cell in summary["cells"]:
        key = (cell["damage"], cell["algorithm"])
        safe = speeds(key)[~np.isnan(speeds(key))]
        for name, v in (("best_safe_speed", safe), ("unsafe_trials", np.array(UNSAFE[key], float)),
                        ("best_safe_speed_no_safe_as_0", speeds(key, zero=True))):
            expected = np.percentile(v, [25, 50, 75])
            check(np.allclose(cell[name], expected, rtol=0, atol=1e-12), f"{key} {name}: {cell[name]} != {expected}")
        check(cell["runs_without_safe_trial"] == int(np.isnan(speeds(key)).sum()), f"{key} no-safe count")
    check(len(summary["tests"]) == 6, f"{len(summary['tests'])} tests, expected 6")
    positional_differs = False
    for t in summary["tests"]:
        a, b = (t["damage"], t["a"]), (t["damage"], t["b"])
        sa, sb = speeds(a), speeds(b)
        p_speed = mannwhitneyu(sa[~np.isnan(sa)], sb[~np.isnan(sb)], alternative="two-sided").pvalue
        ua, ub = np.array(UNSAFE[a], float), np.array(UNSAFE[b], float)
        p_unsafe = 1.0 if np.all(ua == ua[0]) and np.all(ub == ua[0]) else mannwhitneyu(ua, ub).pvalue
        check(math.isclose(t["p_best_safe_speed"], p_speed, rel_tol=1e-12), f"{a} vs {b} speed MW p")
        check(math.isclose(t["p_unsafe_trials"], p_unsafe, rel_tol=1e-12), f"{a} vs {b} unsafe MW p")
        check(math.isclose(t["a12_best_safe_speed"], a12_direct(sa[~np.isnan(sa)], sb[~np.isnan(sb)]),
                           rel_tol=1e-12), f"{a} vs {b} a12 of runs with a safe trial")
        check(t["pairs"] == 8, f"{a} vs {b}: {t['pairs']} pairs")
        for metric in ("best_safe_speed_no_safe_as_0", "unsafe_trials"):
            x, y = values(a, metric), values(b, metric)
            p = t[f"p_wilcoxon_{metric}"]
            check(math.isclose(p, signed_rank_reference(x, y), rel_tol=1e-9), f"{a} vs {b} {metric}: p {p}")
            if np.all(x != y) and len(set(np.abs(x - y))) == len(x):  # no zeros or ties: scipy's exact p
                ref = wilcoxon(x, y, method="exact").pvalue
                check(math.isclose(p, ref, rel_tol=1e-9), f"{a} vs {b} {metric}: p {p} != scipy {ref}")
            check(math.isclose(t[f"a12_{metric}"], a12_direct(x, y), rel_tol=1e-12), f"{a} vs {b} {metric} a12")
            check(t[f"zero_differences_{metric}"] == int(np.sum(x == y)), f"{a} vs {b} {metric} zeros")
            if np.any(x != y):
                positional_differs |= not math.isclose(p, signed_rank_reference(x, y[::-1]), rel_tol=1e-6)
    check(positional_differs, "the data cannot tell a wrong pairing from the right one")
    # a run without a safe trial is a 0, below every safe speed: IT&E vs sIT&E on locked_hip
    t = next(t for t in summary["tests"] if t["damage"] == "locked_hip" and {t["a"], t["b"]} == {"ite", "site"})
    check(t["a12_best_safe_speed_no_safe_as_0"] == (0.0 if t["a"] == "ite" else 1.0), "IT&E's 0 below sIT&E")
    for d in summary["damages"]:  # Holm within each damage and metric: the 3 pairs of that damage
        fam = [t for t in summary["tests"] if t["damage"] == d]
        check(len(fam) == 3, f"{d}: family of {len(fam)}")
        for metric in ("best_safe_speed_no_safe_as_0", "unsafe_trials"):
            raw = [t[f"p_wilcoxon_{metric}"] for t in fam]
            order = np.argsort(raw, kind="stable")
            expected, running = [0.0] * 3, 0.0
            for i, k in enumerate(order):
                running = max(running, min(1.0, (3 - i) * raw[k]))
                expected[k] = running
            got = [t[f"p_holm_{metric}"] for t in fam]
            check(np.allclose(got, expected, rtol=1e-12, atol=0), f"{d} {metric} holm {got} != {expected}")


def check_pages(d, summary, scripts):
    with open(os.path.join(d, "summary.md")) as f:
        md = f.read()
    for text in ("no safe trial as 0", "runs with a safe trial", "runs without a safe trial", "Wilcoxon",
                 "Holm p", "A12", "| locked_hip | IT&E | 8 | 0.105 [0.098, 0.122] | 0.110 [0.100, 0.125] |"):
        check(text in md, f"summary.md lacks {text!r}")
    page = os.path.join(d, "page", "results.md")
    os.makedirs(os.path.dirname(page))
    subprocess.run([sys.executable, os.path.join(scripts, "results_md.py"), d, "--out", page,
                    "--discussion", os.path.join(d, "none.md")], check=True, stdout=subprocess.DEVNULL)
    with open(page) as f:
        text = f.read()
    t = next(t for t in summary["tests"] if t["damage"] == "locked_hip" and t["a"] == "ite" and t["b"] == "site")
    holm_cell = f"| {t['pairs']} | "
    for needle in ("best safe speed m/s, no safe trial as 0 (measured)", "runs with a safe trial (measured)",
                   "runs without a safe trial |", "best safe speed: Holm p | A12 |",
                   "| 2: locked_hip | IT&E | 29.0 [28.8, 30.0] | about 29 | 0.105 [0.098, 0.122] | "
                   "0.110 [0.100, 0.125] |",
                   f"| locked_hip | IT&E vs sIT&E {holm_cell}", "results_fig_curves.png"):
        check(needle in text, f"results page lacks {needle!r}")


def check_side_by_side(d, scripts):
    """Two presets on one page: a copy of the runs as `paper.yaml` and as `safe-ite.yaml` with B = 2 and
    site-budget runs (4 unsafe trials in the median: above B + 1, so that target is not met)."""
    dirs = []
    for name, extra in (("paper.yaml", ""), ("safe-ite.yaml", "adapt:\n  budget: 2.0\n")):
        p = os.path.join(d, "side", os.path.splitext(name)[0])
        os.makedirs(p)
        for f in ("runs.csv", "algorithms.json"):
            shutil.copyfile(os.path.join(d, f), os.path.join(p, f))
        with open(os.path.join(p, "experiment.yaml"), "w") as f:
            f.write(f"# Resolved by safe-ite experiment from /x/experiments/{name}\n{extra}")
        dirs.append(p)
    with open(os.path.join(dirs[1], "runs.csv"), "a") as f:
        for i in range(8):
            f.write(f"locked_hip,site-budget,{1 + i // 4},{1 + i % 4},0.2,4,30\n")
    page = os.path.join(d, "side", "results.md")
    subprocess.run([sys.executable, os.path.join(scripts, "results_md.py"), *dirs, "--out", page,
                    "--discussion", os.path.join(d, "none.md")], check=True, stdout=subprocess.DEVNULL)
    with open(page) as f:
        text = f.read()
    for needle in ("## The presets side by side", "| `paper.yaml` unsafe trials |", "| `safe-ite.yaml` unsafe trials |",
                   "## Preset `paper.yaml`", "### Secondary: pairwise tests", "### Map-level effects",
                   "| 2: locked_hip | sIT&E-B | - | - | - | 4.0 |",
                   "| site-budget median unsafe trials <= B + 1 = 3 | locked_hip | **not met** | median 4.0 |",
                   "results_paper_fig_comparison.png", "results_safe-ite_fig_comparison.png"):
        check(needle in text, f"side-by-side page lacks {needle!r}")


def check_revalidation_view(d, report):
    """runs.csv with the re-validation columns: the second view (runs recovered, re-validated speed,
    share of safe re-runs) in summary.json and summary.md; without them (older folders) none."""
    check("Re-validation of the deployed gaits was run" not in open(os.path.join(d, "summary.md")).read(),
          "a view without its columns")
    p = os.path.join(d, "reval")
    os.makedirs(p)
    head = "damage,algorithm,map,replicate,best_safe_speed,unsafe_trials,trials,reval_speed,reval_safe_share,recovered"
    rows = ["combined,site,1,1,0.2,1,30,0.19,1,1", "combined,site,1,2,0.3,0,30,0.25,0.6,0",
            "combined,site,1,3,,5,30,,,0", "combined,site,1,4,0.1,2,30,0.11,0.8,1",
            "combined,ite,1,1,0.4,9,30,,,", "combined,ite,1,2,0.5,9,30,,,"]  # ite: re-validation off
    with open(os.path.join(p, "runs.csv"), "w") as f:
        f.write(head + "\n" + "\n".join(rows) + "\n")
    subprocess.run([sys.executable, report, p, "--quiet"], check=True, stdout=subprocess.DEVNULL)
    cells = {c["algorithm"]: c for c in json.load(open(os.path.join(p, "summary.json")))["cells"]}
    site = cells["site"]
    check(site["runs_recovered"] == 2 and site["runs_with_verdict"] == 4, f"recovered {site}")
    check(math.isclose(site["recovered"], 0.5), f"recovered share {site['recovered']}")
    # A run without a safe trial deploys nothing: 0 m/s and no safe re-run, as best_safe_speed counts it.
    check(math.isclose(site["reval_speed"][1], 0.15), f"re-validated speed median {site['reval_speed']}")
    check(math.isclose(site["reval_safe_share"], 0.6), f"safe share mean {site['reval_safe_share']}")
    check(cells["ite"]["runs_with_verdict"] == 0 and cells["ite"]["reval_speed"] == [None] * 3, f"{cells['ite']}")
    md = open(os.path.join(p, "summary.md")).read()
    for needle in ("Re-validation of the deployed gaits was run",
                   "| combined | sIT&E | 4 | 0.150 [0.075, 0.225] | 0.200 [0.150, 0.250] | 0.150 [0.083, 0.205] |",
                   "| 0.60 | 50% |", "| combined | IT&E | 2 |"):
        check(needle in md, f"summary.md lacks {needle!r}")


def check_gap_column(report):
    """runs.csv and curves.csv with a gap column (an experiment with `gaps:`): every run once per gap,
    the same (map, replicate) in each, grouped by <damage>+<gap> and so never paired across gaps."""
    with tempfile.TemporaryDirectory() as d:
        rows = write_inputs(d)
        for name, header, lines in (
                ("runs.csv", ["damage", "algorithm", "map", "replicate", "best_safe_speed", "unsafe_trials", "trials"],
                 rows),
                ("curves.csv", ["damage", "algorithm", "map", "replicate", "trial", "best_safe_speed"],
                 [[dmg, alg, k, r, 3, s] for dmg, alg, k, r, s, _, _ in rows])):
            with open(os.path.join(d, name), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(header + ["gap"])
                for gap in ("gap-easy", "gap-hard"):
                    w.writerows(row + [gap] for row in lines)
        r = subprocess.run([sys.executable, report, d, "--quiet"], capture_output=True, text=True)
        check(r.returncode == 0, f"report with a gap column: {r.stderr!r}")
        with open(os.path.join(d, "summary.json")) as f:
            damages = json.load(f)["damages"]
        expected = {f"{dmg}+{gap}" for dmg in ("locked_hip", "combined") for gap in ("gap-easy", "gap-hard")}
        check(set(damages) == expected, f"gap conditions {damages}")


def main():
    warnings.simplefilter("ignore")  # scipy: "sample size too small for normal approximation"
    scripts = os.path.dirname(os.path.abspath(sys.argv[1]))
    check_pairwise_stats(scripts)
    with tempfile.TemporaryDirectory() as d:
        write_inputs(d)
        subprocess.run([sys.executable, sys.argv[1], d, "--quiet"], check=True)
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)
        for p in ("fig_comparison.png", "fig_curves.png", "summary.md"):
            check(os.path.exists(os.path.join(d, p)), f"{p} missing")
        check_summary(summary)
        check_pages(d, summary, scripts)
        check_side_by_side(d, scripts)
        check_revalidation_view(d, sys.argv[1])
        check_gap_column(sys.argv[1])
        # Two runs with the same (map, replicate) in one group: the pairing is ambiguous, a clear error.
        with open(os.path.join(d, "runs.csv"), "a") as f:
            f.write("combined,site,1,1,0.1,3,30\n")
        r = subprocess.run([sys.executable, sys.argv[1], d, "--quiet"], capture_output=True, text=True)
        check(r.returncode != 0 and "same (map, replicate) (1, 1)" in r.stderr, f"duplicate run: {r.stderr!r}")
    if failures:
        print("\n".join("FAIL: " + f for f in failures))
        return 1
    print(f"ok: {len(summary['cells'])} cells, {len(summary['tests'])} tests match scipy and the direct computations")
    return 0


if __name__ == "__main__":
    sys.exit(main())
