#!/usr/bin/env python3
"""report.py's statistics against a direct scipy/numpy computation on a fixed runs.csv.

Usage: test_report_stats.py PATH/TO/report.py   (exit 0 when every check passes)
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy.stats import mannwhitneyu

# Fixed data: 2 damages x 3 algorithms x 8 runs, with ties, a run without a safe trial and a
# group whose values are all equal.
ROWS = []
SPEEDS = {
    ("locked_hip", "ite"): [0.10, 0.12, 0.09, "", 0.15, 0.11, 0.10, 0.13],
    ("locked_hip", "site"): [0.21, 0.19, 0.25, 0.22, 0.18, 0.24, 0.20, 0.23],
    ("locked_hip", "moite"): [0.14, 0.16, 0.12, 0.16, 0.15, 0.13, 0.17, 0.14],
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
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def main():
    script = sys.argv[1]
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "runs.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["damage", "algorithm", "map", "replicate", "best_safe_speed", "unsafe_trials", "trials"])
            for (dmg, alg), speeds in SPEEDS.items():
                for i, (s, u) in enumerate(zip(speeds, UNSAFE[(dmg, alg)])):
                    w.writerow([dmg, alg, 1 + i // 4, 1 + i % 4, s, u, 30])
        subprocess.run([sys.executable, script, d, "--quiet"], check=True)
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)
        for p in ("fig_comparison.png", "summary.md"):
            check(os.path.exists(os.path.join(d, p)), f"{p} missing")

    def speeds(key):
        return np.array([s for s in SPEEDS[key] if s != ""], dtype=float)

    check(summary["damages"] == ["locked_hip", "combined"], f"damage order {summary['damages']}")
    check(summary["algorithms"] == ["ite", "moite", "site"], f"algorithm order {summary['algorithms']}")
    for cell in summary["cells"]:
        key = (cell["damage"], cell["algorithm"])
        for name, values in (("best_safe_speed", speeds(key)), ("unsafe_trials", np.array(UNSAFE[key], float))):
            expected = np.percentile(values, [25, 50, 75])
            check(np.allclose(cell[name], expected, rtol=0, atol=1e-12), f"{key} {name}: {cell[name]} != {expected}")
        check(cell["runs_without_safe_trial"] == (1 if key == ("locked_hip", "ite") else 0), f"{key} no-safe count")
    check(len(summary["tests"]) == 6, f"{len(summary['tests'])} tests, expected 6")
    for t in summary["tests"]:
        a, b = (t["damage"], t["a"]), (t["damage"], t["b"])
        p_speed = mannwhitneyu(speeds(a), speeds(b), alternative="two-sided").pvalue
        ua, ub = np.array(UNSAFE[a], float), np.array(UNSAFE[b], float)
        if np.all(ua == ua[0]) and np.all(ub == ua[0]):
            p_unsafe = 1.0  # identical constant samples: no evidence of a difference
        else:
            p_unsafe = mannwhitneyu(ua, ub, alternative="two-sided").pvalue
        check(math.isclose(t["p_best_safe_speed"], p_speed, rel_tol=1e-12), f"{a} vs {b} speed p {t['p_best_safe_speed']} != {p_speed}")
        check(math.isclose(t["p_unsafe_trials"], p_unsafe, rel_tol=1e-12), f"{a} vs {b} unsafe p {t['p_unsafe_trials']} != {p_unsafe}")
    # A sanity anchor independent of report.py: 8 vs 8 fully separated samples, exact two-sided p = 2/C(16,8).
    check(math.isclose(mannwhitneyu(np.arange(8), np.arange(8) + 10, alternative="two-sided").pvalue,
                       2 / math.comb(16, 8), rel_tol=1e-9), "scipy exact p")
    if failures:
        print("\n".join("FAIL: " + f for f in failures))
        return 1
    print(f"ok: {len(summary['cells'])} cells, {len(summary['tests'])} tests match scipy")
    return 0


if __name__ == "__main__":
    sys.exit(main())
